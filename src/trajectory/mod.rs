//! Trajectories a controller can run: a plan's joint vectors timed as fast as the limits allow,
//! jerk-limited, from rest to rest, and verified on every output sample.
//!
//! # The pipeline
//!
//! One way, each stage a function of the previous one's output:
//!
//! 1. **Reconfiguration points** ([`reconfiguration_points`]): exactly the plan's definition
//!    ([`crate::plan::evaluate`]): the pair of points `at - 1`, `at` (1-based) is a reconfiguration
//!    when its labels differ or its joint step is a jump, [`crate::plan::PlanSettings::is_jump`],
//!    with the continuity bound and the wrap-awareness of the plan settings the plan was made with. So
//!    `plan` and `smooth` count the same reconfigurations for the same flags.
//! 2. **Tracking segments**: the maximal runs of points between reconfigurations. Each becomes a
//!    geometric joint path through its joint vectors on which the tool stays within
//!    [`Settings::deviation`] of the Cartesian path ([`path::JointPath`]), timed from rest to rest as
//!    fast as the joint velocity, acceleration and jerk limits and the tool-speed cap
//!    [`Settings::speed`] allow ([`param::parameterize`]). Joints without position limits (the
//!    plan's wrap-aware joints) are unwrapped first, so they move the short way round.
//! 3. **Reconfigurations**: at each one the robot has stopped at the old branch's joint vector at
//!    point `at - 1`; it moves with the rest-to-rest, time-optimal, jerk-limited joint motion to the
//!    new branch's joint vector at point `at` ([`reconfigure::Motion`], Ruckig) and resumes. That
//!    motion always exists: no reconfiguration is ever infeasible.
//! 4. **Chain**: `track1, reconf1, track2, ..., trackK`, each piece starting where and when the
//!    previous one stopped, at rest.
//! 5. **Blend** (optional, [`blend`]): where a window through the reconfiguration that does not stop
//!    (the conic program of [`blend::window`], with jerk limits) verifies on its own samples and
//!    is faster than the stop-move-resume it replaces, it replaces it. Each reconfiguration reports
//!    the [`Method`] it kept; the blend's effort is capped ([`blend::BlendSettings`]).
//! 6. **Samples and verification**: the trajectory sampled uniformly at [`Settings::rate`]
//!    ([`sample`]) and every check of [`verify`] run on those samples: the [`Summary`] says what
//!    they found.
//! 7. **The scene** (in a cell, [`Settings::checker`]): every sample and the motion between every
//!    two consecutive samples checked against the scene's clearances ([`clearance`]); where a
//!    blend's window is not clear and the stop-move-resume motions are, the trajectory without
//!    blends is kept.
//!
//! [`build`] runs the stages (`stages.rs` names each after its step); [`from_plan`] takes a
//! strategy's [`crate::plan::Plan`]; [`stretches`] executes a plan with uncovered points stretch by
//! stretch. The files follow the ideas: [`Settings`] (`settings.rs`), the plan data consumed
//! ([`PlanData`], `plan_data.rs`), the summary ([`Summary`], `summary.rs`), the [`Trajectory`] and
//! its queries (`joint_trajectory.rs`), its samples ([`sample`]) and their verification
//! ([`verify`]).
//!
//! A trajectory that fails a check is still returned (its [`Verified`] says which check failed and
//! where); `Err` is for malformed input only: a robot without velocity or acceleration limits
//! ([`crate::Error::MissingRates`]), bad settings, a plan that does not fit the path.
//!
//! # Example
//! ```
//! use ikpath::path::experiments::experiment;
//! use ikpath::trajectory::{self, Settings};
//! use ikpath::{execute::plan_path, plan::PlanOptions, robot::{LimitSet, Robot}};
//!
//! let robot = Robot::akb_irv1();
//! let path = experiment(1, 20).unwrap();
//! let options = PlanOptions { limits: LimitSet::Survey, ..PlanOptions::default() };
//! let p = plan_path(&robot, &path, &options).unwrap();
//! // the settings the plan was made with: its continuity bound decides the reconfigurations
//! let ps = options.settings(&robot, &path).unwrap();
//! let traj = trajectory::from_plan(&robot, LimitSet::Survey, &path, &p, &ps, &Settings::default()).unwrap();
//! assert!(traj.summary().verified.ok);
//! assert_eq!(traj.summary().reconfigurations.len(), p.metrics.reconfigurations.unwrap());
//! let (q, qd, _) = traj.sample(traj.duration());
//! assert!(qd.iter().all(|v| v.abs() < 1e-9)); // at rest at the end
//! # let _ = q;
//! ```

pub(crate) mod blend;
pub(crate) mod clearance;
mod ends;
mod free_space;
mod joint_trajectory;
pub(crate) mod param;
pub(crate) mod path;
mod plan_data;
pub(crate) mod reconfigure;
pub(crate) mod sample;
mod settings;
mod stages;
pub(crate) mod stretches;
mod summary;
mod tool;
pub(crate) mod verify;

pub use blend::BlendSettings;
pub use ends::with_ends;
pub use free_space::DetourSummary;
pub use joint_trajectory::{Piece, Trajectory};
pub use param::{ParamSettings, State, TimedPath, TrackingLimits};
pub use path::{DeviationBound, JointPath};
pub use plan_data::{reconfiguration_points, PlanData};
pub use reconfigure::Motion;
pub use sample::{write_csv, Sample, CSV_HEADER};
pub use settings::{Ends, Settings, SharedChecker};
pub use stages::{build, from_plan};
pub use stretches::{covered_stretches, from_plan_stretches, join as join_stretches, stretch, Stretch};
pub use summary::{
    detours_of, Check, EndMotion, Failure, LimitsSummary, Method, Reconfiguration, SegmentId, Summary, TrackSummary,
    Transit, Verified,
};

pub use blend::window;
pub use clearance::{check as check_clearance, ClearanceCheck};
pub use param::{parameterize, ParamStatus};
pub use path::{interpolate_pose, segment_deviation};
pub use reconfigure::state_to_state_duration;
// The closed forms of rest-to-rest motions live below the planner, which charges them.
pub use crate::motion_time::{rest_to_rest_duration, rest_to_rest_time, stop_resume_time, RateLimits, RestToRest};
