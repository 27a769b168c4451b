//! `ikpath smooth`: plan a path with a strategy (the options and defaults of `ikpath plan`), or read
//! the plan that `ikpath plan --json` printed (`--plan FILE`), then turn it into the trajectory a
//! controller can run (the execute layer, [`crate::execute::execute`]): sampled at `--rate` Hz as
//! CSV with `--out`, the summary as JSON with `--json`.
//!
//! Exit codes: 0 when the trajectory verifies on every sample; 3 when a trajectory was made (and
//! written with `--out`) but fails a check, each failed check named on stderr; 2 on bad input (a
//! one-line message naming the flag, file or field).
//!
//! A plan file carries labels per block, not joint values; they are rebuilt on the same path,
//! limits and candidate set: at each point the candidate of the block's label (with 8 candidates a
//! label may have 2pi copies: the one with the least weighted travel from the previous point's).

use std::path::{Path as FsPath, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::Args;
use serde::Serialize;

use crate::candidates::Availability;
use crate::execute::{execute, ExecuteProblem, ExecuteSettings, ExecutedPlan, Execution, SelectionReport, Source};
use crate::kinematics::Branch;
use crate::plan::PlanOptions;
use crate::plan::Timing;
use crate::plan::{Block, Criterion, Plan, PlanSettings};
use crate::plan::{StrategyKind, StrategyOptions};
use crate::robot::LimitSet;
use crate::trajectory::{self, Settings, Summary};

use super::output::{outln, print_json};
use super::plan::PathArgs;
use super::units::{AngleUnit, UnitArgs};
use super::values;

/// Exit code of a trajectory that was written but fails a check.
const EXIT_UNVERIFIED: u8 = 3;

/// The forms `smooth --out` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum OutFormat {
    /// The samples as CSV: time,q1..q6,qd1..qd6,qdd1..qdd6,segment (seconds, radians, rad/s,
    /// rad/s^2; segment track1, reconf1, track2, ...).
    Csv,
    /// A ROS trajectory_msgs/JointTrajectory: JSON, or YAML when the file name ends in .yaml or
    /// .yml (joint names from the robot, one point per sample).
    Ros,
}

/// Arguments of `ikpath smooth`.
#[derive(Debug, Args)]
pub struct SmoothArgs {
    #[command(flatten)]
    path: PathArgs,
    /// The selection strategy that makes the plan.
    #[arg(long, value_enum, value_parser = values::strategy(), default_value_t = PlanOptions::default().strategy)]
    strategy: StrategyKind,
    /// A plan as printed by ikpath plan --json (its points, strategy and blocks), on the path,
    /// limits and candidates given here, instead of planning with --strategy.
    #[arg(long, conflicts_with_all = ["strategy", "criterion", "fixed"])]
    plan: Option<PathBuf>,
    /// The primary criterion of the plan (as in ikpath plan).
    #[arg(long, value_enum, value_parser = values::criterion(), default_value_t = PlanOptions::default().criterion)]
    criterion: Criterion,
    /// Label of the fixed strategy: 1-4 or 1f-4f.
    #[arg(long, default_value_t = PlanOptions::default().strategy_options.fixed, value_parser = parse_label)]
    fixed: Branch,
    #[command(flatten)]
    ends: super::ends::EndsArgs,
    /// Cap on the tool speed while tracking the path, m/s (a process speed is an upper bound; the
    /// trajectory is slower where the joints need it).
    #[arg(long, default_value_t = Settings::default().speed, allow_negative_numbers = true)]
    speed: f64,
    /// Output sample rate, Hz.
    #[arg(long, default_value_t = Settings::default().rate, allow_negative_numbers = true)]
    rate: f64,
    /// Stop at every reconfiguration (no blends through them).
    #[arg(long)]
    no_blend: bool,
    /// Write the trajectory to this file, in the form --format names.
    #[arg(long)]
    out: Option<PathBuf>,
    /// The form of --out.
    #[arg(long, value_enum, default_value_t = OutFormat::Csv, requires = "out")]
    format: OutFormat,
    #[command(flatten)]
    view: super::view::ViewArgs,
    #[command(flatten)]
    units: UnitArgs,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

fn parse_label(s: &str) -> std::result::Result<Branch, String> {
    s.parse::<Branch>().map_err(|e| e.to_string())
}

/// The JSON document: the trajectory's summary (its fields first; `limits` in the angle unit of
/// `angle_unit`, every field whose name ends in a unit in that unit), then what was smoothed.
#[derive(Serialize)]
struct SmoothOut<'a> {
    #[serde(flatten)]
    summary: &'a Summary,
    angle_unit: AngleUnit,
    path: String,
    robot: String,
    limit_set: LimitSet,
    strategy: String,
    points: usize,
    label_switches: usize,
    /// Motions off the path executed as detours (reconfigurations, transits, the ends).
    detours: usize,
    /// The executed selection of `--criterion time` with the exact planner.
    #[serde(skip_serializing_if = "Option::is_none")]
    time_selection: Option<SelectionReport>,
}

/// A plan file: the document `ikpath plan --json` prints. `strategy`, `points` and `blocks` are
/// used; the other fields are recomputed on the path here, not trusted; any other field is an error.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PlanFile {
    strategy: StrategyKind,
    points: usize,
    blocks: Vec<Block>,
    #[serde(default, rename = "criterion")]
    _criterion: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "feasible")]
    _feasible: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "uncovered")]
    _uncovered: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "label_switches")]
    _label_switches: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "jumps")]
    _jumps: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "reconfigurations")]
    _reconfigurations: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "joint_travel")]
    _joint_travel: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "switches")]
    _switches: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "angle_unit")]
    _angle_unit: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "certified_cost")]
    _certified_cost: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "out")]
    _out: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "model_duration")]
    _model_duration: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "executed_duration")]
    _executed_duration: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "time_selection")]
    _time_selection: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "cell")]
    _cell: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "motions")]
    _motions: Option<serde::de::IgnoredAny>,
    #[serde(default, rename = "blocked")]
    _blocked: Option<serde::de::IgnoredAny>,
}

/// Reads a plan file and rebuilds its choice on `av` (see the module docs).
fn read_plan(file: &FsPath, av: &Availability, settings: &PlanSettings) -> Result<Plan> {
    let f = file.display();
    let text = crate::fsio::read_text(file)?;
    let pf: PlanFile = serde_json::from_str(crate::fsio::strip_bom(&text)).map_err(|e| {
        anyhow::anyhow!(
            "{f}: line {} column {}: not a plan (ikpath plan --json): {e}",
            e.line(),
            e.column()
        )
    })?;
    if pf.points != av.len() {
        bail!(
            "{f}: field points = {}, but the path has {} points",
            pf.points,
            av.len()
        );
    }
    let mut label = vec![None; av.len()];
    for b in &pf.blocks {
        if b.first < 1 || b.first > b.last || b.last > av.len() {
            bail!(
                "{f}: block {}-{} of label {} is outside 1..={}",
                b.first,
                b.last,
                b.label,
                av.len()
            );
        }
        for l in &mut label[b.first - 1..b.last] {
            if l.is_some() {
                bail!("{f}: blocks overlap at {}-{}", b.first, b.last);
            }
            *l = Some(b.label);
        }
    }
    let mut choice: Vec<Option<usize>> = Vec::with_capacity(av.len());
    let mut prev: Option<[f64; 6]> = None;
    for (i, cands) in av.points().iter().enumerate() {
        let Some(l) = label[i] else {
            choice.push(None);
            prev = None;
            continue;
        };
        let cost = |q: &Option<[f64; 6]>| match (prev, q) {
            (Some(p), Some(q)) => settings.travel(&p, q),
            _ => 0.0,
        };
        let best = cands
            .iter()
            .enumerate()
            .filter(|(_, c)| c.branch == l && c.q.is_some())
            .min_by(|(_, x), (_, y)| cost(&x.q).total_cmp(&cost(&y.q)));
        match best {
            Some((k, c)) => {
                choice.push(Some(k));
                prev = c.q;
            }
            None => bail!(
                "{f}: point {}: label {l} is not available there under these limits and candidates",
                i + 1
            ),
        }
    }
    Ok(Plan::from_choice(pf.strategy.name(), av, settings, choice)?)
}

/// A flag that must be a positive finite number.
fn positive(flag: &str, value: f64, unit: &str) -> Result<()> {
    if !(value.is_finite() && value > 0.0) {
        bail!("--{flag} must be a positive number of {unit}, got {value}");
    }
    Ok(())
}

/// Refuses an `--out` name that contradicts `--format` (a ROS document named `.csv`).
fn check_out_name(out: &FsPath, format: OutFormat) -> Result<()> {
    let csv = out.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if format == OutFormat::Ros && csv {
        bail!(
            "--out {}: --format ros writes JSON or YAML; name the file .json, .yaml or .yml",
            out.display()
        );
    }
    Ok(())
}

/// Writes the trajectory to `file` in `format` (atomically: a reader never sees half a file).
fn write_trajectory(
    file: &FsPath,
    format: OutFormat,
    robot: &crate::robot::Robot,
    traj: &trajectory::Trajectory,
) -> Result<()> {
    match format {
        OutFormat::Csv => {
            let samples = traj.samples()?;
            crate::fsio::write_atomic(file, |w| {
                trajectory::sample::write_csv(&samples, w).map_err(|e| match e {
                    crate::Error::Io { cause, .. } => cause,
                    e => std::io::Error::other(e),
                })
            })?;
        }
        OutFormat::Ros => crate::ros::JointTrajectory::from_trajectory(robot, traj)?.write(file)?,
    }
    Ok(())
}

/// `ikpath smooth`.
pub fn smooth(a: SmoothArgs) -> Result<ExitCode> {
    positive("speed", a.speed, "m/s")?;
    positive("rate", a.rate, "Hz")?;
    if let Some(out) = &a.out {
        check_out_name(out, a.format)?;
    }
    if let Some(out) = &a.out {
        let mut inputs = a.path.input_files();
        inputs.extend(a.plan.as_deref());
        crate::fsio::check_not_input("--out", out, &inputs)?;
    }
    {
        let mut inputs = a.path.input_files();
        inputs.extend(a.plan.as_deref());
        a.view.check(&inputs, &[("--out", a.out.as_deref())])?;
    }
    let cell = a.path.load_cell()?;
    let robot = cell.robot().clone();
    let path = a.path.load_path()?;
    let ends = a.ends.ends(&cell, a.units)?;
    let settings = Settings {
        speed: a.speed,
        rate: a.rate,
        blend: trajectory::BlendSettings {
            enabled: Settings::default().blend.enabled && !a.no_blend,
            ..Default::default()
        },
        detour: a.ends.detour()?,
        ends,
        ..Settings::default()
    };
    settings.validate()?;
    // The plan's settings exactly as `ikpath plan` makes them: the continuity bound and the time
    // model are measured at the reference speed whatever --speed is, so both make the same plan.
    let plan_settings = PlanSettings::for_path(&robot, a.path.limits, a.criterion, &path, &Timing::default())?;
    let (av, _) = super::plan::cell_availability(&cell, &path, a.path.limits, a.path.candidates)?;
    // the nearest strategy starts its search where the robot stands
    let home: [f64; 6] = ends.start.or(ends.home).unwrap_or([0.0; 6]);
    let source = match &a.plan {
        Some(file) => Source::plan(read_plan(file, &av, &plan_settings)?),
        None => Source::strategy(a.strategy),
    };
    // The plan, executed when it covers every point; under `--criterion time` with the exact
    // planner, the executed selection, executed with these trajectory settings.
    let problem = ExecuteProblem::new(&robot, a.path.limits, Some(&path), &av, &plan_settings, vec![source])
        .with_checker(cell.shared_checker().map(trajectory::SharedChecker));
    let execute_settings = ExecuteSettings {
        execution: Execution::Joined,
        trajectory: settings.clone(),
        executed_selection: true,
        strategy_options: StrategyOptions { fixed: a.fixed, home },
    };
    let Some(ExecutedPlan {
        plan,
        selection,
        stretches,
        joined,
        ..
    }) = execute(&problem, &execute_settings)?.plans.pop()
    else {
        bail!("path {}: nothing was planned", path.name());
    };
    let p = match plan {
        Ok(p) => p,
        Err(e) => bail!("strategy {}: {e}", a.strategy),
    };
    // The covered stretches, joined by transits across the uncovered points.
    let traj = match (stretches, joined) {
        (Some(Err(e)), _) | (_, Some(Err(e))) => return Err(e.into()),
        (_, Some(Ok(t))) => t,
        _ => bail!(
            "path {}: the {} plan covers no two consecutive points, uncovered points {} (limits {}, candidates {}{}); nothing to smooth",
            path.name(),
            p.strategy,
            crate::candidates::runs_text(&p.metrics.uncovered, "-"),
            a.path.limits,
            av.set().size(),
            if cell.checker().is_some() { ", scene" } else { "" }
        ),
    };
    if let Some(file) = &a.out {
        write_trajectory(file, a.format, &robot, &traj)?;
    }
    if let Some(file) = &a.view.view {
        // the cell's geometry model (its package paths resolved) when a scene was given, else the
        // URDF's own
        let own = match cell.geometry() {
            Some(_) => None,
            None => super::view::geometry_of(&a.path.robot, &robot)?,
        };
        let mut input = crate::viewer::ViewerInput::new(
            &format!("path {}, {} points, {} plan", path.name(), path.len(), p.strategy),
            &robot,
        );
        input.geometry = cell.geometry().or(own.as_ref());
        input.scene = cell.scene();
        input.checker = cell.checker();
        input.path = Some(&path);
        input.strategies.push((p.strategy.clone(), &traj));
        crate::viewer::write_html(file, &crate::viewer::ViewerData::build(&input)?)?;
    }
    let s = traj.summary();
    let mut shown = s.clone();
    let u = a.units;
    let deg = |v: [f64; 6]| v.map(|x| u.output(x));
    shown.limits.velocity = deg(s.limits.velocity);
    shown.limits.acceleration = deg(s.limits.acceleration);
    shown.limits.jerk = s.limits.jerk.map(deg);
    let out = SmoothOut {
        summary: &shown,
        angle_unit: u.unit(),
        path: path.name().to_string(),
        robot: robot.name().to_string(),
        limit_set: a.path.limits,
        strategy: p.strategy.clone(),
        points: path.len(),
        label_switches: p.metrics.label_switches,
        detours: trajectory::detours_of(s).iter().filter(|(_, d)| d.found).count(),
        time_selection: selection.as_ref().map(|sel| sel.report(&settings)),
    };
    if a.json {
        print_json(&out)?;
    } else {
        let v = &s.verified;
        outln!(
            "path {}  strategy {}  points {}  reconfigurations {}  samples {} at {} Hz",
            out.path,
            out.strategy,
            out.points,
            s.reconfigurations.len(),
            s.samples,
            s.rate
        );
        outln!(
            "duration {:.4} s (stopping at every reconfiguration: {:.4} s)  speed cap {} m/s  verified {}",
            s.duration,
            s.stop_duration,
            s.speed,
            if v.ok { "yes" } else { "NO" }
        );
        if let Some(sel) = &out.time_selection {
            outln!("{}", super::selection::line(sel, Some(s.duration)));
        }
        outln!(
            "max tool speed {:.4} m/s, tool deviation {:.3e} m, {:.3e} rad",
            v.max_tool_speed,
            v.max_tool_position_deviation_m,
            v.max_tool_orientation_deviation_rad
        );
        outln!("segment  points      start s     end s");
        for t in &s.segments {
            outln!(
                "{:<8} {:>5}-{:<5} {:>8.4} {:>9.4}",
                t.name.to_string(),
                t.first,
                t.last,
                t.start,
                t.end
            );
        }
        for m in &s.ends {
            outln!(
                "{:<8} {:<6} {:>12} {:>8.4} {:>9.4}",
                m.name.to_string(),
                m.method,
                m.distance_m.map_or(String::new(), |d| format!("{d} m")),
                m.start,
                m.end
            );
        }
        for t in &s.transits {
            outln!(
                "{:<8} {:>5}-{:<5} {:>8.4} {:>9.4}  (points {}-{} skipped)",
                t.name.to_string(),
                t.from_point,
                t.to_point,
                t.start,
                t.end,
                t.from_point + 1,
                t.to_point - 1
            );
        }
        if let (Some(d), Some(pair), Some(t)) = (v.min_clearance, &v.min_clearance_pair, v.min_clearance_time) {
            outln!(
                "min clearance {d:.4} m ({} - {}) at t = {t:.4} s, collision check {}{}",
                pair[0],
                pair[1],
                if v.collision_ok == Some(true) {
                    "passed"
                } else {
                    "FAILED"
                },
                if v.collision_approximate == Some(true) {
                    " (approximate robot shapes)"
                } else {
                    ""
                }
            );
        }
        outln!("at     from to    start s     end s  method  rest-to-rest s");
        for r in &s.reconfigurations {
            outln!(
                "{:<6} {:<4} {:<4} {:>8.4} {:>9.4}  {:<6} {:>10.4}",
                r.at,
                r.from.label(),
                r.to.label(),
                r.start,
                r.end,
                r.method.name(),
                r.rest_to_rest_duration
            );
        }
        let jerk = v.max_jerk_ratio;
        for i in 0..6 {
            outln!(
                "q{}  velocity {:.3}  acceleration {:.3}  jerk {}  (of the limits)",
                i + 1,
                v.max_velocity_ratio[i],
                v.max_acceleration_ratio[i],
                jerk.map_or("-".to_string(), |j| format!("{:.3}", j[i]))
            );
        }
    }
    for (name, d) in trajectory::detours_of(s) {
        if !d.found {
            eprintln!(
                "ikpath: {name}: no detour found ({}; {} iterations, seed {}, --detour-budget {} ms): the direct motion is kept and is not clear",
                d.reason.as_deref().unwrap_or("no clear path"),
                d.iterations,
                d.seed,
                a.ends.budget_ms()
            );
        }
    }
    if !s.uncovered.is_empty() {
        eprintln!(
            "ikpath: points {} are not tracked (no clear candidate, or a covered point alone between them): the trajectory crosses them by transit motions",
            crate::candidates::runs_text(&s.uncovered, "-")
        );
    }
    if s.verified.ok {
        return Ok(ExitCode::SUCCESS);
    }
    for f in &s.verified.failures {
        eprintln!("ikpath: check failed: {}: {}", f.check, f.message);
    }
    if let Some(file) = &a.out {
        eprintln!(
            "ikpath: the trajectory in {} does not verify (written for inspection)",
            file.display()
        );
    }
    Ok(ExitCode::from(EXIT_UNVERIFIED))
}
