//! Every numerical tolerance of ikpath, named and documented in one place.
//!
//! Lengths are in metres, angles in radians. A tolerance used by the library's decisions (is a pose
//! singular, is a joint inside its limit) lives here; so do the acceptance bounds that the tests and
//! the report's correctness witnesses check against, so that "FK-exact" means one number everywhere.

/// Slack on inclusive joint limits, radians. A joint value `q` is inside `[min, max]` when
/// `min - LIMIT_SLACK <= q <= max + LIMIT_SLACK`. It absorbs the last-bit rounding of an IK
/// answer that lands exactly on a limit (for example a limit given in degrees and converted).
pub const LIMIT_SLACK: f64 = 1e-12;

/// Relative slack on the elbow's law of cosines: a pose whose `|cos(beta)|` exceeds 1 by at most
/// this is treated as exactly at full stretch (or fully folded) instead of unreachable. The position
/// error this introduces is below `1e-10 * a2 * L / |AC|`, far inside [`FK_POSITION`].
pub const ELBOW_REACH: f64 = 1e-10;

/// `|sin(beta)|` below this flags the elbow singularity: the elbow-above and elbow-below solutions
/// coincide (full stretch, `beta = 0`, or fully folded, `beta = pi`).
///
/// It must lie above the resolution of `beta = acos(cos(beta))` near `cos(beta) = +-1`, which is
/// `sqrt(2 * eps * k) ~ 2e-8` for a `cos(beta)` rounded to a few ulps: with a smaller bound (it was
/// 1e-9) a pose exactly at full stretch was flagged or not depending on the last bit of `cos(beta)`.
/// At `1e-7` the two elbow solutions of a flagged pose differ by less than `2e-7` rad in `theta3`.
pub const ELBOW_SINGULAR: f64 = 1e-7;

/// Horizontal distance (metres) of the wrist centre from the arm plane's line through the base axis,
/// `sqrt(rho^2 - b^2)`, below which the shoulder is flagged singular: for `b = 0` the wrist centre is
/// on the base axis `z0` (`q1` is then free; ikpath keeps `atan2(Cy, Cx)`, which is exact); for
/// `b != 0` it is on the cylinder `rho = |b|`, where the front and rear shoulders coincide.
pub const SHOULDER_SINGULAR: f64 = 1e-9;

/// Relative slack on the shoulder's reach when the arm plane is off the base axis (`b != 0`): a wrist
/// centre at horizontal distance `rho` from the base axis is reachable only for `rho >= |b|`; a
/// pose with `rho^2 - b^2 >= -SHOULDER_REACH * b^2` is treated as on the cylinder `rho = |b|`
/// (front and rear shoulders coincide). The position error this introduces is below
/// `SHOULDER_REACH * |b| / 2`, far inside [`FK_POSITION`].
pub const SHOULDER_REACH: f64 = 1e-10;

/// `sin(theta5)` below this flags the wrist singularity. There ikpath pins `theta4 = 0` (the paper's
/// Eq. 17 choice for theta4) and lets theta6 carry the whole rotation about the aligned axes; the
/// orientation error this leaves is at most `2 * WRIST_SINGULAR`, inside [`FK_ROTATION`].
pub const WRIST_SINGULAR: f64 = 1e-10;

/// Acceptance bound for an IK answer: `|p_fk - p_target|` in metres.
pub const FK_POSITION: f64 = 1e-9;

/// Acceptance bound for an IK answer: the angle of `R_fk^T R_target`, radians.
pub const FK_ROTATION: f64 = 1e-9;

/// How close (radians) a DH twist must be to the supported pattern, and how close (metres) a length
/// that must vanish must be to zero, for a robot to be accepted by the analytic solver.
pub const STRUCTURE: f64 = 1e-9;

/// Two joint vectors closer than this in every joint (radians) are the same solution: used when
/// matching solution sets of two IK implementations and when de-duplicating 2pi copies.
pub const SAME_JOINTS: f64 = 1e-7;

/// Smallest nominal time step between path points, seconds (see [`crate::timing::Timing::time_step`]).
pub const MIN_TIME_STEP: f64 = 1e-3;

/// Relative slack on verified velocity and acceleration limits of a smoothed trajectory: a rate
/// `r` passes when `|r| <= limit * (1 + SMOOTH_RATE_SLACK)`. Clarabel meets constraints to its
/// feasibility tolerance (1e-8, in scaled units where the limits are O(1)); this leaves room for it.
pub const SMOOTH_RATE_SLACK: f64 = 1e-6;

/// Relative margin on the tool-deviation bound under true FK. The smoother bounds the deviation
/// linearised through the Jacobian at the plan, `||J (q - q_plan)|| <= eps`; the true deviation
/// differs by the second-order term `O(|q - q_plan|^2)` (metres per rad^2 about the arm's reach),
/// which the per-joint trust region `max_joint_deviation` keeps small: with the default bounds
/// (1 mm, 5 mrad) the joint deviation is ~1e-3 rad and the second-order term ~1e-6, 0.1 % of the
/// bound. A verified deviation passes when `<= eps * (1 + SMOOTH_LINEARISATION_MARGIN) +`
/// [`FK_POSITION`]; the tests measure the actual excess.
pub const SMOOTH_LINEARISATION_MARGIN: f64 = 0.1;

/// Slack on verified position limits of a smoothed trajectory, radians. Clarabel meets a limit to
/// its feasibility tolerance in scaled units (see `smooth::problem`), about 1e-8 rad here.
pub const SMOOTH_POSITION_SLACK: f64 = 1e-7;
/// Safety margin (metres) of the survey's reach culling ([`crate::survey::position_cull`],
/// [`crate::survey::full_cull`]): a grid point is culled only when it is out of reach by more than
/// this, far more than the reach slack [`ELBOW_REACH`] allows IK (about `1e-11` m here), so culling
/// never removes a point IK would accept.
pub const SURVEY_CULL_MARGIN: f64 = 1e-9;

/// How far from orthonormal (max entry of `|R^T R - I|`) a pose's rotation matrix may be for
/// [`crate::kinematics::ik`] to accept it. Rotations built from angles are orthonormal to ~1e-15;
/// this admits matrices read from files with about seven significant digits.
pub const ROTATION_ORTHONORMAL: f64 = 1e-6;

/// The resource caps ([`crate::limits`]) are re-exported here, so that every named bound of ikpath is
/// found from this module.
pub use crate::limits::*;

/// Relative tolerance within which two plans' joint travels count as a tie when plans are compared
/// ([`crate::plan::compare`]): the same joints summed in different orders differ by a few ulps per
/// term.
pub const COMPARE_TRAVEL: f64 = 1e-9;

/// How far (radians) two URDF joint axes may be from perpendicular or parallel where the OPW class
/// needs them so, for the file to be read as an OPW arm. URDFs written by xacro carry full double
/// precision (`1.5707963267948966`); one with `1.5708` for a right angle is off by `3.7e-6` and is
/// refused with the angle named, rather than silently idealised.
pub const URDF_ANGLE: f64 = 1e-6;

/// How far (metres) URDF joint axes may miss a point where the OPW class needs them to meet (the
/// wrist axes at the wrist centre), or a length must vanish, for the file to be read as an OPW arm.
pub const URDF_LENGTH: f64 = 1e-6;
