//! Smooth, limit-respecting joint trajectories around reconfigurations.
//!
//! A plan is a joint vector per path point with a jump at every reconfiguration. [`smooth`] turns it
//! into a uniformly sampled joint trajectory a controller can run, and measures what each
//! reconfiguration costs in time.
//!
//! **Timing.** Points are visited at the nominal step `h` of [`SmoothSettings::timing`]
//! ([`crate::timing::Timing::time_step`]); the output is sampled at that same step. A reconfiguration
//! between 1-based points `at - 1` and `at` replaces that one step by `m + 1` steps: the robot stops
//! tracking at point `at - 1` on the old branch's joint vector, moves through `m` free
//! reconfiguration samples (the tool leaves the path), and arrives at point `at` on the new branch's
//! joint vector; the added duration is `m h`. (The end points are the plan's own joint vectors at the
//! two points, not both at one pose: the plan has no new-branch value at the old point in general.)
//!
//! **Smoothing.** Around each reconfiguration a window of [`SmoothSettings::window`] tracking
//! samples before and after is re-optimised as one conic program ([`problem`]): squared jerk plus
//! weighted deviation from the plan, subject to position, velocity and acceleration limits, the
//! boundary samples pinned to the untouched trajectory (position, velocity and acceleration
//! continuity through 3 pinned samples at each end), and per tracking sample two second-order cones
//! bounding the linearised tool deviation. [`solve`] calls Clarabel and searches the shortest `m`;
//! each window is solved by a working set (only the rows likely to bind go to Clarabel, every row
//! left out is checked, violated ones are added) on a condensed program (the variables no kept row
//! touches are minimised out in closed form), which gives the whole program's optimum several times
//! faster ([`solve_window`]).
//! Windows are processed left to right; a window never reaches back past the previous
//! reconfiguration's arrival point, nor forward past the next one's departure point (both are
//! pinned), so close reconfigurations share the samples between them without overlapping.
//!
//! **Verification.** [`verify()`] recomputes every limit from the output samples by finite
//! differences and the tool deviation with true FK.
//!
//! A mathematical outcome (infeasible, iteration limit) is a [`Status`] in the summary, never an
//! `Err`.

mod condense;
pub mod problem;
pub mod solve;
pub mod verify;

use std::io::Write;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::plan::Plan;
use crate::robot::{Joints, LimitSet, Robot};
use crate::timing::Timing;
use crate::Pose;

pub use solve::{smooth, solve_window, WindowSolution};
pub use verify::verify;

/// Which sparse LDL factorisation Clarabel uses.
///
/// QDLDL is Clarabel's built-in pure-Rust factorisation and always available. Clarabel's faer
/// backend ([`LinearSolver::Faer`]) needs ikpath's cargo feature `faer-sparse` (which enables
/// Clarabel's feature of that name and pulls in a second faer, 0.21, next to ikpath's 0.24); it is
/// off by default.
///
/// # Example
/// ```
/// use ikpath::smooth::{LinearSolver, SmoothSettings};
/// assert_eq!(LinearSolver::Qdldl.method(), "qdldl");
/// let mut s = SmoothSettings::default();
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
    /// `--features faer-sparse`; without it, [`SmoothSettings::validate`] refuses it with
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

/// Settings of the smoother. Plain data with [`SmoothSettings::validate`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SmoothSettings {
    /// Nominal timing: the sample step is `timing.time_step(path)`.
    pub timing: Timing,
    /// Tracking samples before and after each reconfiguration that the smoother may change (the
    /// outermost 3 on each side are pinned as boundary states).
    pub window: usize,
    /// Weight of squared third differences (scaled units, see [`problem`]), `> 0`.
    pub jerk_weight: f64,
    /// Weight of squared deviation from the plan on tracking samples (scaled units), `>= 0`.
    pub deviation_weight: f64,
    /// Bound on the linearised tool-point deviation on tracking samples, metres.
    pub max_position_deviation: f64,
    /// Bound on the linearised tool orientation deviation on tracking samples, radians.
    pub max_orientation_deviation: f64,
    /// Per-joint trust region on tracking samples, radians: `|q - q_plan| <=` this. It keeps the
    /// linearisation of the tool-deviation cones valid (see [`crate::tol::SMOOTH_LINEARISATION_MARGIN`]).
    pub max_joint_deviation: f64,
    /// Largest number of reconfiguration samples the duration search tries.
    pub max_reconfiguration_samples: usize,
    /// Clarabel's settings.
    pub solver: SolverSettings,
}

impl Default for SmoothSettings {
    fn default() -> Self {
        SmoothSettings {
            timing: Timing::default(),
            window: 20,
            jerk_weight: 1.0,
            deviation_weight: 1e-2,
            max_position_deviation: 1e-3,
            max_orientation_deviation: 5e-3,
            max_joint_deviation: 0.02,
            max_reconfiguration_samples: 2000,
            solver: SolverSettings::default(),
        }
    }
}

impl SmoothSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field.
    ///
    /// # Example
    /// ```
    /// let mut s = ikpath::smooth::SmoothSettings::default();
    /// assert!(s.validate().is_ok());
    /// s.max_position_deviation = -1.0;
    /// assert!(s.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.timing.validate()?;
        let bad = |field: &str, value: String, reason: &str| {
            Err(Error::InvalidSetting {
                field: field.into(),
                value,
                reason: reason.into(),
            })
        };
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if self.window < 3 {
            return bad(
                "window",
                self.window.to_string(),
                "at least 3 tracking samples per side",
            );
        }
        if self.window > crate::limits::MAX_POINTS {
            // A window beyond the longest path is the whole path; larger numbers would overflow
            // the sample arithmetic (`at + window`).
            return bad(
                "window",
                self.window.to_string(),
                "at most limits::MAX_POINTS tracking samples per side",
            );
        }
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

/// What a trajectory sample is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SampleRole {
    /// Tracking the path at 1-based point `point`.
    Tracking {
        /// 1-based path point.
        point: usize,
    },
    /// Inside the reconfiguration that arrives at 1-based point `at`.
    Reconfiguration {
        /// 1-based point where the new block starts.
        at: usize,
    },
}

/// One output sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time from the start, seconds.
    pub time: f64,
    /// Joint vector, radians.
    pub q: Joints,
    /// Segment number: tracking segments are even (0, 2, 4, ...), the `j`-th reconfiguration
    /// (1-based `j`) is segment `2j - 1`. This is the CSV's `segment` column.
    pub segment: usize,
    /// Role of the sample.
    pub role: SampleRole,
}

/// A uniformly sampled joint trajectory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// Sample step, seconds.
    pub h: f64,
    /// The samples, in time order (`time = index * h`).
    pub samples: Vec<Sample>,
}

/// One reconfiguration's result (deterministic: no timings; see [`SwitchTiming`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SwitchSummary {
    /// 1-based point where the new block starts (the reconfiguration is between `at - 1` and `at`).
    pub at: usize,
    /// Label before.
    pub from: Branch,
    /// Label from `at` on.
    pub to: Branch,
    /// Reconfiguration samples `m` of the shortest solved window (or the last tried when unsolved).
    pub samples: usize,
    /// Added duration `m h`, seconds.
    pub added_duration: f64,
    /// Lower bound on `m` from the velocity limits, where the search started.
    pub lower_bound_samples: usize,
    /// Status of the solve that was kept (the shortest solved one, else the last tried).
    pub status: Status,
    /// Interior-point iterations of that solve.
    pub iterations: u32,
    /// Number of solves the duration search made.
    pub attempts: usize,
    /// The verified figures over this reconfiguration's window in the final trajectory: from
    /// point `at - 1 - window` to point `at + window` (clipped to the path), reconfiguration
    /// samples included.
    pub verified: Verified,
}

/// Wall-clock figures of one reconfiguration (kept apart: they differ from run to run).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SwitchTiming {
    /// 1-based point, as [`SwitchSummary::at`].
    pub at: usize,
    /// Clarabel's solve time of the kept solve, seconds.
    pub solve_time_s: f64,
    /// Total time of the duration search (assembly and every solve), seconds.
    pub search_time_s: f64,
}

/// Limits and deviations recomputed from the output samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verified {
    /// Max `|q(t+1) - q(t)| / h` per joint, rad/s.
    pub max_abs_velocity: Joints,
    /// Velocity limits, rad/s, where the robot has them.
    pub velocity_limit: Option<Joints>,
    /// Max `|second difference| / h^2` per joint, rad/s^2.
    pub max_abs_acceleration: Joints,
    /// Acceleration limits, rad/s^2, where the robot has them.
    pub acceleration_limit: Option<Joints>,
    /// Max `|third difference| / h^3` per joint, rad/s^3 (no limit: reported only).
    pub max_abs_jerk: Joints,
    /// Largest excess of a joint value over its position limit, radians (0 when inside).
    pub max_position_limit_excess: f64,
    /// Largest FK tool-point distance from the path pose on tracking samples, metres.
    pub max_tool_position_deviation_m: f64,
    /// Largest FK tool rotation angle from the path pose on tracking samples, radians.
    pub max_tool_orientation_deviation_rad: f64,
    /// Every joint value inside its position limits (slack [`crate::tol::SMOOTH_POSITION_SLACK`]).
    pub position_ok: bool,
    /// Every velocity within its limit (relative slack [`crate::tol::SMOOTH_RATE_SLACK`]).
    pub velocity_ok: bool,
    /// Every acceleration within its limit (same slack).
    pub acceleration_ok: bool,
    /// Tool deviation within the bounds plus [`crate::tol::SMOOTH_LINEARISATION_MARGIN`].
    pub tool_deviation_ok: bool,
    /// All of the above.
    pub limits_ok: bool,
}

/// The deterministic summary of a smoothing run (the JSON summary's content, minus timings).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SmoothSummary {
    /// Sample step, seconds.
    pub h: f64,
    /// Number of output samples.
    pub samples: usize,
    /// Total duration, seconds.
    pub duration: f64,
    /// Nominal duration without reconfigurations, `(points - 1) h`, seconds.
    pub nominal_duration: f64,
    /// Per reconfiguration, in order.
    pub switches: Vec<SwitchSummary>,
    /// Every reconfiguration solved.
    pub all_solved: bool,
    /// The verified figures.
    pub verified: Verified,
}

/// Wall-clock figures of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SmoothTimings {
    /// Per reconfiguration, in order.
    pub switches: Vec<SwitchTiming>,
    /// The whole run, seconds.
    pub total_s: f64,
}

/// What [`smooth`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct SmoothResult {
    /// The trajectory.
    pub trajectory: Trajectory,
    /// Deterministic summary.
    pub summary: SmoothSummary,
    /// Timings (not deterministic).
    pub timings: SmoothTimings,
}

/// A plan's data in the form [`smooth`] takes.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanData {
    /// One joint vector per point, radians.
    pub joints: Vec<Joints>,
    /// One label per point.
    pub labels: Vec<Branch>,
}

impl PlanData {
    /// Extracts joint vectors and labels from a plan.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `plan`) naming the first point without a joint vector (an
    /// uncovered point or availability without joint values): such a plan cannot be executed.
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, Candidate, CandidateSet};
    /// use ikpath::kinematics::Branch;
    /// use ikpath::plan::{Plan, PlanSettings};
    /// let c = Candidate::new(Branch::PAPER[0], [0.0; 6]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
    /// let plan = Plan::from_choice("x", &a, &PlanSettings::default(), vec![Some(0), Some(0)]).unwrap();
    /// let d = ikpath::smooth::PlanData::from_plan(&plan).unwrap();
    /// assert_eq!(d.labels, vec![Branch::PAPER[0]; 2]);
    /// ```
    pub fn from_plan(plan: &Plan) -> Result<PlanData> {
        let mut joints = Vec::with_capacity(plan.len());
        let mut labels = Vec::with_capacity(plan.len());
        for i in 0..plan.len() {
            match plan.point(i) {
                Some(&crate::plan::PlanPoint {
                    joints: Some(q), label, ..
                }) => {
                    joints.push(q);
                    labels.push(label);
                }
                _ => {
                    return Err(Error::InvalidSetting {
                        field: "plan".into(),
                        value: format!("point {}", i + 1),
                        reason: "no joint vector at this point (uncovered, or availability without joints)".into(),
                    })
                }
            }
        }
        Ok(PlanData { joints, labels })
    }
}

/// The reconfigurations of a plan, as 1-based `at` (the first point of the new block): a label
/// change, or a step beyond `continuity` (radians per point step) in some joint (docs/conventions.md section 5).
///
/// # Example
/// ```
/// use ikpath::kinematics::Branch;
/// let (a, b) = (Branch::PAPER[0], Branch::PAPER[1]);
/// let q = vec![[0.0; 6], [0.0; 6], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]];
/// let at = ikpath::smooth::reconfigurations(&[a, a, a, b], &q, Some([0.1; 6]));
/// assert_eq!(at, vec![3, 4]);
/// ```
pub fn reconfigurations(labels: &[Branch], joints: &[Joints], continuity: Option<[f64; 6]>) -> Vec<usize> {
    (1..labels.len().min(joints.len()))
        .filter(|&k| {
            labels[k] != labels[k - 1]
                || continuity.is_some_and(|c| (0..6).any(|i| (joints[k][i] - joints[k - 1][i]).abs() > c[i]))
        })
        .map(|k| k + 1)
        .collect()
}

/// Smooths a plan taken from a strategy's [`Plan`]: its joint vectors and labels,
/// reconfigurations from labels and the default continuity bound (velocity limit x time step).
/// `poses` are the path's; the trajectory tracks the poses the plan reaches, each turned about its
/// tool z axis by the plan's tool angle there (the path's own where the tool axis is not free).
///
/// # Errors
/// As [`PlanData::from_plan`] and [`smooth`].
///
/// # Example
/// See `tests/smooth.rs`; the one-line form is
/// `smooth_plan(&robot, LimitSet::Table1, path.poses(), &plan, &SmoothSettings::default())`.
pub fn smooth_plan(
    robot: &Robot,
    limits: LimitSet,
    poses: &[Pose],
    plan: &Plan,
    settings: &SmoothSettings,
) -> Result<SmoothResult> {
    let data = PlanData::from_plan(plan)?;
    let reached: Vec<Pose> = poses
        .iter()
        .enumerate()
        .map(|(i, p)| crate::tool_axis::rotated(p, plan.tool_angle(i).unwrap_or(0.0)))
        .collect();
    let path = crate::path::ToolPath::new("smooth", reached)?;
    let h = settings.timing.time_step(&path)?;
    let bound = crate::timing::continuity_bound(robot, h)?;
    let at = reconfigurations(&data.labels, &data.joints, bound);
    smooth(robot, limits, path.poses(), &data.joints, &data.labels, &at, settings)
}

/// Writes a trajectory as CSV: header `time,q1,q2,q3,q4,q5,q6,segment`, one row per sample, seconds
/// and radians, `segment` as in [`Sample::segment`]. Floats are written with Rust's shortest
/// round-trip formatting, so the bytes are deterministic.
///
/// # Errors
/// [`Error::Io`] (path `"<trajectory csv>"`) when the writer fails.
///
/// # Example
/// ```
/// use ikpath::smooth::{write_csv, Sample, SampleRole, Trajectory};
/// let s = Sample { time: 0.0, q: [0.0; 6], segment: 0, role: SampleRole::Tracking { point: 1 } };
/// let mut out = Vec::new();
/// write_csv(&Trajectory { h: 0.1, samples: vec![s] }, &mut out).unwrap();
/// assert_eq!(String::from_utf8(out).unwrap(), "time,q1,q2,q3,q4,q5,q6,segment\n0,0,0,0,0,0,0,0\n");
/// ```
pub fn write_csv(trajectory: &Trajectory, mut out: impl Write) -> Result<()> {
    let io = |cause| Error::Io {
        path: "<trajectory csv>".into(),
        cause,
    };
    writeln!(out, "time,q1,q2,q3,q4,q5,q6,segment").map_err(io)?;
    for s in &trajectory.samples {
        let q = s.q;
        writeln!(
            out,
            "{},{},{},{},{},{},{},{}",
            s.time, q[0], q[1], q[2], q[3], q[4], q[5], s.segment
        )
        .map_err(io)?;
    }
    out.flush().map_err(io)
}
