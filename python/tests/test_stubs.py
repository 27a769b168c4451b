"""The type stubs (ikpath/__init__.pyi) match the module: every name, signature and default, checked
by mypy's stubtest against the installed extension (mypy is installed by the test script)."""

import subprocess
import sys

import pytest


def test_stubs_match_the_module():
    pytest.importorskip("mypy", reason="stubtest needs mypy (the test script installs it)")
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "ikpath"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
