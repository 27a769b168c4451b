//! Every preset through the pipeline: plan and smooth a short reachable path on each robot of
//! `ikpath robots`, under the robot's own limits.
//!
//! The paths are FK images of joint motions inside the robot's limits (so every point is reachable
//! on the branch of the motion, whatever the robot's dimensions), away from the wrist singularity:
//! a smooth sweep of every joint, and the same sweep with a jump of joint 1 half way, which no
//! joint motion within the rates can follow point to point and so is a reconfiguration the
//! trajectory must bridge. Properties checked on each preset: the exact plan covers every point,
//! each planned joint vector lies inside the limits and reproduces its pose under FK, and its
//! certified cost is no worse than the generating motion's; the executed trajectory has the plan's
//! reconfigurations and verifies on every sample (position, velocity, acceleration and jerk
//! limits, tool speed, tool on the path, rest at both ends), and every sample is inside the
//! position limits.

use ikpath::kinematics::{fk, Pose};
use ikpath::plan::Timing;
use ikpath::robot::{wrap, JointLimit, PRESETS};
use ikpath::trajectory::{self, Settings};
use ikpath::{
    execute::plan_path,
    path::ToolPath,
    plan::PlanOptions,
    robot::{LimitSet, Robot},
};

/// Points per path: short, so the 28 presets plan and smooth in well under a second each.
const POINTS: usize = 16;

/// The nominal duration of every path at the planning tool speed, seconds: a step of 0.1 s, in which no preset's joint 1
/// moves 1 rad within its velocity limit (so the jump below is a reconfiguration on every robot),
/// while the sweep moves each joint about 0.2-0.5 rad in all.
const DURATION: f64 = 1.5;

/// A joint value at fraction `t` in `[-1, 1]` of the way from the middle of `l` to its ends (a
/// joint without limits counts as `[-pi, pi]`).
fn inside(l: &JointLimit, t: f64) -> f64 {
    let (lo, hi) = if l.is_unbounded() {
        (-std::f64::consts::PI, std::f64::consts::PI)
    } else {
        (l.min, l.max)
    };
    0.5 * (lo + hi) + t * 0.5 * (hi - lo)
}

/// Joint vectors of a sweep inside `robot`'s limits: every joint moves from 20 % to 35 % of its
/// half range on one side of the middle (joint 5 never crosses the middle, so a robot whose joint
/// 5 range is centred on 0 stays off the wrist singularity), with a jump of `jump` (fractions of
/// joint 1's half range) from the middle point on.
fn sweep(robot: &Robot, jump: f64) -> Vec<[f64; 6]> {
    let lim = robot.limits();
    let sides: [f64; 6] = [0.2, -0.25, 0.3, 0.25, 0.35, -0.2];
    (0..POINTS)
        .map(|k| {
            let s = k as f64 / (POINTS - 1) as f64;
            let extra = if k >= POINTS / 2 { jump } else { 0.0 };
            std::array::from_fn(|i| {
                let f = sides[i].signum() * (sides[i].abs() + 0.15 * s);
                inside(&lim[i], if i == 0 { f + extra } else { f })
            })
        })
        .collect()
}

fn path_of(robot: &Robot, joints: &[[f64; 6]]) -> ToolPath {
    let poses: Vec<Pose> = joints.iter().map(|q| fk(robot, q).unwrap()).collect();
    ToolPath::new(robot.name(), poses).unwrap()
}

/// The branch of `q` at `pose` (the IK solution equal to `q` modulo whole turns).
fn label_of(robot: &Robot, pose: &Pose, q: &[f64; 6]) -> Option<ikpath::kinematics::Branch> {
    let sols = ikpath::kinematics::ik(robot, pose).unwrap();
    sols.solutions
        .iter()
        .flatten()
        .find(|s| (0..6).all(|i| wrap(s.q[i] - q[i]).abs() < 1e-7))
        .map(|s| s.branch)
}

/// Plans `path` (the FK images of `joints`) exactly under the robot's own limits and checks the
/// plan's coverage, FK and optimality against the generating motion; then executes it and checks
/// the verified trajectory. Returns the number of reconfigurations, or what failed.
fn plan_and_smooth(robot: &Robot, path: &ToolPath, joints: &[[f64; 6]], jumps: usize) -> Result<usize, String> {
    let name = robot.name();
    let options = PlanOptions {
        limits: LimitSet::Table1,
        timing: Timing {
            tool_speed: path.length() / DURATION,
        },
        ..PlanOptions::default()
    };
    let plan = plan_path(robot, path, &options).map_err(|e| format!("{name}: plan: {e}"))?;
    if !plan.is_feasible() {
        return Err(format!("{name}: the plan leaves points uncovered"));
    }
    let cert = plan.certificate.as_ref().ok_or(format!("{name}: no certificate"))?;
    for (i, target) in path.poses().iter().enumerate() {
        let q = plan.joints(i).ok_or(format!("{name}: point {} uncovered", i + 1))?;
        if !robot.within_limits(&q, LimitSet::Table1) {
            return Err(format!("{name}: point {}: {q:?} outside the limits", i + 1));
        }
        let (dp, dr) = fk(robot, &q).unwrap().distance(target);
        if dp > 1e-9 || dr > 1e-9 {
            return Err(format!(
                "{name}: point {}: FK misses the pose by {dp:e} m, {dr:e} rad",
                i + 1
            ));
        }
    }
    // The generating motion is one candidate sequence: its label switches and its `jumps` (steps
    // beyond the continuity bound; the sweep's steps are far below it) bound the optimum.
    let labels: Vec<_> = path
        .poses()
        .iter()
        .zip(joints)
        .map(|(p, q)| label_of(robot, p, q))
        .collect();
    if labels.iter().any(Option::is_none) {
        return Err(format!(
            "{name}: a generating joint vector is no IK solution of its pose"
        ));
    }
    let switches = labels.windows(2).filter(|w| w[0] != w[1]).count() as f64;
    if cert.cost.primary > switches + jumps as f64 {
        return Err(format!(
            "{name}: certified cost {} above the generating motion's {switches} switches + {jumps} jumps",
            cert.cost.primary
        ));
    }
    let ps = options
        .settings(robot, path)
        .map_err(|e| format!("{name}: settings: {e}"))?;
    let traj = trajectory::from_plan(robot, LimitSet::Table1, path, &plan, &ps, &Settings::default())
        .map_err(|e| format!("{name}: trajectory: {e}"))?;
    let s = traj.summary();
    if Some(s.reconfigurations.len()) != plan.metrics.reconfigurations {
        return Err(format!(
            "{name}: {} reconfigurations executed, the plan counts {:?}",
            s.reconfigurations.len(),
            plan.metrics.reconfigurations
        ));
    }
    if !s.verified.ok {
        return Err(format!(
            "{name}: the trajectory fails a check (reconfigurations at {:?}): {:?}",
            s.reconfigurations.iter().map(|r| r.at).collect::<Vec<_>>(),
            s.verified.failures
        ));
    }
    let samples = traj.samples().map_err(|e| format!("{name}: samples: {e}"))?;
    if let Some(sample) = samples.iter().find(|x| !robot.within_limits(&x.q, LimitSet::Table1)) {
        return Err(format!(
            "{name}: sample at {} s outside the limits: {:?}",
            sample.time, sample.q
        ));
    }
    Ok(s.reconfigurations.len())
}

fn run_all(jump: f64, check: impl Fn(&str, usize) -> Option<String>) {
    let mut failures = Vec::new();
    for name in PRESETS {
        let robot = Robot::preset(name).unwrap();
        let joints = sweep(&robot, jump);
        let path = path_of(&robot, &joints);
        match plan_and_smooth(&robot, &path, &joints, usize::from(jump != 0.0)) {
            Ok(n) => failures.extend(check(name, n)),
            Err(e) => failures.push(e),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} presets:\n{}",
        failures.len(),
        PRESETS.len(),
        failures.join("\n")
    );
}

#[test]
fn every_preset_plans_and_smooths_a_sweep() {
    run_all(0.0, |_, _| None);
}

#[test]
fn every_preset_smooths_a_reconfiguration() {
    // joint 1 jumps by half its half range (at least 1 rad for every preset's limits)
    run_all(0.5, |name, n| {
        (n == 0).then(|| format!("{name}: the jump is no reconfiguration"))
    });
}
