//! The execute layer's entry point, [`execute`], with its problem ([`ExecuteProblem`]), settings
//! ([`ExecuteSettings`]) and solution ([`ExecuteSolution`]); and [`plan_path`], the one call that
//! plans a path from [`PlanOptions`].

use std::time::Instant;

use rayon::prelude::*;

use super::selection::{select, Executed, Selection, SelectionInput};
use super::strategies::strategy;
use crate::candidates::Availability;
use crate::detour::DetourOptions;
use crate::error::{Error, Result};
use crate::path::ToolPath;
use crate::plan::registry::{StrategyKind, StrategyOptions};
use crate::plan::{plan, Criterion, Plan, PlanOptions, PlanSettings, Problem};
use crate::robot::{LimitSet, Robot};
use crate::trajectory::{self, stretches, SharedChecker, Stretch, Trajectory};

/// What makes one plan of an [`ExecuteProblem`].
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A strategy, under `criterion` (`None`: the problem's settings' own). The exact planner under
    /// [`Criterion::Time`] is the executed selection where [`ExecuteSettings::executed_selection`]
    /// asks for it and the problem has a path.
    Strategy {
        /// The strategy.
        kind: StrategyKind,
        /// The criterion it plans under, when not the settings' own.
        criterion: Option<Criterion>,
    },
    /// A plan made elsewhere (read from a file, or an earlier call's) on the problem's
    /// availability, executed as it is ([`Source::plan`]).
    Plan(Box<Plan>),
}

impl Source {
    /// A strategy under the problem's own criterion.
    ///
    /// # Example
    /// ```
    /// use ikpath::{execute::Source, plan::StrategyKind};
    /// assert_eq!(Source::strategy(StrategyKind::Paper), Source::Strategy { kind: StrategyKind::Paper, criterion: None });
    /// ```
    pub fn strategy(kind: StrategyKind) -> Source {
        Source::Strategy { kind, criterion: None }
    }

    /// A plan made elsewhere, executed as it is.
    ///
    /// # Example
    /// ```
    /// use ikpath::{execute::{plan_path, Source}, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
    /// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
    /// let p = plan_path(&Robot::akb_irv1(), &experiment(1, 20).unwrap(), &o).unwrap();
    /// assert!(matches!(Source::plan(p), Source::Plan(_)));
    /// ```
    pub fn plan(plan: Plan) -> Source {
        Source::Plan(Box::new(plan))
    }

    /// The exact planner under [`Criterion::Time`], whatever the problem's criterion (the time plan
    /// beside plans under a count criterion).
    ///
    /// # Example
    /// ```
    /// use ikpath::{execute::Source, plan::{Criterion, StrategyKind}};
    /// assert_eq!(Source::exact_time(), Source::Strategy { kind: StrategyKind::Exact, criterion: Some(Criterion::Time) });
    /// ```
    pub fn exact_time() -> Source {
        Source::Strategy {
            kind: StrategyKind::Exact,
            criterion: Some(Criterion::Time),
        }
    }
}

/// What to plan and execute: the robot, the path and its availability, the plan settings, and the
/// plans to make ([`Source`]s). Plain data; [`ExecuteProblem::new`] builds one.
#[derive(Debug, Clone)]
pub struct ExecuteProblem<'a> {
    /// The robot (rates for the trajectories).
    pub robot: &'a Robot,
    /// The joint-limit set the availability was computed in (and trajectories are verified in).
    pub limits: LimitSet,
    /// The path, one pose per availability point; `None` for published availability (labels only),
    /// whose plans are never executed.
    pub path: Option<&'a ToolPath>,
    /// The candidates per point.
    pub availability: &'a Availability,
    /// The plan settings: criterion, weights, continuity bound, wrap-awareness, timing model.
    pub settings: &'a PlanSettings,
    /// The plans to make, in the order of [`ExecuteSolution::plans`].
    pub sources: Vec<Source>,
    /// The collision checker of the cell (`None`: nothing is checked). With one, the exact
    /// planner keeps only motions it certifies clear ([`crate::plan::clear`]) and every trajectory
    /// is verified against the scene ([`crate::trajectory::clearance`]). The availability should
    /// hold clear candidates only ([`Availability::without_collisions`]).
    pub checker: Option<SharedChecker>,
}

impl<'a> ExecuteProblem<'a> {
    /// A problem from its parts (checked by [`execute`], see [`ExecuteProblem::validate`]).
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// See [`execute`].
    pub fn new(
        robot: &'a Robot,
        limits: LimitSet,
        path: Option<&'a ToolPath>,
        availability: &'a Availability,
        settings: &'a PlanSettings,
        sources: Vec<Source>,
    ) -> ExecuteProblem<'a> {
        ExecuteProblem {
            robot,
            limits,
            path,
            availability,
            settings,
            sources,
            checker: None,
        }
    }

    /// The same problem in a cell: with the collision checker of its scene (or none).
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, execute::ExecuteProblem, geometry::RobotGeometry, scene::Scene};
    /// use ikpath::{path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}, trajectory::SharedChecker};
    /// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
    /// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
    /// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
    /// let c = SharedChecker::new(Checker::new(&RobotGeometry::approximate(&robot), &Scene::empty()).unwrap());
    /// let p = ExecuteProblem::new(&robot, LimitSet::Survey, Some(&path), &av, &s, vec![]).with_checker(Some(c));
    /// assert!(p.checker.is_some());
    /// ```
    pub fn with_checker(mut self, checker: Option<SharedChecker>) -> ExecuteProblem<'a> {
        self.checker = checker;
        self
    }

    /// Checks that the parts fit together.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `availability` when it and the path differ in length, or
    /// `sources` for a given plan whose length is not the availability's.
    ///
    /// # Complexity
    /// `O(sources)`.
    ///
    /// # Example
    /// ```
    /// use ikpath::{execute::ExecuteProblem, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
    /// let (robot, path, short) = (Robot::akb_irv1(), experiment(1, 20).unwrap(), experiment(1, 10).unwrap());
    /// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
    /// let (av, s) = (o.availability(&robot, &short).unwrap(), o.settings(&robot, &path).unwrap());
    /// let p = ExecuteProblem::new(&robot, LimitSet::Survey, Some(&path), &av, &s, vec![]);
    /// assert!(p.validate().unwrap_err().to_string().contains("availability"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        let n = self.availability.len();
        if let Some(path) = self.path {
            if path.len() != n {
                return Err(Error::invalid_setting(
                    "availability",
                    format!("{n} points"),
                    format!("the path has {} points", path.len()),
                ));
            }
        }
        for (i, source) in self.sources.iter().enumerate() {
            if let Source::Plan(p) = source {
                if p.len() != n {
                    return Err(Error::invalid_setting(
                        format!("sources[{i}]"),
                        format!("a plan of {} points", p.len()),
                        format!("the availability has {n} points"),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Which plans [`execute`] executes (builds the verified trajectories of).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Execution {
    /// None: plan only (the executed selection still executes its contenders to choose).
    #[default]
    Never,
    /// The plans that cover every point, each as one trajectory of the whole path; an infeasible
    /// plan is returned unexecuted.
    Feasible,
    /// Every plan, stretch by stretch: each covered stretch of at least 2 points on its own, from
    /// rest to rest ([`crate::trajectory::from_plan_stretches`]).
    Stretches,
    /// Every plan as [`Execution::Stretches`], and as one trajectory of the whole path: the
    /// stretches joined by transits across the uncovered points ([`crate::trajectory::join_stretches`],
    /// [`ExecutedPlan::joined`]); for a plan that covers every point, its one trajectory.
    Joined,
}

/// How [`execute`] plans and executes. Plain data with [`Default`] and
/// [`ExecuteSettings::validate`].
///
/// # Example
/// ```
/// let s = ikpath::execute::ExecuteSettings::default();
/// assert!(s.executed_selection && s.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ExecuteSettings {
    /// Which plans are executed (default [`Execution::Never`]).
    pub execution: Execution,
    /// How plans are executed, by the executed selection and by [`ExecuteSettings::execution`]
    /// (default [`trajectory::Settings::default`]).
    pub trajectory: trajectory::Settings,
    /// Whether the exact planner's plan under [`Criterion::Time`] is the executed selection
    /// ([`super::selection`]: the fastest verified executed plan among the model optimum and the
    /// other strategies' plans; default `true`). `false`: the model optimum itself.
    pub executed_selection: bool,
    /// Options of the `fixed` and `nearest` strategies (and of the selection's contenders).
    pub strategy_options: StrategyOptions,
}

impl Default for ExecuteSettings {
    fn default() -> Self {
        ExecuteSettings {
            execution: Execution::Never,
            trajectory: trajectory::Settings::default(),
            executed_selection: true,
            strategy_options: StrategyOptions::default(),
        }
    }
}

impl ExecuteSettings {
    /// The settings [`plan_path`] runs with for `options`: planning only, the executed selection
    /// as `options.executed_selection` says, executed at `options.timing.tool_speed` with the
    /// other trajectory settings at their defaults, and `options.strategy_options`.
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// use ikpath::{execute::ExecuteSettings, plan::{PlanOptions, Timing}};
    /// let o = PlanOptions { timing: Timing { tool_speed: 0.25 }, ..Default::default() };
    /// assert_eq!(ExecuteSettings::of_options(&o).trajectory.speed, 0.25);
    /// ```
    pub fn of_options(options: &PlanOptions) -> ExecuteSettings {
        ExecuteSettings {
            execution: Execution::Never,
            trajectory: trajectory::Settings {
                speed: options.timing.tool_speed,
                ..trajectory::Settings::default()
            },
            executed_selection: options.executed_selection,
            strategy_options: options.strategy_options,
        }
    }

    /// Checks every field.
    ///
    /// # Errors
    /// As [`trajectory::Settings::validate`].
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let mut s = ikpath::execute::ExecuteSettings::default();
    /// s.trajectory.rate = -1.0;
    /// assert!(s.validate().unwrap_err().to_string().contains("rate"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.trajectory.validate()
    }
}

/// One plan of an [`ExecuteSolution`]: the plan, the executed selection it came from, its
/// executed stretches, and what each phase took. A plan that could not be made and a trajectory
/// that could not be built are recorded here, not returned as the call's error.
#[derive(Debug)]
pub struct ExecutedPlan {
    /// The plan, or why its strategy could not plan (for example `nearest` without joint values).
    pub plan: Result<Plan>,
    /// The executed selection the plan is, where it is one (its contenders, their executed
    /// durations, per stretch the winner).
    pub selection: Option<Selection>,
    /// The executed trajectory per covered stretch of at least 2 points, in path order (one, the
    /// whole path, for a plan that covers every point), or why they could not be built; `None`
    /// where the plan was not executed ([`Execution`], no path, no joint values, no plan).
    pub stretches: Option<Result<Vec<Stretch>>>,
    /// Under [`Execution::Joined`]: the one trajectory of the whole path, or why it could not be
    /// built; `None` otherwise, and where the plan was not executed or has no stretch.
    pub joined: Option<Result<Trajectory>>,
    /// Wall time of planning, seconds (the executed selection's execution of its contenders
    /// included).
    pub plan_time_s: f64,
    /// Wall time of executing, seconds.
    pub execute_time_s: f64,
}

impl ExecutedPlan {
    /// The executed trajectory of the whole path: `Some` when the plan covers every point and was
    /// executed.
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// See [`execute`].
    pub fn trajectory(&self) -> Option<&Trajectory> {
        let n = self.plan.as_ref().ok().filter(|p| p.metrics.feasible)?.len();
        match self.stretches.as_ref()?.as_ref().ok()?.as_slice() {
            [s] if s.stretch.first == 1 && s.stretch.last == n => Some(&s.trajectory),
            _ => None,
        }
    }

    /// What executing the plan took, its stretches summed ([`Executed::of`]); `None` where it was
    /// not executed, could not be, or has no stretch.
    ///
    /// # Complexity
    /// `O(stretches)`.
    ///
    /// # Example
    /// See [`Executed`].
    pub fn executed(&self) -> Option<Executed> {
        Executed::of(self.stretches.as_ref()?.as_ref().ok()?)
    }
}

/// What [`execute`] returns: one [`ExecutedPlan`] per source, in the problem's order.
#[derive(Debug)]
pub struct ExecuteSolution {
    /// Per source of the problem, its plan and execution.
    pub plans: Vec<ExecutedPlan>,
}

/// Plans every source of `problem` and executes the plans `settings` asks for (see the module
/// docs for the stages).
///
/// The exact planner under [`Criterion::Time`], with a path and [`ExecuteSettings::executed_selection`],
/// is the executed selection ([`select`]), whose executed stretches are that plan's execution. Any
/// other plan whose choice and covered stretches some contender of a selection of this call
/// shares takes that contender's trajectories (they are the ones its own execution would build);
/// every other plan is executed stretch by stretch ([`crate::trajectory::from_plan_stretches`], one
/// trajectory for a plan that covers every point), with the plan settings it was made under.
///
/// # Errors
/// `Err` only for a malformed call: as [`ExecuteProblem::validate`] and
/// [`ExecuteSettings::validate`]. A source that cannot plan, and a plan whose trajectory cannot be
/// built, are recorded in its [`ExecutedPlan`].
///
/// # Complexity
/// Per source its strategy's cost (the exact planner `O(sum_i |C_i| |C_{i+1}|)`; the executed
/// selection that of [`select`]), then per executed plan its trajectories
/// ([`crate::trajectory::build`] per stretch); sources are planned, and plans executed, in
/// parallel.
///
/// # Example
/// ```
/// use ikpath::execute::{execute, ExecuteProblem, ExecuteSettings, Execution, Source};
/// use ikpath::{path::experiments::experiment, plan::{Criterion, PlanOptions, StrategyKind}, robot::{LimitSet, Robot}};
/// let (robot, path) = (Robot::akb_irv1(), experiment(1, 30).unwrap());
/// let o = PlanOptions { limits: LimitSet::Survey, criterion: Criterion::Time, ..Default::default() };
/// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
/// let sources = vec![Source::strategy(StrategyKind::Exact), Source::strategy(StrategyKind::Paper)];
/// let problem = ExecuteProblem::new(&robot, LimitSet::Survey, Some(&path), &av, &s, sources);
/// let settings = ExecuteSettings { execution: Execution::Feasible, ..Default::default() };
/// let solution = execute(&problem, &settings).unwrap();
/// let (exact, paper) = (&solution.plans[0], &solution.plans[1]);
/// // the exact plan under the time criterion is the executed selection, its trajectory verified
/// let sel = exact.selection.as_ref().unwrap();
/// let t = exact.trajectory().unwrap();
/// assert!(t.summary().verified.ok);
/// assert_eq!(sel.executed_duration, Some(t.duration()));
/// // no contender executes faster, the paper's rule among them
/// assert!(t.duration() <= paper.trajectory().unwrap().duration() + 1e-12);
/// ```
pub fn execute(problem: &ExecuteProblem<'_>, settings: &ExecuteSettings) -> Result<ExecuteSolution> {
    problem.validate()?;
    settings.validate()?;
    // In a cell, the problem's checker verifies every trajectory too.
    let in_cell;
    let settings = match &problem.checker {
        Some(c) => {
            in_cell = ExecuteSettings {
                trajectory: trajectory::Settings {
                    checker: Some(c.clone()),
                    ..settings.trajectory.clone()
                },
                ..settings.clone()
            };
            &in_cell
        }
        None => settings,
    };
    // Plan every source (the executed selection where it applies).
    let planned: Vec<(Result<Plan>, Option<Selection>, PlanSettings, f64)> = problem
        .sources
        .par_iter()
        .map(|source| {
            let start = Instant::now();
            let (plan, selection, plan_settings) = plan_source(problem, settings, source);
            (plan, selection, plan_settings, start.elapsed().as_secs_f64())
        })
        .collect();
    // Execute, taking the trajectories a selection built.
    let built = planned.iter().find_map(|(_, selection, _, _)| selection.as_ref());
    let executed: Vec<ExecutedParts> = planned
        .par_iter()
        .map(|(plan, selection, plan_settings, _)| {
            let start = Instant::now();
            let stretches = match plan {
                Ok(p) => execute_plan(problem, settings, p, plan_settings, selection.as_ref(), built),
                Err(_) => None,
            };
            let joined = match (&stretches, problem.path) {
                (Some(Ok(parts)), Some(path)) if settings.execution == Execution::Joined && !parts.is_empty() => Some(
                    stretches::join(problem.robot, problem.limits, path, parts, &settings.trajectory).and_then(|t| {
                        trajectory::with_ends(
                            problem.robot,
                            problem.limits,
                            &t,
                            &settings.trajectory.ends,
                            &settings.trajectory,
                        )
                    }),
                ),
                _ => None,
            };
            (stretches, joined, start.elapsed().as_secs_f64())
        })
        .collect();
    let plans = planned
        .into_iter()
        .zip(executed)
        .map(
            |((plan, selection, _, plan_time_s), (stretches, joined, execute_time_s))| ExecutedPlan {
                plan,
                selection,
                stretches,
                joined,
                plan_time_s,
                execute_time_s,
            },
        )
        .collect();
    Ok(ExecuteSolution { plans })
}

/// One plan's execution: its stretches, their join, the wall time.
type ExecutedParts = (Option<Result<Vec<Stretch>>>, Option<Result<Trajectory>>, f64);

/// Whether the exact planner's plan under `criterion` is the executed selection.
fn selects(problem: &ExecuteProblem<'_>, settings: &ExecuteSettings, kind: StrategyKind, criterion: Criterion) -> bool {
    settings.executed_selection && kind == StrategyKind::Exact && criterion == Criterion::Time && problem.path.is_some()
}

/// One source's plan, the selection it is (if so), and the plan settings it was made under.
fn plan_source(
    problem: &ExecuteProblem<'_>,
    settings: &ExecuteSettings,
    source: &Source,
) -> (Result<Plan>, Option<Selection>, PlanSettings) {
    let (kind, criterion) = match source {
        Source::Plan(p) => return (Ok(p.as_ref().clone()), None, problem.settings.clone()),
        Source::Strategy { kind, criterion } => (*kind, criterion.unwrap_or(problem.settings.criterion)),
    };
    let ends = &settings.trajectory.ends;
    let plan_settings = PlanSettings {
        criterion,
        start: ends.start.or(problem.settings.start),
        home: ends.home.or(problem.settings.home),
        ..problem.settings.clone()
    };
    match problem.path {
        Some(path) if selects(problem, settings, kind, criterion) => {
            let input = SelectionInput {
                robot: problem.robot,
                limits: problem.limits,
                path,
                availability: problem.availability,
                settings: &plan_settings,
                strategy_options: settings.strategy_options,
                trajectory: &settings.trajectory,
            };
            match select(&input) {
                Ok(sel) => (Ok(sel.plan.clone()), Some(sel), plan_settings),
                Err(e) => (Err(e), None, plan_settings),
            }
        }
        _ => {
            let strategy = strategy(kind, &settings.strategy_options);
            let detours = DetourOptions {
                settings: settings.trajectory.detour,
                limits: problem.robot.limits_for(problem.limits),
            };
            let p = plan(
                strategy.as_ref(),
                &Problem::new(problem.availability, &plan_settings)
                    .with_checker(settings.trajectory.checker.as_deref())
                    .with_detours(Some(&detours)),
            );
            (p, None, plan_settings)
        }
    }
}

/// The executed stretches of `plan` (see [`execute`]), `None` where it is not executed.
fn execute_plan(
    problem: &ExecuteProblem<'_>,
    settings: &ExecuteSettings,
    plan: &Plan,
    plan_settings: &PlanSettings,
    selection: Option<&Selection>,
    built: Option<&Selection>,
) -> Option<Result<Vec<Stretch>>> {
    let path = problem.path?;
    let wanted = match settings.execution {
        Execution::Never => false,
        Execution::Feasible => plan.metrics.feasible,
        Execution::Stretches | Execution::Joined => true,
    };
    if !wanted || !problem.availability.has_joints() {
        return None;
    }
    if let Some(sel) = selection.filter(|s| s.skipped.is_none()) {
        return Some(Ok(sel.trajectories()));
    }
    if let Some(stretches) = built.and_then(|sel| sel.executed_for(plan)) {
        return Some(Ok(stretches));
    }
    Some(stretches::from_plan_stretches(
        problem.robot,
        problem.limits,
        path,
        plan,
        problem.availability,
        plan_settings,
        &settings.trajectory,
    ))
}

/// Plans a path in one call: availability of the chosen candidates along `path`, the plan settings
/// from the robot and the timing ([`PlanOptions::availability`], [`PlanOptions::settings`]), then
/// the chosen strategy ([`execute`] with [`ExecuteSettings::of_options`]). The plan carries per
/// point the label, joint vector and tool angle ([`Plan::point`]), the metrics, and for the exact
/// planner its certificate of optimality.
///
/// An uncoverable path is not an error: the plan says so (`metrics.feasible`, the uncovered runs,
/// the certificate's status).
///
/// Under [`Criterion::Time`] with the exact planner (and [`PlanOptions::executed_selection`], the
/// default) the plan is the executed selection's ([`select`], executed with
/// [`trajectory::Settings::default`] at `options.timing.tool_speed`): the fastest verified
/// executed plan among the model optimum and the other strategies', with the model optimum's
/// certificate and `metrics.executed_duration` filled.
///
/// # Errors
/// [`Error::InvalidSetting`] naming a bad option ([`PlanOptions::validate`]); a strategy that
/// cannot run on this input (`nearest` needs joint values, `fixed` a label of the candidate set).
///
/// # Complexity
/// One IK per point and tool-angle sample, then the strategy's cost (the exact planner:
/// `O(sum_i |C_i| |C_{i+1}|)`; with the executed selection, that of [`select`]: every contender
/// planned and executed).
///
/// # Example
/// ```
/// use ikpath::{execute::plan_path, plan::PlanOptions, robot::{LimitSet, Robot}};
/// let robot = Robot::akb_irv1();
/// let path = ikpath::path::experiments::experiment(3, 200).unwrap();
/// let plan = plan_path(&robot, &path, &PlanOptions { limits: LimitSet::Survey, ..PlanOptions::default() }).unwrap();
/// let cert = plan.certificate.as_ref().unwrap();
/// assert_eq!(cert.cost.primary as usize, plan.metrics.reconfigurations.unwrap());
/// for i in 0..plan.len() {
///     if let Some(q) = plan.joints(i) {
///         let (dp, _) = ikpath::kinematics::fk(&robot, &q).unwrap().distance(&path.poses()[i]);
///         assert!(dp < 1e-9);
///     }
/// }
/// ```
pub fn plan_path(robot: &Robot, path: &ToolPath, options: &PlanOptions) -> Result<Plan> {
    let availability = options.availability(robot, path)?;
    let settings = options.settings(robot, path)?;
    let sources = vec![Source::strategy(options.strategy)];
    let problem = ExecuteProblem::new(robot, options.limits, Some(path), &availability, &settings, sources);
    let mut solution = execute(&problem, &ExecuteSettings::of_options(options))?;
    match solution.plans.pop() {
        Some(p) => p.plan,
        None => unreachable!("one source gives one plan"),
    }
}
