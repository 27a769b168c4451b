//! The grid in `s` and the path's derivatives on it.
//!
//! Grid points are the joint path's knots, each knot interval split into equal parts (at least
//! [`super::ParamSettings::subdivisions`], more when the path has fewer knot intervals than
//! [`super::ParamSettings::min_grid_intervals`]). Every grid interval therefore lies inside one knot
//! interval, where `q'` is a quadratic, `q''` a line and `q'''` a constant in `s`: the continuous-time
//! check bounds the constraints between grid points exactly from these.

// Per-joint loops index several arrays by the joint number, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use super::{tool_velocity, ParamSettings};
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

/// Builds the grid of a path with `s_end > 0`. With `refine_ends`, the grid is graded towards both
/// ends: points `s_min * r^k` (`r = tol::JERK_END_GRADING`, `s_min` the first interval over
/// `2^JERK_END_REFINEMENT`) until the spacing reaches the regular one, and the same from the end. The
/// jerk stage holds `d sddot / ds` constant per interval, while from rest `sdot` grows like
/// `s^(2/3)`: with neighbouring points in a ratio `r`, `sdot` varies by about `(r^(2/3) - 1)` over an
/// interval, and so does the jerk the interval's constant `d sddot / ds` produces.
pub(crate) fn build(
    robot: &Robot,
    path: &JointPath,
    settings: &ParamSettings,
    with_tool: bool,
    refine_ends: bool,
) -> Grid {
    let knots = path.knots();
    let pieces = knots.len() - 1;
    let per = settings
        .subdivisions
        .max(settings.min_grid_intervals.div_ceil(pieces))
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
    if with_tool {
        let factor = |s: f64| {
            let p = path.eval(s);
            tool_velocity(robot, &p.q, &p.dq).norm()
        };
        g.tool = Some(ToolFactors {
            at: g.s.iter().map(|&s| factor(s)).collect(),
            mid: g.s.windows(2).map(|w| factor(0.5 * (w[0] + w[1]))).collect(),
        });
    }
    g
}
