//! Eliminating the control `v` from a stage of the jerk stage: the projection onto the state plane.
//!
//! Given a convex polygon `P` of states `z = (x, u)` and affine bounds `lower_l(z) <= v <=
//! upper_m(z)`, the states with an admissible `v` are `P ∩ {phi <= 0}` with
//! `phi(z) = max_l lower_l(z) - min_m upper_m(z)`, convex and piecewise linear (Fourier-Motzkin:
//! the maximum over all pairs of `lower_l - upper_m`). Instead of clipping by every pair, the
//! boundary of `{phi <= 0}` inside `P` is traced: go round `P` counter-clockwise; where an edge
//! leaves the set, find the crossing (Newton on the convex piecewise-linear `phi` along the edge,
//! exact after a few steps), then follow the zero line of the active pair, switching pair at each
//! breakpoint (a ratio test over the bounds), until the line meets `P`'s boundary again. The cost is
//! the number of vertices times the number of bounds, plus the new edges times the bounds; the
//! pairwise clipping it replaces costs the number of pairs times the vertices. On a degenerate
//! configuration (ties the walk cannot resolve) it reports failure and the caller clips pairwise.

// Per-joint loops index several arrays by the joint number, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use super::polygon::{Half, Polygon, P2};

/// A bound on `v` affine in `z`: `v <= kappa + mu . z` (upper) or `v >= kappa + mu . z` (lower).
#[derive(Debug, Clone, Copy)]
pub(crate) struct VBound {
    pub kappa: f64,
    pub mu: P2,
}

impl VBound {
    #[inline]
    pub fn at(&self, z: P2) -> f64 {
        self.kappa + self.mu[0] * z[0] + self.mu[1] * z[1]
    }
}

/// `phi(z)` and the active lower and upper bound.
fn phi(z: P2, lower: &[VBound], upper: &[VBound]) -> (f64, usize, usize) {
    let (mut lmax, mut l) = (f64::NEG_INFINITY, 0);
    for (k, b) in lower.iter().enumerate() {
        let y = b.at(z);
        if y > lmax {
            (lmax, l) = (y, k);
        }
    }
    let (mut umin, mut m) = (f64::INFINITY, 0);
    for (k, b) in upper.iter().enumerate() {
        let y = b.at(z);
        if y < umin {
            (umin, m) = (y, k);
        }
    }
    (lmax - umin, l, m)
}

fn lerp(a: P2, b: P2, t: f64) -> P2 {
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

/// Cuts `poly` down to `{phi <= tol}` by tracing; `false` (polygon untouched) when the walk meets a
/// configuration it does not resolve. `tol` is in units of `v`.
pub(crate) fn eliminate(poly: &mut Polygon, lower: &[VBound], upper: &[VBound], tol: f64) -> bool {
    if lower.is_empty() || upper.is_empty() || poly.v.len() < 3 {
        return lower.is_empty() || upper.is_empty();
    }
    let v = &poly.v;
    let m = v.len();
    let ph: Vec<(f64, usize, usize)> = v.iter().map(|&z| phi(z, lower, upper)).collect();
    let feasible = |k: usize| ph[k].0 <= tol;
    let Some(k0) = (0..m).find(|&k| feasible(k)) else {
        return false;
    };
    if (0..m).all(feasible) {
        return true;
    }
    // P's edges as half-planes (outward normals), for the walk's exits.
    let edges: Vec<Half> = (0..m)
        .map(|k| {
            let (a, b) = (v[k], v[(k + 1) % m]);
            let n = [b[1] - a[1], -(b[0] - a[0])];
            Half {
                n,
                c: n[0] * a[0] + n[1] * a[1],
            }
        })
        .collect();
    let cap = 4 * (lower.len() + upper.len() + m);
    let mut out: Vec<P2> = Vec::with_capacity(m + 8);
    out.push(v[k0]);
    // Current point c on edge k (from v[k] to v[k+1]), feasible; `advanced` counts edges passed.
    let (mut c, mut k, mut advanced) = (v[k0], k0, 0);
    let mut steps = 0;
    while advanced < m {
        steps += 1;
        if steps > cap {
            return false;
        }
        let next = (k + 1) % m;
        if feasible(next) {
            advanced += 1;
            if next == k0 {
                break;
            }
            out.push(v[next]);
            (c, k) = (v[next], next);
            continue;
        }
        // Exit on [c, v[next]]: Newton on phi from the infeasible end.
        let (mut b, mut pair) = (v[next], (ph[next].1, ph[next].2));
        let mut exit = None;
        for _ in 0..cap {
            let (lb, ub) = (&lower[pair.0], &upper[pair.1]);
            let (p0, p1) = (lb.at(c) - ub.at(c), lb.at(b) - ub.at(b));
            if p1.is_nan() || p0.is_nan() || p1 <= p0 {
                return false;
            }
            let t = (p0 / (p0 - p1)).clamp(0.0, 1.0);
            let z = lerp(c, b, t);
            let (f, l, u) = phi(z, lower, upper);
            if f <= tol {
                exit = Some(z);
                break;
            }
            (b, pair) = (z, (l, u));
        }
        let Some(e) = exit else { return false };
        out.push(e);
        // Follow the active pair's zero line, the set on the left.
        let (mut z, (mut l, mut u)) = (e, pair);
        let entry = loop {
            steps += 1;
            if steps > cap {
                return false;
            }
            let n = [lower[l].mu[0] - upper[u].mu[0], lower[l].mu[1] - upper[u].mu[1]];
            let d = [-n[1], n[0]];
            let mut best = (f64::INFINITY, None);
            for (q, h) in edges.iter().enumerate() {
                let nd = h.n[0] * d[0] + h.n[1] * d[1];
                if nd > 0.0 {
                    let tau = ((h.c - h.n[0] * z[0] - h.n[1] * z[1]) / nd).max(0.0);
                    if tau < best.0 {
                        best = (tau, Some(q));
                    }
                }
            }
            let (tau_p, Some(q)) = best else { return false };
            let mut switch = (tau_p, None);
            let ll = lower[l].at(z);
            for (k2, b2) in lower.iter().enumerate() {
                let slope = (b2.mu[0] - lower[l].mu[0]) * d[0] + (b2.mu[1] - lower[l].mu[1]) * d[1];
                if k2 != l && slope > 0.0 {
                    let tau = (ll - b2.at(z)).max(0.0) / slope;
                    if tau < switch.0 {
                        switch = (tau, Some((true, k2)));
                    }
                }
            }
            let uu = upper[u].at(z);
            for (k2, b2) in upper.iter().enumerate() {
                let slope = (b2.mu[0] - upper[u].mu[0]) * d[0] + (b2.mu[1] - upper[u].mu[1]) * d[1];
                if k2 != u && slope < 0.0 {
                    let tau = (b2.at(z) - uu).max(0.0) / -slope;
                    if tau < switch.0 {
                        switch = (tau, Some((false, k2)));
                    }
                }
            }
            let (tau, which) = switch;
            let next_z = [z[0] + tau * d[0], z[1] + tau * d[1]];
            match which {
                None => break (next_z, q),
                Some((is_lower, k2)) => {
                    if tau > 0.0 {
                        out.push(next_z);
                    }
                    z = next_z;
                    if is_lower {
                        l = k2;
                    } else {
                        u = k2;
                    }
                }
            }
        };
        let (f, q) = entry;
        // The entry edge lies at or after the exit edge, counter-clockwise.
        let ahead = (q + m - k) % m;
        if ahead == 0 {
            // Back on the same edge: only valid further along it.
            let dir = [v[next][0] - v[k][0], v[next][1] - v[k][1]];
            if (f[0] - c[0]) * dir[0] + (f[1] - c[1]) * dir[1] <= 0.0 {
                return false;
            }
        }
        if advanced + ahead >= m && (q + 1) % m != k0 && ahead != 0 {
            return false;
        }
        out.push(f);
        advanced += ahead;
        (c, k) = (f, q);
    }
    poly.v = out;
    true
}
