//! Assembly of one switch window's conic program, directly as Clarabel's sparse CSC matrices.
//!
//! Clarabel solves `min 1/2 x' P x + c' x  s.t.  A x + s = b, s in K` with `P` upper triangular.
//!
//! **Scaling.** Joint `i` is measured in units `s_i = a_i h^2` (its acceleration limit over one
//! sample step `h`), or `v_i h` without a positive acceleration limit, or 1 rad without either,
//! about a centre `c_i` (the reference at sample 0); time is measured in samples. Rate limits are
//! then O(1), and Clarabel's tolerances mean something (deps.md: unscaled, the objective was ~1e-7).
//!
//! **Variables (jerks lifted).** Per joint, in joint-major blocks: positions `u_t` (`n`) and
//! scaled jerks `sigma j_t = u_{t+3} - 3 u_{t+2} + 3 u_{t+1} - u_t` (`n - 3`), tied by equality
//! rows. Writing the objective on positions directly gives a Hessian `D3' D3` with condition number
//! ~`n^6` (Clarabel stalled at ~200 samples, returning a worse point than its start); with the
//! jerks as variables `P` is diagonal. (An earlier form also lifted the accelerations, `a_t` tied
//! to positions and `sigma j_t = a_{t+1} - a_t`; it converged the same, in one more iteration, on
//! a KKT system 1200 rows and columns larger at 200 samples; lifting velocities as well made it a
//! third larger still.)
//!
//! **Objective.** `kappa (w_jerk sum_t sum_i j_{i,t}^2 + w_dev sum_{tracking t} sum_i (u_i(t) -
//! rho_i(t))^2)`, `rho` the scaled reference, `kappa = 1 / J0` with `J0` the jerk term at a smooth
//! guess (see [`ConicProgram::objective_scale`]), and `sigma = sqrt(J0 / w_jerk)`, so that the
//! jerk term of the objective is O(1) at the guess and `P`'s jerk entries are 2. The reported objective
//! omits the constant `w_dev sum rho^2` term of the deviation, so it can be large and negative; the
//! solver's gap tolerances are relative to it.
//!
//! **Constraints**, in this row order (the cone list follows it):
//! 1. `ZeroCone`: fixed samples equal their reference (boundary states and the switch end points),
//!    then the jerk definitions;
//! 2. `NonnegativeCone`: position limits on non-fixed samples, intersected on tracking samples with
//!    a per-joint trust region `|q - r| <= max_joint_deviation`; velocity `|u_{t+1} - u_t| <=
//!    v_i h / s_i` and acceleration `|u_{t+2} - 2 u_{t+1} + u_t| <= a_i h^2 / s_i` on every
//!    difference that involves a non-fixed sample and is not already implied by the samples' boxes
//!    (pinned: the value; tracking: the trust region), e.g. `|r_{t+1} - r_t| + 2 max_joint_deviation
//!    <= v_i h` (with a relative margin of 1e-3): such a row can never be active, and leaving it
//!    out keeps the KKT system small (at 200 samples it removes ~1900 of ~9500 rows). A difference of fixed samples only is a constant: a row for it would make
//!    the window infeasible when the pinned values sit on a limit up to the previous solve's
//!    tolerance (two reconfigurations sharing a point) or when the plan itself is too fast there;
//!    such a constant is not the window's to change, and [`super::verify()`] reports it;
//! 3. per tracking sample two `SecondOrderCone(4)`: `|| J_p (q - r) || <= eps_p` (metres) and
//!    `|| J_w (q - r) || <= eps_w` (radians), `J` the 6x6 base-frame Jacobian at the reference `r`.

use clarabel::algebra::CscMatrix;
use clarabel::solver::SupportedConeT;
use nalgebra::Matrix6;

use crate::error::{check_finite, Error, Result};
use crate::robot::{JointLimit, Joints};

use super::SmoothSettings;

/// What a window sample is.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(clippy::large_enum_variant)] // most samples of a window are tracking samples: boxing buys nothing
pub enum SampleKind {
    /// Pinned to its reference (a boundary sample or a reconfiguration's end point).
    Fixed,
    /// A tracking sample: the tool stays near the path pose of the reference. Carries the 6x6
    /// base-frame Jacobian at the reference (rows 0-2 linear, metres/rad; rows 3-5 angular).
    Tracking {
        /// Jacobian at the reference joint vector.
        jacobian: Matrix6<f64>,
    },
    /// A reconfiguration sample: only joint limits apply (the tool leaves the path).
    Free,
}

/// One sample of a window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowSample {
    /// Reference joint vector, radians: the pinned value (fixed), the planned value (tracking), or
    /// only a hint (free; unused by the program).
    pub reference: Joints,
    /// Its role.
    pub kind: SampleKind,
}

/// Joint limits of a window, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowLimits {
    /// Position limits, radians (infinite bounds are skipped).
    pub position: [JointLimit; 6],
    /// Velocity magnitude limits, rad/s (`None`: unconstrained).
    pub velocity: Option<[f64; 6]>,
    /// Acceleration magnitude limits, rad/s^2 (`None`: unconstrained).
    pub acceleration: Option<[f64; 6]>,
}

/// One window's smoothing problem: uniformly spaced samples with their roles and limits.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowProblem {
    /// Sample step, seconds.
    pub h: f64,
    /// The samples, in time order.
    pub samples: Vec<WindowSample>,
    /// Limits.
    pub limits: WindowLimits,
}

/// The assembled program in Clarabel's form, with the scaling needed to read the solution back.
#[derive(Debug, Clone)]
pub struct ConicProgram {
    /// Upper-triangular (here diagonal) quadratic term `P` (`6 (2n - 3)` square).
    pub p: CscMatrix<f64>,
    /// Linear term `c`.
    pub c: Vec<f64>,
    /// Constraint matrix `A`.
    pub a: CscMatrix<f64>,
    /// Right-hand side `b`.
    pub b: Vec<f64>,
    /// Cones, in row order.
    pub cones: Vec<SupportedConeT<f64>>,
    /// Per-joint centre `c_i`, radians.
    pub centre: Joints,
    /// Per-joint scale `s_i`, radians per unit.
    pub scale: Joints,
    /// Factor `kappa` the objective is multiplied by: `1 / J0`, `J0` the jerk term at a smooth
    /// guess (reference on fixed and tracking samples, a quintic rest-to-rest blend across each run
    /// of free samples), floored at [`JERK_FLOOR`].
    pub objective_scale: f64,
    /// Scale `sigma` of the jerk variables (`sigma j = a_{t+1} - a_t`).
    pub jerk_scale: f64,
    /// Number of samples `n`.
    pub n: usize,
}

impl ConicProgram {
    /// Number of variables per joint: `n` positions and `n - 3` scaled jerks.
    pub fn per_joint(&self) -> usize {
        2 * self.n - 3
    }

    /// Index of joint `i`'s position at sample `t` in `x`.
    pub fn position_index(&self, i: usize, t: usize) -> usize {
        i * self.per_joint() + t
    }

    /// Joint vectors (radians) of a solution vector `x`.
    ///
    /// # Example
    /// See [`assemble`].
    pub fn joints(&self, x: &[f64]) -> Vec<Joints> {
        (0..self.n)
            .map(|t| std::array::from_fn(|i| self.centre[i] + self.scale[i] * x[self.position_index(i, t)]))
            .collect()
    }

    /// The variable vector of joint vectors `q` (radians, one per sample), with the lifted
    /// differences filled in consistently (the inverse of [`ConicProgram::joints`]).
    pub fn scaled(&self, q: &[Joints]) -> Vec<f64> {
        let n = self.n;
        let mut x = vec![0.0; 6 * self.per_joint()];
        for i in 0..6 {
            let base = i * self.per_joint();
            for (t, qt) in q.iter().enumerate().take(n) {
                x[base + t] = (qt[i] - self.centre[i]) / self.scale[i];
            }
            for t in 0..n - 3 {
                let d3: f64 = (0..4).map(|a| JERK[a] * x[base + t + a]).sum();
                x[base + n + t] = d3 / self.jerk_scale;
            }
        }
        x
    }
}

/// Smallest `J0` used to normalise the objective (scaled units): a window whose smooth guess has
/// less jerk than this (a quadratic reference has none) is normalised as if it had this much.
pub const JERK_FLOOR: f64 = 1e-9;

/// Relative margin by which a rate row must be implied by the sample boxes to be left out: the
/// box rows hold to the solver's feasibility tolerance, far below this.
const IMPLIED_MARGIN: f64 = 1e-3;

/// The third-difference coefficients on samples `t..t+3`.
const JERK: [f64; 4] = [-1.0, 3.0, -3.0, 1.0];

/// Assembles the window's program (see the module docs for the formulation).
///
/// # Errors
/// [`Error::InvalidSetting`] for fewer than 4 samples, a non-positive step, a negative or NaN rate
/// limit, or invalid settings; [`Error::NonFinite`] for a NaN in a reference or Jacobian.
///
/// # Complexity
/// `O(n)` time and memory: `P` is diagonal, `A` has a bounded number of entries per row.
///
/// # Example
/// ```
/// use ikpath::robot::JointLimit;
/// use ikpath::smooth::problem::{assemble, SampleKind, WindowLimits, WindowProblem, WindowSample};
/// let fixed = |v: f64| WindowSample { reference: [v; 6], kind: SampleKind::Fixed };
/// let free = WindowSample { reference: [0.0; 6], kind: SampleKind::Free };
/// let samples = vec![fixed(0.0), fixed(0.0), fixed(0.0), free, free, fixed(1.0), fixed(1.0), fixed(1.0)];
/// let limits = WindowLimits { position: [JointLimit::NONE; 6], velocity: None, acceleration: Some([10.0; 6]) };
/// let prog = assemble(&WindowProblem { h: 0.1, samples, limits }, &Default::default()).unwrap();
/// assert_eq!(prog.p.n, 6 * (2 * 8 - 3));
/// let back = prog.joints(&prog.scaled(&[[0.5; 6]; 8]));
/// assert!((back[3][2] - 0.5).abs() < 1e-12);
/// ```
pub fn assemble(problem: &WindowProblem, settings: &SmoothSettings) -> Result<ConicProgram> {
    settings.validate()?;
    let n = problem.samples.len();
    if n < 4 {
        return Err(Error::InvalidSetting {
            field: "window.samples".into(),
            value: n.to_string(),
            reason: "a window needs at least 4 samples (one third difference)".into(),
        });
    }
    let h = problem.h;
    if !(h.is_finite() && h > 0.0) {
        return Err(Error::InvalidSetting {
            field: "window.h".into(),
            value: h.to_string(),
            reason: "the sample step must be a positive number of seconds".into(),
        });
    }
    for s in &problem.samples {
        check_finite("window.reference", &s.reference)?;
        if let SampleKind::Tracking { jacobian } = &s.kind {
            check_finite("window.jacobian", jacobian.as_slice())?;
        }
    }
    let lim = &problem.limits;
    for (what, rates) in [("velocity", &lim.velocity), ("acceleration", &lim.acceleration)] {
        if let Some(r) = rates {
            if let Some(i) = (0..6).find(|&i| !(r[i].is_finite() && r[i] >= 0.0)) {
                return Err(Error::InvalidSetting {
                    field: format!("window.limits.{what}[{i}]"),
                    value: r[i].to_string(),
                    reason: "a rate limit must be finite and >= 0".into(),
                });
            }
        }
    }
    let centre = problem.samples[0].reference;
    let scale: Joints = std::array::from_fn(|i| {
        let a = lim.acceleration.map_or(0.0, |a| a[i] * h * h);
        let v = lim.velocity.map_or(0.0, |v| v[i] * h);
        if a > 0.0 {
            a
        } else if v > 0.0 {
            v
        } else {
            1.0
        }
    });
    let per = 2 * n - 3;
    let nv = 6 * per;
    let uq = |i: usize, t: usize| i * per + t;
    let uj = |i: usize, t: usize| i * per + n + t;
    let fixed: Vec<bool> = problem.samples.iter().map(|s| s.kind == SampleKind::Fixed).collect();
    let rho = |t: usize, i: usize| (problem.samples[t].reference[i] - centre[i]) / scale[i];
    let (wj, wd) = (settings.jerk_weight, settings.deviation_weight);

    // ---- normalisation from a smooth guess ----
    let guess = smooth_guess(problem);
    let mut j0 = 0.0;
    for t in 0..n - 3 {
        for i in 0..6 {
            let d3: f64 = (0..4).map(|a| JERK[a] * (guess[t + a][i] - centre[i]) / scale[i]).sum();
            j0 += wj * d3 * d3;
        }
    }
    let j0 = j0.max(JERK_FLOOR);
    let kappa = 1.0 / j0;
    let sigma = (j0 / wj).sqrt();

    // ---- objective: diagonal P ----
    let mut diag = vec![0.0f64; nv];
    let mut c = vec![0.0; nv];
    for i in 0..6 {
        for t in 0..n - 3 {
            diag[uj(i, t)] = 2.0 * kappa * wj * sigma * sigma; // = 2
        }
        for (t, s) in problem.samples.iter().enumerate() {
            if let SampleKind::Tracking { .. } = s.kind {
                diag[uq(i, t)] += 2.0 * kappa * wd;
                c[uq(i, t)] -= 2.0 * kappa * wd * rho(t, i);
            }
        }
    }
    let mut p_colptr = Vec::with_capacity(nv + 1);
    let mut p_rowval = Vec::new();
    let mut p_nzval = Vec::new();
    p_colptr.push(0);
    for (j, &d) in diag.iter().enumerate() {
        if d != 0.0 {
            p_rowval.push(j);
            p_nzval.push(d);
        }
        p_colptr.push(p_rowval.len());
    }
    let p = CscMatrix::new(nv, nv, p_colptr, p_rowval, p_nzval);

    // ---- constraints, generated row by row as (row, col, value) ----
    let mut entries: Vec<(usize, usize, f64)> = Vec::new();
    let mut b: Vec<f64> = Vec::new();
    let mut cones: Vec<SupportedConeT<f64>> = Vec::new();
    let row = |entries: &mut Vec<(usize, usize, f64)>, b: &mut Vec<f64>, coefs: &[(usize, f64)], rhs: f64| {
        let r = b.len();
        for &(j, v) in coefs {
            entries.push((r, j, v));
        }
        b.push(rhs);
    };
    // 1. equalities: pins, then the difference definitions
    for t in (0..n).filter(|&t| fixed[t]) {
        for i in 0..6 {
            row(&mut entries, &mut b, &[(uq(i, t), 1.0)], rho(t, i));
        }
    }
    for i in 0..6 {
        for t in 0..n - 3 {
            let mut coefs = [(0, 0.0); 5];
            for a in 0..4 {
                coefs[a] = (uq(i, t + a), JERK[a]);
            }
            coefs[4] = (uj(i, t), -sigma);
            row(&mut entries, &mut b, &coefs, 0.0);
        }
    }
    cones.push(SupportedConeT::ZeroConeT(b.len()));
    // 2. inequalities A x <= b
    let start = b.len();
    for t in (0..n).filter(|&t| !fixed[t]) {
        for i in 0..6 {
            // position limits, intersected with the trust region on tracking samples
            let (mut lo, mut hi) = (lim.position[i].min, lim.position[i].max);
            if let SampleKind::Tracking { .. } = problem.samples[t].kind {
                let r = problem.samples[t].reference[i];
                lo = lo.max(r - settings.max_joint_deviation);
                hi = hi.min(r + settings.max_joint_deviation);
            }
            if hi.is_finite() {
                row(&mut entries, &mut b, &[(uq(i, t), 1.0)], (hi - centre[i]) / scale[i]);
            }
            if lo.is_finite() {
                row(&mut entries, &mut b, &[(uq(i, t), -1.0)], -(lo - centre[i]) / scale[i]);
            }
        }
    }
    // Half-width of each sample's box about its reference (radians): 0 when pinned, the trust
    // region on tracking samples, unbounded on free samples. A rate row whose stencil the boxes
    // already keep within the limit (with margin) is implied by the box rows and left out.
    let box_half: Vec<f64> = problem
        .samples
        .iter()
        .map(|s| match s.kind {
            SampleKind::Fixed => 0.0,
            SampleKind::Tracking { .. } => settings.max_joint_deviation,
            SampleKind::Free => f64::INFINITY,
        })
        .collect();
    if let Some(v) = lim.velocity {
        for i in 0..6 {
            let bound = v[i] * h / scale[i];
            let implied = |t: usize| {
                let (r0, r1) = (problem.samples[t].reference[i], problem.samples[t + 1].reference[i]);
                (r1 - r0).abs() + box_half[t] + box_half[t + 1] <= (1.0 - IMPLIED_MARGIN) * v[i] * h
            };
            for t in (0..n - 1).filter(|&t| !((fixed[t] && fixed[t + 1]) || implied(t))) {
                row(&mut entries, &mut b, &[(uq(i, t), -1.0), (uq(i, t + 1), 1.0)], bound);
                row(&mut entries, &mut b, &[(uq(i, t), 1.0), (uq(i, t + 1), -1.0)], bound);
            }
        }
    }
    if let Some(a) = lim.acceleration {
        for i in 0..6 {
            let bound = a[i] * h * h / scale[i];
            let implied = |t: usize| {
                let r = |k: usize| problem.samples[t + k].reference[i];
                let reach = box_half[t] + 2.0 * box_half[t + 1] + box_half[t + 2];
                (r(2) - 2.0 * r(1) + r(0)).abs() + reach <= (1.0 - IMPLIED_MARGIN) * a[i] * h * h
            };
            for t in (0..n - 2).filter(|&t| !((fixed[t] && fixed[t + 1] && fixed[t + 2]) || implied(t))) {
                let d2 = [(uq(i, t), 1.0), (uq(i, t + 1), -2.0), (uq(i, t + 2), 1.0)];
                row(&mut entries, &mut b, &d2, bound);
                row(&mut entries, &mut b, &d2.map(|(j, v)| (j, -v)), bound);
            }
        }
    }
    if b.len() > start {
        cones.push(SupportedConeT::NonnegativeConeT(b.len() - start));
    }
    // 3. second-order cones: s = (eps, J (r - c) - J S u) so that ||J (q - r)|| <= eps.
    for (t, s) in problem.samples.iter().enumerate() {
        let SampleKind::Tracking { jacobian } = &s.kind else {
            continue;
        };
        for (first, eps) in [
            (0usize, settings.max_position_deviation),
            (3, settings.max_orientation_deviation),
        ] {
            row(&mut entries, &mut b, &[], eps);
            for k in first..first + 3 {
                let coefs: Vec<(usize, f64)> = (0..6).map(|i| (uq(i, t), jacobian[(k, i)] * scale[i])).collect();
                let rhs: f64 = (0..6).map(|i| jacobian[(k, i)] * (s.reference[i] - centre[i])).sum();
                row(&mut entries, &mut b, &coefs, rhs);
            }
            cones.push(SupportedConeT::SecondOrderConeT(4));
        }
    }
    let a = csc_from_row_ordered(b.len(), nv, &entries);
    Ok(ConicProgram {
        p,
        c,
        a,
        b,
        cones,
        centre,
        scale,
        objective_scale: kappa,
        jerk_scale: sigma,
        n,
    })
}

/// The smooth guess used to normalise the objective: references, with each run of free samples
/// replaced by a quintic rest-to-rest blend between its neighbours (radians).
fn smooth_guess(problem: &WindowProblem) -> Vec<Joints> {
    let s = &problem.samples;
    let mut g: Vec<Joints> = s.iter().map(|x| x.reference).collect();
    let n = s.len();
    let mut t = 0;
    while t < n {
        if s[t].kind != SampleKind::Free {
            t += 1;
            continue;
        }
        let first = t;
        while t < n && s[t].kind == SampleKind::Free {
            t += 1;
        }
        let lo = first.saturating_sub(1);
        let hi = t.min(n - 1);
        let (qa, qb) = (g[lo], g[hi]);
        for (k, gk) in g.iter_mut().enumerate().take(t).skip(first) {
            let x = (k - lo) as f64 / (hi - lo).max(1) as f64;
            let blend = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
            *gk = std::array::from_fn(|i| qa[i] + blend * (qb[i] - qa[i]));
        }
    }
    g
}

/// Builds a CSC matrix from entries listed in non-decreasing row order (a stable counting sort by
/// column keeps every column's rows sorted). Zero values are dropped.
fn csc_from_row_ordered(m: usize, n: usize, entries: &[(usize, usize, f64)]) -> CscMatrix<f64> {
    let mut colptr = vec![0usize; n + 1];
    for &(_, j, v) in entries {
        if v != 0.0 {
            colptr[j + 1] += 1;
        }
    }
    for j in 0..n {
        colptr[j + 1] += colptr[j];
    }
    let nnz = colptr[n];
    let mut next = colptr.clone();
    let mut rowval = vec![0usize; nnz];
    let mut nzval = vec![0.0; nnz];
    for &(r, j, v) in entries {
        if v != 0.0 {
            rowval[next[j]] = r;
            nzval[next[j]] = v;
            next[j] += 1;
        }
    }
    CscMatrix::new(m, n, colptr, rowval, nzval)
}

/// A dense copy of a CSC matrix (row-major `Vec<Vec<f64>>`), for tests and diagnostics.
///
/// # Example
/// ```
/// use clarabel::algebra::CscMatrix;
/// let m = CscMatrix::new(2, 2, vec![0, 1, 2], vec![0, 1], vec![3.0, 4.0]);
/// assert_eq!(ikpath::smooth::problem::to_dense(&m), vec![vec![3.0, 0.0], vec![0.0, 4.0]]);
/// ```
pub fn to_dense(m: &CscMatrix<f64>) -> Vec<Vec<f64>> {
    let mut d = vec![vec![0.0; m.n]; m.m];
    for (j, span) in m.colptr.windows(2).enumerate() {
        for k in span[0]..span[1] {
            d[m.rowval[k]][j] += m.nzval[k];
        }
    }
    d
}
