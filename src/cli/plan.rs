//! `ikpath availability` and `ikpath plan`, and the shared path / robot / limits / candidates
//! arguments ([`PathArgs`]) that `smooth` and `run` reuse.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::Args;
use serde::Serialize;

use crate::candidates::{runs_text, Availability, CandidateSet, Run, Unavailable};
use crate::execute::{execute, ExecuteProblem, ExecuteSettings, ExecutedPlan, Execution, SelectionReport, Source};
use crate::kinematics::Branch;
use crate::path::ToolAxis;
use crate::path::{experiments, io, ToolPath};
use crate::plan::PlanOptions;
use crate::plan::Timing;
use crate::plan::{Block, Criterion, Plan, PlanSettings, Switch};
use crate::plan::{StrategyKind, StrategyOptions};
use crate::robot::LimitSet;

use super::output::{outln, print_json};
use super::units::{AngleUnit, UnitArgs};
use super::values;

/// Where the path comes from, and the robot, limit set and candidate set to use on it.
#[derive(Debug, Clone, Args)]
pub struct PathArgs {
    /// One of the paper's Experiments 1-4.
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=4), conflicts_with = "path")]
    pub experiment: Option<u8>,
    /// Number of points of an experiment path (the paper uses 1000 and 20).
    #[arg(long, default_value_t = experiments::DEFAULT_POINTS)]
    pub points: usize,
    /// A path file: CSV (header x,y,z,roll,pitch,yaw; metres, radians) or JSON (.json).
    #[arg(long)]
    pub path: Option<PathBuf>,
    /// Robot: a preset name (ikpath robots lists them) or a robot file (.toml, .yaml, .urdf).
    #[arg(long, default_value = "akb-irv1")]
    pub robot: String,
    #[command(flatten)]
    pub robot_files: super::cell::RobotFileArgs,
    /// A scene file (TOML: clearances, allowed pairs, objects, the tool): candidates and motions
    /// closer than its clearances are not used, trajectories are verified against it.
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// The joint limits candidates must lie in.
    #[arg(long, value_enum, value_parser = values::limits(), default_value_t = PlanOptions::default().limits)]
    pub limits: LimitSet,
    /// The candidates at each point: IK branches, with their 2pi copies where the limits allow.
    #[arg(long, value_enum, value_parser = values::candidates(), default_value_t = PlanOptions::default().candidates)]
    pub candidates: CandidateSet,
    #[command(flatten)]
    pub tool_axis: ToolAxisArgs,
}

/// A free rotation about the tool z axis (a tool symmetric about its own axis).
#[derive(Debug, Clone, Args)]
pub struct ToolAxisArgs {
    /// Let the rotation about the tool z axis free, sampled every STEP_DEG degrees (360 / STEP_DEG
    /// angles, 0 among them) for tools symmetric about their axis (welding, gluing, deburring,
    /// drilling); overrides a path file's tool_axis_free.
    #[arg(long, value_name = "STEP_DEG", allow_negative_numbers = true)]
    pub tool_axis_free: Option<f64>,
    /// Admit only rotations about the tool axis between MIN_DEG and MAX_DEG (a partly symmetric tool);
    /// needs --tool-axis-free.
    #[arg(
        long,
        num_args = 2,
        value_names = ["MIN_DEG", "MAX_DEG"],
        requires = "tool_axis_free",
        allow_negative_numbers = true,
        allow_hyphen_values = true
    )]
    pub tool_axis_range: Option<Vec<f64>>,
}

impl ToolAxisArgs {
    /// The free tool axis these flags ask for (`None` without `--tool-axis-free`).
    pub fn tool_axis(&self) -> Result<Option<ToolAxis>> {
        let Some(step_deg) = self.tool_axis_free else {
            return Ok(None);
        };
        let range_deg = match self.tool_axis_range.as_deref() {
            None => None,
            Some(&[lo, hi]) => Some([lo, hi]),
            Some(_) => bail!("--tool-axis-range takes two values: MIN_DEG MAX_DEG"),
        };
        let t = ToolAxis { step_deg, range_deg };
        if let Err(e) = t.validate() {
            let flag = if e.to_string().contains("range_deg") {
                "--tool-axis-range"
            } else {
                "--tool-axis-free"
            };
            bail!("{flag}: {e}");
        }
        Ok(Some(t))
    }
}

impl PathArgs {
    /// Whether a path source was given.
    pub fn has_path(&self) -> bool {
        self.experiment.is_some() || self.path.is_some()
    }

    /// The path named by `--experiment` or `--path`, with the tool axis of `--tool-axis-free` (else
    /// the path file's own declaration).
    pub fn load_path(&self) -> Result<ToolPath> {
        let path = match (self.experiment, &self.path) {
            (Some(n), None) => experiments::experiment(n, self.points)?,
            (None, Some(f)) => io::read(f)?,
            (None, None) => bail!("give a path: --experiment N or --path FILE"),
            (Some(_), Some(_)) => bail!("--experiment and --path exclude each other"),
        };
        match self.tool_axis.tool_axis()? {
            Some(t) => Ok(path.with_tool_axis(Some(t))?),
            None => Ok(path),
        }
    }

    /// The cell of `--robot`, its files and `--scene` (the checker with a scene only).
    pub fn load_cell(&self) -> Result<crate::cell::Cell> {
        self.robot_files.load(&self.robot, self.scene.as_deref())
    }

    /// The files of `--robot`, `--srdf`, `--joint-limits`, `--scene` and `--path` (what `--out`
    /// must not overwrite).
    pub fn input_files(&self) -> Vec<&Path> {
        let mut out: Vec<&Path> = vec![Path::new(&self.robot)];
        out.extend(self.path.as_deref());
        out.extend(self.robot_files.srdf.as_deref());
        out.extend(self.robot_files.joint_limits.as_deref());
        out.extend(self.scene.as_deref());
        out
    }
}

/// Availability in a cell: the candidates inside the limits, less those that violate a clearance
/// of the scene (with a checker), and per point and branch why a candidate is missing.
pub fn cell_availability(
    cell: &crate::cell::Cell,
    path: &ToolPath,
    limits: LimitSet,
    candidates: CandidateSet,
) -> Result<(Availability, Vec<Unavailable>)> {
    let robot = cell.robot();
    let av = Availability::compute(robot, path, limits, candidates)?;
    let mut why = av.missing_branches(robot, path, path.tool_axis().as_ref())?;
    let av = match cell.checker() {
        Some(c) => {
            let (clear, removed) = av.without_collisions(c)?;
            why.extend(removed);
            why.sort_by_key(|u| (u.point, u.label));
            clear
        }
        None => av,
    };
    Ok((av, why))
}

/// What a cell's scene is, for the JSON outputs.
#[derive(Serialize)]
pub struct CellOut {
    /// The scene file.
    pub scene: String,
    /// Where the robot's shapes come from.
    pub geometry: String,
    /// Whether they are the approximate capsule model.
    pub approximate: bool,
    /// How many body pairs are checked.
    pub pairs: usize,
    /// How many candidates the scene removed.
    pub colliding_candidates: usize,
}

impl CellOut {
    /// The cell's summary, `None` without a scene.
    pub fn of(cell: &crate::cell::Cell, why: &[Unavailable]) -> Option<CellOut> {
        let (g, s, c) = (cell.geometry()?, cell.scene()?, cell.checker()?);
        Some(CellOut {
            scene: s.source.clone(),
            geometry: g.source().to_string(),
            approximate: g.is_approximate(),
            pairs: c.pair_count(),
            colliding_candidates: why
                .iter()
                .filter(|u| matches!(u.reason, crate::candidates::Reason::Collision { .. }))
                .count(),
        })
    }
}

/// Arguments of `ikpath availability`.
#[derive(Debug, Args)]
pub struct AvailabilityArgs {
    #[command(flatten)]
    path: PathArgs,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

/// Arguments of `ikpath plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    #[command(flatten)]
    path: PathArgs,
    /// Published or computed availability (the JSON of ikpath availability --json) instead of a
    /// path; table5 (or baselines/data/table5.json where no such file exists) is the paper's
    /// published Table 5, built in.
    #[arg(long, conflicts_with_all = ["experiment", "path"], value_name = "FILE")]
    availability: Option<PathBuf>,
    /// The selection strategy.
    #[arg(long, value_enum, value_parser = values::strategy(), default_value_t = PlanOptions::default().strategy)]
    strategy: StrategyKind,
    /// The primary criterion (the exact planner minimises it; the baselines are only measured by it).
    #[arg(long, value_enum, value_parser = values::criterion(), default_value_t = PlanOptions::default().criterion)]
    criterion: Criterion,
    /// Label of the fixed strategy: 1-4 or 1f-4f.
    #[arg(long, default_value_t = PlanOptions::default().strategy_options.fixed, value_parser = parse_label)]
    fixed: Branch,
    /// Home joint vector of the nearest strategy, radians (degrees with --degrees).
    #[arg(long, num_args = 6, allow_negative_numbers = true, allow_hyphen_values = true, value_names = ["Q1", "Q2", "Q3", "Q4", "Q5", "Q6"])]
    home: Option<Vec<f64>>,
    /// Write the plan per point as CSV: point,label,q1..q6,tool_angle (1-based points, joints in
    /// radians, tool_angle in degrees: the rotation about the tool z axis the joints realise, 0 at
    /// the path's own orientation; an uncovered point has an empty label, joints and angle; without
    /// joint values the q columns are empty).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    units: UnitArgs,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

/// The availability file `plan --availability` means: the file if it exists, else the built-in
/// published data of that name (`table5`, `table5.json`, `baselines/data/table5.json`).
fn read_availability(arg: &Path) -> Result<Availability> {
    if arg.is_file() {
        return Ok(Availability::read_json(arg)?);
    }
    let text = arg.to_string_lossy();
    let bare = text.strip_prefix("baselines/data/").unwrap_or(&text);
    if !bare.contains(['/', '\\']) {
        if let Some(f) = crate::builtin::data(bare) {
            return Ok(Availability::parse_json(f.text, f.path)?);
        }
    }
    // Not built in either: read it, so that the error names the file and the cause.
    Ok(Availability::read_json(arg)?)
}

fn parse_label(s: &str) -> std::result::Result<Branch, String> {
    s.parse::<Branch>().map_err(|e| e.to_string())
}

#[derive(Serialize)]
struct AvailabilityOut {
    path: String,
    robot: String,
    limits: LimitSet,
    candidates: CandidateSet,
    #[serde(skip_serializing_if = "Option::is_none")]
    tool_axis_free: Option<ToolAxis>,
    points: usize,
    runs: BTreeMap<Branch, Vec<Run>>,
    uncovered: Vec<Run>,
    /// Per point and branch, why a candidate is missing (no IK solution, the limits, a collision).
    unavailable: Vec<Unavailable>,
    /// The cell's scene, with a scene.
    #[serde(skip_serializing_if = "Option::is_none")]
    cell: Option<CellOut>,
}

/// `ikpath availability`.
pub fn availability(a: AvailabilityArgs) -> Result<ExitCode> {
    let cell = a.path.load_cell()?;
    let robot = cell.robot();
    let path = a.path.load_path()?;
    let (av, why) = cell_availability(&cell, &path, a.path.limits, a.path.candidates)?;
    let out = AvailabilityOut {
        path: path.name().to_string(),
        robot: robot.name().to_string(),
        limits: a.path.limits,
        candidates: a.path.candidates,
        tool_axis_free: path.tool_axis(),
        points: av.len(),
        runs: av.runs(),
        uncovered: av.uncovered(),
        cell: CellOut::of(&cell, &why),
        unavailable: why,
    };
    if a.json {
        print_json(&out)?;
    } else {
        outln!(
            "path {}  robot {}  limits {}  points {}",
            out.path,
            out.robot,
            out.limits,
            out.points
        );
        outln!("label  available points (runs)");
        for (b, r) in &out.runs {
            outln!("{:<6} {}", b.label(), runs_text(r, "-"));
        }
        outln!("uncovered: {}", runs_text(&out.uncovered, "-"));
        if let Some(c) = &out.cell {
            outln!(
                "scene {}: {} candidates collide ({} pairs checked; robot shapes: {})",
                c.scene,
                c.colliding_candidates,
                c.pairs,
                c.geometry
            );
            for u in &out.unavailable {
                if let crate::candidates::Reason::Collision {
                    pair,
                    distance,
                    required,
                    ..
                } = &u.reason
                {
                    outln!(
                        "point {:>5} label {:<3} {} - {} at {:.4} m (clearance {:.4} m)",
                        u.point,
                        u.label.label(),
                        pair[0],
                        pair[1],
                        distance,
                        required
                    );
                }
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

#[derive(Serialize)]
struct PlanOut {
    strategy: String,
    criterion: Criterion,
    angle_unit: AngleUnit,
    points: usize,
    feasible: bool,
    uncovered: Vec<Run>,
    label_switches: usize,
    jumps: Option<usize>,
    reconfigurations: Option<usize>,
    joint_travel: Option<f64>,
    /// The plan's duration under the timing model, seconds (`None` without the robot's rates or
    /// joint values).
    #[serde(skip_serializing_if = "Option::is_none")]
    model_duration: Option<f64>,
    /// The exact planner's certified optimum: the criterion's value, then the weighted joint travel
    /// (in `angle_unit`); `None` for the other strategies, which certify nothing.
    certified_cost: Option<CostOut>,
    /// The duration of the plan's executed trajectory, seconds (the time criterion's executed
    /// selection only).
    #[serde(skip_serializing_if = "Option::is_none")]
    executed_duration: Option<f64>,
    blocks: Vec<Block>,
    switches: Vec<Switch>,
    /// The executed selection of `--criterion time` with the exact planner.
    #[serde(skip_serializing_if = "Option::is_none")]
    time_selection: Option<SelectionReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    out: Option<String>,
    /// The cell's scene, with a scene.
    #[serde(skip_serializing_if = "Option::is_none")]
    cell: Option<CellOut>,
    /// The exact planner's motion checks in a cell.
    #[serde(skip_serializing_if = "Option::is_none")]
    motions: Option<crate::plan::MotionChecks>,
    /// Points (1-based) that no clear motion reaches from the start of their stretch.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    blocked: Vec<usize>,
}

#[derive(Serialize)]
struct CostOut {
    /// The criterion's value: a count (label switches or reconfigurations), written as an integer,
    /// or seconds (the time criterion).
    primary: Primary,
    joint_travel: f64,
}

/// A primary cost as written: counts as integers, durations as numbers of seconds.
#[derive(Serialize)]
#[serde(untagged)]
enum Primary {
    Count(u64),
    Seconds(f64),
}

impl std::fmt::Display for Primary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Primary::Count(n) => write!(f, "{n}"),
            Primary::Seconds(t) => write!(f, "{t:.6} s"),
        }
    }
}

/// The CSV of `plan --out`: `point,label,q1..q6,tool_angle`, one row per path point (joints in
/// radians, the tool angle in degrees).
fn plan_csv(plan: &Plan) -> String {
    let mut s = String::from("point,label,q1,q2,q3,q4,q5,q6,tool_angle\n");
    for i in 0..plan.len() {
        let label = plan.label(i).map_or("", |b| b.label());
        let q = match plan.joints(i) {
            Some(q) => q.map(|v| format!("{v}")).join(","),
            None => ",,,,,".to_string(),
        };
        let angle = plan
            .tool_angle(i)
            .map_or(String::new(), |a| format!("{}", a.to_degrees()));
        let _ = writeln!(s, "{},{label},{q},{angle}", i + 1);
    }
    s
}

/// `ikpath plan`.
pub fn plan(a: PlanArgs) -> Result<ExitCode> {
    let cell = a.path.load_cell()?;
    let robot = cell.robot().clone();
    let mut why = Vec::new();
    let (av, path) = match &a.availability {
        Some(f) => {
            if a.path.has_path() {
                bail!("--availability excludes --experiment and --path");
            }
            if let Some(s) = &a.path.scene {
                bail!(
                    "--scene {} needs a path (--experiment or --path): --availability {} has no joint values to check",
                    s.display(),
                    f.display()
                );
            }
            if a.path.tool_axis.tool_axis_free.is_some() {
                bail!(
                    "--tool-axis-free needs a path (--experiment or --path): availability tables have no poses to turn"
                );
            }
            // Checked before the file is read: published availability has labels only.
            if a.strategy == StrategyKind::Nearest {
                bail!(
                    "--strategy nearest needs joint values, which --availability {} (labels only) does not have; plan a path (--experiment, --path) instead",
                    f.display()
                );
            }
            if a.criterion == Criterion::Time {
                bail!(
                    "--criterion time needs a path (--experiment or --path): --availability {} has no step lengths to time",
                    f.display()
                );
            }
            (read_availability(f)?, None)
        }
        None => {
            let path = a.path.load_path()?;
            let (av, w) = cell_availability(&cell, &path, a.path.limits, a.path.candidates)?;
            why = w;
            (av, Some(path))
        }
    };
    let settings = match &path {
        Some(p) => PlanSettings::for_path(&robot, a.path.limits, a.criterion, p, &Timing::default()),
        None => PlanSettings::for_robot(&robot, a.path.limits, a.criterion, None),
    };
    let settings = match settings {
        Ok(s) => s,
        Err(e) if a.criterion == Criterion::Time => bail!("--criterion time: {e}"),
        Err(e) => return Err(e.into()),
    };
    let u = a.units;
    let home: [f64; 6] = match &a.home {
        None => [0.0; 6],
        Some(v) => match <[f64; 6]>::try_from(v.as_slice()) {
            Ok(h) => h.map(|v| u.input(v)),
            Err(_) => bail!("--home takes six joint values"),
        },
    };
    // The plan; under `--criterion time` with the exact planner on a path, the executed selection
    // (executed at the reference speed, as `smooth` executes by default).
    let problem = ExecuteProblem::new(
        &robot,
        a.path.limits,
        path.as_ref(),
        &av,
        &settings,
        vec![Source::strategy(a.strategy)],
    )
    .with_checker(cell.shared_checker().map(crate::trajectory::SharedChecker));
    let execute_settings = ExecuteSettings {
        execution: Execution::Never,
        trajectory: crate::trajectory::Settings::default(),
        executed_selection: true,
        strategy_options: StrategyOptions { fixed: a.fixed, home },
    };
    let Some(ExecutedPlan { plan, selection, .. }) = execute(&problem, &execute_settings)?.plans.pop() else {
        bail!("nothing was planned");
    };
    let p = match plan {
        Ok(p) => p,
        Err(e) => bail!("strategy {}: {e}", a.strategy),
    };
    let cost = p.certificate.as_ref().map(|c| c.cost);
    let motions = p.certificate.as_ref().and_then(|c| c.motions);
    let blocked = p.certificate.as_ref().map(|c| c.blocked.clone()).unwrap_or_default();
    let selection = selection.map(|sel| sel.report(&execute_settings.trajectory));
    if let Some(f) = &a.out {
        let mut inputs = a.path.input_files();
        inputs.extend(a.availability.as_deref());
        crate::fsio::check_not_input("--out", f, &inputs)?;
        crate::fsio::write_file(f, plan_csv(&p).as_bytes())?;
    }
    let m = p.metrics;
    let out = PlanOut {
        strategy: p.strategy,
        criterion: a.criterion,
        angle_unit: u.unit(),
        points: av.len(),
        feasible: m.feasible,
        uncovered: m.uncovered,
        label_switches: m.label_switches,
        jumps: m.jumps,
        reconfigurations: m.reconfigurations,
        joint_travel: m.joint_travel.map(|v| u.output(v)),
        model_duration: m.model_duration,
        executed_duration: m.executed_duration,
        certified_cost: cost.map(|c| CostOut {
            primary: if a.criterion == Criterion::Time {
                Primary::Seconds(c.primary)
            } else {
                // A count: an integer held exactly in the f64.
                Primary::Count(c.primary as u64)
            },
            joint_travel: u.output(c.secondary),
        }),
        blocks: m.blocks,
        switches: m.switches,
        time_selection: selection,
        out: a.out.as_ref().map(|f| f.display().to_string()),
        cell: CellOut::of(&cell, &why),
        motions,
        blocked,
    };
    if a.json {
        print_json(&out)?;
    } else {
        let opt = |v: Option<usize>| v.map_or("-".to_string(), |v| v.to_string());
        outln!(
            "strategy {}  points {}  feasible {}  label switches {}  reconfigurations {}  jumps {}",
            out.strategy,
            out.points,
            if out.feasible { "yes" } else { "no" },
            out.label_switches,
            opt(out.reconfigurations),
            opt(out.jumps)
        );
        if let Some(t) = out.joint_travel {
            outln!("joint travel {t:.6} {} (weighted)", u.short());
        }
        if let Some(t) = out.model_duration {
            outln!("model duration {t:.6} s");
        }
        if let Some(t) = out.executed_duration {
            outln!("executed duration {t:.6} s");
        }
        if let Some(sel) = &out.time_selection {
            outln!("{}", super::selection::line(sel, out.executed_duration));
        }
        if let Some(c) = &out.certified_cost {
            outln!(
                "certified optimum: primary {} (criterion {}), then joint travel {:.6} {}",
                c.primary,
                serde_json::to_value(out.criterion)?.as_str().unwrap_or("?"),
                c.joint_travel,
                u.short()
            );
        }
        outln!("uncovered: {}", runs_text(&out.uncovered, "-"));
        outln!("label  first  last");
        for b in &out.blocks {
            outln!("{:<6} {:>5}  {:>4}", b.label.label(), b.first, b.last);
        }
        for s in &out.switches {
            outln!("switch at {}: {} -> {}", s.at, s.from.label(), s.to.label());
        }
        if let Some(f) = &out.out {
            outln!("wrote {f}");
        }
        if let Some(c) = &out.cell {
            outln!(
                "scene {}: {} candidates collide; robot shapes: {}",
                c.scene,
                c.colliding_candidates,
                c.geometry
            );
        }
        if let Some(m) = &out.motions {
            outln!(
                "motions certified {} ({} not clear) in {} rounds; the plan's motions are all clear{}",
                m.certified,
                m.colliding,
                m.rounds,
                if out.blocked.is_empty() {
                    ""
                } else {
                    " except into the blocked points"
                }
            );
            if m.detours_found > 0 {
                outln!(
                    "detours: {} reconfigurations not clear directly have a clear detour; {} of the plan's are detours",
                    m.detours_found,
                    m.detours
                );
            }
        }
        if !out.blocked.is_empty() {
            outln!(
                "blocked: no clear motion reaches point{} {}",
                if out.blocked.len() == 1 { "" } else { "s" },
                out.blocked.iter().map(|b| b.to_string()).collect::<Vec<_>>().join(", ")
            );
        }
    }
    let uncovered: usize = out.uncovered.iter().map(|r| r.last + 1 - r.first).sum();
    if out.points > 0 && uncovered == out.points && a.availability.is_none() {
        eprintln!(
            "ikpath: no candidate is inside the {} limits of robot {} at any point; other limits (--limits survey, --limits none) or another --robot may cover the path",
            a.path.limits,
            robot.name()
        );
    }
    Ok(ExitCode::SUCCESS)
}
