//! Tracking segments for the trajectory tests and the timing bench: seeded random tool paths
//! (`ikpath::path::random`) solved by IK on one branch, each joint continued by its nearest `2 pi`
//! copy, kept when every point is reachable on that branch and no joint steps more than
//! [`MAX_STEP`] between consecutive points (no reconfiguration inside).
//! Included with `#[path]` by the test files and `benches/timing.rs`.

#![allow(dead_code)] // each including target uses part of it

pub mod reference;

use ikpath::kinematics::{ik, Branch, Pose};
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::robot::{Joints, Robot};

/// The largest joint step (radians) between consecutive points of a segment.
pub const MAX_STEP: f64 = 0.5;

/// The joint vectors of `poses` on `branch`, continued across `2 pi`; `None` when a pose is out of
/// the branch's reach or a joint jumps by more than [`MAX_STEP`].
pub fn on_branch(robot: &Robot, poses: &[Pose], branch: Branch) -> Option<Vec<Joints>> {
    let tau = 2.0 * std::f64::consts::PI;
    let mut out: Vec<Joints> = Vec::with_capacity(poses.len());
    for p in poses {
        let q = ik(robot, p).ok()?.get(branch)?.q;
        let q = match out.last() {
            None => q,
            Some(prev) => {
                let q: Joints = std::array::from_fn(|j| q[j] + tau * ((prev[j] - q[j]) / tau).round());
                if q.iter().zip(prev).any(|(a, b)| (a - b).abs() > MAX_STEP) {
                    return None;
                }
                q
            }
        };
        out.push(q);
    }
    Some(out)
}

/// The maximal runs of consecutive `poses` that lie on `branch` with no joint stepping more than
/// [`MAX_STEP`] (each joint continued across `2 pi`): `(index of the first pose, joint vectors)`,
/// runs of at least 2 points only.
pub fn runs_on_branch(robot: &Robot, poses: &[Pose], branch: Branch) -> Vec<(usize, Vec<Joints>)> {
    let tau = 2.0 * std::f64::consts::PI;
    let mut runs: Vec<(usize, Vec<Joints>)> = Vec::new();
    let mut cur: Option<(usize, Vec<Joints>)> = None;
    for (i, p) in poses.iter().enumerate() {
        let q = ik(robot, p).ok().and_then(|s| s.get(branch).map(|x| x.q));
        let next = match (q, cur.as_mut()) {
            (None, _) => None,
            (Some(q), None) => Some(q),
            (Some(q), Some((_, run))) => {
                let prev = run.last().expect("runs are not empty");
                let q: Joints = std::array::from_fn(|j| q[j] + tau * ((prev[j] - q[j]) / tau).round());
                if q.iter().zip(prev).all(|(a, b)| (a - b).abs() <= MAX_STEP) {
                    run.push(q);
                    continue;
                }
                Some(q)
            }
        };
        if let Some(done) = cur.take() {
            if done.1.len() >= 2 {
                runs.push(done);
            }
        }
        cur = next.map(|q| (i, vec![q]));
    }
    if let Some(done) = cur {
        if done.1.len() >= 2 {
            runs.push(done);
        }
    }
    runs
}

/// A tracking segment of `points` points from the seeded random path family: the first seed from
/// `seed` on and the first branch (index order) that hold a whole segment. Amplitudes are scaled by
/// `scale` (1: the family's defaults), and further for short segments (by `(points - 1) / 30` below
/// 31 points), whose points would otherwise be too far apart for one branch.
pub fn segment(robot: &Robot, seed: u64, points: usize, scale: f64) -> (Vec<Pose>, Vec<Joints>) {
    let scale = scale * ((points - 1) as f64 / 30.0).min(1.0);
    for k in 0..1000 {
        let settings = RandomPathSettings {
            seed: seed + k,
            points,
            position_amplitude: 0.25 * scale,
            orientation_amplitude: 0.8 * scale,
            ..Default::default()
        };
        let path = random_path(robot, &settings).expect("valid random path settings");
        for b in Branch::ALL {
            if let Some(joints) = on_branch(robot, path.poses(), b) {
                return (path.poses().to_vec(), joints);
            }
        }
    }
    panic!("no tracking segment in 1000 seeds from {seed}")
}

use ikpath::kinematics::{fk, jacobian};
use ikpath::trajectory::segment_deviation;
use ikpath::trajectory::{TimedPath, TrackingLimits};

/// Relative slack of the dense checks: rounding only (the limits hold exactly in continuous time).
pub const SLACK: f64 = 1e-9;

/// The worst ratios |value| / limit found by [`dense_check`].
#[derive(Debug, Clone, Copy, Default)]
pub struct Found {
    pub velocity: f64,
    pub acceleration: f64,
    pub jerk: f64,
    pub tool: f64,
    /// Finite differences of q at 250 Hz: first, second, third, against velocity, acceleration, jerk.
    pub fd: [f64; 3],
    pub position_deviation: f64,
    pub orientation_deviation: f64,
}

/// Samples `timed` at `rate` Hz (plus both ends) and finite-differences `q` at 250 Hz (at most
/// 10^6 samples): every ratio
/// against `limits`, the tool speed from the Jacobian (computed here, not by `TimedPath`), and the
/// tool's deviation from the Cartesian path by FK (the sample's segment from the waypoint times).
pub fn dense_check(robot: &Robot, timed: &TimedPath, limits: &TrackingLimits, poses: &[Pose], rate: f64) -> Found {
    let mut f = Found::default();
    let d = timed.duration();
    let times = timed.waypoint_times();
    let n = (d * rate).ceil() as usize;
    for k in 0..=n {
        let t = (k as f64 / rate).min(d);
        let st = timed.state(t);
        for j in 0..6 {
            f.velocity = f.velocity.max(st.qd[j].abs() / limits.velocity[j]);
            f.acceleration = f.acceleration.max(st.qdd[j].abs() / limits.acceleration[j]);
        }
        if let Some(jl) = limits.jerk {
            let jk = timed.jerk(t);
            for j in 0..6 {
                f.jerk = f.jerk.max(jk[j].abs() / jl[j]);
            }
        }
        if let Some(vt) = limits.tool_speed {
            let jac = jacobian(robot, &st.q).unwrap();
            let v = (0..3)
                .map(|r| (0..6).map(|c| jac[(r, c)] * st.qd[c]).sum::<f64>().powi(2))
                .sum::<f64>()
                .sqrt();
            f.tool = f.tool.max(v / vt);
        }
        if poses.len() > 1 {
            let seg = times
                .partition_point(|&w| w <= t)
                .saturating_sub(1)
                .min(poses.len() - 2);
            let (dp, dr) = segment_deviation(&poses[seg], &poses[seg + 1], &fk(robot, &st.q).unwrap());
            f.position_deviation = f.position_deviation.max(dp);
            f.orientation_deviation = f.orientation_deviation.max(dr);
        }
    }
    // Finite differences of q sampled at 250 Hz (more coarsely past 10^6 samples: the differences
    // still average the derivatives over their stencil).
    let h = (1.0 / 250.0f64).max(d / 1e6);
    let m = (d / h).floor() as usize;
    let q: Vec<Joints> = (0..=m).map(|k| timed.state(k as f64 * h).q).collect();
    for k in 0..q.len() {
        for j in 0..6 {
            if k + 1 < q.len() {
                f.fd[0] = f.fd[0].max(((q[k + 1][j] - q[k][j]) / h).abs() / limits.velocity[j]);
            }
            if k + 2 < q.len() {
                let a = (q[k + 2][j] - 2.0 * q[k + 1][j] + q[k][j]) / (h * h);
                f.fd[1] = f.fd[1].max(a.abs() / limits.acceleration[j]);
            }
            if let (Some(jl), true) = (limits.jerk, k + 3 < q.len()) {
                let jk = (q[k + 3][j] - 3.0 * q[k + 2][j] + 3.0 * q[k + 1][j] - q[k][j]) / (h * h * h);
                f.fd[2] = f.fd[2].max(jk.abs() / jl[j]);
            }
        }
    }
    f
}

/// Asserts every ratio of `f` within its limit (up to [`SLACK`]) and the deviation within `bound`.
pub fn assert_within(f: &Found, bound: (f64, f64), what: &str) {
    let one = 1.0 + SLACK;
    assert!(f.velocity <= one, "{what}: velocity ratio {}", f.velocity);
    assert!(f.acceleration <= one, "{what}: acceleration ratio {}", f.acceleration);
    assert!(f.jerk <= one, "{what}: jerk ratio {}", f.jerk);
    assert!(f.tool <= one, "{what}: tool speed ratio {}", f.tool);
    // Finite differences average the derivative over their stencil: within the limit, up to the
    // rounding of q differences (1e-16 / h^k).
    assert!(
        f.fd[0] <= one && f.fd[1] <= one + 1e-9 && f.fd[2] <= one + 1e-6,
        "{what}: finite differences {:?}",
        f.fd
    );
    assert!(
        f.position_deviation <= bound.0 * one,
        "{what}: position deviation {}",
        f.position_deviation
    );
    assert!(
        f.orientation_deviation <= bound.1 * one,
        "{what}: orientation deviation {}",
        f.orientation_deviation
    );
}
