//! Python values as the library's names: limit sets, strategies, criteria, candidate sets and
//! branch labels as on the command line and in JSON (`"survey"`, `"exact"`, `"reconfiguration"`,
//! `8`), parsed by the library's own `FromStr` or serde names, so the accepted spellings are the
//! CLI's; counts as non-negative integers.

use pyo3::prelude::*;

use ikpath::candidates::CandidateSet;
use ikpath::plan::Criterion;
use ikpath::plan::StrategyKind;
use ikpath::{kinematics::Branch, robot::LimitSet, Error};

use crate::boundary::value_error;

/// `value` parsed by the library's serde name for `T` (the names of the JSON outputs and of the
/// command-line flags); an error names `field`.
fn by_serde_name<T: serde::de::DeserializeOwned>(field: &str, value: &str) -> PyResult<T> {
    serde_json::from_value(serde_json::Value::String(value.to_string()))
        .map_err(|e| value_error(Error::invalid_setting(field, value, e.to_string())))
}

/// A limit set: `"none"`, `"survey"`, `"table1"` (alias `"robot"`).
pub fn limit_set(value: &str) -> PyResult<LimitSet> {
    value.parse().map_err(value_error)
}

/// A strategy: `"paper"`, `"exact"`, `"fixed"`, `"nearest"`.
pub fn strategy(value: &str) -> PyResult<StrategyKind> {
    by_serde_name("strategy", value)
}

/// A criterion: `"label"` or `"reconfiguration"`.
pub fn criterion(value: &str) -> PyResult<Criterion> {
    by_serde_name("criterion", value)
}

/// A candidate set: `4` (the paper's configurations) or `8` (all branches with their 2pi copies).
pub fn candidates(value: i64) -> PyResult<CandidateSet> {
    by_serde_name("candidates", &value.to_string())
}

/// A branch label, `"1"`..`"4"`, `"1f"`..`"4f"`.
pub fn label(field: &str, value: &str) -> PyResult<Branch> {
    Branch::from_label(value).ok_or_else(|| {
        value_error(Error::invalid_setting(
            field,
            value,
            "expected a branch label 1..4 or 1f..4f",
        ))
    })
}

/// A non-negative Python integer as a count, an error naming `field` otherwise.
pub fn count(field: &str, value: i64) -> PyResult<usize> {
    usize::try_from(value)
        .map_err(|_| value_error(Error::invalid_setting(field, value, "must be a non-negative integer")))
}
