//! The pickled states of `Robot`, `Plan` and `Trajectory`: serde bytes (TOML, which writes every
//! float in its shortest round-trip form and keeps infinite limits) of what made each object, and
//! the `__reduce__` value that names the function making it again ([`crate::pickle`]).

use pyo3::prelude::*;
use pyo3::types::PyBytes;
use serde::{Deserialize, Serialize};

use ikpath::path::ToolAxis;
use ikpath::path::ToolPath;
use ikpath::robot::{FrameRecord, RobotRecord};
use ikpath::trajectory::Settings;
use ikpath::{plan::PlanOptions, robot::Robot};

use crate::boundary::input_error;

/// A path as plain data: its name, every pose bit for bit, its tool-axis declaration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathState {
    pub name: String,
    pub poses: Vec<FrameRecord>,
    pub tool_axis: Option<ToolAxis>,
}

impl PathState {
    pub fn of(path: &ToolPath) -> PathState {
        PathState {
            name: path.name().to_string(),
            poses: path.poses().iter().map(FrameRecord::of).collect(),
            tool_axis: path.tool_axis(),
        }
    }

    pub fn path(&self) -> ikpath::Result<ToolPath> {
        let poses = self
            .poses
            .iter()
            .map(FrameRecord::pose)
            .collect::<ikpath::Result<Vec<_>>>()?;
        ToolPath::new(&self.name, poses)?.with_tool_axis(self.tool_axis)
    }
}

/// What a `Plan` is made from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanState {
    pub robot: RobotRecord,
    pub path: PathState,
    pub options: PlanOptions,
}

impl PlanState {
    /// The state of a plan made of `path` with `options`.
    pub fn new(robot: &Robot, path: &ToolPath, options: &PlanOptions) -> PlanState {
        PlanState {
            robot: robot.to_record(),
            path: PathState::of(path),
            options: options.clone(),
        }
    }
}

/// What a `Trajectory` is made from: the plan's state; whether it executed a `Plan` (made with
/// these options) or planned the poses itself; the trajectory settings `smooth` takes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryState {
    pub plan: PlanState,
    pub from_plan: bool,
    pub speed: f64,
    pub rate: f64,
    pub blend: bool,
    #[serde(default)]
    pub start: Option<[f64; 6]>,
    #[serde(default)]
    pub approach: Option<f64>,
    #[serde(default)]
    pub retreat: Option<f64>,
    #[serde(default)]
    pub home: Option<[f64; 6]>,
    #[serde(default)]
    pub detour_budget_ms: Option<f64>,
}

impl TrajectoryState {
    /// The state of a trajectory made by `smooth::execute_trajectory`.
    pub fn new(robot: &Robot, path: &ToolPath, options: &PlanOptions, from_plan: bool, settings: &Settings) -> Self {
        TrajectoryState {
            plan: PlanState::new(robot, path, options),
            from_plan,
            speed: settings.speed,
            rate: settings.rate,
            blend: settings.blend.enabled,
            start: settings.ends.start,
            approach: settings.ends.approach,
            retreat: settings.ends.retreat,
            home: settings.ends.home,
            detour_budget_ms: settings.detour.budget_ms,
        }
    }
}

/// `(ikpath._ikpath.<function>, (state bytes,))`, the value of `__reduce__`.
pub fn reduce<'py, T: Serialize>(
    py: Python<'py>,
    function: &str,
    state: &T,
) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyBytes>,))> {
    let text = toml::to_string(state).map_err(|e| input_error("pickle", e))?;
    let f = py.import("ikpath._ikpath")?.getattr(function)?;
    Ok((f, (PyBytes::new(py, text.as_bytes()),)))
}
