//! `ikpath.plan` and `ikpath.compare` through the library's execute layer
//! ([`ikpath::execute::execute`], [`ikpath::execute::plan_path`] with [`ikpath::plan::PlanOptions`],
//! [`ikpath::plan::`]), and `ikpath.Plan`, the library's plan with the path and options it was
//! made with (so `smooth` can run it).

use numpy::ndarray::{Array1, Array2};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use std::path::PathBuf;
use std::sync::Arc;

use ikpath::collision::Checker;
use ikpath::execute::{execute, ExecuteProblem, ExecuteSettings, ExecutedPlan, Selection, Source};
use ikpath::path::ToolPath;
use ikpath::plan::Metric;
use ikpath::trajectory::SharedChecker;
use ikpath::{
    plan::{Plan, PlanOptions},
    robot::Robot,
    Error,
};

use crate::boundary::{guard, value_error};
use crate::convert::to_python;
use crate::defaults;
use crate::options::{PlanArgs, RobotArg};
use crate::paths::tool_path;

/// A strategy's plan of a path: per point the chosen label and joint vector, the metrics every
/// strategy is judged by, and, for the exact planner, its certificate of optimality.
#[pyclass(frozen, module = "ikpath", name = "Plan")]
pub struct PyPlan {
    pub plan: Plan,
    pub path: ToolPath,
    pub options: PlanOptions,
    pub robot: Robot,
    /// The time criterion's executed selection the plan came from (exact planner only).
    pub selection: Option<Selection>,
    /// Made in a scene (`scene=`): not picklable, its copy would be made without the scene.
    pub in_scene: bool,
}

#[pymethods]
impl PyPlan {
    /// The strategy's name.
    #[getter]
    fn strategy(&self) -> &str {
        &self.plan.strategy
    }

    /// Number of points.
    fn __len__(&self) -> usize {
        self.plan.len()
    }

    /// Per point, the branch label ("1".."4", "1f".."4f"); None where uncovered.
    #[getter]
    fn labels(&self) -> Vec<Option<&'static str>> {
        self.plan.labels().into_iter().map(|l| l.map(|b| b.label())).collect()
    }

    /// Per point, the joint vector, shape (N, 6), radians; NaN rows where uncovered.
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let q = self.plan.joint_vectors();
        let a = Array2::from_shape_fn((q.len(), 6), |(i, k)| q[i].map_or(f64::NAN, |q| q[k]));
        PyArray2::from_owned_array(py, a)
    }

    /// Per point, the rotation about the tool z axis the joints realise on top of the path's pose,
    /// radians (0 unless the tool axis is free); NaN where uncovered.
    #[getter]
    fn tool_angles<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let a = Array1::from_shape_fn(self.plan.len(), |i| self.plan.tool_angle(i).unwrap_or(f64::NAN));
        PyArray1::from_owned_array(py, a)
    }

    /// The metrics: feasible, uncovered (1-based inclusive runs [first, last]), label_switches,
    /// jumps, reconfigurations, joint_travel (rad), blocks, switches.
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.plan.metrics)
    }

    /// Whether every point is covered.
    #[getter]
    fn feasible(&self) -> bool {
        self.plan.is_feasible()
    }

    /// The blocks: maximal runs of covered points with one label, {"label", "first", "last"}
    /// (1-based, inclusive).
    #[getter]
    fn blocks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.plan.metrics.blocks)
    }

    /// The label switches, {"at", "from", "to"} with `at` the first (1-based) point of the new block.
    #[getter]
    fn switches<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.plan.metrics.switches)
    }

    /// The exact planner's certificate: {"status", "cost": {"primary", "secondary"}, "stretches",
    /// and "uncovered" when infeasible}; None for every other strategy.
    #[getter]
    fn certificate<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        match &self.plan.certificate {
            Some(c) => to_python(py, c),
            None => Ok(py.None().into_bound(py)),
        }
    }

    /// The duration of the plan's executed trajectory, seconds: set for the time criterion's exact
    /// plan (the executed selection's), None otherwise.
    #[getter]
    fn executed_duration(&self) -> Option<f64> {
        self.plan.metrics.executed_duration
    }

    /// The time criterion's executed selection: {"executed_duration", "stretches" (per stretch the
    /// winning contender), "contenders" (name, model_duration, executed_duration, verified,
    /// stretches, chosen), "skipped", "plan"}; None for every other plan.
    #[getter]
    fn time_selection<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        match &self.selection {
            Some(s) => to_python(py, s),
            None => Ok(py.None().into_bound(py)),
        }
    }

    /// The names of the contenders whose plans the time criterion's executed selection kept
    /// ("exact (time)" for the model optimum, "paper", "fixed 1", ...); empty for every other plan.
    #[getter]
    fn chosen(&self) -> Vec<String> {
        self.selection
            .as_ref()
            .map(|s| s.chosen().into_iter().map(String::from).collect())
            .unwrap_or_default()
    }

    /// The options the plan was made with: strategy, criterion, limits, candidates, timing, ...
    #[getter]
    fn options<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.options)
    }

    /// Pickling: the robot, path and options the plan was made with (serde bytes); unpickling
    /// makes the plan again from them, the same plan bit for bit.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, pyo3::types::PyBytes>,))> {
        if self.in_scene {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "a Plan made with scene= cannot be pickled: its copy would be made without the scene",
            ));
        }
        crate::state::reduce(
            py,
            "_plan_from_state",
            &crate::state::PlanState::new(&self.robot, &self.path, &self.options),
        )
    }

    fn __repr__(&self) -> String {
        let m = &self.plan.metrics;
        format!(
            "ikpath.Plan(strategy={:?}, points={}, feasible={}, label_switches={}, reconfigurations={})",
            self.plan.strategy,
            self.plan.len(),
            if m.feasible { "True" } else { "False" },
            m.label_switches,
            m.reconfigurations.map_or("None".to_string(), |r| r.to_string())
        )
    }
}

/// Plans `source` on `path` with `options` (its availability and plan settings) and executes it
/// as `settings` say ([`ikpath::execute::execute`]), without the interpreter lock.
#[allow(clippy::too_many_arguments)] // the execute layer's inputs
pub fn execute_detached(
    py: Python<'_>,
    robot: &Robot,
    path: &ToolPath,
    options: &PlanOptions,
    source: Source,
    settings: &ExecuteSettings,
    checker: Option<Arc<Checker>>,
) -> PyResult<ExecutedPlan> {
    py.detach(|| {
        let availability = options.availability(robot, path)?;
        // in a cell: the clear candidates, the checker for the motions and trajectories
        let availability = match &checker {
            Some(c) => availability.without_collisions(c)?.0,
            None => availability,
        };
        let plan_settings = options.settings(robot, path)?;
        let problem = ExecuteProblem::new(
            robot,
            options.limits,
            Some(path),
            &availability,
            &plan_settings,
            vec![source],
        )
        .with_checker(checker.map(SharedChecker));
        execute(&problem, settings)?
            .plans
            .pop()
            .ok_or_else(|| Error::invalid_setting("sources", "one source", "no plan was made"))
    })
    .map_err(value_error)
}

/// Plans `path` with `options` without the interpreter lock.
pub fn plan_detached(py: Python<'_>, robot: &Robot, path: &ToolPath, options: &PlanOptions) -> PyResult<Plan> {
    py.detach(|| ikpath::execute::plan_path(robot, path, options))
        .map_err(value_error)
}

/// Plans a path: `ikpath plan` with every option as a keyword.
#[pyfunction]
#[pyo3(signature = (
    robot, poses, strategy = defaults::strategy(), criterion = defaults::criterion(), limits = defaults::limits(),
    candidates = defaults::candidates(), *, fixed = defaults::fixed(), home = None, weights = None, tool_speed = None,
    tool_axis_step_deg = None, tool_axis_range_deg = None, scene = None
), text_signature = "(robot, poses, strategy='exact', criterion='reconfiguration', limits='table1', candidates=8, \
    *, fixed='1', home=None, weights=None, tool_speed=None, tool_axis_step_deg=None, tool_axis_range_deg=None, \
    scene=None)")]
#[allow(clippy::too_many_arguments)] // the keywords of the Python signature
pub fn plan(
    py: Python<'_>,
    robot: &Bound<'_, PyAny>,
    poses: &Bound<'_, PyAny>,
    strategy: &str,
    criterion: &str,
    limits: &str,
    candidates: i64,
    fixed: &str,
    home: Option<[f64; 6]>,
    weights: Option<[f64; 6]>,
    tool_speed: Option<f64>,
    tool_axis_step_deg: Option<f64>,
    tool_axis_range_deg: Option<[f64; 2]>,
    scene: Option<PathBuf>,
) -> PyResult<PyPlan> {
    guard(|| {
        let robot_obj = robot;
        let robot = RobotArg::from_py(robot)?;
        let checker = robot.checker(robot_obj, scene.as_deref())?;
        let args = PlanArgs {
            criterion,
            limits,
            candidates,
            fixed,
            home,
            weights,
            tool_speed,
            tool_axis_step_deg,
            tool_axis_range_deg,
        };
        let options = args.options(strategy)?;
        let path = tool_path(robot.get(), poses)?;
        make_plan(py, robot.get(), path, options, checker)
    })
}

/// The plan `ikpath.plan` makes of `path` with `options` (also what an unpickled `Plan` is made
/// again from).
pub fn make_plan(
    py: Python<'_>,
    robot: &Robot,
    path: ToolPath,
    options: PlanOptions,
    checker: Option<Arc<Checker>>,
) -> PyResult<PyPlan> {
    let in_scene = checker.is_some();
    // Under the time criterion with the exact planner, the executed selection (executed at
    // the options' tool speed, as `plan_path`).
    let source = Source::strategy(options.strategy);
    let run = execute_detached(
        py,
        robot,
        &path,
        &options,
        source,
        &ExecuteSettings::of_options(&options),
        checker,
    )?;
    Ok(PyPlan {
        plan: run.plan.map_err(value_error)?,
        path,
        options,
        robot: robot.clone(),
        selection: run.selection,
        in_scene,
    })
}

/// Plans a path with several strategies and tabulates them: one dict per strategy.
#[pyfunction]
#[pyo3(signature = (
    robot, poses, strategies = vec!["paper".to_string(), "exact".to_string(), "fixed".to_string(), "nearest".to_string()],
    criterion = defaults::criterion(), limits = defaults::limits(), candidates = defaults::candidates(),
    *, fixed = defaults::fixed(), home = None, weights = None, tool_speed = None,
    tool_axis_step_deg = None, tool_axis_range_deg = None
), text_signature = "(robot, poses, strategies=('paper', 'exact', 'fixed', 'nearest'), criterion='reconfiguration', \
    limits='table1', candidates=8, *, fixed='1', home=None, weights=None, tool_speed=None, \
    tool_axis_step_deg=None, tool_axis_range_deg=None)")]
#[allow(clippy::too_many_arguments)] // the keywords of the Python signature
pub fn compare<'py>(
    py: Python<'py>,
    robot: &Bound<'py, PyAny>,
    poses: &Bound<'py, PyAny>,
    strategies: Vec<String>,
    criterion: &str,
    limits: &str,
    candidates: i64,
    fixed: &str,
    home: Option<[f64; 6]>,
    weights: Option<[f64; 6]>,
    tool_speed: Option<f64>,
    tool_axis_step_deg: Option<f64>,
    tool_axis_range_deg: Option<[f64; 2]>,
) -> PyResult<Bound<'py, PyList>> {
    guard(|| {
        let robot = RobotArg::from_py(robot)?;
        let args = PlanArgs {
            criterion,
            limits,
            candidates,
            fixed,
            home,
            weights,
            tool_speed,
            tool_axis_step_deg,
            tool_axis_range_deg,
        };
        let options: Vec<PlanOptions> = strategies.iter().map(|s| args.options(s)).collect::<PyResult<_>>()?;
        let path = tool_path(robot.get(), poses)?;
        let plans: Vec<Plan> = options
            .iter()
            .map(|o| plan_detached(py, robot.get(), &path, o))
            .collect::<PyResult<_>>()?;
        let table = ikpath::plan::compare(&plans);
        let rows = PyList::empty(py);
        for (i, row) in table.rows.iter().enumerate() {
            let dict = to_python(py, row)?.cast_into::<PyDict>()?;
            let best: Vec<Bound<'py, PyAny>> = Metric::ALL
                .iter()
                .filter(|m| table.best_for(**m).contains(&i))
                .map(|m| to_python(py, m))
                .collect::<PyResult<_>>()?;
            dict.set_item("best", best)?;
            rows.append(dict)?;
        }
        Ok(rows)
    })
}
