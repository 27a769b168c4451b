//! Assembly of one switch window's conic program, directly as Clarabel's sparse CSC matrices.
//!
//! Clarabel solves `min 1/2 x' P x + c' x  s.t.  A x + s = b, s in K` with `P` upper triangular.
//!
//! **Scaling.** Joint `i` is measured in units `s_i = a_i h^2` (its acceleration limit over one
//! sample step `h`), or `v_i h` without a positive acceleration limit, or the trust region
//! `max_joint_deviation` without either (1 rad, the earlier choice, left a window of millimetre
//! motions so badly scaled that Clarabel stopped with insufficient progress),
//! relative to a smooth guess `g_t` (the reference on fixed and tracking samples, a quintic
//! rest-to-rest blend across each run of free samples): `x_{i,t} = (q_{i,t} - g_{i,t}) / s_i`; time
//! is measured in samples. Rate limits are then O(1), and Clarabel's tolerances mean something
//! (deps.md: unscaled, the objective was ~1e-7). Measuring from the guess makes a fixed sample's
//! value 0 and the constant the objective leaves out at most 1 (the guess's jerk term, normalised
//! below): measured from one centre, that constant was ~1e5 and more, and Clarabel's relative gap
//! tolerance, applied to an objective that large, accepted points 1e-3 worse than optimal.
//!
//! **Variables.** Per joint, in joint-major blocks, the positions `u_t` of the samples that are not
//! fixed (a fixed sample's value is a constant: its terms go to `c`, `b` and the dropped constant
//! of the objective, so the solution holds it exactly); then, for the
//! third differences whose stencil touches a free sample, lifted scaled jerks `sigma j_t = u_{t+3}
//! - 3 u_{t+2} + 3 u_{t+1} - u_t`, tied by equality rows. Every other jerk term is written on the
//! positions directly, so `P` is banded (bandwidth 3 inside each joint's block) plus a diagonal.
//! Why the mix: on tracking samples the deviation term keeps the banded `P` well conditioned, and
//! writing the jerks there on the positions makes the KKT system `12` rows per stencil smaller,
//! which roughly halves each interior-point iteration on the small relaxations of
//! [`super::solve`]. On a run of free samples nothing but `D3' D3` is left, whose condition number
//! grows like `m^6` for `m` samples: written on positions, a 200-sample rest-to-rest move stalled
//! at Clarabel's iteration limit; lifted, `P` is diagonal there and it converges in ~20 iterations.
//!
//! **Objective.** `kappa (w_jerk sum_t sum_i j_{i,t}^2 + w_dev sum_{tracking t} sum_i x_{i,t}^2)`,
//! `j = D3 (x + g / s)` the scaled jerk, `kappa = 1 / J0` with `J0` the jerk term at the guess (see
//! [`ConicProgram::objective_scale`]), and `sigma = sqrt(J0 / w_jerk)`, so that the jerk term is 1 at
//! the guess and `P`'s lifted-jerk entries are 2. The reported objective omits the constant part of
//! the jerk terms written on positions, `kappa w_jerk |D3 g / s|^2` over those stencils, which lies
//! in `[0, 1]`.
//!
//! **Constraints**, in this row order (the cone list follows it):
//! 1. `ZeroCone`: the definitions of the lifted jerks (fixed samples are not variables);
//! 2. `NonnegativeCone`: position limits on non-fixed samples, intersected on tracking samples with
//!    a per-joint trust region `|q - r| <= max_joint_deviation`; velocity `|u_{t+1} - u_t| <=
//!    v_i h / s_i`, acceleration `|u_{t+2} - 2 u_{t+1} + u_t| <= a_i h^2 / s_i` and jerk
//!    `|u_{t+3} - 3 u_{t+2} + 3 u_{t+1} - u_t| <= j_i h^3 / s_i` (on the lifted jerk variable where
//!    the stencil has one: `|sigma j| <= j_i h^3 / s_i`) on every
//!    difference that involves a non-fixed sample and is not already implied by the samples' boxes
//!    (pinned: the value; tracking: the trust region, or the tighter per-joint bound the two tool
//!    cones imply, see [`cone_joint_bound`]), e.g. `|r_{t+1} - r_t| + 2 max_joint_deviation <=
//!    v_i h` (with a relative margin of 1e-3): such a row can never be active, and leaving it out
//!    keeps the program small. For the same reason a tracking sample's trust-region row is left out
//!    where the cones already imply it. A difference of fixed samples only is a constant: a row for
//!    it would make the window infeasible when the pinned values sit on a limit up to the previous
//!    solve's tolerance) or when the reference itself is too fast there; such a constant is not
//!    the window's to change, and the trajectory's verification reports it;
//! 3. per tracking sample two `SecondOrderCone(4)`: `|| J_p (q - r) || <= eps_p` (metres) and
//!    `|| J_w (q - r) || <= eps_w` (radians), `J` the 6x6 base-frame Jacobian at the reference `r`.
//!
//! Every row is kept in row-major form with a [`RowTag`] saying which limit, joint and sample it is
//! about, so that [`ConicProgram::relaxation`] can hand Clarabel any subset of the inequality rows
//! and cones (the working-set method of [`super::solve`]) and [`ConicProgram::slacks`] can check the
//! rows left out.

use clarabel::algebra::CscMatrix;
use clarabel::solver::SupportedConeT;
use nalgebra::Matrix6;

use crate::error::{check_finite, Error, Result};
use crate::robot::{JointLimit, Joints};

use super::settings::WindowSettings;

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
    /// Jerk magnitude limits, rad/s^3 (`None`: unconstrained), on third differences.
    pub jerk: Option<[f64; 6]>,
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

/// Which limit an inequality row or cone expresses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RowKind {
    /// Upper position bound (limit or trust region), on one sample.
    PositionMax,
    /// Lower position bound (limit or trust region), on one sample.
    PositionMin,
    /// `u_{t+1} - u_t <= bound`.
    VelocityMax,
    /// `u_t - u_{t+1} <= bound`.
    VelocityMin,
    /// `u_t - 2 u_{t+1} + u_{t+2} <= bound`.
    AccelerationMax,
    /// `-(u_t - 2 u_{t+1} + u_{t+2}) <= bound`.
    AccelerationMin,
    /// `u_{t+3} - 3 u_{t+2} + 3 u_{t+1} - u_t <= bound` (on the lifted jerk where there is one).
    JerkMax,
    /// `-(u_{t+3} - 3 u_{t+2} + 3 u_{t+1} - u_t) <= bound`.
    JerkMin,
    /// The tool-position cone of a tracking sample (4 rows; `joint` is unused).
    PositionCone,
    /// The tool-orientation cone of a tracking sample (4 rows; `joint` is unused).
    OrientationCone,
}

impl RowKind {
    /// Number of kinds ([`RowKind::group`] is below it).
    pub const GROUPS: usize = 10;

    /// Index of the kind among the inequality kinds (0..8), or 8 and 9 for the two cones.
    pub fn group(self) -> usize {
        match self {
            RowKind::PositionMax => 0,
            RowKind::PositionMin => 1,
            RowKind::VelocityMax => 2,
            RowKind::VelocityMin => 3,
            RowKind::AccelerationMax => 4,
            RowKind::AccelerationMin => 5,
            RowKind::JerkMax => 6,
            RowKind::JerkMin => 7,
            RowKind::PositionCone => 8,
            RowKind::OrientationCone => 9,
        }
    }
}

/// What one inequality row or one cone is about: its kind, joint and first sample of its stencil.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RowTag {
    /// The limit it expresses.
    pub kind: RowKind,
    /// The joint (0-based; 0 for cones, which involve all six).
    pub joint: usize,
    /// The first window sample its stencil touches.
    pub sample: usize,
}

/// The assembled program, with the scaling needed to read the solution back.
///
/// The constraint rows are stored row-major: `equalities` equality rows (the lifted jerks'
/// definitions) first, then one inequality row
/// per entry of [`ConicProgram::inequalities`], then four rows per entry of
/// [`ConicProgram::cone_tags`].
#[derive(Debug, Clone)]
pub struct ConicProgram {
    /// Upper-triangular quadratic term `P` ([`ConicProgram::variables`] square: banded on each
    /// joint's positions, diagonal on the lifted jerks).
    pub p: CscMatrix<f64>,
    /// Linear term `c`.
    pub c: Vec<f64>,
    /// Number of equality rows: the definitions of the lifted jerks.
    pub equalities: usize,
    /// Per joint and sample (`i * n + t`), the index of its position variable, `usize::MAX` for a
    /// fixed sample.
    position_var: Vec<usize>,
    /// Number of position variables.
    positions: usize,
    /// Per sample, its pinned joint vector (radians) if it is fixed.
    fixed: Vec<Option<Joints>>,
    /// Per inequality row, what it is about.
    pub inequalities: Vec<RowTag>,
    /// Per inequality row, the size of its limit in scaled units: the rate bound for a velocity or
    /// acceleration row, the joint's range (pi when one-sided) for a position row; the scale a
    /// row's slack is judged on.
    pub limits: Vec<f64>,
    /// Per second-order cone, what it is about.
    pub cone_tags: Vec<RowTag>,
    /// Row-major storage of every row: row `r`'s entries are `row_start[r]..row_start[r + 1]` of
    /// `cols` and `vals`.
    row_start: Vec<usize>,
    cols: Vec<usize>,
    vals: Vec<f64>,
    /// Right-hand side `b` of every row.
    pub b: Vec<f64>,
    /// Per sample, the origin `g_t` the variables are measured from (the smooth guess), radians.
    pub origin: Vec<Joints>,
    /// Per-joint scale `s_i`, radians per unit.
    pub scale: Joints,
    /// Factor `kappa` the objective is multiplied by: `1 / J0`, `J0` the jerk term at a smooth
    /// guess (reference on fixed and tracking samples, a quintic rest-to-rest blend across each run
    /// of free samples), floored at [`JERK_FLOOR`].
    pub objective_scale: f64,
    /// Number of samples `n`.
    pub n: usize,
    /// First samples `t` of the lifted third differences (see the module docs); joint `i`'s lifted
    /// jerk `k` is variable [`ConicProgram::jerk_index`].
    pub lifted: Vec<usize>,
    /// Scale `sigma` of the lifted jerk variables (`sigma j = D3 u` on the stencil).
    pub jerk_scale: f64,
}

/// A program in Clarabel's form: `A`, `b` and the cone list.
#[derive(Debug, Clone)]
pub struct Constraints {
    /// Constraint matrix `A`.
    pub a: CscMatrix<f64>,
    /// Right-hand side `b`.
    pub b: Vec<f64>,
    /// Cones, in row order.
    pub cones: Vec<SupportedConeT<f64>>,
}

impl ConicProgram {
    /// Index of joint `i`'s position at sample `t` in `x`, `None` for a fixed sample.
    pub fn position_index(&self, i: usize, t: usize) -> Option<usize> {
        let v = self.position_var[i * self.n + t];
        (v != usize::MAX).then_some(v)
    }

    /// Number of variables: positions of the samples that are not fixed, then the lifted jerks.
    pub fn variables(&self) -> usize {
        self.positions + 6 * self.lifted.len()
    }

    /// Per joint, the range of its position variables in `x` (consecutive, in sample order).
    pub fn position_blocks(&self) -> Vec<std::ops::Range<usize>> {
        let per = self.positions / 6;
        (0..6).map(|i| i * per..(i + 1) * per).collect()
    }

    /// Index of joint `i`'s `k`-th lifted jerk in `x`.
    pub fn jerk_index(&self, i: usize, k: usize) -> usize {
        self.positions + i * self.lifted.len() + k
    }

    /// Joint `i` at sample `t` of the point `x`, scaled units (a fixed sample's pinned value).
    fn position(&self, x: &[f64], i: usize, t: usize) -> f64 {
        match (self.position_index(i, t), &self.fixed[t]) {
            (Some(v), _) => x[v],
            (None, Some(q)) => (q[i] - self.origin[t][i]) / self.scale[i],
            (None, None) => unreachable!("a sample without a variable is fixed"),
        }
    }

    /// Joint vectors (radians) of a solution vector `x`.
    ///
    /// # Example
    /// See [`assemble`].
    pub fn joints(&self, x: &[f64]) -> Vec<Joints> {
        (0..self.n)
            .map(|t| match self.fixed[t] {
                Some(q) => q,
                None => std::array::from_fn(|i| self.origin[t][i] + self.scale[i] * self.position(x, i, t)),
            })
            .collect()
    }

    /// The variable vector of joint vectors `q` (radians, one per sample; the values at fixed
    /// samples are ignored, the pinned ones count), with the lifted jerks filled in consistently:
    /// the inverse of [`ConicProgram::joints`] on the samples that are not fixed.
    pub fn scaled(&self, q: &[Joints]) -> Vec<f64> {
        let mut x = vec![0.0; self.variables()];
        for i in 0..6 {
            for (t, qt) in q.iter().enumerate().take(self.n) {
                if let Some(v) = self.position_index(i, t) {
                    x[v] = (qt[i] - self.origin[t][i]) / self.scale[i];
                }
            }
            for (k, &t) in self.lifted.iter().enumerate() {
                let d3: f64 = (0..4)
                    .map(|a| JERK[a] * (self.position(&x, i, t + a) + self.origin[t + a][i] / self.scale[i]))
                    .sum();
                x[self.jerk_index(i, k)] = d3 / self.jerk_scale;
            }
        }
        x
    }

    /// The whole program's constraints.
    ///
    /// # Complexity
    /// `O(nnz(A))`.
    pub fn full(&self) -> Constraints {
        self.relaxation(&vec![true; self.inequalities.len()], &vec![true; self.cone_tags.len()])
    }

    /// The constraints with only the inequality rows `keep_rows[k]` and the cones `keep_cones[k]`
    /// (the equality rows are always kept), in the row order of the whole program.
    ///
    /// # Complexity
    /// `O(nnz)` of the kept rows plus `O(6 n)`.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::JointLimit;
    /// use ikpath::trajectory::window::{assemble, SampleKind, WindowLimits, WindowProblem, WindowSample};
    /// let fixed = |v: f64| WindowSample { reference: [v; 6], kind: SampleKind::Fixed };
    /// let free = WindowSample { reference: [0.0; 6], kind: SampleKind::Free };
    /// let samples = vec![fixed(0.0), fixed(0.0), fixed(0.0), free, free, fixed(1.0), fixed(1.0), fixed(1.0)];
    /// let limits = WindowLimits { position: [JointLimit::NONE; 6], velocity: None, acceleration: Some([10.0; 6]), jerk: None };
    /// let prog = assemble(&WindowProblem { h: 0.1, samples, limits }, &Default::default()).unwrap();
    /// let all = prog.full();
    /// let none = prog.relaxation(&vec![false; prog.inequalities.len()], &[]);
    /// assert_eq!(all.a.m, prog.equalities + prog.inequalities.len());
    /// assert_eq!(none.a.m, prog.equalities);
    /// ```
    pub fn relaxation(&self, keep_rows: &[bool], keep_cones: &[bool]) -> Constraints {
        let ni = self.inequalities.len();
        let mut rows: Vec<usize> = (0..self.equalities).collect();
        rows.extend(
            (0..ni)
                .filter(|&k| keep_rows.get(k).copied().unwrap_or(false))
                .map(|k| self.equalities + k),
        );
        let kept_ineq = rows.len() - self.equalities;
        let mut cones = vec![SupportedConeT::ZeroConeT(self.equalities)];
        if kept_ineq > 0 {
            cones.push(SupportedConeT::NonnegativeConeT(kept_ineq));
        }
        let first_cone_row = self.equalities + ni;
        for (k, _) in self.cone_tags.iter().enumerate() {
            if keep_cones.get(k).copied().unwrap_or(false) {
                rows.extend((0..4).map(|r| first_cone_row + 4 * k + r));
                cones.push(SupportedConeT::SecondOrderConeT(4));
            }
        }
        if self.equalities == 0 {
            cones.remove(0);
        }
        let b = rows.iter().map(|&r| self.b[r]).collect();
        Constraints {
            a: self.csc_of_rows(&rows),
            b,
            cones,
        }
    }

    /// `b - A x` for every row of the whole program (equality, inequality and cone rows, in order).
    ///
    /// # Complexity
    /// `O(nnz(A))`.
    pub fn residuals(&self, x: &[f64]) -> Vec<f64> {
        (0..self.b.len())
            .map(|r| {
                let span = self.row_start[r]..self.row_start[r + 1];
                self.b[r]
                    - self.cols[span.clone()]
                        .iter()
                        .zip(&self.vals[span])
                        .map(|(&j, &v)| v * x[j])
                        .sum::<f64>()
            })
            .collect()
    }

    /// At `x`: per inequality row its slack (`>= 0` when satisfied) and per cone `s_0 - ||s_1..3||`
    /// (`>= 0` when satisfied), both in the row's own units.
    ///
    /// # Complexity
    /// `O(nnz(A))`.
    pub fn slacks(&self, x: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let s = self.residuals(x);
        let ni = self.inequalities.len();
        let rows = s[self.equalities..self.equalities + ni].to_vec();
        let cones = s[self.equalities + ni..]
            .chunks_exact(4)
            .map(|c| c[0] - (c[1] * c[1] + c[2] * c[2] + c[3] * c[3]).sqrt())
            .collect();
        (rows, cones)
    }

    /// CSC matrix of the listed rows (in that order).
    fn csc_of_rows(&self, rows: &[usize]) -> CscMatrix<f64> {
        let nv = self.variables();
        let mut colptr = vec![0usize; nv + 1];
        for &r in rows {
            for &j in &self.cols[self.row_start[r]..self.row_start[r + 1]] {
                colptr[j + 1] += 1;
            }
        }
        for j in 0..nv {
            colptr[j + 1] += colptr[j];
        }
        let nnz = colptr[nv];
        let mut next = colptr.clone();
        let mut rowval = vec![0usize; nnz];
        let mut nzval = vec![0.0; nnz];
        for (new, &r) in rows.iter().enumerate() {
            for k in self.row_start[r]..self.row_start[r + 1] {
                let j = self.cols[k];
                rowval[next[j]] = new;
                nzval[next[j]] = self.vals[k];
                next[j] += 1;
            }
        }
        CscMatrix::new(rows.len(), nv, colptr, rowval, nzval)
    }
}

/// Smallest `J0` used to normalise the objective (scaled units): a window whose smooth guess has
/// less jerk than this (a quadratic reference has none) is normalised as if it had this much.
pub const JERK_FLOOR: f64 = 1e-9;

/// Relative margin by which a row must be implied by other rows to be left out: the rows hold to
/// the solver's feasibility tolerance, far below this.
const IMPLIED_MARGIN: f64 = 1e-3;

/// The third-difference coefficients on samples `t..t+3`.
const JERK: [f64; 4] = [-1.0, 3.0, -3.0, 1.0];

/// Per joint, a bound on `|q_i - r_i|` that the two tool cones of a tracking sample imply:
/// `||J_p dq|| <= eps_p` and `||J_w dq|| <= eps_w` give `dq = M (y_p, y_w)` with `M = (D J)^-1`,
/// `D = diag(1/eps_p I, 1/eps_w I)` and `||y_p||, ||y_w|| <= 1`, so `|dq_i| <= ||M_i,p|| + ||M_i,w||`
/// (the norms of row `i`'s two halves). Infinite where `J` is singular (to working precision).
///
/// # Example
/// ```
/// use nalgebra::Matrix6;
/// use ikpath::trajectory::window::cone_joint_bound;
/// // J = I: joint i moves the tool by dq_i (m or rad), so |dq| <= eps per joint.
/// let b = cone_joint_bound(&Matrix6::identity(), 1e-3, 5e-3);
/// assert!((b[0] - 1e-3).abs() < 1e-15 && (b[5] - 5e-3).abs() < 1e-15);
/// assert!(cone_joint_bound(&Matrix6::zeros(), 1e-3, 5e-3)[0].is_infinite());
/// ```
pub fn cone_joint_bound(jacobian: &Matrix6<f64>, eps_p: f64, eps_w: f64) -> Joints {
    let mut dj = *jacobian;
    for k in 0..6 {
        let w = if k < 3 { eps_p } else { eps_w };
        for i in 0..6 {
            dj[(k, i)] /= w;
        }
    }
    // A near-singular J gives a huge inverse, hence a huge (never binding) bound: sound either way,
    // as the bound only decides whether a row may be left out.
    match dj.try_inverse() {
        Some(m) if m.iter().all(|v| v.is_finite()) => std::array::from_fn(|i| {
            let half = |cols: std::ops::Range<usize>| cols.map(|c| m[(i, c)] * m[(i, c)]).sum::<f64>().sqrt();
            half(0..3) + half(3..6)
        }),
        _ => [f64::INFINITY; 6],
    }
}

/// Assembles the window's program (see the module docs for the formulation).
///
/// # Errors
/// [`Error::InvalidSetting`] for fewer than 4 samples, a non-positive step, a negative or NaN rate
/// limit, or invalid settings; [`Error::NonFinite`] for a NaN in a reference or Jacobian.
///
/// # Complexity
/// `O(n)` time and memory: `P` is banded, every row has at most 6 entries.
///
/// # Example
/// ```
/// use ikpath::robot::JointLimit;
/// use ikpath::trajectory::window::{assemble, SampleKind, WindowLimits, WindowProblem, WindowSample};
/// let fixed = |v: f64| WindowSample { reference: [v; 6], kind: SampleKind::Fixed };
/// let free = WindowSample { reference: [0.0; 6], kind: SampleKind::Free };
/// let samples = vec![fixed(0.0), fixed(0.0), fixed(0.0), free, free, fixed(1.0), fixed(1.0), fixed(1.0)];
/// let limits = WindowLimits { position: [JointLimit::NONE; 6], velocity: None, acceleration: Some([10.0; 6]), jerk: None };
/// let prog = assemble(&WindowProblem { h: 0.1, samples, limits }, &Default::default()).unwrap();
/// // 2 positions (6 samples are fixed) and 5 lifted jerks (every stencil touches a free sample)
/// assert_eq!(prog.p.n, 6 * (2 + 5));
/// let back = prog.joints(&prog.scaled(&[[0.5; 6]; 8]));
/// assert!((back[3][2] - 0.5).abs() < 1e-12);
/// ```
pub fn assemble(problem: &WindowProblem, settings: &WindowSettings) -> Result<ConicProgram> {
    settings.validate()?;
    let n = problem.samples.len();
    if n < 4 {
        return Err(Error::invalid_setting(
            "window.samples",
            n,
            "a window needs at least 4 samples (one third difference)",
        ));
    }
    let h = problem.h;
    if !(h.is_finite() && h > 0.0) {
        return Err(Error::invalid_setting(
            "window.h",
            h,
            "the sample step must be a positive number of seconds",
        ));
    }
    for s in &problem.samples {
        check_finite("window.reference", &s.reference)?;
        if let SampleKind::Tracking { jacobian } = &s.kind {
            check_finite("window.jacobian", jacobian.as_slice())?;
        }
    }
    let lim = &problem.limits;
    for (what, rates) in [
        ("velocity", &lim.velocity),
        ("acceleration", &lim.acceleration),
        ("jerk", &lim.jerk),
    ] {
        if let Some(r) = rates {
            if let Some(i) = (0..6).find(|&i| !(r[i].is_finite() && r[i] >= 0.0)) {
                return Err(Error::invalid_setting(
                    format!("window.limits.{what}[{i}]"),
                    r[i],
                    "a rate limit must be finite and >= 0",
                ));
            }
        }
    }
    let scale: Joints = std::array::from_fn(|i| {
        let a = lim.acceleration.map_or(0.0, |a| a[i] * h * h);
        let v = lim.velocity.map_or(0.0, |v| v[i] * h);
        if a > 0.0 {
            a
        } else if v > 0.0 {
            v
        } else {
            settings.max_joint_deviation
        }
    });
    let uq = |i: usize, t: usize| i * n + t;
    let fixed: Vec<bool> = problem.samples.iter().map(|s| s.kind == SampleKind::Fixed).collect();
    let (wj, wd) = (settings.jerk_weight, settings.deviation_weight);

    // ---- the origin (smooth guess) and the normalisation from its jerk ----
    let guess = smooth_guess(problem);
    // scaled reference relative to the origin (0 wherever the guess is the reference)
    let rho = |t: usize, i: usize| (problem.samples[t].reference[i] - guess[t][i]) / scale[i];
    // the guess's scaled third difference on stencil t
    let d3g = |i: usize, t: usize| -> f64 { (0..4).map(|a| JERK[a] * guess[t + a][i] / scale[i]).sum() };
    let mut j0 = 0.0;
    for t in 0..n - 3 {
        for i in 0..6 {
            j0 += wj * d3g(i, t).powi(2);
        }
    }
    let j0 = j0.max(JERK_FLOOR);
    let kappa = 1.0 / j0;
    let sigma = (j0 / wj).sqrt();
    let free = |t: usize| problem.samples[t].kind == SampleKind::Free;
    let lifted: Vec<usize> = (0..n - 3).filter(|&t| (t..t + 4).any(free)).collect();
    let nl = lifted.len();
    // Variables: positions of the samples that are not fixed (joint-major), then the lifted jerks.
    // `uq` indexes every joint and sample; `var[uq]` is its variable, or MAX for a fixed sample,
    // whose scaled value `pinned[uq]` enters as a constant.
    let mut var = vec![usize::MAX; 6 * n];
    let mut positions = 0;
    for i in 0..6 {
        for t in (0..n).filter(|&t| !fixed[t]) {
            var[uq(i, t)] = positions;
            positions += 1;
        }
    }
    let pinned: Vec<f64> = (0..6 * n).map(|u| rho(u % n, u / n)).collect();
    let nv = positions + 6 * nl;
    let uj = |i: usize, k: usize| 6 * n + i * nl + k; // a lifted jerk in the `uq` numbering
    let map = |u: usize| if u < 6 * n { var[u] } else { positions + (u - 6 * n) };

    // ---- objective: P = 2 kappa (wj D3'D3 + wd E) on positions (banded) + 2 on lifted jerks ----
    // band[t][d] = P[t - d][t] inside one joint's block (the same for every joint but the diagonal).
    let mut band = vec![[0.0f64; 4]; n];
    for r in (0..n - 3).filter(|&r| !(r..r + 4).any(free)) {
        for a in 0..4 {
            for b in a..4 {
                band[r + b][b - a] += 2.0 * kappa * wj * JERK[a] * JERK[b];
            }
        }
    }
    let mut c = vec![0.0; nv];
    // the cross term 2 kappa wj (D3 g/s)' D3 x of every stencil written on positions
    for r in (0..n - 3).filter(|&r| !(r..r + 4).any(free)) {
        for i in 0..6 {
            let d = d3g(i, r);
            for a in 0..4 {
                if !fixed[r + a] {
                    c[var[uq(i, r + a)]] += 2.0 * kappa * wj * d * JERK[a];
                }
            }
        }
    }
    let mut p_colptr = Vec::with_capacity(nv + 1);
    let mut p_rowval = Vec::with_capacity(4 * nv);
    let mut p_nzval = Vec::with_capacity(4 * nv);
    p_colptr.push(0);
    for i in 0..6 {
        // `P`'s columns of a fixed sample vanish: an off-diagonal entry `v` between it and a
        // variable `x` contributes `v pin x` to the objective, a linear term.
        for t in 0..n {
            if fixed[t] {
                continue;
            }
            let tracking = matches!(problem.samples[t].kind, SampleKind::Tracking { .. });
            for d in (0..4.min(t + 1)).rev() {
                let mut v = band[t][d];
                if d == 0 && tracking {
                    v += 2.0 * kappa * wd;
                }
                if v == 0.0 {
                    continue;
                }
                if fixed[t - d] {
                    c[var[uq(i, t)]] += v * pinned[uq(i, t - d)];
                } else {
                    p_rowval.push(var[uq(i, t - d)]);
                    p_nzval.push(v);
                }
            }
            for d in 1..4 {
                if t + d < n && fixed[t + d] && band[t + d][d] != 0.0 {
                    c[var[uq(i, t)]] += band[t + d][d] * pinned[uq(i, t + d)];
                }
            }
            if tracking {
                c[var[uq(i, t)]] -= 2.0 * kappa * wd * rho(t, i);
            }
            p_colptr.push(p_rowval.len());
        }
    }
    for j in positions..nv {
        p_rowval.push(j);
        p_nzval.push(2.0 * kappa * wj * sigma * sigma); // = 2
        p_colptr.push(p_rowval.len());
    }
    let p = CscMatrix::new(nv, nv, p_colptr, p_rowval, p_nzval);

    // ---- constraints, row by row ----
    let mut rows = RowBuilder {
        row_start: vec![0],
        cols: Vec::new(),
        vals: Vec::new(),
        b: Vec::new(),
        var: &map,
        pinned: &pinned,
    };
    // 1. equalities: the lifted jerks' definitions
    for i in 0..6 {
        for (k, &t) in lifted.iter().enumerate() {
            let mut coefs = [(0, 0.0); 5];
            for a in 0..4 {
                coefs[a] = (uq(i, t + a), JERK[a]);
            }
            coefs[4] = (uj(i, k), -sigma);
            rows.push(&coefs, -d3g(i, t));
        }
    }
    let equalities = rows.b.len();
    // 2. inequalities A x <= b
    let mut inequalities = Vec::new();
    let mut limits = Vec::new();
    let (eps_p, eps_w) = (settings.max_position_deviation, settings.max_orientation_deviation);
    // Half-width of each sample's box about its reference (radians): 0 when pinned, the trust
    // region or the cone-implied bound on tracking samples, unbounded on free samples. A row whose
    // stencil the boxes already keep within its limit (with margin) is implied and left out.
    let cone_bound: Vec<Joints> = problem
        .samples
        .iter()
        .map(|s| match &s.kind {
            SampleKind::Tracking { jacobian } => cone_joint_bound(jacobian, eps_p, eps_w),
            _ => [f64::INFINITY; 6],
        })
        .collect();
    let box_half: Vec<Joints> = problem
        .samples
        .iter()
        .zip(&cone_bound)
        .map(|(s, cone)| match s.kind {
            SampleKind::Fixed => [0.0; 6],
            SampleKind::Tracking { .. } => std::array::from_fn(|i| cone[i].min(settings.max_joint_deviation)),
            SampleKind::Free => [f64::INFINITY; 6],
        })
        .collect();
    let range = |i: usize| {
        let w = lim.position[i].width();
        (if w.is_finite() { w } else { std::f64::consts::PI }) / scale[i]
    };
    for t in (0..n).filter(|&t| !fixed[t]) {
        for i in 0..6 {
            // position limits, intersected with the trust region on tracking samples
            let (mut lo, mut hi) = (lim.position[i].min, lim.position[i].max);
            if let SampleKind::Tracking { .. } = problem.samples[t].kind {
                let r = problem.samples[t].reference[i];
                // the trust region, unless the cones already imply it
                let cone = cone_bound[t][i];
                if cone > (1.0 - IMPLIED_MARGIN) * settings.max_joint_deviation {
                    lo = lo.max(r - settings.max_joint_deviation);
                    hi = hi.min(r + settings.max_joint_deviation);
                } else if (r - cone / (1.0 - IMPLIED_MARGIN)) > lo && (r + cone / (1.0 - IMPLIED_MARGIN)) < hi {
                    // the cones keep the joint inside its limits too
                    continue;
                }
            }
            let tag = |kind| RowTag {
                kind,
                joint: i,
                sample: t,
            };
            if hi.is_finite() {
                rows.push(&[(uq(i, t), 1.0)], (hi - guess[t][i]) / scale[i]);
                inequalities.push(tag(RowKind::PositionMax));
                limits.push(range(i));
            }
            if lo.is_finite() {
                rows.push(&[(uq(i, t), -1.0)], -(lo - guess[t][i]) / scale[i]);
                inequalities.push(tag(RowKind::PositionMin));
                limits.push(range(i));
            }
        }
    }
    if let Some(v) = lim.velocity {
        for i in 0..6 {
            let bound = v[i] * h / scale[i];
            let implied = |t: usize| {
                let (r0, r1) = (problem.samples[t].reference[i], problem.samples[t + 1].reference[i]);
                (r1 - r0).abs() + box_half[t][i] + box_half[t + 1][i] <= (1.0 - IMPLIED_MARGIN) * v[i] * h
            };
            for t in (0..n - 1).filter(|&t| !((fixed[t] && fixed[t + 1]) || implied(t))) {
                let dg = (guess[t + 1][i] - guess[t][i]) / scale[i];
                rows.push(&[(uq(i, t), -1.0), (uq(i, t + 1), 1.0)], bound - dg);
                inequalities.push(RowTag {
                    kind: RowKind::VelocityMax,
                    joint: i,
                    sample: t,
                });
                limits.push(bound);
                rows.push(&[(uq(i, t), 1.0), (uq(i, t + 1), -1.0)], bound + dg);
                inequalities.push(RowTag {
                    kind: RowKind::VelocityMin,
                    joint: i,
                    sample: t,
                });
                limits.push(bound);
            }
        }
    }
    if let Some(a) = lim.acceleration {
        for i in 0..6 {
            let bound = a[i] * h * h / scale[i];
            let implied = |t: usize| {
                let r = |k: usize| problem.samples[t + k].reference[i];
                let reach = box_half[t][i] + 2.0 * box_half[t + 1][i] + box_half[t + 2][i];
                (r(2) - 2.0 * r(1) + r(0)).abs() + reach <= (1.0 - IMPLIED_MARGIN) * a[i] * h * h
            };
            for t in (0..n - 2).filter(|&t| !((fixed[t] && fixed[t + 1] && fixed[t + 2]) || implied(t))) {
                let d2 = [(uq(i, t), 1.0), (uq(i, t + 1), -2.0), (uq(i, t + 2), 1.0)];
                let d2g = (guess[t][i] - 2.0 * guess[t + 1][i] + guess[t + 2][i]) / scale[i];
                rows.push(&d2, bound - d2g);
                inequalities.push(RowTag {
                    kind: RowKind::AccelerationMax,
                    joint: i,
                    sample: t,
                });
                limits.push(bound);
                rows.push(&d2.map(|(j, v)| (j, -v)), bound + d2g);
                inequalities.push(RowTag {
                    kind: RowKind::AccelerationMin,
                    joint: i,
                    sample: t,
                });
                limits.push(bound);
            }
        }
    }
    if let Some(jl) = lim.jerk {
        let mut lifted_index = vec![None; n - 3];
        for (k, &t) in lifted.iter().enumerate() {
            lifted_index[t] = Some(k);
        }
        for i in 0..6 {
            let bound = jl[i] * h * h * h; // radians per third difference
            let implied = |t: usize| {
                let r = |k: usize| problem.samples[t + k].reference[i];
                let reach = box_half[t][i] + 3.0 * box_half[t + 1][i] + 3.0 * box_half[t + 2][i] + box_half[t + 3][i];
                (r(3) - 3.0 * r(2) + 3.0 * r(1) - r(0)).abs() + reach <= (1.0 - IMPLIED_MARGIN) * bound
            };
            for t in (0..n - 3).filter(|&t| !((t..t + 4).all(|k| fixed[k]) || implied(t))) {
                let tag = |kind| RowTag {
                    kind,
                    joint: i,
                    sample: t,
                };
                match lifted_index[t] {
                    // sigma j = D3 q / s on a lifted stencil: a bound on one variable
                    Some(k) => {
                        let b = bound / (scale[i] * sigma);
                        rows.push(&[(uj(i, k), 1.0)], b);
                        inequalities.push(tag(RowKind::JerkMax));
                        limits.push(b);
                        rows.push(&[(uj(i, k), -1.0)], b);
                        inequalities.push(tag(RowKind::JerkMin));
                        limits.push(b);
                    }
                    None => {
                        let d3: [(usize, f64); 4] = std::array::from_fn(|a| (uq(i, t + a), JERK[a]));
                        let b = bound / scale[i];
                        rows.push(&d3, b - d3g(i, t));
                        inequalities.push(tag(RowKind::JerkMax));
                        limits.push(b);
                        rows.push(&d3.map(|(j, v)| (j, -v)), b + d3g(i, t));
                        inequalities.push(tag(RowKind::JerkMin));
                        limits.push(b);
                    }
                }
            }
        }
    }
    // 3. second-order cones: s = (eps, J (r - g) - J S x) so that ||J (q - r)|| <= eps.
    let mut cone_tags = Vec::new();
    for (t, s) in problem.samples.iter().enumerate() {
        let SampleKind::Tracking { jacobian } = &s.kind else {
            continue;
        };
        for (first, eps, kind) in [
            (0usize, eps_p, RowKind::PositionCone),
            (3, eps_w, RowKind::OrientationCone),
        ] {
            rows.push(&[], eps);
            for k in first..first + 3 {
                let coefs: [(usize, f64); 6] = std::array::from_fn(|i| (uq(i, t), jacobian[(k, i)] * scale[i]));
                let rhs: f64 = (0..6).map(|i| jacobian[(k, i)] * (s.reference[i] - guess[t][i])).sum();
                rows.push(&coefs, rhs);
            }
            cone_tags.push(RowTag {
                kind,
                joint: 0,
                sample: t,
            });
        }
    }
    let (row_start, cols, vals, b) = (rows.row_start, rows.cols, rows.vals, rows.b);
    Ok(ConicProgram {
        p,
        c,
        equalities,
        position_var: var,
        positions,
        fixed: problem
            .samples
            .iter()
            .map(|s| (s.kind == SampleKind::Fixed).then_some(s.reference))
            .collect(),
        inequalities,
        limits,
        cone_tags,
        row_start,
        cols,
        vals,
        b,
        origin: guess,
        scale,
        objective_scale: kappa,
        n,
        lifted,
        jerk_scale: sigma,
    })
}

/// Row-major accumulation of constraint rows, with coefficients given in the `uq` numbering of
/// [`assemble`]: a fixed sample's term moves to the right-hand side, zero coefficients are dropped.
struct RowBuilder<'a> {
    row_start: Vec<usize>,
    cols: Vec<usize>,
    vals: Vec<f64>,
    b: Vec<f64>,
    /// Variable of a `uq` index (`usize::MAX` for a fixed sample).
    var: &'a dyn Fn(usize) -> usize,
    /// Scaled pinned value of each position `uq` index.
    pinned: &'a [f64],
}

impl RowBuilder<'_> {
    fn push(&mut self, coefs: &[(usize, f64)], rhs: f64) {
        let mut rhs = rhs;
        for &(u, v) in coefs {
            if v == 0.0 {
                continue;
            }
            match (self.var)(u) {
                usize::MAX => rhs -= v * self.pinned[u],
                j => {
                    self.cols.push(j);
                    self.vals.push(v);
                }
            }
        }
        self.row_start.push(self.cols.len());
        self.b.push(rhs);
    }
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
