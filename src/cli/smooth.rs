//! `ikpath smooth`: plan a path with a strategy (the options of `ikpath plan`), or read the plan that
//! `ikpath plan --json` printed (`--plan FILE`), then smooth it into a sampled joint trajectory with
//! [`ikpath::smooth::smooth_plan`]; the CSV with `--out`, the summary as JSON with `--json`.
//!
//! A plan file carries labels per block, not joint values; they are rebuilt on the same path,
//! limits and candidate set: at each point the candidate of the block's label (with 8 candidates a
//! label may have 2pi copies: the one with the least weighted travel from the previous point's).

use std::path::{Path as FsPath, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::Args;
use serde::Serialize;

use ikpath::candidates::{Availability, Run};
use ikpath::kinematics::Branch;
use ikpath::plan::registry::{StrategyKind, StrategyOptions};
use ikpath::plan::{plan as run_plan, Block, Criterion, Plan, PlanSettings, Problem};
use ikpath::robot::LimitSet;
use ikpath::smooth::{smooth_plan, write_csv, SmoothSettings, Status, Verified};
use ikpath::timing::Timing;

use super::output::{outln, print_json};
use super::plan::PathArgs;

/// Arguments of `ikpath smooth`.
#[derive(Debug, Args)]
pub struct SmoothArgs {
    #[command(flatten)]
    path: PathArgs,
    /// The selection strategy that makes the plan.
    #[arg(long, value_enum, default_value_t = StrategyKind::Exact)]
    strategy: StrategyKind,
    /// A plan as printed by `ikpath plan --json` (its `points`, `strategy` and `blocks`), on the
    /// path, limits and candidates given here, instead of planning with --strategy.
    #[arg(long, conflicts_with_all = ["strategy", "criterion", "fixed", "home"])]
    plan: Option<PathBuf>,
    /// The primary criterion of the plan.
    #[arg(long, value_enum, default_value_t = Criterion::Label)]
    criterion: Criterion,
    /// Label of the `fixed` strategy.
    #[arg(long, default_value = "1", value_parser = parse_label)]
    fixed: Branch,
    /// Home joint vector of the `nearest` strategy, radians.
    #[arg(long, num_args = 6, allow_negative_numbers = true, value_names = ["Q1", "Q2", "Q3", "Q4", "Q5", "Q6"])]
    home: Option<Vec<f64>>,
    /// Total nominal duration of the path, seconds (excludes --tool-speed).
    #[arg(long, conflicts_with = "tool_speed", allow_negative_numbers = true)]
    duration: Option<f64>,
    /// Nominal tool-point speed along the path, m/s (default 0.1).
    #[arg(long, allow_negative_numbers = true)]
    tool_speed: Option<f64>,
    /// Tracking samples before and after each reconfiguration that the smoother may change.
    #[arg(long)]
    window: Option<usize>,
    /// Write the trajectory as CSV (`time,q1,...,q6,segment`; seconds, radians) to this file.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

fn parse_label(s: &str) -> std::result::Result<Branch, String> {
    Branch::from_label(s).ok_or_else(|| format!("unknown label '{s}' (expected 1..4 or 1f..4f)"))
}

#[derive(Serialize)]
struct SwitchOut {
    at: usize,
    from: Branch,
    to: Branch,
    samples: usize,
    added_duration: f64,
    lower_bound_samples: usize,
    status: Status,
    iterations: u32,
    attempts: usize,
    solve_time_s: f64,
    search_time_s: f64,
    verified: Verified,
}

#[derive(Serialize)]
struct SmoothOut {
    path: String,
    robot: String,
    limits: LimitSet,
    strategy: String,
    points: usize,
    label_switches: usize,
    reconfigurations: usize,
    h: f64,
    samples: usize,
    duration: f64,
    nominal_duration: f64,
    added_duration: f64,
    all_solved: bool,
    switches: Vec<SwitchOut>,
    verified: Verified,
    total_time_s: f64,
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
}

/// Reads a plan file and rebuilds its choice on `av` (see the module docs).
fn read_plan(file: &FsPath, av: &Availability, settings: &PlanSettings) -> Result<Plan> {
    let f = file.display();
    let text = ikpath::fsio::read_text(file)?;
    let pf: PlanFile = serde_json::from_str(ikpath::fsio::strip_bom(&text)).map_err(|e| {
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

fn runs_text(runs: &[Run]) -> String {
    runs.iter()
        .map(|r| format!("{}-{}", r.first, r.last))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `ikpath smooth`.
pub fn smooth(a: SmoothArgs) -> Result<ExitCode> {
    if let Some(out) = &a.out {
        let robot_file = std::path::Path::new(&a.path.robot);
        let inputs: Vec<&FsPath> = [a.path.path.as_deref(), a.plan.as_deref(), Some(robot_file)]
            .into_iter()
            .flatten()
            .collect();
        ikpath::fsio::check_not_input("--out", out, &inputs)?;
    }
    let robot = a.path.load_robot()?;
    let path = a.path.load_path()?;
    let mut settings = SmoothSettings::default();
    if let Some(d) = a.duration {
        settings.timing.duration = Some(d);
    }
    if let Some(v) = a.tool_speed {
        settings.timing = Timing {
            duration: None,
            tool_speed: v,
        };
    }
    if let Some(w) = a.window {
        settings.window = w;
    }
    settings.validate()?;
    let h = settings.timing.time_step(&path)?;
    let plan_settings = PlanSettings::for_robot(&robot, a.path.limits, a.criterion, Some(h))?;
    let av = Availability::compute(&robot, &path, a.path.limits, a.path.candidates)?;
    let home: [f64; 6] = match &a.home {
        None => [0.0; 6],
        Some(v) => match v.as_slice().try_into() {
            Ok(h) => h,
            Err(_) => bail!("--home takes six joint values"),
        },
    };
    let p = match &a.plan {
        Some(file) => read_plan(file, &av, &plan_settings)?,
        None => {
            let strategy = a.strategy.build(&StrategyOptions { fixed: a.fixed, home });
            match run_plan(strategy.as_ref(), &Problem::new(&av, &plan_settings)) {
                Ok(p) => p,
                Err(e) => bail!("strategy {}: {e}", a.strategy),
            }
        }
    };
    if !p.metrics.feasible {
        bail!(
            "path {}: the {} plan is infeasible, uncovered points {} (limits {}, candidates {}); nothing to smooth",
            path.name(),
            p.strategy,
            runs_text(&p.metrics.uncovered),
            a.path.limits,
            av.set().size()
        );
    }
    let r = smooth_plan(&robot, a.path.limits, path.poses(), &p, &settings)?;
    if let Some(file) = &a.out {
        ikpath::fsio::write_atomic(file, |w| write_csv(&r.trajectory, w).map_err(std::io::Error::other))?;
    }
    let s = r.summary;
    let switches: Vec<SwitchOut> = s
        .switches
        .into_iter()
        .zip(&r.timings.switches)
        .map(|(sw, t)| SwitchOut {
            at: sw.at,
            from: sw.from,
            to: sw.to,
            samples: sw.samples,
            added_duration: sw.added_duration,
            lower_bound_samples: sw.lower_bound_samples,
            status: sw.status,
            iterations: sw.iterations,
            attempts: sw.attempts,
            solve_time_s: t.solve_time_s,
            search_time_s: t.search_time_s,
            verified: sw.verified,
        })
        .collect();
    let out = SmoothOut {
        path: path.name().to_string(),
        robot: robot.name().to_string(),
        limits: a.path.limits,
        strategy: p.strategy,
        points: path.len(),
        label_switches: p.metrics.label_switches,
        reconfigurations: switches.len(),
        h: s.h,
        samples: s.samples,
        duration: s.duration,
        nominal_duration: s.nominal_duration,
        added_duration: s.duration - s.nominal_duration,
        all_solved: s.all_solved,
        switches,
        verified: s.verified,
        total_time_s: r.timings.total_s,
    };
    if a.json {
        print_json(&out)?;
    } else {
        let v = &out.verified;
        outln!(
            "path {}  strategy {}  points {}  reconfigurations {}  step {:.6} s  samples {}",
            out.path,
            out.strategy,
            out.points,
            out.reconfigurations,
            out.h,
            out.samples
        );
        outln!(
            "duration {:.4} s (nominal {:.4} s, added {:.4} s)  all solved {}  limits ok {}",
            out.duration,
            out.nominal_duration,
            out.added_duration,
            if out.all_solved { "yes" } else { "no" },
            if v.limits_ok { "yes" } else { "no" }
        );
        outln!(
            "max tool deviation {:.3e} m, {:.3e} rad",
            v.max_tool_position_deviation_m,
            v.max_tool_orientation_deviation_rad
        );
        outln!("at     from to   added s   status          iters attempts solve ms");
        for sw in &out.switches {
            outln!(
                "{:<6} {:<4} {:<4} {:>8.4}  {:<15} {:>5} {:>8} {:>8.2}",
                sw.at,
                sw.from.label(),
                sw.to.label(),
                sw.added_duration,
                format!("{:?}", sw.status),
                sw.iterations,
                sw.attempts,
                sw.solve_time_s * 1e3
            );
        }
        for i in 0..6 {
            let lim = |l: &Option<[f64; 6]>| l.map_or("-".to_string(), |l| format!("{:.3}", l[i]));
            outln!(
                "q{}  |v| {:.3} / {}  |a| {:.3} / {}  |j| {:.3}",
                i + 1,
                v.max_abs_velocity[i],
                lim(&v.velocity_limit),
                v.max_abs_acceleration[i],
                lim(&v.acceleration_limit),
                v.max_abs_jerk[i]
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}
