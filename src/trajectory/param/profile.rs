//! The time profile `s(t)` of a timed path, and the conservative closed-form profile.

use super::settings::{LimitRatios, ParamStatus, TrackingLimits};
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
    /// Piecewise on the grid.
    Grid(GridProfile),
}

/// `s(t)` piecewise over grid intervals: interval `i` starts at `s[i]` at time `t[i]` with speed
/// `sd[i]` and moves as `seg[i]` says.
#[derive(Debug, Clone)]
pub(crate) struct GridProfile {
    pub s: Vec<f64>,
    pub t: Vec<f64>,
    pub sd: Vec<f64>,
    pub seg: Vec<Seg>,
}

/// The motion on one grid interval, `tau` the time since its start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Seg {
    /// Constant `sddot = u`: `s = s_i + sd_i tau + u tau^2 / 2`.
    Accel { u: f64 },
    /// `sddot = u + v (s - s_i)` (constant `d sddot / ds = v`, so `x = sdot^2` is quadratic in `s`):
    /// the linear ODE `sigma'' = u + v sigma`, solved in closed form (hyperbolic for `v > 0`,
    /// trigonometric for `v < 0`, through even/odd power series near `v tau^2 = 0`).
    Hyper { u: f64, v: f64 },
    /// From rest with constant `sdddot = sigma`: `s = sigma tau^3 / 6` (the first interval).
    Start { sigma: f64 },
    /// To rest with constant `sdddot = sigma`: `s = s_end - sigma (T - t)^3 / 6` (the last interval).
    End { sigma: f64 },
}

/// `(c, sf, cf)` with `cf = sum v^k tau^2k / (2k)!`, `sf = sum v^k tau^(2k+1) / (2k+1)!`,
/// `c = sum v^k tau^(2k+2) / (2k+2)!`: `cosh(w tau)`, `sinh(w tau) / w`, `(cosh(w tau) - 1) / w^2` for
/// `v = w^2 > 0`, their trigonometric twins for `v < 0`.
fn hyper_basis(v: f64, tau: f64) -> (f64, f64, f64) {
    let z = v * tau * tau;
    if z.abs() < 1e-3 {
        // Series to z^3: truncation below 1e-13 relative.
        let cf = 1.0 + z / 2.0 * (1.0 + z / 12.0 * (1.0 + z / 30.0));
        let sf = tau * (1.0 + z / 6.0 * (1.0 + z / 20.0 * (1.0 + z / 42.0)));
        let c = tau * tau / 2.0 * (1.0 + z / 12.0 * (1.0 + z / 30.0 * (1.0 + z / 56.0)));
        (c, sf, cf)
    } else if v > 0.0 {
        let w = v.sqrt();
        let (sh, ch) = ((w * tau).sinh(), (w * tau).cosh());
        let half = (0.5 * w * tau).sinh();
        (2.0 * half * half / v, sh / w, ch)
    } else {
        let w = (-v).sqrt();
        let (sn, cs) = (w * tau).sin_cos();
        let half = (0.5 * w * tau).sin();
        (2.0 * half * half / -v, sn / w, cs)
    }
}

impl Seg {
    /// `(sigma, sdot, sddot, sdddot)` at `tau` after the start of the interval, which starts with
    /// speed `sd0`; for [`Seg::End`], `tau` is the time left to the end and `sigma` the distance left.
    pub(crate) fn at(&self, sd0: f64, tau: f64) -> (f64, f64, f64, f64) {
        match *self {
            Seg::Accel { u } => (tau * (sd0 + 0.5 * u * tau), sd0 + u * tau, u, 0.0),
            Seg::Hyper { u, v } => {
                let (c, sf, cf) = hyper_basis(v, tau);
                let sd = u * sf + sd0 * cf;
                (u * c + sd0 * sf, sd, u * cf + sd0 * v * sf, v * sd)
            }
            Seg::Start { sigma } | Seg::End { sigma } => {
                let sign = if matches!(self, Seg::End { .. }) { -1.0 } else { 1.0 };
                (
                    sigma * tau * tau * tau / 6.0,
                    0.5 * sigma * tau * tau,
                    sign * sigma * tau,
                    sigma,
                )
            }
        }
    }
}

impl GridProfile {
    fn duration(&self) -> f64 {
        *self.t.last().expect("a grid profile has at least two points")
    }

    fn at(&self, t: f64) -> (f64, f64, f64, f64) {
        let t = t.clamp(0.0, self.duration());
        let n = self.seg.len();
        let i = self.t.partition_point(|&x| x <= t).saturating_sub(1).min(n - 1);
        if let Seg::End { .. } = self.seg[i] {
            let (ds, sd, sdd, sddd) = self.seg[i].at(0.0, self.t[i + 1] - t);
            return (self.s[i + 1] - ds, sd, sdd, sddd);
        }
        let (ds, sd, sdd, sddd) = self.seg[i].at(self.sd[i], t - self.t[i]);
        ((self.s[i] + ds).min(self.s[i + 1]), sd, sdd, sddd)
    }

    fn time_at(&self, s: f64) -> f64 {
        let n = self.seg.len();
        if s <= 0.0 {
            return 0.0;
        }
        if s >= self.s[n] {
            return self.t[n];
        }
        let i = self.s.partition_point(|&x| x <= s).saturating_sub(1).min(n - 1);
        let sigma = s - self.s[i];
        let dt = self.t[i + 1] - self.t[i];
        match self.seg[i] {
            Seg::Accel { u } => {
                let sd = self.sd[i];
                let den = sd + (sd * sd + 2.0 * u * sigma).max(0.0).sqrt();
                self.t[i] + if den > 0.0 { (2.0 * sigma / den).min(dt) } else { dt }
            }
            Seg::Start { sigma: j } => (6.0 * sigma / j).cbrt().min(dt),
            Seg::End { sigma: j } => self.t[i + 1] - (6.0 * (self.s[i + 1] - s) / j).cbrt().min(dt),
            Seg::Hyper { .. } => {
                // sigma(tau) is increasing (sdot > 0 inside a middle interval): bisection.
                let (mut lo, mut hi) = (0.0, dt);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if self.seg[i].at(self.sd[i], mid).0 < sigma {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                self.t[i] + 0.5 * (lo + hi)
            }
        }
    }
}

/// Largest `|p'|`, `|p''|`, `|p'''|` of the quintic smoothstep on `[0, 1]`.
const SMOOTH_MAX: [f64; 3] = [1.875, 5.773_502_691_896_258, 60.0];

impl Profile {
    pub(crate) fn duration(&self) -> f64 {
        match self {
            Profile::Still => 0.0,
            Profile::Smooth { duration, .. } => *duration,
            Profile::Grid(g) => g.duration(),
        }
    }

    /// `(s, sdot, sddot, sdddot)` at `t`, clamped to `[0, duration]`.
    pub(crate) fn at(&self, t: f64) -> (f64, f64, f64, f64) {
        match self {
            Profile::Grid(g) => g.at(t),
            Profile::Still => (0.0, 0.0, 0.0, 0.0),
            &Profile::Smooth { length, duration } => {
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
        match self {
            Profile::Grid(g) => g.time_at(s),
            Profile::Still => 0.0,
            &Profile::Smooth { length, duration } => {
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

/// An upper bound on the distance of the tool point from any joint axis, metres: the length of the
/// chain from the first axis to the tool point, bounded by the sum of all link lengths (DH `a` and
/// `d`, or the OPW lengths for a robot given by OPW parameters) plus the tool frame's offset.
pub(crate) fn reach_bound(robot: &Robot) -> f64 {
    let links = match robot.dh() {
        Some(dh) => dh.iter().map(|r| r.a.abs() + r.d.abs()).sum(),
        None => {
            let p = robot.opw();
            [p.a1, p.a2, p.b, p.c1, p.c2, p.c3, p.c4]
                .iter()
                .map(|v| v.abs())
                .sum::<f64>()
        }
    };
    links + robot.tool_frame().map_or(0.0, |t| t.position.norm())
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

impl GridProfile {
    /// The profile of grid values `x = sdot^2` with constant `sddot` per interval; `None` when a
    /// time is not finite (an interior interval at standstill).
    pub(crate) fn from_linear(s: &[f64], x: &[f64]) -> Option<GridProfile> {
        let n = s.len() - 1;
        let sd: Vec<f64> = x.iter().map(|&v| v.max(0.0).sqrt()).collect();
        let mut t = Vec::with_capacity(n + 1);
        t.push(0.0);
        let mut seg = Vec::with_capacity(n);
        for i in 0..n {
            let h = s[i + 1] - s[i];
            let dt = 2.0 * h / (sd[i] + sd[i + 1]);
            if !dt.is_finite() {
                return None;
            }
            t.push(t[i] + dt);
            seg.push(Seg::Accel {
                u: (x[i + 1] - x[i]) / (2.0 * h),
            });
        }
        Some(GridProfile {
            s: s.to_vec(),
            t,
            sd,
            seg,
        })
    }
}

/// The time for which `Seg::Hyper { u, v }` starting at speed `sd0` covers `length`, and whether
/// `sdot` stays positive inside; `None` when it does not.
fn hyper_duration(u: f64, v: f64, sd0: f64, sd1: f64, length: f64) -> Option<f64> {
    let x0 = sd0 * sd0;
    // x(sigma) = x0 + 2 u sigma + v sigma^2 must stay positive on [0, length].
    if v > 0.0 && u < 0.0 && -u / v < length && x0 - u * u / v <= 0.0 {
        return None;
    }
    if sd0 + sd1 <= 0.0 {
        return None;
    }
    let seg = Seg::Hyper { u, v };
    let mut tau = 2.0 * length / (sd0 + sd1);
    for _ in 0..20 {
        let (sigma, sd, _, _) = seg.at(sd0, tau);
        if sd <= 0.0 {
            return None;
        }
        let step = (sigma - length) / sd;
        tau -= step;
        if step.abs() <= 1e-15 * tau {
            break;
        }
    }
    (tau.is_finite() && tau > 0.0).then_some(tau)
}

impl GridProfile {
    /// The jerk stage's profile: start piece, middle intervals of constant `d sddot / ds`, end piece.
    pub(crate) fn from_jerk(s: &[f64], sol: &super::jerk::JerkSolution) -> Option<GridProfile> {
        let n = s.len() - 1;
        let sd: Vec<f64> = sol.x.iter().map(|&v| v.max(0.0).sqrt()).collect();
        let mut t = Vec::with_capacity(n + 1);
        let mut seg = Vec::with_capacity(n);
        t.push(0.0);
        for i in 0..n {
            let h = s[i + 1] - s[i];
            let (piece, dt) = if i == 0 {
                (
                    Seg::Start { sigma: sol.sigma_start },
                    (6.0 * h / sol.sigma_start).cbrt(),
                )
            } else if i == n - 1 {
                (Seg::End { sigma: sol.sigma_end }, (6.0 * h / sol.sigma_end).cbrt())
            } else {
                let (u, v) = (sol.u[i], (sol.u[i + 1] - sol.u[i]) / h);
                (Seg::Hyper { u, v }, hyper_duration(u, v, sd[i], sd[i + 1], h)?)
            };
            if !(dt.is_finite() && dt > 0.0) {
                return None;
            }
            t.push(t[i] + dt);
            seg.push(piece);
        }
        Some(GridProfile {
            s: s.to_vec(),
            t,
            sd,
            seg,
        })
    }
}
