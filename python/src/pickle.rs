//! Unpickling `Robot`, `Plan` and `Trajectory` (so they go to a `multiprocessing` pool or a Dask
//! worker): each pickles as `(function, (state,))` (`__reduce__`, the states in
//! [`crate::state`]): a robot its every field ([`ikpath::robot::RobotRecord`]); a plan its robot,
//! path and options; a trajectory those and its trajectory settings. The functions here validate
//! the robot as every robot is and make the plan and the trajectory again: planning and timing
//! are deterministic, so the copy equals the original bit for bit.

use pyo3::prelude::*;
use serde::Deserialize;

use ikpath::execute::Source;
use ikpath::robot::Robot;
use ikpath::robot::RobotRecord;
use ikpath::trajectory::{BlendSettings, Settings};

use crate::boundary::{guard, input_error, value_error};
use crate::plan::{make_plan, PyPlan};
use crate::robot::PyRobot;
use crate::smooth::{execute_trajectory, PyTrajectory};
use crate::state::{PlanState, TrajectoryState};

fn decode<T: for<'de> Deserialize<'de>>(what: &str, state: &[u8]) -> PyResult<T> {
    let text = std::str::from_utf8(state).map_err(|e| input_error(what, e))?;
    toml::from_str(text).map_err(|e| input_error(what, e.message()))
}

fn robot_of(record: RobotRecord) -> PyResult<Robot> {
    Robot::from_record(record).map_err(value_error)
}

/// Unpickles a `Robot`.
#[pyfunction]
pub fn _robot_from_state(state: &[u8]) -> PyResult<PyRobot> {
    guard(|| {
        let robot = robot_of(decode("Robot state", state)?)?;
        // an unpickled robot carries its numbers, not its files: a scene= with it uses the
        // approximate model unless it is loaded again from its files
        Ok(PyRobot {
            origin: std::path::PathBuf::from(robot.name()),
            files: Default::default(),
            robot,
        })
    })
}

fn plan_of(py: Python<'_>, s: PlanState) -> PyResult<PyPlan> {
    let robot = robot_of(s.robot)?;
    let path = s.path.path().map_err(value_error)?;
    s.options.validate().map_err(value_error)?;
    make_plan(py, &robot, path, s.options, None)
}

/// Unpickles a `Plan`: makes it again.
#[pyfunction]
pub fn _plan_from_state(py: Python<'_>, state: &[u8]) -> PyResult<PyPlan> {
    guard(|| plan_of(py, decode("Plan state", state)?))
}

/// Unpickles a `Trajectory`: makes it again.
#[pyfunction]
pub fn _trajectory_from_state(py: Python<'_>, state: &[u8]) -> PyResult<PyTrajectory> {
    guard(|| {
        let s: TrajectoryState = decode("Trajectory state", state)?;
        let settings = Settings {
            speed: s.speed,
            rate: s.rate,
            blend: BlendSettings {
                enabled: s.blend,
                ..Default::default()
            },
            detour: ikpath::detour::DetourSettings {
                budget_ms: s.detour_budget_ms,
                ..Default::default()
            },
            ends: ikpath::trajectory::Ends {
                start: s.start,
                approach: s.approach,
                retreat: s.retreat,
                home: s.home,
            },
            ..Settings::default()
        };
        settings.validate().map_err(value_error)?;
        let (source, plan) = if s.from_plan {
            let p = plan_of(py, s.plan.clone())?;
            (Source::plan(p.plan.clone()), Some(p))
        } else {
            (Source::strategy(s.plan.options.strategy), None)
        };
        let robot = robot_of(s.plan.robot)?;
        let path = match &plan {
            Some(p) => p.path.clone(),
            None => s.plan.path.path().map_err(value_error)?,
        };
        s.plan.options.validate().map_err(value_error)?;
        execute_trajectory(py, &robot, &path, &s.plan.options, source, s.from_plan, &settings, None)
    })
}
