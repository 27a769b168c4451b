"""ikpath.plan and ikpath.compare: the command line's plans of the paper's experiments and of
seeded random paths, the plan's own consistency (labels, joints, blocks, FK), the exact planner
against every baseline."""

import itertools
import json

import numpy as np
import pytest

import ikpath
from conftest import ROOT, matrix_of_row, num, row_of_matrix, smooth_joint_path, wrap, write_csv

ROBOT = ikpath.Robot("akb-irv1")
STRATEGIES = ["paper", "exact", "fixed", "nearest"]
METRIC_FIELDS = ["feasible", "uncovered", "label_switches", "jumps", "reconfigurations", "joint_travel",
                 "blocks", "switches"]


def cli_plan(cli, source, strategy, criterion, limits, candidates, out=None):
    """`ikpath plan ... --json`, with the plan CSV (`--out`) read back as labels and joints."""
    extra = ["--out", out] if out is not None else []
    doc = cli.json("plan", *source, "--strategy", strategy, "--criterion", criterion, "--limits", limits,
                   "--candidates", str(candidates), *extra)
    if out is not None:
        lines = out.read_text().splitlines()
        assert lines[0].split(",")[:8] == ["point", "label", "q1", "q2", "q3", "q4", "q5", "q6"]
        cells = [line.split(",") for line in lines[1:]]
        doc["csv_labels"] = [c[1] or None for c in cells]
        doc["csv_joints"] = np.array([[float(v) if v else np.nan for v in c[2:8]] for c in cells])
    return doc


def assert_same_plan(plan, out):
    assert plan.strategy == out["strategy"]
    assert len(plan) == out["points"]
    for field in METRIC_FIELDS:
        assert plan.metrics[field] == out[field], field
    assert plan.feasible == out["feasible"]
    assert plan.blocks == out["blocks"]
    assert plan.switches == out["switches"]
    if plan.certificate is None:
        assert out["certified_cost"] is None
    else:
        cost = plan.certificate["cost"]
        assert out["certified_cost"] == {"primary": cost["primary"], "joint_travel": cost["secondary"]}
    if "csv_joints" in out:
        assert plan.labels == out["csv_labels"]
        np.testing.assert_array_equal(plan.joints, out["csv_joints"])


@pytest.mark.parametrize("number", [1, 2, 3, 4])
@pytest.mark.parametrize("limits,candidates", [("survey", 8), ("survey", 4), ("table1", 8)])
def test_experiments_equal_cli(cli, tmp_path, number, limits, candidates):
    poses = ikpath.experiment(number, 120)
    for strategy, criterion in itertools.product(STRATEGIES, ["label", "reconfiguration"]):
        p = ikpath.plan(ROBOT, poses, strategy, criterion, limits, candidates)
        out = cli_plan(cli, ["--experiment", number, "--points", 120], strategy, criterion, limits, candidates,
                       out=tmp_path / "plan.csv")
        assert_same_plan(p, out)


def random_path_file(rng, tmp_path, n=150):
    q = smooth_joint_path(rng, n)
    rows = np.array([row_of_matrix(m) for m in ikpath.fk(ROBOT, q)])
    f = tmp_path / "random.csv"
    write_csv(f, rows)
    return rows, f


@pytest.mark.parametrize("case", range(4))
def test_random_paths_equal_cli(cli, rng, tmp_path, case):
    for _ in range(case):
        rng.random()
    rows, f = random_path_file(rng, tmp_path)
    for strategy, limits in itertools.product(STRATEGIES, ["survey", "none"]):
        out = cli_plan(cli, ["--path", f], strategy, "reconfiguration", limits, 8, out=tmp_path / "plan.csv")
        from_rows = ikpath.plan(ROBOT, rows, strategy, "reconfiguration", limits, 8)
        from_file = ikpath.plan(ROBOT, f, strategy, "reconfiguration", limits, 8)
        assert_same_plan(from_rows, out)
        assert_same_plan(from_file, out)
        np.testing.assert_array_equal(from_rows.joints, from_file.joints)


def test_plan_is_consistent(rng):
    for number, strategy in itertools.product([1, 2, 3, 4], STRATEGIES):
        poses = ikpath.experiment(number, 200)
        p = ikpath.plan(ROBOT, poses, strategy, limits="survey")
        labels, joints = p.labels, p.joints
        assert len(labels) == len(p) == 200 and joints.shape == (200, 6)
        covered = np.array([l is not None for l in labels])
        np.testing.assert_array_equal(~np.isnan(joints).any(axis=1), covered)
        assert p.feasible == covered.all()
        # Blocks: maximal one-label runs of covered points, in order, 1-based inclusive.
        rebuilt = [None] * 200
        for b in p.blocks:
            for i in range(b["first"] - 1, b["last"]):
                rebuilt[i] = b["label"]
        assert rebuilt == labels
        assert p.metrics["label_switches"] == len(p.switches)
        for s in p.switches:
            assert labels[s["at"] - 2] == s["from"] and labels[s["at"] - 1] == s["to"] != s["from"]
        # Every chosen joint vector is its label's IK solution (or a 2pi copy) inside the survey limits.
        sols = ikpath.ik(ROBOT, poses, limits="none")
        lim = ROBOT.limits_for("survey")
        for i in np.flatnonzero(covered):
            b = ikpath.BRANCHES.index(labels[i])
            assert np.abs(wrap(joints[i] - sols[i, b])).max() < 1e-12
            assert ((joints[i] >= lim[:, 0]) & (joints[i] <= lim[:, 1])).all()
        # FK of the chosen joints is the path.
        want = np.array([matrix_of_row(r) for r in poses[covered]])
        np.testing.assert_allclose(ikpath.fk(ROBOT, joints[covered]), want, atol=1e-9, rtol=0)
        np.testing.assert_array_equal(np.isnan(p.tool_angles), ~covered)
        assert (p.tool_angles[covered] == 0).all()


def test_exact_is_never_worse_and_certifies_its_optimum(rng, tmp_path):
    sources = [ikpath.experiment(n, 150) for n in [1, 2, 3, 4]] + [random_path_file(rng, tmp_path)[0]
                                                                      for _ in range(3)]
    for poses, criterion, candidates in itertools.product(sources, ["label", "reconfiguration"], [4, 8]):
        plans = {s: ikpath.plan(ROBOT, poses, s, criterion, "survey", candidates) for s in STRATEGIES}
        exact = plans["exact"]
        key = "label_switches" if criterion == "label" else "reconfigurations"
        cert = exact.certificate
        assert cert["status"] == ("optimal" if exact.feasible else "infeasible")
        assert cert["cost"]["primary"] == exact.metrics[key]
        assert abs(cert["cost"]["secondary"] - exact.metrics["joint_travel"]) <= 1e-9 * max(1, cert["cost"]["secondary"])
        for s, p in plans.items():
            assert p.certificate is None or s == "exact"
            if p.feasible:
                assert exact.feasible and exact.metrics[key] <= p.metrics[key], s


def test_compare_rows_are_the_plans():
    poses = ikpath.experiment(4, 150)
    rows = ikpath.compare(ROBOT, poses, limits="survey")
    assert [r["strategy"] for r in rows] == STRATEGIES
    for r in rows:
        p = ikpath.plan(ROBOT, poses, r["strategy"], limits="survey")
        m = p.metrics
        assert r["feasible"] == m["feasible"]
        assert r["uncovered_points"] == sum(last - first + 1 for first, last in m["uncovered"])
        assert (r["label_switches"], r["reconfigurations"], r["joint_travel"]) == (
            m["label_switches"], m["reconfigurations"], m["joint_travel"])
    fewest = min(r["uncovered_points"] for r in rows)
    for metric in ["uncovered_points", "label_switches", "reconfigurations"]:
        eligible = [r for r in rows if metric == "uncovered_points" or r["uncovered_points"] == fewest]
        low = min(r[metric] for r in eligible)
        for r in rows:
            assert (metric in r["best"]) == (r in eligible and r[metric] == low), (metric, r)
    exact = next(r for r in rows if r["strategy"] == "exact")
    assert "reconfigurations" in exact["best"] and "uncovered_points" in exact["best"]
    two = ikpath.compare(ROBOT, poses, strategies=["exact", "paper"], criterion="label", limits="table1",
                         candidates=4)
    assert [r["strategy"] for r in two] == ["exact", "paper"]
    assert two[0]["label_switches"] == ikpath.plan(ROBOT, poses, "exact", "label", "table1", 4).metrics[
        "label_switches"]


def test_plan_options_reach_the_library(cli):
    poses = ikpath.experiment(3, 100)
    fixed = ikpath.plan(ROBOT, poses, "fixed", limits="survey", fixed="3")
    assert set(fixed.labels) <= {"3", None}
    out = cli.json("plan", "--experiment", "3", "--points", "100", "--strategy", "fixed", "--fixed", "3",
                   "--criterion", "reconfiguration", "--limits", "survey", "--candidates", "8")
    assert_same_plan(fixed, out)
    home = [0.1, -0.2, 0.3, 0.0, 0.5, 0.0]
    near = ikpath.plan(ROBOT, poses, "nearest", limits="survey", home=home)
    out = cli.json("plan", "--experiment", "3", "--points", "100", "--strategy", "nearest", "--home",
                   *map(num, home), "--criterion", "reconfiguration", "--limits", "survey", "--candidates", "8")
    assert_same_plan(near, out)
    assert near.options["strategy_options"]["home"] == home
    slow = ikpath.plan(ROBOT, poses, limits="survey", tool_speed=0.01)
    fast = ikpath.plan(ROBOT, poses, limits="survey", tool_speed=1.0)
    assert slow.metrics["jumps"] <= fast.metrics["jumps"]
    heavy = ikpath.plan(ROBOT, poses, criterion="label", limits="survey", weights=[1, 1, 1, 0, 0, 0])
    assert heavy.options["weights"] == [1, 1, 1, 0, 0, 0]


def test_free_tool_axis_equals_a_declaring_file(cli, tmp_path):
    poses = ikpath.experiment(2, 60)
    record = {"name": "exp2-free", "tool_axis_free": {"step_deg": 30.0},
              "points": [{"position": list(r[:3]), "rpy": list(r[3:])} for r in poses]}
    f = tmp_path / "free.json"
    f.write_text(json.dumps(record))
    free = ikpath.plan(ROBOT, poses, limits="survey", tool_axis_step_deg=30.0)
    from_file = ikpath.plan(ROBOT, f, limits="survey")
    out = cli_plan(cli, ["--path", f], "exact", "reconfiguration", "survey", 8)
    assert_same_plan(free, out)
    assert_same_plan(from_file, out)
    fixed = ikpath.plan(ROBOT, poses, limits="survey")
    assert free.certificate["cost"]["primary"] <= fixed.certificate["cost"]["primary"]
    angles = free.tool_angles[~np.isnan(free.tool_angles)]
    assert np.allclose(np.mod(np.rad2deg(angles) + 1e-9, 30.0), 0.0, atol=1e-6)


def test_published_path_file_round_trip(tmp_path):
    poses = ikpath.experiment(1, 30)
    f = tmp_path / "p.csv"
    write_csv(f, poses)
    back = ikpath.read_path(f)
    assert back.shape == (30, 6) and back.dtype == np.float64
    np.testing.assert_allclose(back, poses, atol=1e-12, rtol=0)
    np.testing.assert_allclose([matrix_of_row(r) for r in back], [matrix_of_row(r) for r in poses], atol=1e-15)


def test_experiment_rows_are_the_paper_functions():
    n = 20
    rows = ikpath.experiment(1, n)
    t = np.linspace(np.pi / 10, np.pi / 4, n)
    s = np.linspace(0, 2 * np.pi, n)
    np.testing.assert_allclose(rows[:, 0], 0.4 * np.sin(t) * np.sin(5 * t), atol=1e-15)
    np.testing.assert_allclose(rows[:, 1], 0.4 * np.sin(t) * np.cos(4 * t), atol=1e-15)
    np.testing.assert_allclose(rows[:, 2], 0.4 * np.cos(t) + 0.5, atol=1e-15)
    np.testing.assert_allclose(rows[:, 3], 0.1 * np.sin(s) * np.cos(0.2 * s), atol=1e-15)  # roll = psi
    np.testing.assert_allclose(rows[:, 5], 0.1 * np.sin(s) * np.cos(0.1 * s), atol=1e-15)  # yaw = phi
    assert ikpath.experiment(3).shape == (1000, 6)


def test_the_time_plan_executes_no_slower_than_any_other(rng, tmp_path):
    """criterion="time" with the exact planner is the executed selection: its executed duration is
    at most every other strategy's, each smoothed here on its own at the same speed."""
    for poses in [ikpath.experiment(1, 80), random_path_file(rng, tmp_path, n=60)[0]]:
        time_plan = ikpath.plan(ROBOT, poses, "exact", "time", "survey", 8)
        if not time_plan.feasible:
            continue
        assert time_plan.chosen and time_plan.time_selection is not None
        assert time_plan.time_selection["contenders"][0]["name"] == "exact (time)"
        executed = time_plan.executed_duration
        assert executed == pytest.approx(ikpath.smooth(ROBOT, time_plan).duration, abs=1e-9)
        for strategy, criterion in [("paper", "time"), ("nearest", "time"), ("exact", "reconfiguration"),
                                    ("exact", "label")]:
            other = ikpath.plan(ROBOT, poses, strategy, criterion, "survey", 8)
            assert other.time_selection is None and other.executed_duration is None
            if other.feasible:
                traj = ikpath.smooth(ROBOT, other)
                if traj.verified:
                    assert executed <= traj.duration + 1e-9, (strategy, criterion)
