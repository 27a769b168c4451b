"""ikpath.ik and ikpath.fk: the command line's answers on seeded poses, FK(IK) round trips, the
array layouts and dtypes they accept."""

import numpy as np
import pytest

import ikpath
from conftest import CASES, ROOT, matrix_of_row, num, row_of_matrix, survey_joints, wrap

ROBOT = ikpath.Robot("akb-irv1")


def random_rows(rng, n):
    """Poses of random survey-limit joint vectors, plus a few out of every branch's reach."""
    q = survey_joints(rng, n)
    rows = np.array([row_of_matrix(m) for m in ikpath.fk(ROBOT, q)])
    far = rng.uniform(-1, 1, size=(max(n // 10, 1), 6)) * [3, 3, 3, np.pi, 1.5, np.pi]
    return np.vstack([rows, far]), q


def test_branches_are_the_cli_labels(cli):
    out = cli.json("ik", "--pose", "0.45", "0.1", "0.6", "0.3", "0.2", "0.1")
    assert ikpath.BRANCHES == [s["label"] for s in out["solutions"]]
    assert ikpath.BRANCHES == ["1", "2", "3", "4", "1f", "2f", "3f", "4f"]


@pytest.mark.parametrize("limits", ["none", "survey", "table1"])
def test_ik_equals_cli(cli, rng, limits):
    rows, _ = random_rows(rng, 24)
    got = ikpath.ik(ROBOT, rows, limits=limits)
    assert got.shape == (len(rows), 8, 6) and got.dtype == np.float64
    for i, row in enumerate(rows):
        out = cli.json("ik", "--pose", *map(num, row), "--limits", limits)
        want = np.array([s["q"] if s["q"] is not None and s["within_limits"] else [np.nan] * 6
                         for s in out["solutions"]])
        np.testing.assert_array_equal(got[i], want, err_msg=f"pose {i}: {row}")


def test_fk_equals_cli(cli, rng):
    q = survey_joints(rng, 20)
    got = ikpath.fk(ROBOT, q)
    assert got.shape == (20, 4, 4) and got.dtype == np.float64
    for i in range(len(q)):
        out = cli.json("fk", "--joints", *map(num, q[i]))
        np.testing.assert_array_equal(got[i], np.array(out["matrix"]))


def test_fk_of_ik_reproduces_every_pose(rng):
    rows, q = random_rows(rng, CASES)
    sols = ikpath.ik(ROBOT, rows)
    found = ~np.isnan(sols[:, :, 0])
    assert found[: len(q)].all(axis=1).any(), "reachable poses have solutions"
    want = np.array([matrix_of_row(r) for r in rows])
    for b in range(8):
        ok = found[:, b]
        got = ikpath.fk(ROBOT, sols[ok, b])
        np.testing.assert_allclose(got, want[ok], atol=1e-9, rtol=0)
    # The joint vector each pose was made from is one of its solutions.
    for i in range(len(q)):
        d = np.abs(wrap(sols[i] - q[i])).max(axis=1)
        assert np.nanmin(d) < 1e-7, f"pose {i}: generating joints not among the solutions"


def test_solutions_within_the_limit_set(rng):
    rows, _ = random_rows(rng, CASES)
    everything = ikpath.ik(ROBOT, rows, limits="none")
    for name in ["survey", "table1"]:
        lim = ROBOT.limits_for(name)
        got = ikpath.ik(ROBOT, rows, limits=name)
        found = ~np.isnan(got[:, :, 0])
        inside = ((everything >= lim[:, 0]) & (everything <= lim[:, 1])).all(axis=2)
        np.testing.assert_array_equal(found, inside)
        np.testing.assert_array_equal(got[found], everything[found])


def test_matrix_poses_equal_row_poses(rng):
    q = survey_joints(rng, 50)
    matrices = ikpath.fk(ROBOT, q)
    sols = ikpath.ik(ROBOT, matrices)
    assert sols.shape == (50, 8, 6)
    for b in range(8):
        ok = ~np.isnan(sols[:, b, 0])
        np.testing.assert_allclose(ikpath.fk(ROBOT, sols[ok, b]), matrices[ok], atol=1e-9, rtol=0)
    rows = np.array([row_of_matrix(m) for m in matrices])
    np.testing.assert_allclose(np.nan_to_num(ikpath.ik(ROBOT, rows)), np.nan_to_num(sols), atol=1e-8)


def test_layouts_read_in_place_and_copied_alike(rng):
    rows, _ = random_rows(rng, 40)
    want = ikpath.ik(ROBOT, rows)
    fortran = np.asfortranarray(rows)
    strided = np.zeros((len(rows), 12))
    strided[:, ::2] = rows
    transposed = np.ascontiguousarray(rows.T).T
    for layout in [fortran, strided[:, ::2], transposed]:
        assert not layout.flags.c_contiguous
        np.testing.assert_array_equal(ikpath.ik(ROBOT, layout), want)
    every_other = rows[::2]
    assert not every_other.flags.c_contiguous
    np.testing.assert_array_equal(ikpath.ik(ROBOT, every_other), want[::2])
    before = rows.copy()
    ikpath.ik(ROBOT, rows)
    np.testing.assert_array_equal(rows, before)
    readonly = rows.copy()
    readonly.flags.writeable = False
    np.testing.assert_array_equal(ikpath.ik(ROBOT, readonly), want)
    big_endian = rows.astype(">f8")
    np.testing.assert_array_equal(ikpath.ik(ROBOT, big_endian), want)


def test_other_dtypes_are_converted(rng):
    rows, _ = random_rows(rng, 20)
    as32 = rows.astype(np.float32)
    np.testing.assert_array_equal(ikpath.ik(ROBOT, as32), ikpath.ik(ROBOT, as32.astype(np.float64)))
    np.testing.assert_array_equal(ikpath.ik(ROBOT, rows.tolist()), ikpath.ik(ROBOT, rows))
    ints = np.array([[0, 0, 1, 0, 0, 0], [1, 0, 0, 0, 1, 0]])
    np.testing.assert_array_equal(ikpath.ik(ROBOT, ints), ikpath.ik(ROBOT, ints.astype(float)))
    q = np.zeros((3, 6), dtype=np.float16)
    np.testing.assert_array_equal(ikpath.fk(ROBOT, q), ikpath.fk(ROBOT, np.zeros((3, 6))))
    np.testing.assert_array_equal(ikpath.fk(ROBOT, np.zeros((3, 6), dtype=np.int32)), ikpath.fk(ROBOT, q))


def test_empty_batches():
    assert ikpath.ik(ROBOT, np.zeros((0, 6))).shape == (0, 8, 6)
    assert ikpath.ik(ROBOT, np.zeros((0, 4, 4))).shape == (0, 8, 6)
    assert ikpath.fk(ROBOT, np.zeros((0, 6))).shape == (0, 4, 4)


def test_robot_given_by_name_or_file():
    q = np.array([[0.2, 0.3, -0.4, 0.5, 0.6, 0.7]])
    want = ikpath.fk(ROBOT, q)
    np.testing.assert_array_equal(ikpath.fk("akb-irv1", q), want)
    np.testing.assert_array_equal(ikpath.fk(ROOT / "robots" / "akb-irv1.toml", q), want)
    np.testing.assert_array_equal(ikpath.ik(str(ROOT / "robots" / "akb-irv1.toml"), want), ikpath.ik(ROBOT, want))


def test_robot_properties_are_table_1():
    r = ikpath.Robot("akb-irv1")
    assert r.name == "akb-irv1" and "Table 1" in r.source
    # The paper's Table 1: a, alpha, d in mm and degrees, no offsets.
    np.testing.assert_allclose(r.dh[:, 0], [0.100, 0.300, 0.11136, 0, 0, 0])
    np.testing.assert_allclose(r.dh[:, 1], np.deg2rad([90, 0, 90, -90, 90, 0]))
    np.testing.assert_allclose(r.dh[:, 2], [0.370, 0, 0, 0.300, 0, 0.105])
    np.testing.assert_array_equal(r.dh[:, 3], np.zeros(6))
    np.testing.assert_allclose(r.limits, np.deg2rad([[-132, 132], [-90, 90], [-90, 60], [-130, 130],
                                                     [-100, 100], [-180, 180]]))
    np.testing.assert_array_equal(r.limits_for("table1"), r.limits)
    assert np.isinf(r.limits_for("none")).all()
    np.testing.assert_allclose(r.limits_for("survey")[1], [-5 * np.pi / 6, 5 * np.pi / 6])
    for rates in [r.max_velocity, r.max_acceleration, r.max_jerk]:
        assert rates.shape == (6,) and (rates > 0).all()
    from_file = ikpath.Robot(ROOT / "robots" / "akb-irv1.toml")
    np.testing.assert_array_equal(from_file.dh, r.dh)
    np.testing.assert_array_equal(from_file.limits, r.limits)
    assert repr(r) == "ikpath.Robot('akb-irv1')"
    assert set(ikpath.PRESETS) >= {"akb-irv1", "akb-irv1-survey"}
