"""ikpath.suite and ikpath.suite_rows: the rows of `ikpath run --db` locally, in any partition and
on a Dask LocalCluster of two worker processes (skipped when Dask is not installed), their totals
the report's, and clear errors."""

import csv
import sqlite3

import pytest

import ikpath
from ikpath._suite import COLUMNS, TIMINGS

# Executes its plans (executed seconds, the time plan) and stays small.
SUITE = """name = "py-suite"
description = "6 random paths"
limits = "survey"
candidates = "8"
criterion = "reconfiguration"
[path]
random = { seed = 31, count = 6, quick_count = 2, points = 40 }
[smoothing]
enabled = true
"""

BOOLEAN = {"planned", "solved", "verified"}


def results(rows):
    """The rows without their timings, as tuples in COLUMNS order."""
    return [tuple(r[c] for c in COLUMNS if c not in TIMINGS) for r in rows]


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    f = tmp_path_factory.mktemp("suite") / "py-suite.toml"
    f.write_text(SUITE)
    return f


@pytest.fixture(scope="module")
def local(scenario):
    return ikpath.suite_rows(scenario)


def test_local_rows_are_the_command_line_database_rows(cli, scenario, local, tmp_path):
    db, out = tmp_path / "results.sqlite", tmp_path / "run"
    r = cli.run("run", scenario, "--out", out, "--db", db, "--quiet")
    assert r.returncode == 0, r.stderr
    c = sqlite3.connect(db)
    cols = [c for c in COLUMNS if c not in TIMINGS and c != "suite"]
    query = f"SELECT e.name, {', '.join('r.' + k for k in cols)} FROM runs r JOIN experiments e ON r.experimentid = e.id ORDER BY r.seed, r.id"
    db_rows = [
        {"suite": row[0], **{k: (None if v is None else bool(v)) if k in BOOLEAN else v for k, v in zip(cols, row[1:])}}
        for row in c.execute(query)
    ]
    assert len(local["rows"]) == 6 * 5  # four strategies and the time plan per path
    assert results(local["rows"]) == [tuple(r[c] for c in COLUMNS if c not in TIMINGS) for r in db_rows]
    # the totals are the report's rows section
    with open(out / "data" / "suite-rows-totals.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert [t["plan"] for t in table] == [t["strategy"] for t in local["totals"]]
    for row, t in zip(table, local["totals"]):
        assert int(row["paths"]) == t["paths"] == 6
        assert (int(row["planned"]), int(row["uncovered points"]), int(row["label switches"])) == (
            t["planned"], t["uncovered"], t["label_switches"])
        assert row["joint travel (rad)"] == f"{t['joint_travel']:.3f}"
        assert row["executed (s)"] == f"{t['executed_seconds']:.3f}"


@pytest.mark.parametrize("partitions", [2, 3, 6])
def test_any_partition_gives_the_same_rows(scenario, local, partitions):
    assert results(ikpath.suite_rows(scenario, partitions=partitions)["rows"]) == results(local["rows"])


def test_built_in_suites_by_name_and_quick():
    r = ikpath.suite_rows("random-tables-c8", quick=True, partitions=2)
    assert r["name"] == "random-tables-c8"
    assert sorted({x["seed"] for x in r["rows"]}) == list(range(5000, 5005))


def test_errors_name_what_is_wrong(scenario, tmp_path):
    single = tmp_path / "single.toml"
    single.write_text('name = "single"\nlimits = "survey"\n[path]\nexperiment = 1\npoints = 20\n')
    with pytest.raises(ValueError, match="scenario single has one path, not a suite"):
        ikpath.suite_rows(single)
    with pytest.raises(ValueError, match="suite py-suite has 6 paths, so at most 6 parts"):
        ikpath.suite_rows(scenario, partitions=7)
    with pytest.raises(ValueError, match="partitions = 0"):
        ikpath.suite_rows(scenario, partitions=0)
    with pytest.raises(ValueError, match="no such scenario file"):
        ikpath.suite_rows(tmp_path / "missing.toml")
    part = ikpath._ikpath._suite_part(SUITE, str(scenario), 1, 2)
    with pytest.raises(ValueError, match="shard 2/2 missing"):
        ikpath._ikpath._suite_merge([part])
    with pytest.raises(ValueError, match="shard 1/2 is given twice"):
        ikpath._ikpath._suite_merge([part, part])


def test_suite_is_a_data_frame_of_the_rows(scenario, local):
    pd = pytest.importorskip("pandas", reason="ikpath.suite needs pandas (pip install './python[dask]')")
    frame = ikpath.suite(scenario)
    assert list(frame.columns) == COLUMNS and len(frame) == len(local["rows"])
    assert frame.attrs["suite"] == "py-suite" and frame.attrs["totals"] == local["totals"]
    expected = pd.DataFrame.from_records(local["rows"], columns=COLUMNS).drop(columns=TIMINGS)
    pd.testing.assert_frame_equal(frame.drop(columns=TIMINGS), expected)


@pytest.fixture(scope="module")
def dask_client():
    distributed = pytest.importorskip("distributed", reason="Dask is optional: pip install './python[dask]'")
    pytest.importorskip("pandas")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        yield client


def test_dask_rows_equal_the_local_rows_row_for_row(dask_client, scenario, local):
    pd = pytest.importorskip("pandas")
    frame = ikpath.suite(scenario, client=dask_client)  # default: 4 parts per worker thread, at most 6
    expected = pd.DataFrame.from_records(local["rows"], columns=COLUMNS)
    pd.testing.assert_frame_equal(frame.drop(columns=TIMINGS), expected.drop(columns=TIMINGS))
    assert frame.attrs["totals"] == local["totals"]
    two = ikpath.suite_rows(scenario, client=dask_client, partitions=2)
    assert results(two["rows"]) == results(local["rows"])
