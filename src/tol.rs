//! Every numerical tolerance of ikpath, named and documented in one place.
//!
//! Lengths are in metres, angles in radians. A tolerance used by the library's decisions (is a pose
//! singular, is a joint inside its limit) lives here; so do the acceptance bounds that the tests and
//! the report's correctness witnesses check against, so that "FK-exact" means one number everywhere.
//!
//! The resource caps (the most points, candidates, mesh bytes, message characters, ... any input
//! may ask for, each checked before the allocation it bounds) are here too, from `MAX_POINTS` on.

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

/// Where IK may take the length of an arm's elbow vector from the law of cosines instead of a
/// square root: for `|AC|^2 >= ELBOW_NORM_FLOOR * (a2^2 + L^2)` (`|AC|` the distance from joint 2's
/// axis to the wrist centre, `a2` the upper arm, `L` the virtual forearm) the two agree to about
/// `eps / ELBOW_NORM_FLOOR` relative, which moves no angle by more than `1e-12` rad. Closer in,
/// which only an arm with `a2` near `L` reaches (near its fold), IK takes the square root.
pub const ELBOW_NORM_FLOOR: f64 = 1e-3;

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

/// Safety margin (metres) of the survey's reach culling ([`crate::survey::position_cull`],
/// [`crate::survey::full_cull`]): a grid point is culled only when it is out of reach by more than
/// this, far more than the reach slack [`ELBOW_REACH`] allows IK (about `1e-11` m here), so culling
/// never removes a point IK would accept.
pub const SURVEY_CULL_MARGIN: f64 = 1e-9;

/// How far from orthonormal (max entry of `|R^T R - I|`) a pose's rotation matrix may be for
/// [`crate::kinematics::ik`] to accept it. Rotations built from angles are orthonormal to ~1e-15;
/// this admits matrices read from files with about seven significant digits.
pub const ROTATION_ORTHONORMAL: f64 = 1e-6;

// The resource caps (src/limits.rs) are public from this module, so that every named bound of
// ikpath has one path: `ikpath::tol::MAX_POINTS`, ...
pub use crate::limits::*;

/// Relative tolerance within which two plans' joint travels count as a tie when plans are compared
/// ([`crate::plan::compare`]): the same joints summed in different orders differ by a few ulps per
/// term.
pub const COMPARE_TRAVEL: f64 = 1e-9;

/// Seconds within which two durations count as a tie where the report compares plans' durations
/// path by path (model or executed): below a microsecond, float summation order, not the plan.
pub const COMPARE_SECONDS: f64 = 1e-6;

/// How far (radians) two URDF joint axes may be from perpendicular or parallel where the OPW class
/// needs them so, for the file to be read as an OPW arm. URDFs written by xacro carry full double
/// precision (`1.5707963267948966`); one with `1.5708` for a right angle is off by `3.7e-6` and is
/// refused with the angle named, rather than silently idealised.
pub const URDF_ANGLE: f64 = 1e-6;

/// How far (metres) URDF joint axes may miss a point where the OPW class needs them to meet (the
/// wrist axes at the wrist centre), or a length must vanish, for the file to be read as an OPW arm.
pub const URDF_LENGTH: f64 = 1e-6;

// ---- Joint paths of tracking segments (`trajectory::path`) ----

/// Two consecutive waypoint joint vectors closer than this in every joint (radians) are one knot of
/// the joint path: a repeated waypoint is a zero-length stretch, not a knot interval of length ~0
/// (whose spline curvature would be the inverse of IK's rounding noise).
pub const PATH_SAME_POINT: f64 = 1e-9;

/// How far FK of a waypoint's joint vector may be from the waypoint's pose (metres, and radians of
/// rotation) for the joint path to accept the pair: far above IK's own residual ([`FK_POSITION`]),
/// far below the default tool-deviation bound (1 mm, 5 mrad).
pub const PATH_WAYPOINT_POSITION: f64 = 1e-6;

/// As [`PATH_WAYPOINT_POSITION`], radians.
pub const PATH_WAYPOINT_ROTATION: f64 = 1e-6;

/// A joint vector lies on a branch when that branch's IK solution of its FK pose equals it modulo
/// `2 pi` to within this, radians (at a singularity several branches match).
pub const PATH_BRANCH_MATCH: f64 = 1e-6;

/// Interior samples per knot interval at which the joint path's tool deviation is checked by FK.
pub const DEVIATION_SAMPLES: usize = 8;

/// Relative margin on the tool-deviation bound for the sampled check: a knot interval passes when
/// every sampled deviation is at most `(1 - DEVIATION_SAMPLING_MARGIN)` times the bound, which
/// covers the deviation between samples (it varies smoothly, like the square of the distance between
/// samples times the path's curvature in joint space, a few per cent of the bound at most at
/// [`DEVIATION_SAMPLES`] = 8).
pub const DEVIATION_SAMPLING_MARGIN: f64 = 0.1;

/// The most times an original waypoint interval is halved by inserted IK solutions (its pieces are
/// then `2^-16` of it): past that the deviation is reported as not within the bound.
pub const PATH_MAX_BISECTIONS: u32 = 16;

/// The most IK solutions inserted into one joint path (a resource cap; about 10 MB of knots).
pub const PATH_MAX_INSERTIONS: usize = 100_000;

// ---- Time parameterisation of tracking segments (`trajectory::param`) ----

/// Default relative safety margin of the time parameterisation ([`crate::trajectory::param::ParamSettings::margin`]):
/// the grid problem is solved with every limit times `1 - PARAM_MARGIN`. It absorbs the variation of
/// the constraints between grid points (second order in the grid step, about `1e-6` relative on a
/// 1000-point grid) and rounding, so that the continuous-time check rarely has to tighten; it costs
/// at most this fraction of the duration.
pub const PARAM_MARGIN: f64 = 1e-4;

/// The most grid intervals of one parameterisation (a resource cap: about 100 MB of grid data).
pub const PARAM_MAX_GRID: usize = 1_000_000;

// ---- Verification of trajectories (`trajectory::verify`) ----

/// Relative slack on every verified rate of a trajectory (joint velocity, acceleration, jerk, tool
/// speed): a value `r` passes when `|r| <= limit * (1 + TRAJECTORY_RATE_SLACK)`. The pieces hold
/// their limits to far better than this: the time parameterisation keeps a margin of
/// [`PARAM_MARGIN`] below them, Ruckig meets its limits to about `1e-8` relative, the blend's conic
/// program to Clarabel's feasibility tolerance (`1e-8` in scaled units).
pub const TRAJECTORY_RATE_SLACK: f64 = 1e-6;

/// Slack on verified joint position limits of a trajectory, radians (rounding of values that sit
/// on a limit; a spline overshooting a limit is a real violation and far larger).
pub const TRAJECTORY_POSITION_SLACK: f64 = 1e-9;

/// A sample is at rest when every joint's `|qd|` (rad/s) and, under jerk limits, `|qdd|` (rad/s^2)
/// is at most this.
pub const TRAJECTORY_REST: f64 = 1e-9;

/// Relative rounding of a sampled value assumed by the finite-difference checks: a divided
/// difference may exceed its limit by the rounding error it amplifies, with every value off by
/// `FD_ROUNDING * max(1, |value|)` (a few ulps: the value as evaluated and as printed).
pub const FD_ROUNDING: f64 = 4.0 * f64::EPSILON;

/// The last grid sample before a trajectory's end is dropped when the end (which always gets a
/// sample) is closer than this fraction of the sample period, so that no step is shorter than
/// `SAMPLE_MIN_LAST_STEP / rate` (a near-zero step would make finite differences of the samples
/// pure rounding noise).
pub const SAMPLE_MIN_LAST_STEP: f64 = 1e-6;

/// A joint whose `|dq/ds|` at a grid point is below this is treated as standing still there by the
/// grid problem: its acceleration constraint becomes a cap on `sdot^2` from `q''` alone. The term
/// dropped, `q' sddot`, is below `1e-12 |sddot|`; the continuous-time check still uses the full
/// expression.
pub const PARAM_STILL_JOINT: f64 = 1e-12;

/// Cap on the path speed `sdot` (units of `s`, radians of joint-space chord, per second) where no
/// limit bounds it: a stretch along which no joint moves. Far above any joint's real speed.
pub const PARAM_MAX_SDOT: f64 = 1e6;

/// The most vertices of a controllable set of the jerk stage (a convex polygon in `(sdot^2, sddot)`).
/// Past it the vertex whose removal loses the least area goes: the set shrinks (stays controllable),
/// the profile may lose a little speed.
pub const JERK_MAX_VERTICES: usize = 16;

/// Floor of the jerk stage's cap on `sdot^2` at interior grid points, so that the jerk bound's
/// `1 / sqrt(cap)` stays finite where the velocity + acceleration optimum is (nearly) at rest.
pub const PARAM_MIN_CAP: f64 = 1e-30;

/// Halvings of the first and last grid intervals for the jerk stage (see
/// [`crate::trajectory::param::ParamSettings`]): the end pieces of constant `sdddot` then span
/// `2^-6` of a grid interval, so the rest of the jerk ramp is shaped by the grid problem.
pub const JERK_END_REFINEMENT: usize = 6;

/// Ratio of neighbouring grid points' distances from the ends in the jerk stage's graded grid (see
/// [`JERK_END_REFINEMENT`]): `sdot` then varies by about 6 % over an interval near the ends (the
/// jerk a constant `d sddot / ds` produces varies with it), at about 60 extra points per end.
pub const JERK_END_GRADING: f64 = 1.1;

/// Relative margin on joint velocity and tool speed in the jerk stage (in place of
/// [`PARAM_MARGIN`] when larger). There `sdot^2` is quadratic between grid points and is held at
/// the ends and the midpoint of each interval; where it hugs a curved speed cap it bulges between
/// them by up to about `2e-4` relative on the 1000-point segments of the tests, which this covers,
/// so that the continuous-time check rarely has to tighten. It costs at most this fraction of the
/// duration.
pub const JERK_SPEED_MARGIN: f64 = 1e-3;

/// Relative accuracy asked of the quadratic interpolant of `|dp/ds|^2` (the tool point's speed per
/// unit of path parameter) between grid points, by which the tool-speed cap is checked between grid
/// points: the grid is split where the estimated miss is larger (far inside [`PARAM_MARGIN`]).
pub const TOOL_INTERPOLATION: f64 = 1e-6;

/// Rounds of that splitting (each at most doubles the intervals it splits).
pub const TOOL_REFINE_ROUNDS: usize = 8;

/// Largest factor `1 + JERK_SPEED_STEP` by which the velocity + acceleration profile's `sdot` may
/// change over one grid interval before the grid is split there for the jerk stage (which holds
/// `d sddot / ds` constant per interval, while the jerk scales with `sdot` inside it).
pub const JERK_SPEED_STEP: f64 = 0.1;

/// Rounds of that splitting.
pub const JERK_REFINE_ROUNDS: usize = 3;

/// Seconds by which a later contender of the time criterion's executed selection
/// ([`crate::plan::fastest`]) must execute a stretch faster than an earlier one to take it: shorter
/// differences are the rounding of two trajectories that are the same motion (two plans equal on
/// the stretch up to candidates with the same joint values), and the earlier contender, the model
/// optimum first, keeps the stretch.
pub const SELECTION_TIE: f64 = 1e-12;

/// The shortest step of the continuous motion certificate, as a fraction of the motion's parameter
/// interval (`s` in `[0, 1]`): a motion whose conservative-advancement step falls below it passes
/// within about `MOTION_MIN_STEP x (its largest point travel)` of its clearance somewhere; it is
/// reported `NotCertified` (not clear) instead of being advanced in ever smaller steps. At `1e-9`
/// and a point travel of a few metres the certificate stops a few nanometres from the clearance.
pub const MOTION_MIN_STEP: f64 = 1e-9;

/// How far above the true distance parry3d's GJK may stop (metres, absolute part): its iteration
/// ends within a relative tolerance, and on curved shapes (cylinders, the hulls' round neighbours)
/// it converges from above, so a computed distance `d` may exceed the true one. The motion
/// certificate takes `d - (DISTANCE_SLACK_ABS + DISTANCE_SLACK_REL * d)` as its lower bound
/// (measured: 2e-6 m too long on capsules 0.12 m apart before capsules got their closed form).
/// Pose checks use `d` as computed.
pub const DISTANCE_SLACK_ABS: f64 = 1e-6;

/// The relative part of [`DISTANCE_SLACK_ABS`].
pub const DISTANCE_SLACK_REL: f64 = 1e-4;

/// The smallest search margin the checker gives parry3d's `closest_points` on meshes, metres: its
/// BVH search keeps nodes closer than the margin, so at a margin of 0 it would discard overlapping
/// ones and report overlapping meshes as apart. A pair found within this margin but not touching
/// has its distance (below 1e-9 m) compared with the clearance as any other.
pub const QUERY_MARGIN_FLOOR: f64 = 1e-9;

/// Radians of the largest joint travel between the pose probes of a detour search's discrete edge
/// check (`detour::plan_detour_checked`), which runs before the continuous certificate: at a
/// metre's reach 4 cm between probes, so the first search rarely steps over an obstacle of a few
/// centimetres (a thinner one is caught by the certificate, and the edge is searched again).
/// Measured on `benches/detour.rs`: 0.1 rad stepped over a 2 cm wall on 75 of 100 seeds.
pub const DETOUR_PROBE_STEP: f64 = 0.04;
