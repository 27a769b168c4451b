"""The robot's other files (``package_path``, ``srdf``, ``joint_limits``: the command line's
``--package-path``, ``--srdf``, ``--joint-limits``) and ``scene=`` on ``plan`` and ``smooth``: a URDF
robot is timed with MoveIt's joint limits, the scene changes the plan, the trajectory is verified
against it, and bad files raise ValueError naming them."""

import pathlib

import pytest

import ikpath

ROOT = pathlib.Path(__file__).resolve().parents[2]
URDF = ROOT / "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf"
SRDF = ROOT / "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf"
LIMITS = ROOT / "robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml"
SCENE = ROOT / "experiments/cells/irb2400-seam.toml"
SEAM = ROOT / "experiments/paths/irb2400-seam.csv"


def test_a_urdf_robot_is_timed_with_joint_limits():
    assert ikpath.Robot(URDF).max_acceleration is None
    r = ikpath.Robot(URDF, joint_limits=LIMITS)
    assert list(r.max_acceleration) == [1.0] * 6
    with pytest.raises(ValueError, match="max_acceleration"):
        ikpath.smooth(ikpath.Robot(URDF), SEAM)
    assert ikpath.smooth(r, SEAM).verified


def test_the_scene_changes_the_plan_and_the_trajectory_verifies_against_it():
    r = ikpath.Robot(URDF, srdf=SRDF, joint_limits=LIMITS)
    blind = ikpath.plan(r, SEAM)
    cell = ikpath.plan(r, SEAM, scene=SCENE)
    assert blind.labels != cell.labels
    t = ikpath.smooth(r, SEAM, scene=SCENE)
    v = t.summary["verified"]
    assert v["collision_ok"] is True and v["min_clearance"] >= 0.005
    assert len(v["min_clearance_pair"]) == 2


def test_bad_cell_files_raise_value_error_naming_them(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("joint_limits:\n  joint_9: {has_velocity_limits: true, max_velocity: 1.0}\n")
    with pytest.raises(ValueError, match="joint_9"):
        ikpath.Robot(URDF, joint_limits=bad)
    with pytest.raises(ValueError, match="package_path"):
        ikpath.Robot(URDF, package_path=[tmp_path / "nowhere"])
    scene = tmp_path / "scene.toml"
    scene.write_text("clearence = 0.01\n")
    with pytest.raises(ValueError, match="clearence"):
        ikpath.plan(ikpath.Robot(URDF), SEAM, scene=scene)
