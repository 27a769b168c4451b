#!/usr/bin/env python3
"""Peer of benches/timing.rs: the `toppra` package (TOPP-RA, Pham and Pham 2018) on the same segment.

Reads the waypoints and limits that `cargo bench --bench timing` writes (target/timing_segment.json),
builds toppra's cubic spline through them in joint-space chord length (the parameter ikpath's joint
path uses; not-a-knot ends), and times TOPP-RA with joint velocity and acceleration constraints on a
uniform grid of 1000 intervals (toppra has no tool-speed constraint; ikpath's figure with the tool cap
is the comparable workload, and its velocity + acceleration duration is printed by the bench).

Run right after the bench, in the same shell: python3 benches/toppra_peer.py target/timing_segment.json
(toppra installed with pip, e.g. in a venv). Prints the median wall and CPU time per call of
compute_parameterization (the TOPP-RA passes) and of compute_trajectory (plus building the timed
trajectory), and the duration found.
"""
import json
import statistics
import sys
import time

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint


def main() -> None:
    path_file = sys.argv[1] if len(sys.argv) > 1 else "target/timing_segment.json"
    with open(path_file) as f:
        seg = json.load(f)
    q = np.array(seg["joints"], dtype=float)
    vel = np.array(seg["velocity"], dtype=float)
    acc = np.array(seg["acceleration"], dtype=float)
    ss = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))])
    path = ta.SplineInterpolator(ss, q)
    grid = np.linspace(0.0, ss[-1], 1001)
    cons = [constraint.JointVelocityConstraint(vel), constraint.JointAccelerationConstraint(acc)]

    def run(full: bool):
        inst = algo.TOPPRA(cons, path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
        if full:
            return inst.compute_trajectory(0, 0)
        return inst.compute_parameterization(0, 0)

    traj = run(True)
    print(f"toppra {len(q)} waypoints, {len(grid) - 1} grid intervals: duration {traj.duration:.4f} s")
    for name, full in [("compute_parameterization", False), ("compute_trajectory", True)]:
        run(full)
        walls, cpus = [], []
        for _ in range(30):
            w0, c0 = time.perf_counter(), time.thread_time()
            run(full)
            walls.append(time.perf_counter() - w0)
            cpus.append(time.thread_time() - c0)
        print(
            f"toppra {name}: {statistics.median(cpus) * 1e3:.3f} ms CPU, "
            f"{statistics.median(walls) * 1e3:.3f} ms wall per call (median of 30)"
        )


if __name__ == "__main__":
    main()
