//! The benchmark suites in the report: their table in the summary (section 1) and their details
//! (section 7). Per suite, the exact planner against each baseline (paths won, tied and lost, the
//! counts it saves) and every strategy's totals over the suite's paths (uncovered points, label
//! switches, reconfigurations, joint travel). A suite whose scenario enables smoothing also executes
//! every plan: its per-path data carry each plan's executed seconds.

use std::fmt::Write as _;

use super::folder::Writer;
use super::run::{compare_suite, primary_count, Comparison, Outcome, ScenarioResult, SuiteEntry};
use super::svg;
use super::table::{fixed, int, opt_int, opt_num, text, Cell, Table};
use crate::error::Result;
use crate::plan::registry::StrategyKind;
use crate::plan::Metrics;

/// The order strategies appear in the suite tables (the summary's order).
const ORDER: [StrategyKind; 4] = [
    StrategyKind::Paper,
    StrategyKind::Exact,
    StrategyKind::Fixed,
    StrategyKind::Nearest,
];

/// One strategy's totals over the paths of a suite it planned.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Totals {
    /// Paths the strategy planned (the others it could not: for example `nearest` without joints).
    pub planned: usize,
    /// Uncovered points, summed over the planned paths.
    pub uncovered: usize,
    /// Label switches, summed.
    pub label_switches: usize,
    /// Reconfigurations, summed; `None` when a planned path has no joint values to count them.
    pub reconfigurations: Option<usize>,
    /// Joint travel, rad, summed; `None` when a planned path has no joint values.
    pub joint_travel: Option<f64>,
}

/// The totals of `kind` over `entries`; `None` when the suite did not run that strategy.
///
/// # Complexity
/// `O(paths)`.
pub(crate) fn totals(entries: &[SuiteEntry], kind: StrategyKind) -> Option<Totals> {
    let mut t = Totals {
        reconfigurations: Some(0),
        joint_travel: Some(0.0),
        ..Totals::default()
    };
    let mut ran = false;
    for e in entries {
        let Some((_, m)) = e.metrics.iter().find(|(k, _)| *k == kind) else {
            continue;
        };
        ran = true;
        let Ok(m) = m else { continue };
        t.planned += 1;
        t.uncovered += uncovered(m);
        t.label_switches += m.label_switches;
        t.reconfigurations = t.reconfigurations.zip(m.reconfigurations).map(|(a, b)| a + b);
        t.joint_travel = t.joint_travel.zip(m.joint_travel).map(|(a, b)| a + b);
    }
    ran.then_some(t)
}

fn uncovered(m: &Metrics) -> usize {
    m.uncovered.iter().map(|r| r.len()).sum()
}

/// The suite's strategies, in [`ORDER`], with their totals.
fn all_totals(entries: &[SuiteEntry]) -> Vec<(StrategyKind, Totals)> {
    ORDER
        .iter()
        .filter_map(|&k| totals(entries, k).map(|t| (k, t)))
        .collect()
}

/// `a / b / c / d` over the strategies, a dash where one has no value or did not plan every path.
fn per_strategy(all: &[(StrategyKind, Totals)], paths: usize, f: impl Fn(&Totals) -> Option<String>) -> Cell {
    let cells: Vec<String> = ORDER
        .iter()
        .map(|k| {
            all.iter()
                .find(|(x, _)| x == k)
                .filter(|(_, t)| t.planned == paths)
                .and_then(|(_, t)| f(t))
                .unwrap_or_else(|| "—".to_string())
        })
        .collect();
    text(cells.join(" / "))
}

/// What the suite's criterion counts, in words.
fn counted(criterion: crate::plan::Criterion) -> String {
    match criterion.name() {
        "label" => "label switches".to_string(),
        "reconfiguration" => "reconfigurations".to_string(),
        other => format!("{other} (primary count)"),
    }
}

/// The summary's suite table, and its bottom line: where the exact planner gains most against the
/// paper's rule, and whether it ever loses.
pub(super) fn summary_table(suites: &[&ScenarioResult]) -> (Table, Vec<String>) {
    let baselines = [StrategyKind::Paper, StrategyKind::Fixed, StrategyKind::Nearest];
    let names: Vec<&str> = ORDER.iter().map(|k| k.name()).collect();
    let mut header = vec![
        "suite".to_string(),
        "paths".to_string(),
        "limits".to_string(),
        "candidates".to_string(),
        "criterion".to_string(),
        format!("reconfigurations: {}", names.join(" / ")),
        format!("label switches: {}", names.join(" / ")),
        format!("joint travel (rad): {}", names.join(" / ")),
    ];
    header.extend(
        baselines
            .iter()
            .map(|b| format!("exact vs {}: W / T / L (saved)", b.name())),
    );
    header.push("exact (time) vs paper, executed: s saved (timed paths; W / T / L)".to_string());
    let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&hdr);
    let mut losses = 0;
    let mut paths = 0;
    // (suite, criterion, wins, ties, paths, saved) of the suite where exact saves most against the paper
    let mut best: Option<(String, crate::plan::Criterion, usize, usize, usize, i64)> = None;
    // executed seconds the time plan saves against the paper's rule: (suite, saved, timed paths, W/T/L)
    let mut seconds: Vec<(String, f64, usize, super::executed::WinTieLoss)> = Vec::new();
    for r in suites {
        let Outcome::Suite(s) = &r.outcome else { continue };
        let sc = &r.scenario;
        let n = s.entries.len();
        paths += n;
        let cmp = compare_suite(&s.entries, sc.criterion);
        let all = all_totals(&s.entries);
        let mut row = vec![
            text(&sc.name),
            int(n),
            text(sc.limits.name()),
            int(sc.candidates.size()),
            text(sc.criterion.name()),
            per_strategy(&all, n, |t| t.reconfigurations.map(|v| v.to_string())),
            per_strategy(&all, n, |t| Some(t.label_switches.to_string())),
            per_strategy(&all, n, |t| t.joint_travel.map(|v| fixed(v, 0))),
        ];
        for b in baselines {
            match cmp.iter().find(|c| c.baseline == b.name()) {
                Some(c) => {
                    losses += c.losses;
                    let saved: i64 = c.savings.iter().sum();
                    if b == StrategyKind::Paper && best.as_ref().map_or(true, |x| (saved, c.wins) > (x.5, x.2)) {
                        best = Some((sc.name.clone(), sc.criterion, c.wins, c.ties, n, saved));
                    }
                    row.push(text(format!("{} / {} / {} ({saved})", c.wins, c.ties, c.losses)));
                }
                None => row.push(Cell::Missing),
            }
        }
        let timed = super::executed::suite_seconds(s, sc.criterion).and_then(|x| {
            let v = x.versus("exact (time)")?;
            let paper = x.versus("paper")?;
            Some((v.paper - v.seconds, v.paths, paper.time))
        });
        row.push(match timed {
            Some((saved, paths, w)) => {
                seconds.push((sc.name.clone(), saved, paths, w));
                text(format!(
                    "{} ({paths}; {} / {} / {})",
                    fixed(saved, 2),
                    w.wins,
                    w.ties,
                    w.losses
                ))
            }
            None => Cell::Missing,
        });
        t.push(row);
    }
    let mut lines = Vec::new();
    if let Some(line) = seconds_line(&seconds) {
        lines.push(line);
    }
    if let Some((name, criterion, wins, ties, n, saved)) = best.filter(|b| b.2 > 0) {
        lines.push(format!(
            "**On the random suites the exact planner gains most in `{name}`**: it beats the paper's rule on {wins} of \
             {n} paths, saving {saved} {} in all, and ties on {ties}.",
            counted(criterion)
        ));
    }
    if !suites.is_empty() {
        lines.push(if losses == 0 {
            format!(
                "No loss on any of the {paths} suite paths: the exact planner is never worse than a baseline on its \
                 criterion, as its optimality requires."
            )
        } else {
            format!("**{losses} losses on the suites: the exact planner is optimal, so each is a bug (section 7).**")
        });
    }
    (t, lines)
}

/// The summary's line on the random suites in executed seconds: what the time plan saves against
/// the paper's rule in all and where it saves most.
fn seconds_line(seconds: &[(String, f64, usize, super::executed::WinTieLoss)]) -> Option<String> {
    let best = seconds
        .iter()
        .max_by(|a, b| a.1.partial_cmp(&b.1).unwrap_or(std::cmp::Ordering::Equal))?;
    let total: f64 = seconds.iter().map(|x| x.1).sum();
    let paths: usize = seconds.iter().map(|x| x.2).sum();
    let losses: usize = seconds.iter().map(|x| x.3.losses).sum();
    let names: Vec<String> = seconds.iter().map(|x| format!("`{}`", x.0)).collect();
    Some(format!(
        "**On the {} timed random suites the exact planner under the time criterion saves {} s of executed time \
         against the paper's rule over {paths} paths ({} s per path)**, most in `{}`: {} s over {} paths, faster on \
         {}, as fast on {}, slower on {}{}. Timed suites: {}.",
        seconds.len(),
        fixed(total, 2),
        fixed(total / paths.max(1) as f64, 3),
        best.0,
        fixed(best.1, 2),
        best.2,
        best.3.wins,
        best.3.ties,
        best.3.losses,
        if losses > 0 {
            format!(
                " ({losses} path{} slower over all suites: the plan minimises its timing model, not the executed \
                 seconds)",
                if losses == 1 { "" } else { "s" }
            )
        } else {
            String::new()
        },
        names.join(", ")
    ))
}

/// Section 7.
pub(super) fn section(w: &mut Writer, md: &mut String, suites: &[&ScenarioResult]) -> Result<()> {
    let _ = writeln!(md, "## 7. Benchmark suites: the exact planner against each baseline\n");
    let _ = writeln!(
        md,
        "Per suite, first every strategy's totals over its paths (a strategy that cannot plan a path, such as \
         `nearest` without joint values, is counted over the paths it planned), then per baseline: *win* = the \
         exact plan leaves fewer points uncovered or, as many, has a lower primary count (label switches, or \
         reconfigurations under that criterion); *tie* = equal; *loss* = worse (the exact planner is optimal over \
         the same candidates, so a loss would be a bug and would show here). *Savings* = the baseline's primary \
         count minus the exact one, over paths where both cover the same points. *Extra uncovered* = points the \
         baseline leaves uncovered although a candidate exists. A histogram of the savings is drawn where some \
         path saves anything.\n"
    );
    for r in suites {
        let Outcome::Suite(s) = &r.outcome else { continue };
        let sc = &r.scenario;
        let _ = writeln!(md, "### {}\n", sc.name);
        let feasible = s.entries.iter().filter(|e| e.uncoverable == 0).count();
        let _ = writeln!(
            md,
            "{}: {} instances ({} fully coverable), limits `{}`, {} candidates, criterion `{}`.\n",
            sc.description,
            s.entries.len(),
            feasible,
            sc.limits,
            sc.candidates.size(),
            sc.criterion.name()
        );
        let mut t = Table::new(&[
            "strategy",
            "paths planned",
            "uncovered points",
            "label switches",
            "reconfigurations",
            "joint travel (rad)",
        ]);
        for (k, x) in all_totals(&s.entries) {
            t.push(vec![
                text(k.name()),
                int(x.planned),
                int(x.uncovered),
                int(x.label_switches),
                opt_int(x.reconfigurations),
                opt_num(x.joint_travel, 3),
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        w.table(&format!("data/{}/totals", sc.name), &t)?;

        let cmp: Vec<Comparison> = compare_suite(&s.entries, sc.criterion);
        let mut t = Table::new(&[
            "baseline",
            "wins",
            "ties",
            "losses",
            "not run",
            "mean savings",
            "max savings",
            "total savings",
            "extra uncovered",
        ]);
        for c in &cmp {
            let total: i64 = c.savings.iter().sum();
            let mean = if c.savings.is_empty() {
                None
            } else {
                Some(total as f64 / c.savings.len() as f64)
            };
            t.push(vec![
                text(&c.baseline),
                int(c.wins),
                int(c.ties),
                int(c.losses),
                int(c.not_run),
                opt_num(mean, 2),
                opt_int(c.savings.iter().copied().max().map(|v| v.max(0) as usize)),
                int(total),
                int(c.extra_uncovered),
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        w.table(&format!("data/{}/comparison", sc.name), &t)?;
        let what = counted(sc.criterion);
        for c in &cmp {
            if c.savings.iter().all(|v| *v == 0) {
                continue;
            }
            let title = format!("{}: {what} saved by exact vs {}", sc.name, c.baseline);
            if let Some(svg) = svg::histogram(&c.savings, &title, &format!("{what} saved"), "paths")? {
                w.figure(
                    md,
                    &format!("figures/{}-savings-{}.svg", sc.name, c.baseline),
                    &svg,
                    &format!("{}: {what} saved against {}", sc.name, c.baseline),
                    &format!(
                        "{}: how many {what} the exact plan saves against the {} plan on each of the {} paths where \
                         both cover the same points (bar labels: number of paths).",
                        sc.name,
                        c.baseline,
                        c.savings.len()
                    ),
                )?;
            }
        }
        paths_table(w, s, sc)?;
    }
    let (free_md, free_tables) = super::freedom::section(suites);
    md.push_str(&free_md);
    for (stem, t) in &free_tables {
        w.table(stem, t)?;
    }
    super::executed::section(w, md, suites)?;
    let seconds = super::time::section(suites)?;
    md.push_str(&seconds.markdown);
    for (stem, t) in &seconds.tables {
        w.table(stem, t)?;
    }
    Ok(())
}

/// The per-path data file of a suite: per strategy its primary count, uncovered points, travel and
/// executed seconds (empty where the scenario does not execute its plans).
fn paths_table(w: &mut Writer, s: &super::run::SuiteResult, sc: &super::scenario::Scenario) -> Result<()> {
    let mut header = vec!["seed".to_string(), "uncoverable points".to_string()];
    let kinds: Vec<StrategyKind> = s
        .entries
        .first()
        .map_or(Vec::new(), |e| e.metrics.iter().map(|(k, _)| *k).collect());
    for k in &kinds {
        header.push(format!("{} switches", k.name()));
        header.push(format!("{} uncovered", k.name()));
        header.push(format!("{} travel", k.name()));
        header.push(format!("{} executed (s)", k.name()));
    }
    let hdr: Vec<&str> = header.iter().map(|h| h.as_str()).collect();
    let mut t = Table::new(&hdr);
    for e in &s.entries {
        let mut row = vec![int(e.seed as i64), int(e.uncoverable)];
        for (k, (_, m)) in e.metrics.iter().enumerate() {
            match m {
                Ok(m) => {
                    row.push(int(primary_count(m, sc.criterion)));
                    row.push(int(uncovered(m)));
                    row.push(opt_num(m.joint_travel, 3));
                }
                Err(_) => row.extend([Cell::Missing, Cell::Missing, Cell::Missing]),
            }
            // seconds of the executed plan, where the scenario executes its plans
            row.push(opt_num(e.executed.get(k).copied().flatten().map(|x| x.duration), 3));
        }
        t.push(row);
    }
    w.table(&format!("data/{}/paths", sc.name), &t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::candidates::Run;

    fn metrics(uncovered: usize, switches: usize, reconf: Option<usize>, travel: Option<f64>) -> Metrics {
        Metrics {
            feasible: uncovered == 0,
            uncovered: if uncovered == 0 {
                Vec::new()
            } else {
                vec![Run {
                    first: 1,
                    last: uncovered,
                }]
            },
            label_switches: switches,
            jumps: reconf.map(|r| r - switches),
            reconfigurations: reconf,
            joint_travel: travel,
            blocks: Vec::new(),
            switches: Vec::new(),
            model_duration: None,
            executed_duration: None,
        }
    }

    #[test]
    fn totals_sum_planned_paths_and_drop_counts_a_path_lacks() {
        let e = |m: Vec<(StrategyKind, std::result::Result<Metrics, String>)>| SuiteEntry {
            seed: 1,
            uncoverable: 0,
            executed: vec![None; m.len()],
            metrics: m,
            exact_time: None,
        };
        let entries = vec![
            e(vec![
                (StrategyKind::Exact, Ok(metrics(0, 1, Some(2), Some(1.5)))),
                (StrategyKind::Paper, Ok(metrics(2, 3, Some(3), Some(2.0)))),
                (StrategyKind::Nearest, Err("no joints".into())),
            ]),
            e(vec![
                (StrategyKind::Exact, Ok(metrics(0, 2, Some(2), Some(0.5)))),
                (StrategyKind::Paper, Ok(metrics(1, 2, None, None))),
                (StrategyKind::Nearest, Err("no joints".into())),
            ]),
        ];
        let x = totals(&entries, StrategyKind::Exact).unwrap();
        assert_eq!(
            (x.planned, x.uncovered, x.label_switches, x.reconfigurations),
            (2, 0, 3, Some(4))
        );
        assert!((x.joint_travel.unwrap() - 2.0).abs() < 1e-12);
        let p = totals(&entries, StrategyKind::Paper).unwrap();
        assert_eq!((p.planned, p.uncovered, p.label_switches), (2, 3, 5));
        assert_eq!((p.reconfigurations, p.joint_travel), (None, None));
        assert_eq!(totals(&entries, StrategyKind::Nearest).unwrap().planned, 0);
        assert!(totals(&entries, StrategyKind::Fixed).is_none());
        let all = all_totals(&entries);
        let cell = per_strategy(&all, 2, |t| t.reconfigurations.map(|v| v.to_string()));
        assert_eq!(cell, text("— / 4 / — / —"));
    }
}
