//! TOPP-RA on the grid (Pham and Pham, IEEE T-RO 2018): velocity, acceleration and tool speed.
//!
//! State `x_i = sdot^2` at grid point `i`, control `u_i = sddot` constant on grid interval `i`, so
//! `x_{i+1} = x_i + 2 Δ_i u_i` and `x` is linear in `s` between grid points. Stage `i` constrains
//! `(x_i, u_i)` by
//!
//! - velocity and tool speed at `s_i` (`x_i <= xcap_i`) and at the interval's midpoint, where
//!   `x = x_i + Δ_i u_i` (`x_i + Δ_i u_i <= xcap_mid_i`): between grid points the speed follows the
//!   path's curvature, and the midpoint holds it to third order;
//! - acceleration at both ends and the midpoint of the interval with the interval's `u_i`:
//!   `|q'_i u + q''_i x_i| <= a`, `|q'_{i+1} u + q''_{i+1} x_{i+1}| <= a` (so the acceleration holds
//!   on both sides of every grid point, where `u` jumps) and the same at the midpoint (`q''` is
//!   linear on the interval, so its midpoint value is the mean of the ends');
//! - the transition into the next stage's controllable set, `0 <= x_i + 2 Δ_i u_i <= hi_{i+1}`.
//!
//! **Backward pass** (controllable sets): `K_n = {0}` (rest at the end) and `K_i = [0, hi_i]`, where
//! `hi_i` is the largest `x` for which the interval of admissible `u` is non-empty. Every constraint
//! is `lower_k(x) <= u` or `u <= upper_m(x)` with affine `lower_k`, `upper_m`, so the admissible `x`
//! are those with `max_k lower_k(x) <= min_m upper_m(x)`: the difference is concave and piecewise
//! linear, non-negative at `x = 0` (standing still is admissible), and its largest root is found
//! exactly in closed form by walking its pieces (at `x`, the root of the active pair's difference;
//! a few steps, each over the stage's 39 lines; no LP solver).
//! **Forward pass** (greedy): `x_0 = 0` (rest at the start), `u_i` the largest admissible control
//! that keeps `x_{i+1}` in `K_{i+1}`. By the paper's Theorem 2 the greedy profile is time-optimal for
//! this discretised problem when the largest next state `x + 2 Δ u_max(x)` grows with `x`. Here the
//! acceleration is also imposed at the midpoint and the far end of the interval, whose upper bounds
//! `u <= gamma + delta x` have slopes `delta` of order `-q''/q'`; where `1 + 2 Δ delta < 0` (a grid
//! coarse against the path's curvature: tens of intervals over a curved path) the greedy choice can
//! be far from optimal, down to near standstill at a grid point. The default grids (about 1000
//! intervals, or one per knot interval on longer paths) keep `Δ` small enough on every tested path.

// Per-joint loops index several arrays by the joint number, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use super::grid::Grid;
use super::settings::TrackingLimits;
use crate::tol;

/// Per grid point, the fraction of each limit the grid problem may use (`1 - margin`, lowered where
/// the continuous-time check tightened).
#[derive(Debug, Clone)]
pub(crate) struct Scales {
    /// Velocity and tool speed.
    pub vel: Vec<f64>,
    /// Acceleration.
    pub acc: Vec<f64>,
}

/// The velocity and tool-speed cap on `x = sdot^2` for `q'` = `d1` and `|dp/ds|` = `tool`.
fn cap_for(d1: &[f64; 6], tool: Option<f64>, limits: &TrackingLimits, scale: f64) -> f64 {
    let mut cap = tol::PARAM_MAX_SDOT * tol::PARAM_MAX_SDOT;
    for j in 0..6 {
        let d = d1[j].abs();
        if d > 0.0 {
            let r = scale * limits.velocity[j] / d;
            cap = cap.min(r * r);
        }
    }
    if let (Some(vt), Some(f)) = (limits.tool_speed, tool) {
        if f > 0.0 {
            let r = scale * vt / f;
            cap = cap.min(r * r);
        }
    }
    cap
}

/// The velocity and tool-speed caps on `x = sdot^2` at every grid point and every interval midpoint.
pub(crate) fn velocity_caps(grid: &Grid, limits: &TrackingLimits, scale: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let tool_at = |i: usize| grid.tool.as_ref().map(|t| t.at[i]);
    let tool_mid = |i: usize| grid.tool.as_ref().map(|t| t.mid[i]);
    let at = (0..grid.s.len())
        .map(|i| cap_for(&grid.d1[i], tool_at(i), limits, scale[i]))
        .collect();
    let mid = (0..grid.intervals())
        .map(|i| cap_for(&grid.d1_mid[i], tool_mid(i), limits, scale[i].min(scale[i + 1])))
        .collect();
    (at, mid)
}

/// The affine bounds `u >= alpha + beta x` and `u <= gamma + delta x` of one stage except the
/// transition into the next controllable set, and the cap on `x` (velocity, tool speed, joints that
/// stand still at a grid point).
#[derive(Debug, Clone, Copy)]
struct Stage {
    lower: [(f64, f64); 19],
    upper: [(f64, f64); 19],
    nl: usize,
    nu: usize,
    xcap: f64,
}

fn stage(grid: &Grid, limits: &TrackingLimits, scales: &Scales, caps: (&[f64], &[f64]), i: usize) -> Stage {
    let h = grid.step(i);
    let mut st = Stage {
        lower: [(0.0, 0.0); 19],
        upper: [(0.0, 0.0); 19],
        nl: 0,
        nu: 0,
        xcap: caps.0[i],
    };
    for at in 0..3 {
        for j in 0..6 {
            // At s_i (x), at the midpoint (x + h u) and at s_{i+1} (x + 2 h u): the u coefficient
            // gains h q'' per half interval.
            let (d1, b, scale) = match at {
                0 => (grid.d1[i][j], grid.d2[i][j], scales.acc[i]),
                1 => (
                    grid.d1_mid[i][j],
                    0.5 * (grid.d2[i][j] + grid.d2[i + 1][j]),
                    scales.acc[i].min(scales.acc[i + 1]),
                ),
                _ => (grid.d1[i + 1][j], grid.d2[i + 1][j], scales.acc[i + 1]),
            };
            let a = d1 + at as f64 * h * b;
            let lim = scale * limits.acceleration[j];
            if a.abs() > tol::PARAM_STILL_JOINT {
                let slope = -b / a;
                st.lower[st.nl] = (-lim / a.abs(), slope);
                st.upper[st.nu] = (lim / a.abs(), slope);
                st.nl += 1;
                st.nu += 1;
            } else if b != 0.0 {
                st.xcap = st.xcap.min(lim / b.abs());
            }
        }
    }
    // Speed at the midpoint: x + h u <= cap_mid; and x_{i+1} >= 0.
    st.upper[st.nu] = (caps.1[i] / h, -1.0 / h);
    st.nu += 1;
    st.lower[st.nl] = (0.0, -1.0 / (2.0 * h));
    st.nl += 1;
    st
}

/// The largest `x` in `[0, cap]` with `max lower(x) <= min upper(x)` (both non-empty).
fn largest_x(lower: &[(f64, f64)], upper: &[(f64, f64)], cap: f64) -> f64 {
    let mut x = cap;
    for _ in 0..lower.len() * upper.len() {
        let (mut lmax, mut lk) = (f64::NEG_INFINITY, 0);
        for (k, &(a, b)) in lower.iter().enumerate() {
            let y = a + b * x;
            if y > lmax {
                (lmax, lk) = (y, k);
            }
        }
        let (mut umin, mut um) = (f64::INFINITY, 0);
        for (m, &(c, d)) in upper.iter().enumerate() {
            let y = c + d * x;
            if y < umin {
                (umin, um) = (y, m);
            }
        }
        if lmax <= umin {
            return x;
        }
        // The active pair's difference is a line above the concave difference and equal to it at
        // x: its root is at or above the largest root, and below x.
        let ((a, b), (c, d)) = (lower[lk], upper[um]);
        let den = b - d;
        if den.is_nan() || den <= 0.0 {
            return 0.0;
        }
        let next = ((c - a) / den).max(0.0);
        if next.is_nan() || next >= x {
            return next.min(x);
        }
        x = next;
    }
    x
}

/// The grid profile: `x` at every grid point (`x_0 = x_n = 0`).
pub(crate) fn solve(grid: &Grid, limits: &TrackingLimits, scales: &Scales) -> Vec<f64> {
    let n = grid.intervals();
    let (at, mid) = velocity_caps(grid, limits, &scales.vel);
    let stages: Vec<Stage> = (0..n).map(|i| stage(grid, limits, scales, (&at, &mid), i)).collect();
    // Backward pass: hi[i] = the top of the controllable set K_i.
    let mut hi = vec![0.0; n + 1];
    let mut upper = [(0.0, 0.0); 20];
    for i in (0..n).rev() {
        let st = &stages[i];
        let h = grid.step(i);
        upper[..st.nu].copy_from_slice(&st.upper[..st.nu]);
        upper[st.nu] = (hi[i + 1] / (2.0 * h), -1.0 / (2.0 * h));
        hi[i] = largest_x(&st.lower[..st.nl], &upper[..st.nu + 1], st.xcap);
    }
    // Forward pass: the largest admissible control at each stage.
    let mut x = vec![0.0; n + 1];
    for i in 0..n {
        let st = &stages[i];
        let h = grid.step(i);
        let xi = x[i];
        let mut u = (hi[i + 1] - xi) / (2.0 * h);
        for &(gamma, delta) in &st.upper[..st.nu] {
            u = u.min(gamma + delta * xi);
        }
        x[i + 1] = (xi + 2.0 * h * u).clamp(0.0, hi[i + 1]);
    }
    x[n] = 0.0;
    x
}
