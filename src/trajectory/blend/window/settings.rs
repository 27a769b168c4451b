//! The blend window's settings (the conic solver's and the window's own) and its status.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Which sparse LDL factorisation Clarabel uses.
///
/// QDLDL is Clarabel's built-in pure-Rust factorisation and always available. Clarabel's faer
/// backend ([`LinearSolver::Faer`]) needs ikpath's cargo feature `faer-sparse` (which enables
/// Clarabel's feature of that name and pulls in a second faer, 0.21, next to ikpath's 0.24); it is
/// off by default.
///
/// # Example
/// ```
/// use ikpath::trajectory::window::{LinearSolver, WindowSettings};
/// assert_eq!(LinearSolver::Qdldl.method(), "qdldl");
/// let mut s = WindowSettings::default();
/// s.solver.linear_solver = LinearSolver::Faer;
/// // Accepted exactly when the crate is built with `--features faer-sparse`.
/// assert_eq!(s.validate().is_ok(), LinearSolver::Faer.is_available());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LinearSolver {
    /// Clarabel's choice (`"auto"`): QDLDL without the `faer-sparse` feature; with it, Clarabel
    /// 0.11.1 picks QDLDL when the AMD-ordered factor needs fewer than 40 flops per nonzero, faer
    /// otherwise (the banded smoothing windows stay on QDLDL by that rule).
    #[default]
    Auto,
    /// Clarabel's QDLDL.
    Qdldl,
    /// Clarabel's faer-based sparse LDL (`"faer"`). Available only when ikpath is built with
    /// `--features faer-sparse`; without it, [`WindowSettings::validate`] refuses it with
    /// [`Error::InvalidSetting`] naming `solver.linear_solver` (never a panic).
    Faer,
}

impl LinearSolver {
    /// Clarabel's `direct_solve_method` string.
    pub fn method(self) -> &'static str {
        match self {
            LinearSolver::Auto => "auto",
            LinearSolver::Qdldl => "qdldl",
            LinearSolver::Faer => "faer",
        }
    }

    /// Whether this build can use the backend: always for [`LinearSolver::Auto`] and
    /// [`LinearSolver::Qdldl`]; for [`LinearSolver::Faer`] only with the `faer-sparse` feature.
    pub fn is_available(self) -> bool {
        match self {
            LinearSolver::Auto | LinearSolver::Qdldl => true,
            LinearSolver::Faer => cfg!(feature = "faer-sparse"),
        }
    }
}

/// Settings passed to Clarabel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverSettings {
    /// Maximum interior-point iterations.
    pub max_iter: u32,
    /// Absolute duality-gap tolerance (in the scaled units of [`problem`]).
    pub tol_gap_abs: f64,
    /// Relative duality-gap tolerance.
    pub tol_gap_rel: f64,
    /// Feasibility tolerance.
    pub tol_feas: f64,
    /// Linear-solver backend.
    pub linear_solver: LinearSolver,
    /// Clarabel's iterative refinement of every KKT solve. Off by default: on the benchmark
    /// window it took half the solve time (up to 10 extra triangular solves and products per KKT
    /// solve, to a relative residual of 1e-13) and changed the objective by 1e-13 relative, the
    /// iteration count not at all; the verification checks the result either way.
    pub iterative_refinement: bool,
    /// Solve each window by the working-set method of [`solve_window`] (on by default): Clarabel
    /// gets the rows likely to bind, and the rows left out are checked and added until none is
    /// violated, which gives the same optimum as the whole program, several times faster. Off:
    /// every window is solved whole (for comparison and tests).
    pub working_set: bool,
}

impl Default for SolverSettings {
    /// Clarabel's own defaults (200 iterations, 1e-8 tolerances), automatic backend, no
    /// iterative refinement.
    fn default() -> Self {
        SolverSettings {
            max_iter: 200,
            tol_gap_abs: 1e-8,
            tol_gap_rel: 1e-8,
            tol_feas: 1e-8,
            linear_solver: LinearSolver::Auto,
            iterative_refinement: false,
            working_set: true,
        }
    }
}

/// Settings of the window program. Plain data with [`WindowSettings::validate`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WindowSettings {
    /// Weight of squared third differences (scaled units, see [`problem`]), `> 0`.
    pub jerk_weight: f64,
    /// Weight of squared deviation from the references on tracking samples (scaled units), `>= 0`.
    pub deviation_weight: f64,
    /// Bound on the linearised tool-point deviation on tracking samples, metres.
    pub max_position_deviation: f64,
    /// Bound on the linearised tool orientation deviation on tracking samples, radians.
    pub max_orientation_deviation: f64,
    /// Per-joint trust region on tracking samples, radians: `|q - q_ref| <=` this. It keeps the
    /// linearisation of the tool-deviation cones valid (the deviation is verified by true FK).
    pub max_joint_deviation: f64,
    /// Clarabel's settings.
    pub solver: SolverSettings,
}

impl Default for WindowSettings {
    fn default() -> Self {
        WindowSettings {
            jerk_weight: 1.0,
            deviation_weight: 1e-2,
            max_position_deviation: 1e-3,
            max_orientation_deviation: 5e-3,
            max_joint_deviation: 0.02,
            solver: SolverSettings::default(),
        }
    }
}

impl WindowSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field.
    ///
    /// # Example
    /// ```
    /// let mut s = ikpath::trajectory::window::WindowSettings::default();
    /// assert!(s.validate().is_ok());
    /// s.max_position_deviation = -1.0;
    /// assert!(s.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, value: String, reason: &str| Err(Error::invalid_setting(field, value, reason));
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if !pos(self.jerk_weight) {
            return bad("jerk_weight", self.jerk_weight.to_string(), "must be finite and > 0");
        }
        if !(self.deviation_weight.is_finite() && self.deviation_weight >= 0.0) {
            return bad(
                "deviation_weight",
                self.deviation_weight.to_string(),
                "must be finite and >= 0",
            );
        }
        for (f, v) in [
            ("max_position_deviation", self.max_position_deviation),
            ("max_orientation_deviation", self.max_orientation_deviation),
            ("max_joint_deviation", self.max_joint_deviation),
            ("solver.tol_gap_abs", self.solver.tol_gap_abs),
            ("solver.tol_gap_rel", self.solver.tol_gap_rel),
            ("solver.tol_feas", self.solver.tol_feas),
        ] {
            if !pos(v) {
                return bad(f, v.to_string(), "must be finite and > 0");
            }
        }
        if self.solver.max_iter == 0 {
            return bad("solver.max_iter", "0".into(), "must be > 0");
        }
        if !self.solver.linear_solver.is_available() {
            return bad(
                "solver.linear_solver",
                self.solver.linear_solver.method().into(),
                "needs ikpath built with `--features faer-sparse`",
            );
        }
        Ok(())
    }
}

/// A solver outcome, mapped from Clarabel's `SolverStatus`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Solved to the requested accuracy.
    Solved,
    /// Solved to Clarabel's reduced accuracy.
    AlmostSolved,
    /// Primal infeasible (also at reduced accuracy): no trajectory meets the constraints.
    Infeasible,
    /// Dual infeasible (unbounded); cannot happen with a positive jerk weight, mapped for completeness.
    Unbounded,
    /// The iteration limit was reached.
    IterationLimit,
    /// The time limit was reached.
    TimeLimit,
    /// Numerical error or insufficient progress.
    NumericalError,
    /// Clarabel refused the problem data (a bug in assembly; reported, never a panic).
    SetupFailed,
}

impl Status {
    /// Whether the status carries a usable solution.
    pub fn is_solved(self) -> bool {
        matches!(self, Status::Solved | Status::AlmostSolved)
    }
}
