//! Building a trajectory from a plan: the pipeline's stages (the module docs of
//! [`crate::trajectory`]), each a function of the previous one's output, in the order they run:
//!
//! ```text
//!   PlanData --1--> reconfiguration points --2--> tracking segments (timed, rest to rest)
//!            --3--> reconfiguration motions (Ruckig) --5--> blends (where faster and verified)
//!            --4--> chain of pieces + summary --6--> samples at the rate, verified
//! ```
//!
//! (The blends run before the chain because the chain hands over to a blend's window where one
//! was kept.) An error names the stage's input that was malformed; a trajectory that fails a check
//! is returned with its [`Summary::verified`](super::Summary) saying which.

use std::sync::Arc;

use rayon::prelude::*;

use super::blend::{self, Blend};
use super::clearance;
use super::free_space::{free_motion, DetourContext, FreeMotion};
use super::joint_trajectory::{Piece, Segment, Source, Trajectory};
use super::param::{self, TrackingLimits};
use super::path::JointPath;
use super::plan_data::{reconfiguration_points, unwrap_joints, PlanData};
use super::sample;
use super::settings::Settings;
use super::summary::{LimitsSummary, Method, Reconfiguration, SegmentId, Summary, TrackSummary, Verified};
use super::verify;
use crate::collision::Checker;
use crate::error::{check_finite, Error, Result};
use crate::motion_time::RateLimits;
use crate::path::ToolPath;
use crate::plan::{Plan, PlanSettings};
use crate::robot::{Joints, LimitSet, Robot};

/// Builds, samples and verifies the trajectory of a plan (see the module docs for the stages).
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
/// [`blend::BlendSettings::max_solves`] conic programs), then `O(samples)` for sampling and
/// verification.
///
/// # Example
/// See the [module docs](crate::trajectory).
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
    check_plan(plan)?;
    // 1. Reconfiguration points, exactly the plan's definition.
    let at = reconfiguration_points(plan_settings, &plan.labels, &plan.joints);
    let q = unwrap_joints(&plan.joints, &plan_settings.wrap);
    // 2. Tracking segments.
    let segments = tracking_segments(robot, &plan.poses, &q, &at, &rates, settings)?;
    // 3. Reconfigurations (detours where the direct motion is not clear).
    let context = settings.checker.as_ref().map(|c| DetourContext {
        checker: c,
        limits: robot.limits_for(limits),
        settings: &settings.detour,
    });
    let motions = reconfiguration_motions(&segments, &rates, context.as_ref())?;
    // The output's sample count is known up to the blends' savings: refuse a rate beyond the cap
    // now, before the blends sample their windows at that rate.
    let longest = segments.iter().map(|s| s.timed.duration()).sum::<f64>()
        + motions.iter().map(FreeMotion::duration).sum::<f64>();
    sample::check_count(longest, settings.rate)?;
    // 5. Blends.
    let blends = blends(robot, limits, &plan.poses, &segments, &motions, &rates, settings)?;
    // 4. Chain.
    let chained = chain(&plan.labels, &at, &segments, &motions, &blends);
    let mut traj = Trajectory {
        robot: robot.clone(),
        poses: Arc::new(plan.poses.clone()),
        segments,
        pieces: chained.pieces,
        summary: Summary {
            duration: 0.0,
            speed: settings.speed,
            limits: LimitsSummary {
                velocity: rates.velocity,
                acceleration: rates.acceleration,
                jerk: rates.jerk,
            },
            verified: Verified::default(),
            reconfigurations: chained.reconfigurations,
            rate: settings.rate,
            samples: 0,
            stop_duration: chained.stop_duration,
            segments: chained.tracks,
            transits: Vec::new(),
            uncovered: Vec::new(),
            ends: Vec::new(),
        },
    };
    traj.summary.duration = traj.duration();
    verify_all(&mut traj, limits, &rates, settings)?;
    if settings.checker.is_some() {
        let blended = traj.summary.reconfigurations.iter().any(|r| r.method == Method::Blend);
        if traj.summary.verified.collision_ok == Some(false) && blended {
            let stops = Settings {
                blend: blend::BlendSettings {
                    enabled: false,
                    ..settings.blend.clone()
                },
                ..settings.clone()
            };
            let other = build(robot, limits, plan, plan_settings, &stops)?;
            if other.summary.verified.collision_ok == Some(true) {
                return Ok(other);
            }
        }
    }
    Ok(traj)
}

/// Stages 6 and 7: the samples at the rate, every check of [`verify`] on them, and in a cell the
/// scene's clearances on them and between them, into the summary.
pub(crate) fn verify_all(
    traj: &mut Trajectory,
    limits: LimitSet,
    rates: &RateLimits,
    settings: &Settings,
) -> Result<()> {
    // 6. Samples and verification.
    let samples = traj.samples()?;
    let v = verify::verify(
        traj,
        &samples,
        &verify::Bounds {
            rates: *rates,
            position: traj.robot.limits_for(limits),
            tool_speed: settings.speed,
            deviation: settings.deviation,
        },
    )?;
    traj.summary.samples = samples.len();
    traj.summary.verified = v;
    // 7. The scene.
    if let Some(checker) = &settings.checker {
        scene_check(traj, &samples, checker, &rates.acceleration);
    }
    Ok(())
}

/// Stage 7: the scene's clearances on `samples` and between them, into the summary.
fn scene_check(traj: &mut Trajectory, samples: &[sample::Sample], checker: &Checker, acceleration: &Joints) {
    let c = clearance::check(traj, samples, checker, acceleration);
    let v = &mut traj.summary.verified;
    v.collision_ok = Some(c.ok);
    v.collision_approximate = Some(checker.is_approximate());
    if let Some((d, pair, t)) = c.min {
        v.min_clearance = Some(d);
        v.min_clearance_pair = Some(pair);
        v.min_clearance_time = Some(t);
    }
    if let Some(f) = c.failure {
        v.ok = false;
        v.failures.push(f);
    }
}

/// [`build`] for a strategy's [`Plan`] on `path` ([`PlanData::from_plan`]).
///
/// # Errors
/// As [`PlanData::from_plan`] and [`build`].
///
/// # Complexity
/// As [`build`].
///
/// # Example
/// See the [module docs](crate::trajectory).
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

/// The pipeline's input checks: one pose, joint vector and label per point, at least 2 points,
/// finite joint values.
fn check_plan(plan: &PlanData) -> Result<()> {
    let n = plan.poses.len();
    if plan.joints.len() != n || plan.labels.len() != n || n < 2 {
        return Err(Error::invalid_setting(
            "plan",
            format!(
                "{} poses, {} joint vectors and {} labels",
                n,
                plan.joints.len(),
                plan.labels.len()
            ),
            "one pose, joint vector and label per point, at least 2 points",
        ));
    }
    for q in &plan.joints {
        check_finite("plan.joints", q)?;
    }
    Ok(())
}

/// Stage 2: the maximal runs of points between reconfigurations, each a joint path through its
/// (unwrapped) joint vectors on which the tool stays within the deviation bound, timed from rest to
/// rest under the joint rates and the tool-speed cap.
fn tracking_segments(
    robot: &Robot,
    poses: &[crate::kinematics::Pose],
    q: &[Joints],
    at: &[usize],
    rates: &RateLimits,
    settings: &Settings,
) -> Result<Vec<Segment>> {
    let n = poses.len();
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
    bounds
        .par_iter()
        .map(|&(first, last)| {
            let jp = JointPath::through(robot, &poses[first..=last], &q[first..=last], &settings.deviation)?;
            let timed = param::parameterize(robot, &jp, &tracking, &settings.param)?;
            Ok(Segment {
                first,
                last,
                timed: Arc::new(timed),
                own: None,
            })
        })
        .collect()
}

/// Stage 3: per reconfiguration, the rest-to-rest joint motion between the end state of the
/// segment before and the start state of the segment after: direct, or in a cell a detour where
/// the direct motion is not clear ([`free_motion`]).
fn reconfiguration_motions(
    segments: &[Segment],
    rates: &RateLimits,
    context: Option<&DetourContext<'_>>,
) -> Result<Vec<FreeMotion>> {
    (0..segments.len().saturating_sub(1))
        .into_par_iter()
        .map(|j| {
            let a = &segments[j].timed;
            let from = a.state(a.duration()).q;
            let to = segments[j + 1].timed.state(0.0).q;
            free_motion(rates, &from, &to, context)
        })
        .collect()
}

/// Stage 5: per reconfiguration, a verified faster window through it, where one exists (none with
/// the blend off).
fn blends(
    robot: &Robot,
    limits: LimitSet,
    poses: &[crate::kinematics::Pose],
    segments: &[Segment],
    motions: &[FreeMotion],
    rates: &RateLimits,
    settings: &Settings,
) -> Result<Vec<Option<Blend>>> {
    if !settings.blend.enabled {
        return Ok(vec![None; motions.len()]);
    }
    let cx = blend::Context {
        robot,
        rates,
        position: robot.limits_for(limits),
        speed: settings.speed,
        deviation: &settings.deviation,
        rate: settings.rate,
    };
    (0..motions.len())
        .into_par_iter()
        .map(|j| {
            // a blend replaces the direct motion only: never a detour, nor a motion that needed one
            let Some(direct) = motions[j].direct().filter(|_| motions[j].detour.is_none()) else {
                return Ok(None);
            };
            let (a, b) = (&segments[j], &segments[j + 1]);
            blend::try_blend(
                &cx,
                &settings.blend,
                j,
                &a.timed,
                &poses[a.first..=a.last],
                &b.timed,
                &poses[b.first..=b.last],
                direct,
            )
        })
        .collect()
}

/// What stage 4 chains: the pieces in time order and the summary's rows.
struct Chained {
    pieces: Vec<Piece>,
    reconfigurations: Vec<Reconfiguration>,
    tracks: Vec<TrackSummary>,
    stop_duration: f64,
}

/// Stage 4: `track1, reconf1, track2, ..., trackK`, each piece starting where and when the previous
/// one stopped; at a kept blend, the window's three pieces instead of the end of one segment, the
/// stop-move-resume motion and the start of the next.
fn chain(
    labels: &[crate::kinematics::Branch],
    at: &[usize],
    segments: &[Segment],
    motions: &[FreeMotion],
    blends: &[Option<Blend>],
) -> Chained {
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
                    method = if m.is_detour() { Method::Detour } else { Method::Direct };
                    push_legs(&mut pieces, SegmentId::Reconf(k + 1), clock, m);
                    clock = end;
                    resume = 0.0;
                }
            }
            reconfigurations.push(Reconfiguration {
                at: at[k],
                from: labels[at[k] - 2],
                to: labels[at[k] - 1],
                start,
                end,
                method,
                rest_to_rest_duration: m.direct_duration,
                stop_time,
                saved,
                detour: m.detour.clone(),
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
    Chained {
        pieces,
        reconfigurations,
        tracks,
        stop_duration,
    }
}

/// The legs of a motion as pieces of `segment` from `clock` on, one per leg, each from rest to rest.
pub(crate) fn push_legs(pieces: &mut Vec<Piece>, segment: SegmentId, clock: f64, m: &FreeMotion) {
    let mut t = clock;
    for leg in &m.legs {
        pieces.push(Piece {
            segment,
            start: t,
            end: t + leg.duration(),
            source: Source::Stop(leg.clone()),
        });
        t += leg.duration();
    }
}

/// How a tracking segment's time parameterisation ended, as the summary writes it.
fn timing_name(status: param::ParamStatus) -> String {
    match status {
        param::ParamStatus::Point => "point",
        param::ParamStatus::Solved { .. } => "solved",
        param::ParamStatus::Slowed => "slowed",
        param::ParamStatus::Conservative => "conservative",
    }
    .to_string()
}
