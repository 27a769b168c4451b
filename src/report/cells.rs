//! The report's cells (section 6.3): every single scenario with a `scene`, its plans made without
//! the scene (on every candidate, collision-blind, as the paper's rule is published) and in it (the
//! clear candidates, the exact planner's certified motions), side by side: their metrics, whether
//! each executed trajectory keeps the scene's clearances (on every sample and between samples), the
//! minimum clearance along each trajectory as a figure, and the arm at each plan's closest approach.

use std::fmt::Write as _;

use plotters::prelude::*;

use super::arm::{arm_figure, ArmRow};
use super::folder::Writer;
use super::run::{CellResult, Outcome, ScenarioResult, SingleResult, StrategyResult};
use super::svg::{draw_err, PALETTE};
use super::table::{fixed, int, opt_int, text, Cell, Table};
use crate::collision::Checker;
use crate::error::Result;
use crate::robot::Joints;
use crate::trajectory::{clearance::ClearanceCheck, Stretch};

/// Samples per second of the clearance figure.
const FIGURE_RATE: f64 = 20.0;

/// What one plan's execution met in the cell.
struct Met {
    /// Every stretch executed, verified on its own checks (rates, deviation, limits).
    verified: Option<bool>,
    /// Every stretch clear of the scene.
    clear: Option<bool>,
    /// The least-margin pair over the samples: distance, names, time (seconds along the plan's
    /// stretches, one after the other) and the joint vector there.
    min: Option<(f64, [String; 2], f64, Joints)>,
    /// Executed duration, seconds.
    duration: Option<f64>,
    /// The motions off the path executed as detours.
    detours: Option<usize>,
}

/// The stretches of a result, if it was executed.
fn stretches(sr: &StrategyResult) -> Option<&[Stretch]> {
    sr.smoothing
        .as_ref()?
        .as_ref()
        .ok()
        .map(Vec::as_slice)
        .filter(|p| !p.is_empty())
}

/// What a plan met: from its own scene checks (in the cell) or the checks made afterwards (blind).
fn met(sr: &StrategyResult, checks: Option<&[ClearanceCheck]>) -> Met {
    let Some(parts) = stretches(sr) else {
        return Met {
            verified: None,
            clear: None,
            min: None,
            duration: None,
            detours: None,
        };
    };
    let mut min: Option<(f64, [String; 2], f64, Joints)> = None;
    let mut clear = true;
    let mut offset = 0.0;
    for (k, p) in parts.iter().enumerate() {
        let v = &p.trajectory.summary().verified;
        let (ok, here) = match checks {
            Some(c) => (c.get(k).is_some_and(|c| c.ok), c.get(k).and_then(|c| c.min.clone())),
            None => (
                v.collision_ok == Some(true),
                v.min_clearance
                    .zip(v.min_clearance_pair.clone())
                    .zip(v.min_clearance_time)
                    .map(|((d, p), t)| (d, p, t)),
            ),
        };
        clear &= ok;
        if let Some((d, pair, t)) = here {
            if min.as_ref().map_or(true, |m| d < m.0) {
                min = Some((d, pair, offset + t, p.trajectory.sample(t).0));
            }
        }
        offset += p.trajectory.duration();
    }
    Met {
        verified: Some(parts.iter().all(|p| {
            let v = &p.trajectory.summary().verified;
            v.failures
                .iter()
                .all(|f| f.check == crate::trajectory::Check::Collision)
        })),
        clear: Some(clear),
        detours: Some(
            parts
                .iter()
                .map(|p| {
                    crate::trajectory::detours_of(p.trajectory.summary())
                        .iter()
                        .filter(|(_, d)| d.found)
                        .count()
                })
                .sum(),
        ),
        min,
        duration: Some(offset),
    }
}

fn yes_no(v: Option<bool>) -> Cell {
    text(match v {
        Some(true) => "yes",
        Some(false) => "**no**",
        None => "—",
    })
}

/// Section 6.3 (nothing when no scenario has a scene).
pub(super) fn section(w: &mut Writer, md: &mut String, results: &[ScenarioResult]) -> Result<()> {
    let cells: Vec<(&ScenarioResult, &SingleResult, &CellResult)> = results
        .iter()
        .filter_map(|r| match &r.outcome {
            Outcome::Single(s) => s.cell.as_ref().map(|c| (r, s.as_ref(), c)),
            Outcome::Suite(_) => None,
        })
        .collect();
    if cells.is_empty() {
        return Ok(());
    }
    let _ = writeln!(md, "### 6.3 Cells: plans made without the scene and in it\n");
    let _ = writeln!(
        md,
        "A scenario with a `scene` plans in a cell (docs/conventions.md section 12): candidates closer than a \
         clearance to an object or a checked link are removed (the vertex filter), the exact planner keeps only \
         motions between consecutive points that the continuous certificate proves clear (lazy edge checks: \
         optimal among clear plans), and every trajectory is checked against the scene on every sample and \
         between samples. Each strategy is also planned *without the scene*, on every candidate, as the paper's \
         rule is published, and that plan's trajectory is checked in the same cell. *Min clearance* is the \
         distance of the pair closest to its required clearance over the trajectory's samples.\n"
    );
    for (r, s, c) in cells {
        let sc = &r.scenario;
        let (Some(g), Some(scene), Some(checker)) = (sc.cell.geometry(), sc.cell.scene(), sc.cell.checker()) else {
            continue;
        };
        let _ = writeln!(md, "#### {}\n", sc.name);
        let _ =
            writeln!(
            md,
            "{}. Scene `{}`: {} objects, clearance {} m, self-clearance {} m{}; robot shapes: {}{}. The scene removes \
             {} of {} candidates.\n",
            sc.description,
            display_path(&scene.source),
            scene.objects.len(),
            scene.clearance,
            scene.self_clearance,
            scene.tool.as_ref().map_or(String::new(), |t| format!(", tool `{}`", t.name)),
            display_path(g.source()),
            if g.is_approximate() { " (**approximate**)" } else { "" },
            c.colliding_candidates,
            c.colliding_candidates + s.availability.points().iter().map(Vec::len).sum::<usize>()
        );
        if !sc.ends.is_empty() {
            let q = |q: Option<crate::robot::Joints>| {
                q.map_or("the path".to_string(), |q| {
                    format!("[{}]", q.map(|v| format!("{:.3}", v)).join(", "))
                })
            };
            let _ = writeln!(
                md,
                "Every trajectory starts at {} (radians){}, tracks the path{} and ends at {} (docs/conventions.md \
                 section 12: the motions off the path are direct, or detours where the direct motion is not clear).\n",
                q(sc.ends.start),
                sc.ends.approach.map_or(String::new(), |d| format!(
                    ", approaches the first point along the tool axis from {d} m back"
                )),
                sc.ends
                    .retreat
                    .map_or(String::new(), |d| format!(", retreats {d} m along the tool axis")),
                q(sc.ends.home),
            );
        }
        let mut t = Table::new(&[
            "plan",
            "feasible",
            "label switches",
            "reconfigurations",
            "detours",
            "executed (s)",
            "verified (own checks)",
            "clear of the scene",
            "min clearance (m)",
            "closest pair",
            "at (s)",
        ]);
        let mut rows: Vec<(String, Met, &StrategyResult)> = Vec::new();
        for (k, b) in c.blind.iter().enumerate() {
            rows.push((
                format!("{}, without the scene", b.strategy.name()),
                met(b, Some(&c.blind_checks[k])),
                b,
            ));
        }
        for sr in &s.strategies {
            rows.push((format!("{}, in the scene", sr.strategy.name()), met(sr, None), sr));
        }
        for (name, m, sr) in &rows {
            let p = sr.plan.as_ref().ok();
            t.push(vec![
                text(name),
                text(p.map_or("—", |p| if p.metrics.feasible { "yes" } else { "no" })),
                p.map_or(text("—"), |p| int(p.metrics.label_switches)),
                opt_int(p.and_then(|p| p.metrics.reconfigurations)),
                opt_int(m.detours),
                text(m.duration.map_or("—".into(), |d| fixed(d, 3))),
                yes_no(m.verified),
                yes_no(m.clear),
                text(m.min.as_ref().map_or("—".into(), |x| fixed(x.0, 4))),
                text(
                    m.min
                        .as_ref()
                        .map_or("—".into(), |x| format!("{} – {}", x.1[0], x.1[1])),
                ),
                text(m.min.as_ref().map_or("—".into(), |x| fixed(x.2, 3))),
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        w.table(&format!("data/{}/cell", sc.name), &t)?;
        let drawn: Vec<(&str, &[Stretch])> = rows
            .iter()
            .filter_map(|(name, _, sr)| stretches(sr).map(|p| (name.as_str(), p)))
            .collect();
        if !drawn.is_empty() {
            let svg = clearance_figure(
                checker,
                &drawn,
                scene.clearance,
                &format!("{}: clearance along each trajectory", sc.name),
            )?;
            w.figure(
                md,
                &format!("figures/{}-clearance.svg", sc.name),
                &svg,
                &format!("{}: clearance along each trajectory", sc.name),
                &format!(
                    "{}: at {FIGURE_RATE} samples per second, the distance of the pair closest to its clearance (m) \
                     against time, for every plan made without the scene and in it; the dashed line is the scene's \
                     clearance. Below it (0: touching or overlapping) the trajectory collides. Bands along the time \
                     axis mark a plan's detours (motions off the path whose direct motion is not clear, timed along a \
                     clear polyline; none where there is no band).",
                    sc.name
                ),
            )?;
        }
        // the arm at each strategy's closest approach, without the scene and in it
        let arm_rows: Vec<ArmRow> = c
            .blind
            .iter()
            .zip(&s.strategies)
            .filter_map(|(b, sr)| {
                let mb = rows.iter().find(|r| std::ptr::eq(r.2, b))?.1.min.clone()?;
                let ms = rows.iter().find(|r| std::ptr::eq(r.2, sr))?.1.min.clone()?;
                Some(ArmRow {
                    title: format!("{}: closest approach without the scene and in it", sr.strategy.name()),
                    before: mb.3,
                    after: ms.3,
                    before_label: format!(
                        "without: {} – {} {} m at {} s",
                        mb.1[0],
                        mb.1[1],
                        fixed(mb.0, 4),
                        fixed(mb.2, 2)
                    ),
                    after_label: format!(
                        "in the scene: {} – {} {} m at {} s",
                        ms.1[0],
                        ms.1[1],
                        fixed(ms.0, 4),
                        fixed(ms.2, 2)
                    ),
                })
            })
            .collect();
        if let (false, Some(path)) = (arm_rows.is_empty(), &s.path) {
            let points: Vec<[f64; 3]> = path
                .poses()
                .iter()
                .map(|p| [p.position.x, p.position.y, p.position.z])
                .collect();
            let svg = arm_figure(
                &sc.robot,
                &points,
                &arm_rows,
                &format!("{}: the arm at the closest approach", sc.name),
            )?;
            w.figure(
                md,
                &format!("figures/{}-closest.svg", sc.name),
                &svg,
                &format!("{}: the arm at the closest approach", sc.name),
                &format!(
                    "{}: the arm (its kinematic skeleton) where each plan comes closest to the scene, without the scene \
                     and in it.",
                    sc.name
                ),
            )?;
        }
    }
    Ok(())
}

/// A path as the report shows it: `..` resolved lexically, a compiled-in file by its repository
/// path (the same bytes whichever folder the scenario was read from).
fn display_path(p: &str) -> String {
    let mut parts: Vec<&str> = Vec::new();
    for c in p.split(['/', '\\']) {
        match c {
            ".." if parts.last().is_some_and(|l| *l != "..") => {
                parts.pop();
            }
            "." => {}
            c => parts.push(c),
        }
    }
    let joined = parts.join("/");
    match joined.strip_prefix(crate::builtin::ROOT) {
        Some(r) => r.trim_start_matches('/').to_string(),
        None => joined,
    }
}

/// The clearance of each trajectory against time (stretches one after the other), one line each,
/// with the clearance as a dashed line and each plan's detours as bands along the time axis.
fn clearance_figure(checker: &Checker, plans: &[(&str, &[Stretch])], clearance: f64, title: &str) -> Result<String> {
    let lines: Vec<Vec<(f64, f64)>> = plans
        .iter()
        .map(|(_, parts)| {
            let mut out = Vec::new();
            let mut offset = 0.0;
            for p in parts.iter() {
                let d = p.trajectory.duration();
                let n = (d * FIGURE_RATE).ceil() as usize;
                for k in 0..=n {
                    let t = (k as f64 / FIGURE_RATE).min(d);
                    if let Some(c) = checker.clearance(&p.trajectory.sample(t).0).closest {
                        out.push((offset + t, c.distance));
                    }
                }
                offset += d;
            }
            out
        })
        .collect();
    // the time intervals of each plan's detours (stretches one after the other)
    let detours: Vec<Vec<(f64, f64)>> = plans
        .iter()
        .map(|(_, parts)| {
            let mut out = Vec::new();
            let mut offset = 0.0;
            for p in parts.iter() {
                let s = p.trajectory.summary();
                let reconf = s
                    .reconfigurations
                    .iter()
                    .filter(|r| r.method == crate::trajectory::Method::Detour)
                    .map(|r| (r.start, r.end));
                let transits = s
                    .transits
                    .iter()
                    .filter(|t| t.method == "detour")
                    .map(|t| (t.start, t.end));
                let ends = s.ends.iter().filter(|m| m.method == "detour").map(|m| (m.start, m.end));
                out.extend(
                    reconf
                        .chain(transits)
                        .chain(ends)
                        .map(|(a, b)| (offset + a, offset + b)),
                );
                offset += p.trajectory.duration();
            }
            out
        })
        .collect();
    let t_max = lines.iter().flatten().map(|x| x.0).fold(0.0f64, f64::max).max(1e-6);
    let d_max = lines.iter().flatten().map(|x| x.1).fold(clearance, f64::max).max(1e-3) * 1.08;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (960, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_max, 0.0..d_max)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc("clearance (m)")
            .y_label_formatter(&|v| format!("{v:.3}"))
            .x_label_formatter(&|v| format!("{v:.0}"))
            .draw()
            .map_err(draw_err)?;
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, clearance), (t_max, clearance)],
                6,
                4,
                BLACK.stroke_width(1),
            ))
            .map_err(draw_err)?
            .label(format!("clearance {clearance} m"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(1)));
        for (k, ((name, _), spans)) in plans.iter().zip(&detours).enumerate() {
            if spans.is_empty() {
                continue;
            }
            // a band along the time axis where the plan runs a detour
            let colour = PALETTE[k % PALETTE.len()];
            let (lo, hi) = (d_max * 0.01 * (1 + 3 * k) as f64, d_max * 0.01 * (3 + 3 * k) as f64);
            chart
                .draw_series(
                    spans
                        .iter()
                        .map(|&(a, b)| Rectangle::new([(a, lo), (b, hi)], colour.mix(0.5).filled())),
                )
                .map_err(draw_err)?
                .label(format!("{name}: detour"))
                .legend(move |(x, y)| Rectangle::new([(x, y - 4), (x + 20, y + 4)], colour.mix(0.5).filled()));
        }
        for (k, ((name, _), line)) in plans.iter().zip(&lines).enumerate() {
            let colour = PALETTE[k % PALETTE.len()];
            chart
                .draw_series(LineSeries::new(line.iter().copied(), colour.stroke_width(2)))
                .map_err(draw_err)?
                .label(name.to_string())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}
