//! An independent, slow reference for the time-optimal duration of a joint path under velocity,
//! acceleration and tool-speed limits (no jerk): the classic numerical-integration method on a
//! dense uniform grid in `s`, written without any of the library's parameterisation code.
//!
//! With `x = sdot^2` and `u = sddot`, the limits at `s` are `|q'_j| sqrt(x) <= v_j`,
//! `|q'_j u + q''_j x| <= a_j` and `|J_p(q) q'| sqrt(x) <= v_tool`. The maximum velocity curve
//! `MVC(s)` is the largest `x` for which some `u` satisfies all of them: the velocity and tool
//! limits in closed form, the acceleration limits by bisection on `x` (the set of admissible `x` at
//! one `s` is an interval `[0, x_acc]`, since the constraints are convex in `(x, u)` and `x = 0`
//! admits `u = 0`). A backward pass integrates the maximum deceleration from rest at `s_end`, a
//! forward pass the maximum acceleration from rest at 0, both clamped to the MVC and the forward one
//! to the backward one (a Heun step each: predictor, then the mean of both ends' extreme `u`). The
//! duration is `sum 2 h / (sqrt(x_k) + sqrt(x_{k+1}))`, exact where `x` is linear in `s`.
//!
//! The method converges to the optimum as the grid is refined (first to second order in `h`, first
//! where the profile leaves or joins the MVC); [`reference_duration`] runs two grids, `n` and `2 n`
//! intervals, and reports the finer duration with the difference of the two as its error estimate.

use ikpath::kinematics::jacobian;
use ikpath::robot::Robot;
use ikpath::trajectory::JointPath;

/// Limits of the reference (jerk is not part of it).
#[derive(Debug, Clone, Copy)]
pub struct RefLimits {
    pub velocity: [f64; 6],
    pub acceleration: [f64; 6],
    pub tool_speed: Option<f64>,
}

/// Path data at one grid point.
struct Point {
    dq: [f64; 6],
    ddq: [f64; 6],
    mvc: f64,
}

/// The interval of `u` the acceleration limits admit at `(p, x)`, or `None` when it is empty.
fn u_range(p: &Point, lim: &RefLimits, x: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for j in 0..6 {
        let (a, b, l) = (p.dq[j], p.ddq[j] * x, lim.acceleration[j]);
        if a.abs() < 1e-14 {
            if b.abs() > l {
                return None;
            }
            continue;
        }
        let (u1, u2) = ((-l - b) / a, (l - b) / a);
        lo = lo.max(u1.min(u2));
        hi = hi.min(u1.max(u2));
    }
    (lo <= hi).then_some((lo, hi))
}

fn point(robot: &Robot, path: &JointPath, lim: &RefLimits, s: f64) -> Point {
    let e = path.eval(s);
    let mut p = Point {
        dq: e.dq,
        ddq: e.ddq,
        mvc: 1e12,
    };
    for j in 0..6 {
        if p.dq[j].abs() > 1e-14 {
            p.mvc = p.mvc.min((lim.velocity[j] / p.dq[j]).powi(2));
        }
    }
    if let Some(cap) = lim.tool_speed {
        let jac = jacobian(robot, &e.q).expect("finite joint values");
        let w: f64 = (0..3)
            .map(|r| (0..6).map(|c| jac[(r, c)] * p.dq[c]).sum::<f64>().powi(2))
            .sum::<f64>()
            .sqrt();
        if w > 1e-14 {
            p.mvc = p.mvc.min((cap / w).powi(2));
        }
    }
    if u_range(&p, lim, p.mvc).is_none() {
        let (mut lo, mut hi) = (0.0, p.mvc);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if u_range(&p, lim, mid).is_some() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        p.mvc = lo;
    }
    p
}

/// The largest admissible `u` (forward) or the smallest (backward) at `(p, x)`, `x` clamped to the MVC.
fn extreme(p: &Point, lim: &RefLimits, x: f64, forward: bool) -> f64 {
    let (lo, hi) = u_range(p, lim, x.min(p.mvc)).expect("below the MVC some u is admissible");
    if forward {
        hi
    } else {
        lo
    }
}

/// The reference duration on a uniform grid of `n` intervals.
pub fn duration_on_grid(robot: &Robot, path: &JointPath, lim: &RefLimits, n: usize) -> f64 {
    let h = path.s_end() / n as f64;
    let pts: Vec<Point> = (0..=n).map(|k| point(robot, path, lim, k as f64 * h)).collect();
    let mut xb = vec![0.0; n + 1];
    for k in (0..n).rev() {
        let x1 = xb[k + 1];
        let u1 = extreme(&pts[k + 1], lim, x1, false);
        let pred = (x1 - 2.0 * h * u1).min(pts[k].mvc).max(0.0);
        let u0 = extreme(&pts[k], lim, pred, false);
        xb[k] = (x1 - h * (u0 + u1)).min(pts[k].mvc).max(0.0);
    }
    let mut x = vec![0.0; n + 1];
    for k in 0..n {
        let x0 = x[k];
        let u0 = extreme(&pts[k], lim, x0, true);
        let pred = (x0 + 2.0 * h * u0).min(xb[k + 1]).max(0.0);
        let u1 = extreme(&pts[k + 1], lim, pred, true);
        x[k + 1] = (x0 + h * (u0 + u1)).min(xb[k + 1]).max(0.0);
    }
    x.windows(2).map(|w| 2.0 * h / (w[0].sqrt() + w[1].sqrt())).sum()
}

/// The reference on `n` and `2 n` intervals: `(duration on 2 n, |difference|)`.
pub fn reference_duration(robot: &Robot, path: &JointPath, lim: &RefLimits, n: usize) -> (f64, f64) {
    let coarse = duration_on_grid(robot, path, lim, n);
    let fine = duration_on_grid(robot, path, lim, 2 * n);
    (fine, (fine - coarse).abs())
}
