//! The time profile `s(t)` of a timed path, and the conservative closed-form profile.

use super::{LimitRatios, ParamStatus, TrackingLimits};
use crate::robot::Robot;
use crate::trajectory::path::JointPath;

/// `s(t)` of a timed path.
#[derive(Debug, Clone)]
pub(crate) enum Profile {
    /// Standing still at `s = 0` (a single-point path).
    Still,
    /// `s = length * p(t / duration)` with the quintic smoothstep `p = 10 x^3 - 15 x^4 + 6 x^5`
    /// (rest to rest with zero acceleration at both ends).
    Smooth { length: f64, duration: f64 },
}

/// Largest `|p'|`, `|p''|`, `|p'''|` of the quintic smoothstep on `[0, 1]`.
const SMOOTH_MAX: [f64; 3] = [1.875, 5.773_502_691_896_258, 60.0];

impl Profile {
    pub(crate) fn duration(&self) -> f64 {
        match self {
            Profile::Still => 0.0,
            Profile::Smooth { duration, .. } => *duration,
        }
    }

    /// `(s, sdot, sddot, sdddot)` at `t`, clamped to `[0, duration]`.
    pub(crate) fn at(&self, t: f64) -> (f64, f64, f64, f64) {
        match *self {
            Profile::Still => (0.0, 0.0, 0.0, 0.0),
            Profile::Smooth { length, duration } => {
                let x = (t / duration).clamp(0.0, 1.0);
                let p = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
                let p1 = 30.0 * x * x * (1.0 - x) * (1.0 - x);
                let p2 = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x);
                let p3 = 60.0 - 360.0 * x + 360.0 * x * x;
                (
                    length * p,
                    length * p1 / duration,
                    length * p2 / (duration * duration),
                    length * p3 / (duration * duration * duration),
                )
            }
        }
    }

    /// The time at which the profile passes `s` (clamped to the path).
    pub(crate) fn time_at(&self, s: f64) -> f64 {
        match *self {
            Profile::Still => 0.0,
            Profile::Smooth { length, duration } => {
                let target = s / length;
                if target <= 0.0 {
                    return 0.0;
                }
                if target >= 1.0 {
                    return duration;
                }
                let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if mid * mid * mid * (10.0 + mid * (-15.0 + 6.0 * mid)) < target {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                0.5 * (lo + hi) * duration
            }
        }
    }
}

/// Largest `|q'_j|`, `|q''_j|`, `|q'''_j|` over the whole path, exact (each knot interval's
/// derivatives are a quadratic, a line and a constant).
pub(crate) fn derivative_bounds(path: &JointPath) -> [[f64; 6]; 3] {
    let mut m = [[0.0_f64; 6]; 3];
    let knots = path.knots();
    for k in 0..knots.len().saturating_sub(1) {
        let h = knots[k + 1] - knots[k];
        for (j, c) in path.piece(k).iter().enumerate() {
            let d1 = |t: f64| (c[1] + t * (2.0 * c[2] + 3.0 * t * c[3])).abs();
            let mut q1 = d1(0.0).max(d1(h));
            if c[3] != 0.0 {
                let tv = -c[2] / (3.0 * c[3]);
                if tv > 0.0 && tv < h {
                    q1 = q1.max(d1(tv));
                }
            }
            m[0][j] = m[0][j].max(q1);
            m[1][j] = m[1][j].max((2.0 * c[2]).abs().max((2.0 * c[2] + 6.0 * c[3] * h).abs()));
            m[2][j] = m[2][j].max((6.0 * c[3]).abs());
        }
    }
    m
}

/// An upper bound on the distance of the tool point from any joint axis, metres: the sum of all DH
/// lengths.
pub(crate) fn reach_bound(robot: &Robot) -> f64 {
    robot.dh().iter().map(|r| r.a.abs() + r.d.abs()).sum()
}

/// The conservative profile: one quintic smoothstep in `s`, its duration the least that holds every
/// limit under the path's largest derivatives (products of suprema bound the suprema of products).
pub(crate) fn conservative(
    robot: &Robot,
    path: &JointPath,
    limits: &TrackingLimits,
) -> (Profile, ParamStatus, LimitRatios) {
    let length = path.s_end();
    if length <= 0.0 {
        let ratios = LimitRatios {
            velocity: [0.0; 6],
            acceleration: [0.0; 6],
            jerk: limits.jerk.map(|_| [0.0; 6]),
            tool_speed: 0.0,
        };
        return (Profile::Still, ParamStatus::Point, ratios);
    }
    let [q1, q2, q3] = derivative_bounds(path);
    let [c1, c2, c3] = SMOOTH_MAX;
    let l = length;
    // Per joint, the coefficient of 1/T, 1/T^2, 1/T^3 in the bounds of |qd|, |qdd|, |qddd|.
    let vel: [f64; 6] = std::array::from_fn(|j| q1[j] * c1 * l);
    let acc: [f64; 6] = std::array::from_fn(|j| q1[j] * c2 * l + q2[j] * c1 * c1 * l * l);
    let jerk: [f64; 6] =
        std::array::from_fn(|j| q1[j] * c3 * l + 3.0 * q2[j] * c1 * c2 * l * l + q3[j] * c1.powi(3) * l.powi(3));
    let tool = reach_bound(robot) * q1.iter().sum::<f64>() * c1 * l;
    let mut duration: f64 = 0.0;
    for j in 0..6 {
        duration = duration.max(vel[j] / limits.velocity[j]);
        duration = duration.max((acc[j] / limits.acceleration[j]).sqrt());
        if let Some(jl) = limits.jerk {
            duration = duration.max((jerk[j] / jl[j]).cbrt());
        }
    }
    if let Some(vt) = limits.tool_speed {
        duration = duration.max(tool / vt);
    }
    let t = duration;
    let ratios = LimitRatios {
        velocity: std::array::from_fn(|j| vel[j] / t / limits.velocity[j]),
        acceleration: std::array::from_fn(|j| acc[j] / (t * t) / limits.acceleration[j]),
        jerk: limits
            .jerk
            .map(|jl| std::array::from_fn(|j| jerk[j] / (t * t * t) / jl[j])),
        tool_speed: tool / t,
    };
    (Profile::Smooth { length, duration }, ParamStatus::Conservative, ratios)
}
