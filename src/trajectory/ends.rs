//! The ends of a trajectory off the path: from the robot's start configuration onto the path, and
//! off it to a home configuration ([`with_ends`]).
//!
//! ```text
//!   start --(joint motion: direct or detour)--> approach pose --(line along the tool axis)--> point 1
//!   ... the path's trajectory (track1, reconf1, ..., transitK, ...) ...
//!   last point --(line along the tool axis)--> retreat pose --(joint motion)--> home
//! ```
//!
//! The approach pose lies [`Ends::approach`] metres back along the tool's z axis from the first
//! tracked point (`pose * Trans(0, 0, -d)`: the tool's z axis points from the wrist to the tool
//! point, towards the work, docs/conventions.md section 1), and the retreat pose
//! [`Ends::retreat`] metres back along it from the last (the tool leaves the work the way it came).
//! Each line is tracked like the path: a joint path on the branch of the path's end point through
//! IK solutions every [`LINE_STEP`] metres, within the deviation bound, timed from rest to rest
//! under the joint rates and the tool-speed cap. The joint motions are the free-space motions of
//! [`super::free_space`]: in a cell a detour where the direct motion is not clear. Every piece is
//! from rest to rest, and the whole trajectory is sampled and verified again (joint limits, rates,
//! the tool checks on the lines, the scene).
//!
//! Segment names: `approach` (the motion from the start and the approach line), the path's own,
//! `retreat` (the retreat line), `home` (the motion home); the summary lists them in
//! [`super::Summary::ends`].

use std::sync::Arc;

use super::free_space::{free_motion, DetourContext, FreeMotion};
use super::joint_trajectory::{Piece, Segment, Source, Trajectory};
use super::param::{self, TrackingLimits};
use super::path::JointPath;
use super::settings::{Ends, Settings};
use super::stages::{push_legs, verify_all};
use super::summary::{EndMotion, Reconfiguration, SegmentId, TrackSummary, Transit};
use crate::error::{Error, Result};
use crate::kinematics::{fk, ik, Branch, Pose};
use crate::motion_time::RateLimits;
use crate::robot::{Joints, LimitSet, Robot};

/// Spacing of the IK solutions an approach or retreat line is built through, metres.
pub const LINE_STEP: f64 = 0.005;

/// The branch whose IK solution of `pose` is `q` (modulo full turns of each joint).
fn branch_of(robot: &Robot, pose: &Pose, q: &Joints) -> Result<Option<(Branch, Joints)>> {
    let sols = ik(robot, pose)?;
    let mut best: Option<(f64, Branch, Joints)> = None;
    for b in Branch::ALL {
        let Some(s) = sols.get(b) else { continue };
        let near = nearest_copy(&s.q, q);
        let d = near.iter().zip(q).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        if best.map_or(true, |(bd, _, _)| d < bd) {
            best = Some((d, b, near));
        }
    }
    Ok(best.filter(|(d, _, _)| *d < 1e-6).map(|(_, b, q)| (b, q)))
}

/// `q` with each joint taken at its copy `q_j + 2 k pi` nearest `near`.
fn nearest_copy(q: &Joints, near: &Joints) -> Joints {
    let tau = 2.0 * std::f64::consts::PI;
    std::array::from_fn(|j| q[j] + ((near[j] - q[j]) / tau).round() * tau)
}

/// A tracked line from the path's end point `on` (joint vector `q_on`) `d` metres back along the
/// tool's z axis, as (poses from `on` outwards, joint vectors on the same branch).
fn line_from(robot: &Robot, which: &str, on: &Pose, q_on: &Joints, d: f64) -> Result<(Vec<Pose>, Vec<Joints>)> {
    let Some((branch, q0)) = branch_of(robot, on, q_on)? else {
        return Err(Error::invalid_setting(
            which,
            d,
            "the trajectory's end joint vector is not an IK solution of its pose",
        ));
    };
    let n = (d / LINE_STEP).ceil().max(1.0) as usize;
    let axis = on.rotation * nalgebra::Vector3::z();
    let mut poses = vec![*on];
    let mut joints = vec![q0];
    for k in 1..=n {
        let p = Pose {
            position: on.position - axis * (d * k as f64 / n as f64),
            rotation: on.rotation,
        };
        let sols = ik(robot, &p)?;
        let Some(s) = sols.get(branch) else {
            return Err(Error::invalid_setting(
                which,
                d,
                format!(
                    "the line leaves the reach of branch {} at {:.4} m from the path",
                    branch.label(),
                    d * k as f64 / n as f64
                ),
            ));
        };
        let q = nearest_copy(&s.q, joints.last().unwrap_or(&q0));
        poses.push(p);
        joints.push(q);
    }
    Ok((poses, joints))
}

/// The trajectory `traj` (of the path, tracks, reconfigurations and transits) with its ends off
/// the path added (module docs): from `ends.start` (when given) by a joint motion to the approach
/// pose (when `ends.approach` is given, else the first point), along the approach line onto the
/// path, the path's trajectory, along the retreat line, and by a joint motion to `ends.home`. The
/// result is sampled and verified again as a whole ([`super::build`]'s stages 6 and 7), so its
/// summary covers every piece; the path's reconfigurations, tracks and transits keep their names
/// and move later by the time the approach takes.
///
/// # Errors
/// As [`Ends::validate`]; [`Error::InvalidSetting`] naming `approach` or `retreat` when the line
/// leaves the reach of the path end's IK branch; as [`JointPath::through`], [`param::parameterize`]
/// and [`super::build`] (rates, settings).
///
/// # Complexity
/// One IK per [`LINE_STEP`] of each line, its parameterisation, at most two detour searches, then
/// `O(samples)` for the verification.
///
/// # Example
/// ```
/// use ikpath::{execute::plan_path, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}, trajectory};
/// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
/// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
/// let plan = plan_path(&robot, &path, &o).unwrap();
/// let ps = o.settings(&robot, &path).unwrap();
/// let ts = trajectory::Settings::default();
/// let t = trajectory::from_plan(&robot, LimitSet::Survey, &path, &plan, &ps, &ts).unwrap();
/// let start = [0.0, 0.2, -0.2, 0.0, 0.3, 0.0];
/// let ends = trajectory::Ends { start: Some(start), approach: Some(0.02), retreat: Some(0.02), home: Some(start) };
/// let framed = trajectory::with_ends(&robot, LimitSet::Survey, &t, &ends, &ts).unwrap();
/// assert!(framed.summary().verified.ok);
/// assert_eq!(framed.sample(0.0).0, start);
/// assert_eq!(framed.sample(framed.duration()).0, start);
/// assert_eq!(framed.segment_at(0.0), trajectory::SegmentId::Approach);
/// ```
pub fn with_ends(
    robot: &Robot,
    limits: LimitSet,
    traj: &Trajectory,
    ends: &Ends,
    settings: &Settings,
) -> Result<Trajectory> {
    ends.validate()?;
    settings.validate()?;
    if ends.is_empty() {
        return Ok(traj.clone());
    }
    let rates = RateLimits::of_robot(robot)?;
    let context = settings.checker.as_ref().map(|c| DetourContext {
        checker: c,
        limits: robot.limits_for(limits),
        settings: &settings.detour,
    });
    let tracking = TrackingLimits {
        velocity: rates.velocity,
        acceleration: rates.acceleration,
        jerk: rates.jerk,
        tool_speed: Some(settings.speed),
    };
    let timed_line = |poses: &[Pose], joints: &[Joints]| -> Result<Arc<param::TimedPath>> {
        let jp = JointPath::through(robot, poses, joints, &settings.deviation)?;
        Ok(Arc::new(param::parameterize(robot, &jp, &tracking, &settings.param)?))
    };
    let q_first = traj.sample(0.0).0;
    let q_last = traj.sample(traj.duration()).0;
    let mut segments = traj.segments.clone();
    let mut pieces: Vec<Piece> = Vec::new();
    let mut motions: Vec<EndMotion> = Vec::new();
    let mut clock = 0.0;
    // The approach line, outwards from the first point, then reversed: it runs onto the path.
    let approach = match ends.approach {
        Some(d) => {
            let (mut poses, mut joints) = line_from(robot, "approach", &fk(robot, &q_first)?, &q_first, d)?;
            poses.reverse();
            joints.reverse();
            Some((d, poses, joints))
        }
        None => None,
    };
    let on_path_from = approach.as_ref().map_or(q_first, |(_, _, j)| j[0]);
    let push_motion = |pieces: &mut Vec<Piece>,
                       motions: &mut Vec<EndMotion>,
                       clock: &mut f64,
                       name: SegmentId,
                       m: FreeMotion,
                       from: Joints,
                       to: Joints| {
        push_legs(pieces, name, *clock, &m);
        motions.push(EndMotion {
            name,
            method: m.method_name().into(),
            start: *clock,
            end: *clock + m.duration(),
            from,
            to,
            distance_m: None,
            detour: m.detour.clone(),
        });
        *clock += m.duration();
    };
    let push_line = |pieces: &mut Vec<Piece>,
                     motions: &mut Vec<EndMotion>,
                     segments: &mut Vec<Segment>,
                     clock: &mut f64,
                     name: SegmentId,
                     d: f64,
                     poses: Vec<Pose>,
                     joints: &[Joints]|
     -> Result<()> {
        let timed = timed_line(&poses, joints)?;
        let duration = timed.duration();
        segments.push(Segment {
            first: 0,
            last: poses.len() - 1,
            timed,
            own: Some(Arc::new(poses)),
        });
        pieces.push(Piece {
            segment: name,
            start: *clock,
            end: *clock + duration,
            source: Source::Track {
                segment: segments.len() - 1,
                offset: 0.0,
            },
        });
        motions.push(EndMotion {
            name,
            method: "line".into(),
            start: *clock,
            end: *clock + duration,
            from: joints[0],
            to: joints[joints.len() - 1],
            distance_m: Some(d),
            detour: None,
        });
        *clock += duration;
        Ok(())
    };
    if let Some(start) = ends.start {
        let m = free_motion(&rates, &start, &on_path_from, context.as_ref())?;
        push_motion(
            &mut pieces,
            &mut motions,
            &mut clock,
            SegmentId::Approach,
            m,
            start,
            on_path_from,
        );
    }
    if let Some((d, poses, joints)) = approach {
        push_line(
            &mut pieces,
            &mut motions,
            &mut segments,
            &mut clock,
            SegmentId::Approach,
            d,
            poses,
            &joints,
        )?;
    }
    // The path's trajectory, later by the approach's time.
    let t0 = clock;
    for p in &traj.pieces {
        pieces.push(Piece {
            segment: p.segment,
            start: p.start + t0,
            end: p.end + t0,
            source: match &p.source {
                Source::Blend { blend, origin } => Source::Blend {
                    blend: blend.clone(),
                    origin: origin + t0,
                },
                other => other.clone(),
            },
        });
    }
    clock += traj.duration();
    let mut off_path_to = q_last;
    if let Some(d) = ends.retreat {
        let (poses, joints) = line_from(robot, "retreat", &fk(robot, &q_last)?, &q_last, d)?;
        off_path_to = joints[joints.len() - 1];
        push_line(
            &mut pieces,
            &mut motions,
            &mut segments,
            &mut clock,
            SegmentId::Retreat,
            d,
            poses,
            &joints,
        )?;
    }
    if let Some(home) = ends.home {
        let m = free_motion(&rates, &off_path_to, &home, context.as_ref())?;
        push_motion(
            &mut pieces,
            &mut motions,
            &mut clock,
            SegmentId::Home,
            m,
            off_path_to,
            home,
        );
    }
    let s = &traj.summary;
    let mut summary = s.clone();
    summary.reconfigurations = s
        .reconfigurations
        .iter()
        .map(|r| Reconfiguration {
            start: r.start + t0,
            end: r.end + t0,
            ..r.clone()
        })
        .collect();
    summary.segments = s
        .segments
        .iter()
        .map(|k| TrackSummary {
            start: k.start + t0,
            end: k.end + t0,
            ..k.clone()
        })
        .collect();
    summary.transits = s
        .transits
        .iter()
        .map(|k| Transit {
            start: k.start + t0,
            end: k.end + t0,
            ..k.clone()
        })
        .collect();
    let off_path: f64 = motions.iter().map(|m| m.end - m.start).sum();
    summary.stop_duration = s.stop_duration + off_path;
    summary.ends = motions;
    summary.rate = settings.rate;
    let mut out = Trajectory {
        robot: robot.clone(),
        poses: traj.poses.clone(),
        segments,
        pieces,
        summary,
    };
    out.summary.duration = out.duration();
    verify_all(&mut out, limits, &rates, settings)?;
    Ok(out)
}
