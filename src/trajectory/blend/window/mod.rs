//! The window program of a blend: a smooth, limit-respecting joint motion through a
//! reconfiguration that does not stop, as one conic program solved by Clarabel.
//!
//! A window is a run of uniformly spaced joint samples `u_t` (step `h`): **fixed** samples (pinned
//! values: the boundary states and the reconfiguration's end points), **tracking** samples (the tool
//! stays near the pose of a reference joint vector, through two second-order cones on the
//! linearised tool deviation) and **free** samples (only joint limits apply: the tool leaves the
//! path). The program ([`WindowProblem`], assembled by [`assemble`]) minimises squared jerk plus weighted deviation from the
//! references subject to position, velocity, acceleration and jerk limits on the samples'
//! differences. [`solve_window`] solves it by a working set (only the rows likely to bind go to
//! Clarabel, every row left out is checked, violated ones are added) on a condensed program (the
//! variables no kept row touches are minimised out in closed form), which gives the whole
//! program's optimum several times faster.
//!
//! [`crate::trajectory::blend`] builds the windows (from the timed tracking segments on both sides
//! of a reconfiguration), reads the samples as the control points of a cubic B-spline, whose
//! velocity, acceleration and jerk are bounded by exactly these differences, and keeps a window
//! only where it verifies and beats stopping.
//!
//! A mathematical outcome (infeasible, iteration limit) is a [`Status`], never an `Err`.

mod condense;
pub(crate) mod problem;
mod settings;
pub(crate) mod solve;

pub use problem::{
    assemble, cone_joint_bound, ConicProgram, Constraints, RowKind, RowTag, SampleKind, WindowLimits, WindowProblem,
    WindowSample, JERK_FLOOR,
};
pub use settings::{LinearSolver, SolverSettings, Status, WindowSettings};
pub use solve::{solve_window, WindowSolution};
