"""Suites of seeded paths, locally or on a Dask cluster: ``suite`` and ``suite_rows``.

A suite scenario (a ``random`` or ``random_availability`` path source) numbers its paths by seed;
every path's result depends on the scenario and its seed alone. ``suite_rows`` runs the seed range
in ``partitions`` contiguous parts (the shards ``K/N`` of ``ikpath run --shard``), locally on every
core (one part after the other, each on the library's thread pool) or, given a
``dask.distributed.Client``, as one task per part on the cluster's workers (each task on one
thread; the workers receive the scenario's text and rebuild the Rust objects). The parts are merged
by the library, which refuses a missing or doubled part, and come back as one row per path and plan
(the rows of ``ikpath run --db``) with their totals: the same rows whatever the partition.

``suite`` returns the rows as a ``pandas.DataFrame`` (``pip install ./python[dask]`` brings pandas
and Dask); ``suite_rows`` needs neither.
"""

from __future__ import annotations

import importlib
import os
from typing import Any, Optional, Union

# The extension module, typed as Any: its private functions have no stubs.
_ikpath: Any = importlib.import_module("ikpath._ikpath")

_Scenario = Union[str, "os.PathLike[str]"]

#: The columns of a suite's rows, in order (``docs/conventions.md``, the results database).
COLUMNS = [
    "suite",
    "seed",
    "robot",
    "strategy",
    "criterion",
    "points",
    "uncoverable",
    "planned",
    "error",
    "solved",
    "uncovered",
    "label_switches",
    "jumps",
    "reconfigurations",
    "primary_count",
    "joint_travel",
    "model_seconds",
    "executed_seconds",
    "verified",
    "plan_time_s",
    "execute_time_s",
]

#: The two timing columns: they vary from run to run; every other column is a function of the
#: scenario and the seed.
TIMINGS = ["plan_time_s", "execute_time_s"]


def _part(text: str, file: str, shard: int, shards: int, quick: bool) -> bytes:
    """One Dask task: part ``shard`` of ``shards`` on one thread."""
    return _ikpath._suite_part(text, file, shard, shards, quick, 1)


def _workers_threads(client: Any) -> int:
    info = client.scheduler_info()
    workers = info.get("workers", {}) if isinstance(info, dict) else {}
    return max(1, sum(int(w.get("nthreads", 1)) for w in workers.values()))


def suite_rows(
    scenario: _Scenario,
    client: Optional[Any] = None,
    partitions: Optional[int] = None,
    *,
    quick: bool = False,
) -> dict[str, Any]:
    """Runs the suite ``scenario`` (a scenario file, or a built-in name as ``ikpath run`` takes it)
    and returns ``{"name", "rows", "totals"}``: one dict per path and plan (keys ``COLUMNS``), and
    per plan its totals over the paths (the report's rows section). ``partitions``: how many parts
    (default 1 locally, four per worker thread on a cluster, at most one per path)."""
    file, text = _ikpath._scenario_text(os.fspath(scenario))
    info = _ikpath._suite_info(text, file, quick)
    paths = int(info["paths"])
    if partitions is None:
        partitions = 1 if client is None else min(paths, 4 * _workers_threads(client))
    if isinstance(partitions, bool) or not isinstance(partitions, int) or partitions < 1:
        raise ValueError(f"partitions = {partitions!r}: give a whole number of parts, at least 1")
    if partitions > paths:
        raise ValueError(f"partitions = {partitions}: suite {info['name']} has {paths} paths, so at most {paths} parts")
    if client is None:
        parts = [_ikpath._suite_part(text, file, k, partitions, quick) for k in range(1, partitions + 1)]
    else:
        futures = client.map(
            _part,
            [text] * partitions,
            [file] * partitions,
            list(range(1, partitions + 1)),
            [partitions] * partitions,
            [quick] * partitions,
            pure=False,
        )
        parts = client.gather(futures)
    return dict(_ikpath._suite_merge(list(parts)))


def suite(
    scenario: _Scenario,
    client: Optional[Any] = None,
    partitions: Optional[int] = None,
    *,
    quick: bool = False,
) -> Any:
    """``suite_rows`` as a ``pandas.DataFrame``: one row per path and plan, columns ``COLUMNS``;
    ``DataFrame.attrs["totals"]`` holds the totals per plan and ``attrs["suite"]`` the suite's
    name. Needs pandas (``pip install ./python[dask]``)."""
    try:
        pd: Any = importlib.import_module("pandas")
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "ikpath.suite returns a pandas DataFrame: pip install './python[dask]' (or pandas), "
            "or call ikpath.suite_rows, which needs neither"
        ) from e
    result = suite_rows(scenario, client, partitions, quick=quick)
    frame = pd.DataFrame.from_records(result["rows"], columns=COLUMNS)
    frame.attrs["suite"] = result["name"]
    frame.attrs["totals"] = result["totals"]
    return frame
