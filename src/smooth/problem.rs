//! Assembly of one switch window's conic program, directly as Clarabel's sparse CSC matrices.
//!
//! Clarabel solves `min 1/2 x' P x + c' x  s.t.  A x + s = b, s in K` with `P` upper triangular.
//!
//! **Variables.** Joint `i` at window sample `t` (`n` samples, sample step `h` seconds) is the
//! scaled value `u[i*n + t] = (q_i(t) - c_i) / s_i` (joint-major order), with the centre `c_i` the
//! reference at sample 0 and the scale `s_i = a_i h^2` (the joint's acceleration limit over one
//! sample: a second difference of 1 is the acceleration limit), or `v_i h` without an acceleration
//! limit, or 1 rad without either. In these units the sample step is 1 and limits are O(1), so the
//! objective and Clarabel's tolerances are meaningful (deps.md: unscaled, the objective was ~1e-7).
//!
//! **Objective.** `w_jerk * sum_t sum_i (D3 u_i)_t^2 + w_dev * sum_{tracking t} sum_i (u_i(t) -
//! rho_i(t))^2`, `D3` the third difference (every row that touches a non-fixed sample) and `rho` the
//! scaled reference.
//!
//! **Constraints**, in this row order (the cone list follows it):
//! 1. `ZeroCone`: fixed samples equal their reference (boundary states and the switch end points);
//! 2. `NonnegativeCone`: position limits on non-fixed samples; on tracking samples a per-joint
//!    trust region `|q - r| <= max_joint_deviation`; velocity `|q(t+1) - q(t)| <= v h` and
//!    acceleration `|q(t+1) - 2 q(t) + q(t-1)| <= a h^2` on every difference with a non-fixed sample;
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
    /// Upper-triangular quadratic term `P` (`6n x 6n`).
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
    /// Number of samples `n`.
    pub n: usize,
}

impl ConicProgram {
    /// Joint vectors (radians) of a solution vector `x` (scaled, joint-major).
    ///
    /// # Example
    /// See [`assemble`].
    pub fn joints(&self, x: &[f64]) -> Vec<Joints> {
        (0..self.n)
            .map(|t| std::array::from_fn(|i| self.centre[i] + self.scale[i] * x[i * self.n + t]))
            .collect()
    }

    /// The scaled variable vector of joint vectors (the inverse of [`ConicProgram::joints`]).
    pub fn scaled(&self, q: &[Joints]) -> Vec<f64> {
        let mut x = vec![0.0; 6 * self.n];
        for (t, qt) in q.iter().enumerate() {
            for i in 0..6 {
                x[i * self.n + t] = (qt[i] - self.centre[i]) / self.scale[i];
            }
        }
        x
    }
}

/// The third-difference coefficients on samples `t..t+3`.
const JERK: [f64; 4] = [-1.0, 3.0, -3.0, 1.0];

/// Assembles the window's program (see the module docs for the formulation).
///
/// # Errors
/// [`Error::InvalidSetting`] for fewer than 4 samples, a non-positive step, or invalid settings;
/// [`Error::NonFinite`] for a NaN in a reference or Jacobian.
///
/// # Complexity
/// `O(n)` time and memory: `P` has at most 4 entries per column, `A` a bounded number per column.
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
/// assert_eq!(prog.p.n, 6 * 8);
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
    let centre = problem.samples[0].reference;
    let scale: Joints = std::array::from_fn(|i| match (lim.acceleration, lim.velocity) {
        (Some(a), _) => a[i] * h * h,
        (None, Some(v)) => v[i] * h,
        (None, None) => 1.0,
    });
    let nv = 6 * n;
    let col = |i: usize, t: usize| i * n + t;
    let fixed: Vec<bool> = problem.samples.iter().map(|s| s.kind == SampleKind::Fixed).collect();
    let rho = |t: usize, i: usize| (problem.samples[t].reference[i] - centre[i]) / scale[i];

    // ---- objective: banded upper triangle, band[col][d] = P[col - d, col] ----
    let (wj, wd) = (settings.jerk_weight, settings.deviation_weight);
    let mut band = vec![[0.0f64; 4]; nv];
    let mut c = vec![0.0; nv];
    for t in 0..n - 3 {
        if fixed[t..t + 4].iter().all(|&f| f) {
            continue; // a constant term
        }
        for i in 0..6 {
            for a in 0..4 {
                for b in a..4 {
                    band[col(i, t + b)][b - a] += 2.0 * wj * JERK[a] * JERK[b];
                }
            }
        }
    }
    for (t, s) in problem.samples.iter().enumerate() {
        if let SampleKind::Tracking { .. } = s.kind {
            for i in 0..6 {
                band[col(i, t)][0] += 2.0 * wd;
                c[col(i, t)] -= 2.0 * wd * rho(t, i);
            }
        }
    }
    let mut p_colptr = Vec::with_capacity(nv + 1);
    let mut p_rowval = Vec::with_capacity(4 * nv);
    let mut p_nzval = Vec::with_capacity(4 * nv);
    p_colptr.push(0);
    for j in 0..nv {
        let t = j % n;
        for d in (0..4).rev() {
            if d <= t && band[j][d] != 0.0 {
                p_rowval.push(j - d);
                p_nzval.push(band[j][d]);
            }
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
    // 1. equalities
    let mut zeros = 0;
    for t in (0..n).filter(|&t| fixed[t]) {
        for i in 0..6 {
            row(&mut entries, &mut b, &[(col(i, t), 1.0)], rho(t, i));
            zeros += 1;
        }
    }
    if zeros > 0 {
        cones.push(SupportedConeT::ZeroConeT(zeros));
    }
    // 2. inequalities A x <= b
    let start = b.len();
    for t in (0..n).filter(|&t| !fixed[t]) {
        for i in 0..6 {
            let l = lim.position[i];
            if l.max.is_finite() {
                row(&mut entries, &mut b, &[(col(i, t), 1.0)], (l.max - centre[i]) / scale[i]);
            }
            if l.min.is_finite() {
                row(&mut entries, &mut b, &[(col(i, t), -1.0)], -(l.min - centre[i]) / scale[i]);
            }
            if let SampleKind::Tracking { .. } = problem.samples[t].kind {
                let d = settings.max_joint_deviation / scale[i];
                row(&mut entries, &mut b, &[(col(i, t), 1.0)], rho(t, i) + d);
                row(&mut entries, &mut b, &[(col(i, t), -1.0)], -rho(t, i) + d);
            }
        }
    }
    if let Some(v) = lim.velocity {
        for t in 0..n - 1 {
            for i in 0..6 {
                let r = v[i] * h / scale[i];
                if fixed[t] && fixed[t + 1] && (rho(t + 1, i) - rho(t, i)).abs() <= r {
                    continue; // a constant constraint that holds
                }
                row(&mut entries, &mut b, &[(col(i, t), -1.0), (col(i, t + 1), 1.0)], r);
                row(&mut entries, &mut b, &[(col(i, t), 1.0), (col(i, t + 1), -1.0)], r);
            }
        }
    }
    if let Some(a) = lim.acceleration {
        for t in 1..n - 1 {
            for i in 0..6 {
                let r = a[i] * h * h / scale[i];
                let all_fixed = fixed[t - 1] && fixed[t] && fixed[t + 1];
                if all_fixed && (rho(t + 1, i) - 2.0 * rho(t, i) + rho(t - 1, i)).abs() <= r {
                    continue; // a constant constraint that holds
                }
                let (l, m, rr) = (col(i, t - 1), col(i, t), col(i, t + 1));
                row(&mut entries, &mut b, &[(l, 1.0), (m, -2.0), (rr, 1.0)], r);
                row(&mut entries, &mut b, &[(l, -1.0), (m, 2.0), (rr, -1.0)], r);
            }
        }
    }
    if b.len() > start {
        cones.push(SupportedConeT::NonnegativeConeT(b.len() - start));
    }
    // 3. second-order cones: s = (eps, J S u - J (r - c)) so that ||J (q - r)|| <= eps.
    for (t, s) in problem.samples.iter().enumerate() {
        let SampleKind::Tracking { jacobian } = &s.kind else {
            continue;
        };
        for (first, eps) in [(0usize, settings.max_position_deviation), (3, settings.max_orientation_deviation)] {
            row(&mut entries, &mut b, &[], eps);
            for k in first..first + 3 {
                let coefs: Vec<(usize, f64)> =
                    (0..6).map(|i| (col(i, t), jacobian[(k, i)] * scale[i])).collect();
                let rhs: f64 = (0..6).map(|i| jacobian[(k, i)] * (s.reference[i] - centre[i])).sum();
                row(&mut entries, &mut b, &coefs, rhs);
            }
            cones.push(SupportedConeT::SecondOrderConeT(4));
        }
    }
    let a = csc_from_row_ordered(b.len(), nv, &entries);
    Ok(ConicProgram { p, c, a, b, cones, centre, scale, n })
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
    for j in 0..m.n {
        for k in m.colptr[j]..m.colptr[j + 1] {
            d[m.rowval[k]][j] += m.nzval[k];
        }
    }
    d
}
