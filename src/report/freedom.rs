//! What a free tool axis saves: random suites that differ only in their tool axis (fixed orientation
//! against `tool_axis_free`), compared strategy by strategy on the same seeds.

use std::fmt::Write as _;

use serde::Serialize;

use super::run::{primary_count, Executed, Outcome, ScenarioResult, SuiteEntry, SuiteResult};
use super::scenario::{PathSource, Scenario};
use super::table::{int, num, text, Table};
use crate::plan::registry::StrategyKind;
use crate::plan::{Criterion, Metrics};

/// One strategy's primary counts with and without the freedom, over the paths of a suite pair
/// where both plans exist and cover the same points.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FreedomSaving {
    /// The strategy.
    pub strategy: StrategyKind,
    /// The plan's name: the strategy's (its plan under the suites' criterion), or `exact (time)`
    /// for the exact planner under the time criterion planned beside it.
    pub plan: String,
    /// Paths compared.
    pub paths: usize,
    /// Paths where the freedom gives fewer primary switches (reconfigurations or label switches).
    pub fewer: usize,
    /// Paths where it gives as many.
    pub equal: usize,
    /// Paths where it gives more (never for the exact planner: its fixed-orientation plan is a
    /// plan of the free graph; a greedy baseline may be led astray by more candidates).
    pub more: usize,
    /// Total primary count at the fixed orientation.
    pub fixed_total: usize,
    /// Total primary count with the free axis.
    pub free_total: usize,
    /// Paths among [`FreedomSaving::paths`] where both plans were executed and both trajectories
    /// verified (none when the suites do not execute their plans).
    pub timed_paths: usize,
    /// Executed seconds at the fixed orientation, summed over the timed paths.
    pub fixed_seconds: f64,
    /// Executed seconds with the free axis, summed over the timed paths.
    pub free_seconds: f64,
}

/// Whether two scenarios plan the same random suite with the same robot, limits, candidates and
/// criterion, the first at the fixed orientation and the second with a free tool axis.
fn same_but_free(fixed: &Scenario, free: &Scenario) -> bool {
    let suite = |s: &Scenario| match s.source {
        PathSource::Random {
            seed,
            count,
            quick_count,
            points,
        } => Some((seed, count, quick_count, points)),
        _ => None,
    };
    fixed.tool_axis.is_none()
        && free.tool_axis.is_some()
        && suite(fixed).is_some()
        && suite(fixed) == suite(free)
        && fixed.robot.name() == free.robot.name()
        && fixed.limits == free.limits
        && fixed.candidates == free.candidates
        && fixed.criterion == free.criterion
}

/// The pairs (fixed, free) among the suites, in the order of the free ones.
pub fn pairs<'a>(suites: &[&'a ScenarioResult]) -> Vec<(&'a ScenarioResult, &'a ScenarioResult)> {
    suites
        .iter()
        .filter_map(|free| {
            suites
                .iter()
                .find(|fixed| same_but_free(&fixed.scenario, &free.scenario))
                .map(|fixed| (*fixed, *free))
        })
        .collect()
}

/// Per strategy, what the freedom changes on the seeds both suites ran.
pub fn savings(fixed: &SuiteResult, free: &SuiteResult, criterion: Criterion) -> Vec<FreedomSaving> {
    let mut plans: Vec<Option<StrategyKind>> = free
        .entries
        .first()
        .map_or(Vec::new(), |e| e.metrics.iter().map(|(k, _)| Some(*k)).collect());
    if free.entries.first().is_some_and(|e| e.exact_time.is_some()) {
        plans.push(None);
    }
    plans
        .into_iter()
        .map(|plan| {
            let mut s = FreedomSaving {
                strategy: plan.unwrap_or(StrategyKind::Exact),
                plan: match plan {
                    None => "exact (time)".to_string(),
                    Some(StrategyKind::Exact) => format!("exact ({})", criterion.name()),
                    Some(k) => k.name().to_string(),
                },
                paths: 0,
                fewer: 0,
                equal: 0,
                more: 0,
                fixed_total: 0,
                free_total: 0,
                timed_paths: 0,
                fixed_seconds: 0.0,
                free_seconds: 0.0,
            };
            // the plan's metrics and its verified execution on one path
            let of = |entry: &SuiteEntry| -> Option<(Metrics, Option<Executed>)> {
                match plan {
                    Some(kind) => {
                        let i = entry.metrics.iter().position(|(k, _)| *k == kind)?;
                        let m = entry.metrics[i].1.as_ref().ok()?.clone();
                        Some((m, entry.executed.get(i).copied().flatten()))
                    }
                    None => {
                        let t = entry.exact_time.as_ref()?;
                        Some((t.metrics.as_ref().ok()?.clone(), t.executed))
                    }
                }
            };
            for e in &free.entries {
                let Some(f) = fixed.entries.iter().find(|f| f.seed == e.seed) else {
                    continue;
                };
                let (Some((a, ta)), Some((b, tb))) = (of(f), of(e)) else {
                    continue;
                };
                if a.uncovered != b.uncovered {
                    continue;
                }
                let (x, y) = (primary_count(&a, criterion), primary_count(&b, criterion));
                s.paths += 1;
                s.fixed_total += x;
                s.free_total += y;
                if let (Some(ta), Some(tb)) = (ta.filter(|t| t.verified), tb.filter(|t| t.verified)) {
                    s.timed_paths += 1;
                    s.fixed_seconds += ta.duration;
                    s.free_seconds += tb.duration;
                }
                match y.cmp(&x) {
                    std::cmp::Ordering::Less => s.fewer += 1,
                    std::cmp::Ordering::Equal => s.equal += 1,
                    std::cmp::Ordering::Greater => s.more += 1,
                }
            }
            s
        })
        .collect()
}

/// The time plan with the freedom against the paper's rule with it, and against the time plan at
/// the fixed orientation, in executed seconds.
fn time_line(fixed: &SuiteResult, free: &SuiteResult, criterion: Criterion) -> Option<String> {
    let s = super::executed::suite_seconds(free, criterion)?;
    let (v, t) = (s.versus("paper")?, s.versus("exact (time)")?);
    let with = savings(fixed, free, criterion)
        .into_iter()
        .find(|x| x.plan == "exact (time)" && x.timed_paths > 0)
        .map(|x| {
            let d = x.fixed_seconds - x.free_seconds;
            let model = model_seconds(fixed, free)
                .map(|(n, a, b)| {
                    format!(
                        " In the timing model, which the plan minimises, the freedom can only help: {} s with it \
                         against {} s without, on {n} paths.",
                        super::table::fixed(b, 2),
                        super::table::fixed(a, 2)
                    )
                })
                .unwrap_or_default();
            format!(
                " At the fixed orientation the same plan takes {} s on its {} timed paths, with the freedom {} s: the \
                 freedom {} {} s of executed time.{model}",
                super::table::fixed(x.fixed_seconds, 2),
                x.timed_paths,
                super::table::fixed(x.free_seconds, 2),
                if d >= 0.0 { "saves" } else { "costs" },
                super::table::fixed(d.abs(), 2)
            )
        })
        .unwrap_or_default();
    Some(format!(
        "With the freedom, the exact planner under the time criterion executes in {} s where the paper's rule (with \
         the freedom too) takes {} s on the {} paths where both cover every point and verify: {} s saved, faster on \
         {}, as fast on {}, slower on {}.{with}",
        super::table::fixed(t.seconds, 2),
        super::table::fixed(t.paper, 2),
        t.paths,
        super::table::fixed(t.paper - t.seconds, 2),
        v.time.wins,
        v.time.ties,
        v.time.losses
    ))
}

/// The time plans' model seconds at the fixed orientation and with the freedom, summed over the
/// seeds where both cover every point: (paths, fixed, free).
fn model_seconds(fixed: &SuiteResult, free: &SuiteResult) -> Option<(usize, f64, f64)> {
    let model = |e: &SuiteEntry| {
        let m = e.exact_time.as_ref()?.metrics.as_ref().ok()?;
        m.feasible.then_some(m.model_duration?)
    };
    let mut out = (0, 0.0, 0.0);
    for e in &free.entries {
        let Some(f) = fixed.entries.iter().find(|f| f.seed == e.seed) else {
            continue;
        };
        if let (Some(a), Some(b)) = (model(f), model(e)) {
            out = (out.0 + 1, out.1 + a, out.2 + b);
        }
    }
    (out.0 > 0).then_some(out)
}

/// A seconds cell: the value to 3 decimals, a dash where no path was timed.
fn timed(paths: usize, seconds: f64) -> super::table::Cell {
    if paths == 0 {
        text("—")
    } else {
        num(seconds, 3)
    }
}

/// The report's section on the free tool axis: per pair of suites, a table of what the freedom saves
/// per strategy. Returns the markdown and, per pair, its table (for `data/`) named after the free
/// suite; empty when no suite pair is present.
pub fn section(suites: &[&ScenarioResult]) -> (String, Vec<(String, Table)>) {
    let mut md = String::new();
    let mut tables = Vec::new();
    let found = pairs(suites);
    if found.is_empty() {
        return (md, tables);
    }
    let _ = writeln!(md, "### What a free tool axis saves\n");
    let _ = writeln!(
        md,
        "Suites planned twice on the same seeds, at the path's fixed orientation and with the rotation about \
         the tool z axis free (candidates at every sampled angle). Per strategy: the paths where the freedom \
         gives fewer, as many or more primary switches (paths where both plans cover the same points), and \
         the totals; where both suites execute their plans, the executed seconds over the paths where both \
         trajectories verify. The exact planner can never do worse in switches with the freedom (its fixed \
         plan is one of the free plans); the comparison of exact against each baseline *with* the freedom is the free suite's own \
         table above.\n"
    );
    for (fixed, free) in found {
        let (Outcome::Suite(a), Outcome::Suite(b)) = (&fixed.outcome, &free.outcome) else {
            continue;
        };
        let axis = free.scenario.tool_axis.expect("a free suite");
        let _ = writeln!(
            md,
            "**{}** against **{}** (step {} degrees{}):\n",
            free.scenario.name,
            fixed.scenario.name,
            axis.step_deg,
            axis.range_deg
                .map_or(String::new(), |[lo, hi]| format!(", range {lo} to {hi} degrees"))
        );
        let mut t = Table::new(&[
            "strategy",
            "paths",
            "fewer with freedom",
            "as many",
            "more",
            "total fixed",
            "total free",
            "saved per path",
            "timed paths",
            "executed fixed (s)",
            "executed free (s)",
            "seconds saved per timed path",
        ]);
        for s in savings(a, b, free.scenario.criterion) {
            let per = if s.paths == 0 {
                0.0
            } else {
                (s.fixed_total as f64 - s.free_total as f64) / s.paths as f64
            };
            t.push(vec![
                text(s.plan.clone()),
                int(s.paths),
                int(s.fewer),
                int(s.equal),
                int(s.more),
                int(s.fixed_total),
                int(s.free_total),
                num(per, 2),
                int(s.timed_paths),
                timed(s.timed_paths, s.fixed_seconds),
                timed(s.timed_paths, s.free_seconds),
                timed(
                    s.timed_paths,
                    (s.fixed_seconds - s.free_seconds) / s.timed_paths.max(1) as f64,
                ),
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        if let Some(line) = time_line(a, b, free.scenario.criterion) {
            let _ = writeln!(md, "{line}\n");
        }
        tables.push((format!("data/{}/freedom", free.scenario.name), t));
    }
    (md, tables)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_report_says_what_the_freedom_saves() {
        use super::{pairs, savings, section};
        use crate::plan::{Criterion, StrategyKind};
        use crate::report::{run_scenario, Outcome, RunSettings, Scenario};
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/experiments/");
        let run = RunSettings {
            quick: true,
            ..RunSettings::default()
        };
        let results: Vec<_> = [
            "random-survey-c8-reconfiguration",
            "random-survey-c8-reconfiguration-free-axis",
        ]
        .iter()
        .map(|n| run_scenario(&Scenario::from_file(format!("{dir}{n}.toml")).unwrap(), &run).unwrap())
        .collect();
        let refs: Vec<_> = results.iter().collect();
        let found = pairs(&refs);
        assert_eq!(found.len(), 1);
        let (Outcome::Suite(fixed), Outcome::Suite(free)) = (&found[0].0.outcome, &found[0].1.outcome) else {
            panic!("suites")
        };
        let s = savings(fixed, free, Criterion::Reconfiguration);
        let exact = s.iter().find(|x| x.strategy == StrategyKind::Exact).unwrap();
        assert!(exact.paths > 0);
        assert_eq!(exact.more, 0, "the freedom never costs the exact planner");
        assert_eq!(exact.fewer + exact.equal, exact.paths);
        assert!(exact.free_total <= exact.fixed_total);
        let (md, tables) = section(&refs);
        assert!(
            md.contains("What a free tool axis saves") && md.contains("random-survey-c8-reconfiguration-free-axis")
        );
        assert_eq!(tables.len(), 1);
    }
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn savings_83() {
        use crate::report::SuiteResult;
        let empty = SuiteResult {
            entries: vec![],
            times: vec![],
            time_s: 0.0,
        };
        assert!(savings(&empty, &empty, crate::plan::Criterion::Reconfiguration).is_empty());
    }
}
