"""The ends of a trajectory off the path from Python (``smooth(start=, approach=, retreat=, home=,
detour_budget=)``, the command line's ``--start`` ... ``--detour-budget``): the trajectory begins at
the start (an SRDF ``group_state`` by name or six joint values), approaches along the tool axis,
tracks, retreats and goes home, verified in the cell; the summary equals ``ikpath smooth --json``'s;
bad values raise ValueError naming the keyword."""

import pathlib

import numpy as np
import pytest

import ikpath

ROOT = pathlib.Path(__file__).resolve().parents[2]
URDF = ROOT / "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf"
SRDF = ROOT / "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf"
LIMITS = ROOT / "robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml"
SCENE = ROOT / "experiments/cells/irb2400-seam.toml"
SEAM = ROOT / "experiments/paths/irb2400-seam.csv"
HOME = [0.2, -0.1, 0.1, 0.0, 0.3, 0.0]


def robot():
    return ikpath.Robot(URDF, srdf=SRDF, joint_limits=LIMITS)


def test_start_approach_track_retreat_home_in_the_cell():
    r = robot()
    assert list(r.group_state("all-zeros")) == [0.0] * 6
    t = ikpath.smooth(r, SEAM, scene=SCENE, start="all-zeros", approach=0.05, retreat=0.04, home=HOME)
    assert t.verified
    assert t.summary["verified"]["collision_ok"] is True
    assert np.array_equal(t.q[0], np.zeros(6))
    assert np.allclose(t.q[-1], HOME, atol=1e-9)
    seg = t.segment
    assert seg[0] == "approach" and seg[-1] == "home"
    order = [s for i, s in enumerate(seg) if i == 0 or seg[i - 1] != s]
    assert order[0] == "approach" and order[-2:] == ["retreat", "home"]
    ends = t.summary["ends"]
    assert [e["name"] for e in ends] == ["approach", "approach", "retreat", "home"]
    assert [e["method"] for e in ends][1:3] == ["line", "line"]
    assert ends[1]["distance_m"] == 0.05 and ends[2]["distance_m"] == 0.04


def test_the_summary_is_the_command_lines(cli):
    t = ikpath.smooth(robot(), SEAM, scene=SCENE, start="all-zeros", approach=0.05, home="all-zeros")
    out = cli.json(
        "smooth", "--robot", str(URDF), "--srdf", str(SRDF), "--joint-limits", str(LIMITS),
        "--scene", str(SCENE), "--path", str(SEAM), "--start", "all-zeros", "--approach", "0.05",
        "--home", "all-zeros",
    )
    assert t.summary["ends"] == out["ends"]
    assert t.summary["duration"] == out["duration"]


def test_bad_ends_raise_value_error_naming_the_keyword():
    r = robot()
    with pytest.raises(ValueError, match="start.*nowhere"):
        ikpath.smooth(r, SEAM, start="nowhere")
    with pytest.raises(ValueError, match="start"):
        ikpath.smooth(r, SEAM, start=[1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="approach"):
        ikpath.smooth(r, SEAM, approach=-0.1)
    with pytest.raises(ValueError, match="home.*srdf"):
        ikpath.smooth(ikpath.Robot(URDF, joint_limits=LIMITS), SEAM, home="all-zeros")
    with pytest.raises(ValueError, match="detour budget"):
        ikpath.smooth(r, SEAM, detour_budget=0.0)
