"""The example programs run and print their witness (the figure needs matplotlib, which only the
examples' requirements bring: here the table alone)."""

import subprocess
import sys

from conftest import ROOT


def test_compare_strategies_prints_every_experiment_and_strategy():
    r = subprocess.run([sys.executable, str(ROOT / "python" / "examples" / "compare_strategies.py"),
                        "--points", "200", "--no-figure"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    for number in [1, 2, 3, 4]:
        for strategy in ["paper", "exact", "fixed", "nearest"]:
            assert any(line.split()[:2] == [str(number), strategy] for line in lines), (number, strategy)
        assert any(line.startswith(f"experiment {number}: exact planner") for line in lines)
