"""Benchmark of ikpath.ik from numpy, beside a numpy-vectorised analytic IK of the same arm.

    python python/bench/bench_ik.py [--poses 100000] [--repeats 15] [--pip]

Times, in one run on the same poses:
  - ikpath.ik on N poses given as (N, 6) rows and as (N, 4, 4) matrices (conversion included:
    the rows are read in place, the (N, 8, 6) answer allocated and filled);
  - a numpy-vectorised analytic IK of the AKB-IRV1 written below from its DH table (the same
    geometric method: wrist centre, shoulder angle, law of cosines in the arm plane, wrist from
    R36), all eight branches, from the same (N, 6) rows;
and prints the correctness witness next to the timings: the worst FK residual of each solver's
solutions (FK by ikpath.fk) and the largest difference between the two solvers' joint values.
With --pip it also times `pip install ./python` into a fresh virtual environment.

Not part of CI: timings depend on the machine and its load; the target is <= 50 ms for 10^5
poses (<= 500 ns per pose, conversion included).
"""

import argparse
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import ikpath

ROOT = pathlib.Path(__file__).resolve().parents[2]


def rot_rpy(rpy):
    """R = Rz(yaw) Ry(pitch) Rx(roll) for (N, 3) [roll, pitch, yaw] -> (N, 3, 3)."""
    r, p, y = rpy[:, 0], rpy[:, 1], rpy[:, 2]
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    m = np.empty((len(rpy), 3, 3))
    m[:, 0, 0] = cy * cp
    m[:, 0, 1] = cy * sp * sr - sy * cr
    m[:, 0, 2] = cy * sp * cr + sy * sr
    m[:, 1, 0] = sy * cp
    m[:, 1, 1] = sy * sp * sr + cy * cr
    m[:, 1, 2] = sy * sp * cr - cy * sr
    m[:, 2, 0] = -sp
    m[:, 2, 1] = cp * sr
    m[:, 2, 2] = cp * cr
    return m


def wrap(a):
    return np.pi - np.mod(np.pi - a, 2 * np.pi)


def numpy_ik(rows, dh):
    """All eight branches of every [x, y, z, roll, pitch, yaw] row, (N, 8, 6) with NaN rows where a
    branch is out of reach, in ikpath's branch order (1, 2, 3, 4 = front-above, front-below,
    rear-above, rear-below; then their wrist flips). For arms of the AKB-IRV1's class: alpha =
    (pi/2, 0, pi/2, -pi/2, pi/2, 0), a4 = a5 = a6 = 0, d2 = d3 = d5 = 0, zero offsets."""
    a1, a2, a3 = dh[0, 0], dh[1, 0], dh[2, 0]
    d1, d4, d6 = dh[0, 2], dh[3, 2], dh[5, 2]
    n = len(rows)
    r06 = rot_rpy(rows[:, 3:])
    c = rows[:, :3] - d6 * r06[:, :, 2]  # wrist centre
    length = np.hypot(a3, d4)  # virtual forearm
    phi = np.arctan2(d4, a3)
    rho = np.hypot(c[:, 0], c[:, 1])
    base = np.arctan2(c[:, 1], c[:, 0])
    s = c[:, 2] - d1
    out = np.full((n, 8, 6), np.nan)
    # (shoulder sign, elbow sign of beta) per arm branch, in ikpath's order.
    for k, (rear, beta_sign) in enumerate([(0, -1), (0, 1), (1, 1), (1, -1)]):
        q1 = base + np.pi * rear
        r = (-rho if rear else rho) - a1
        cos_b = (r * r + s * s - a2 * a2 - length * length) / (2 * a2 * length)
        ok = np.abs(cos_b) <= 1
        beta = beta_sign * np.arccos(np.clip(cos_b, -1, 1))
        q2 = np.arctan2(s, r) - np.arctan2(length * np.sin(beta), a2 + length * np.cos(beta))
        q3 = beta + phi
        # R03 = Rz(q1) Rx(pi/2) Rz(q2 + q3) Rx(pi/2); R36 = R03^T R06.
        c1, s1, c23, s23 = np.cos(q1), np.sin(q1), np.cos(q2 + q3), np.sin(q2 + q3)
        r03 = np.empty((n, 3, 3))
        r03[:, 0, 0] = c1 * c23
        r03[:, 0, 1] = s1
        r03[:, 0, 2] = c1 * s23
        r03[:, 1, 0] = s1 * c23
        r03[:, 1, 1] = -c1
        r03[:, 1, 2] = s1 * s23
        r03[:, 2, 0] = s23
        r03[:, 2, 1] = 0.0
        r03[:, 2, 2] = -c23
        r36 = np.einsum("nji,njk->nik", r03, r06)
        q5 = np.arctan2(np.hypot(r36[:, 0, 2], r36[:, 1, 2]), r36[:, 2, 2])
        q4 = np.arctan2(r36[:, 1, 2], r36[:, 0, 2])
        q6 = np.arctan2(r36[:, 2, 1], -r36[:, 2, 0])
        arm = np.stack([wrap(q1), wrap(q2), wrap(q3)], axis=1)
        noflip = np.concatenate([arm, np.stack([q4, q5, q6], axis=1)], axis=1)
        flip = np.concatenate([arm, np.stack([wrap(q4 + np.pi), -q5, wrap(q6 + np.pi)], axis=1)], axis=1)
        out[ok, k] = noflip[ok]
        out[ok, k + 4] = flip[ok]
    return out


def timed(f, repeats):
    """Median wall time and median thread CPU time of `f` over `repeats` calls after one warm-up
    call (the first call also pays for first-touch page faults of the fresh output array). The
    CPU time of the calling thread is the figure to compare on a shared machine: ikpath computes
    on the calling thread with the GIL released, numpy on it too."""
    f()
    wall, cpu = [], []
    for _ in range(repeats):
        w, c = time.perf_counter(), time.thread_time()
        f()
        cpu.append(time.thread_time() - c)
        wall.append(time.perf_counter() - w)
    return float(np.median(wall)), float(np.median(cpu))


def worst_fk_residual(robot, rows, sols):
    want = np.zeros((len(rows), 4, 4))
    want[:, :3, :3] = rot_rpy(rows[:, 3:])
    want[:, :3, 3] = rows[:, :3]
    want[:, 3, 3] = 1
    worst = 0.0
    for b in range(8):
        ok = ~np.isnan(sols[:, b, 0])
        if ok.any():
            worst = max(worst, float(np.abs(ikpath.fk(robot, sols[ok, b]) - want[ok]).max()))
    return worst


def time_pip_install():
    with tempfile.TemporaryDirectory() as d:
        venv = pathlib.Path(d) / "venv"
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        t = time.perf_counter()
        subprocess.run([str(venv / "bin" / "pip"), "install", "--quiet", str(ROOT / "python")], check=True)
        elapsed = time.perf_counter() - t
        subprocess.run([str(venv / "bin" / "python"), "-c", "import ikpath; ikpath.ik('akb-irv1', [[0.5, 0, 0.6, 0, 0, 0]])"],
                       check=True)
    return elapsed


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--poses", type=int, default=100_000)
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--seed", type=int, default=0x1C9A7E55)
    ap.add_argument("--pip", action="store_true", help="also time pip install ./python in a fresh venv")
    args = ap.parse_args()

    robot = ikpath.Robot("akb-irv1")
    rng = np.random.default_rng(args.seed)
    hi = np.array([np.pi, 5 * np.pi / 6, 5 * np.pi / 6, np.pi, 5 * np.pi / 6, np.pi])
    q = rng.uniform(-hi, hi, size=(args.poses, 6))
    matrices = ikpath.fk(robot, q)
    rows = np.empty((args.poses, 6))
    rows[:, :3] = matrices[:, :3, 3]
    r = matrices[:, :3, :3]
    rows[:, 3] = np.arctan2(r[:, 2, 1], r[:, 2, 2])
    rows[:, 4] = np.arctan2(-r[:, 2, 0], np.hypot(r[:, 2, 1], r[:, 2, 2]))
    rows[:, 5] = np.arctan2(r[:, 1, 0], r[:, 0, 0])
    # A tenth of the poses out of reach, as a path through a workspace edge would have.
    far = rng.random(args.poses) < 0.1
    rows[far, :3] *= 3

    dh = robot.dh
    assert dh is not None  # the AKB-IRV1 is given by DH rows
    ours = ikpath.ik(robot, rows)
    theirs = numpy_ik(rows, dh)
    both = ~np.isnan(ours[:, :, 0]) & ~np.isnan(theirs[:, :, 0])
    agree = np.array_equal(np.isnan(ours[:, :, 0]), np.isnan(theirs[:, :, 0]))
    diff = float(np.abs(wrap(ours[both] - theirs[both])).max()) if both.any() else float("nan")
    print(f"poses {args.poses} (seed {args.seed:#x}), solutions per solver: ikpath {int((~np.isnan(ours[:, :, 0])).sum())}, "
          f"numpy {int((~np.isnan(theirs[:, :, 0])).sum())}, same reachable branches: {agree}")
    print(f"witness: worst FK residual ikpath {worst_fk_residual(robot, rows, ours):.1e}, "
          f"numpy {worst_fk_residual(robot, rows, theirs):.1e}; max |ikpath - numpy| {diff:.1e} rad")

    rows_wall, rows_cpu = timed(lambda: ikpath.ik(robot, rows), args.repeats)
    mat_wall, mat_cpu = timed(lambda: ikpath.ik(robot, matrices), args.repeats)
    np_wall, np_cpu = timed(lambda: numpy_ik(rows, dh), max(3, args.repeats // 3))
    n = args.poses
    print(f"{'solver (medians)':<34}{'CPU ms':>9}{'ns/pose':>9}{'wall ms':>10}")
    for name, wall, cpu in [("ikpath.ik, (N, 6) rows", rows_wall, rows_cpu),
                            ("ikpath.ik, (N, 4, 4) matrices", mat_wall, mat_cpu),
                            ("numpy-vectorised analytic IK", np_wall, np_cpu)]:
        print(f"{name:<34}{cpu * 1e3:>9.1f}{cpu / n * 1e9:>9.0f}{wall * 1e3:>10.1f}")
    per_1e5 = rows_cpu / n * 1e5
    print(f"ratio numpy / ikpath (thread CPU, rows): {np_cpu / rows_cpu:.1f}x (wall: {np_wall / rows_wall:.1f}x); "
          f"target <= 50 ms per 10^5 poses: {'met' if per_1e5 <= 0.050 else 'NOT met'} ({per_1e5 * 1e3:.1f} ms CPU)")
    if args.pip:
        print(f"pip install ./python in a fresh venv: {time_pip_install():.0f} s")


if __name__ == "__main__":
    main()
