//! The details of the report: every scenario (section 6) and every benchmark suite (section 7).
//!
//! Every scenario writes its data (availability, each plan, each smoothed trajectory, its metrics
//! table) whatever `REPORT.md` shows of it. In `REPORT.md`, scenarios with nothing to plan (no point
//! has a candidate) collapse into one sentence with the reason, scenarios where every strategy makes
//! the same plan into one line each of a compact table, and the others get their metrics table and
//! figures: availability with every plan, the joint trajectories of the paper's rule and the exact
//! planner on the same axes, and the arm before and after each of their reconfigurations.

use std::fmt::Write as _;

use serde::Serialize;

use super::arm::{arm_figure, ArmRow};
use super::facts::{time_of, trajectory_files, trajectory_of, trajectory_status, Facts, Reconfiguration, TIME};
use super::folder::Writer;
use super::run::{Outcome, ScenarioResult, SingleResult, StrategyResult};
use super::svg::{self, JointSeries};
use super::table::{int, num, opt_int, opt_num, text, Cell, Table};
use super::text::json;
use crate::candidates::{runs_text, Run};
use crate::error::Result;
use crate::plan::registry::StrategyKind;
use crate::plan::Plan;
use crate::robot::Robot;

/// How a scenario is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    /// No point has a candidate: nothing to plan.
    Empty,
    /// Every strategy planned, and all made the same choice at every point.
    Identical,
    /// The strategies differ (or one could not plan).
    Differs,
}

/// The shape of a scenario's result.
pub(crate) fn shape(s: &SingleResult) -> Shape {
    if s.availability.points().iter().all(|p| p.is_empty()) {
        return Shape::Empty;
    }
    let plans: Vec<Option<&Plan>> = s.strategies.iter().map(|x| x.plan.as_ref().ok()).collect();
    match plans.first() {
        Some(Some(first)) if plans.iter().all(|p| p.is_some_and(|p| p.points() == first.points())) => Shape::Identical,
        _ => Shape::Differs,
    }
}

/// The JSON of one plan (the `plan` fields of docs/conventions.md section 7).
#[derive(Serialize)]
struct PlanRecord<'a> {
    strategy: &'a str,
    feasible: bool,
    uncovered: &'a [Run],
    label_switches: usize,
    reconfigurations: Option<usize>,
    joint_travel: Option<f64>,
    blocks: &'a [crate::plan::Block],
    switches: &'a [crate::plan::Switch],
    choice: Vec<Option<usize>>,
}

impl<'a> PlanRecord<'a> {
    fn new(p: &'a Plan) -> PlanRecord<'a> {
        PlanRecord {
            strategy: &p.strategy,
            feasible: p.metrics.feasible,
            uncovered: &p.metrics.uncovered,
            label_switches: p.metrics.label_switches,
            reconfigurations: p.metrics.reconfigurations,
            joint_travel: p.metrics.joint_travel,
            blocks: &p.metrics.blocks,
            switches: &p.metrics.switches,
            choice: p.choice(),
        }
    }
}

/// The smoothing cells of a row: time, peak jerk, status.
fn smoothing_cells(r: &ScenarioResult, s: &SingleResult, sr: &StrategyResult) -> (Cell, Cell, Cell) {
    match &sr.smoothing {
        None => (
            Cell::Missing,
            Cell::Missing,
            text(if r.scenario.smoothing.enabled {
                "not applicable"
            } else {
                "off"
            }),
        ),
        Some(Err(e)) => (Cell::Missing, Cell::Missing, text(format!("error: {e}"))),
        Some(Ok(pieces)) if pieces.is_empty() => (
            Cell::Missing,
            Cell::Missing,
            text("no covered stretch of 2 or more points"),
        ),
        Some(Ok(pieces)) => {
            let (peak, status) = trajectory_status(pieces);
            let scope = if pieces.len() == 1 && pieces[0].stretch.len() == s.availability.len() {
                String::new()
            } else {
                let runs: Vec<String> = pieces
                    .iter()
                    .map(|o| format!("{}-{}", o.stretch.first, o.stretch.last))
                    .collect();
                format!(" (covered stretches {})", runs.join(", "))
            };
            (
                time_of(sr).map_or(Cell::Missing, |t| num(t.value, 3)),
                opt_num(peak, 1),
                text(format!("{status}{scope}")),
            )
        }
    }
}

fn witness_text(sr: &StrategyResult) -> String {
    let mut witness = Vec::new();
    if let Some(c) = sr.witness {
        // a count as an integer, a duration (the time criterion) in seconds to the millisecond
        let primary = if c.primary.fract() == 0.0 {
            format!("{}", c.primary)
        } else {
            format!("{:.3} s", c.primary)
        };
        witness.push(format!("DP optimum ({primary}, {:.3})", c.secondary));
    }
    if let Some((dp, dr)) = sr.fk_residual {
        witness.push(format!("FK residual {dp:.1e} m, {dr:.1e} rad"));
    }
    if witness.is_empty() {
        "—".into()
    } else {
        witness.join("; ")
    }
}

/// The metrics table of a scenario (every strategy), and its data files.
fn write_data(w: &mut Writer, r: &ScenarioResult, s: &SingleResult) -> Result<Table> {
    let sc = &r.scenario;
    let stem = format!("data/{}", sc.name);
    w.put(&format!("{stem}/availability.json"), &s.availability.to_json())?;
    let mut t = Table::new(&[
        "strategy",
        "feasible",
        "uncovered points",
        "label switches",
        "reconfigurations",
        "joint travel (rad)",
        TIME.header(),
        "peak jerk (rad/s³)",
        "smoothing",
        "witness",
    ]);
    for sr in &s.strategies {
        let name = sr.strategy.name();
        let p = match &sr.plan {
            Err(e) => {
                t.push(vec![text(name), text(format!("not run: {e}"))]);
                continue;
            }
            Ok(p) => p,
        };
        let m = &p.metrics;
        let (time, jerk, status) = smoothing_cells(r, s, sr);
        t.push(vec![
            text(name),
            text(if m.feasible { "yes" } else { "no" }),
            int(m.uncovered.iter().map(|r| r.len()).sum::<usize>()),
            int(m.label_switches),
            opt_int(m.reconfigurations),
            opt_num(m.joint_travel, 3),
            time,
            jerk,
            status,
            text(witness_text(sr)),
        ]);
        w.put(&format!("{stem}/plans/{name}.json"), &json(&PlanRecord::new(p))?)?;
        if let Some(Ok(pieces)) = &sr.smoothing {
            for o in pieces {
                let file = if pieces.len() == 1 && o.stretch.len() == s.availability.len() {
                    name.to_string()
                } else {
                    format!("{name}-{}-{}", o.stretch.first, o.stretch.last)
                };
                let (csv, summary) = trajectory_files(o)?;
                w.put(&format!("{stem}/trajectories/{file}.csv"), &csv)?;
                w.put(&format!("{stem}/smoothing/{file}.json"), &summary)?;
            }
        }
    }
    w.table(&format!("{stem}/metrics"), &t)?;
    Ok(t)
}

/// `point 501: 1 → 3f (label switch)` or `point 748: jump within label 1 (joint 6 moves -6.17 rad)`.
pub(crate) fn describe(r: &Reconfiguration) -> String {
    let step = r
        .largest_step
        .map(|(j, d)| format!("joint {j} moves {d:+.2} rad"))
        .unwrap_or_default();
    if r.is_jump_only() {
        format!("point {}: jump within label {} ({step})", r.at, r.from)
    } else if step.is_empty() {
        format!("point {}: {} → {} (label switch)", r.at, r.from, r.to)
    } else {
        format!("point {}: {} → {} (label switch; {step})", r.at, r.from, r.to)
    }
}

/// The arm figure of a plan's reconfigurations, when it has some with joint values and a path.
fn arm_svg(robot: &Robot, s: &SingleResult, facts: &Facts, title: &str) -> Result<Option<String>> {
    let Some(path) = &s.path else { return Ok(None) };
    let rows: Vec<ArmRow> = facts
        .list
        .iter()
        .filter_map(|r| {
            Some(ArmRow {
                title: describe(r),
                before: r.before?,
                after: r.after?,
                before_label: format!("before: label {} at point {}", r.from, r.at - 1),
                after_label: format!("after: label {} at point {}", r.to, r.at),
            })
        })
        .collect();
    if rows.is_empty() {
        return Ok(None);
    }
    let points: Vec<[f64; 3]> = path
        .poses()
        .iter()
        .map(|p| [p.position.x, p.position.y, p.position.z])
        .collect();
    arm_figure(robot, &points, &rows, title).map(Some)
}

/// Section 6.
pub(super) fn scenarios_section(w: &mut Writer, md: &mut String, results: &[ScenarioResult]) -> Result<()> {
    let singles: Vec<(&ScenarioResult, &SingleResult)> = results
        .iter()
        .filter_map(|r| match &r.outcome {
            Outcome::Single(s) => Some((r, s.as_ref())),
            Outcome::Suite(_) => None,
        })
        .collect();
    if singles.is_empty() {
        return Ok(());
    }
    let _ = writeln!(md, "## 6. Scenarios\n");
    let _ = writeln!(
        md,
        "Every strategy's plan of every scenario, with the same metrics (`ikpath::plan::evaluate`). *Label \
         switches* count consecutive points with different branch labels (the paper's transitions); \
         *reconfigurations* count label switches or joint steps beyond what the velocity limits allow in one \
         nominal time step (the robot must leave the path); *joint travel* is the sum of |Δq| over the path \
         (rad); *{}* is {}; *peak jerk* is the largest |jerk| over joints after smoothing. The exact row carries \
         its dynamic programme's certified optimum (primary count, joint travel) as a witness; every row with \
         joint values carries the worst FK residual of its joint values against the path poses. The data of \
         every scenario (availability, plans, trajectories, metrics) is in `data/<scenario>/`.\n",
        TIME.header().trim_end_matches(" (s)"),
        TIME.meaning()
    );
    let mut empty: Vec<&ScenarioResult> = Vec::new();
    let mut same: Vec<(&ScenarioResult, &SingleResult, Table)> = Vec::new();
    let mut differ: Vec<(&ScenarioResult, &SingleResult, Table)> = Vec::new();
    for (r, s) in singles {
        let t = write_data(w, r, s)?;
        match shape(s) {
            Shape::Empty => empty.push(r),
            Shape::Identical => same.push((r, s, t)),
            Shape::Differs => differ.push((r, s, t)),
        }
    }
    if !empty.is_empty() {
        let mut by_limits: Vec<(String, Vec<&str>)> = Vec::new();
        for r in &empty {
            let key = r.scenario.limits.name().to_string();
            match by_limits.iter_mut().find(|(k, _)| *k == key) {
                Some((_, v)) => v.push(&r.scenario.name),
                None => by_limits.push((key, vec![&r.scenario.name])),
            }
        }
        let groups: Vec<String> = by_limits
            .iter()
            .map(|(limits, names)| {
                format!(
                    "under the `{limits}` limits, {} ({})",
                    names.len(),
                    names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
                )
            })
            .collect();
        let _ = writeln!(
            md,
            "**Nothing to plan in {} scenarios**: no point of their paths has a candidate inside the limits, so \
             every strategy leaves the whole path uncovered: {}. Section 2 derives why for the paper's Table 1 \
             limits.\n",
            empty.len(),
            groups.join("; ")
        );
    }
    if !same.is_empty() {
        let _ = writeln!(md, "### 6.1 Scenarios where every strategy makes the same plan\n");
        let _ = writeln!(
            md,
            "One line each: the plan every strategy chose, with its metrics (figures linked).\n"
        );
        let mut t = Table::new(&[
            "scenario",
            "description",
            "uncovered points",
            "label switches",
            "reconfigurations",
            "joint travel (rad)",
            TIME.header(),
            "peak jerk (rad/s³)",
            "reconfigurations, where",
            "figures",
        ]);
        for (r, s, _) in &same {
            let sc = &r.scenario;
            let Some(sr) = s.strategies.first() else { continue };
            let Some(f) = Facts::of(s, sr) else { continue };
            let (time, jerk, _) = smoothing_cells(r, s, sr);
            let mut figs = Vec::new();
            let av = format!("figures/{}-availability.svg", sc.name);
            let plans: Vec<Plan> = sr.plan.as_ref().ok().into_iter().cloned().collect();
            w.put(
                &av,
                &svg::availability_plot(
                    &s.availability,
                    &plans,
                    &format!("{}: availability and the plan", sc.name),
                )?,
            )?;
            figs.push(format!("[availability]({av})"));
            if let Some(svg) = arm_svg(
                &sc.robot,
                s,
                &f,
                &format!("{}: the arm at each reconfiguration (every strategy)", sc.name),
            )? {
                let file = format!("figures/{}-arm.svg", sc.name);
                w.put(&file, &svg)?;
                figs.push(format!("[arm]({file})"));
            }
            let list = if f.list.is_empty() {
                "—".to_string()
            } else {
                f.list.iter().map(describe).collect::<Vec<_>>().join("; ")
            };
            t.push(vec![
                text(&sc.name),
                text(&sc.description),
                int(f.uncovered),
                int(f.label_switches),
                opt_int(f.reconfigurations),
                opt_num(f.joint_travel, 3),
                time,
                jerk,
                text(list),
                text(figs.join(", ")),
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        w.table("data/identical-scenarios", &t)?;
    }
    if !differ.is_empty() {
        let _ = writeln!(md, "### 6.2 Scenarios where the strategies differ\n");
    }
    for (r, s, t) in differ {
        scenario_detail(w, md, r, s, &t)?;
    }
    Ok(())
}

/// One executed plan of a joint-trajectory figure.
pub(crate) struct Drawn<'a> {
    /// The plan and its executed stretches.
    pub result: &'a StrategyResult,
    /// Its facts (the reconfiguration labels of the marks).
    pub facts: &'a Facts,
    /// Legend name.
    pub name: String,
    /// Index into the figure palette.
    pub colour: usize,
}

/// The joint trajectories of executed plans on the same axes ([`svg::joint_comparison`]), with the
/// legend names of the plans drawn; `None` when none of them was executed.
///
/// # Errors
/// [`crate::Error::InvalidSetting`] if the figure cannot be drawn.
pub(crate) fn joints_figure(plans: &[Drawn<'_>], title: &str) -> Result<Option<(String, Vec<String>)>> {
    let smoothed: Vec<_> = plans.iter().map(|d| trajectory_of(d.result)).collect();
    let series: Vec<JointSeries> = plans
        .iter()
        .zip(&smoothed)
        .filter_map(|(d, sm)| {
            let sm = sm.as_ref()?;
            Some(JointSeries {
                name: d.name.clone(),
                segments: &sm.segments,
                marks: sm
                    .marks
                    .iter()
                    .map(|(t, at)| {
                        let label = d
                            .facts
                            .list
                            .iter()
                            .find(|r| r.at == *at)
                            .map_or(format!("@{at}"), Reconfiguration::short);
                        (*t, label)
                    })
                    .collect(),
                colour: d.colour,
            })
        })
        .collect();
    if series.is_empty() {
        return Ok(None);
    }
    let names = series.iter().map(|x| x.name.clone()).collect();
    Ok(Some((svg::joint_comparison(&series, title)?, names)))
}

fn scenario_detail(w: &mut Writer, md: &mut String, r: &ScenarioResult, s: &SingleResult, t: &Table) -> Result<()> {
    let sc = &r.scenario;
    let _ = writeln!(md, "#### {}\n", sc.name);
    let _ = writeln!(
        md,
        "{}. Robot `{}`, limits `{}`, {} candidates, criterion `{}`{}.\n",
        sc.description,
        sc.robot.name(),
        sc.limits,
        sc.candidates.size(),
        sc.criterion.name(),
        s.time_step
            .map_or(String::new(), |dt| format!(", nominal time step {dt:.4} s"))
    );
    let mut av = String::new();
    for (b, rs) in &s.availability.runs() {
        let _ = write!(av, "`{}`: {}; ", b, runs_text(rs, "—"));
    }
    let _ = writeln!(
        md,
        "Availability: {}uncovered: {}.\n",
        av,
        runs_text(&s.availability.uncovered(), "—")
    );
    let _ = writeln!(md, "{}", t.markdown());
    if let Some((page, shown)) = super::viewer::write_report_page(w, r, s)? {
        let _ = writeln!(
            md,
            "3D viewer: [`{page}`]({page}), one self-contained page that opens offline in any browser: the arm \
             playing the executed plans of {} along the path (a switch between them, the other one as an overlay; \
             a plan executed stretch by stretch around uncovered points is not shown{}).\n",
            shown.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", "),
            if shown.iter().any(|n| n == super::viewer::TIME_PLAN) {
                "; `exact (time)` is the exact planner under the time criterion, where its plan differs from                  the `exact` row's"
            } else {
                ""
            }
        );
    }
    let plans: Vec<Plan> = s
        .strategies
        .iter()
        .filter_map(|x| x.plan.as_ref().ok().cloned())
        .collect();
    w.figure(
        md,
        &format!("figures/{}-availability.svg", sc.name),
        &svg::availability_plot(&s.availability, &plans, &format!("{}: availability and plans", sc.name))?,
        &format!("{}: availability and plans", sc.name),
        &format!(
            "{}: where each label is available along the path (grey bands) and the label each strategy chose \
             at each point (one line per strategy).",
            sc.name
        ),
    )?;
    // the paper's rule and the exact planner: joints on the same axes, the arm at each reconfiguration
    let pair: Vec<(&StrategyResult, Facts)> = s
        .strategies
        .iter()
        .filter(|x| matches!(x.strategy, StrategyKind::Paper | StrategyKind::Exact))
        .filter_map(|x| Facts::of(s, x).map(|f| (x, f)))
        .collect();
    let drawn: Vec<Drawn> = pair
        .iter()
        .map(|(x, f)| Drawn {
            result: x,
            facts: f,
            name: x.strategy.name().to_string(),
            colour: if x.strategy == StrategyKind::Paper { 0 } else { 1 },
        })
        .collect();
    if let Some((svg, names)) = joints_figure(&drawn, &format!("{}: smoothed joint trajectories", sc.name))? {
        w.figure(
            md,
            &format!("figures/{}-joints.svg", sc.name),
            &svg,
            &format!("{}: joint trajectories of the {} plans", sc.name, names.join(" and ")),
            &format!(
                "{}: the smoothed joint trajectories of the {} plan{} on the same axes (degrees against seconds); \
                 dashed lines mark each reconfiguration, labelled `from→to @point` in the top panel. Covered \
                 stretches are drawn one after the other; time runs on across uncovered points.",
                sc.name,
                names.join(" and "),
                if names.len() > 1 { "s" } else { "" }
            ),
        )?;
    }
    // the arm at each reconfiguration: embedded for the paper's rule and the exact planner, linked for
    // the other plans (once per distinct plan)
    let mut drawn: Vec<(&Plan, StrategyKind)> = Vec::new();
    for (x, f) in &pair {
        let name = match x.strategy {
            StrategyKind::Paper => "paper rule's",
            other => other.name(),
        };
        if let Some(svg) = arm_svg(
            &sc.robot,
            s,
            f,
            &format!("{}: the {name} plan, before and after each reconfiguration", sc.name),
        )? {
            w.figure(
                md,
                &format!("figures/{}-arm-{}.svg", sc.name, x.strategy.name()),
                &svg,
                &format!("{}: the arm at each reconfiguration of the {name} plan", sc.name),
                &format!(
                    "{}: the arm before (blue) and after (red) each reconfiguration of the {name} plan, in top, front \
                     and side view of the base frame (metres, one scale in the three views; dots: the joints, ring: the tool \
                     point); grey: the tool path. (The paper's Fig. 11 draws its configurations this way.)",
                    sc.name
                ),
            )?;
            if let Ok(p) = &x.plan {
                drawn.push((p, x.strategy));
            }
        }
    }
    let mut links = Vec::new();
    for x in s
        .strategies
        .iter()
        .filter(|x| !matches!(x.strategy, StrategyKind::Paper | StrategyKind::Exact))
    {
        let Ok(p) = &x.plan else { continue };
        if let Some((_, same)) = drawn.iter().find(|(q, _)| q.choice() == p.choice()) {
            links.push(format!("{} (the same plan as {})", x.strategy.name(), same.name()));
            continue;
        }
        let Some(f) = Facts::of(s, x) else { continue };
        let title = format!(
            "{}: the {} plan, before and after each reconfiguration",
            sc.name,
            x.strategy.name()
        );
        if let Some(svg) = arm_svg(&sc.robot, s, &f, &title)? {
            let rel = format!("figures/{}-arm-{}.svg", sc.name, x.strategy.name());
            w.put(&rel, &svg)?;
            links.push(format!("[{}]({rel})", x.strategy.name()));
            drawn.push((p, x.strategy));
        }
    }
    if !links.is_empty() {
        let _ = writeln!(
            md,
            "The arm at each reconfiguration of the other plans, drawn the same way: {}.\n",
            links.join(", ")
        );
    }
    Ok(())
}
