//! The grid in `s` and the path's derivatives on it.
//!
//! Grid points are the joint path's knots, each knot interval split into equal parts (at least
//! [`super::ParamSettings::subdivisions`], more when the path has far fewer knot intervals than
//! [`super::ParamSettings::min_grid_intervals`], or with jerk limits
//! [`super::ParamSettings::min_jerk_grid_intervals`]: about that many intervals in all). Every grid interval therefore lies inside one knot
//! interval, where `q'` is a quadratic, `q''` a line and `q'''` a constant in `s`: the continuous-time
//! check bounds the constraints between grid points exactly from these.

// Per-joint loops index several arrays by the joint number, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use super::settings::{tool_velocity, ParamSettings};
use crate::robot::{Joints, Robot};
use crate::tol;
use crate::trajectory::path::{spline::eval_poly, JointPath};

/// The grid and the path's derivatives on it.
#[derive(Debug, Clone)]
pub(crate) struct Grid {
    /// Grid points, strictly increasing, `s[0] = 0`, `s[n] = s_end`.
    pub s: Vec<f64>,
    /// `q'` at each grid point.
    pub d1: Vec<Joints>,
    /// `q''` at each grid point.
    pub d2: Vec<Joints>,
    /// `q'''` on each grid interval (constant there).
    pub d3: Vec<Joints>,
    /// `q'` at each grid interval's midpoint.
    pub d1_mid: Vec<Joints>,
    /// `|J_p q'|` (m per unit of `s`) at each grid point and at each grid interval's midpoint, when
    /// the tool speed is capped.
    pub tool: Option<ToolFactors>,
}

/// `|dp/ds|` of the tool point at grid points and interval midpoints.
#[derive(Debug, Clone)]
pub(crate) struct ToolFactors {
    pub at: Vec<f64>,
    pub mid: Vec<f64>,
}

impl Grid {
    /// Number of grid intervals.
    pub fn intervals(&self) -> usize {
        self.s.len() - 1
    }

    /// Length of grid interval `i`.
    pub fn step(&self, i: usize) -> f64 {
        self.s[i + 1] - self.s[i]
    }
}

/// The grid points of a path with `s_end > 0`: knots, each knot interval split evenly into
/// `max(subdivisions, round(min / pieces))` parts, `pieces` the knot intervals and `min`
/// `min_grid_intervals` (`min_jerk_grid_intervals` with `refine_ends`, which the jerk stage asks
/// for): about `min` intervals in all on paths of fewer knots. With `refine_ends`, the grid is also graded towards both ends: points `s_min * r^k` (`r = tol::JERK_END_GRADING`, `s_min` the first interval over
/// `2^JERK_END_REFINEMENT`) until the spacing reaches the regular one, and the same from the end. The
/// jerk stage holds `d sddot / ds` constant per interval, while from rest `sdot` grows like
/// `s^(2/3)`: with neighbouring points in a ratio `r`, `sdot` varies by about `(r^(2/3) - 1)` over an
/// interval, and so does the jerk the interval's constant `d sddot / ds` produces.
pub(crate) fn points(path: &JointPath, settings: &ParamSettings, refine_ends: bool) -> Vec<f64> {
    let knots = path.knots();
    let pieces = knots.len() - 1;
    let min = if refine_ends {
        settings.min_jerk_grid_intervals
    } else {
        settings.min_grid_intervals
    };
    let per = settings
        .subdivisions
        .max((min as f64 / pieces as f64).round() as usize)
        .min((tol::PARAM_MAX_GRID / pieces).max(1));
    let mut s: Vec<f64> = Vec::with_capacity(pieces * per + 1);
    for k in 0..pieces {
        let h = knots[k + 1] - knots[k];
        s.extend((0..per).map(|m| knots[k] + h * m as f64 / per as f64));
    }
    let s_end = knots[pieces];
    s.push(s_end);
    if refine_ends {
        let ratio = tol::JERK_END_GRADING;
        let mut extra = Vec::new();
        for (first, sign, origin) in [(s[1] - s[0], 1.0, 0.0), (s_end - s[s.len() - 2], -1.0, s_end)] {
            let reach = first / (ratio - 1.0);
            let mut g = first * 0.5f64.powi(tol::JERK_END_REFINEMENT as i32);
            while g < reach.min(0.5 * s_end) {
                extra.push(origin + sign * g);
                g *= ratio;
            }
        }
        s.extend(extra);
        s.sort_by(f64::total_cmp);
        // Drop points that (nearly) repeat a neighbour: keep knots (every regular point is kept
        // unless a refinement point sits on it).
        let mut out: Vec<f64> = Vec::with_capacity(s.len());
        for &x in &s {
            match out.last() {
                Some(&p) if x - p <= 1e-9 * (s_end / pieces as f64) => {}
                _ => out.push(x),
            }
        }
        *out.last_mut().expect("the grid has points") = s_end;
        s = out;
    }
    s
}

/// The grid on the points `s` (strictly increasing, from 0 to `s_end`, every knot among them), with
/// the tool factors when `with_tool` (which may split intervals, see [`refine_for_tool`]).
pub(crate) fn from_points(robot: &Robot, path: &JointPath, mut s: Vec<f64>, with_tool: bool) -> Grid {
    let knots = path.knots();
    let pieces = knots.len() - 1;
    let tool = with_tool.then(|| refine_for_tool(robot, path, &mut s));
    let n = s.len() - 1;
    let mut g = Grid {
        d1: Vec::with_capacity(n + 1),
        d2: Vec::with_capacity(n + 1),
        d3: Vec::with_capacity(n),
        d1_mid: Vec::with_capacity(n),
        s,
        tool: None,
    };
    for i in 0..=n {
        let (k, t) = path.piece_at(g.s[i]).expect("a path with s_end > 0 has pieces");
        // The last point belongs to the last interval's piece (its left end is in it too).
        let (k, t) = if i == n {
            (pieces - 1, g.s[i] - knots[pieces - 1])
        } else {
            (k, t)
        };
        let piece = path.piece(k);
        let mut d = ([0.0; 6], [0.0; 6], [0.0; 6]);
        for j in 0..6 {
            let [_, a, b, c] = eval_poly(&piece[j], t);
            (d.0[j], d.1[j], d.2[j]) = (a, b, c);
        }
        g.d1.push(d.0);
        g.d2.push(d.1);
        if i < n {
            g.d3.push(d.2);
        }
    }
    for i in 0..n {
        let h = g.s[i + 1] - g.s[i];
        g.d1_mid.push(std::array::from_fn(|j| {
            g.d1[i][j] + 0.5 * h * g.d2[i][j] + 0.125 * h * h * g.d3[i][j]
        }));
    }
    g.tool = tool;
    g
}

/// `|dp/ds|` of the tool point at `s`.
fn tool_factor(robot: &Robot, path: &JointPath, s: f64) -> f64 {
    let p = path.eval(s);
    tool_velocity(robot, &p.q, &p.dq).norm()
}

/// The tool factors at the grid points and midpoints, the grid split where the quadratic through
/// an interval's three values of `|dp/ds|^2` may miss the function by more than
/// [`tol::TOOL_INTERPOLATION`] (relative). The miss is estimated from the third divided difference
/// over the interval's three samples and the next one: `max |w (w - 1/2) (w - 1)| h^3 |f'''| / 6`
/// with `f''' ~ 6 f[x0, x1, x2, x3]`. A split interval's midpoint becomes a grid point (its value is
/// known); only the new midpoints cost an FK each.
fn refine_for_tool(robot: &Robot, path: &JointPath, s: &mut Vec<f64>) -> ToolFactors {
    let mut at: Vec<f64> = s.iter().map(|&x| tool_factor(robot, path, x).powi(2)).collect();
    let mut mid: Vec<f64> = s
        .windows(2)
        .map(|w| tool_factor(robot, path, 0.5 * (w[0] + w[1])).powi(2))
        .collect();
    for _ in 0..tol::TOOL_REFINE_ROUNDS {
        let n = s.len() - 1;
        if n >= tol::PARAM_MAX_GRID {
            break;
        }
        let split: Vec<bool> = (0..n)
            .map(|i| {
                let (xs, fs) = if i + 1 < n {
                    let xs = [s[i], 0.5 * (s[i] + s[i + 1]), s[i + 1], 0.5 * (s[i + 1] + s[i + 2])];
                    (xs, [at[i], mid[i], at[i + 1], mid[i + 1]])
                } else if i > 0 {
                    let xs = [0.5 * (s[i - 1] + s[i]), s[i], 0.5 * (s[i] + s[i + 1]), s[i + 1]];
                    (xs, [mid[i - 1], at[i], mid[i], at[i + 1]])
                } else {
                    return false;
                };
                let dd = third_divided_difference(xs, fs);
                let h = s[i + 1] - s[i];
                let miss = 0.0481 * h * h * h * dd.abs();
                miss > tol::TOOL_INTERPOLATION * at[i].max(mid[i]).max(at[i + 1])
            })
            .collect();
        if !split.iter().any(|&b| b) {
            break;
        }
        let (mut s2, mut at2, mut mid2) = (Vec::with_capacity(s.len() * 2), Vec::new(), Vec::new());
        for i in 0..n {
            s2.push(s[i]);
            at2.push(at[i]);
            if split[i] {
                let m = 0.5 * (s[i] + s[i + 1]);
                s2.push(m);
                at2.push(mid[i]);
                mid2.push(tool_factor(robot, path, 0.5 * (s[i] + m)).powi(2));
                mid2.push(tool_factor(robot, path, 0.5 * (m + s[i + 1])).powi(2));
            } else {
                mid2.push(mid[i]);
            }
        }
        s2.push(s[n]);
        at2.push(at[n]);
        (*s, at, mid) = (s2, at2, mid2);
    }
    ToolFactors {
        at: at.iter().map(|v| v.sqrt()).collect(),
        mid: mid.iter().map(|v| v.sqrt()).collect(),
    }
}

fn third_divided_difference(x: [f64; 4], f: [f64; 4]) -> f64 {
    let d1 = [0, 1, 2].map(|k| (f[k + 1] - f[k]) / (x[k + 1] - x[k]));
    let d2 = [0, 1].map(|k| (d1[k + 1] - d1[k]) / (x[k + 2] - x[k]));
    (d2[1] - d2[0]) / (x[3] - x[0])
}

/// The grid points split where the profile `x = sdot^2` (on `grid`) changes speed by more than the
/// factor `1 + step` over an interval (each such interval into equal parts that change it by at most
/// that much, at most 16); `None` when none does. Intervals ending at rest are left alone (the
/// speed changes without bound there).
pub(crate) fn split_fast_changes(grid: &Grid, x: &[f64], step: f64) -> Option<Vec<f64>> {
    let n = grid.intervals();
    let mut out = Vec::with_capacity(n + 1);
    let mut any = false;
    for i in 0..n {
        out.push(grid.s[i]);
        let (a, b) = (x[i].sqrt(), x[i + 1].sqrt());
        let (lo, hi) = (a.min(b), a.max(b));
        if lo > 0.0 && hi > lo * (1.0 + step) {
            let parts = ((hi / lo).ln() / (1.0 + step).ln()).ceil().min(16.0) as usize;
            let h = grid.step(i);
            out.extend((1..parts).map(|k| grid.s[i] + h * k as f64 / parts as f64));
            any |= parts > 1;
        }
    }
    out.push(grid.s[n]);
    any.then_some(out)
}
