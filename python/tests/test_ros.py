"""ikpath.to_ros: the document of ``ikpath smooth --format ros`` (checked against the ROS message
definitions by tests/ros_export.rs), from a Trajectory: the same dict, the same file."""

import json

import numpy as np
import pytest

import ikpath
from conftest import write_csv

ROBOT = ikpath.Robot("abb-irb2400-10")


@pytest.fixture(scope="module")
def path_file(tmp_path_factory):
    file = tmp_path_factory.mktemp("ros") / "exp3.csv"
    write_csv(file, ikpath.experiment(3, 60))
    return file


def test_to_ros_is_the_command_line_s_document(cli, tmp_path, path_file):
    traj = ikpath.smooth(ROBOT, path_file)
    doc = ikpath.to_ros(ROBOT, traj)
    out = tmp_path / "traj.json"
    cli.json("smooth", "--robot", "abb-irb2400-10", "--path", path_file, "--format", "ros", "--out", out)
    assert doc == json.loads(out.read_text())
    assert doc["joint_names"] == [f"joint_{i}" for i in range(1, 7)]
    points = doc["points"]
    assert len(points) == len(traj)
    np.testing.assert_array_equal(np.array([p["positions"] for p in points]), traj.q)
    np.testing.assert_array_equal(np.array([p["velocities"] for p in points]), traj.qd)
    ns = np.array([p["time_from_start"]["sec"] * 10**9 + p["time_from_start"]["nanosec"] for p in points])
    assert ns[0] == 0 and np.all(np.diff(ns) > 0)
    assert np.max(np.abs(ns - traj.time * 1e9)) <= 0.5 + 1e-6


def test_to_ros_writes_yaml_and_json_by_name(tmp_path, path_file):
    traj = ikpath.smooth(ROBOT, path_file)
    doc = ikpath.to_ros(ROBOT, traj, tmp_path / "t.yaml")
    text = (tmp_path / "t.yaml").read_text()
    assert text.startswith("header:\n  stamp:\n    sec: 0\n")
    assert ikpath.to_ros(ROBOT, traj, str(tmp_path / "t.json")) == doc
    assert json.loads((tmp_path / "t.json").read_text()) == doc


def test_to_ros_refuses_another_robot(path_file):
    traj = ikpath.smooth(ROBOT, path_file)
    with pytest.raises(ValueError, match="made for robot abb-irb2400-10"):
        ikpath.to_ros("kuka-kr6-r700-sixx", traj)
