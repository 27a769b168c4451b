"""Bad input: ValueError with the command line's one-line message, never a crash. NaN and
infinities, wrong shapes and dtypes into every function, the bad-file corpus of the Rust tests,
and a Rust panic stopped at the boundary."""

import numpy as np
import pytest

import ikpath
from conftest import ROOT, num

ROBOT = ikpath.Robot("akb-irv1")
POSES = ikpath.experiment(1, 20)


def message(call):
    with pytest.raises(ValueError) as e:
        call()
    text = str(e.value)
    assert "\n" not in text and text
    return text


def poses_with(value, row=3, col=0, base=None):
    p = (POSES if base is None else base).copy()
    p[row, col] = value
    return p


PATH_FUNCTIONS = {
    "ik": lambda p: ikpath.ik(ROBOT, p),
    "plan": lambda p: ikpath.plan(ROBOT, p),
    "compare": lambda p: ikpath.compare(ROBOT, p),
}


@pytest.mark.parametrize("name", sorted(PATH_FUNCTIONS))
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_poses_name_the_row(cli, name, value):
    text = message(lambda: PATH_FUNCTIONS[name](poses_with(value, row=3, col=4)))
    assert text.startswith("poses[3]: ")
    # The rest is the command line's message for the same number.
    row = poses_with(value, row=3, col=4)[3]
    assert text[len("poses[3]: "):] == cli.error("ik", "--pose", *map(num, row))


@pytest.mark.parametrize("name", sorted(PATH_FUNCTIONS))
def test_non_finite_matrices(name):
    m = ikpath.fk(ROBOT, np.zeros((4, 6)))
    m[2, 1, 3] = np.nan
    assert message(lambda: PATH_FUNCTIONS[name](m)).startswith("poses[2]: pose.position[1] is not finite")
    m = ikpath.fk(ROBOT, np.zeros((4, 6)))
    m[1, 0, 0] = np.inf
    assert message(lambda: PATH_FUNCTIONS[name](m)).startswith("poses[1]: pose.rotation")


def test_matrices_that_are_not_poses():
    m = ikpath.fk(ROBOT, np.zeros((3, 6)))
    bad_row = m.copy()
    bad_row[1, 3] = [0, 0, 0, 2]
    assert message(lambda: ikpath.ik(ROBOT, bad_row)).startswith("poses[1]: invalid setting pose.matrix")
    scaled = m.copy()
    scaled[2, :3, :3] *= 2
    assert message(lambda: ikpath.ik(ROBOT, scaled)).startswith("poses[2]: invalid setting pose.rotation")
    mirrored = m.copy()
    mirrored[0, :3, 0] *= -1
    assert message(lambda: ikpath.plan(ROBOT, mirrored)).startswith("poses[0]: invalid setting pose.rotation")


def test_non_finite_joints(cli):
    q = np.zeros((5, 6))
    q[4, 2] = np.nan
    text = message(lambda: ikpath.fk(ROBOT, q))
    assert text == "q[4]: " + cli.error("fk", "--joints", *map(num, q[4]))


@pytest.mark.parametrize("shape", [(6,), (4, 4), (5, 7), (5, 4, 3), (2, 3, 6), (3, 6, 1), ()])
def test_wrong_pose_shapes(shape):
    for call in PATH_FUNCTIONS.values():
        text = message(lambda: call(np.zeros(shape)))
        assert text.startswith("poses: expected shape (N, 6)") and "got (" in text


@pytest.mark.parametrize("shape", [(6,), (5, 7), (5, 4, 4), ()])
def test_wrong_joint_shapes(shape):
    assert message(lambda: ikpath.fk(ROBOT, np.zeros(shape))).startswith("q: expected shape (N, 6)")


@pytest.mark.parametrize("array", [
    np.zeros((3, 6), dtype=complex),
    np.zeros((3, 6), dtype=bool),
    np.array([["0"] * 6] * 3),
    np.array([[None] * 6] * 3, dtype=object),
    np.zeros((3, 6), dtype="datetime64[s]"),
])
def test_refused_dtypes(array):
    for call in [*PATH_FUNCTIONS.values(), lambda a: ikpath.fk(ROBOT, a)]:
        text = message(lambda: call(array))
        assert "is not a real number type" in text, text


def test_not_arrays():
    assert "not an array of numbers" in message(lambda: ikpath.ik(ROBOT, [[1, 2], [3]]))
    assert "is not a real number type" in message(lambda: ikpath.ik(ROBOT, None))
    with pytest.raises(TypeError):
        ikpath.ik(None, POSES)
    with pytest.raises(TypeError):
        ikpath.Robot(3)


def test_short_paths():
    for n in [0, 1]:
        assert "a path needs at least 2 points" in message(lambda: ikpath.plan(ROBOT, POSES[:n]))


@pytest.mark.parametrize("kwargs,field", [
    ({"strategy": "best"}, "strategy"),
    ({"criterion": "seconds"}, "criterion"),
    ({"limits": "tight"}, "limits"),
    ({"candidates": 5}, "candidates"),
    ({"fixed": "9"}, "fixed"),
    ({"weights": [1, 1, -1, 1, 1, 1]}, "weights[2]"),
    ({"weights": [1, 1, 1, 1, np.nan, 1]}, "weights[4]"),
    ({"tool_speed": 0.0}, "timing.tool_speed"),
    ({"tool_axis_step_deg": 0.0}, "tool_axis_free.step_deg"),
    ({"tool_axis_range_deg": (0.0, 10.0)}, "tool_axis_range_deg"),
])
def test_bad_options_name_the_field(kwargs, field):
    compare_kwargs = dict(kwargs)
    if "strategy" in compare_kwargs:
        compare_kwargs["strategies"] = ["exact", compare_kwargs.pop("strategy")]
    for call in [lambda: ikpath.plan(ROBOT, POSES, **kwargs), lambda: ikpath.compare(ROBOT, POSES, **compare_kwargs)]:
        text = message(call)
        assert text.startswith(f"invalid setting {field} = "), text


def test_bad_home_equals_cli(cli):
    home = [0.0, 0.0, np.nan, 0.0, 0.0, 0.0]
    text = message(lambda: ikpath.plan(ROBOT, POSES, "nearest", home=home))
    want = cli.error("plan", "--experiment", "1", "--points", "20", "--strategy", "nearest", "--home",
                     *map(num, home), "--limits", "survey", "--candidates", "8")
    assert text in want  # the command line names the strategy before the library's message
    assert "home[2] is not finite" in text
    assert "length 6" in message(lambda: ikpath.plan(ROBOT, POSES, home=[0.0, 1.0]))


def test_bad_limit_names():
    for call in [lambda: ikpath.ik(ROBOT, POSES, limits="x"), lambda: ROBOT.limits_for("x")]:
        assert message(call).startswith("invalid setting limits = x")


def test_bad_experiments():
    assert message(lambda: ikpath.experiment(5, 10)).startswith("invalid setting experiment = 5")
    assert message(lambda: ikpath.experiment(300, 10)).startswith("invalid setting experiment = 300")
    assert message(lambda: ikpath.experiment(1, 1)).startswith("invalid setting points = 1")
    assert message(lambda: ikpath.experiment(1, -3)).startswith("invalid setting points = -3")
    assert "at most" in message(lambda: ikpath.experiment(1, 10**9))


def corpus(folder, suffixes):
    return sorted(p for p in (ROOT / "tests" / "data" / folder).iterdir() if p.suffix in suffixes)


@pytest.mark.parametrize("file", corpus("bad_paths", {".csv", ".json"}), ids=lambda p: p.name)
def test_bad_path_files_equal_cli(cli, file):
    want = cli.error("plan", "--path", file, "--strategy", "exact")
    assert message(lambda: ikpath.read_path(file)) == want
    assert message(lambda: ikpath.plan(ROBOT, file)) == want
    assert message(lambda: ikpath.compare(ROBOT, str(file))) == want


@pytest.mark.parametrize("file", corpus("bad_robots", {".toml"}), ids=lambda p: p.name)
def test_bad_robot_files_equal_cli(cli, file):
    want = cli.error("fk", "--robot", file, "--joints", *["0"] * 6)
    assert message(lambda: ikpath.Robot(file)) == want
    assert message(lambda: ikpath.fk(str(file), np.zeros((1, 6)))) == want


def test_unknown_preset_and_missing_files_equal_cli(cli):
    assert message(lambda: ikpath.Robot("puma")) == cli.error("fk", "--robot", "puma", "--joints", *["0"] * 6)
    missing = ROOT / "no-such-dir" / "path.csv"
    assert message(lambda: ikpath.read_path(missing)) == cli.error("plan", "--path", missing, "--strategy", "exact")


def test_a_panic_is_a_runtime_error_not_a_crash():
    with pytest.raises(RuntimeError, match="^ikpath: internal error .*: boom$"):
        ikpath._ikpath._panic_for_tests("boom")
    # The module still works afterwards.
    assert ikpath.ik(ROBOT, POSES).shape == (20, 8, 6)
