//! `ikpath fk` and `ikpath ik`.

use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;

use crate::kinematics::{fk as fk_pose, ik as ik_solve, Branch, Elbow, Pose, Shoulder};
use crate::robot::LimitSet;

use super::output::{fixed, outln, print_json};
use super::units::{AngleUnit, UnitArgs};

/// Arguments of `ikpath fk`.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// Six joint values, radians (degrees with --degrees).
    #[arg(long, num_args = 6, allow_negative_numbers = true, allow_hyphen_values = true, value_names = ["Q1", "Q2", "Q3", "Q4", "Q5", "Q6"])]
    joints: Vec<f64>,
    /// Robot: a preset name (ikpath robots lists them) or a robot file (.toml, .yaml, .urdf).
    #[arg(long, default_value = "akb-irv1")]
    robot: String,
    #[command(flatten)]
    robot_files: super::cell::RobotFileArgs,
    #[command(flatten)]
    units: UnitArgs,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

/// Arguments of `ikpath ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// Tool pose: x y z (metres) roll pitch yaw (radians; degrees with --degrees),
    /// R = Rz(yaw) Ry(pitch) Rx(roll).
    #[arg(long, num_args = 6, allow_negative_numbers = true, allow_hyphen_values = true, value_names = ["X", "Y", "Z", "ROLL", "PITCH", "YAW"])]
    pose: Vec<f64>,
    /// Robot: a preset name (ikpath robots lists them) or a robot file (.toml, .yaml, .urdf).
    #[arg(long, default_value = "akb-irv1")]
    robot: String,
    #[command(flatten)]
    robot_files: super::cell::RobotFileArgs,
    /// Limit set of the "in limits" column (within_limits in JSON).
    #[arg(long, value_enum, value_parser = super::values::limits(), default_value_t = crate::plan::PlanOptions::default().limits)]
    limits: LimitSet,
    #[command(flatten)]
    units: UnitArgs,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct FkOut {
    robot: String,
    angle_unit: AngleUnit,
    position: [f64; 3],
    rpy: [f64; 3],
    matrix: [[f64; 4]; 4],
}

pub fn fk(a: FkArgs) -> Result<ExitCode> {
    let robot = a.robot_files.load_robot(&a.robot)?;
    let q: [f64; 6] = a.joints.as_slice().try_into().context("--joints takes six values")?;
    let pose = fk_pose(&robot, &q.map(|v| a.units.input(v)))?;
    let m = pose.matrix();
    let out = FkOut {
        robot: robot.name().to_string(),
        angle_unit: a.units.unit(),
        position: pose.position.into(),
        rpy: pose.rpy().map(|v| a.units.output(v)),
        matrix: std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])),
    };
    if a.json {
        print_json(&out)?;
    } else {
        let p = out.position.map(|v| fixed(v, 6));
        let r = out.rpy.map(|v| fixed(v, 6));
        outln!("robot     {}", out.robot);
        outln!("position  x {}  y {}  z {}  (m)", p[0], p[1], p[2]);
        outln!(
            "rpy       roll {}  pitch {}  yaw {}  ({})",
            r[0],
            r[1],
            r[2],
            a.units.short()
        );
    }
    Ok(ExitCode::SUCCESS)
}

#[derive(Serialize)]
struct IkEntry {
    label: &'static str,
    config: u8,
    flip: bool,
    shoulder: &'static str,
    elbow: &'static str,
    q: Option<[f64; 6]>,
    within_limits: bool,
    singular: Option<crate::kinematics::Singularity>,
}

#[derive(Serialize)]
struct IkOut {
    robot: String,
    limits: LimitSet,
    angle_unit: AngleUnit,
    solutions: Vec<IkEntry>,
}

pub fn ik(a: IkArgs) -> Result<ExitCode> {
    let robot = a.robot_files.load_robot(&a.robot)?;
    let p: [f64; 6] = a.pose.as_slice().try_into().context("--pose takes six values")?;
    let u = a.units;
    let pose = Pose::from_xyz_rpy([p[0], p[1], p[2]], [u.input(p[3]), u.input(p[4]), u.input(p[5])])?;
    let sols = ik_solve(&robot, &pose)?;
    let inside = sols.within_limits(&robot, a.limits);
    let solutions: Vec<IkEntry> = Branch::ALL
        .iter()
        .map(|&b| {
            let s = sols.get(b);
            IkEntry {
                label: b.label(),
                config: b.config(),
                flip: b.is_flip(),
                shoulder: match b.shoulder() {
                    Shoulder::Front => "front",
                    Shoulder::Rear => "rear",
                },
                elbow: match b.elbow() {
                    Elbow::Above => "above",
                    Elbow::Below => "below",
                },
                q: s.map(|s| s.q.map(|v| u.output(v))),
                within_limits: inside[b.index()],
                singular: s.map(|s| s.singularity),
            }
        })
        .collect();
    let out = IkOut {
        robot: robot.name().to_string(),
        limits: a.limits,
        angle_unit: u.unit(),
        solutions,
    };
    if a.json {
        print_json(&out)?;
    } else {
        outln!("robot {}  limits {}", out.robot, out.limits);
        outln!(
            "label  branch             {:<54}in limits",
            format!("q1..q6 ({})", u.short())
        );
        for (e, b) in out.solutions.iter().zip(Branch::ALL) {
            let q = match e.q {
                Some(q) if u.degrees => q.map(|v| format!("{v:8.3}")).join(" "),
                Some(q) => q.map(|v| format!("{v:8.4}")).join(" "),
                None => format!("{:<53}", "unreachable"),
            };
            outln!(
                "{:<6} {:<18} {}  {}",
                e.label,
                b.describe(),
                q,
                if e.within_limits { "yes" } else { "no" }
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}
