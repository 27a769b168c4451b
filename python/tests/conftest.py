"""Shared by the Python tests: the repository paths, the `ikpath` binary the answers are checked
against, seeded random inputs, and pose helpers written independently of the library.

The command-line binary is `target/release/ikpath` (built by `cargo test --release`, which the
test script runs first; built here if missing) or the file named by `IKPATH_BIN`. Random cases
take their seed from `IKPATH_SEED` and their count from `IKPATH_CASES`, like the Rust tests.
"""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SEED = int(os.environ.get("IKPATH_SEED", "0x1c9a7e55"), 0)
CASES = int(os.environ.get("IKPATH_CASES", "200"))
CLI_PREFIX = "ikpath: error: "


def _binary() -> pathlib.Path:
    named = os.environ.get("IKPATH_BIN")
    if named:
        return pathlib.Path(named)
    path = ROOT / "target" / "release" / "ikpath"
    if not path.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "ikpath"], cwd=ROOT, check=True)
    return path


class Cli:
    """Runs the `ikpath` binary."""

    def __init__(self, binary: pathlib.Path):
        self.binary = binary

    def run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run([str(self.binary), *map(str, args)], cwd=ROOT, capture_output=True, text=True)

    def json(self, *args: str) -> dict:
        """The JSON document of a successful `ikpath ... --json`."""
        r = self.run(*args, "--json")
        assert r.returncode == 0, f"ikpath {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}"
        return json.loads(r.stdout)

    def error(self, *args: str) -> str:
        """The one-line message of a failing `ikpath ...` (exit code 2), without its prefix."""
        r = self.run(*args)
        assert r.returncode == 2, f"ikpath {' '.join(map(str, args))}: expected exit 2, got {r.returncode}"
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(CLI_PREFIX), r.stderr
        return lines[0][len(CLI_PREFIX):]


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_binary())


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(SEED)


def num(v: float) -> str:
    """A float as a command-line argument that parses back to the same bits."""
    return repr(float(v))


def rot_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll), written out here, not taken from the library."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return rz @ ry @ rx


def matrix_of_row(row: np.ndarray) -> np.ndarray:
    """The homogeneous matrix of an [x, y, z, roll, pitch, yaw] row."""
    m = np.eye(4)
    m[:3, :3] = rot_rpy(*row[3:])
    m[:3, 3] = row[:3]
    return m


def row_of_matrix(m: np.ndarray) -> np.ndarray:
    """The [x, y, z, roll, pitch, yaw] row of a homogeneous matrix (pitch in [-pi/2, pi/2])."""
    r = m[:3, :3]
    roll = math.atan2(r[2, 1], r[2, 2])
    pitch = math.atan2(-r[2, 0], math.hypot(r[2, 1], r[2, 2]))
    yaw = math.atan2(r[1, 0], r[0, 0])
    return np.array([m[0, 3], m[1, 3], m[2, 3], roll, pitch, yaw])


def wrap(a):
    """Angles wrapped to (-pi, pi]."""
    return np.pi - np.mod(np.pi - np.asarray(a), 2 * np.pi)


def survey_joints(rng: np.random.Generator, n: int) -> np.ndarray:
    """Random joint vectors inside the survey limits (q1, q4, q6 in [-pi, pi]; |q2|, |q3|, |q5| <= 5pi/6),
    kept away from the wrist singularity (|q5| >= 0.05)."""
    hi = np.array([np.pi, 5 * np.pi / 6, 5 * np.pi / 6, np.pi, 5 * np.pi / 6, np.pi])
    q = rng.uniform(-hi, hi, size=(n, 6))
    q[:, 4] = np.where(np.abs(q[:, 4]) < 0.05, 0.05 * np.sign(q[:, 4] + 1e-300), q[:, 4])
    return q


def smooth_joint_path(rng: np.random.Generator, n: int) -> np.ndarray:
    """A smooth random joint curve: each joint a random offset plus two random sinusoids."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    base = survey_joints(rng, 1) * 0.6
    amp = rng.uniform(0.1, 0.8, size=(2, 6))
    freq = rng.uniform(0.5, 2.0, size=(2, 6))
    phase = rng.uniform(0, 2 * np.pi, size=(2, 6))
    return base + sum(amp[k] * np.sin(2 * np.pi * freq[k] * t + phase[k]) for k in range(2))


def write_csv(path: pathlib.Path, rows: np.ndarray) -> None:
    """A path CSV with every number written to round-trip exactly."""
    lines = ["x,y,z,roll,pitch,yaw"] + [",".join(num(v) for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")
