"""One set of defaults: the table of docs/conventions.md section 7.5 against the module's signatures,
``ikpath.DEFAULTS`` (the Rust library's defaults), what a call resolves when keywords are left out,
and the command line on the same path (tests/defaults.rs checks the library and the command line
against the same table)."""

import inspect
import json

import numpy as np
import pytest

import ikpath
from conftest import ROOT, write_csv

ROBOT = ikpath.Robot("abb-irb2400-10")  # its own limits cover Experiments 1-4


def table() -> dict:
    """setting -> default, parsed as JSON where it is a number, a bool or a list."""
    text = (ROOT / "docs" / "conventions.md").read_text()
    section = text.split("\n### 7.5 Defaults\n")[1].split("\n## ")[0]
    rows = {}
    for line in section.splitlines():
        if not line.startswith("| "):
            continue
        cells = [c.strip() for c in line.strip("|").split(" | ")]
        if cells[0] == "setting" or cells[0].startswith("---"):
            continue
        value = cells[1].strip("`")
        try:
            rows[cells[0]] = json.loads(value)
        except ValueError:
            rows[cells[0]] = value
    return rows


def same(a, b) -> bool:
    if isinstance(a, (list, tuple)):
        return isinstance(b, (list, tuple)) and len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return float(a) == float(b)
    return str(a) == str(b)


def test_defaults_dict_is_the_table():
    t = table()
    assert set(ikpath.DEFAULTS) == set(t)
    for k, v in t.items():
        assert same(ikpath.DEFAULTS[k], v), f"{k}: DEFAULTS {ikpath.DEFAULTS[k]!r}, the table {v!r}"


# (function, keyword) -> setting of the table, for every keyword with a default of its own
SIGNATURE = [
    (ikpath.plan, "strategy", "strategy"),
    (ikpath.plan, "criterion", "criterion"),
    (ikpath.plan, "limits", "limits"),
    (ikpath.plan, "candidates", "candidates"),
    (ikpath.plan, "fixed", "fixed"),
    (ikpath.compare, "criterion", "criterion"),
    (ikpath.compare, "limits", "limits"),
    (ikpath.compare, "candidates", "candidates"),
    (ikpath.compare, "fixed", "fixed"),
    (ikpath.smooth, "speed", "speed"),
    (ikpath.smooth, "rate", "rate"),
    (ikpath.smooth, "blend", "blend"),
    (ikpath.experiment, "points", "points"),
]


@pytest.mark.parametrize("function,keyword,setting", SIGNATURE, ids=lambda x: getattr(x, "__name__", str(x)))
def test_signature_defaults_are_the_table(function, keyword, setting):
    default = inspect.signature(function).parameters[keyword].default
    assert same(default, table()[setting]), f"{function.__name__}({keyword}={default!r}), the table {table()[setting]!r}"


def test_none_keywords_mean_the_table():
    # keywords left None take the table's value: the options a plan resolves say so
    t = table()
    for name in ["home", "weights", "tool_speed"]:
        assert inspect.signature(ikpath.plan).parameters[name].default is None
    for name in ["strategy", "criterion", "limits", "candidates", "fixed", "home"]:
        assert inspect.signature(ikpath.smooth).parameters[name].default is None
    o = ikpath.plan(ROBOT, ikpath.experiment(3, 60)).options
    assert same(o["strategy"], t["strategy"]) and same(o["criterion"], t["criterion"])
    assert same(o["limits"], t["limits"]) and same(int(o["candidates"]), t["candidates"])
    assert same(o["strategy_options"]["fixed"], t["fixed"]) and same(o["strategy_options"]["home"], t["home"])
    assert same(o["weights"], t["weights"]) and same(o["timing"]["tool_speed"], t["tool_speed"])


def test_smooth_of_poses_executes_the_plan_of_the_same_poses():
    poses = ikpath.experiment(3, 60)
    p = ikpath.plan(ROBOT, poses)
    assert p.feasible
    from_poses = ikpath.smooth(ROBOT, poses)
    from_plan = ikpath.smooth(ROBOT, p)
    assert from_poses.verified
    assert from_poses.summary == from_plan.summary
    np.testing.assert_array_equal(from_poses.q, from_plan.q)


def test_the_command_line_plans_the_same_without_flags(cli, tmp_path):
    file = tmp_path / "exp3.csv"
    write_csv(file, ikpath.experiment(3, 60))
    doc = cli.json("plan", "--robot", "abb-irb2400-10", "--path", file)
    p = ikpath.plan(ROBOT, file)
    for k in ["strategy", "criterion"]:
        assert same(doc[k], table()[k])
    for k in ["feasible", "label_switches", "reconfigurations", "uncovered"]:
        assert doc[k] == p.metrics[k], k
    traj = ikpath.smooth(ROBOT, file)
    assert traj.summary == cli.json("smooth", "--robot", "abb-irb2400-10", "--path", file)
