"""Benchmark of a suite at scale: the same 10^4-path suite locally, on a Dask LocalCluster of one and
of two worker processes, and (with --shards) as 4 shards of the command line merged.

    python python/bench/bench_suite.py [--paths 10000] [--points 1000] [--shards]

The suite: random smooth paths on the AKB-IRV1, survey limits, 8 candidates, the reconfiguration
criterion, plans not executed (the planner's share of a suite). Prints each wall time and the
correctness witness next to it: whether the rows (timings aside) are those of the local run, row
for row; with --shards, whether the merged report equals one run's byte for byte (timings and
manifest aside) and the database the shards appended to holds the local rows. The target is a
speed-up of at least 1.8 of two workers over one on two otherwise idle cores.

Not part of CI: timings depend on the machine and its load (the load average is printed beside
each time). Needs the dask extra (pip install './python[dask]'); --shards needs the release binary
(cargo build --release).
"""

import argparse
import importlib
import os
import pathlib
import sqlite3
import subprocess
import tempfile
import time

import ikpath
from ikpath._suite import COLUMNS, TIMINGS

ROOT = pathlib.Path(__file__).resolve().parents[2]
BOOLEAN = {"planned", "solved", "verified"}


def key(rows):
    """The rows without their timings, booleans as booleans (SQLite stores them as 0 and 1)."""
    return [
        tuple((None if r[c] is None else bool(r[c])) if c in BOOLEAN else r[c] for c in COLUMNS if c not in TIMINGS)
        for r in rows
    ]


def timed(what, f):
    t = time.perf_counter()
    out = f()
    dt = time.perf_counter() - t
    print(f"{what}: {dt:.1f} s (load average {os.getloadavg()[0]:.1f})", flush=True)
    return out, dt


def shards(scenario: pathlib.Path, work: pathlib.Path, local) -> None:
    binary = ROOT / "target" / "release" / "ikpath"
    db = work / "shards.sqlite"

    def run(*args):
        subprocess.run([str(binary), *map(str, args), "--quiet"], check=True)

    def all_shards():
        for k in range(1, 5):
            run("run", scenario, "--shard", f"{k}/4", "--out", work / f"shard{k}", "--db", db)
        run("merge", *(work / f"shard{k}" for k in range(1, 5)), "--out", work / "merged")

    timed("4 shards + merge (command line)", all_shards)
    timed("one run (command line)", lambda: run("run", scenario, "--out", work / "whole"))
    same = subprocess.run(
        ["diff", "-r", "-q", "-x", "timings.*", "-x", "ikpath-manifest.json", work / "whole", work / "merged"]
    ).returncode == 0
    print(f"  merged report == one run's, byte for byte (timings and manifest aside): {same}")
    cols = [c for c in COLUMNS if c not in TIMINGS and c != "suite"]
    c = sqlite3.connect(db)
    rows = [
        {"suite": row[0], **dict(zip(cols, row[1:]))}
        for row in c.execute(
            f"SELECT e.name, {', '.join('r.' + k for k in cols)} FROM runs r JOIN experiments e "
            "ON r.experimentid = e.id ORDER BY r.seed, r.id"
        )
    ]
    print(f"  the shards' database holds the local rows: {key(rows) == key(local)}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--paths", type=int, default=10_000)
    p.add_argument("--points", type=int, default=1000)
    p.add_argument("--partitions", type=int, default=16, help="parts on the cluster")
    p.add_argument("--shards", action="store_true", help="also 4 shards of the command line, merged")
    a = p.parse_args()
    from dask.distributed import Client, LocalCluster

    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp)
        scenario = work / "bench-suite.toml"
        scenario.write_text(
            f'name = "bench-suite"\ndescription = "{a.paths} random paths"\nlimits = "survey"\n'
            f'candidates = "8"\ncriterion = "reconfiguration"\n[path]\n'
            f"random = {{ seed = 100000, count = {a.paths}, points = {a.points} }}\n"
            "[smoothing]\nenabled = false\n"
        )
        local, _ = timed(f"local, every core ({a.paths} paths)", lambda: ikpath.suite_rows(scenario)["rows"])
        times = {}
        for n in (1, 2):
            with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
                with Client(cluster) as client:
                    # the workers started and ikpath imported in each before the clock starts: the
                    # figure is the suite's, not the cluster's start-up
                    client.run(lambda: importlib.import_module("ikpath") and None)
                    rows, times[n] = timed(
                        f"Dask, {n} worker process(es), {a.partitions} parts",
                        lambda: ikpath.suite_rows(scenario, client=client, partitions=a.partitions)["rows"],
                    )
                    print(f"  the local rows, row for row: {key(rows) == key(local)}")
        print(f"speed-up of 2 workers over 1: {times[1] / times[2]:.2f}")
        if a.shards:
            shards(scenario, work, local)


if __name__ == "__main__":
    main()
