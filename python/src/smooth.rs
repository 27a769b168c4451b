//! `ikpath.smooth` through the library's execute layer ([`ikpath::execute::execute`]), and
//! `ikpath.Trajectory`: the trajectory's samples as arrays, its summary as `ikpath smooth --json`
//! prints it, and its continuous-time evaluation.

use numpy::ndarray::{Array1, Array2};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use serde::Serialize;

use ikpath::execute::{ExecuteSettings, ExecutedPlan, Execution, SelectionReport, Source};
use ikpath::robot::LimitSet;
use ikpath::trajectory::{BlendSettings, Sample, Settings, Summary, Trajectory};
use ikpath::Error;

use crate::boundary::{guard, value_error};
use crate::defaults;
use crate::options::{PlanArgs, RobotArg};
use crate::paths::tool_path;
use crate::plan::{execute_detached, PyPlan};

/// The summary document of `ikpath smooth --json` (in radians): the trajectory's summary, then
/// what was smoothed.
#[derive(Serialize)]
struct SmoothOut<'a> {
    #[serde(flatten)]
    summary: &'a Summary,
    angle_unit: &'static str,
    path: &'a str,
    robot: &'a str,
    limit_set: LimitSet,
    strategy: &'a str,
    points: usize,
    label_switches: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    time_selection: Option<SelectionReport>,
}

/// A time-optimal, jerk-limited trajectory along a plan, at rest at both ends: its samples at the
/// summary's rate (the samples it was verified on) and its continuous-time evaluation.
#[pyclass(frozen, module = "ikpath", name = "Trajectory")]
pub struct PyTrajectory {
    trajectory: Trajectory,
    samples: Vec<Sample>,
    summary: serde_json::Value,
    /// What it was made from, for pickling.
    recipe: crate::state::TrajectoryState,
    /// Made in a scene (`scene=`): not picklable, its copy would be made without the scene.
    in_scene: bool,
}

impl PyTrajectory {
    /// The trajectory itself (for the writers of other formats).
    pub(crate) fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }

    /// The name of the robot it was made for.
    pub(crate) fn robot_name(&self) -> Option<&str> {
        self.summary["robot"].as_str()
    }

    /// The name of the strategy whose plan it executes.
    pub(crate) fn strategy(&self) -> Option<&str> {
        self.summary["strategy"].as_str()
    }

    fn columns<'py>(&self, py: Python<'py>, f: impl Fn(&Sample) -> &[f64; 6]) -> Bound<'py, PyArray2<f64>> {
        let a = Array2::from_shape_fn((self.samples.len(), 6), |(i, k)| f(&self.samples[i])[k]);
        PyArray2::from_owned_array(py, a)
    }
}

#[pymethods]
impl PyTrajectory {
    /// Sample times, seconds, shape (M,): uniform at the rate, the last at the end.
    #[getter]
    fn time<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_owned_array(py, Array1::from_iter(self.samples.iter().map(|s| s.time)))
    }

    /// Joint positions at the sample times, shape (M, 6), radians.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.columns(py, |s| &s.q)
    }

    /// Joint velocities at the sample times, shape (M, 6), rad/s.
    #[getter]
    fn qd<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.columns(py, |s| &s.qd)
    }

    /// Joint accelerations at the sample times, shape (M, 6), rad/s^2.
    #[getter]
    fn qdd<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.columns(py, |s| &s.qdd)
    }

    /// Per sample, the piece it belongs to: "track1", "reconf1", "track2", ...
    #[getter]
    fn segment(&self) -> Vec<String> {
        self.samples.iter().map(|s| s.segment.to_string()).collect()
    }

    /// Duration, seconds.
    #[getter]
    fn duration(&self) -> f64 {
        self.trajectory.duration()
    }

    /// Whether every sample verifies (joint limits, tool speed and deviation, rest at both ends);
    /// the failed checks are in `summary["verified"]["failures"]`.
    #[getter]
    fn verified(&self) -> bool {
        self.trajectory.summary().verified.ok
    }

    /// The summary, the document `ikpath smooth --json` prints (radians): duration, speed, limits,
    /// verified, reconfigurations, rate, samples, stop_duration, segments, angle_unit, path, robot,
    /// limit_set, strategy, points, label_switches, and for the time criterion's exact plan
    /// time_selection (the chosen contenders and every contender's seconds).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::json_to_python(py, &self.summary)
    }

    /// Position (rad), velocity (rad/s) and acceleration (rad/s^2) at `t` seconds (clamped to
    /// `[0, duration]`), three arrays of shape (6,).
    #[allow(clippy::type_complexity)] // the three arrays of the Python tuple
    fn sample<'py>(
        &self,
        py: Python<'py>,
        t: f64,
    ) -> (
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
    ) {
        let (q, qd, qdd) = self.trajectory.sample(t);
        let a = |v: [f64; 6]| PyArray1::from_owned_array(py, Array1::from_iter(v));
        (a(q), a(qd), a(qdd))
    }

    /// Writes a 3D viewer of the trajectory to `path`: one self-contained HTML page that opens
    /// offline in any browser (`ikpath smooth --view`; docs/conventions.md section 13). The robot
    /// is drawn from the visual meshes of `urdf` (the trajectory's robot's URDF file) or as
    /// capsules; `scene` (a scene TOML file) adds its objects and tool and the clearance per
    /// sample.
    #[pyo3(signature = (path, *, urdf = None, scene = None, title = None))]
    fn to_html(
        &self,
        py: Python<'_>,
        path: std::path::PathBuf,
        urdf: Option<std::path::PathBuf>,
        scene: Option<std::path::PathBuf>,
        title: Option<String>,
    ) -> PyResult<()> {
        guard(|| crate::viewer::to_html(py, self.trajectory(), self.strategy(), path, urdf, scene, title))
    }

    fn __len__(&self) -> usize {
        self.samples.len()
    }

    /// Pickling: the robot, path, options and trajectory settings it was made from (serde bytes);
    /// unpickling makes it again, the same samples bit for bit.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, pyo3::types::PyBytes>,))> {
        if self.in_scene {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "a Trajectory made with scene= cannot be pickled: its copy would be made without the scene",
            ));
        }
        crate::state::reduce(py, "_trajectory_from_state", &self.recipe)
    }

    fn __repr__(&self) -> String {
        let s = self.trajectory.summary();
        format!(
            "ikpath.Trajectory(duration={}, samples={}, reconfigurations={}, verified={})",
            s.duration,
            s.samples,
            s.reconfigurations.len(),
            if s.verified.ok { "True" } else { "False" }
        )
    }
}

/// Turns a plan, or poses planned here, into a trajectory: `ikpath smooth` with every option as
/// a keyword.
#[pyfunction]
#[pyo3(signature = (
    robot, plan_or_poses, speed = defaults::speed(), rate = defaults::rate(), *, blend = defaults::blend(), strategy = None, criterion = None,
    limits = None, candidates = None, fixed = None, home = None, scene = None
), text_signature = "(robot, plan_or_poses, speed=0.1, rate=250.0, *, blend=True, strategy=None, criterion=None, \
    limits=None, candidates=None, fixed=None, home=None, scene=None)")]
#[allow(clippy::too_many_arguments)] // the keywords of the Python signature
pub fn smooth(
    py: Python<'_>,
    robot: &Bound<'_, PyAny>,
    plan_or_poses: &Bound<'_, PyAny>,
    speed: f64,
    rate: f64,
    blend: bool,
    strategy: Option<&str>,
    criterion: Option<&str>,
    limits: Option<&str>,
    candidates: Option<i64>,
    fixed: Option<&str>,
    home: Option<[f64; 6]>,
    scene: Option<std::path::PathBuf>,
) -> PyResult<PyTrajectory> {
    guard(|| {
        let robot_obj = robot;
        let robot = RobotArg::from_py(robot)?;
        let checker = robot.checker(robot_obj, scene.as_deref())?;
        let robot = robot.get();
        let settings = Settings {
            speed,
            rate,
            blend: BlendSettings {
                enabled: blend,
                ..Default::default()
            },
            ..Settings::default()
        };
        settings.validate().map_err(value_error)?;
        let given = [
            ("strategy", strategy.is_some()),
            ("criterion", criterion.is_some()),
            ("limits", limits.is_some()),
            ("candidates", candidates.is_some()),
            ("fixed", fixed.is_some()),
            ("home", home.is_some()),
        ];
        let planned;
        let (source, path, options, from_plan) = match plan_or_poses.cast::<PyPlan>() {
            Ok(p) => {
                let p = p.get();
                if let Some((field, _)) = given.iter().find(|(_, g)| *g) {
                    return Err(value_error(Error::InvalidSetting {
                        field: (*field).into(),
                        value: "given with a Plan".into(),
                        reason: "a Plan carries its own planning options (pass poses to plan here)".into(),
                    }));
                }
                if p.robot.name() != robot.name() {
                    return Err(value_error(Error::InvalidSetting {
                        field: "robot".into(),
                        value: robot.name().into(),
                        reason: format!("the plan was made for robot {}", p.robot.name()),
                    }));
                }
                (Source::plan(p.plan.clone()), &p.path, &p.options, true)
            }
            Err(_) => {
                let args = PlanArgs {
                    criterion: criterion.unwrap_or(defaults::criterion()),
                    limits: limits.unwrap_or(defaults::limits()),
                    candidates: candidates.unwrap_or(defaults::candidates()),
                    fixed: fixed.unwrap_or(defaults::fixed()),
                    home,
                    weights: None,
                    tool_speed: None,
                    tool_axis_step_deg: None,
                    tool_axis_range_deg: None,
                };
                let options = args.options(strategy.unwrap_or(defaults::strategy()))?;
                let path = tool_path(robot, plan_or_poses)?;
                planned = (path, options);
                (Source::strategy(planned.1.strategy), &planned.0, &planned.1, false)
            }
        };
        execute_trajectory(py, robot, path, options, source, from_plan, &settings, checker)
    })
}

/// Executes `source` on `path` with `options` and the trajectory `settings` into a
/// [`PyTrajectory`] (`from_plan`: the source is a `Plan` made with `options`, not a strategy to
/// plan with; recorded for pickling).
#[allow(clippy::too_many_arguments)] // the execute layer's inputs and the Python keywords
pub(crate) fn execute_trajectory(
    py: Python<'_>,
    robot: &ikpath::Robot,
    path: &ikpath::path::ToolPath,
    options: &ikpath::PlanOptions,
    source: Source,
    from_plan: bool,
    settings: &Settings,
    checker: Option<std::sync::Arc<ikpath::collision::Checker>>,
) -> PyResult<PyTrajectory> {
    let in_scene = checker.is_some();
    // Executed when the plan covers every point, with these trajectory settings (the time
    // criterion's executed selection too, as `ikpath smooth` does).
    let execute_settings = |options: &ikpath::PlanOptions| ExecuteSettings {
        execution: Execution::Feasible,
        trajectory: settings.clone(),
        ..ExecuteSettings::of_options(options)
    };
    let ExecutedPlan {
        plan,
        selection,
        stretches,
        ..
    } = execute_detached(py, robot, path, options, source, &execute_settings(options), checker)?;
    let plan = plan.map_err(value_error)?;
    if !plan.metrics.feasible {
        return Err(value_error(Error::InvalidSetting {
            field: "plan".into(),
            value: format!("the {} plan of path {}", plan.strategy, path.name()),
            reason: format!(
                "infeasible, uncovered points {} (limits {}, candidates {}); nothing to smooth",
                ikpath::candidates::runs_text(&plan.metrics.uncovered, ""),
                options.limits,
                options.candidates.size()
            ),
        }));
    }
    let trajectory = match stretches.map(|r| r.map(|s| s.into_iter().next())) {
        Some(Ok(Some(s))) => s.trajectory,
        Some(Err(e)) => return Err(value_error(e)),
        _ => {
            return Err(value_error(Error::invalid_setting(
                "plan",
                format!("the {} plan of path {}", plan.strategy, path.name()),
                "was not executed",
            )))
        }
    };
    let samples = py.detach(|| trajectory.samples()).map_err(value_error)?;
    let out = SmoothOut {
        summary: trajectory.summary(),
        angle_unit: "radians",
        path: path.name(),
        robot: robot.name(),
        limit_set: options.limits,
        strategy: &plan.strategy,
        points: path.len(),
        label_switches: plan.metrics.label_switches,
        time_selection: selection.as_ref().map(|sel| sel.report(settings)),
    };
    let summary = serde_json::to_value(&out).map_err(|e| {
        value_error(Error::InvalidSetting {
            field: "summary".into(),
            value: "the trajectory's summary".into(),
            reason: format!("not serialisable: {e}"),
        })
    })?;
    Ok(PyTrajectory {
        trajectory,
        samples,
        summary,
        recipe: crate::state::TrajectoryState::new(robot, path, options, from_plan, settings),
        in_scene,
    })
}
