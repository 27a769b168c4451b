//! The notes under the summary's experiments table: what a reader asks about it (a peak jerk above
//! the paper rule's, reconfigurations that are joint unwindings, points no plan covers), each
//! answered from the run.

use std::f64::consts::PI;

use super::experiments::{Experiment, ROWS};
use super::facts::Facts;
use super::text::count_text;
use crate::plan::registry::StrategyKind;
use crate::plan::Criterion;

/// What a reader asks about the experiments table, answered from the data.
pub(super) fn experiment_notes(exps: &[Experiment<'_>]) -> Vec<String> {
    let mut notes = Vec::new();
    notes.extend(jerk_notes(exps));
    notes.extend(unwinding_note(exps));
    notes.extend(uncovered_note(exps));
    notes
}

/// Where an exact plan's peak jerk is clearly above the paper rule's: by how much, where, and why.
fn jerk_notes(exps: &[Experiment<'_>]) -> Vec<String> {
    let mut notes = Vec::new();
    for e in exps {
        let Some(p) = e.row(StrategyKind::Paper, Criterion::Label) else {
            continue;
        };
        let Some(pj) = p.peak_jerk else { continue };
        let mut higher: Vec<(&str, Facts)> = Vec::new();
        for (name, criterion) in [
            ("fewest label switches", Criterion::Label),
            ("fewest reconfigurations", Criterion::Reconfiguration),
        ] {
            if let Some(x) = e.row(StrategyKind::Exact, criterion) {
                if x.peak_jerk.is_some_and(|j| j.value > 1.05 * pj.value) {
                    higher.push((name, x));
                }
            }
        }
        let same = higher.len() == 2 && higher[0].1.list == higher[1].1.list;
        let which = match (higher.len(), same) {
            (0, _) => continue,
            (2, true) => "exact plan (both criteria give the same plan)".to_string(),
            _ => higher
                .iter()
                .map(|(n, _)| format!("exact plan ({n})"))
                .collect::<Vec<_>>()
                .join(" and "),
        };
        let x = &higher[0].1;
        let Some(xj) = x.peak_jerk else { continue };
        let at = |f: &Facts| f.list.iter().map(|r| r.at.to_string()).collect::<Vec<_>>().join(", ");
        let window = xj
            .at
            .map(|a| format!(", in the smoothing window of its reconfiguration at point {a}"))
            .unwrap_or_default();
        let travel = match (x.joint_travel, p.joint_travel) {
            (Some(a), Some(b)) if a < b => format!(" and less joint travel ({a:.1} against {b:.1} rad)"),
            _ => String::new(),
        };
        let counts = if x.count() == p.count() {
            format!("for the same {}", count_text(x.count(), "reconfiguration"))
        } else {
            format!("for {} against {}", x.count(), p.count())
        };
        let limit = e
            .robot()
            .and_then(|r| r.max_jerk().map(|l| l[xj.joint - 1]))
            .map(|l| {
                let both = pj.value > l;
                format!(
                    " {} the robot's assumed jerk limit of joint {} ({l:.0} rad/s³).",
                    if both && xj.value > l {
                        "Both exceed"
                    } else if xj.value > l {
                        "It exceeds"
                    } else {
                        "Both stay within"
                    },
                    xj.joint
                )
            })
            .unwrap_or_default();
        notes.push(format!(
            "Experiment {}: the {which} has a higher peak jerk than the paper's rule, {:.0} against {:.0} rad/s³ \
             (joint {}{window}), {counts}{travel}. It reconfigures at points {} where the rule does at {}, and the \
             planner weighs joint travel, not jerk.{limit}",
            e.number,
            xj.value,
            pj.value,
            xj.joint,
            at(x),
            at(&p),
        ));
    }
    notes
}

/// The reconfigurations that are no label switch but a joint turning back almost a full turn.
fn unwinding_note(exps: &[Experiment<'_>]) -> Option<String> {
    let mut parts = Vec::new();
    let mut count = 0;
    for e in exps {
        let Some(x) = e
            .row(StrategyKind::Exact, Criterion::Reconfiguration)
            .or_else(|| e.row(StrategyKind::Exact, Criterion::Label))
        else {
            continue;
        };
        let mut items = Vec::new();
        for r in x.list.iter().filter(|r| r.is_jump_only()) {
            let Some((joint, step)) = r.largest_step.filter(|(_, d)| d.abs() > PI) else {
                continue;
            };
            let every = ROWS
                .iter()
                .filter_map(|(_, k, c)| e.row(*k, *c))
                .all(|f| f.list.iter().any(|o| o.at == r.at && o.is_jump_only()));
            count += 1;
            items.push(format!(
                "point {} (joint {joint}, {:+.0}° in label {}, {})",
                r.at,
                step.to_degrees(),
                r.from,
                if every { "every plan" } else { "exact plan" }
            ));
        }
        if !items.is_empty() {
            parts.push(format!("Experiment {}: {}", e.number, items.join(", ")));
        }
    }
    (count > 0).then(|| {
        format!(
            "{} of the exact plans' reconfigurations {} no label switch but a joint turning back almost a full \
             turn within one branch: the joint reaches the end of its range, the same angle lies {} away the \
             other way, and no time step is long enough for that. {}.",
            count,
            if count == 1 { "is" } else { "are" },
            "2π",
            parts.join("; ")
        )
    })
}

/// The points no strategy can cover, and where a strategy leaves more uncovered.
fn uncovered_note(exps: &[Experiment<'_>]) -> Option<String> {
    let mut parts = Vec::new();
    let mut more = Vec::new();
    for e in exps {
        let Some((_, s)) = e.label.or(e.reconfiguration) else {
            continue;
        };
        let unc = s.availability.uncovered();
        let n: usize = unc.iter().map(|r| r.len()).sum();
        if n > 0 {
            parts.push(format!(
                "{n} of the {} points of Experiment {} ({})",
                e.availability_points(),
                e.number,
                crate::candidates::runs_text(&unc, "—")
            ));
        }
        for (name, k, c) in ROWS {
            if let Some(f) = e.row(k, c) {
                if f.uncovered > n {
                    more.push(format!("{name} {} in Experiment {}", f.uncovered, e.number));
                }
            }
        }
    }
    if parts.is_empty() {
        return None;
    }
    Some(format!(
        "No strategy can cover {}: no candidate is inside the limits there, so the robot leaves the path whatever \
         it chooses{}.",
        parts.join(", "),
        if more.is_empty() {
            String::new()
        } else {
            format!(
                "; a strategy that keeps one label leaves more uncovered ({})",
                more.join(", ")
            )
        }
    ))
}
