//! Trajectories a controller can run: a plan's joint vectors timed as fast as the limits allow,
//! jerk-limited, from rest to rest, and verified on every output sample.
//!
//! # The pipeline
//!
//! One way, each stage a function of the previous one's output:
//!
//! 1. **Reconfiguration points** ([`reconfiguration_points`]): exactly the plan's definition
//!    ([`crate::plan::evaluate`]): the pair of points `at - 1`, `at` (1-based) is a reconfiguration
//!    when its labels differ or its joint step is a jump, [`PlanSettings::is_jump`], with the
//!    continuity bound and the wrap-awareness of the [`PlanSettings`] the plan was made with. So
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
//!    (the conic program of [`crate::smooth`], now with jerk limits) verifies on its own samples and
//!    is faster than the stop-move-resume it replaces, it replaces it. Each reconfiguration reports
//!    the [`Method`] it kept; the blend's effort is capped ([`blend::BlendSettings`]).
//! 6. **Samples and verification**: the trajectory sampled uniformly at [`Settings::rate`]
//!    ([`sample`]) and every check of [`verify`] run on those samples: the [`Summary`] says what
//!    they found.
//!
//! A trajectory that fails a check is still returned (its [`Verified`] says which check failed and
//! where); `Err` is for malformed input only: a robot without velocity or acceleration limits
//! ([`crate::Error::MissingRates`]), bad settings, a plan that does not fit the path.
//!
//! # Example
//! ```
//! use ikpath::path::experiments::experiment;
//! use ikpath::trajectory::{self, Settings};
//! use ikpath::{plan_path, LimitSet, PlanOptions, Robot};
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

pub mod blend;
pub mod param;
pub mod path;
pub mod reconfigure;
pub mod sample;
pub mod stretches;
pub mod verify;

use std::sync::Arc;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::{check_finite, Error, Result};
use crate::kinematics::{Branch, Pose};
use crate::path::ToolPath;
use crate::plan::{Plan, PlanSettings};
use crate::robot::{wrap, Joints, LimitSet, Robot};
use crate::timing;

pub use blend::BlendSettings;
pub use param::{ParamSettings, State, TimedPath, TrackingLimits};
pub use path::{DeviationBound, JointPath};
pub use crate::motion_time::{rest_to_rest_duration, stop_resume_time, RateLimits};
pub use reconfigure::Motion;
pub use sample::{Sample, SegmentId};
pub use stretches::{from_plan_stretches, Stretch};
pub use verify::{Check, Failure, Verified};

/// Settings of the whole pipeline. Plain data with [`Default`] and [`Settings::validate`].
///
/// # Example
/// ```
/// let mut s = ikpath::trajectory::Settings::default();
/// assert_eq!((s.speed, s.rate), (0.1, 250.0));
/// s.rate = 0.0;
/// assert!(s.validate().unwrap_err().to_string().contains("rate"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Cap on the tool point's speed while tracking, m/s (`> 0`): a process speed (weld, glue) is
    /// an upper bound, not a schedule; the segment runs slower where the joints require it.
    pub speed: f64,
    /// Output sample rate, Hz (`> 0`): the samples [`Trajectory::samples`] returns, and on which
    /// the [`Summary`] was verified.
    pub rate: f64,
    /// How far the tool may leave the Cartesian path while tracking.
    pub deviation: DeviationBound,
    /// The time parameterisation's grid and checks.
    pub param: ParamSettings,
    /// The optional blend through reconfigurations.
    pub blend: BlendSettings,
}

impl Default for Settings {
    /// [`timing::DEFAULT_SPEED`] (0.1 m/s), 250 Hz, 1 mm / 5 mrad, default parameterisation and
    /// blend.
    fn default() -> Self {
        Settings {
            speed: timing::DEFAULT_SPEED,
            rate: 250.0,
            deviation: DeviationBound::default(),
            param: ParamSettings::default(),
            blend: BlendSettings::default(),
        }
    }
}

impl Settings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field (`speed`, `rate`, `deviation.*`,
    /// `param.*`, `blend.*`).
    pub fn validate(&self) -> Result<()> {
        for (field, v, unit) in [("speed", self.speed, "m/s"), ("rate", self.rate, "Hz")] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::InvalidSetting {
                    field: field.into(),
                    value: v.to_string(),
                    reason: format!("must be a positive number of {unit}"),
                });
            }
        }
        self.deviation.validate()?;
        self.param.validate()?;
        self.blend.validate()
    }
}

/// A plan's tool poses, joint vectors and labels, one per path point: the pipeline's input.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanData {
    /// The tool pose the plan reaches at each point (base frame): the path's pose, turned about
    /// its own z axis by the point's tool angle where the path's tool axis is free.
    pub poses: Vec<Pose>,
    /// One joint vector per point, radians.
    pub joints: Vec<Joints>,
    /// One label per point.
    pub labels: Vec<Branch>,
}

impl PlanData {
    /// Extracts poses, joint vectors and labels from a strategy's plan on `path`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `plan`) naming the first point without a joint vector (an
    /// uncovered point, or a plan of published availability without joint values): such a plan
    /// cannot be executed; or a plan whose length is not the path's.
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan_path, PlanOptions, LimitSet, Robot, path::experiments::experiment};
    /// let path = experiment(1, 20).unwrap();
    /// let plan = plan_path(&Robot::akb_irv1(), &path, &PlanOptions { limits: LimitSet::Survey, ..Default::default() }).unwrap();
    /// let d = ikpath::trajectory::PlanData::from_plan(&plan, &path).unwrap();
    /// assert_eq!((d.poses.len(), d.joints.len(), d.labels.len()), (20, 20, 20));
    /// ```
    pub fn from_plan(plan: &Plan, path: &ToolPath) -> Result<PlanData> {
        if plan.len() != path.len() {
            return Err(Error::InvalidSetting {
                field: "plan".into(),
                value: format!("{} points", plan.len()),
                reason: format!("the path has {} points", path.len()),
            });
        }
        let mut data = PlanData {
            poses: Vec::with_capacity(plan.len()),
            joints: Vec::with_capacity(plan.len()),
            labels: Vec::with_capacity(plan.len()),
        };
        for i in 0..plan.len() {
            match (plan.point(i), plan.pose(i, path)) {
                (Some(p), Some(pose)) if p.joints.is_some() => {
                    data.poses.push(pose);
                    data.joints.push(p.joints.unwrap_or_default());
                    data.labels.push(p.label);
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
        Ok(data)
    }
}

/// The reconfigurations of a plan, as 1-based `at` (the first point of the new block): the pairs
/// `at - 1`, `at` whose labels differ or whose joint step is a jump under `settings`
/// ([`PlanSettings::is_jump`]: beyond the continuity bound in some joint, wrap-aware). This is
/// the definition [`crate::plan::evaluate`] counts, so the length of the result is the plan's
/// `metrics.reconfigurations`.
///
/// # Complexity
/// `O(n)`.
///
/// # Example
/// ```
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::PlanSettings;
/// let (a, b) = (Branch::PAPER[0], Branch::PAPER[1]);
/// let q = vec![[0.0; 6], [0.0; 6], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]];
/// let s = PlanSettings { continuity: Some([0.1; 6]), ..Default::default() };
/// assert_eq!(ikpath::trajectory::reconfiguration_points(&s, &[a, a, a, b], &q), vec![3, 4]);
/// ```
pub fn reconfiguration_points(settings: &PlanSettings, labels: &[Branch], joints: &[Joints]) -> Vec<usize> {
    (1..labels.len().min(joints.len()))
        .filter(|&k| labels[k] != labels[k - 1] || settings.is_jump(&joints[k - 1], &joints[k]))
        .map(|k| k + 1)
        .collect()
}

/// How a reconfiguration was executed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Stop on the path, rest-to-rest joint motion (Ruckig), resume.
    Stop,
    /// A verified window through the reconfiguration without stopping ([`blend`]).
    Blend,
}

/// One reconfiguration in the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reconfiguration {
    /// 1-based point where the new branch starts (the tool leaves the path after point `at - 1`).
    pub at: usize,
    /// Label before.
    pub from: Branch,
    /// Label from `at` on.
    pub to: Branch,
    /// When the tool leaves the path at point `at - 1`, seconds.
    pub start: f64,
    /// When it is back on the path at point `at`, seconds.
    pub end: f64,
    /// How it was executed.
    pub method: Method,
    /// Duration of the rest-to-rest joint motion between the two joint vectors (Ruckig's), seconds.
    pub rest_to_rest_duration: f64,
    /// Seconds stop-move-resume needs over the stretch the kept method covers: the rest-to-rest
    /// motion for [`Method::Stop`]; for [`Method::Blend`], its window's stretch (braking to rest on
    /// the old segment, the rest-to-rest motion, accelerating on the new one).
    pub stop_time: f64,
    /// Seconds the kept method saves against stop-move-resume (0 for [`Method::Stop`]; the blend's
    /// window takes `stop_time - saved`, which includes its time off the path, `end - start`).
    pub saved: f64,
}

/// One tracking segment in the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackSummary {
    /// Its name (`track1`, ...).
    pub name: SegmentId,
    /// First path point, 1-based.
    pub first: usize,
    /// Last path point, 1-based.
    pub last: usize,
    /// When it starts, seconds.
    pub start: f64,
    /// When it ends, seconds.
    pub end: f64,
    /// IK solutions the joint path inserted between waypoints to keep the tool on the path.
    pub inserted_points: usize,
    /// How the time parameterisation ended (`point`, `solved`, `slowed`, `conservative`).
    pub timing: String,
}

/// The limits the trajectory was timed and verified under (the JSON summary's `limits`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LimitsSummary {
    /// Velocity limits, rad/s.
    pub velocity: Joints,
    /// Acceleration limits, rad/s^2.
    pub acceleration: Joints,
    /// Jerk limits, rad/s^3 (`null` without).
    pub jerk: Option<Joints>,
}

/// The deterministic summary of a trajectory (the JSON summary of `ikpath smooth`; no timings).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Duration, seconds.
    pub duration: f64,
    /// The tool-speed cap, m/s.
    pub speed: f64,
    /// The joint rate limits.
    pub limits: LimitsSummary,
    /// What the verification found on the output samples.
    pub verified: Verified,
    /// Per reconfiguration, in order.
    pub reconfigurations: Vec<Reconfiguration>,
    /// Output sample rate, Hz.
    pub rate: f64,
    /// Number of output samples.
    pub samples: usize,
    /// Duration had every reconfiguration stopped, seconds (`>= duration`).
    pub stop_duration: f64,
    /// Per tracking segment, in order.
    pub segments: Vec<TrackSummary>,
}

/// What a piece of the trajectory evaluates.
#[derive(Debug, Clone)]
enum Source {
    /// A tracking segment's timed path at local time `offset + (t - start)`.
    Track { segment: usize, offset: f64 },
    /// A rest-to-rest reconfiguration motion.
    Stop(Motion),
    /// A blend window at window time `t - origin` (the three pieces of one window share it).
    Blend { blend: Arc<blend::Blend>, origin: f64 },
}

/// One time interval of the trajectory and what moves the robot during it.
#[derive(Debug, Clone)]
pub struct Piece {
    segment: SegmentId,
    start: f64,
    end: f64,
    source: Source,
}

impl Piece {
    /// The segment the piece belongs to (`track2`, `reconf1`, ...).
    pub fn segment(&self) -> SegmentId {
        self.segment
    }

    /// Start time, seconds.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// End time, seconds.
    pub fn end(&self) -> f64 {
        self.end
    }

    /// What moves the robot: `"track"` (a timed tracking segment), `"stop"` (a rest-to-rest
    /// reconfiguration motion) or `"blend"` (a blend window).
    pub fn kind(&self) -> &'static str {
        match self.source {
            Source::Track { .. } => "track",
            Source::Stop(_) => "stop",
            Source::Blend { .. } => "blend",
        }
    }
}

/// One tracking segment's data: its points (0-based, inclusive) and its timed path.
#[derive(Debug, Clone)]
struct Segment {
    first: usize,
    last: usize,
    timed: Arc<TimedPath>,
}

/// A timed joint trajectory: pieces chained in time, from rest to rest, with its summary.
/// Cheap to clone (the pieces' data are shared).
///
/// # Example
/// ```
/// use ikpath::path::experiments::experiment;
/// use ikpath::trajectory::{self, SegmentId, Settings};
/// use ikpath::{plan_path, LimitSet, PlanOptions, Robot};
/// let robot = Robot::akb_irv1();
/// let path = experiment(1, 20).unwrap();
/// let options = PlanOptions { limits: LimitSet::Survey, ..PlanOptions::default() };
/// let plan = plan_path(&robot, &path, &options).unwrap();
/// let ps = options.settings(&robot, &path).unwrap();
/// let traj = trajectory::from_plan(&robot, LimitSet::Survey, &path, &plan, &ps, &Settings::default()).unwrap();
/// // pieces in time order, from 0 to the duration, tracking first and last
/// let pieces = traj.pieces();
/// assert_eq!(pieces[0].start(), 0.0);
/// assert_eq!(pieces.last().unwrap().end(), traj.duration());
/// assert_eq!(traj.segment_at(0.0), SegmentId::Track(1));
/// // the tool passes the path points in order, the first at 0 and the last at the end (where it
/// // comes to rest so gently that the path parameter rounds to the end a moment earlier)
/// let times = traj.point_times();
/// assert!(times.windows(2).all(|w| w[0] <= w[1]));
/// assert_eq!(times[0], 0.0);
/// assert!(times[19] <= traj.duration() && times[19] > traj.duration() - 0.01);
/// // the samples at the summary's rate are the ones it was verified on
/// assert_eq!(traj.samples().unwrap().len(), traj.summary().samples);
/// ```
#[derive(Debug, Clone)]
pub struct Trajectory {
    robot: Robot,
    poses: Arc<Vec<Pose>>,
    segments: Vec<Segment>,
    pieces: Vec<Piece>,
    summary: Summary,
}

impl Trajectory {
    /// Duration, seconds.
    pub fn duration(&self) -> f64 {
        self.pieces.last().map_or(0.0, |p| p.end)
    }

    /// Position (rad), velocity (rad/s) and acceleration (rad/s^2) at `t` seconds, `t` clamped to
    /// `[0, duration]`.
    ///
    /// # Complexity
    /// `O(log pieces)` plus the piece's evaluation (`O(log n)` on a tracking segment).
    pub fn sample(&self, t: f64) -> (Joints, Joints, Joints) {
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, self.duration()) };
        let p = &self.pieces[self.piece_index(t)];
        match &p.source {
            Source::Track { segment, offset } => {
                let s = self.segments[*segment].timed.state(offset + (t - p.start));
                (s.q, s.qd, s.qdd)
            }
            Source::Stop(m) => m.state(t - p.start),
            Source::Blend { blend, origin } => blend.state(t - origin),
        }
    }

    /// The segment that `t` belongs to (a boundary belongs to the later piece).
    pub fn segment_at(&self, t: f64) -> SegmentId {
        self.pieces[self.piece_index(t.clamp(0.0, self.duration()))].segment
    }

    /// The pieces in time order.
    pub fn pieces(&self) -> &[Piece] {
        &self.pieces
    }

    /// The summary: duration, limits, verification, reconfigurations.
    pub fn summary(&self) -> &Summary {
        &self.summary
    }

    /// The robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The tracking segments' timed paths, in order.
    pub fn tracking_segments(&self) -> impl Iterator<Item = &TimedPath> {
        self.segments.iter().map(|s| s.timed.as_ref())
    }

    /// The output samples at the summary's rate ([`sample::uniform`]).
    ///
    /// # Errors
    /// As [`sample::times`] (not for a trajectory [`build`] returned).
    pub fn samples(&self) -> Result<Vec<Sample>> {
        sample::uniform(self, self.summary.rate)
    }

    /// The time (seconds) at which the tool passes each path point (one per plan point, in order):
    /// the first time its tracking segment's path parameter reaches the point's.
    ///
    /// # Complexity
    /// `O(n log(1/eps))` piece evaluations (a bisection per point).
    pub fn point_times(&self) -> Vec<f64> {
        let mut out = vec![0.0; self.poses.len()];
        for (k, seg) in self.segments.iter().enumerate() {
            let lo = if k == 0 {
                0.0
            } else {
                self.summary.reconfigurations[k - 1].end
            };
            let hi = self
                .summary
                .reconfigurations
                .get(k)
                .map_or(self.duration(), |r| r.start);
            let reached = |t: f64, s: f64| match self.locate(t) {
                Some((j, x)) if j == k => x >= s,
                _ => t >= hi,
            };
            for (i, &s) in seg.timed.path().waypoint_s().iter().enumerate() {
                let (mut a, mut b) = (lo, hi);
                if reached(a, s) {
                    b = a;
                }
                for _ in 0..64 {
                    if b - a <= 1e-12 * hi.max(1.0) {
                        break;
                    }
                    let m = 0.5 * (a + b);
                    if reached(m, s) {
                        b = m;
                    } else {
                        a = m;
                    }
                }
                out[seg.first + i] = b;
            }
        }
        out
    }

    fn piece_index(&self, t: f64) -> usize {
        self.pieces.partition_point(|p| p.start <= t).saturating_sub(1)
    }

    /// Where on which tracking segment the tool should be at `t`: (0-based segment, path
    /// parameter `s` of its joint path), `None` during a reconfiguration.
    fn locate(&self, t: f64) -> Option<(usize, f64)> {
        let p = &self.pieces[self.piece_index(t)];
        match &p.source {
            Source::Track { segment, offset } => Some((
                *segment,
                self.segments[*segment].timed.path_state(offset + (t - p.start)).0,
            )),
            Source::Stop(_) => None,
            Source::Blend { blend, origin } => blend.locate(t - origin),
        }
    }

    /// Deviation of `pose` (the FK pose at `t`) from the Cartesian path where the tool should be
    /// at `t`: (metres, radians), `None` during a reconfiguration. See [`verify`].
    fn path_deviation(&self, t: f64, pose: &Pose) -> Option<(f64, f64)> {
        let (k, s) = self.locate(t)?;
        let seg = &self.segments[k];
        let poses = &self.poses[seg.first..=seg.last];
        Some(deviation_at(poses, seg.timed.path().waypoint_s(), s, pose))
    }
}

/// Deviation (metres, radians) of `pose` from a tracking segment's Cartesian path (`poses`, with
/// the joint path's parameter of each, `waypoint_s`) where the path parameter is `s`: the smallest
/// [`path::segment_deviation`] over the waypoint interval containing `s` and its two neighbours,
/// each component minimised on its own.
pub(crate) fn deviation_at(poses: &[Pose], waypoint_s: &[f64], s: f64, pose: &Pose) -> (f64, f64) {
    if poses.len() < 2 {
        return poses.first().map_or((0.0, 0.0), |p| p.distance(pose));
    }
    let i = waypoint_s
        .partition_point(|&w| w <= s)
        .saturating_sub(1)
        .min(poses.len() - 2);
    let mut best = (f64::INFINITY, f64::INFINITY);
    for j in i.saturating_sub(1)..=(i + 1).min(poses.len() - 2) {
        let (dp, dr) = path::segment_deviation(&poses[j], &poses[j + 1], pose);
        best = (best.0.min(dp), best.1.min(dr));
    }
    best
}

/// Makes the wrap-aware joints continuous along the plan (adds multiples of `2 pi`): a value
/// crossing `pi` is the same joint position, and a reconfiguration moves such a joint the short
/// way round.
fn unwrap_joints(joints: &[Joints], wrap_aware: &[bool; 6]) -> Vec<Joints> {
    let mut out = joints.to_vec();
    for i in (0..6).filter(|&i| wrap_aware[i]) {
        for k in 1..out.len() {
            out[k][i] = out[k - 1][i] + wrap(out[k][i] - out[k - 1][i]);
        }
    }
    out
}

fn timing_name(status: param::ParamStatus) -> String {
    match status {
        param::ParamStatus::Point => "point",
        param::ParamStatus::Solved { .. } => "solved",
        param::ParamStatus::Slowed => "slowed",
        param::ParamStatus::Conservative => "conservative",
    }
    .to_string()
}

/// Builds, samples and verifies the trajectory of a plan (see the module docs for the pipeline).
///
/// # Arguments
/// * `limits`: the joint position limits the plan was made under (rates come from the robot);
/// * `plan`: one tool pose, joint vector and label per point;
/// * `plan_settings`: the settings the plan was made with: its continuity bound and wrap-awareness
///   decide the reconfiguration points ([`reconfiguration_points`]).
///
/// # Errors
/// [`Error::MissingRates`] for a robot without velocity or acceleration limits;
/// [`Error::InvalidSetting`] for bad settings, fewer than 2 points, or a plan whose lists differ in
/// length;
/// [`Error::NonFinite`] for a NaN joint value; the joint path's errors (a joint vector whose FK is
/// not its pose). A trajectory that fails a check is `Ok`: see [`Summary::verified`].
///
/// # Complexity
/// Per tracking segment its joint path and parameterisation (about linear in its points), per
/// reconfiguration one Ruckig calculation (and, with the blend on, at most
/// [`BlendSettings::max_solves`] conic programs), then `O(samples)` for sampling and verification.
///
/// # Example
/// See the [module docs](self).
pub fn build(
    robot: &Robot,
    limits: LimitSet,
    plan: &PlanData,
    plan_settings: &PlanSettings,
    settings: &Settings,
) -> Result<Trajectory> {
    settings.validate()?;
    plan_settings.validate()?;
    let rates = RateLimits::of_robot(robot)?;
    let n = plan.poses.len();
    if plan.joints.len() != n || plan.labels.len() != n || n < 2 {
        return Err(Error::InvalidSetting {
            field: "plan".into(),
            value: format!(
                "{} poses, {} joint vectors and {} labels",
                n,
                plan.joints.len(),
                plan.labels.len()
            ),
            reason: "one pose, joint vector and label per point, at least 2 points".into(),
        });
    }
    for q in &plan.joints {
        check_finite("plan.joints", q)?;
    }
    let at = reconfiguration_points(plan_settings, &plan.labels, &plan.joints);
    let q = unwrap_joints(&plan.joints, &plan_settings.wrap);
    let poses = &plan.poses[..];

    // Tracking segments: maximal runs between reconfigurations, timed from rest to rest.
    let bounds: Vec<(usize, usize)> = std::iter::once(0)
        .chain(at.iter().map(|&a| a - 1))
        .zip(at.iter().map(|&a| a - 2).chain(std::iter::once(n - 1)))
        .collect();
    let tracking = TrackingLimits {
        velocity: rates.velocity,
        acceleration: rates.acceleration,
        jerk: rates.jerk,
        tool_speed: Some(settings.speed),
    };
    let segments: Vec<Segment> = bounds
        .par_iter()
        .map(|&(first, last)| {
            let jp = JointPath::through(robot, &poses[first..=last], &q[first..=last], &settings.deviation)?;
            let timed = param::parameterize(robot, &jp, &tracking, &settings.param)?;
            Ok(Segment {
                first,
                last,
                timed: Arc::new(timed),
            })
        })
        .collect::<Result<_>>()?;

    // Reconfigurations: rest-to-rest joint motions between the segments' end states.
    let motions: Vec<Motion> = (0..at.len())
        .into_par_iter()
        .map(|j| {
            let a = &segments[j].timed;
            let from = a.state(a.duration()).q;
            let to = segments[j + 1].timed.state(0.0).q;
            Motion::rest_to_rest(&rates, &from, &to)
        })
        .collect::<Result<_>>()?;

    // The output's sample count is known up to the blends' savings: refuse a rate beyond the cap
    // now, before the blends sample their windows at that rate.
    let longest =
        segments.iter().map(|s| s.timed.duration()).sum::<f64>() + motions.iter().map(Motion::duration).sum::<f64>();
    sample::check_count(longest, settings.rate)?;

    // Blends: per reconfiguration, a verified faster window through it, where one exists.
    let bcx = blend::Context {
        robot,
        rates: &rates,
        position: robot.limits_for(limits),
        speed: settings.speed,
        deviation: &settings.deviation,
        rate: settings.rate,
    };
    let blends: Vec<Option<blend::Blend>> = if settings.blend.enabled {
        (0..at.len())
            .into_par_iter()
            .map(|j| {
                let (a, b) = (&segments[j], &segments[j + 1]);
                blend::try_blend(
                    &bcx,
                    &settings.blend,
                    j,
                    &a.timed,
                    &poses[a.first..=a.last],
                    &b.timed,
                    &poses[b.first..=b.last],
                    &motions[j],
                )
            })
            .collect::<Result<_>>()?
    } else {
        vec![None; at.len()]
    };

    // Chain.
    let mut pieces: Vec<Piece> = Vec::with_capacity(2 * segments.len() + 2 * at.len());
    let mut reconfigurations = Vec::with_capacity(at.len());
    let mut tracks = Vec::with_capacity(segments.len());
    let mut clock = 0.0;
    let mut stop_duration = 0.0;
    // Local time from which the current segment runs on its own (after a blend's window).
    let mut resume = 0.0;
    for (k, seg) in segments.iter().enumerate() {
        let tk = seg.timed.duration();
        // the tool is on this segment from the previous reconfiguration's end
        let track_start = reconfigurations.last().map_or(0.0, |r: &Reconfiguration| r.end);
        stop_duration += tk;
        // Where this segment hands over to the next piece: its end, or a blend's window start.
        let blend = blends.get(k).and_then(|b| b.as_ref());
        let hand_over = blend.map_or(tk, |b| b.before_from);
        pieces.push(Piece {
            segment: SegmentId::Track(k + 1),
            start: clock,
            end: clock + (hand_over - resume).max(0.0),
            source: Source::Track {
                segment: k,
                offset: resume,
            },
        });
        clock += (hand_over - resume).max(0.0);
        if k < at.len() {
            let m = &motions[k];
            stop_duration += m.duration();
            let (start, end, method, saved, stop_time);
            match blend {
                Some(b) => {
                    let b = Arc::new(b.clone());
                    let window_start = clock;
                    start = window_start + b.depart;
                    end = window_start + b.arrive;
                    saved = b.saved;
                    stop_time = b.duration + b.saved;
                    method = Method::Blend;
                    for (segment, from, to) in [
                        (SegmentId::Track(k + 1), 0.0, b.depart),
                        (SegmentId::Reconf(k + 1), b.depart, b.arrive),
                        (SegmentId::Track(k + 2), b.arrive, b.duration),
                    ] {
                        pieces.push(Piece {
                            segment,
                            start: window_start + from,
                            end: window_start + to,
                            source: Source::Blend {
                                blend: b.clone(),
                                origin: window_start,
                            },
                        });
                    }
                    clock = window_start + b.duration;
                    resume = b.after_until;
                }
                None => {
                    start = clock;
                    end = clock + m.duration();
                    saved = 0.0;
                    stop_time = m.duration();
                    method = Method::Stop;
                    pieces.push(Piece {
                        segment: SegmentId::Reconf(k + 1),
                        start,
                        end,
                        source: Source::Stop(m.clone()),
                    });
                    clock = end;
                    resume = 0.0;
                }
            }
            reconfigurations.push(Reconfiguration {
                at: at[k],
                from: plan.labels[at[k] - 2],
                to: plan.labels[at[k] - 1],
                start,
                end,
                method,
                rest_to_rest_duration: m.duration(),
                stop_time,
                saved,
            });
        }
        let jp = seg.timed.path();
        tracks.push(TrackSummary {
            name: SegmentId::Track(k + 1),
            first: seg.first + 1,
            last: seg.last + 1,
            start: track_start,
            end: reconfigurations.get(k).map_or(clock, |r| r.start),
            inserted_points: jp.deviation().inserted,
            timing: timing_name(seg.timed.status()),
        });
    }
    let mut traj = Trajectory {
        robot: robot.clone(),
        poses: Arc::new(poses.to_vec()),
        segments,
        pieces,
        summary: Summary {
            duration: 0.0,
            speed: settings.speed,
            limits: LimitsSummary {
                velocity: rates.velocity,
                acceleration: rates.acceleration,
                jerk: rates.jerk,
            },
            verified: verify::Verified::default(),
            reconfigurations,
            rate: settings.rate,
            samples: 0,
            stop_duration,
            segments: tracks,
        },
    };
    traj.summary.duration = traj.duration();
    let samples = traj.samples()?;
    let v = verify::verify(
        &traj,
        &samples,
        &verify::Bounds {
            rates,
            position: robot.limits_for(limits),
            tool_speed: settings.speed,
            deviation: settings.deviation,
        },
    )?;
    traj.summary.samples = samples.len();
    traj.summary.verified = v;
    Ok(traj)
}

/// [`build`] for a strategy's [`Plan`] on `path` ([`PlanData::from_plan`]).
///
/// # Errors
/// As [`PlanData::from_plan`] and [`build`].
///
/// # Example
/// See the [module docs](self).
pub fn from_plan(
    robot: &Robot,
    limits: LimitSet,
    path: &ToolPath,
    plan: &Plan,
    plan_settings: &PlanSettings,
    settings: &Settings,
) -> Result<Trajectory> {
    let data = PlanData::from_plan(plan, path)?;
    build(robot, limits, &data, plan_settings, settings)
}
