//! Verification of a trajectory on every output sample.
//!
//! Every check runs on the samples a controller gets ([`super::sample::uniform`]), not on the
//! pieces' own certificates, and each rate is checked twice: on the sampled columns (`qd`, `qdd`)
//! and on finite differences of the sampled values, since users differentiate the CSV.
//!
//! - **Velocity**: `|qd_i| <= v_i` per sample; the first divided difference of `q` per step.
//! - **Acceleration**: `|qdd_i| <= a_i`; `2 q[t0,t1,t2]` (twice the second divided difference of
//!   `q`) and the first divided difference of `qd`.
//! - **Jerk** (where the robot has jerk limits): `6 q[t0..t3]` and the first divided difference of
//!   `qdd`. By the mean-value theorem for divided differences, `k! f[t0..tk]` equals `f^(k)` at
//!   some time inside the stencil, so a trajectory within its limits everywhere passes these
//!   checks at any sample spacing (the last step may be shorter); the comparison allows the
//!   stencil's rounding error (values rounded to [`tol::FD_ROUNDING`] relative).
//! - **Tool speed** on tracking samples: `|J_p(q) qd|` (the linear rows of the Jacobian) and the
//!   chord speed `|p(t_k+1) - p(t_k)| / (t_k+1 - t_k)` between consecutive samples of one tracking
//!   segment, against the speed cap.
//! - **Tool deviation** on tracking samples, by true FK: the distance of the tool point from the
//!   path's polyline and the rotation angle from its slerp arc, measured on the piece of the
//!   Cartesian path the sample is on (the waypoint interval of its path parameter) and its two
//!   neighbours (`trajectory::path::segment_deviation`), against the deviation bound.
//! - **Joint position limits** of the limit set on every sample.
//! - **Rest** at the first and last sample: velocity 0 and, when jerk is limited, acceleration 0.
//!
//! Rates pass within the relative slack [`tol::TRAJECTORY_RATE_SLACK`], positions within
//! [`tol::TRAJECTORY_POSITION_SLACK`], deviations within the bound plus [`tol::FK_POSITION`] /
//! [`tol::FK_ROTATION`], rest within [`tol::TRAJECTORY_REST`].

use super::joint_trajectory::Trajectory;
use super::path::DeviationBound;
use super::sample::Sample;
use super::summary::{Check, Failure, SegmentId, Verified};
use super::tool::tool_pose_and_speed;
use crate::error::Result;
use crate::motion_time::RateLimits;
use crate::robot::JointLimit;
use crate::tol;

/// The bounds the samples are checked against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Joint rate limits.
    pub rates: RateLimits,
    /// Joint position limits.
    pub position: [JointLimit; 6],
    /// Tool-speed cap on tracking samples, m/s.
    pub tool_speed: f64,
    /// Tool-deviation bound on tracking samples.
    pub deviation: DeviationBound,
}

/// A divided difference with the bound of its rounding error.
#[derive(Debug, Clone, Copy)]
struct Dd {
    value: f64,
    error: f64,
}

fn rounding(v: f64) -> f64 {
    tol::FD_ROUNDING * v.abs().max(1.0)
}

/// First divided difference of `(t, v)` pairs `a`, `b`.
fn dd1(ta: f64, va: Dd, tb: f64, vb: Dd) -> Dd {
    let dt = tb - ta;
    Dd {
        value: (vb.value - va.value) / dt,
        error: (va.error + vb.error) / dt,
    }
}

/// The worst value of one quantity per joint, and where.
#[derive(Debug, Clone, Copy, Default)]
struct Worst {
    ratio: [f64; 6],
    /// (ratio, joint, time, value, limit, what) of the largest ratio beyond the slack.
    excess: Option<(f64, usize, f64, f64, f64, &'static str)>,
}

impl Worst {
    /// Records `|value|` (its rounding allowance `error`) against `limit` for joint `i` at `time`.
    fn see(&mut self, i: usize, time: f64, value: f64, error: f64, limit: f64, what: &'static str) {
        let r = value.abs() / limit;
        if r > self.ratio[i] {
            self.ratio[i] = r;
        }
        let allowed = limit * (1.0 + tol::TRAJECTORY_RATE_SLACK) + error;
        if value.abs() > allowed && self.excess.map_or(true, |e| r > e.0) {
            self.excess = Some((r, i, time, value, limit, what));
        }
    }

    fn failure(&self, check: Check, unit: &str) -> Option<Failure> {
        self.excess.map(|(r, i, t, v, l, what)| Failure {
            check,
            message: format!(
                "joint {} at t = {t:.6} s: {what} {:.6} {unit} exceeds the limit {l:.6} {unit} ({r:.4}x)",
                i + 1,
                v.abs()
            ),
        })
    }
}

/// Verifies `samples` of `trajectory` against `bounds` (see the module docs).
///
/// # Errors
/// [`crate::Error::NonFinite`] if a sample holds a NaN joint value (FK refuses it).
///
/// # Complexity
/// `O(samples)`: one FK and one Jacobian per tracking sample.
///
/// # Example
/// See [`super::build`], which verifies the trajectory it builds on its own samples.
pub fn verify(trajectory: &Trajectory, samples: &[Sample], bounds: &Bounds) -> Result<Verified> {
    let rates = &bounds.rates;
    let mut vel = Worst::default();
    let mut acc = Worst::default();
    let mut jerk = Worst::default();
    let mut max_abs_jerk = [0.0f64; 6];
    let n = samples.len();
    let t = |k: usize| samples[k].time;
    let exact = |v: f64| Dd {
        value: v,
        error: rounding(v),
    };
    for k in 0..n {
        let s = &samples[k];
        for i in 0..6 {
            vel.see(i, s.time, s.qd[i], 0.0, rates.velocity[i], "velocity (qd column)");
            acc.see(
                i,
                s.time,
                s.qdd[i],
                0.0,
                rates.acceleration[i],
                "acceleration (qdd column)",
            );
            if k + 1 < n {
                let s1 = &samples[k + 1];
                let (t0, t1) = (t(k), t(k + 1));
                let v = dd1(t0, exact(s.q[i]), t1, exact(s1.q[i]));
                vel.see(
                    i,
                    t0,
                    v.value,
                    v.error,
                    rates.velocity[i],
                    "velocity (differences of q)",
                );
                let a = dd1(t0, exact(s.qd[i]), t1, exact(s1.qd[i]));
                acc.see(
                    i,
                    t0,
                    a.value,
                    a.error,
                    rates.acceleration[i],
                    "acceleration (differences of qd)",
                );
                let j = dd1(t0, exact(s.qdd[i]), t1, exact(s1.qdd[i]));
                max_abs_jerk[i] = max_abs_jerk[i].max(j.value.abs());
                if let Some(jl) = &rates.jerk {
                    jerk.see(i, t0, j.value, j.error, jl[i], "jerk (differences of qdd)");
                }
            }
            if k + 2 < n {
                let (t0, t1, t2) = (t(k), t(k + 1), t(k + 2));
                let d01 = dd1(t0, exact(samples[k].q[i]), t1, exact(samples[k + 1].q[i]));
                let d12 = dd1(t1, exact(samples[k + 1].q[i]), t2, exact(samples[k + 2].q[i]));
                let d2 = dd1(t0, d01, t2, d12);
                acc.see(
                    i,
                    t0,
                    2.0 * d2.value,
                    2.0 * d2.error,
                    rates.acceleration[i],
                    "acceleration (second differences of q)",
                );
                if k + 3 < n {
                    let t3 = t(k + 3);
                    let d23 = dd1(t2, exact(samples[k + 2].q[i]), t3, exact(samples[k + 3].q[i]));
                    let d3 = dd1(t0, d2, t3, dd1(t1, d12, t3, d23));
                    max_abs_jerk[i] = max_abs_jerk[i].max(6.0 * d3.value.abs());
                    if let Some(jl) = &rates.jerk {
                        jerk.see(
                            i,
                            t0,
                            6.0 * d3.value,
                            6.0 * d3.error,
                            jl[i],
                            "jerk (third differences of q)",
                        );
                    }
                }
            }
        }
    }

    // Positions, tool speed and deviation.
    let mut failures = Vec::new();
    let mut position_excess = 0.0f64;
    let mut position_worst: Option<(f64, usize, f64, f64)> = None;
    let mut max_tool_speed = 0.0f64;
    let mut speed_worst: Option<(f64, f64, &str)> = None;
    let (mut dev_p, mut dev_r) = (0.0f64, 0.0f64);
    let (mut dev_p_at, mut dev_r_at) = (0.0, 0.0);
    let mut prev_tool: Option<(SegmentId, f64, nalgebra::Vector3<f64>)> = None;
    let cap = bounds.tool_speed * (1.0 + tol::TRAJECTORY_RATE_SLACK);
    for s in samples {
        for i in 0..6 {
            let l = &bounds.position[i];
            let excess = (l.min - s.q[i]).max(s.q[i] - l.max).max(0.0);
            if excess > position_excess {
                position_excess = excess;
                position_worst = Some((excess, i, s.time, s.q[i]));
            }
        }
        if !(s.segment.is_tracking() || s.segment.is_end() && trajectory.tracks_at(s.time)) {
            prev_tool = None;
            continue;
        }
        let (pose, speed) = tool_pose_and_speed(trajectory.robot(), &s.q, &s.qd)?;
        max_tool_speed = max_tool_speed.max(speed);
        if speed > cap && speed_worst.map_or(true, |w| speed > w.0) {
            speed_worst = Some((speed, s.time, "Jacobian"));
        }
        if let Some((seg, t0, p0)) = prev_tool {
            if seg == s.segment && s.time > t0 {
                let chord = (pose.position - p0).norm() / (s.time - t0);
                let allowed = cap + 2.0 * tol::FK_POSITION / (s.time - t0);
                max_tool_speed = max_tool_speed.max(chord);
                if chord > allowed && speed_worst.map_or(true, |w| chord > w.0) {
                    speed_worst = Some((chord, t0, "chord"));
                }
            }
        }
        prev_tool = Some((s.segment, s.time, pose.position));
        if let Some((dp, dr)) = trajectory.path_deviation(s.time, &pose) {
            if dp > dev_p {
                dev_p = dp;
                dev_p_at = s.time;
            }
            if dr > dev_r {
                dev_r = dr;
                dev_r_at = s.time;
            }
        }
    }

    // Rest at both ends.
    let rest = |s: &Sample| {
        let still = s.qd.iter().all(|v| v.abs() <= tol::TRAJECTORY_REST);
        let settled = rates.jerk.is_none() || s.qdd.iter().all(|a| a.abs() <= tol::TRAJECTORY_REST);
        still && settled
    };
    let describe = |s: &Sample| format!("at t = {:.6} s: qd = {:?}, qdd = {:?}", s.time, s.qd, s.qdd);

    failures.extend(vel.failure(Check::Velocity, "rad/s"));
    failures.extend(acc.failure(Check::Acceleration, "rad/s^2"));
    failures.extend(jerk.failure(Check::Jerk, "rad/s^3"));
    if let Some((v, time, how)) = speed_worst {
        failures.push(Failure {
            check: Check::ToolSpeed,
            message: format!(
                "at t = {time:.6} s: tool speed {v:.6} m/s ({how}) exceeds the cap {:.6} m/s",
                bounds.tool_speed
            ),
        });
    }
    if dev_p > bounds.deviation.position + tol::FK_POSITION {
        failures.push(Failure {
            check: Check::ToolPositionDeviation,
            message: format!(
                "at t = {dev_p_at:.6} s: the tool point is {dev_p:.3e} m from the path (bound {:.3e} m)",
                bounds.deviation.position
            ),
        });
    }
    if dev_r > bounds.deviation.orientation + tol::FK_ROTATION {
        failures.push(Failure {
            check: Check::ToolOrientationDeviation,
            message: format!(
                "at t = {dev_r_at:.6} s: the tool is turned {dev_r:.3e} rad from the path (bound {:.3e} rad)",
                bounds.deviation.orientation
            ),
        });
    }
    if let Some((e, i, time, q)) = position_worst.filter(|w| w.0 > tol::TRAJECTORY_POSITION_SLACK) {
        let l = &bounds.position[i];
        failures.push(Failure {
            check: Check::PositionLimits,
            message: format!(
                "joint {} at t = {time:.6} s: {q:.6} rad is {e:.3e} rad outside [{:.6}, {:.6}]",
                i + 1,
                l.min,
                l.max
            ),
        });
    }
    if let Some(first) = samples.first() {
        if !rest(first) {
            failures.push(Failure {
                check: Check::RestAtStart,
                message: format!("not at rest {}", describe(first)),
            });
        }
    }
    if let Some(last) = samples.last() {
        if !rest(last) {
            failures.push(Failure {
                check: Check::RestAtEnd,
                message: format!("not at rest {}", describe(last)),
            });
        }
    }
    Ok(Verified {
        ok: failures.is_empty(),
        max_velocity_ratio: vel.ratio,
        max_acceleration_ratio: acc.ratio,
        max_jerk_ratio: rates.jerk.map(|_| jerk.ratio),
        max_tool_speed,
        max_tool_position_deviation_m: dev_p,
        max_tool_orientation_deviation_rad: dev_r,
        max_position_limit_excess_rad: position_excess,
        max_abs_jerk,
        samples: n,
        failures,
        ..Verified::default()
    })
}
