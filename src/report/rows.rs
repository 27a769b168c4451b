//! A suite's results as rows: one per path and plan (every strategy of the scenario, then the time
//! plan beside it), the one flat form that the results database ([`super::db`]), Python's
//! `ikpath.suite` and the report's `data/<suite>/rows` file share, and their totals per suite and
//! plan.
//!
//! A row is a function of the scenario and the path's seed alone, apart from its two timings
//! ([`SuiteRow::plan_time_s`], [`SuiteRow::execute_time_s`]): the rows of a suite run whole, in
//! shards or on a cluster are the same, bit for bit ([`SuiteRow::same_result`]).

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use super::folder::Writer;
use super::run::{primary_count, Outcome, PlanTimes, ScenarioResult, SuiteResult};
use super::scenario::Scenario;
use super::table::{int, opt_int, text, Cell, Table};
use crate::error::Result;
use crate::execute::Executed;
use crate::plan::{Criterion, Metrics};

/// The name of the time plan's rows (the exact planner under the time criterion, planned beside a
/// suite's own criterion).
pub const TIME_PLAN: &str = "exact (time)";

/// One plan of one suite path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuiteRow {
    /// The suite (the scenario's name).
    pub suite: String,
    /// The path's seed.
    pub seed: u64,
    /// The robot's name.
    pub robot: String,
    /// The plan: a strategy's name, or [`TIME_PLAN`].
    pub strategy: String,
    /// The criterion it planned under (the scenario's; `time` for the time plan).
    pub criterion: String,
    /// Points of the path.
    pub points: usize,
    /// Points with no candidate at all.
    pub uncoverable: usize,
    /// Whether the strategy made a plan (`nearest` cannot without joint values).
    pub planned: bool,
    /// Why it could not plan; `None` when it planned.
    pub error: Option<String>,
    /// Every point covered; `None` without a plan.
    pub solved: Option<bool>,
    /// Uncovered points.
    pub uncovered: Option<usize>,
    /// Label switches.
    pub label_switches: Option<usize>,
    /// Jumps beyond the continuity bound (`None` also without joint values).
    pub jumps: Option<usize>,
    /// Reconfigurations (`None` also without joint values).
    pub reconfigurations: Option<usize>,
    /// The primary count under the criterion ([`crate::plan::Metrics::primary_count`]).
    pub primary_count: Option<usize>,
    /// Weighted joint travel, rad (`None` also without joint values).
    pub joint_travel: Option<f64>,
    /// The plan's duration under the timing model, seconds.
    pub model_seconds: Option<f64>,
    /// The executed trajectory's duration, seconds: `None` where the plan was not executed (the
    /// scenario does not execute its plans, no joint values, a plan not covering every point, or a
    /// trajectory that could not be built).
    pub executed_seconds: Option<f64>,
    /// Whether the executed trajectory verified on every sample; `None` where not executed.
    pub verified: Option<bool>,
    /// Wall time of planning, seconds (a timing: varies from run to run).
    pub plan_time_s: f64,
    /// Wall time of executing, seconds (a timing).
    pub execute_time_s: f64,
}

impl SuiteRow {
    /// Whether two rows hold the same result: every field but the two timings equal, floats bit
    /// for bit.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::report::Scenario::from_toml_str("name = \"s\"\nlimits = \"survey\"\n[path]\nrandom_availability = { seed = 1, count = 2, points = 30 }\n", "s.toml".as_ref()).unwrap();
    /// let r = ikpath::report::run_scenario(&s, &Default::default()).unwrap();
    /// let rows = ikpath::report::rows(&r);
    /// let mut other = rows[0].clone();
    /// other.plan_time_s += 1.0;
    /// assert!(rows[0].same_result(&other) && !rows[0].same_result(&rows[1]));
    /// ```
    pub fn same_result(&self, other: &SuiteRow) -> bool {
        fn key(r: &SuiteRow) -> impl PartialEq + '_ {
            let bits = |x: Option<f64>| x.map(f64::to_bits);
            (
                (
                    &r.suite,
                    r.seed,
                    &r.robot,
                    &r.strategy,
                    &r.criterion,
                    r.points,
                    r.uncoverable,
                ),
                (r.planned, &r.error, r.solved, r.uncovered, r.label_switches, r.jumps),
                (
                    r.reconfigurations,
                    r.primary_count,
                    bits(r.joint_travel),
                    bits(r.model_seconds),
                ),
                (bits(r.executed_seconds), r.verified),
            )
        }
        key(self) == key(other)
    }
}

/// The points of every path (or table) of a suite scenario; 0 for a scenario of one path.
fn points_of(scenario: &Scenario) -> usize {
    match scenario.source {
        super::scenario::PathSource::Random { points, .. }
        | super::scenario::PathSource::RandomAvailability { points, .. } => points,
        _ => 0,
    }
}

#[allow(clippy::too_many_arguments)] // the row's parts, each from its own source
fn row(
    scenario: &Scenario,
    seed: u64,
    uncoverable: usize,
    strategy: &str,
    criterion: Criterion,
    metrics: &std::result::Result<Metrics, String>,
    executed: Option<Executed>,
    times: PlanTimes,
) -> SuiteRow {
    let m = metrics.as_ref().ok();
    SuiteRow {
        suite: scenario.name.clone(),
        seed,
        robot: scenario.robot.name().to_string(),
        strategy: strategy.to_string(),
        criterion: criterion.name().to_string(),
        points: points_of(scenario),
        uncoverable,
        planned: m.is_some(),
        error: metrics.as_ref().err().cloned(),
        solved: m.map(|m| m.feasible),
        uncovered: m.map(Metrics::uncovered_points),
        label_switches: m.map(|m| m.label_switches),
        jumps: m.and_then(|m| m.jumps),
        reconfigurations: m.and_then(|m| m.reconfigurations),
        primary_count: m.map(|m| primary_count(m, criterion)),
        joint_travel: m.and_then(|m| m.joint_travel),
        model_seconds: m.and_then(|m| m.model_duration),
        executed_seconds: executed.map(|e| e.duration),
        verified: executed.map(|e| e.verified),
        plan_time_s: times.plan_s,
        execute_time_s: times.execute_s,
    }
}

/// The rows of a suite's result: per path in seed order, every strategy in the scenario's order,
/// then the time plan where there is one.
///
/// # Complexity
/// `O(paths x plans)`.
///
/// # Example
/// ```
/// use ikpath::report::{Outcome, run_scenario, Scenario, suite_rows};
/// let s = Scenario::from_toml_str("name = \"s\"\nlimits = \"survey\"\nstrategies = [\"exact\", \"paper\"]\n[path]\nrandom_availability = { seed = 1, count = 3, points = 30 }\n", "s.toml".as_ref()).unwrap();
/// let r = run_scenario(&s, &Default::default()).unwrap();
/// let Outcome::Suite(suite) = &r.outcome else { panic!() };
/// let rows = suite_rows(&s, suite);
/// assert_eq!(rows.len(), 3 * 2);
/// assert_eq!((rows[0].seed, rows[0].strategy.as_str(), rows[1].strategy.as_str()), (1, "exact", "paper"));
/// ```
pub fn suite_rows(scenario: &Scenario, suite: &SuiteResult) -> Vec<SuiteRow> {
    let mut out = Vec::new();
    for (i, e) in suite.entries.iter().enumerate() {
        let times = suite.times.get(i);
        let time = |k: usize| times.and_then(|t| t.get(k)).copied().unwrap_or_default();
        for (k, (kind, m)) in e.metrics.iter().enumerate() {
            let executed = e.executed.get(k).copied().flatten();
            out.push(row(
                scenario,
                e.seed,
                e.uncoverable,
                kind.name(),
                scenario.criterion,
                m,
                executed,
                time(k),
            ));
        }
        if let Some(t) = &e.exact_time {
            out.push(row(
                scenario,
                e.seed,
                e.uncoverable,
                TIME_PLAN,
                Criterion::Time,
                &t.metrics,
                t.executed,
                time(e.metrics.len()),
            ));
        }
    }
    out
}

/// The rows of a scenario's result ([`suite_rows`]); none for a single-path scenario.
///
/// # Example
/// See [`SuiteRow::same_result`].
pub fn rows(result: &ScenarioResult) -> Vec<SuiteRow> {
    match &result.outcome {
        Outcome::Suite(s) => suite_rows(&result.scenario, s),
        Outcome::Single(_) => Vec::new(),
    }
}

/// One plan's totals over a suite's rows: what the documented query over the results database
/// returns (`docs/conventions.md`, the results database).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowTotals {
    /// The suite.
    pub suite: String,
    /// The plan (a strategy or [`TIME_PLAN`]).
    pub strategy: String,
    /// Rows (paths).
    pub paths: usize,
    /// Paths it planned.
    pub planned: usize,
    /// Uncovered points, summed over the planned paths.
    pub uncovered: usize,
    /// Label switches, summed.
    pub label_switches: usize,
    /// Reconfigurations, summed; `None` when a planned path has no count.
    pub reconfigurations: Option<usize>,
    /// Joint travel, rad, summed in seed order; `None` when a planned path has none.
    pub joint_travel: Option<f64>,
    /// Paths whose plan was executed.
    pub executed: usize,
    /// Executed seconds, summed in seed order over the executed paths (0 for none).
    pub executed_seconds: f64,
    /// Executed paths whose trajectory verified on every sample.
    pub verified: usize,
}

/// The totals of `rows` per suite and plan, in the order of their first row.
///
/// # Complexity
/// `O(rows x plans)`.
///
/// # Example
/// ```
/// use ikpath::report::{rows, run_scenario, totals, Scenario};
/// let s = Scenario::from_toml_str("name = \"s\"\nlimits = \"survey\"\nstrategies = [\"exact\", \"paper\"]\n[path]\nrandom_availability = { seed = 1, count = 3, points = 30 }\n", "s.toml".as_ref()).unwrap();
/// let t = totals(&rows(&run_scenario(&s, &Default::default()).unwrap()));
/// assert_eq!((t.len(), t[0].strategy.as_str(), t[0].paths, t[0].planned), (2, "exact", 3, 3));
/// ```
pub fn totals(rows: &[SuiteRow]) -> Vec<RowTotals> {
    let mut out: Vec<RowTotals> = Vec::new();
    for r in rows {
        let i = match out.iter().position(|t| t.suite == r.suite && t.strategy == r.strategy) {
            Some(i) => i,
            None => {
                out.push(RowTotals {
                    suite: r.suite.clone(),
                    strategy: r.strategy.clone(),
                    paths: 0,
                    planned: 0,
                    uncovered: 0,
                    label_switches: 0,
                    reconfigurations: Some(0),
                    joint_travel: Some(0.0),
                    executed: 0,
                    executed_seconds: 0.0,
                    verified: 0,
                });
                out.len() - 1
            }
        };
        let t = &mut out[i];
        t.paths += 1;
        if r.planned {
            t.planned += 1;
            t.uncovered += r.uncovered.unwrap_or(0);
            t.label_switches += r.label_switches.unwrap_or(0);
            t.reconfigurations = t.reconfigurations.zip(r.reconfigurations).map(|(a, b)| a + b);
            t.joint_travel = t.joint_travel.zip(r.joint_travel).map(|(a, b)| a + b);
        }
        if let Some(s) = r.executed_seconds {
            t.executed += 1;
            t.executed_seconds += s;
        }
        t.verified += usize::from(r.verified == Some(true));
    }
    out
}

/// A float in full: the shortest decimal that reads back to the same number.
fn exact(v: Option<f64>) -> Cell {
    v.map_or(Cell::Missing, |v| text(v.to_string()))
}

fn flag(v: Option<bool>) -> Cell {
    v.map_or(Cell::Missing, |v| text(if v { "yes" } else { "no" }))
}

/// The rows' data file, without the timings: every row, floats in full.
fn rows_table(rows: &[SuiteRow]) -> Table {
    let mut t = Table::new(&[
        "seed",
        "strategy",
        "criterion",
        "points",
        "uncoverable",
        "planned",
        "solved",
        "uncovered",
        "label switches",
        "jumps",
        "reconfigurations",
        "primary count",
        "joint travel (rad)",
        "model (s)",
        "executed (s)",
        "verified",
        "error",
    ]);
    for r in rows {
        t.push(vec![
            text(r.seed.to_string()),
            text(&r.strategy),
            text(&r.criterion),
            int(r.points),
            int(r.uncoverable),
            flag(Some(r.planned)),
            flag(r.solved),
            opt_int(r.uncovered),
            opt_int(r.label_switches),
            opt_int(r.jumps),
            opt_int(r.reconfigurations),
            opt_int(r.primary_count),
            exact(r.joint_travel),
            exact(r.model_seconds),
            exact(r.executed_seconds),
            flag(r.verified),
            r.error.as_ref().map_or(Cell::Missing, text),
        ]);
    }
    t
}

/// The totals table of the report's rows section.
fn totals_table(totals: &[RowTotals]) -> Table {
    let mut t = Table::new(&[
        "suite",
        "plan",
        "paths",
        "planned",
        "uncovered points",
        "label switches",
        "reconfigurations",
        "joint travel (rad)",
        "executed",
        "executed (s)",
        "verified",
    ]);
    for x in totals {
        t.push(vec![
            text(&x.suite),
            text(&x.strategy),
            int(x.paths),
            int(x.planned),
            int(x.uncovered),
            int(x.label_switches),
            opt_int(x.reconfigurations),
            super::table::opt_num(x.joint_travel, 3),
            int(x.executed),
            super::table::num(x.executed_seconds, 3),
            int(x.verified),
        ]);
    }
    t
}

/// The report's section on the suites as rows: their totals per suite and plan (the numbers the
/// documented query over the results database returns), and per suite `data/<suite>/rows` (every
/// row without its timings).
pub(super) fn section(w: &mut Writer, md: &mut String, suites: &[&ScenarioResult]) -> Result<()> {
    let all: Vec<Vec<SuiteRow>> = suites.iter().map(|r| rows(r)).collect();
    if all.iter().all(Vec::is_empty) {
        return Ok(());
    }
    let _ = writeln!(md, "### The suites as rows (the results database)\n");
    let _ = writeln!(
        md,
        "Every suite path is one row per plan (its strategies, then the time plan `{TIME_PLAN}`), a function of \
         the scenario and the path's seed alone: a suite run whole, as shards merged (`ikpath run --shard K/N`, \
         `ikpath merge`) or on a Dask cluster (`ikpath.suite`) gives the same rows. `--db FILE.sqlite` appends \
         them to a results database (docs/conventions.md, the results database); its documented query returns \
         this table. The rows themselves, floats in full and without timings, are in `data/<suite>/rows`.\n"
    );
    for (r, rows) in suites.iter().zip(&all) {
        if !rows.is_empty() {
            w.table(&format!("data/{}/rows", r.scenario.name), &rows_table(rows))?;
        }
    }
    let flat: Vec<SuiteRow> = all.into_iter().flatten().collect();
    let t = totals_table(&totals(&flat));
    let _ = writeln!(md, "{}", t.markdown());
    w.table("data/suite-rows-totals", &t)
}
