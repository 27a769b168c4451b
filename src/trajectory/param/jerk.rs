//! The jerk stage: reachability over the grid with a two-dimensional state.
//!
//! With jerk limited, `sddot` must be continuous, so the state at grid point `i` is
//! `z_i = (x_i, u_i) = (sdot^2, sddot)` and the control on interval `i` is `v_i = d sddot / ds`
//! (constant there): `u_{i+1} = u_i + Δ v_i`, `x_{i+1} = x_i + 2 Δ u_i + Δ^2 v_i`, linear in
//! `(z_i, v_i)`. Joint jerk is `sqrt(x) P` with `P = q''' x + 3 q'' u + q' v`, linear in `(z, v)`; the
//! bound `|P| sqrt(x) <= J` is replaced by the linear `|P| <= J (3 xbar - x) / (2 xbar^(3/2))` about a
//! reference profile `xbar` (the previous pass, or the velocity + acceleration optimum at first):
//! since `sqrt(r) (3 - r) / 2 <= 1` for every `r = x / xbar >= 0`, with equality only at `r = 1`, it
//! implies the true bound (every solution is feasible) and is exact at `x = xbar` (the reference is
//! feasible for the next pass). The constraints of a middle interval are then linear in `(z_i, v_i)`:
//! acceleration at `s_i` and at the interval's midpoint, jerk at both ends of the interval,
//! `x_i <= cap_i` (velocity, tool speed, the velocity + acceleration optimum) and the velocity and
//! tool-speed cap at the midpoint, and `z_{i+1}` in the next controllable set.
//!
//! **Backward pass.** The controllable set `K_i` (states from which the end is reachable) is a convex
//! polygon: the projection onto `z` of a polytope in `(z, v)`, computed by eliminating `v`
//! (Fourier-Motzkin: every pair of a lower and an upper bound on `v` gives a half-plane in `z`) and
//! clipping. Polygons are simplified to at most [`tol::JERK_MAX_VERTICES`] vertices by removing
//! vertices, which only shrinks them: an inner approximation, still controllable.
//! **Forward pass.** From the start, the largest admissible `v` at each stage (the largest next `x`,
//! the most jerk towards acceleration), which keeps `z_{i+1}` in `K_{i+1}`.
//!
//! **Ends.** From rest with zero acceleration, `sddot = 0` and `x = 0` at `s = 0`, so no constant
//! `d sddot / ds` can leave the start in finite time (`x = v s^2` gives `sdot ~ s`). The first and
//! last intervals are therefore pieces of constant `sdddot = sigma` in time (`s = sigma t^3 / 6`),
//! whose end states are a segment through the origin, `z = sigma^(2/3) r`; `sigma` is bounded in
//! closed form by the path's largest derivatives on that interval.

// Per-joint loops index several arrays by the joint number, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use super::check::{bernstein_range, path_polys, IntervalRatios};
use super::eliminate::{eliminate, VBound};
use super::grid::Grid;
use super::polygon::{Half, Polygon, P2};
use super::settings::TrackingLimits;
use crate::tol;

/// Per grid point, the fraction of each limit the jerk stage may use.
#[derive(Debug, Clone)]
pub(crate) struct JerkScales {
    pub acc: Vec<f64>,
    pub jerk: Vec<f64>,
}

/// The states of a jerk-limited profile: `(x, u)` at every grid point, and the end pieces' `sigma`.
#[derive(Debug, Clone)]
pub(crate) struct JerkSolution {
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub sigma_start: f64,
    pub sigma_end: f64,
}

impl JerkSolution {
    /// `d sddot / ds` on interval `i` (a middle one).
    pub fn v(&self, grid: &Grid, i: usize) -> f64 {
        (self.u[i + 1] - self.u[i]) / grid.step(i)
    }
}

/// Bounds on an end piece (interval 0 or the last) with constant `sdddot = sigma`: over the piece
/// `sdot <= sigma t1^2 / 2`, `|sddot| <= sigma t1`, `t1 = (6 Δ / sigma)^(1/3)`, and each constraint is
/// bounded by the products of these with the path's largest `|q'|`, `|q''|`, `|q'''|` there.
pub(crate) fn piece_ratios(grid: &Grid, limits: &TrackingLimits, i: usize, sigma: f64) -> IntervalRatios {
    let mut r = IntervalRatios::default();
    if sigma <= 0.0 {
        return r;
    }
    let t1 = (6.0 * grid.step(i) / sigma).cbrt();
    let (sd, sdd) = (0.5 * sigma * t1 * t1, sigma * t1);
    for j in 0..6 {
        let (d1, d2, d3) = path_polys(grid, i, j);
        let (lo, hi) = bernstein_range(&d1);
        let q1 = lo.abs().max(hi.abs());
        let q2 = d2[0].abs().max((d2[0] + d2[1]).abs());
        let q3 = d3.abs();
        r.vel[j] = q1 * sd / limits.velocity[j];
        r.acc[j] = (q1 * sdd + q2 * sd * sd) / limits.acceleration[j];
        if let Some(jl) = limits.jerk {
            r.jerk[j] = (q1 * sigma + 3.0 * q2 * sd * sdd + q3 * sd * sd * sd) / jl[j];
        }
    }
    if let (Some(vt), Some(tool)) = (limits.tool_speed, &grid.tool) {
        let (f0, fm, f1) = (tool.at[i].powi(2), tool.mid[i].powi(2), tool.at[i + 1].powi(2));
        let f2 = bernstein_range(&[f0, -3.0 * f0 + 4.0 * fm - f1, 2.0 * f0 - 4.0 * fm + 2.0 * f1]).1;
        r.tool_speed = f2.max(0.0).sqrt() * sd;
        r.tool = r.tool_speed / vt;
    }
    r
}

/// The state `(x, u)` at the inner end of an end piece with `sigma` (`u < 0` for the last piece).
fn piece_state(grid: &Grid, i: usize, sigma: f64, last: bool) -> P2 {
    let t1 = (6.0 * grid.step(i) / sigma).cbrt();
    let (sd, sdd) = (0.5 * sigma * t1 * t1, sigma * t1);
    [sd * sd, if last { -sdd } else { sdd }]
}

/// The largest `sigma` for which the end piece on interval `i` holds every limit times the scales
/// at point `p` (its inner end).
fn piece_sigma_max(grid: &Grid, limits: &TrackingLimits, i: usize, scale: f64) -> f64 {
    let ok = |sigma: f64| {
        let r = piece_ratios(grid, limits, i, sigma);
        r.max_vel() <= scale && r.max_acc() <= scale && r.max_jerk() <= scale && r.tool <= scale
    };
    // Every bound grows with sigma: bracket, then bisect in log scale.
    let (mut lo, mut hi) = (1.0, 1.0);
    if ok(1.0) {
        while ok(hi) && hi < 1e30 {
            lo = hi;
            hi *= 16.0;
        }
    } else {
        while !ok(lo) && lo > 1e-30 {
            hi = lo;
            lo /= 16.0;
        }
        if !ok(lo) {
            return 0.0;
        }
    }
    for _ in 0..40 {
        let mid = (lo * hi).sqrt();
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The constraints of middle interval `i` that involve `v`, split into lower and upper bounds on
/// `v`, and those that do not (half-planes in `z`).
struct VRows {
    lower: Vec<VBound>,
    upper: Vec<VBound>,
    z_only: Vec<Half>,
    /// Scales of x, u and v at this stage.
    scale: [f64; 3],
}

impl VRows {
    fn new() -> VRows {
        VRows {
            lower: Vec::with_capacity(48),
            upper: Vec::with_capacity(48),
            z_only: Vec::with_capacity(8),
            scale: [1.0; 3],
        }
    }

    /// Adds `g . z + hv v <= c`.
    fn push(&mut self, g: P2, hv: f64, c: f64) {
        // Negligible in v: |hv| times v's scale (u's scale per interval) against g's terms.
        let [sx, su, sv] = self.scale;
        if hv.abs() * sv <= 1e-14 * (g[0].abs() * sx + g[1].abs() * su) {
            self.z_only.push(Half { n: g, c });
        } else {
            let b = VBound {
                kappa: c / hv,
                mu: [-g[0] / hv, -g[1] / hv],
            };
            if hv > 0.0 {
                self.upper.push(b);
            } else {
                self.lower.push(b);
            }
        }
    }

    /// The rows of middle interval `i`: jerk at both ends (linearised about `xbar`), acceleration,
    /// velocity and tool speed at the midpoint, and `z_{i+1}` in `next`. `limits` are the jerk and
    /// the acceleration limits.
    fn build(
        &mut self,
        grid: &Grid,
        limits: (&[f64; 6], &[f64; 6]),
        ctx: (&[f64], &[f64], &JerkScales),
        i: usize,
        next: &[Half],
        scale: [f64; 2],
    ) {
        let (jl, accel) = limits;
        let (xbar, mid_caps, scales) = ctx;
        self.lower.clear();
        self.upper.clear();
        self.z_only.clear();
        let h = grid.step(i);
        self.scale = [scale[0], scale[1], scale[1] / h];
        for row in next {
            let n = row.n;
            self.push([n[0], 2.0 * h * n[0] + n[1]], n[0] * h * h + n[1] * h, row.c);
        }
        // Velocity and tool speed at the midpoint, where x = x_i + h u + h^2 v / 4.
        self.push([1.0, h], 0.25 * h * h, mid_caps[i]);
        // Acceleration at the midpoint, where also u = u_i + h v / 2 (q'' is linear: the mean).
        for j in 0..6 {
            let (a, b) = (grid.d1_mid[i][j], 0.5 * (grid.d2[i][j] + grid.d2[i + 1][j]));
            let lim = scales.acc[i].min(scales.acc[i + 1]) * accel[j];
            let (g, hv) = ([b, a + h * b], 0.5 * h * a + 0.25 * h * h * b);
            self.push(g, hv, lim);
            self.push([-g[0], -g[1]], -hv, lim);
        }
        for j in 0..6 {
            let d3 = grid.d3[i][j];
            // |P| sqrt(x) <= J, with P = q''' x + 3 q'' u + q' v, holds wherever
            // |P| <= J (3 xbar - x) / (2 xbar^1.5) (tight at x = xbar): rows +-P + kappa x <= 3 J / (2 sqrt(xbar)).
            let lin = |p: usize| {
                let jp = scales.jerk[p] * jl[j];
                (jp / (2.0 * xbar[p] * xbar[p].sqrt()), 1.5 * jp / xbar[p].sqrt())
            };
            // At s_i.
            let (k0, b0) = lin(i);
            let (g0, h0) = ([d3, 3.0 * grid.d2[i][j]], grid.d1[i][j]);
            self.push([g0[0] + k0, g0[1]], h0, b0);
            self.push([-g0[0] + k0, -g0[1]], -h0, b0);
            // At s_{i+1}, through z_{i+1} = (x + 2 h u + h^2 v, u + h v).
            let (k1, b1) = lin(i + 1);
            let (d1n, d2n) = (grid.d1[i + 1][j], grid.d2[i + 1][j]);
            let (g1, h1) = ([d3, 2.0 * h * d3 + 3.0 * d2n], h * h * d3 + 3.0 * h * d2n + d1n);
            let (kx, ku, kv) = (k1, 2.0 * h * k1, h * h * k1);
            self.push([g1[0] + kx, g1[1] + ku], h1 + kv, b1);
            self.push([-g1[0] + kx, -g1[1] + ku], -h1 + kv, b1);
        }
    }
}

/// Acceleration at grid point `i` as half-planes in `z`: `|q' u + q'' x| <= a`.
fn acc_rows(grid: &Grid, limits: &TrackingLimits, scales: &JerkScales, i: usize, out: &mut Vec<Half>) {
    out.clear();
    for j in 0..6 {
        let lim = scales.acc[i] * limits.acceleration[j];
        let n = [grid.d2[i][j], grid.d1[i][j]];
        if n[0] != 0.0 || n[1] != 0.0 {
            out.push(Half { n, c: lim });
            out.push(Half {
                n: [-n[0], -n[1]],
                c: lim,
            });
        }
    }
}

/// The largest `lambda` in `[0, 1]` with `lambda * z` in every half-plane (each holds the origin).
fn along_ray(z: P2, halves: &[Half]) -> f64 {
    let mut lambda: f64 = 1.0;
    for h in halves {
        let d = h.n[0] * z[0] + h.n[1] * z[1];
        if d > 0.0 {
            lambda = lambda.min(h.c / d);
        }
    }
    lambda.max(0.0)
}

/// One pass of the jerk stage under `caps` (an upper bound on `x` at every grid point: velocity, tool
/// speed, and the velocity + acceleration optimum) with the jerk bound linearised about `xbar`
/// (positive at interior points). `None` when the controllable sets collapse (rounding) or the start
/// admits no motion.
pub(crate) fn pass(
    grid: &Grid,
    limits: &TrackingLimits,
    caps: (&[f64], &[f64]),
    xbar: &[f64],
    scales: &JerkScales,
) -> Option<JerkSolution> {
    let (caps, mid_caps) = caps;
    let jl = limits.jerk.as_ref()?;
    let n = grid.intervals();
    let mut sets: Vec<Vec<Half>> = vec![Vec::new(); n + 1];
    let mut acc = Vec::with_capacity(12);
    // K_{n-1}: the end piece's segment, inside the caps and the acceleration at s_{n-1}.
    let sigma_e_max = piece_sigma_max(grid, limits, n - 1, scales.acc[n - 1].min(scales.jerk[n - 1]));
    if sigma_e_max <= 0.0 {
        return None;
    }
    let ze = piece_state(grid, n - 1, sigma_e_max, true);
    acc_rows(grid, limits, scales, n - 1, &mut acc);
    acc.push(Half {
        n: [1.0, 0.0],
        c: caps[n - 1],
    });
    // The segment is cut where the acceleration at s_{n-1} or the cap binds: its far end `ze` is
    // then the state of sigma_e_max * lambda_e^1.5 (x scales as sigma^(2/3) along it).
    let lambda_e = along_ray(ze, &acc);
    let ze = [lambda_e * ze[0], lambda_e * ze[1]];
    Polygon::from_vertices(vec![[0.0, 0.0], ze]).halfplanes(&mut sets[n - 1], [caps[n - 1], ze[1].abs().max(1e-300)]);
    // Backward pass. The bounds on v that can bind somewhere in K_i are kept for the forward pass.
    let mut rows = VRows::new();
    let mut kept: Vec<VBound> = Vec::with_capacity(16 * n);
    let mut kept_at = vec![(0, 0); n + 1];
    for i in (1..n - 1).rev() {
        let ub = u_bound(grid, limits, caps[i], i);
        rows.build(
            grid,
            (jl, &limits.acceleration),
            (xbar, mid_caps, scales),
            i,
            &sets[i + 1],
            [caps[i], ub],
        );
        let mut poly = Polygon::rect(0.0, caps[i], -ub, ub);
        acc_rows(grid, limits, scales, i, &mut acc);
        // x stays positive inside the interval: x(sigma) = x + 2 u sigma + v sigma^2 is above its
        // chord (v < 0) or above x + 2 u sigma (v >= 0), so x_{i+1} >= 0 and x + 2 h u >= 0 suffice.
        acc.push(Half {
            n: [-1.0, -2.0 * grid.step(i)],
            c: 0.0,
        });
        // The speed cap half an interval ahead and behind, predicted to first order from the state:
        // x + h u <= cap_mid. A state on the cap must arrive and leave tangentially; without this
        // the greedy pass may bounce off a cap in alternate intervals (u flipping sign), which the
        // grid points allow but which bulges above the cap between them. It restricts a smooth
        // profile only by the second-order term h^2 |v| / 4 where it follows a concave cap.
        acc.push(Half {
            n: [1.0, grid.step(i)],
            c: mid_caps[i],
        });
        acc.push(Half {
            n: [1.0, -grid.step(i - 1)],
            c: mid_caps[i - 1],
        });
        let scale = [caps[i], ub];
        for h in acc.iter().chain(&rows.z_only) {
            poly.clip(h, scale);
        }
        // Eliminate v: trace the boundary; clip by every pair where the trace gives up.
        if !eliminate(&mut poly, &rows.lower, &rows.upper, 1e-12 * ub / grid.step(i)) {
            for lb in &rows.lower {
                for ubd in &rows.upper {
                    let h = Half {
                        n: [lb.mu[0] - ubd.mu[0], lb.mu[1] - ubd.mu[1]],
                        c: ubd.kappa - lb.kappa,
                    };
                    poly.clip(&h, scale);
                }
            }
        }
        let first = kept.len();
        kept.extend_from_slice(&rows.upper);
        kept_at[i] = (first, kept.len());
        poly.simplify(tol::JERK_MAX_VERTICES, scale);
        if poly.v.is_empty() {
            return None;
        }
        poly.halfplanes(&mut sets[i], scale);
    }
    // The start piece's segment, as far as K_1 allows.
    let sigma_s_max = piece_sigma_max(grid, limits, 0, scales.acc[1].min(scales.jerk[1]));
    if sigma_s_max <= 0.0 {
        return None;
    }
    let zs = piece_state(grid, 0, sigma_s_max, false);
    let lambda = along_ray(zs, &sets[1]);
    if lambda <= 0.0 {
        return None;
    }
    let mut x = vec![0.0; n + 1];
    let mut u = vec![0.0; n + 1];
    (x[1], u[1]) = (lambda * zs[0], lambda * zs[1]);
    let sigma_start = sigma_s_max * lambda.powf(1.5);
    // Forward pass: the largest admissible v; on the last middle interval the v that lands on the
    // end piece's segment (u_{n-1} = -k x_{n-1}, k = ze.u / ze.x), exactly.
    for i in 1..n - 1 {
        let z = [x[i], u[i]];
        let h = grid.step(i);
        let v = if i == n - 2 {
            let k = -ze[1] / ze[0];
            (-k * (z[0] + 2.0 * h * z[1]) - z[1]) / (h + k * h * h)
        } else {
            let bounds = &kept[kept_at[i].0..kept_at[i].1];
            bounds.iter().map(|b| b.at(z)).fold(f64::INFINITY, f64::min)
        };
        if !v.is_finite() {
            return None;
        }
        x[i + 1] = z[0] + 2.0 * h * z[1] + h * h * v;
        u[i + 1] = z[1] + h * v;
    }
    let lambda = x[n - 1] / ze[0];
    if lambda.is_nan() || lambda <= 0.0 {
        return None;
    }
    let sigma_end = sigma_e_max * (lambda_e * lambda).powf(1.5);
    Some(JerkSolution {
        x,
        u,
        sigma_start,
        sigma_end,
    })
}

/// A bound on `|u| = |sddot|` at grid point `i` from the acceleration limits of the joints that move
/// there (`|q' u| <= a + |q''| x`), or the standstill cap when none does.
fn u_bound(grid: &Grid, limits: &TrackingLimits, cap: f64, i: usize) -> f64 {
    let mut ub = tol::PARAM_MAX_SDOT * tol::PARAM_MAX_SDOT;
    for j in 0..6 {
        let d = grid.d1[i][j].abs();
        if d > tol::PARAM_STILL_JOINT {
            ub = ub.min((limits.acceleration[j] + grid.d2[i][j].abs() * cap) / d);
        }
    }
    ub
}
