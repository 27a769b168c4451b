//! The arguments every function shares: the robot (an `ikpath.Robot`, a preset name or a robot
//! file) and the planning keywords, as the library's option types (their names parsed in
//! `names.rs`).

use std::path::PathBuf;

use pyo3::prelude::*;

use ikpath::path::ToolAxis;
use ikpath::plan::StrategyOptions;
use ikpath::plan::Timing;
use ikpath::{plan::PlanOptions, robot::Robot, Error};

use crate::boundary::value_error;
use crate::names::{candidates, criterion, label, limit_set, strategy};
use crate::robot::PyRobot;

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

    /// A configuration given as six joint values (radians) or the name of a `group_state` of the
    /// robot's SRDF (`Robot(..., srdf=)`), for the keyword `what`.
    pub fn configuration(
        &self,
        obj: &Bound<'py, PyAny>,
        what: &str,
        value: &Bound<'py, PyAny>,
    ) -> PyResult<ikpath::robot::Joints> {
        let (origin, files) = match self {
            RobotArg::Object(r) => (r.get().origin.clone(), r.get().files.clone()),
            RobotArg::Loaded(_) => (obj.extract::<PathBuf>()?, Default::default()),
        };
        let words: Vec<String> = match value.extract::<String>() {
            Ok(name) => vec![name],
            Err(_) => {
                let q: Vec<f64> = value.extract().map_err(|_| {
                    pyo3::exceptions::PyTypeError::new_err(format!(
                        "{what}: expected six joint values (radians) or the name of a group_state of the robot's SRDF"
                    ))
                })?;
                q.iter().map(|v| v.to_string()).collect()
            }
        };
        let words: Vec<&str> = words.iter().map(String::as_str).collect();
        let cell = crate::robot::load_cell(&origin, &files, None)?;
        cell.configuration(what, &words, |v| v).map_err(value_error)
    }

    /// The collision checker of the robot in `scene` (`None` without a scene): the robot's geometry
    /// from the files it was loaded with ([`crate::robot::load_cell`]).
    pub fn checker(
        &self,
        obj: &Bound<'py, PyAny>,
        scene: Option<&std::path::Path>,
    ) -> PyResult<Option<std::sync::Arc<ikpath::collision::Checker>>> {
        let Some(scene) = scene else { return Ok(None) };
        let (origin, files) = match self {
            RobotArg::Object(r) => (r.get().origin.clone(), r.get().files.clone()),
            RobotArg::Loaded(_) => (obj.extract::<PathBuf>()?, Default::default()),
        };
        Ok(crate::robot::load_cell(&origin, &files, Some(scene))?.shared_checker())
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
                return Err(value_error(Error::invalid_setting(
                    "tool_axis_range_deg",
                    format!("({lo}, {hi})"),
                    "a range needs tool_axis_step_deg (the sampling step)",
                )))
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
