//! Verification of a smoothed trajectory from its output samples alone: finite-difference rates
//! against the robot's limits, position limits, and the tool deviation under true FK.

use crate::error::Result;
use crate::kinematics::fk;
use crate::robot::{LimitSet, Robot};
use crate::tol;
use crate::Pose;

use super::{SampleRole, SmoothSettings, Trajectory, Verified};

/// Recomputes every verified figure of `trajectory`.
///
/// Velocity is the forward difference `(q(t+1) - q(t)) / h`, acceleration the central second
/// difference over `h^2`, jerk the third difference over `h^3`: the same discretisation the
/// smoother constrains. Tool deviation is measured on tracking samples against the pose of their
/// point: FK position distance (metres) and rotation angle (radians).
///
/// # Errors
/// [`crate::Error::NonFinite`] if a sample holds a NaN joint value (FK refuses it).
///
/// # Complexity
/// `O(samples)`.
///
/// # Example
/// ```
/// use ikpath::{fk, robot::{LimitSet, Robot}};
/// use ikpath::smooth::{verify, Sample, SampleRole, SmoothSettings, Trajectory};
/// let robot = Robot::akb_irv1();
/// let q = [0.1, 0.2, -0.1, 0.0, 0.4, 0.0];
/// let pose = fk(&robot, &q).unwrap();
/// let s = |k: usize| Sample { time: k as f64, q, segment: 0, role: SampleRole::Tracking { point: k + 1 } };
/// let t = Trajectory { h: 1.0, samples: vec![s(0), s(1)] };
/// let v = verify(&robot, LimitSet::Table1, &[pose, pose], &t, &SmoothSettings::default()).unwrap();
/// assert!(v.limits_ok && v.max_abs_velocity == [0.0; 6]);
/// ```
pub fn verify(
    robot: &Robot,
    limits: LimitSet,
    poses: &[Pose],
    trajectory: &Trajectory,
    settings: &SmoothSettings,
) -> Result<Verified> {
    let h = trajectory.h;
    let q: Vec<_> = trajectory.samples.iter().map(|s| s.q).collect();
    let n = q.len();
    let mut vel = [0.0f64; 6];
    let mut acc = [0.0f64; 6];
    let mut jerk = [0.0f64; 6];
    for i in 0..6 {
        for t in 0..n.saturating_sub(1) {
            vel[i] = vel[i].max(((q[t + 1][i] - q[t][i]) / h).abs());
        }
        for t in 1..n.saturating_sub(1) {
            acc[i] = acc[i].max(((q[t + 1][i] - 2.0 * q[t][i] + q[t - 1][i]) / (h * h)).abs());
        }
        for t in 0..n.saturating_sub(3) {
            let d3 = q[t + 3][i] - 3.0 * q[t + 2][i] + 3.0 * q[t + 1][i] - q[t][i];
            jerk[i] = jerk[i].max((d3 / (h * h * h)).abs());
        }
    }
    let lim = robot.limits_for(limits);
    let mut excess = 0.0f64;
    for qt in &q {
        for i in 0..6 {
            excess = excess.max(lim[i].min - qt[i]).max(qt[i] - lim[i].max);
        }
    }
    let (mut dp, mut dr) = (0.0f64, 0.0f64);
    for s in &trajectory.samples {
        if let SampleRole::Tracking { point } = s.role {
            if let Some(target) = poses.get(point - 1) {
                let (p, r) = fk(robot, &s.q)?.distance(target);
                dp = dp.max(p);
                dr = dr.max(r);
            }
        }
    }
    let within = |m: &[f64; 6], l: Option<&[f64; 6]>| {
        l.map_or(true, |l| (0..6).all(|i| m[i] <= l[i] * (1.0 + tol::SMOOTH_RATE_SLACK)))
    };
    let velocity_ok = within(&vel, robot.max_velocity());
    let acceleration_ok = within(&acc, robot.max_acceleration());
    let position_ok = excess <= tol::SMOOTH_POSITION_SLACK;
    let margin = 1.0 + tol::SMOOTH_LINEARISATION_MARGIN;
    let tool_deviation_ok = dp <= settings.max_position_deviation * margin + tol::FK_POSITION
        && dr <= settings.max_orientation_deviation * margin + tol::FK_ROTATION;
    Ok(Verified {
        max_abs_velocity: vel,
        velocity_limit: robot.max_velocity().copied(),
        max_abs_acceleration: acc,
        acceleration_limit: robot.max_acceleration().copied(),
        max_abs_jerk: jerk,
        max_position_limit_excess: excess.max(0.0),
        max_tool_position_deviation_m: dp,
        max_tool_orientation_deviation_rad: dr,
        position_ok,
        velocity_ok,
        acceleration_ok,
        tool_deviation_ok,
        limits_ok: position_ok && velocity_ok && acceleration_ok && tool_deviation_ok,
    })
}
