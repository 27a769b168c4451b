//! The executed selection of the time criterion: the plan whose executed trajectory is the
//! fastest, among the model optimum and the other strategies' plans.
//!
//! Under [`Criterion::Time`] the exact planner minimises a separable timing model
//! ([`crate::plan::time`]) and certifies that optimum. The model is not the executed duration (it
//! knows neither the path geometry's limits on the tracking speed nor the blends through
//! reconfigurations), so another plan with the same (or a slightly larger) model duration can
//! execute faster. The selection closes that gap
//! by measuring: it plans the **contenders** with the same availability and settings, executes
//! each ([`crate::trajectory::stretches`]) and keeps, per covered stretch, the fastest verified one.
//!
//! # Contenders, in order
//! 1. `exact (time)`: the model optimum (the exact planner under [`Criterion::Time`]);
//! 2. `exact (reconfiguration)`, `exact (label)`: the exact planner under the count criteria;
//!    with a free tool axis also `exact (time, tool angle 0)`, the model optimum among the
//!    candidates at the path's own orientation (so the freedom never makes the selection slower);
//! 3. `paper`, `nearest` (from the home joint vector of the [`StrategyOptions`]);
//! 4. `fixed L` for every label `L` of the candidate set whose plan covers at least one point.
//!
//! Every contender is planned on the same availability (the same candidates at the same indices),
//! so their choices can be combined point by point.
//!
//! # Per stretch
//! A plan with uncovered points executes stretch by stretch (each maximal run of covered points of
//! at least 2 points, from rest to rest). For each stretch of the model optimum, a contender
//! qualifies when it covers every point of the stretch; its trajectory on the stretch is that of
//! its choice restricted to the stretch. The fastest **verified** trajectory wins the stretch (ties,
//! within [`crate::tol::SELECTION_TIE`], go to the earlier contender, the model optimum first; when
//! none verifies the model optimum's stays). Stretches execute independently, so choosing per stretch minimises the sum. The
//! selected plan is the concatenation of the winners' choices (the model optimum's where no
//! stretch is executed: single covered points).
//!
//! The selected plan keeps the model optimum's strategy name (`exact`) and its certificate,
//! unchanged: `certificate.cost` is the model's certified optimum, and the selected plan's
//! `metrics.model_duration` may exceed it (it is the executed duration that was minimised over the
//! contenders). Its `metrics.executed_duration` is the sum of its stretches' executed durations.
//!
//! Above [`crate::tol::MAX_SELECTION_POINTS`] points the selection does not run: the model
//! optimum is returned as it is, without executed duration, and [`Selection::skipped`] says so.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::strategies::strategy;
use crate::candidates::{Availability, Run};
use crate::detour::DetourOptions;
use crate::error::{Error, Result};
use crate::path::ToolPath;
use crate::plan::registry::{StrategyKind, StrategyOptions};
use crate::plan::{plan, Criterion, Exact, Plan, PlanSettings, Problem};
use crate::robot::{LimitSet, Robot};
use crate::tol::MAX_SELECTION_POINTS;
use crate::trajectory::{self, stretches, Stretch, Trajectory};

/// The name of the model optimum among the contenders.
pub const MODEL_OPTIMUM: &str = "exact (time)";

/// The name of the model optimum at the path's own orientation, a contender when the tool axis is
/// free.
pub const FIXED_ORIENTATION: &str = "exact (time, tool angle 0)";

/// What executing took: one stretch's trajectory, or a plan's stretches summed (each covered
/// stretch of at least 2 points timed on its own, from rest to rest).
///
/// # Example
/// ```
/// use ikpath::execute::{execute, Executed, ExecuteProblem, ExecuteSettings, Execution, Source};
/// use ikpath::{path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
/// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
/// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
/// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
/// let problem = ExecuteProblem::new(&robot, LimitSet::Survey, Some(&path), &av, &s, vec![Source::strategy(o.strategy)]);
/// let settings = ExecuteSettings { execution: Execution::Stretches, ..Default::default() };
/// let run = execute(&problem, &settings).unwrap().plans.remove(0);
/// let stretches = run.stretches.unwrap().unwrap();
/// let e = Executed::of(&stretches).unwrap();
/// assert_eq!(e, Executed::of_trajectory(&stretches[0].trajectory));
/// assert!(e.verified && e.duration > 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Executed {
    /// The trajectories' duration, seconds (summed over the stretches).
    pub duration: f64,
    /// Whether every trajectory verified on every sample ([`trajectory::Summary::verified`]).
    pub verified: bool,
}

impl Executed {
    /// What executing one trajectory took.
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// See [`Executed`].
    pub fn of_trajectory(t: &Trajectory) -> Executed {
        Executed {
            duration: t.duration(),
            verified: t.summary().verified.ok,
        }
    }

    /// What executing a plan's stretches took: their durations summed (in path order), verified
    /// when every one verified; `None` for no stretch.
    ///
    /// # Complexity
    /// `O(stretches)`.
    ///
    /// # Example
    /// See [`Executed`].
    pub fn of(stretches: &[Stretch]) -> Option<Executed> {
        if stretches.is_empty() {
            return None;
        }
        Some(Executed {
            duration: stretches.iter().map(|s| s.trajectory.duration()).sum(),
            verified: stretches.iter().all(|s| s.trajectory.summary().verified.ok),
        })
    }
}

/// One contender of the selection: what its plan takes in the model and when executed.
#[derive(Debug, Clone, Serialize)]
pub struct Contender {
    /// Its name: `exact (time)`, `exact (reconfiguration)`, `exact (label)`, `paper`, `nearest`,
    /// `fixed 1`, `fixed 1f`, ...
    pub name: String,
    /// Its whole plan's model duration, seconds ([`crate::plan::Metrics::model_duration`]).
    pub model_duration: Option<f64>,
    /// The sum of its executed durations over the selection's stretches, seconds, when it covers
    /// every one of them and each was executed; `None` otherwise.
    pub executed_duration: Option<f64>,
    /// Whether every stretch it executed verified.
    pub verified: bool,
    /// Per stretch of the selection ([`Selection::stretches`], same order): what executing it took,
    /// `None` where the contender does not cover the stretch (or its trajectory could not be built).
    pub stretches: Vec<Option<Executed>>,
    /// The stretches it won.
    pub chosen: Vec<Run>,
    /// Its plan (not serialised).
    #[serde(skip)]
    pub plan: Plan,
    /// Per stretch of the selection, its executed trajectory, `Some` exactly where
    /// [`Contender::stretches`] is (not serialised). A caller that would execute the same plan on
    /// the same stretches with the same trajectory settings gets these trajectories.
    #[serde(skip)]
    pub trajectories: Vec<Option<Trajectory>>,
}

/// One stretch of the selected plan and the contender that won it.
#[derive(Debug, Clone, Serialize)]
pub struct SelectedStretch {
    /// The stretch, 1-based inclusive.
    pub stretch: Run,
    /// The winner's index in [`Selection::contenders`].
    pub contender: usize,
    /// The winner's name.
    pub name: String,
    /// The winner's executed duration on the stretch, seconds.
    pub executed_duration: f64,
    /// Whether its trajectory verified (false only when no contender's did).
    pub verified: bool,
    /// The executed trajectory of the stretch (not serialised).
    #[serde(skip)]
    pub trajectory: Trajectory,
}

/// Why the selection did not run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Skipped {
    /// The path's points.
    pub points: usize,
    /// The most points the selection runs on ([`MAX_SELECTION_POINTS`]).
    pub max_points: usize,
}

/// The result of the executed selection. Plain data; serialises without the trajectories.
#[derive(Debug, Clone, Serialize)]
pub struct Selection {
    /// The selected plan (see the module docs): strategy `exact`, the model optimum's certificate,
    /// `metrics.executed_duration` filled when the selection ran and executed a stretch. Serialised
    /// as its `strategy`, `metrics` and `certificate` (the per-point candidates are not).
    #[serde(serialize_with = "plan_summary")]
    pub plan: Plan,
    /// The selected plan's executed duration, seconds: the sum over its stretches; `None` when the
    /// selection was skipped or the plan has no stretch of 2 points.
    pub executed_duration: Option<f64>,
    /// The selected plan's stretches, in path order.
    pub stretches: Vec<SelectedStretch>,
    /// The contenders, in the order of the module docs (empty when skipped).
    pub contenders: Vec<Contender>,
    /// `Some` when the path was too long for the selection ([`MAX_SELECTION_POINTS`]): the plan is
    /// the model optimum, unexecuted.
    pub skipped: Option<Skipped>,
}

/// Serialises a plan as its strategy, metrics and certificate.
fn plan_summary<S: serde::Serializer>(plan: &Plan, s: S) -> std::result::Result<S::Ok, S::Error> {
    use serde::ser::SerializeStruct;
    let mut st = s.serialize_struct("Plan", 3)?;
    st.serialize_field("strategy", &plan.strategy)?;
    st.serialize_field("metrics", &plan.metrics)?;
    st.serialize_field("certificate", &plan.certificate)?;
    st.end()
}

impl Selection {
    /// The selected stretches' executed trajectories, in path order.
    pub fn trajectories(&self) -> Vec<Stretch> {
        self.stretches
            .iter()
            .map(|s| Stretch {
                stretch: s.stretch,
                trajectory: s.trajectory.clone(),
            })
            .collect()
    }

    /// The names of the contenders that won a stretch, in contender order, each once.
    pub fn chosen(&self) -> Vec<&str> {
        self.contenders
            .iter()
            .filter(|c| !c.chosen.is_empty())
            .map(|c| c.name.as_str())
            .collect()
    }

    /// The trajectories of `plan`'s covered stretches as this selection already built them: `Some`
    /// when one of its contenders has `plan`'s choice, `plan`'s covered stretches are the
    /// selection's and each was executed. They are the trajectories
    /// [`crate::trajectory::from_plan_stretches`] builds for `plan` on the selection's input (a stretch's
    /// trajectory depends on the plan only through its choice, and on the plan settings only through
    /// the continuity bound and the wrap-awareness, which every criterion shares).
    ///
    /// # Complexity
    /// `O(contenders n)` choice comparisons, then one clone per stretch (cheap: shared data).
    ///
    /// # Example
    /// ```
    /// use ikpath::execute::{select, SelectionInput};
    /// use ikpath::{trajectory, path::experiments::experiment, plan::{Criterion, PlanOptions, StrategyKind}, robot::{LimitSet, Robot}};
    /// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
    /// let o = PlanOptions { criterion: Criterion::Time, limits: LimitSet::Survey, ..Default::default() };
    /// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
    /// let ts = trajectory::Settings::default();
    /// let input = SelectionInput { robot: &robot, limits: LimitSet::Survey, path: &path, availability: &av,
    ///     settings: &s, strategy_options: Default::default(), trajectory: &ts };
    /// let sel = select(&input).unwrap();
    /// // the paper's plan is a contender: its trajectories are the ones its own execution builds
    /// let paper = ikpath::plan::plan(&*ikpath::execute::strategy(StrategyKind::Paper, &Default::default()), &ikpath::plan::Problem::new(&av, &s)).unwrap();
    /// let reused = sel.executed_for(&paper).unwrap();
    /// let built = trajectory::from_plan_stretches(&robot, LimitSet::Survey, &path, &paper, &av, &s, &ts).unwrap();
    /// assert_eq!(reused[0].trajectory.duration(), built[0].trajectory.duration());
    /// ```
    pub fn executed_for(&self, plan: &Plan) -> Option<Vec<Stretch>> {
        let runs: Vec<Run> = self.stretches.iter().map(|s| s.stretch).collect();
        if runs.is_empty() || stretches::covered_stretches(plan) != runs {
            return None;
        }
        let choice = plan.choice();
        let c = self.contenders.iter().find(|c| c.plan.choice() == choice)?;
        runs.iter()
            .zip(&c.trajectories)
            .map(|(&stretch, t)| t.clone().map(|trajectory| Stretch { stretch, trajectory }))
            .collect()
    }
}

/// The selection in brief, as `ikpath plan --json` and `ikpath smooth --json` print it under
/// `time_selection` (and the Python `smooth` summary): the chosen contenders, the trajectory
/// settings of the execution, every contender without its per-stretch rows, why it was skipped.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SelectionReport {
    /// The contenders that won a stretch, in contender order ([`Selection::chosen`]).
    pub chosen: Vec<String>,
    /// The tool-speed cap the plans were executed with, m/s.
    pub speed: f64,
    /// The sample rate, Hz.
    pub rate: f64,
    /// Whether reconfigurations could blend.
    pub blend: bool,
    /// Every contender: name, model and executed seconds, verified, the stretches it won.
    pub contenders: Vec<ContenderReport>,
    /// Set when the path is longer than the selection runs on: the plan is the model optimum.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub skipped: Option<Skipped>,
}

/// One contender in a [`SelectionReport`]: [`Contender`] without its per-stretch rows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContenderReport {
    /// See [`Contender::name`].
    pub name: String,
    /// See [`Contender::model_duration`].
    pub model_duration: Option<f64>,
    /// See [`Contender::executed_duration`].
    pub executed_duration: Option<f64>,
    /// See [`Contender::verified`].
    pub verified: bool,
    /// See [`Contender::chosen`].
    pub chosen: Vec<Run>,
}

impl Selection {
    /// The selection in brief, with the trajectory settings it was executed with.
    ///
    /// # Example
    /// ```
    /// use ikpath::execute::{MODEL_OPTIMUM, select, SelectionInput};
    /// use ikpath::{trajectory, candidates::CandidateSet, path::experiments, plan::{Criterion, PlanOptions}, robot::{LimitSet, Robot}};
    /// let robot = Robot::akb_irv1();
    /// let path = experiments::experiment(1, 30).unwrap();
    /// let options = PlanOptions { limits: LimitSet::Survey, candidates: CandidateSet::All8,
    ///     criterion: Criterion::Time, ..PlanOptions::default() };
    /// let (av, s) = (options.availability(&robot, &path).unwrap(), options.settings(&robot, &path).unwrap());
    /// let ts = trajectory::Settings::default();
    /// let input = SelectionInput { robot: &robot, limits: LimitSet::Survey, path: &path, availability: &av,
    ///     settings: &s, strategy_options: Default::default(), trajectory: &ts };
    /// let report = select(&input).unwrap().report(&ts);
    /// assert_eq!(report.contenders[0].name, MODEL_OPTIMUM);
    /// assert!(!report.chosen.is_empty() && report.skipped.is_none());
    /// ```
    pub fn report(&self, settings: &trajectory::Settings) -> SelectionReport {
        SelectionReport {
            chosen: self.chosen().into_iter().map(String::from).collect(),
            speed: settings.speed,
            rate: settings.rate,
            blend: settings.blend.enabled,
            contenders: self
                .contenders
                .iter()
                .map(|c| ContenderReport {
                    name: c.name.clone(),
                    model_duration: c.model_duration,
                    executed_duration: c.executed_duration,
                    verified: c.verified,
                    chosen: c.chosen.clone(),
                })
                .collect(),
            skipped: self.skipped,
        }
    }
}

/// What the selection runs on. The availability must be the one `settings` and `path` belong to.
#[derive(Debug, Clone, Copy)]
pub struct SelectionInput<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The joint-limit set the availability was computed in (and trajectories are verified in).
    pub limits: LimitSet,
    /// The path, one pose per availability point.
    pub path: &'a ToolPath,
    /// The candidates per point (joint values required).
    pub availability: &'a Availability,
    /// The plan settings, with the path's timing model; the criterion is set per contender.
    pub settings: &'a PlanSettings,
    /// The options of `fixed` (its label is replaced per contender) and `nearest` (the home).
    pub strategy_options: StrategyOptions,
    /// How the plans are executed; in a cell its checker ([`trajectory::Settings::checker`]) also
    /// checks the exact planner's motions.
    pub trajectory: &'a trajectory::Settings,
}

/// One contender's plan with the settings it was planned (and is executed) with.
struct Planned {
    name: String,
    settings: PlanSettings,
    plan: Plan,
}

/// The executed selection on `input` (see the module docs).
///
/// # Errors
/// [`Error::InvalidSetting`] (field `availability`) when the availability and the path differ in
/// length; as [`crate::plan::plan`] (a settings without timing model: `criterion`; an availability
/// without joint values), [`trajectory::Settings::validate`], and the model optimum's trajectory
/// ([`crate::trajectory::stretch`]). A contender that cannot plan is an error; one whose trajectory
/// cannot be built only loses its stretch.
///
/// # Complexity
/// `k + 1` plans (`k` = 3 + the labels of the candidate set, + 1 with a free tool axis: the exact
/// planner three or four times, each
/// `O(sum_i |C_i| |C_{i+1}|)`, and the baselines) and up to `k + 1` trajectory builds per stretch
/// (identical choices are built once), run in parallel.
///
/// # Example
/// ```
/// use ikpath::execute::{MODEL_OPTIMUM, select, SelectionInput};
/// use ikpath::{trajectory, path::experiments::experiment, plan::{Criterion, PlanOptions}, robot::{LimitSet, Robot}};
/// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
/// let o = PlanOptions { criterion: Criterion::Time, limits: LimitSet::Survey, ..Default::default() };
/// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
/// let ts = trajectory::Settings::default();
/// let input = SelectionInput { robot: &robot, limits: LimitSet::Survey, path: &path, availability: &av,
///     settings: &s, strategy_options: Default::default(), trajectory: &ts };
/// let sel = select(&input).unwrap();
/// assert_eq!(sel.contenders[0].name, MODEL_OPTIMUM);
/// let fastest = sel.executed_duration.unwrap();
/// for c in &sel.contenders {
///     if let (Some(d), true) = (c.executed_duration, c.verified) {
///         assert!(fastest <= d);
///     }
/// }
/// assert_eq!(sel.plan.metrics.executed_duration, Some(fastest));
/// ```
pub fn select(input: &SelectionInput<'_>) -> Result<Selection> {
    let av = input.availability;
    if av.len() != input.path.len() {
        return Err(Error::invalid_setting(
            "availability",
            format!("{} points", av.len()),
            format!("the path has {} points", input.path.len()),
        ));
    }
    let with = |criterion| PlanSettings {
        criterion,
        ..input.settings.clone()
    };
    let time_settings = with(Criterion::Time);
    let checker = input.trajectory.checker.as_deref();
    let detours = DetourOptions {
        settings: input.trajectory.detour,
        limits: input.robot.limits_for(input.limits),
    };
    let model = plan(
        &Exact::default(),
        &Problem::new(av, &time_settings)
            .with_checker(checker)
            .with_detours(Some(&detours)),
    )?;
    if av.len() > MAX_SELECTION_POINTS {
        return Ok(Selection {
            plan: model,
            executed_duration: None,
            stretches: Vec::new(),
            contenders: Vec::new(),
            skipped: Some(Skipped {
                points: av.len(),
                max_points: MAX_SELECTION_POINTS,
            }),
        });
    }
    input.trajectory.validate()?;
    let contenders = contenders(input, model, &time_settings)?;
    let runs = stretches::covered_stretches(&contenders[0].plan);
    let executed = execute_contenders(input, &contenders, &runs)?;

    // Per stretch, the fastest verified contender (ties, within `tol::SELECTION_TIE`, to the earlier
    // one, the model optimum first).
    let winners: Vec<usize> = (0..runs.len())
        .map(|s| {
            let mut best: Option<(usize, f64)> = None;
            for (c, row) in executed.iter().enumerate() {
                if let Some(t) = row[s].as_ref().filter(|t| t.summary().verified.ok) {
                    if best.map_or(true, |(_, d)| t.duration() < d - crate::tol::SELECTION_TIE) {
                        best = Some((c, t.duration()));
                    }
                }
            }
            best.map_or(0, |(c, _)| c)
        })
        .collect();

    let model = &contenders[0].plan;
    let mut choice = model.choice();
    for (s, &c) in winners.iter().enumerate() {
        let range = runs[s].first - 1..runs[s].last;
        choice[range.clone()].copy_from_slice(&contenders[c].plan.choice()[range]);
    }
    let mut selected = if winners.iter().all(|&c| c == 0) {
        model.clone()
    } else {
        let p = Plan::from_choice(model.strategy.clone(), av, &time_settings, choice)?;
        match &model.certificate {
            Some(cert) => p.with_certificate(cert.clone()),
            None => p,
        }
    };
    let selected_stretches: Vec<SelectedStretch> = winners
        .iter()
        .enumerate()
        .map(|(s, &c)| {
            // The model optimum's own trajectory always exists (its errors were returned above).
            let t = executed[c][s]
                .clone()
                .unwrap_or_else(|| unreachable!("a winner was executed"));
            SelectedStretch {
                stretch: runs[s],
                contender: c,
                name: contenders[c].name.clone(),
                executed_duration: t.duration(),
                verified: t.summary().verified.ok,
                trajectory: t,
            }
        })
        .collect();
    let executed_duration =
        (!selected_stretches.is_empty()).then(|| selected_stretches.iter().map(|s| s.executed_duration).sum());
    if let Some(d) = executed_duration {
        selected.metrics = selected.metrics.with_executed_duration(d);
    }
    let rows = contenders
        .into_iter()
        .zip(executed)
        .enumerate()
        .map(|(c, (p, row))| {
            let stretches: Vec<Option<Executed>> =
                row.iter().map(|t| t.as_ref().map(Executed::of_trajectory)).collect();
            let all = stretches.iter().all(Option::is_some);
            Contender {
                name: p.name,
                model_duration: p.plan.metrics.model_duration,
                executed_duration: (all && !stretches.is_empty())
                    .then(|| stretches.iter().flatten().map(|e| e.duration).sum()),
                verified: stretches.iter().flatten().all(|e| e.verified),
                chosen: (0..runs.len()).filter(|&s| winners[s] == c).map(|s| runs[s]).collect(),
                stretches,
                plan: p.plan,
                trajectories: row,
            }
        })
        .collect();
    Ok(Selection {
        plan: selected,
        executed_duration,
        stretches: selected_stretches,
        contenders: rows,
        skipped: None,
    })
}

/// The contenders' plans, in the order of the module docs, the model optimum first.
fn contenders(input: &SelectionInput<'_>, model: Plan, time_settings: &PlanSettings) -> Result<Vec<Planned>> {
    let av = input.availability;
    let mut out = vec![Planned {
        name: MODEL_OPTIMUM.into(),
        settings: time_settings.clone(),
        plan: model,
    }];
    for criterion in [Criterion::Reconfiguration, Criterion::Label] {
        let settings = PlanSettings {
            criterion,
            ..time_settings.clone()
        };
        let checker = input.trajectory.checker.as_deref();
        let detours = DetourOptions {
            settings: input.trajectory.detour,
            limits: input.robot.limits_for(input.limits),
        };
        let plan = plan(
            &Exact::default(),
            &Problem::new(av, &settings)
                .with_checker(checker)
                .with_detours(Some(&detours)),
        )?;
        let name = format!("exact ({})", criterion.name());
        out.push(Planned { name, settings, plan });
    }
    if let Some(fixed) = fixed_orientation(av, time_settings, input.trajectory.checker.as_deref())? {
        out.push(Planned {
            name: FIXED_ORIENTATION.into(),
            settings: time_settings.clone(),
            plan: fixed,
        });
    }
    let problem = Problem::new(av, time_settings);
    for kind in [StrategyKind::Paper, StrategyKind::Nearest] {
        let plan = plan(&*strategy(kind, &input.strategy_options), &problem)?;
        out.push(Planned {
            name: kind.name().into(),
            settings: time_settings.clone(),
            plan,
        });
    }
    for &label in av.set().branches() {
        let options = StrategyOptions {
            fixed: label,
            ..input.strategy_options
        };
        let plan = plan(&*strategy(StrategyKind::Fixed, &options), &problem)?;
        if plan.points().iter().any(Option::is_some) {
            out.push(Planned {
                name: format!("fixed {}", label.label()),
                settings: time_settings.clone(),
                plan,
            });
        }
    }
    Ok(out)
}

/// With a free tool axis (some candidate turned about the tool z axis), the model optimum among the
/// candidates at the path's own orientation (tool angle 0) only, as a plan on the whole
/// availability: the plan a fixed orientation gives, so that the freedom never makes the selection
/// slower. `None` at a fixed orientation (every candidate at angle 0: it would be the model
/// optimum itself).
fn fixed_orientation(
    av: &Availability,
    time_settings: &PlanSettings,
    checker: Option<&crate::collision::Checker>,
) -> Result<Option<Plan>> {
    if av.points().iter().flatten().all(|c| c.tool_angle == 0.0) {
        return Ok(None);
    }
    // Per point, the indices of its angle-0 candidates in the whole availability.
    let index: Vec<Vec<usize>> = av
        .points()
        .iter()
        .map(|p| (0..p.len()).filter(|&k| p[k].tool_angle == 0.0).collect())
        .collect();
    let points = av
        .points()
        .iter()
        .zip(&index)
        .map(|(p, ks)| ks.iter().map(|&k| p[k]).collect())
        .collect();
    let sub = Availability::new(av.set(), points)?;
    let p = plan(
        &Exact::default(),
        &Problem::new(&sub, time_settings).with_checker(checker),
    )?;
    let choice = p.choice().iter().zip(&index).map(|(k, ks)| k.map(|k| ks[k])).collect();
    Ok(Some(Plan::from_choice(p.strategy, av, time_settings, choice)?))
}

/// Per contender, per stretch: its trajectory on the stretch, `None` where it does not cover the
/// stretch or its trajectory could not be built. A contender whose choice on a stretch equals an
/// earlier contender's shares that trajectory (a trajectory depends on the plan settings only
/// through the continuity bound and the wrap-awareness, which all contenders share).
fn execute_contenders(
    input: &SelectionInput<'_>,
    contenders: &[Planned],
    runs: &[Run],
) -> Result<Vec<Vec<Option<Trajectory>>>> {
    let choices: Vec<Vec<Option<usize>>> = contenders.iter().map(|p| p.plan.choice()).collect();
    // For each (contender, stretch): the contender whose trajectory it uses, or None.
    let source: Vec<Vec<Option<usize>>> = (0..contenders.len())
        .map(|c| {
            runs.iter()
                .map(|r| {
                    let range = r.first - 1..r.last;
                    let mine = &choices[c][range.clone()];
                    if mine.iter().any(Option::is_none) {
                        return None;
                    }
                    Some((0..c).find(|&e| choices[e][range.clone()] == *mine).unwrap_or(c))
                })
                .collect()
        })
        .collect();
    let jobs: Vec<(usize, usize)> = (0..contenders.len())
        .flat_map(|c| (0..runs.len()).map(move |s| (c, s)))
        .filter(|&(c, s)| source[c][s] == Some(c))
        .collect();
    let built: Vec<((usize, usize), Result<Trajectory>)> = jobs
        .par_iter()
        .map(|&(c, s)| {
            let p = &contenders[c];
            let t = stretches::stretch(
                input.robot,
                input.limits,
                input.path,
                &p.plan,
                input.availability,
                &p.settings,
                input.trajectory,
                runs[s],
            );
            ((c, s), t)
        })
        .collect();
    let mut own: Vec<Vec<Option<Trajectory>>> = vec![vec![None; runs.len()]; contenders.len()];
    for ((c, s), t) in built {
        match t {
            Ok(t) => own[c][s] = Some(t),
            Err(e) if c == 0 => return Err(e),
            Err(_) => {}
        }
    }
    Ok((0..contenders.len())
        .map(|c| {
            (0..runs.len())
                .map(|s| source[c][s].and_then(|e| own[e][s].clone()))
                .collect()
        })
        .collect())
}
