//! Plans in model seconds: per random suite, the model duration of every strategy's plan and of the
//! exact planner's plan under the time criterion, the seconds each saves against the paper's rule,
//! and how close the model is to the executed seconds (their ratio over the executed paths).
//!
//! Durations are the timing model's ([`crate::plan::time`]): the time criterion's plan is the least
//! of them on every path (certified), so its savings against any other plan are never negative.

use std::fmt::Write as _;

use serde::Serialize;

use super::run::{Outcome, ScenarioResult, SuiteEntry, SuiteResult};
use super::table::{int, num, text, Table};
use crate::plan::registry::StrategyKind;
use crate::plan::{Criterion, Metrics};

/// One plan's column of the seconds table: a strategy of the suite, or the exact planner under the
/// time criterion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Seconds {
    /// The plan's name: the strategy (its plan under the suite's criterion), or `exact (time)`.
    pub plan: String,
    /// Paths where this plan and the paper's rule both cover every point.
    pub paths: usize,
    /// Sum of this plan's model durations over those paths, seconds.
    pub total_s: f64,
    /// Sum of the paper's rule's model durations over those paths, seconds.
    pub paper_s: f64,
    /// Paths where this plan is faster than the paper's rule (by more than a microsecond).
    pub faster: usize,
    /// Paths where it is slower (by more than a microsecond).
    pub slower: usize,
    /// Among [`Seconds::paths`], those where the plan was also executed and its trajectory verified.
    pub timed: usize,
    /// Sum of the plan's model durations over the timed paths, seconds.
    pub timed_model_s: f64,
    /// Sum of its executed durations over the timed paths, seconds.
    pub timed_executed_s: f64,
}

/// The model duration of a feasible plan.
fn duration(m: &std::result::Result<Metrics, String>) -> Option<f64> {
    m.as_ref().ok().filter(|m| m.feasible).and_then(|m| m.model_duration)
}

/// The time plan of an entry: `exact_time`, or the exact entry when the suite's criterion is time.
fn time_plan(e: &SuiteEntry, criterion: Criterion) -> Option<&std::result::Result<Metrics, String>> {
    match &e.exact_time {
        Some(t) => Some(&t.metrics),
        None if criterion == Criterion::Time => e
            .metrics
            .iter()
            .find(|(k, _)| *k == StrategyKind::Exact)
            .map(|(_, m)| m),
        None => None,
    }
}

/// Per plan of the suite (each strategy, then the time plan when the suite's criterion is not time),
/// its seconds against the paper's rule, and per path the seconds the time plan saves against it.
/// Empty when the suite has no paper plan or no durations.
pub fn seconds(suite: &SuiteResult, criterion: Criterion) -> (Vec<Seconds>, Vec<f64>) {
    let Some(first) = suite.entries.first() else {
        return (Vec::new(), Vec::new());
    };
    let paper = |e: &SuiteEntry| {
        e.metrics
            .iter()
            .find(|(k, _)| *k == StrategyKind::Paper)
            .and_then(|(_, m)| duration(m))
    };
    if suite.entries.iter().all(|e| paper(e).is_none()) {
        return (Vec::new(), Vec::new());
    }
    // A strategy of the suite, or (None) the time plan.
    let mut columns: Vec<Option<StrategyKind>> = first.metrics.iter().map(|(k, _)| Some(*k)).collect();
    if criterion != Criterion::Time {
        columns.push(None);
    }
    let get = |column: Option<StrategyKind>, e: &SuiteEntry| match column {
        Some(kind) => e
            .metrics
            .iter()
            .find(|(k, _)| *k == kind)
            .and_then(|(_, m)| duration(m)),
        // The time plan's certified model optimum (the plan itself may be the executed selection).
        None => match &e.exact_time {
            Some(t) => t.model_optimum,
            None => time_plan(e, criterion).and_then(duration),
        },
    };
    let executed = |column: Option<StrategyKind>, e: &SuiteEntry| {
        let x = match column {
            Some(kind) => {
                let i = e.metrics.iter().position(|(k, _)| *k == kind)?;
                e.executed.get(i).copied().flatten()
            }
            None => match &e.exact_time {
                Some(t) => t.executed,
                None => executed_exact(e),
            },
        }?;
        x.verified.then_some(x.duration)
    };
    let rows = columns
        .iter()
        .map(|&column| {
            let name = match column {
                Some(StrategyKind::Exact) => format!("exact ({criterion})"),
                Some(kind) => kind.name().to_string(),
                None => "exact (time)".to_string(),
            };
            let mut s = Seconds {
                plan: name,
                paths: 0,
                total_s: 0.0,
                paper_s: 0.0,
                faster: 0,
                slower: 0,
                timed: 0,
                timed_model_s: 0.0,
                timed_executed_s: 0.0,
            };
            for e in &suite.entries {
                let (Some(d), Some(p)) = (get(column, e), paper(e)) else {
                    continue;
                };
                s.paths += 1;
                s.total_s += d;
                s.paper_s += p;
                s.faster += usize::from(d < p - crate::tol::COMPARE_SECONDS);
                s.slower += usize::from(d > p + crate::tol::COMPARE_SECONDS);
                if let Some(x) = executed(column, e) {
                    s.timed += 1;
                    s.timed_model_s += d;
                    s.timed_executed_s += x;
                }
            }
            s
        })
        .collect();
    let saved = suite
        .entries
        .iter()
        .filter_map(|e| Some(paper(e)? - time_plan(e, criterion).and_then(duration)?))
        .collect();
    (rows, saved)
}

/// The executed exact entry of a suite entry.
fn executed_exact(e: &SuiteEntry) -> Option<super::run::Executed> {
    let i = e.metrics.iter().position(|(k, _)| *k == StrategyKind::Exact)?;
    e.executed.get(i).copied().flatten()
}

/// What [`section`] adds to the report.
#[derive(Debug, Clone, Default)]
pub struct Section {
    /// The markdown (empty when no suite has durations).
    pub markdown: String,
    /// Tables for `data/`, by file stem.
    pub tables: Vec<(String, Table)>,
}

/// The report's section on model seconds: per random suite with durations, the table of [`seconds`]
/// (the executed seconds and their histograms are [`super::executed`]'s).
///
/// # Errors
/// [`crate::Error::InvalidSetting`] if a figure cannot be drawn.
pub fn section(suites: &[&ScenarioResult]) -> crate::error::Result<Section> {
    let mut md = String::new();
    let mut tables = Vec::new();
    for r in suites {
        let Outcome::Suite(suite) = &r.outcome else { continue };
        let (rows, _) = seconds(suite, r.scenario.criterion);
        if rows.is_empty() {
            continue;
        }
        if md.is_empty() {
            let _ = writeln!(md, "### Plans in model seconds\n");
            let _ = writeln!(
                md,
                "The model duration of every plan (seconds; the timing model of docs/conventions.md section \
                 10.2: continuous steps at the tool-speed cap or the joints' velocity limits, reconfigurations \
                 as jerk-limited rest-to-rest motions with the braking before and the re-acceleration after them, \
                 every stretch from rest to rest), over the paths where the plan and the paper's rule both cover \
                 every point. `exact (time)` is the exact planner's certified optimum under the time criterion: \
                 the least model duration on every path (where a suite executes its plans, the time plan it \
                 executes is the fastest executed one, whose model duration can be larger). *executed / model*: the plan's executed seconds over its model \
                 seconds, summed over those paths where it was executed and verified (how close the model is).\n"
            );
        }
        let _ = writeln!(md, "**{}**:\n", r.scenario.name);
        let mut t = Table::new(&[
            "plan",
            "paths",
            "total s",
            "paper total s",
            "saved vs paper s",
            "saved per path s",
            "faster than paper",
            "slower",
            "executed / model",
        ]);
        for s in &rows {
            let per = if s.paths == 0 {
                0.0
            } else {
                (s.paper_s - s.total_s) / s.paths as f64
            };
            t.push(vec![
                text(s.plan.clone()),
                int(s.paths),
                num(s.total_s, 3),
                num(s.paper_s, 3),
                num(s.paper_s - s.total_s, 3),
                num(per, 3),
                int(s.faster),
                int(s.slower),
                if s.timed == 0 {
                    text("—")
                } else {
                    num(s.timed_executed_s / s.timed_model_s, 3)
                },
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        tables.push((format!("data/{}/seconds", r.scenario.name), t));
    }
    Ok(Section { markdown: md, tables })
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn seconds_64() {
        use crate::report::SuiteResult;
        let empty = SuiteResult {
            entries: vec![],
            times: vec![],
            time_s: 0.0,
        };
        assert!(seconds(&empty, crate::plan::Criterion::Reconfiguration).0.is_empty());
    }
    #[test]
    fn section_179() {
        assert!(super::section(&[]).unwrap().markdown.is_empty());
    }
}
