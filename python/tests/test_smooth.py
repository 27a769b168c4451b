"""ikpath.smooth and ikpath.Trajectory: the command line's trajectory (its `--json` summary and its
`--out` CSV) on seeded paths, every sample within the robot's limits, the continuous-time
evaluation at the sample times, plans and poses alike, errors."""

import numpy as np
import pytest

import ikpath
from conftest import SEED, num, wrap, write_csv

ROBOT = ikpath.Robot("akb-irv1")
SLACK = 1e-6  # relative slack on a verified rate (the library's documented trajectory-rate slack)


def read_trajectory_csv(file):
    """`ikpath smooth --out` as (time, q, qd, qdd, segment)."""
    lines = file.read_text().splitlines()
    header = lines[0].split(",")
    assert header == (["time"] + [f"q{i}" for i in range(1, 7)] + [f"qd{i}" for i in range(1, 7)]
                      + [f"qdd{i}" for i in range(1, 7)] + ["segment"])
    cells = [line.split(",") for line in lines[1:]]
    numbers = np.array([[float(v) for v in c[:19]] for c in cells])
    return numbers[:, 0], numbers[:, 1:7], numbers[:, 7:13], numbers[:, 13:19], [c[19] for c in cells]


@pytest.fixture(scope="module")
def path_file(tmp_path_factory):
    """Experiment 1 at 120 points (one reconfiguration under the survey limits), as a path file."""
    file = tmp_path_factory.mktemp("smooth") / "exp1.csv"
    write_csv(file, ikpath.experiment(1, 120))
    return file


CASES = [
    # (keywords of ikpath.smooth, flags of ikpath smooth)
    # the other defaults (the literal Table 1 arm cannot follow the path, nor 4 candidates its first point)
    ({"limits": "survey", "candidates": 8}, ["--limits", "survey", "--candidates", "8"]),
    ({"limits": "survey", "candidates": 8, "criterion": "reconfiguration", "speed": 0.2, "rate": 100.0},
     ["--limits", "survey", "--candidates", "8", "--criterion", "reconfiguration", "--speed", "0.2",
      "--rate", "100"]),
    ({"limits": "survey", "candidates": 8, "strategy": "nearest", "blend": False},
     ["--limits", "survey", "--candidates", "8", "--strategy", "nearest", "--no-blend"]),
    # the time criterion's executed selection runs with the smoothing's own speed and blend setting
    ({"limits": "survey", "candidates": 8, "criterion": "time", "speed": 0.2, "blend": False},
     ["--limits", "survey", "--candidates", "8", "--criterion", "time", "--speed", "0.2", "--no-blend"]),
]


@pytest.mark.parametrize("keywords,flags", CASES)
def test_smooth_equals_cli(cli, tmp_path, path_file, keywords, flags):
    traj = ikpath.smooth(ROBOT, path_file, **keywords)
    out = tmp_path / "traj.csv"
    doc = cli.json("smooth", "--path", path_file, *flags, "--out", out)
    assert traj.summary == doc
    # the time criterion's selection is reported, with the settings it executed with
    if keywords.get("criterion") == "time":
        sel = doc["time_selection"]
        assert sel["chosen"] and (sel["speed"], sel["blend"]) == (keywords["speed"], keywords["blend"])
    else:
        assert "time_selection" not in doc
    time, q, qd, qdd, segment = read_trajectory_csv(out)
    np.testing.assert_array_equal(traj.time, time)
    np.testing.assert_array_equal(traj.q, q)
    np.testing.assert_array_equal(traj.qd, qd)
    np.testing.assert_array_equal(traj.qdd, qdd)
    assert traj.segment == segment
    assert len(traj) == doc["samples"] == len(time)
    assert traj.duration == doc["duration"] and traj.verified == doc["verified"]["ok"]


def test_a_plan_smooths_as_its_poses(path_file):
    options = {"strategy": "exact", "criterion": "reconfiguration", "limits": "survey", "candidates": 8}
    p = ikpath.plan(ROBOT, path_file, **options)
    from_plan = ikpath.smooth(ROBOT, p)
    from_poses = ikpath.smooth(ROBOT, path_file, **options)
    assert from_plan.summary == from_poses.summary
    np.testing.assert_array_equal(from_plan.q, from_poses.q)
    assert from_plan.summary["strategy"] == "exact"
    assert from_plan.summary["label_switches"] == p.metrics["label_switches"]
    # Poses as an array plan the same path (their roll, pitch, yaw equal the file's to rounding; the
    # name differs).
    rows = ikpath.read_path(path_file)
    from_rows = ikpath.smooth(ROBOT, rows, **options)
    assert from_rows.q.shape == from_poses.q.shape
    np.testing.assert_allclose(from_rows.q, from_poses.q, atol=1e-9, rtol=0)
    assert from_rows.summary["path"] == "poses"


@pytest.mark.parametrize("limits", ["survey", "none"])
def test_every_sample_within_the_limits(path_file, limits):
    traj = ikpath.smooth(ROBOT, path_file, limits=limits, candidates=8, speed=0.25)
    t, q, qd, qdd = traj.time, traj.q, traj.qd, traj.qdd
    assert traj.verified, traj.summary["verified"]
    assert t.shape == (len(traj),) and q.shape == qd.shape == qdd.shape == (len(traj), 6)
    assert q.dtype == qd.dtype == qdd.dtype == t.dtype == np.float64
    lim = ROBOT.limits_for(limits)
    assert (q >= lim[:, 0] - 1e-9).all() and (q <= lim[:, 1] + 1e-9).all()
    assert (np.abs(qd) <= ROBOT.max_velocity * (1 + SLACK)).all()
    assert (np.abs(qdd) <= ROBOT.max_acceleration * (1 + SLACK)).all()
    # Uniform at the rate, the last sample at the end; at rest at both ends.
    steps = np.diff(t)
    np.testing.assert_allclose(steps[:-1], 1 / traj.summary["rate"], rtol=1e-9)
    assert 0 < steps[-1] <= 1 / traj.summary["rate"] * (1 + 1e-9)
    assert t[0] == 0 and t[-1] == traj.duration
    assert np.abs(qd[[0, -1]]).max() <= 1e-9 and np.abs(qdd[[0, -1]]).max() <= 1e-9
    # Velocities are the derivative of the positions: the trapezoid rule over each step.
    dq = np.diff(q, axis=0)
    np.testing.assert_allclose(dq, (qd[1:] + qd[:-1]) / 2 * steps[:, None], atol=1e-4)
    # The joints track the path: the first and last samples are the plan's end points.
    p = ikpath.plan(ROBOT, path_file, "exact", "label", limits, 8)
    np.testing.assert_allclose(wrap(q[[0, -1]] - p.joints[[0, -1]]), 0.0, atol=1e-9)


def test_sample_is_the_continuous_trajectory(path_file):
    traj = ikpath.smooth(ROBOT, path_file, limits="survey", candidates=8)
    rng = np.random.default_rng(SEED)
    for i in rng.choice(len(traj), size=20, replace=False):
        q, qd, qdd = traj.sample(traj.time[i])
        assert q.shape == (6,)
        np.testing.assert_allclose(q, traj.q[i], atol=1e-12)
        np.testing.assert_allclose(qd, traj.qd[i], atol=1e-9)
        np.testing.assert_allclose(qdd, traj.qdd[i], atol=1e-6)
    np.testing.assert_array_equal(traj.sample(-1.0)[0], traj.q[0])
    np.testing.assert_allclose(traj.sample(traj.duration + 1.0)[0], traj.q[-1], atol=1e-12)


def test_errors(cli, path_file):
    for keywords, flag in [({"speed": 0.0}, "--speed"), ({"rate": -1.0}, "--rate"),
                           ({"speed": float("nan")}, "--speed")]:
        with pytest.raises(ValueError, match=list(keywords)[0]):
            ikpath.smooth(ROBOT, path_file, **keywords)
        cli.error("smooth", "--path", path_file, flag, num(list(keywords.values())[0]))
    with pytest.raises(ValueError, match="strategy"):
        ikpath.smooth(ROBOT, ikpath.plan(ROBOT, path_file), strategy="paper")
    with pytest.raises(ValueError, match="robot"):
        ikpath.smooth("kuka-kr6-r700-sixx", ikpath.plan(ROBOT, path_file))
    with pytest.raises(ValueError, match="infeasible"):
        far = np.tile([5.0, 0.0, 0.0, 0.0, 0.0, 0.0], (10, 1))
        ikpath.smooth(ROBOT, far)
    with pytest.raises(ValueError, match="NaN"):
        ikpath.smooth(ROBOT, np.full((5, 6), np.nan))
    with pytest.raises(ValueError, match="limits"):
        ikpath.smooth(ROBOT, path_file, limits="loose")
