//! Section 1 of the report, the one-screen summary: on the paper's Experiments 1-4 (survey limits,
//! all 8 branches) and on every random suite, the exact planner against the paper's rule and the two
//! industrial baselines, in the figures a user pays in, and what a reader would ask about them.
//!
//! Every sentence is computed from the run: which experiment the exact planner wins and by how much,
//! where its peak jerk is higher than the paper's rule's and at which reconfiguration, which
//! reconfigurations are joint unwindings rather than label switches.

use std::fmt::Write as _;

use super::experiments::{experiments, Experiment, ROWS};
use super::facts::{Facts, TIME};
use super::folder::Writer;
use super::run::{Outcome, ScenarioResult, StrategyResult};
use super::scenario::PathSource;
use super::scenarios::{joints_figure, Drawn};
use super::svg::{grouped_bars, BarPanel};
use super::table::{int, num, opt_int, opt_num, text, Cell, Table};
use super::text::count_text;
use crate::error::Result;
use crate::plan::registry::StrategyKind;
use crate::plan::Criterion;
use crate::robot::LimitSet;

fn secs(f: &Facts) -> Option<f64> {
    f.seconds.map(|s| s.value)
}

/// Section 1.
pub(super) fn section(w: &mut Writer, md: &mut String, results: &[ScenarioResult]) -> Result<()> {
    let exps = experiments(results);
    let suites: Vec<&ScenarioResult> = results
        .iter()
        .filter(|r| matches!(r.outcome, Outcome::Suite(_)))
        .collect();
    if exps.is_empty() && suites.is_empty() {
        return Ok(());
    }
    let _ = writeln!(md, "## 1. Summary\n");
    let suite_table = super::suites::summary_table(&suites);
    let mut bottom: Vec<String> = seconds_headline(&exps).into_iter().collect();
    bottom.extend(experiment_headline(&exps));
    bottom.extend(suite_table.1.iter().cloned());
    for line in &bottom {
        let _ = writeln!(md, "- {line}");
    }
    if !bottom.is_empty() {
        let _ = writeln!(md);
    }
    if !exps.is_empty() {
        experiments_summary(w, md, &exps, results)?;
    }
    if !suites.is_empty() {
        let _ = writeln!(md, "### Random suites\n");
        let _ = writeln!(
            md,
            "Seeded random paths (and random availability tables) nobody tuned. Per suite, every strategy's totals \
             over the paths (paper / exact / fixed / nearest; a dash where a strategy cannot plan every path or \
             has no joint values to count with), then the exact planner against each baseline as paths won / tied \
             / lost on (uncovered points, then the suite's criterion), in brackets the total of that criterion's \
             count it saves; the last column is in executed seconds: what the exact planner under the time criterion \
             saves against the paper's rule over the paths where every plan covers every point and verifies \
             (section 7 has every plan's executed and model seconds).\n"
        );
        let _ = writeln!(md, "{}", suite_table.0.markdown());
        w.table("data/summary-suites", &suite_table.0)?;
    }
    Ok(())
}

/// Whether the run holds experiment scenarios under the Table 1 limits and none of them has a point
/// with a candidate.
fn table1_is_empty(results: &[ScenarioResult]) -> bool {
    let mut any = false;
    for r in results {
        if let (Outcome::Single(s), PathSource::Experiment { .. }) = (&r.outcome, &r.scenario.source) {
            if r.scenario.limits == LimitSet::Table1 {
                any = true;
                if s.availability.points().iter().any(|p| !p.is_empty()) {
                    return false;
                }
            }
        }
    }
    any
}

fn experiments_summary(
    w: &mut Writer,
    md: &mut String,
    exps: &[Experiment<'_>],
    results: &[ScenarioResult],
) -> Result<()> {
    let points: Vec<String> = exps.iter().map(|e| e.points.to_string()).collect();
    let mut uniq = points.clone();
    uniq.dedup();
    let _ = writeln!(
        md,
        "### The paper's Experiments 1-4 (survey limits, all 8 branches, n = {})\n",
        uniq.join(", ")
    );
    let names: Vec<&str> = ROWS.iter().map(|r| r.0).collect();
    let _ = writeln!(
        md,
        "Every strategy on the paper's paths under the limits of its Section 3.2.1{}, choosing among all 8 IK \
         branches; the exact planner once per criterion (label switches, reconfigurations, time). The seconds \
         are executed seconds: {}. A strategy that leaves more points uncovered than the others executes less \
         path (marked). Every strategy's counts, joint travel and peak jerk: \
         [`data/summary-experiments.csv`](data/summary-experiments.csv).\n",
        if table1_is_empty(results) {
            " (under its Table 1 limits no point of these paths has a candidate: nothing to plan, section 2)"
        } else {
            ""
        },
        TIME.meaning()
    );
    let mut header = vec![
        "experiment".to_string(),
        "points no plan covers".to_string(),
        format!("reconfigurations: {}", names.join(" / ")),
    ];
    header.extend(names.iter().map(|n| format!("{n} (s)")));
    header.push("exact (time) saves vs paper (s)".to_string());
    let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut compact = Table::new(&hdr);
    let mut t = Table::new(&[
        "experiment",
        "strategy",
        "uncovered points",
        "reconfigurations",
        "label switches",
        TIME.header(),
        "seconds saved vs paper",
        "joint travel (rad)",
        "peak jerk (rad/s³)",
        "against the paper",
    ]);
    for e in exps {
        let paper = e.row(StrategyKind::Paper, Criterion::Label);
        let facts: Vec<Option<Facts>> = ROWS.iter().map(|(_, k, c)| e.row(*k, *c)).collect();
        for (k, ((name, kind, _), f)) in ROWS.iter().zip(&facts).enumerate() {
            let Some(f) = f else { continue };
            let verdict = match (&paper, *kind) {
                (_, StrategyKind::Paper) | (None, _) => text("—"),
                (Some(p), _) => text(f.verdict(p).word()),
            };
            t.push(vec![
                if k == 0 {
                    text(format!("{}", e.number))
                } else {
                    text("")
                },
                text(*name),
                int(f.uncovered),
                opt_int(f.reconfigurations),
                int(f.label_switches),
                f.seconds.map_or(Cell::Missing, |s| num(s.value, 2)),
                opt_num(paper.as_ref().and_then(|p| saved_vs(p, f)), 2),
                opt_num(f.joint_travel, 1),
                f.peak_jerk.map_or(Cell::Missing, |j| num(j.value, 0)),
                verdict,
            ]);
        }
        let least = e.uncoverable();
        let counts: Vec<String> = facts
            .iter()
            .map(|f| f.as_ref().map_or("—".to_string(), |f| f.count().to_string()))
            .collect();
        let mut row = vec![text(e.number.to_string()), int(least), text(counts.join(" / "))];
        for f in &facts {
            row.push(match f.as_ref().and_then(|f| secs(f).map(|v| (f, v))) {
                None => Cell::Missing,
                Some((f, v)) if f.uncovered > least => text(format!(
                    "{} (+{} uncovered)",
                    super::table::fixed(v, 2),
                    f.uncovered - least
                )),
                Some((_, v)) => num(v, 2),
            });
        }
        let time = facts[3].as_ref();
        row.push(opt_num(paper.as_ref().zip(time).and_then(|(p, x)| saved_vs(p, x)), 2));
        compact.push(row);
    }
    let _ = writeln!(md, "{}", compact.markdown());
    w.table("data/summary-seconds", &compact)?;
    w.table("data/summary-experiments", &t)?;
    for line in super::experiment_notes::experiment_notes(exps) {
        let _ = writeln!(md, "- {line}");
    }
    let _ = writeln!(md);
    headline_figure(w, md, exps)?;
    time_figure(w, md, exps)?;
    Ok(())
}

/// A figure of the experiment where the time plan and the count plan differ most in executed
/// seconds: both plans' joint trajectories on the same axes, captioned with both durations.
fn time_figure(w: &mut Writer, md: &mut String, exps: &[Experiment<'_>]) -> Result<()> {
    let mut best: Option<(
        f64,
        &Experiment<'_>,
        &str,
        Facts,
        Facts,
        &StrategyResult,
        &StrategyResult,
    )> = None;
    for e in exps {
        let Some((s, time)) = e.result(StrategyKind::Exact, Criterion::Time) else {
            continue;
        };
        let Some((name, count)) = [
            ("exact (reconfiguration)", Criterion::Reconfiguration),
            ("exact (label)", Criterion::Label),
        ]
        .iter()
        .find_map(|(n, c)| e.result(StrategyKind::Exact, *c).map(|(_, r)| (*n, r))) else {
            continue;
        };
        let (Ok(a), Ok(b)) = (&count.plan, &time.plan) else {
            continue;
        };
        if a.choice() == b.choice() {
            continue;
        }
        let (Some(fa), Some(fb)) = (Facts::of(s, count), Facts::of(s, time)) else {
            continue;
        };
        let (Some(ta), Some(tb)) = (secs(&fa), secs(&fb)) else {
            continue;
        };
        let d = (ta - tb).abs();
        if best.as_ref().map_or(true, |b| d > b.0) {
            best = Some((d, e, name, fa, fb, count, time));
        }
    }
    let Some((_, e, name, fa, fb, count, time)) = best else {
        return Ok(());
    };
    let drawn = [
        Drawn {
            result: count,
            facts: &fa,
            name: name.to_string(),
            colour: 1,
        },
        Drawn {
            result: time,
            facts: &fb,
            name: "exact (time)".to_string(),
            colour: 2,
        },
    ];
    let title = format!("Experiment {}: the count plan and the time plan", e.number);
    let Some((svg, _)) = joints_figure(&drawn, &title)? else {
        return Ok(());
    };
    let describe = |f: &Facts| {
        format!(
            "{}, {} s executed",
            count_text(f.count(), "reconfiguration"),
            super::table::fixed(secs(f).unwrap_or(0.0), 2)
        )
    };
    let _ = writeln!(
        md,
        "Where the time plan and the count plan differ most in executed seconds, Experiment {}: {} with {}, exact \
         (time) with {}.\n",
        e.number,
        name,
        describe(&fa),
        describe(&fb)
    );
    w.figure(
        md,
        "figures/summary-time-plan.svg",
        &svg,
        &format!(
            "Experiment {}: joint trajectories of the {name} and exact (time) plans",
            e.number
        ),
        &format!(
            "Experiment {} (n = {}): the executed joint trajectories of the {name} plan ({}) and the exact (time) plan \
             ({}) on the same axes (degrees against seconds); dashed lines mark each reconfiguration, labelled \
             `from→to @point` in the top panel.",
            e.number,
            e.points,
            describe(&fa),
            describe(&fb)
        ),
    )
}

/// The executed seconds `x` saves against the paper's plan `p`, where both ran and cover the same
/// points.
fn saved_vs(p: &Facts, x: &Facts) -> Option<f64> {
    (p.uncovered == x.uncovered).then_some(())?;
    Some(secs(p)? - secs(x)?)
}

/// Where two durations count as the same, seconds: the summary prints hundredths.
const SAME_SECONDS: f64 = 0.005;

/// The bottom line of the experiments in seconds: what the exact planner under the time criterion
/// saves against the paper's rule, in all and per experiment.
fn seconds_headline(exps: &[Experiment<'_>]) -> Option<String> {
    let (mut total_paper, mut total_time) = (0.0, 0.0);
    let (mut saves, mut same, mut slower) = (Vec::new(), Vec::new(), Vec::new());
    let mut numbers = Vec::new();
    for e in exps {
        let (Some(p), Some(x)) = (
            e.row(StrategyKind::Paper, Criterion::Label),
            e.row(StrategyKind::Exact, Criterion::Time),
        ) else {
            continue;
        };
        let (Some(d), Some(ps), Some(xs)) = (saved_vs(&p, &x), secs(&p), secs(&x)) else {
            continue;
        };
        total_paper += ps;
        total_time += xs;
        numbers.push(e.number.to_string());
        if d > SAME_SECONDS {
            saves.push(format!(
                "{d:.2} s in Experiment {} ({xs:.2} s instead of {ps:.2} s)",
                e.number
            ));
        } else if d < -SAME_SECONDS {
            slower.push(format!("{:.2} s in Experiment {}", -d, e.number));
        } else {
            same.push(e.number.to_string());
        }
    }
    if saves.is_empty() && same.is_empty() && slower.is_empty() {
        return None;
    }
    let mut out = format!(
        "**On the paper's Experiment{} {} the exact planner under the time criterion executes in {total_time:.2} s \
         where the paper's rule takes {total_paper:.2} s ({:.2} s saved)**",
        if numbers.len() > 1 { "s" } else { "" },
        numbers.join(", "),
        total_paper - total_time
    );
    if !saves.is_empty() {
        let _ = write!(out, ": it saves {}", saves.join(", "));
    }
    if !same.is_empty() {
        let _ = write!(
            out,
            "; as fast in Experiment{} {}",
            if same.len() > 1 { "s" } else { "" },
            same.join(", ")
        );
    }
    if !slower.is_empty() {
        let _ = write!(
            out,
            "; slower by {} (its timing model misjudges the executed trajectory there)",
            slower.join(", ")
        );
    }
    out.push('.');
    Some(out)
}

/// The bottom line of the experiments: where the exact planner beats the paper's rule and by how
/// much, and where it ties. The exact plan compared is the one minimising reconfigurations (on
/// reconfigurations, where no plan of the exact planner can lose), or else the one minimising label
/// switches (on label switches).
fn experiment_headline(exps: &[Experiment<'_>]) -> Vec<String> {
    let mut out = Vec::new();
    let mut wins = Vec::new();
    let mut ties = Vec::new();
    for e in exps {
        let Some(p) = e.row(StrategyKind::Paper, Criterion::Label) else {
            continue;
        };
        let (x, what) = match e.row(StrategyKind::Exact, Criterion::Reconfiguration) {
            Some(x) => (x, "reconfiguration"),
            None => match e.row(StrategyKind::Exact, Criterion::Label) {
                Some(x) => (x, "label switch"),
                None => continue,
            },
        };
        let (xc, pc) = if what == "label switch" {
            (x.label_switches, p.label_switches)
        } else {
            (x.count(), p.count())
        };
        match (x.uncovered, xc).cmp(&(p.uncovered, pc)) {
            std::cmp::Ordering::Less => {
                let time = match (secs(&x), secs(&p)) {
                    (Some(a), Some(b)) => format!(", {a:.2} s instead of {b:.2} s executed"),
                    _ => String::new(),
                };
                wins.push(format!(
                    "Experiment {} ({} instead of {pc}{time})",
                    e.number,
                    count_text(xc, what)
                ));
            }
            std::cmp::Ordering::Equal => ties.push(e.number.to_string()),
            std::cmp::Ordering::Greater => out.push(format!(
                "**Experiment {}: the exact plan has more {what}s than the paper's rule, which its optimality \
                 excludes: a bug.**",
                e.number
            )),
        }
    }
    let plural = |v: &[String]| if v.len() > 1 { "s" } else { "" };
    if !wins.is_empty() {
        out.insert(
            0,
            format!(
                "**On the paper's experiments the exact planner beats the paper's rule in {}**{}.",
                wins.join(" and "),
                if ties.is_empty() {
                    String::new()
                } else {
                    format!(
                        "; it ties in Experiment{} {}, where the rule's plan is already optimal",
                        plural(&ties),
                        ties.join(", ")
                    )
                }
            ),
        );
    } else if !ties.is_empty() {
        out.insert(
            0,
            format!(
                "On the paper's experiments the exact planner ties the paper's rule (Experiment{} {}): the rule's \
                 plan is already optimal there.",
                plural(&ties),
                ties.join(", ")
            ),
        );
    }
    out
}

/// The summary's figure: reconfigurations and seconds per experiment and strategy.
fn headline_figure(w: &mut Writer, md: &mut String, exps: &[Experiment<'_>]) -> Result<()> {
    let groups: Vec<String> = exps.iter().map(|e| format!("Experiment {}", e.number)).collect();
    let series: Vec<String> = ROWS.iter().map(|r| r.0.to_string()).collect();
    let rows = |f: &dyn Fn(&Facts) -> Option<f64>| -> Vec<Vec<Option<f64>>> {
        exps.iter()
            .map(|e| ROWS.iter().map(|(_, k, c)| e.row(*k, *c).and_then(|x| f(&x))).collect())
            .collect()
    };
    let reconf = rows(&|f| f.reconfigurations.map(|v| v as f64));
    let time = rows(&|f| secs(f));
    let mut panels = vec![BarPanel {
        y_desc: "reconfigurations".into(),
        values: reconf,
        decimals: 0,
    }];
    if time.iter().flatten().any(Option::is_some) {
        panels.push(BarPanel {
            y_desc: TIME.header().into(),
            values: time,
            decimals: 2,
        });
    }
    let uncovered = rows(&|f| Some(f.uncovered as f64));
    let differ = uncovered.iter().any(|g| {
        let v: Vec<f64> = g.iter().flatten().copied().collect();
        v.first().is_some_and(|first| v.iter().any(|x| x != first))
    });
    if differ {
        panels.push(BarPanel {
            y_desc: "uncovered points".into(),
            values: uncovered,
            decimals: 0,
        });
    }
    let what: Vec<&str> = panels.iter().map(|p| p.y_desc.as_str()).collect();
    let svg = grouped_bars(
        "The paper's experiments: each strategy's plan",
        &groups,
        &series,
        &panels,
    )?;
    w.figure(
        md,
        "figures/summary.svg",
        &svg,
        &format!("The paper's experiments, per strategy: {}", what.join(", ")),
        &format!(
            "Per strategy on the paper's Experiments 1-4 (survey limits, 8 branches), from top to bottom: {}; fewer \
             is better. Values above the bars; n/a where a strategy has no value.",
            what.join(", ")
        ),
    )
}
