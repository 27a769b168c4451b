"""Trajectory.to_html: the viewer page of ``ikpath smooth --view`` (loaded in headless Chromium by
tests/viewer_outputs.rs), from a Trajectory: self-contained, with the state hook, the trajectory's
own samples as its data, the same bytes for the same trajectory."""

import json
import re

import numpy as np
import pytest

import ikpath
from conftest import ROOT

ROBOT = ikpath.Robot("akb-irv1")


@pytest.fixture(scope="module")
def traj():
    return ikpath.smooth(ROBOT, ikpath.experiment(1, 40), limits="survey")


def page_data(html: str) -> dict:
    m = re.search(r'<script type="application/json" id="ikpath-data">(.*?)</script>', html, re.S)
    assert m, "the page embeds its data"
    return json.loads(m.group(1))


def test_to_html_writes_a_self_contained_page_with_the_state_hook(tmp_path, traj):
    out = tmp_path / "traj.html"
    traj.to_html(out)
    html = out.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>")
    assert '<pre id="ikpath-state">' in html
    # nothing is fetched: no external script, style sheet, image or frame
    assert not re.search(r"<(script|link|img|iframe)[^>]*\s(src|href)\s*=", html, re.I)
    assert "https://cdn" not in html and "unpkg.com" not in html
    data = page_data(html)
    [s] = data["strategies"]
    assert s["name"] == traj.summary["strategy"] == "exact"
    assert s["duration"] == traj.duration
    # every sample the page keeps is one of the trajectory's, unchanged
    times = traj.time
    for t, q in zip(s["times"], s["joints"]):
        k = int(np.searchsorted(times, t))
        assert times[k] == t
        np.testing.assert_array_equal(traj.q[k], q)
    assert s["times"][0] == 0.0 and s["times"][-1] == times[-1]
    assert len(data["path"]["points"]) == 40
    assert data["robot"]["name"] == ROBOT.name
    again = tmp_path / "again.html"
    traj.to_html(again)
    assert again.read_bytes() == out.read_bytes()


def test_to_html_draws_a_urdf_and_a_scene(tmp_path):
    urdf = ROOT / "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf"
    # the preset of the same arm (the URDF has no acceleration limits to time a trajectory with),
    # drawn with the URDF's meshes: the URDF's chain is the preset's kinematics
    traj = ikpath.smooth(ikpath.Robot("abb-irb2400-10"), ikpath.experiment(3, 30))
    scene = tmp_path / "cell.toml"
    scene.write_text('[[object]]\nname = "wall"\nbox = [0.05, 2, 2]\npose = [-1.5, 0, 1, 0, 0, 0]\n')
    out = tmp_path / "irb.html"
    traj.to_html(out, urdf=urdf, scene=scene, title="a <b>title</b>")
    html = out.read_text(encoding="utf-8")
    data = page_data(html)
    assert "<b>" not in html
    assert data["title"] == "a <b>title</b>"
    assert [m["format"] for m in data["meshes"]] == ["dae"] * 7
    assert data["scene"]["objects"][0]["name"] == "wall"
    clearance = data["strategies"][0]["clearance"]
    assert len(clearance) == len(data["strategies"][0]["times"]) and min(clearance) >= 0


def test_to_html_refuses_another_robot_s_urdf(tmp_path, traj):
    urdf = ROOT / "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf"
    with pytest.raises(ValueError, match="irb2400"):
        traj.to_html(tmp_path / "x.html", urdf=urdf)
    assert not (tmp_path / "x.html").exists()
