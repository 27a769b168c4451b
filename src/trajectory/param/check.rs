//! The continuous-time check: bounds of every constraint between grid points, in closed form.
//!
//! On grid interval `i`, with `w = (s - s_i) / Δ_i` in `[0, 1]`, the path's `q'`, `q''`, `q'''` are
//! polynomials of degree 2, 1, 0 in `w` (the interval lies in one knot interval of the cubic spline)
//! and the profile's `x = sdot^2` is linear (constant `sddot`) or quadratic (constant `d sddot / ds`)
//! in `w`. So joint velocity squared, acceleration and jerk squared are polynomials in `w`, and so is
//! the tool speed squared once `|J_p q'|^2` is replaced by its quadratic interpolant through the
//! interval's ends and midpoint (exact to third order in the grid step). A polynomial on `[0, 1]`
//! lies within the range of its Bernstein coefficients, which converge to its values quadratically
//! in the step: the bound is rigorous (tool speed: to third order) and tight to `O(Δ^2)`.

// Per-joint loops index several arrays by the joint number, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use super::grid::Grid;
use super::settings::TrackingLimits;

/// Halvings of an interval's Bernstein bound where it exceeds a limit (its error then shrinks by
/// `4^REFINE`).
const REFINE: u32 = 3;

/// Ratios |value| / limit bounded on one grid interval (the largest over the joints), and per joint.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct IntervalRatios {
    /// Per joint, velocity.
    pub vel: [f64; 6],
    /// Per joint, acceleration.
    pub acc: [f64; 6],
    /// Per joint, jerk (zero when not limited).
    pub jerk: [f64; 6],
    /// Tool speed / cap (zero when not capped).
    pub tool: f64,
    /// Tool speed, m/s.
    pub tool_speed: f64,
}

impl IntervalRatios {
    pub fn max_vel(&self) -> f64 {
        self.vel.iter().fold(0.0, |a, &b| a.max(b))
    }
    pub fn max_acc(&self) -> f64 {
        self.acc.iter().fold(0.0, |a, &b| a.max(b))
    }
    pub fn max_jerk(&self) -> f64 {
        self.jerk.iter().fold(0.0, |a, &b| a.max(b))
    }
}

/// The largest Bernstein coefficient of `c` on `[0, 1]`, refined where it exceeds `limit`: the
/// coefficients are split at `1/2` (de Casteljau) up to `depth` times, each split bringing them
/// four times closer to the polynomial. An upper bound of the polynomial's maximum; exact at the
/// ends of the interval.
pub(crate) fn bernstein_max(c: &[f64], limit: f64, depth: u32) -> f64 {
    let n = c.len() - 1;
    let mut b = [0.0; 7];
    for k in 0..=n {
        for i in 0..=k {
            b[k] += BINOMIAL[k][i] / BINOMIAL[n][i] * c[i];
        }
    }
    refine(&b[..=n], limit, depth)
}

fn refine(b: &[f64], limit: f64, depth: u32) -> f64 {
    let hi = b.iter().fold(f64::NEG_INFINITY, |a, &x| a.max(x));
    if hi <= limit || depth == 0 {
        return hi;
    }
    let n = b.len() - 1;
    // de Casteljau at 1/2: left[k] = first entry of row k, right[k] = last entry of row n - k.
    let mut row = [0.0; 7];
    row[..=n].copy_from_slice(b);
    let (mut left, mut right) = ([0.0; 7], [0.0; 7]);
    left[0] = row[0];
    right[n] = row[n];
    for k in 1..=n {
        for i in 0..=n - k {
            row[i] = 0.5 * (row[i] + row[i + 1]);
        }
        left[k] = row[0];
        right[n - k] = row[n - k];
    }
    refine(&left[..=n], limit, depth - 1).max(refine(&right[..=n], limit, depth - 1))
}

/// Power-basis coefficients multiplied: `(a * b)[k] = sum a[i] b[k - i]`.
pub(crate) fn mul<const A: usize, const B: usize, const C: usize>(a: &[f64; A], b: &[f64; B]) -> [f64; C] {
    let mut c = [0.0; C];
    for (i, ai) in a.iter().enumerate() {
        for (k, bk) in b.iter().enumerate() {
            c[i + k] += ai * bk;
        }
    }
    c
}

const BINOMIAL: [[f64; 7]; 7] = [
    [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0, 2.0, 1.0, 0.0, 0.0, 0.0, 0.0],
    [1.0, 3.0, 3.0, 1.0, 0.0, 0.0, 0.0],
    [1.0, 4.0, 6.0, 4.0, 1.0, 0.0, 0.0],
    [1.0, 5.0, 10.0, 10.0, 5.0, 1.0, 0.0],
    [1.0, 6.0, 15.0, 20.0, 15.0, 6.0, 1.0],
];

/// `(min, max)` of the Bernstein coefficients of the polynomial with power coefficients `c` (degree
/// `c.len() - 1 <= 6`) on `[0, 1]`: the polynomial's range lies inside.
pub(crate) fn bernstein_range(c: &[f64]) -> (f64, f64) {
    let n = c.len() - 1;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..=n {
        let mut b = 0.0;
        for i in 0..=k {
            b += BINOMIAL[k][i] / BINOMIAL[n][i] * c[i];
        }
        lo = lo.min(b);
        hi = hi.max(b);
    }
    (lo, hi)
}

/// `q'(w)`, `q''(w)`, `q'''` of joint `j` on grid interval `i` as power coefficients in `w`.
pub(crate) fn path_polys(grid: &Grid, i: usize, j: usize) -> ([f64; 3], [f64; 2], f64) {
    let h = grid.step(i);
    let (d1, d2, d3) = (grid.d1[i][j], grid.d2[i][j], grid.d3[i][j]);
    ([d1, h * d2, 0.5 * h * h * d3], [d2, h * d3], d3)
}

/// `|dp/ds|^2` on grid interval `i` as the quadratic through its values at `w = 0, 1/2, 1`.
fn tool_poly(grid: &Grid, i: usize) -> Option<[f64; 3]> {
    let tool = grid.tool.as_ref()?;
    let (f0, fm, f1) = (tool.at[i].powi(2), tool.mid[i].powi(2), tool.at[i + 1].powi(2));
    Some([f0, -3.0 * f0 + 4.0 * fm - f1, 2.0 * f0 - 4.0 * fm + 2.0 * f1])
}

/// Bounds on interval `i` for the profile `x(w) = xw[0] + xw[1] w + xw[2] w^2`,
/// `sddot(w) = uw[0] + uw[1] w` and constant `d sddot / ds = v` (all in `w`, the caller scales).
pub(crate) fn interval(
    grid: &Grid,
    limits: &TrackingLimits,
    i: usize,
    xw: [f64; 3],
    uw: [f64; 2],
    v: f64,
) -> IntervalRatios {
    let mut r = IntervalRatios::default();
    let xmax = bernstein_range(&xw).1.max(0.0);
    for j in 0..6 {
        let (d1, d2, d3) = path_polys(grid, i, j);
        // Velocity^2 = q'^2 x, first against the cheap bound max|q'|^2 max x.
        let (lo, hi) = bernstein_range(&d1);
        let q1max = lo.abs().max(hi.abs());
        let vlim2 = limits.velocity[j] * limits.velocity[j];
        let mut v2 = q1max * q1max * xmax;
        if v2 > 0.25 * vlim2 {
            let sq: [f64; 5] = mul(&d1, &d1);
            v2 = bernstein_max(&mul::<5, 3, 7>(&sq, &xw), vlim2, REFINE);
        }
        r.vel[j] = v2.max(0.0).sqrt() / limits.velocity[j];
        // Acceleration = q' sddot + q'' x.
        let a: [f64; 4] = mul(&d1, &uw);
        let b: [f64; 4] = mul(&d2, &xw);
        let acc = [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]];
        let al = limits.acceleration[j];
        let hi = bernstein_max(&acc, al, REFINE);
        let lo = bernstein_max(&acc.map(|c| -c), al, REFINE);
        r.acc[j] = lo.max(hi) / al;
        // Jerk = sqrt(x) (q''' x + 3 q'' sddot + q' v).
        if let Some(jl) = limits.jerk {
            let c: [f64; 3] = mul(&d2, &uw);
            let p = [
                d3 * xw[0] + 3.0 * c[0] + d1[0] * v,
                d3 * xw[1] + 3.0 * c[1] + d1[1] * v,
                d3 * xw[2] + 3.0 * c[2] + d1[2] * v,
            ];
            let p2: [f64; 5] = mul(&p, &p);
            let j2 = bernstein_max(&mul::<5, 3, 7>(&p2, &xw), jl[j] * jl[j], REFINE);
            r.jerk[j] = j2.max(0.0).sqrt() / jl[j];
        }
    }
    if let (Some(vt), Some(f2)) = (limits.tool_speed, tool_poly(grid, i)) {
        let s2 = bernstein_max(&mul::<3, 3, 5>(&f2, &xw), vt * vt, REFINE);
        r.tool_speed = s2.max(0.0).sqrt();
        r.tool = r.tool_speed / vt;
    }
    r
}

/// Bounds on every interval of a velocity + acceleration profile (`x` linear on each interval).
pub(crate) fn linear_profile(grid: &Grid, limits: &TrackingLimits, x: &[f64]) -> Vec<IntervalRatios> {
    (0..grid.intervals())
        .map(|i| {
            let h = grid.step(i);
            let dx = x[i + 1] - x[i];
            interval(grid, limits, i, [x[i], dx, 0.0], [dx / (2.0 * h), 0.0], 0.0)
        })
        .collect()
}
