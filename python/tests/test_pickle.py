"""Pickling: every class of the module round-trips through pickle (every protocol), the copy equal
to the original bit for bit (robots field for field; plans and trajectories made again from what
made them), through a process pool too; hostile states are ValueErrors."""

import multiprocessing
import pathlib
import pickle

import numpy as np
import pytest

import ikpath
from conftest import ROOT, write_csv

URDF = ROOT / "robots" / "abb_irb2400" / "abb_irb2400_support" / "urdf" / "irb2400.urdf"
ROBOT_FILE = ROOT / "experiments" / "robots" / "kuka-kr10-r1420-torch.toml"


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal shape, dtype and bytes (NaN where NaN, -0 where -0)."""
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def round_trips(x, protocol=pickle.HIGHEST_PROTOCOL):
    return pickle.loads(pickle.dumps(x, protocol=protocol))


@pytest.mark.parametrize("name", ikpath.PRESETS)
def test_every_preset_robot_round_trips_field_for_field(name):
    r = ikpath.Robot(name)
    copy = round_trips(r)
    assert copy == r and copy is not r
    q = np.linspace(-1.0, 1.0, 12).reshape(2, 6)
    assert same_bits(ikpath.fk(copy, q), ikpath.fk(r, q))


@pytest.mark.parametrize("file", [URDF, ROBOT_FILE], ids=["urdf", "robot-toml"])
def test_robots_from_files_round_trip_with_their_frames_names_and_limits(file):
    r = ikpath.Robot(file)
    for protocol in range(0, pickle.HIGHEST_PROTOCOL + 1):
        copy = round_trips(r, protocol)
        assert copy == r, protocol
        assert same_bits(copy.limits, r.limits)  # infinite limits and all
        for rate in ("max_velocity", "max_acceleration", "max_jerk"):
            a, b = getattr(copy, rate), getattr(r, rate)
            assert (a is None and b is None) or same_bits(a, b)


def test_plans_round_trip_bit_for_bit_with_their_certificate_and_options(tmp_path):
    robot = ikpath.Robot("akb-irv1")
    file = tmp_path / "exp3.csv"
    write_csv(file, ikpath.experiment(3, 60))
    plans = [
        ikpath.plan(robot, ikpath.experiment(1, 80), limits="survey"),
        ikpath.plan(robot, file, "paper", "label", limits="survey", candidates=4),
        ikpath.plan(robot, ikpath.experiment(2, 40), "exact", "time", limits="survey"),
        ikpath.plan(robot, ikpath.experiment(1, 30), limits="table1"),  # infeasible: an answer too
        ikpath.plan(robot, ikpath.experiment(4, 50), "nearest", limits="survey", tool_axis_step_deg=30.0),
    ]
    for p in plans:
        copy = round_trips(p)
        assert copy is not p
        assert copy.strategy == p.strategy and copy.labels == p.labels
        assert same_bits(copy.joints, p.joints) and same_bits(copy.tool_angles, p.tool_angles)
        assert (copy.metrics, copy.certificate, copy.options) == (p.metrics, p.certificate, p.options)
        assert (copy.time_selection, copy.chosen, copy.executed_duration) == (
            p.time_selection, p.chosen, p.executed_duration)
    assert plans[2].time_selection is not None  # the time criterion's executed selection came through


def test_trajectories_round_trip_bit_for_bit():
    robot = ikpath.Robot("akb-irv1")
    plan = ikpath.plan(robot, ikpath.experiment(1, 60), limits="survey")
    trajectories = [
        ikpath.smooth(robot, plan),
        ikpath.smooth(robot, plan, 0.2, 100.0, blend=False),
        ikpath.smooth(robot, ikpath.experiment(1, 50), limits="survey", criterion="label"),
    ]
    for t in trajectories:
        copy = round_trips(t)
        for a in ("time", "q", "qd", "qdd"):
            assert same_bits(getattr(copy, a), getattr(t, a)), a
        assert copy.segment == t.segment and copy.summary == t.summary
        for s in np.linspace(0.0, t.duration, 7):
            assert all(same_bits(x, y) for x, y in zip(copy.sample(s), t.sample(s)))


def _fk_and_plan(args):
    robot, plan = args
    return ikpath.fk(robot, np.zeros((1, 6))), plan.labels, plan.joints


def test_objects_go_to_a_process_pool_and_back():
    robot = ikpath.Robot(URDF)
    plan = ikpath.plan("akb-irv1", ikpath.experiment(1, 40), limits="survey")
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        out = pool.map(_fk_and_plan, [(robot, plan)] * 2)
    for fk, labels, joints in out:
        assert same_bits(fk, ikpath.fk(robot, np.zeros((1, 6))))
        assert labels == plan.labels and same_bits(joints, plan.joints)


def test_hostile_states_are_value_errors_not_crashes():
    with pytest.raises(ValueError, match="Robot state"):
        ikpath._ikpath._robot_from_state(b"\xff\xfe")
    with pytest.raises(ValueError, match="Robot state"):
        ikpath._ikpath._robot_from_state(b"name = 1\n")
    state = pickle.dumps(ikpath.Robot("akb-irv1"))
    # a robot whose upper arm is negative is refused as a robot file would be
    _, (good,) = ikpath.Robot("akb-irv1").__reduce__()
    bad = good.replace(b"c2 = ", b"c2 = -")
    with pytest.raises(ValueError):
        ikpath._ikpath._robot_from_state(bad)
    assert pickle.loads(state) == ikpath.Robot("akb-irv1")
    _, (plan_state,) = ikpath.plan("akb-irv1", ikpath.experiment(1, 20), limits="survey").__reduce__()
    with pytest.raises(ValueError, match="Plan state"):
        ikpath._ikpath._plan_from_state(plan_state.replace(b"[path]", b"[path]\ncolour = 1"))
