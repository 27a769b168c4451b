//! Suites in executed seconds: per random suite whose plans are executed, the executed durations of
//! the paper's rule, the exact planner under the suite's criterion and under the time criterion, and
//! the industrial baselines, over the paths where every one of these plans covers every point and
//! its trajectory verifies; the seconds each saves against the paper's rule; the exact planner under
//! the time criterion against each plan path by path (win / tie / loss); and a histogram of the
//! seconds it saves against the paper's rule per path.
//!
//! Executed seconds are the trajectories' ([`crate::trajectory`]), not the timing model's: the time
//! plan minimises the model, so it can lose a path in executed seconds, and the table shows where.

use std::fmt::Write as _;

use serde::Serialize;

use super::folder::Writer;
use super::run::{Executed, Outcome, ScenarioResult, SuiteEntry, SuiteResult};
use super::table::{int, num, text, Table};
use crate::error::Result;
use crate::plan::registry::StrategyKind;
use crate::plan::{Criterion, Metrics};
use crate::tol::COMPARE_SECONDS;

/// The plans of the executed-seconds table, in its order: a strategy of the suite (its plan under
/// the suite's criterion), or the exact planner's time plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Column {
    /// A strategy of the suite.
    Strategy(StrategyKind),
    /// The exact planner under the time criterion ([`SuiteEntry::exact_time`]).
    Time,
}

/// The columns of a suite: paper, exact (the suite's criterion), exact (time), nearest, fixed, each
/// where the suite has it (one exact column when the suite's criterion is time).
fn columns(first: &SuiteEntry, criterion: Criterion) -> Vec<Column> {
    let has = |k: StrategyKind| first.metrics.iter().any(|(x, _)| *x == k);
    let mut out = Vec::new();
    for k in [StrategyKind::Paper, StrategyKind::Exact] {
        if has(k) {
            out.push(Column::Strategy(k));
        }
    }
    if criterion != Criterion::Time {
        out.push(Column::Time);
    }
    for k in [StrategyKind::Nearest, StrategyKind::Fixed] {
        if has(k) {
            out.push(Column::Strategy(k));
        }
    }
    out
}

fn column_name(c: Column, criterion: Criterion) -> String {
    match c {
        Column::Strategy(StrategyKind::Exact) => format!("exact ({})", criterion.name()),
        Column::Strategy(k) => k.name().to_string(),
        Column::Time => "exact (time)".to_string(),
    }
}

/// The executed seconds of one plan of an entry, where the plan covers every point and its
/// trajectory verified.
fn seconds_of(e: &SuiteEntry, c: Column, criterion: Criterion) -> Option<f64> {
    let ok = |m: &std::result::Result<Metrics, String>, x: Option<Executed>| {
        let feasible = m.as_ref().is_ok_and(|m| m.feasible);
        x.filter(|x| feasible && x.verified).map(|x| x.duration)
    };
    match c {
        Column::Strategy(kind) => {
            let i = e.metrics.iter().position(|(k, _)| *k == kind)?;
            ok(&e.metrics[i].1, e.executed.get(i).copied().flatten())
        }
        Column::Time if criterion == Criterion::Time => seconds_of(e, Column::Strategy(StrategyKind::Exact), criterion),
        Column::Time => {
            let t = e.exact_time.as_ref()?;
            ok(&t.metrics, t.executed)
        }
    }
}

/// Win / tie / loss of one plan against another, path by path, in executed seconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct WinTieLoss {
    /// Paths where the first plan is faster (by more than [`COMPARE_SECONDS`]).
    pub wins: usize,
    /// Paths where both take as long (within [`COMPARE_SECONDS`]).
    pub ties: usize,
    /// Paths where the first plan is slower.
    pub losses: usize,
}

/// Win / tie / loss of durations `a` against `b`, pairwise (seconds; shorter wins).
///
/// # Panics
/// If the slices differ in length.
pub fn win_tie_loss(a: &[f64], b: &[f64]) -> WinTieLoss {
    assert_eq!(a.len(), b.len(), "one duration per path on both sides");
    let mut w = WinTieLoss::default();
    for (x, y) in a.iter().zip(b) {
        if x < &(y - COMPARE_SECONDS) {
            w.wins += 1;
        } else if x > &(y + COMPARE_SECONDS) {
            w.losses += 1;
        } else {
            w.ties += 1;
        }
    }
    w
}

/// One suite's plans in executed seconds, over its timed paths.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuiteSeconds {
    /// The timed paths: those where the paper's rule, the exact planner (under the suite's
    /// criterion and under the time criterion) and `nearest` each cover every point and their
    /// trajectories verified. `fixed`, which keeps one label along the whole path by design, is
    /// counted on the timed paths where it covers every point too.
    pub paths: usize,
    /// Per plan (paper, exact under the suite's criterion, exact (time), nearest, fixed, those the
    /// suite has): its name and its executed seconds on each timed path, in seed order (`None`
    /// where `fixed` does not cover the path; never `None` for the others).
    pub plans: Vec<(String, Vec<Option<f64>>)>,
}

/// One plan's executed seconds against the paper's rule and the time plan, over the timed paths
/// where it ran ([`SuiteSeconds::versus`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Versus {
    /// Paths compared.
    pub paths: usize,
    /// The plan's executed seconds over them.
    pub seconds: f64,
    /// The paper's rule's executed seconds over the same paths.
    pub paper: f64,
    /// The time plan against this plan, path by path.
    pub time: WinTieLoss,
}

impl SuiteSeconds {
    /// The durations of the plan named `name` on the timed paths.
    pub fn of(&self, name: &str) -> Option<&[Option<f64>]> {
        self.plans.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_slice())
    }

    /// The plan named `name` against the paper's rule and the time plan, over the timed paths where
    /// it ran; `None` without the three plans.
    pub fn versus(&self, name: &str) -> Option<Versus> {
        let (x, p, t) = (self.of(name)?, self.of("paper")?, self.of("exact (time)")?);
        let rows: Vec<(f64, f64, f64)> = x
            .iter()
            .zip(p)
            .zip(t)
            .filter_map(|((x, p), t)| Some(((*x)?, (*p)?, (*t)?)))
            .collect();
        let (xs, ts): (Vec<f64>, Vec<f64>) = rows.iter().map(|r| (r.0, r.2)).unzip();
        Some(Versus {
            paths: rows.len(),
            seconds: xs.iter().sum(),
            paper: rows.iter().map(|r| r.1).sum(),
            time: win_tie_loss(&ts, &xs),
        })
    }

    /// Per timed path, the seconds the time plan saves against the paper's rule (`None` without
    /// both).
    pub fn saved_by_time(&self) -> Option<Vec<f64>> {
        let (p, t) = (self.of("paper")?, self.of("exact (time)")?);
        Some(p.iter().zip(t).filter_map(|(p, t)| Some((*p)? - (*t)?)).collect())
    }
}

/// The executed seconds of every plan of `suite` over its timed paths ([`SuiteSeconds::paths`]);
/// `None` when no path is timed (the suite does not execute its plans, or has no joint values).
pub fn suite_seconds(suite: &SuiteResult, criterion: Criterion) -> Option<SuiteSeconds> {
    let cols = columns(suite.entries.first()?, criterion);
    let mut plans: Vec<(String, Vec<Option<f64>>)> =
        cols.iter().map(|c| (column_name(*c, criterion), Vec::new())).collect();
    let mut paths = 0;
    for e in &suite.entries {
        let row: Vec<Option<f64>> = cols.iter().map(|c| seconds_of(e, *c, criterion)).collect();
        let timed = cols
            .iter()
            .zip(&row)
            .all(|(c, v)| v.is_some() || *c == Column::Strategy(StrategyKind::Fixed));
        if timed {
            paths += 1;
            for (p, v) in plans.iter_mut().zip(row) {
                p.1.push(v);
            }
        }
    }
    (paths > 0).then_some(SuiteSeconds { paths, plans })
}

/// Bins for a histogram of `values`: the smallest width among 1, 2, 5 times a power of ten for
/// which the bins from the smallest value's to the largest value's (and 0) number at most
/// `max_bins`, and each value's bin index (the nearest multiple of the width). `None` for no value.
///
/// # Panics
/// If `max_bins` is 0.
pub fn bins(values: &[f64], max_bins: usize) -> Option<(f64, Vec<i64>)> {
    assert!(max_bins > 0, "a histogram has at least one bin");
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if finite.is_empty() {
        return None;
    }
    let lo = finite.iter().copied().fold(0.0f64, f64::min);
    let hi = finite.iter().copied().fold(0.0f64, f64::max);
    let mut exponent = -6i32;
    loop {
        for m in [1.0, 2.0, 5.0] {
            let width = m * 10f64.powi(exponent);
            let count = (hi / width).round() - (lo / width).round() + 1.0;
            if count <= max_bins as f64 {
                let width = round_width(width);
                return Some((width, finite.iter().map(|v| (v / width).round() as i64).collect()));
            }
        }
        exponent += 1;
    }
}

/// A bin width as written in decimal (`0.05`, not `0.05000000000000001`).
fn round_width(w: f64) -> f64 {
    format!("{w:.6e}").parse().unwrap_or(w)
}

/// The most bins of a seconds-saved histogram.
const MAX_BINS: usize = 40;

/// The report's section on executed seconds: per timed suite, every plan's executed seconds, the
/// seconds saved against the paper's rule, the time plan's win / tie / loss against each plan, and
/// the histogram of the seconds it saves against the paper's rule per path. Names the suites that
/// are not timed.
///
/// # Errors
/// [`crate::Error::InvalidSetting`] if a figure cannot be drawn; the writer's errors.
pub(crate) fn section(w: &mut Writer, out: &mut String, suites: &[&ScenarioResult]) -> Result<()> {
    let mut untimed = Vec::new();
    let mut md = String::new();
    for r in suites {
        let Outcome::Suite(suite) = &r.outcome else { continue };
        let criterion = r.scenario.criterion;
        let Some(s) = suite_seconds(suite, criterion) else {
            untimed.push(format!("`{}`", r.scenario.name));
            continue;
        };
        let _ = writeln!(
            md,
            "**{}** ({} of {} paths timed):\n",
            r.scenario.name,
            s.paths,
            suite.entries.len()
        );
        let mut t = Table::new(&[
            "plan",
            "paths",
            "executed (s)",
            "paper (s)",
            "saved vs paper (s)",
            "saved per path (s)",
            "exact (time) vs it: W / T / L",
        ]);
        for (name, _) in &s.plans {
            let Some(v) = s.versus(name) else { continue };
            let saved = v.paper - v.seconds;
            t.push(vec![
                text(name.clone()),
                int(v.paths),
                num(v.seconds, 2),
                num(v.paper, 2),
                num(saved, 2),
                num(saved / v.paths.max(1) as f64, 3),
                if name == "exact (time)" {
                    text("—")
                } else {
                    text(format!("{} / {} / {}", v.time.wins, v.time.ties, v.time.losses))
                },
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        w.table(&format!("data/{}/executed", r.scenario.name), &t)?;
        if let Some((width, binned)) = s.saved_by_time().and_then(|v| bins(&v, MAX_BINS)) {
            let title = format!("{}: executed seconds exact (time) saves against paper", r.scenario.name);
            if let Some(svg) =
                super::svg::histogram_binned(&binned, width, &title, "seconds saved (executed)", "paths")?
            {
                w.figure(
                    &mut md,
                    &format!("figures/{}-executed-saved.svg", r.scenario.name),
                    &svg,
                    &format!("{}: executed seconds saved per path", r.scenario.name),
                    &format!(
                        "{}: the executed seconds the exact plan under the time criterion saves against the paper's \
                         rule on each of the {} timed paths, in bins of {} s (bar labels: number of paths; below 0: \
                         slower than the paper's rule).",
                        r.scenario.name,
                        s.paths,
                        super::table::fixed(width, (-width.log10()).ceil().max(0.0) as usize)
                    ),
                )?;
            }
        }
    }
    if md.is_empty() {
        return Ok(());
    }
    let _ = writeln!(out, "### Suites in executed seconds\n");
    let _ = writeln!(
        out,
        "Per suite that executes its plans: the executed seconds of the paper's rule, the exact planner under the \
         suite's criterion and under the time criterion (`exact (time)`), and the baselines, summed over the paths \
         where every one of these plans covers every point and its trajectory verifies on every sample (`fixed`, \
         which keeps one label along the whole path, over those of them it covers); the seconds \
         each saves against the paper's rule; and the exact (time) plan against each, path by path (win = faster \
         by more than {} s). The time plan minimises the timing model (docs/conventions.md section 10.2), not the \
         executed seconds, so it can lose a path here.{}\n",
        COMPARE_SECONDS,
        if untimed.is_empty() {
            String::new()
        } else {
            format!(
                " Not timed (no joint values, or smoothing off): {}.",
                untimed.join(", ")
            )
        }
    );
    out.push_str(&md);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::candidates::Run;
    use crate::report::run::TimePlan;

    fn metrics(feasible: bool) -> Metrics {
        Metrics {
            feasible,
            uncovered: if feasible {
                Vec::new()
            } else {
                vec![Run { first: 1, last: 1 }]
            },
            label_switches: 0,
            jumps: Some(0),
            reconfigurations: Some(0),
            joint_travel: Some(0.0),
            blocks: Vec::new(),
            switches: Vec::new(),
            model_duration: None,
            executed_duration: None,
        }
    }

    /// An entry with (feasible, executed seconds, verified) per strategy in `KINDS` order, and the
    /// time plan's.
    fn entry(seed: u64, plans: [(bool, f64, bool); 4], time: (bool, f64, bool)) -> SuiteEntry {
        const KINDS: [StrategyKind; 4] = [
            StrategyKind::Exact,
            StrategyKind::Paper,
            StrategyKind::Fixed,
            StrategyKind::Nearest,
        ];
        let ex = |(_, d, v): (bool, f64, bool)| {
            Some(Executed {
                duration: d,
                verified: v,
            })
        };
        SuiteEntry {
            seed,
            uncoverable: 0,
            metrics: KINDS.iter().zip(plans).map(|(k, p)| (*k, Ok(metrics(p.0)))).collect(),
            executed: plans.iter().map(|p| ex(*p)).collect(),
            exact_time: Some(TimePlan {
                metrics: Ok(metrics(time.0)),
                executed: ex(time),
                model_optimum: None,
            }),
        }
    }

    #[test]
    fn suite_seconds_time_only_paths_every_plan_covers_and_verifies_except_fixed() {
        let ok = |d: f64| (true, d, true);
        let entries = vec![
            // timed: every plan
            entry(1, [ok(9.0), ok(10.0), ok(8.0), ok(11.0)], ok(8.5)),
            // timed, fixed infeasible: fixed not counted on it
            entry(2, [ok(5.0), ok(6.0), (false, 1.0, true), ok(6.0)], ok(6.5)),
            // not timed: the paper's trajectory fails verification
            entry(3, [ok(5.0), (true, 4.0, false), ok(5.0), ok(5.0)], ok(5.0)),
            // not timed: the time plan is infeasible
            entry(4, [ok(5.0), ok(5.0), ok(5.0), ok(5.0)], (false, 1.0, true)),
        ];
        let suite = SuiteResult {
            entries,
            times: vec![],
            time_s: 0.0,
        };
        let s = suite_seconds(&suite, Criterion::Reconfiguration).unwrap();
        assert_eq!(s.paths, 2);
        let names: Vec<&str> = s.plans.iter().map(|p| p.0.as_str()).collect();
        assert_eq!(
            names,
            ["paper", "exact (reconfiguration)", "exact (time)", "nearest", "fixed"]
        );
        assert_eq!(s.saved_by_time().unwrap(), vec![1.5, -0.5]);
        let paper = s.versus("paper").unwrap();
        assert_eq!((paper.paths, paper.seconds, paper.paper), (2, 16.0, 16.0));
        assert_eq!(
            paper.time,
            WinTieLoss {
                wins: 1,
                ties: 0,
                losses: 1
            }
        );
        let fixed = s.versus("fixed").unwrap();
        assert_eq!((fixed.paths, fixed.seconds, fixed.paper), (1, 8.0, 10.0));
        assert_eq!(
            fixed.time,
            WinTieLoss {
                wins: 0,
                ties: 0,
                losses: 1
            }
        );
        // the time plan against itself ties everywhere
        let t = s.versus("exact (time)").unwrap();
        assert_eq!((t.time.ties, t.seconds), (2, 15.0));
        // under the time criterion the exact entry is the time plan: one exact column
        let s = suite_seconds(&suite, Criterion::Time).unwrap();
        assert_eq!(s.plans.iter().filter(|p| p.0.starts_with("exact")).count(), 1);
        assert_eq!(s.saved_by_time().unwrap(), vec![1.0, 1.0, 0.0]);
    }

    #[test]
    fn win_tie_loss_counts_every_path_once_and_is_antisymmetric() {
        let a = [1.0, 2.0, 3.0, 4.0, 5.0 + 0.5 * COMPARE_SECONDS];
        let b = [1.5, 2.0, 2.0, 4.0 + 2.0 * COMPARE_SECONDS, 5.0];
        let ab = win_tie_loss(&a, &b);
        let ba = win_tie_loss(&b, &a);
        assert_eq!(ab.wins + ab.ties + ab.losses, a.len());
        assert_eq!((ab.wins, ab.ties, ab.losses), (ba.losses, ba.ties, ba.wins));
        assert_eq!(
            ab,
            WinTieLoss {
                wins: 2,
                ties: 2,
                losses: 1
            }
        );
        // against itself: all ties
        assert_eq!(win_tie_loss(&a, &a).ties, a.len());
    }

    #[test]
    fn bins_respect_the_bin_count_and_put_each_value_in_its_nearest_bin() {
        let cases: [&[f64]; 5] = [
            &[0.0],
            &[0.013, 0.2, 0.0, 0.0],
            &[-1.3, 17.2, 0.4, 0.0],
            &[250.0, 3.0],
            &[-0.004, -0.001],
        ];
        for v in cases {
            for max in [1, 5, 40] {
                let (w, b) = bins(v, max).unwrap();
                assert!(w > 0.0);
                assert_eq!(b.len(), v.len());
                let lo = b.iter().copied().min().unwrap().min(0);
                let hi = b.iter().copied().max().unwrap().max(0);
                assert!((hi - lo + 1) as usize <= max, "{v:?} {max}: {w} {b:?}");
                for (x, k) in v.iter().zip(&b) {
                    assert!(
                        (x - *k as f64 * w).abs() <= 0.5 * w + 1e-12,
                        "{x} not in bin {k} of {w}"
                    );
                }
                // the width is the smallest of its 1-2-5 ladder: the next smaller one needs more bins
                let mantissa = w / 10f64.powf(w.log10().floor());
                let smaller = if (mantissa - 5.0).abs() < 1e-9 {
                    w * 0.4
                } else {
                    w * 0.5
                };
                if smaller >= 1e-6 {
                    let count = (v.iter().fold(0.0f64, |a, b| a.max(*b)) / smaller).round()
                        - (v.iter().fold(0.0f64, |a, b| a.min(*b)) / smaller).round()
                        + 1.0;
                    assert!(count > max as f64, "{v:?} {max}: {smaller} would do");
                }
            }
        }
        assert!(bins(&[], 10).is_none());
        assert!(bins(&[f64::NAN], 10).is_none());
    }
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn win_tie_loss_99() {
        let w = win_tie_loss(&[1.0, 2.0, 3.0], &[2.0, 2.0, 1.0]);
        assert_eq!(
            w,
            WinTieLoss {
                wins: 1,
                ties: 1,
                losses: 1
            }
        );
    }
    #[test]
    fn suite_seconds_184() {
        use crate::report::SuiteResult;
        let empty = SuiteResult {
            entries: vec![],
            times: vec![],
            time_s: 0.0,
        };
        assert!(suite_seconds(&empty, crate::plan::Criterion::Label).is_none());
    }
    #[test]
    fn bins_218() {
        let (width, bins) = super::bins(&[0.0, 0.12, 0.9], 20).unwrap();
        assert_eq!(width, 0.05);
        assert_eq!(bins, vec![0, 2, 18]);
    }
}
