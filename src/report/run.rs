//! Running scenarios: sample -> availability -> every strategy's plan and its executed
//! trajectories (the execute layer, [`crate::execute::execute`]), with the timings kept apart from
//! the results (results are deterministic, timings are not).

use std::time::Instant;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::scenario::{PathSource, Scenario};
use crate::candidates::Availability;
use crate::error::Result;
use crate::execute::{execute, ExecuteProblem, ExecuteSettings, ExecuteSolution, ExecutedPlan, Execution, Source};
use crate::kinematics::fk;
use crate::path::random::{random_path, RandomPathSettings};
use crate::path::{experiments, io, ToolPath};
use crate::plan::registry::{StrategyKind, StrategyOptions};
use crate::plan::{Cost, Criterion, Metrics, Plan, PlanSettings};
use crate::trajectory::{self, Stretch};

pub use crate::execute::Executed;

/// How scenarios are run. Plain data with `Default`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunSettings {
    /// `reproduce --quick`: random suites shrink to their `quick_count`.
    pub quick: bool,
    /// Base trajectory settings; each scenario's tool speed replaces `speed`.
    pub trajectory: trajectory::Settings,
}

/// The executed trajectory of one covered stretch of a plan (the whole path when the plan is
/// feasible).
pub type SmoothOutcome = trajectory::Stretch;

/// One strategy on one path.
#[derive(Debug, Clone)]
pub struct StrategyResult {
    /// Which strategy.
    pub strategy: StrategyKind,
    /// Its plan, or why it could not plan (for example `nearest` without joint values).
    pub plan: std::result::Result<Plan, String>,
    /// The executed trajectory, where it ran (a plan with joint values, smoothing enabled): one
    /// outcome per covered stretch of at least 2 points, each timed on its own (an infeasible plan
    /// cannot be followed across its uncovered points), or why it could not run.
    pub smoothing: Option<std::result::Result<Vec<SmoothOutcome>, String>>,
    /// For the exact planner: the optimal cost its dynamic programme certifies (primary count,
    /// weighted joint travel), a correctness witness beside the metrics.
    pub witness: Option<Cost>,
    /// Worst FK residual of the plan's joint values against the path poses (metres, radians), a
    /// correctness witness; `None` without a path or joint values.
    pub fk_residual: Option<(f64, f64)>,
    /// Wall time of planning, seconds (timings only).
    pub plan_time_s: f64,
    /// Wall time of building the trajectories, seconds (timings only).
    pub smooth_time_s: f64,
}

/// A single-path scenario's result.
#[derive(Debug, Clone)]
pub struct SingleResult {
    /// The path, when the source gives one (published availability does not).
    pub path: Option<ToolPath>,
    /// Availability along it.
    pub availability: Availability,
    /// The plan settings used (criterion, continuity bound, wrap).
    pub settings: PlanSettings,
    /// The nominal time step, seconds, when a path is known.
    pub time_step: Option<f64>,
    /// One result per strategy, in the scenario's order.
    pub strategies: Vec<StrategyResult>,
    /// The exact planner under the time criterion beside the scenario's own criterion (its
    /// `strategy` is [`StrategyKind::Exact`]), executed where the scenario executes its plans;
    /// `None` when the scenario's criterion is time (its exact entry is the time plan) or without a
    /// timing model ([`time_beside`]).
    pub exact_time: Option<StrategyResult>,
    /// Wall time of computing availability, seconds (timings only).
    pub availability_time_s: f64,
    /// In a cell (a scenario with a `scene`): the plans made without it, executed in the cell.
    /// [`SingleResult::availability`] and [`SingleResult::strategies`] are then the cell's (clear
    /// candidates, certified motions, trajectories verified against the scene).
    pub cell: Option<CellResult>,
}

/// A single scenario in a cell: the same strategies planned without the scene (on every
/// candidate, as the paper's rule is published), their trajectories checked against it.
#[derive(Debug, Clone)]
pub struct CellResult {
    /// The candidates the scene removed (its vertex filter).
    pub colliding_candidates: usize,
    /// Per strategy (scenario order), its plan without the scene and its executed stretches (their
    /// summaries without the scene check).
    pub blind: Vec<StrategyResult>,
    /// Per blind strategy, per executed stretch, the scene check of its trajectory
    /// ([`trajectory::clearance::check`]).
    pub blind_checks: Vec<Vec<trajectory::clearance::ClearanceCheck>>,
}

/// One path of a suite: the metrics of every strategy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuiteEntry {
    /// The seed of this path (or availability table).
    pub seed: u64,
    /// Number of points with no candidate at all.
    pub uncoverable: usize,
    /// Per strategy (scenario order), its metrics or why it could not plan.
    pub metrics: Vec<(StrategyKind, std::result::Result<Metrics, String>)>,
    /// Per strategy (scenario order), its plan's executed trajectory: `None` where smoothing is off
    /// for the scenario, the source has no joint values (random availability tables), the plan
    /// failed, or its trajectory could not be built.
    pub executed: Vec<Option<Executed>>,
    /// The exact planner's plan under the time criterion, beside the scenario's own criterion
    /// (`None` when the scenario's criterion is time, or without a timing model).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exact_time: Option<TimePlan>,
}

/// The exact planner's plan under the time criterion beside a suite's own criterion, and its
/// execution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimePlan {
    /// Its metrics (the model duration among them), or why it could not plan.
    pub metrics: std::result::Result<Metrics, String>,
    /// Its executed trajectory, as [`SuiteEntry::executed`].
    pub executed: Option<Executed>,
    /// The certified least model duration (the exact planner's certificate under the time
    /// criterion), seconds, for a plan covering every point; the plan itself is the executed
    /// selection ([`crate::execute::selection`]) where the scenario executes its plans, whose model
    /// duration may exceed it.
    pub model_optimum: Option<f64>,
}

/// A suite scenario's result.
#[derive(Debug, Clone)]
pub struct SuiteResult {
    /// One entry per path, in seed order.
    pub entries: Vec<SuiteEntry>,
    /// Per path (as `entries`), what each of its plans took ([`SuitePath::times`]; timings only).
    pub times: Vec<Vec<PlanTimes>>,
    /// Wall time of the whole suite, seconds (timings only).
    pub time_s: f64,
}

/// What a scenario produced.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// One path (or published availability).
    Single(Box<SingleResult>),
    /// A suite of random paths or availability tables.
    Suite(SuiteResult),
}

/// A scenario with its outcome.
#[derive(Debug, Clone)]
pub struct ScenarioResult {
    /// The scenario.
    pub scenario: Scenario,
    /// Its outcome.
    pub outcome: Outcome,
    /// Wall time, seconds (timings only).
    pub time_s: f64,
}

/// The primary count of a plan under a criterion: label switches, or reconfigurations (label
/// switches where no joint values are known; also under the time criterion, whose primary is the
/// model duration).
pub fn primary_count(m: &Metrics, criterion: Criterion) -> usize {
    m.primary_count(criterion)
}

/// Runs one scenario.
///
/// # Errors
/// Only for malformed input (an unreadable path or availability file, invalid settings). A strategy
/// that cannot plan, or a smoothing that cannot run, is recorded in the result, not an error.
///
/// # Complexity
/// Availability `O(n)` IK calls; then [`crate::execute::execute`]: each strategy its own cost, per
/// plan its trajectory ([`crate::trajectory::build`]).
///
/// # Example
/// ```
/// use ikpath::report::{Outcome, run_scenario, RunSettings, Scenario};
/// let s = Scenario::from_toml_str("name = \"demo\"\nlimits = \"survey\"\n[path]\nexperiment = 1\npoints = 20\n[smoothing]\nenabled = false\n", "demo.toml".as_ref()).unwrap();
/// let r = run_scenario(&s, &RunSettings::default()).unwrap();
/// let Outcome::Single(single) = r.outcome else { panic!() };
/// assert_eq!(single.strategies.len(), 4);
/// ```
pub fn run_scenario(scenario: &Scenario, settings: &RunSettings) -> Result<ScenarioResult> {
    let start = Instant::now();
    let outcome = match &scenario.source {
        PathSource::Experiment { number, points } => {
            let path = experiments::experiment(*number, *points)?;
            Outcome::Single(Box::new(run_path(scenario, settings, Some(path), None)?))
        }
        PathSource::File(f) => {
            let origin = f.display().to_string();
            let text = crate::builtin::read_to_string(f)?;
            let path = if f.extension().is_some_and(|e| e.eq_ignore_ascii_case("json")) {
                io::parse_json(&text, &origin)?
            } else {
                io::parse_csv(&text, &origin)?
            };
            Outcome::Single(Box::new(run_path(scenario, settings, Some(path), None)?))
        }
        PathSource::Availability(f) => {
            let a = Availability::parse_json(&crate::builtin::read_to_string(f)?, &f.display().to_string())?;
            Outcome::Single(Box::new(run_path(scenario, settings, None, Some(a))?))
        }
        PathSource::Random {
            seed,
            count,
            quick_count,
            points,
        } => {
            let n = if settings.quick { *quick_count } else { *count };
            Outcome::Suite(run_suite(scenario, settings, *seed, n, *points, false)?)
        }
        PathSource::RandomAvailability {
            seed,
            count,
            quick_count,
            points,
        } => {
            let n = if settings.quick { *quick_count } else { *count };
            Outcome::Suite(run_suite(scenario, settings, *seed, n, *points, true)?)
        }
    };
    Ok(ScenarioResult {
        scenario: scenario.clone(),
        outcome,
        time_s: start.elapsed().as_secs_f64(),
    })
}

fn run_path(
    scenario: &Scenario,
    settings: &RunSettings,
    path: Option<ToolPath>,
    published: Option<Availability>,
) -> Result<SingleResult> {
    let t0 = Instant::now();
    let (availability, time_step) = match (&path, published) {
        (Some(p), _) => (
            Availability::compute_with(
                &scenario.robot,
                p,
                scenario.limits,
                scenario.candidates,
                scenario.tool_axis.or(p.tool_axis()).as_ref(),
            )?,
            Some(scenario.time_step(p)?),
        ),
        (None, Some(a)) => (a, None),
        (None, None) => unreachable!("a single scenario has a path or availability"),
    };
    // In a cell: the clear candidates (the full availability is the blind plans')
    let checker = scenario.cell.shared_checker();
    let (availability, full, colliding) = match &checker {
        Some(c) => {
            let (clear, removed) = availability.without_collisions(c)?;
            (clear, Some(availability), removed.len())
        }
        None => (availability, None, 0),
    };
    let availability_time_s = t0.elapsed().as_secs_f64();
    let plan_settings = match &path {
        Some(p) => PlanSettings::for_path(
            &scenario.robot,
            scenario.limits,
            scenario.criterion,
            p,
            &scenario.timing,
        )?,
        None => PlanSettings::for_robot(&scenario.robot, scenario.limits, scenario.criterion, time_step)?,
    };
    let shared = checker.clone().map(trajectory::SharedChecker);
    let solution = execute_all(scenario, settings, path.as_ref(), &availability, &plan_settings, shared)?;
    let cell = match (&checker, &full) {
        (Some(c), Some(full)) => Some(blind_in_cell(
            scenario,
            settings,
            path.as_ref(),
            full,
            &plan_settings,
            c,
            colliding,
        )?),
        _ => None,
    };
    let kinds = scenario
        .strategies
        .iter()
        .copied()
        .chain(time_beside(&plan_settings).then_some(StrategyKind::Exact));
    let mut results: Vec<StrategyResult> = solution
        .plans
        .into_iter()
        .zip(kinds)
        .map(|(run, kind)| strategy_result(scenario, path.as_ref(), &availability, kind, run))
        .collect();
    let exact_time = time_beside(&plan_settings).then(|| results.pop()).flatten();
    Ok(SingleResult {
        path,
        availability,
        settings: plan_settings,
        time_step,
        strategies: results,
        exact_time,
        availability_time_s,
        cell,
    })
}

/// The scenario's strategies planned without the scene on every candidate, executed as without
/// it, each executed stretch then checked against the scene.
fn blind_in_cell(
    scenario: &Scenario,
    settings: &RunSettings,
    path: Option<&ToolPath>,
    full: &Availability,
    plan_settings: &PlanSettings,
    checker: &crate::collision::Checker,
    colliding_candidates: usize,
) -> Result<CellResult> {
    let mut plans = execute_all(scenario, settings, path, full, plan_settings, None)?.plans;
    plans.truncate(scenario.strategies.len());
    let blind: Vec<StrategyResult> = plans
        .into_iter()
        .zip(scenario.strategies.iter().copied())
        .map(|(run, kind)| strategy_result(scenario, path, full, kind, run))
        .collect();
    let acceleration = trajectory::RateLimits::of_robot(&scenario.robot)
        .ok()
        .map(|r| r.acceleration);
    let blind_checks = blind
        .iter()
        .map(|b| match (&b.smoothing, &acceleration) {
            (Some(Ok(parts)), Some(a)) => parts
                .iter()
                .map(|p| {
                    let samples = p.trajectory.samples()?;
                    Ok(trajectory::clearance::check(&p.trajectory, &samples, checker, a))
                })
                .collect::<Result<Vec<_>>>(),
            _ => Ok(Vec::new()),
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(CellResult {
        colliding_candidates,
        blind,
        blind_checks,
    })
}

/// Whether the report plans the exact planner under the time criterion beside plans under
/// `settings`' own criterion: when that criterion is not time and there is a timing model.
fn time_beside(settings: &PlanSettings) -> bool {
    settings.criterion != Criterion::Time && settings.time.is_some()
}

/// Plans and executes every plan of a scenario on one path or availability table
/// ([`crate::execute::execute`]): every strategy of the scenario under its criterion, then the time
/// plan beside it ([`time_beside`]); executed where the scenario executes its plans (smoothing on),
/// the time criterion's exact plan being the executed selection there.
fn execute_all(
    scenario: &Scenario,
    settings: &RunSettings,
    path: Option<&ToolPath>,
    availability: &Availability,
    plan_settings: &PlanSettings,
    checker: Option<trajectory::SharedChecker>,
) -> Result<ExecuteSolution> {
    let mut sources: Vec<Source> = scenario.strategies.iter().map(|&k| Source::strategy(k)).collect();
    if time_beside(plan_settings) {
        sources.push(Source::exact_time());
    }
    let problem = ExecuteProblem::new(
        &scenario.robot,
        scenario.limits,
        path,
        availability,
        plan_settings,
        sources,
    )
    .with_checker(checker);
    let enabled = scenario.smoothing.enabled;
    let execute_settings = ExecuteSettings {
        execution: match (enabled, scenario.ends.is_empty()) {
            (false, _) => Execution::Never,
            (true, true) => Execution::Stretches,
            // from the start to home: one trajectory of the whole path per plan
            (true, false) => Execution::Joined,
        },
        trajectory: trajectory::Settings {
            speed: scenario.timing.tool_speed,
            ends: scenario.ends,
            detour: crate::detour::DetourSettings {
                budget_ms: scenario.detour_budget.or(settings.trajectory.detour.budget_ms),
                ..settings.trajectory.detour
            },
            ..settings.trajectory.clone()
        },
        executed_selection: enabled,
        strategy_options: StrategyOptions::default(),
    };
    execute(&problem, &execute_settings)
}

/// One plan's entry in a single scenario's result, with its correctness witnesses.
fn strategy_result(
    scenario: &Scenario,
    path: Option<&ToolPath>,
    availability: &Availability,
    strategy: StrategyKind,
    run: ExecutedPlan,
) -> StrategyResult {
    let plan = run.plan.map_err(|e| e.to_string());
    StrategyResult {
        strategy,
        witness: plan.as_ref().ok().and_then(|p| p.certificate.as_ref()).map(|c| c.cost),
        fk_residual: match (&plan, path) {
            (Ok(p), Some(path)) if availability.has_joints() => Some(residual(scenario, path, p)),
            _ => None,
        },
        smoothing: match run.joined {
            // from the start to home: the one trajectory, as one stretch of the whole path
            Some(joined) if !scenario.ends.is_empty() => Some(joined.map_err(|e| e.to_string()).map(|t| {
                vec![Stretch {
                    stretch: crate::candidates::Run {
                        first: 1,
                        last: availability.len(),
                    },
                    trajectory: t,
                }]
            })),
            _ => run.stretches.map(|r| r.map_err(|e| e.to_string())),
        },
        plan,
        plan_time_s: run.plan_time_s,
        smooth_time_s: run.execute_time_s,
    }
}

/// Worst FK residual of a plan's joint values against the poses it reaches (the path's, turned by
/// each point's tool angle): (metres, radians).
fn residual(scenario: &Scenario, path: &ToolPath, plan: &Plan) -> (f64, f64) {
    let mut worst = (0.0f64, 0.0f64);
    for i in 0..plan.len() {
        if let (Some(q), Some(pose)) = (plan.joints(i), plan.pose(i, path)) {
            if let Ok(p) = fk(&scenario.robot, &q) {
                let (dp, dr) = p.distance(&pose);
                worst = (worst.0.max(dp), worst.1.max(dr));
            }
        }
    }
    worst
}

fn run_suite(
    scenario: &Scenario,
    run: &RunSettings,
    seed: u64,
    count: usize,
    points: usize,
    tables: bool,
) -> Result<SuiteResult> {
    run_paths(scenario, run, seed, 0..count, points, tables)
}

/// The paths `range` (0-based; path `k` has seed `seed + k`, wrapping at `2^64`) of a suite of
/// `points`-point random paths (random availability tables with `tables`), in parallel on the
/// current rayon pool, in seed order ([`suite_path`] each).
///
/// # Errors
/// The first path's error, in seed order.
///
/// # Complexity
/// One [`suite_path`] per path.
///
/// # Example
/// See [`crate::report::seeds::run_range`].
pub fn run_paths(
    scenario: &Scenario,
    run: &RunSettings,
    seed: u64,
    range: std::ops::Range<usize>,
    points: usize,
    tables: bool,
) -> Result<SuiteResult> {
    let start = Instant::now();
    let paths: Vec<Result<SuitePath>> = range
        .into_par_iter()
        // documented as seed + k; wraps at 2^64
        .map(|k| suite_path(scenario, run, seed.wrapping_add(k as u64), points, tables))
        .collect();
    let (entries, times) = paths
        .into_iter()
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .map(|p| (p.entry, p.times))
        .unzip();
    Ok(SuiteResult {
        entries,
        times,
        time_s: start.elapsed().as_secs_f64(),
    })
}

/// What one plan of a suite path took, seconds (timings only: they vary from run to run).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlanTimes {
    /// Planning ([`ExecutedPlan::plan_time_s`]).
    pub plan_s: f64,
    /// Executing ([`ExecutedPlan::execute_time_s`]).
    pub execute_s: f64,
}

/// One path of a suite with what its plans took.
#[derive(Debug, Clone)]
pub struct SuitePath {
    /// The path's result, a function of the scenario and the seed alone.
    pub entry: SuiteEntry,
    /// Per plan, in the order of [`SuiteEntry::metrics`], then the time plan where there is one.
    pub times: Vec<PlanTimes>,
}

/// One path of a suite scenario: the random path (or availability table, `tables`) of `seed` with
/// `points` points, every strategy's plan of it and, where the scenario executes its plans, their
/// executed trajectories. The result depends on the scenario and the seed alone, so a suite run
/// over any partition of its seeds gives the same entries, bit for bit.
///
/// # Errors
/// As [`run_scenario`] (a path that cannot be generated, invalid settings); a strategy that cannot
/// plan is recorded in the entry.
///
/// # Complexity
/// Availability `O(points)` IK calls, then every strategy's plan and execution.
pub fn suite_path(scenario: &Scenario, run: &RunSettings, seed: u64, points: usize, tables: bool) -> Result<SuitePath> {
    let s = seed;
    let (availability, settings, path) = if tables {
        let a = Availability::random_coverable(s, points, scenario.candidates, 3)?;
        let st = PlanSettings::for_robot(&scenario.robot, scenario.limits, scenario.criterion, None)?;
        (a, st, None)
    } else {
        let path = random_path(
            &scenario.robot,
            &RandomPathSettings {
                seed: s,
                points,
                ..RandomPathSettings::default()
            },
        )?;
        let a = Availability::compute_with(
            &scenario.robot,
            &path,
            scenario.limits,
            scenario.candidates,
            scenario.tool_axis.as_ref(),
        )?;
        let a = match scenario.cell.checker() {
            Some(c) => a.without_collisions(c)?.0,
            None => a,
        };
        scenario.time_step(&path)?; // the scenario's error (file and line) for a bad timing
        let st = PlanSettings::for_path(
            &scenario.robot,
            scenario.limits,
            scenario.criterion,
            &path,
            &scenario.timing,
        )?;
        (a, st, Some(path))
    };
    let checker = scenario.cell.shared_checker().map(trajectory::SharedChecker);
    let mut plans = execute_all(scenario, run, path.as_ref(), &availability, &settings, checker)?.plans;
    let times: Vec<PlanTimes> = plans
        .iter()
        .map(|p| PlanTimes {
            plan_s: p.plan_time_s,
            execute_s: p.execute_time_s,
        })
        .collect();
    let exact_time = time_beside(&settings).then(|| plans.pop()).flatten().map(|t| {
        let executed = t.executed();
        let planned = t.plan.map_err(|e| e.to_string());
        TimePlan {
            model_optimum: planned
                .as_ref()
                .ok()
                .filter(|p| p.metrics.feasible)
                .and_then(|p| p.certificate.as_ref())
                .map(|c| c.cost.primary),
            metrics: planned.map(|p| p.metrics),
            executed,
        }
    });
    let (metrics, executed) = scenario
        .strategies
        .iter()
        .zip(plans)
        .map(|(&kind, p)| {
            let executed = p.executed();
            ((kind, p.plan.map(|p| p.metrics).map_err(|e| e.to_string())), executed)
        })
        .unzip();
    Ok(SuitePath {
        entry: SuiteEntry {
            seed: s,
            uncoverable: availability.uncovered().iter().map(|r| r.len()).sum(),
            metrics,
            executed,
            exact_time,
        },
        times,
    })
}

/// Win / tie / loss of the exact planner against one baseline over a suite.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Comparison {
    /// The baseline.
    pub baseline: String,
    /// Paths where the exact plan is strictly better: fewer uncovered points, or as many and fewer
    /// primary switches.
    pub wins: usize,
    /// Paths with equal (uncovered points, primary switches).
    pub ties: usize,
    /// Paths where the exact plan is worse. The exact planner is optimal, so a non-zero count here is
    /// a bug, and the report says so.
    pub losses: usize,
    /// Paths where the baseline could not plan at all.
    pub not_run: usize,
    /// Per path where both cover the same points: baseline's primary count minus the exact one.
    pub savings: Vec<i64>,
    /// Points the baseline leaves uncovered although a candidate exists, summed over the suite.
    pub extra_uncovered: usize,
}

/// Compares the exact planner with every other strategy over a suite.
///
/// # Example
/// ```
/// let r = ikpath::report::compare_suite(&[], ikpath::plan::Criterion::Label);
/// assert!(r.is_empty());
/// ```
pub fn compare_suite(entries: &[SuiteEntry], criterion: Criterion) -> Vec<Comparison> {
    let Some(first) = entries.first() else {
        return Vec::new();
    };
    let baselines: Vec<StrategyKind> = first
        .metrics
        .iter()
        .map(|(k, _)| *k)
        .filter(|k| *k != StrategyKind::Exact)
        .collect();
    baselines
        .iter()
        .map(|&b| {
            let mut c = Comparison {
                baseline: b.name().to_string(),
                ..Comparison::default()
            };
            for e in entries {
                let exact = e.metrics.iter().find(|(k, _)| *k == StrategyKind::Exact);
                let base = e.metrics.iter().find(|(k, _)| *k == b);
                let (Some((_, Ok(x))), Some((_, y))) = (exact, base) else {
                    c.not_run += 1;
                    continue;
                };
                let Ok(y) = y else {
                    c.not_run += 1;
                    continue;
                };
                let unc = |m: &Metrics| m.uncovered.iter().map(|r| r.len()).sum::<usize>();
                let kx = (unc(x), primary_count(x, criterion));
                let ky = (unc(y), primary_count(y, criterion));
                c.extra_uncovered += unc(y) - e.uncoverable.min(unc(y));
                match kx.cmp(&ky) {
                    std::cmp::Ordering::Less => c.wins += 1,
                    std::cmp::Ordering::Equal => c.ties += 1,
                    std::cmp::Ordering::Greater => c.losses += 1,
                }
                if kx.0 == ky.0 {
                    c.savings.push(ky.1 as i64 - kx.1 as i64);
                }
            }
            c
        })
        .collect()
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn suite_path_525() {
        use crate::report::{RunSettings, Scenario};
        let s = Scenario::from_toml_str("name = \"s\"\nlimits = \"survey\"\n[path]\nrandom = { seed = 7, count = 3, points = 20 }\n[smoothing]\nenabled = false\n", "s.toml".as_ref()).unwrap();
        let p = suite_path(&s, &RunSettings::default(), 8, 20, false).unwrap();
        assert_eq!((p.entry.seed, p.entry.metrics.len()), (8, 4));
    }
}
