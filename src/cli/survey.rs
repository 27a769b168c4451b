//! `ikpath survey position | full | merge`: the paper's Tables 3 and 4 per branch and limit set.

use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{bail, Result};
use clap::{Args, Subcommand};
use serde::Serialize;

use crate::robot::{LimitSet, Robot};
use crate::survey::{
    merge_files, paper_comparison, survey_with_progress, write_svgs, Axis, LabelCounts, PaperComparison, Shard,
    SurveyKind, SurveyResult, SurveySettings,
};

use super::output::{out, outln, print_json};
use super::units::{AngleUnit, UnitArgs};

/// Arguments of `ikpath survey`.
#[derive(Debug, Args)]
pub struct SurveyArgs {
    #[command(subcommand)]
    command: SurveyCommand,
}

#[derive(Debug, Subcommand)]
enum SurveyCommand {
    /// Table 3: availability per grid point at one fixed orientation.
    Position(Box<RunArgs>),
    /// Table 4: a point counts for a branch only if every orientation of the grid is available.
    Full(Box<RunArgs>),
    /// Combine shard results (written with --out) into the whole grid's result.
    Merge(MergeArgs),
}

#[derive(Debug, Args)]
struct RunArgs {
    /// Robot: a preset name (ikpath robots lists them) or a robot file (.toml, .yaml, .urdf).
    #[arg(long, default_value = "akb-irv1")]
    robot: String,
    #[command(flatten)]
    robot_files: super::cell::RobotFileArgs,
    /// Evaluate only this limit set (default: none, survey and table1).
    #[arg(long, value_enum, value_parser = super::values::limits())]
    limits: Option<LimitSet>,
    /// Tool-point x grid: MIN MAX SAMPLES (metres; both ends included).
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["MIN", "MAX", "N"])]
    x: Option<Vec<f64>>,
    /// Tool-point y grid: MIN MAX SAMPLES (metres).
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["MIN", "MAX", "N"])]
    y: Option<Vec<f64>>,
    /// Tool-point z grid: MIN MAX SAMPLES (metres).
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["MIN", "MAX", "N"])]
    z: Option<Vec<f64>>,
    /// Position survey's fixed orientation: ROLL PITCH YAW (radians; degrees with --degrees),
    /// R = Rz(yaw) Ry(pitch) Rx(roll).
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["ROLL", "PITCH", "YAW"])]
    orientation: Option<Vec<f64>>,
    /// Full survey's roll grid: MIN MAX SAMPLES (radians; degrees with --degrees).
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["MIN", "MAX", "N"])]
    roll: Option<Vec<f64>>,
    /// Full survey's pitch grid: MIN MAX SAMPLES (radians; degrees with --degrees).
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["MIN", "MAX", "N"])]
    pitch: Option<Vec<f64>>,
    /// Full survey's yaw grid: MIN MAX SAMPLES (radians; degrees with --degrees).
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["MIN", "MAX", "N"])]
    yaw: Option<Vec<f64>>,
    /// Compute only shard K of N (1-based; interleaved points); combine with ikpath survey merge.
    #[arg(long, value_name = "K/N")]
    shard: Option<Shard>,
    #[command(flatten)]
    units: UnitArgs,
    #[command(flatten)]
    out: OutputArgs,
}

#[derive(Debug, Args)]
struct MergeArgs {
    /// Shard results written with --out.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Robot the shards were computed with (for the paper comparison's Table 1 note).
    #[arg(long, default_value = "akb-irv1")]
    robot: String,
    #[command(flatten)]
    robot_files: super::cell::RobotFileArgs,
    #[command(flatten)]
    units: UnitArgs,
    #[command(flatten)]
    out: OutputArgs,
}

#[derive(Debug, Args)]
struct OutputArgs {
    /// Print one JSON summary document instead of tables.
    #[arg(long)]
    json: bool,
    /// Write the full result (settings, per-point bits, counts) as JSON; input of survey merge.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Write a CSV of the points with one 0/1 column per (limit set, branch).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write SVG projections (xy, xz, yz) per limit set and branch into this directory.
    #[arg(long, value_name = "DIR")]
    svg: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

pub fn run(a: SurveyArgs) -> Result<ExitCode> {
    match a.command {
        SurveyCommand::Position(r) => run_survey(SurveyKind::Position, *r),
        SurveyCommand::Full(r) => run_survey(SurveyKind::Full, *r),
        SurveyCommand::Merge(m) => run_merge(m),
    }
}

/// An axis flag `MIN MAX SAMPLES`; `scale` turns MIN and MAX into the library's unit (metres, radians).
fn axis(flag: &str, v: &Option<Vec<f64>>, default: Axis, scale: impl Fn(f64) -> f64) -> Result<Axis> {
    let Some(v) = v else { return Ok(default) };
    let n = v[2];
    if !(n >= 0.0 && n.fract() == 0.0 && n <= u32::MAX as f64) {
        bail!("invalid setting {flag}.samples = {n}: must be a whole number of samples");
    }
    Ok(Axis::new(scale(v[0]), scale(v[1]), n as usize))
}

/// An angle axis in the output unit.
fn angle_axis(a: Axis, u: UnitArgs) -> Axis {
    Axis {
        min: u.output(a.min),
        max: u.output(a.max),
        samples: a.samples,
    }
}

fn settings(r: &RunArgs) -> Result<SurveySettings> {
    let d = SurveySettings::default();
    let u = r.units;
    let metres = |v: f64| v;
    let s = SurveySettings {
        x: axis("x", &r.x, d.x, metres)?,
        y: axis("y", &r.y, d.y, metres)?,
        z: axis("z", &r.z, d.z, metres)?,
        orientation: match &r.orientation {
            Some(v) => [u.input(v[0]), u.input(v[1]), u.input(v[2])],
            None => d.orientation,
        },
        roll: axis("roll", &r.roll, d.roll, |v| u.input(v))?,
        pitch: axis("pitch", &r.pitch, d.pitch, |v| u.input(v))?,
        yaw: axis("yaw", &r.yaw, d.yaw, |v| u.input(v))?,
        limit_sets: match r.limits {
            Some(l) => vec![l],
            None => LimitSet::ALL.to_vec(),
        },
        shard: r.shard.unwrap_or(Shard::WHOLE),
    };
    s.validate()?;
    Ok(s)
}

fn run_survey(kind: SurveyKind, r: RunArgs) -> Result<ExitCode> {
    let robot = r.robot_files.load_robot(&r.robot)?;
    let s = settings(&r)?;
    let total = s.grid_points().div_ceil(s.shard.count);
    let bar = if !r.out.quiet && std::io::stderr().is_terminal() {
        let pb = indicatif::ProgressBar::new(total);
        pb.set_style(
            indicatif::ProgressStyle::with_template("{prefix} [{bar:40}] {pos}/{len} points ({eta})")
                .map(|st| st.progress_chars("=> "))
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        pb.set_prefix(format!("survey {}", kind.name()));
        Some(pb)
    } else {
        None
    };
    let start = Instant::now();
    let result = survey_with_progress(kind, &robot, &s, &|n| {
        if let Some(pb) = &bar {
            pb.inc(n);
        }
    })?;
    let elapsed = start.elapsed().as_secs_f64();
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    finish(&robot, &result, Some(elapsed), r.units, &r.out)
}

fn run_merge(m: MergeArgs) -> Result<ExitCode> {
    let inputs: Vec<&std::path::Path> = m.files.iter().map(PathBuf::as_path).collect();
    for (flag, out) in [("--out", &m.out.out), ("--csv", &m.out.csv)] {
        if let Some(out) = out {
            crate::fsio::check_not_input(flag, out, &inputs)?;
        }
    }
    let robot = m.robot_files.load_robot(&m.robot)?;
    let mut parts = Vec::new();
    for f in &m.files {
        let text = crate::fsio::read_text(f)?;
        let name = f.display().to_string();
        let part = SurveyResult::from_json_str(&text, &name)?;
        parts.push((name, part));
    }
    let result = merge_files(&parts)?;
    finish(&robot, &result, None, m.units, &m.out)
}

#[derive(Serialize)]
struct Grid {
    x: Axis,
    y: Axis,
    z: Axis,
    points: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    orientation: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    roll: Option<Axis>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pitch: Option<Axis>,
    #[serde(skip_serializing_if = "Option::is_none")]
    yaw: Option<Axis>,
    orientations: u64,
}

#[derive(Serialize)]
struct ExactlyOne<'a> {
    total: u64,
    by_label: &'a LabelCounts,
}

#[derive(Serialize)]
struct Summary<'a> {
    survey: &'static str,
    robot: &'a str,
    angle_unit: AngleUnit,
    grid: Grid,
    shard: String,
    computed: u64,
    culled: u64,
    counts: BTreeMap<LimitSet, &'a LabelCounts>,
    any: BTreeMap<LimitSet, BTreeMap<&'static str, u64>>,
    exactly_one: BTreeMap<LimitSet, BTreeMap<&'static str, ExactlyOne<'a>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    paper: Option<PaperComparison>,
    #[serde(skip_serializing_if = "Option::is_none")]
    elapsed_s: Option<f64>,
    files: Vec<String>,
}

fn finish(robot: &Robot, result: &SurveyResult, elapsed: Option<f64>, u: UnitArgs, o: &OutputArgs) -> Result<ExitCode> {
    let mut files = Vec::new();
    if let Some(p) = &o.out {
        let text = serde_json::to_string(result)?;
        crate::fsio::write_file(p, (text + "\n").as_bytes())?;
        files.push(p.display().to_string());
    }
    if let Some(p) = &o.csv {
        crate::fsio::write_atomic(p, |w| result.write_csv(w).map_err(std::io::Error::other))?;
        files.push(p.display().to_string());
    }
    if let Some(dir) = &o.svg {
        files.extend(write_svgs(result, dir)?.iter().map(|p| p.display().to_string()));
    }
    let s = &result.settings;
    let full = result.kind == SurveyKind::Full;
    let grid = Grid {
        x: s.x,
        y: s.y,
        z: s.z,
        points: s.grid_points(),
        orientation: (!full).then_some(s.orientation.map(|v| u.output(v))),
        roll: full.then_some(angle_axis(s.roll, u)),
        pitch: full.then_some(angle_axis(s.pitch, u)),
        yaw: full.then_some(angle_axis(s.yaw, u)),
        orientations: if full { s.orientation_count() } else { 1 },
    };
    let paper = if s.shard == Shard::WHOLE {
        Some(paper_comparison(robot, result)?)
    } else {
        None
    };
    let summary = Summary {
        survey: result.kind.name(),
        robot: &result.robot,
        angle_unit: u.unit(),
        grid,
        shard: s.shard.to_string(),
        computed: result.computed,
        culled: result.culled,
        counts: result.counts.iter().map(|c| (c.set, &c.branches)).collect(),
        any: result
            .counts
            .iter()
            .map(|c| (c.set, BTreeMap::from([("4", c.any_paper4), ("8", c.any_all8)])))
            .collect(),
        exactly_one: result
            .counts
            .iter()
            .map(|c| {
                (
                    c.set,
                    BTreeMap::from([
                        (
                            "4",
                            ExactlyOne {
                                total: c.exactly_one_paper4(),
                                by_label: &c.only_paper4,
                            },
                        ),
                        (
                            "8",
                            ExactlyOne {
                                total: c.exactly_one_all8(),
                                by_label: &c.only_all8,
                            },
                        ),
                    ]),
                )
            })
            .collect(),
        paper,
        elapsed_s: elapsed,
        files,
    };
    if o.json {
        print_json(&summary)?;
    } else {
        print_human(&summary)?;
    }
    Ok(ExitCode::SUCCESS)
}

fn print_human(s: &Summary) -> Result<()> {
    outln!(
        "{} survey of {}: {} grid points ({} x {} x {}), {} orientation(s), shard {}; {} computed, {} culled by the reach bound",
        s.survey, s.robot, s.grid.points, s.grid.x.samples, s.grid.y.samples, s.grid.z.samples,
        s.grid.orientations, s.shard, s.computed, s.culled
    );
    if let Some(t) = s.elapsed_s {
        outln!("wall time {t:.2} s");
    }
    outln!();
    out!("{:<8}", "limits");
    for b in crate::kinematics::Branch::ALL {
        out!("{:>7}", b.label());
    }
    outln!("{:>8}{:>8}{:>9}{:>9}", "any4", "any8", "only1of4", "only1of8");
    for (set, labels) in &s.counts {
        out!("{:<8}", set.name());
        for (_, n) in &labels.0 {
            out!("{n:>7}");
        }
        let any = &s.any[set];
        let one = &s.exactly_one[set];
        outln!(
            "{:>8}{:>8}{:>9}{:>9}",
            any["4"],
            any["8"],
            one["4"].total,
            one["8"].total
        );
    }
    for (set, one) in &s.exactly_one {
        let by: Vec<String> = one["4"]
            .by_label
            .0
            .iter()
            .map(|(b, n)| format!("{}: {n}", b.label()))
            .collect();
        outln!("only one of the 4 available, {}: {}", set.name(), by.join(", "));
    }
    if let Some(p) = &s.paper {
        outln!();
        outln!("{} of the paper beside ours ({})", p.table, p.columns);
        for n in &p.notes {
            outln!("  note: {n}");
        }
        outln!(
            "{:<7}{:>12}{:>12}{:>12}{:>12}{:>12}",
            "config",
            "paper none",
            "ours none",
            "paper lim",
            "ours survey",
            "ours table1"
        );
        let f = |v: Option<u64>| v.map_or("-".to_string(), |v| v.to_string());
        for r in &p.rows {
            outln!(
                "{:<7}{:>12}{:>12}{:>12}{:>12}{:>12}",
                r.config,
                r.paper_no_limits,
                f(r.ours_none),
                r.paper_with_limits,
                f(r.ours_survey),
                f(r.ours_table1)
            );
            for n in &r.notes {
                outln!("    - {n}");
            }
        }
    }
    for f in &s.files {
        outln!("wrote {f}");
    }
    Ok(())
}
