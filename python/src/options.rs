//! Python arguments as the library's option types: names as on the command line and in JSON
//! (`"survey"`, `"exact"`, `"reconfiguration"`, `8`), parsed by the library's own `FromStr` or
//! serde names, so the accepted spellings are the CLI's.

use std::path::PathBuf;

use pyo3::prelude::*;

use ikpath::candidates::CandidateSet;
use ikpath::plan::registry::{StrategyKind, StrategyOptions};
use ikpath::plan::Criterion;
use ikpath::timing::Timing;
use ikpath::tool_axis::ToolAxis;
use ikpath::{Branch, Error, LimitSet, PlanOptions, Robot};

use crate::boundary::value_error;
use crate::robot::PyRobot;

/// `value` parsed by the library's serde name for `T` (the names of the JSON outputs and of the
/// command-line flags); an error names `field`.
fn by_serde_name<T: serde::de::DeserializeOwned>(field: &str, value: &str) -> PyResult<T> {
    serde_json::from_value(serde_json::Value::String(value.to_string())).map_err(|e| {
        value_error(Error::InvalidSetting {
            field: field.into(),
            value: value.into(),
            reason: e.to_string(),
        })
    })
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
        value_error(Error::InvalidSetting {
            field: field.into(),
            value: value.into(),
            reason: "expected a branch label 1..4 or 1f..4f".into(),
        })
    })
}

/// A non-negative Python integer as a count, an error naming `field` otherwise.
pub fn count(field: &str, value: i64) -> PyResult<usize> {
    usize::try_from(value).map_err(|_| {
        value_error(Error::InvalidSetting {
            field: field.into(),
            value: value.to_string(),
            reason: "must be a non-negative integer".into(),
        })
    })
}

/// The robot argument of every function: a [`PyRobot`], or a preset name or robot file as
/// `ikpath.Robot` takes it.
pub enum RobotArg<'py> {
    /// A `Robot` object.
    Object(Bound<'py, PyRobot>),
    /// Loaded from a name or file.
    Loaded(Box<Robot>),
}

impl<'py> RobotArg<'py> {
    /// Extracts the argument.
    pub fn from_py(obj: &Bound<'py, PyAny>) -> PyResult<RobotArg<'py>> {
        if let Ok(r) = obj.cast::<PyRobot>() {
            return Ok(RobotArg::Object(r.clone()));
        }
        let name: PathBuf = obj.extract().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(
                "robot: expected an ikpath.Robot, a preset name or a robot file path",
            )
        })?;
        Ok(RobotArg::Loaded(Box::new(crate::robot::load(&name)?)))
    }

    /// The robot.
    pub fn get(&self) -> &Robot {
        match self {
            RobotArg::Object(r) => &r.get().robot,
            RobotArg::Loaded(r) => r,
        }
    }
}

/// The planning keyword arguments shared by `plan`, `compare` and `smooth`.
pub struct PlanArgs<'a> {
    pub criterion: &'a str,
    pub limits: &'a str,
    pub candidates: i64,
    pub fixed: &'a str,
    pub home: Option<[f64; 6]>,
    pub weights: Option<[f64; 6]>,
    pub tool_speed: Option<f64>,
    pub tool_axis_step_deg: Option<f64>,
    pub tool_axis_range_deg: Option<[f64; 2]>,
}

impl PlanArgs<'_> {
    /// The library's options for `strategy` (the library validates every number).
    pub fn options(&self, strategy_name: &str) -> PyResult<PlanOptions> {
        let defaults = PlanOptions::default();
        let timing = Timing {
            tool_speed: self.tool_speed.unwrap_or(defaults.timing.tool_speed),
        };
        let tool_axis = match (self.tool_axis_step_deg, self.tool_axis_range_deg) {
            (None, None) => None,
            (Some(step_deg), range_deg) => Some(ToolAxis { step_deg, range_deg }),
            (None, Some([lo, hi])) => {
                return Err(value_error(Error::InvalidSetting {
                    field: "tool_axis_range_deg".into(),
                    value: format!("({lo}, {hi})"),
                    reason: "a range needs tool_axis_step_deg (the sampling step)".into(),
                }))
            }
        };
        let options = PlanOptions {
            strategy: strategy(strategy_name)?,
            criterion: criterion(self.criterion)?,
            limits: limit_set(self.limits)?,
            candidates: candidates(self.candidates)?,
            timing,
            weights: self.weights.unwrap_or(defaults.weights),
            strategy_options: StrategyOptions {
                fixed: label("fixed", self.fixed)?,
                home: self.home.unwrap_or(defaults.strategy_options.home),
            },
            tool_axis,
            executed_selection: defaults.executed_selection,
        };
        options.validate().map_err(value_error)?;
        Ok(options)
    }
}
