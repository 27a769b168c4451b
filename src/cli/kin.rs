//! `ikpath fk` and `ikpath ik`.

use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;

use ikpath::kinematics::{fk as fk_pose, ik as ik_solve, Branch, Elbow, Pose, Shoulder};
use ikpath::robot::{LimitSet, Robot};

use super::output::{fixed, outln, print_json};

/// Arguments of `ikpath fk`.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// Six joint values, radians.
    #[arg(long, num_args = 6, allow_negative_numbers = true, allow_hyphen_values = true, value_names = ["Q1", "Q2", "Q3", "Q4", "Q5", "Q6"])]
    joints: Vec<f64>,
    /// Robot: a preset name (`ikpath robots` lists them) or a robot file (.toml, .yaml, .urdf).
    #[arg(long, default_value = "akb-irv1")]
    robot: String,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

/// Arguments of `ikpath ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// Tool pose: x y z (metres) roll pitch yaw (radians), R = Rz(yaw) Ry(pitch) Rx(roll).
    #[arg(long, num_args = 6, allow_negative_numbers = true, allow_hyphen_values = true, value_names = ["X", "Y", "Z", "ROLL", "PITCH", "YAW"])]
    pose: Vec<f64>,
    /// Robot: a preset name (`ikpath robots` lists them) or a robot file (.toml, .yaml, .urdf).
    #[arg(long, default_value = "akb-irv1")]
    robot: String,
    /// Limit set used for `within_limits`.
    #[arg(long, value_enum, default_value_t = LimitSet::Table1)]
    limits: LimitSet,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct FkOut {
    robot: String,
    position: [f64; 3],
    rpy: [f64; 3],
    matrix: [[f64; 4]; 4],
}

pub fn fk(a: FkArgs) -> Result<ExitCode> {
    let robot = Robot::load(&a.robot)?;
    let q: [f64; 6] = a.joints.as_slice().try_into().context("--joints takes six values")?;
    let pose = fk_pose(&robot, &q)?;
    let m = pose.matrix();
    let out = FkOut {
        robot: robot.name().to_string(),
        position: pose.position.into(),
        rpy: pose.rpy(),
        matrix: std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])),
    };
    if a.json {
        print_json(&out)?;
    } else {
        let p = out.position.map(|v| fixed(v, 6));
        let r = out.rpy.map(|v| fixed(v, 6));
        outln!("robot     {}", out.robot);
        outln!("position  x {}  y {}  z {}  (m)", p[0], p[1], p[2]);
        outln!("rpy       roll {}  pitch {}  yaw {}  (rad)", r[0], r[1], r[2]);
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
    singular: Option<ikpath::kinematics::Singularity>,
}

#[derive(Serialize)]
struct IkOut {
    robot: String,
    limits: LimitSet,
    solutions: Vec<IkEntry>,
}

pub fn ik(a: IkArgs) -> Result<ExitCode> {
    let robot = Robot::load(&a.robot)?;
    let p: [f64; 6] = a.pose.as_slice().try_into().context("--pose takes six values")?;
    let pose = Pose::from_xyz_rpy([p[0], p[1], p[2]], [p[3], p[4], p[5]])?;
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
                q: s.map(|s| s.q),
                within_limits: inside[b.index()],
                singular: s.map(|s| s.singularity),
            }
        })
        .collect();
    let out = IkOut {
        robot: robot.name().to_string(),
        limits: a.limits,
        solutions,
    };
    if a.json {
        print_json(&out)?;
    } else {
        outln!("robot {}  limits {}", out.robot, out.limits);
        outln!("label  branch             q1..q6 (deg)                                          in limits");
        for (e, b) in out.solutions.iter().zip(Branch::ALL) {
            let q = match e.q {
                Some(q) => q.map(|v| format!("{:8.3}", v.to_degrees())).join(" "),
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
