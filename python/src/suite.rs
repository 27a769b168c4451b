//! The Rust half of `ikpath.suite` (`python/ikpath/suite.py`): a suite scenario's seed range, one
//! part of it run into serde bytes (what a Dask task returns), and the parts merged into rows and
//! totals ([`ikpath::report::`], [`ikpath::report::`]). Workers receive the scenario's
//! text and rebuild every Rust object from it.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use ikpath::report::Scenario;
use ikpath::report::{merge, run_part, PartSettings, SuitePart};
use ikpath::report::{scenario_text, SuiteSpec};
use ikpath::report::{suite_rows, totals};
use ikpath::survey::Shard;
use ikpath::Error;

use crate::boundary::{guard, value_error};
use crate::convert::to_python;

/// `(file, text)` of a scenario named as `ikpath run` names it (a file or a built-in name).
#[pyfunction]
pub fn _scenario_text(scenario: PathBuf) -> PyResult<(String, String)> {
    guard(|| {
        let (file, text) = scenario_text(&scenario).map_err(value_error)?;
        Ok((file.display().to_string(), text))
    })
}

/// The suite of a scenario's text: `{"name", "paths", "seed", "points"}`.
#[pyfunction]
#[pyo3(signature = (text, file, quick = false))]
pub fn _suite_info<'py>(py: Python<'py>, text: &str, file: &str, quick: bool) -> PyResult<Bound<'py, PyDict>> {
    guard(|| {
        let s = Scenario::from_toml_str(text, file.as_ref()).map_err(value_error)?;
        let spec = SuiteSpec::of(&s, quick).ok_or_else(|| {
            value_error(Error::InputFile {
                path: file.to_string(),
                message: format!("scenario {} has one path, not a suite", s.name),
            })
        })?;
        let d = PyDict::new(py);
        d.set_item("name", &s.name)?;
        d.set_item("paths", spec.count)?;
        d.set_item("seed", spec.seed)?;
        d.set_item("points", spec.points)?;
        Ok(d)
    })
}

/// Part `shard` of `shards` of the suite of the scenario `text`, its result as bytes (the part
/// file's JSON). `threads`: the size of the thread pool it runs on (`None`: the process's rayon
/// pool, every core). Runs without the interpreter lock.
#[pyfunction]
#[pyo3(signature = (text, file, shard, shards, quick = false, threads = None))]
pub fn _suite_part<'py>(
    py: Python<'py>,
    text: &str,
    file: &str,
    shard: u64,
    shards: u64,
    quick: bool,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyBytes>> {
    guard(|| {
        let settings = PartSettings {
            shard: Shard {
                index: shard,
                count: shards,
            },
            quick,
            tool_axis: None,
        };
        let json = py
            .detach(|| {
                let run = || run_part(text, file, &settings).and_then(|p| p.to_json());
                match threads {
                    None => run(),
                    Some(n) => rayon::ThreadPoolBuilder::new()
                        .num_threads(n.max(1))
                        .build()
                        .map_err(|e| Error::invalid_setting("threads", n, e.to_string()))?
                        .install(run),
                }
            })
            .map_err(value_error)?;
        Ok(PyBytes::new(py, json.as_bytes()))
    })
}

/// Merges the parts (bytes of [`_suite_part`], every shard once) into
/// `{"name", "rows": [dict per path and plan], "totals": [dict per plan]}`.
#[pyfunction]
pub fn _suite_merge<'py>(py: Python<'py>, parts: Vec<Vec<u8>>) -> PyResult<Bound<'py, PyDict>> {
    guard(|| {
        let (scenario, rows) = py
            .detach(|| {
                let parts = parts
                    .iter()
                    .enumerate()
                    .map(|(i, bytes)| {
                        let name = format!("part {}", i + 1);
                        let text = std::str::from_utf8(bytes).map_err(|e| Error::InputFile {
                            path: name.clone(),
                            message: e.to_string(),
                        })?;
                        Ok((name.clone(), SuitePart::from_json(text, &name)?))
                    })
                    .collect::<ikpath::Result<Vec<_>>>()?;
                let whole = merge(&parts)?;
                let scenario = whole.scenario()?;
                let Ok(r) = whole.into_result() else {
                    return Err(Error::invalid_setting("parts", "", "the merged suite does not load"));
                };
                let ikpath::report::Outcome::Suite(s) = &r.outcome else {
                    return Err(Error::invalid_setting("parts", "", "not a suite"));
                };
                Ok((scenario.name.clone(), suite_rows(&scenario, s)))
            })
            .map_err(value_error)?;
        let d = PyDict::new(py);
        d.set_item("name", scenario)?;
        d.set_item("totals", to_python(py, &totals(&rows))?)?;
        d.set_item("rows", to_python(py, &rows)?)?;
        Ok(d)
    })
}
