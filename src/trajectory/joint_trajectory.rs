//! The timed joint trajectory ([`Trajectory`]): pieces chained in time from rest to rest (tracking
//! segments, reconfiguration motions, blend windows), each evaluated by what moves the robot
//! during it, and its queries: the joint state at any time, the segment a time belongs to, when the
//! tool passes each path point, and where on the path the tool should be.
//!
//! ```text
//!   t:  0 ---- track1 ---- | reconf1 | ---- track2 ---- ... ---- trackK ---- duration
//!       Piece { segment, start, end, source: Track | Stop(Motion) | Blend(window) }
//! ```

use std::sync::Arc;

use super::blend::Blend;
use super::param::TimedPath;
use super::path::deviation_at;
use super::reconfigure::Motion;
use super::summary::{SegmentId, Summary};
use crate::kinematics::Pose;
use crate::robot::{Joints, Robot};

/// What a piece of the trajectory evaluates.
#[derive(Debug, Clone)]
pub(crate) enum Source {
    /// A tracking segment's timed path at local time `offset + (t - start)`.
    Track { segment: usize, offset: f64 },
    /// A rest-to-rest reconfiguration motion.
    Stop(Motion),
    /// A blend window at window time `t - origin` (the three pieces of one window share it).
    Blend { blend: Arc<Blend>, origin: f64 },
}

/// One time interval of the trajectory and what moves the robot during it.
#[derive(Debug, Clone)]
pub struct Piece {
    pub(crate) segment: SegmentId,
    pub(crate) start: f64,
    pub(crate) end: f64,
    pub(crate) source: Source,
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

/// One tracking segment's data: its points (0-based, inclusive) and its timed path. A line off
/// the path (approach, retreat) carries its own poses (`own`; `first..=last` index them).
#[derive(Debug, Clone)]
pub(crate) struct Segment {
    pub(crate) first: usize,
    pub(crate) last: usize,
    pub(crate) timed: Arc<TimedPath>,
    pub(crate) own: Option<Arc<Vec<Pose>>>,
}

/// A timed joint trajectory: pieces chained in time, from rest to rest, with its summary.
/// Cheap to clone (the pieces' data are shared).
///
/// # Example
/// ```
/// use ikpath::path::experiments::experiment;
/// use ikpath::trajectory::{self, SegmentId, Settings};
/// use ikpath::{execute::plan_path, plan::PlanOptions, robot::{LimitSet, Robot}};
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
    pub(crate) robot: Robot,
    pub(crate) poses: Arc<Vec<Pose>>,
    pub(crate) segments: Vec<Segment>,
    pub(crate) pieces: Vec<Piece>,
    pub(crate) summary: Summary,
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

    /// The poses of the path it follows (base frame), one per plan point, in order.
    pub fn poses(&self) -> &[Pose] {
        &self.poses
    }

    /// The tracking segments' timed paths, in order.
    pub fn tracking_segments(&self) -> impl Iterator<Item = &TimedPath> {
        self.segments.iter().map(|s| s.timed.as_ref())
    }

    /// The time (seconds) at which the tool passes each path point (one per plan point, in order):
    /// the first time its tracking segment's path parameter reaches the point's. A point the
    /// trajectory does not track ([`Summary::uncovered`]) gets the time the tool left the path
    /// before it (the start of the transit across it).
    ///
    /// # Complexity
    /// `O(n log(1/eps))` piece evaluations (a bisection per point).
    pub fn point_times(&self) -> Vec<f64> {
        let mut out = vec![0.0; self.poses.len()];
        for (k, seg) in self.segments.iter().enumerate() {
            if seg.own.is_some() {
                continue; // a line off the path: no path point on it
            }
            // the time span of the segment's pieces (a blend window's included)
            let mine = self.pieces.iter().filter(|p| p.segment == SegmentId::Track(k + 1));
            let (lo, hi) = mine.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.start), b.max(p.end))
            });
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
        for run in &self.summary.uncovered {
            // points `first..=last` (1-based): the transit that crosses them, else an end
            let t = match self
                .summary
                .transits
                .iter()
                .find(|t| t.from_point < run.first && run.last < t.to_point)
            {
                Some(t) => t.start,
                None if run.first == 1 => 0.0,
                None => self.duration(),
            };
            for slot in &mut out[run.first - 1..run.last.min(self.poses.len())] {
                *slot = t;
            }
        }
        out
    }

    /// Whether the tool follows a tracked line at `t` (a tracking segment, or an approach or
    /// retreat line), so that the tool checks apply.
    pub(crate) fn tracks_at(&self, t: f64) -> bool {
        self.locate(t.clamp(0.0, self.duration())).is_some()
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
    pub(crate) fn path_deviation(&self, t: f64, pose: &Pose) -> Option<(f64, f64)> {
        let (k, s) = self.locate(t)?;
        let seg = &self.segments[k];
        let poses = match &seg.own {
            Some(own) => &own[seg.first..=seg.last],
            None => &self.poses[seg.first..=seg.last],
        };
        Some(deviation_at(poses, seg.timed.path().waypoint_s(), s, pose))
    }
}
