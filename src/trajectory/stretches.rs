//! Executing a plan stretch by stretch: a plan with uncovered points cannot be followed across
//! them, so each maximal run of covered points (a *stretch*, at least 2 points) becomes a
//! trajectory of its own, from rest to rest, timed and verified on its own.
//!
//! A stretch's trajectory is [`from_plan`] of the plan restricted to the stretch: the same
//! candidates on the same availability, the plan settings restricted to the stretch
//! ([`PlanSettings::restricted`]), the stretch's poses. A feasible plan has one stretch, the whole
//! path, whose trajectory is exactly [`from_plan`] of the plan.
//!
//! [`join`] makes one trajectory of the stretches: each joined to the next by a transit across the
//! uncovered points.

use std::sync::Arc;

use super::free_space::{free_motion, DetourContext};
use super::joint_trajectory::{Piece, Segment, Source, Trajectory};
use super::settings::Settings;
use super::stages::{from_plan, push_legs, verify_all};
use super::summary::{Reconfiguration, SegmentId, Summary, TrackSummary, Transit};
use crate::candidates::{runs_of, Availability, Run};
use crate::error::{Error, Result};
use crate::motion_time::RateLimits;
use crate::path::ToolPath;
use crate::plan::{Plan, PlanSettings};
use crate::robot::{LimitSet, Robot};

/// The executed trajectory of one covered stretch of a plan.
#[derive(Debug, Clone)]
pub struct Stretch {
    /// The stretch of path points, 1-based inclusive.
    pub stretch: Run,
    /// The trajectory, with its deterministic summary (duration, verification, reconfigurations).
    pub trajectory: Trajectory,
}

/// The stretches of `plan` that execute: its maximal runs of covered points of at least 2 points
/// (a single covered point between uncovered ones has no motion), in path order.
///
/// # Complexity
/// `O(n)`.
///
/// # Example
/// ```
/// use ikpath::{execute::plan_path, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
/// let path = experiment(1, 20).unwrap();
/// let plan = plan_path(&Robot::akb_irv1(), &path, &PlanOptions { limits: LimitSet::Survey, ..Default::default() }).unwrap();
/// let s = ikpath::trajectory::covered_stretches(&plan);
/// assert_eq!((s.len(), s[0].first, s[0].last), (1, 1, 20));
/// ```
pub fn covered_stretches(plan: &Plan) -> Vec<Run> {
    let covered: Vec<bool> = plan.points().iter().map(Option::is_some).collect();
    runs_of(&covered).into_iter().filter(|r| r.len() >= 2).collect()
}

/// The trajectory of points `stretch` (1-based inclusive) of `plan`, made on `availability` with
/// `settings` along `path` (see the module docs). Every point of the stretch must be covered.
///
/// # Errors
/// [`Error::InvalidSetting`] (field `stretch`) for a stretch outside the plan or with an uncovered
/// point; as [`Availability::new`], [`Plan::from_choice`], [`ToolPath::new`] and [`from_plan`].
///
/// # Complexity
/// That of [`from_plan`] on the stretch's points, plus `O(stretch)` copies.
///
/// # Example
/// ```
/// use ikpath::{trajectory, candidates::Run, execute::plan_path, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
/// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
/// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
/// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
/// let plan = plan_path(&robot, &path, &o).unwrap();
/// let ts = trajectory::Settings::default();
/// let part = trajectory::stretch(&robot, LimitSet::Survey, &path, &plan, &av, &s, &ts, Run { first: 5, last: 12 }).unwrap();
/// assert!(part.summary().verified.ok);
/// ```
#[allow(clippy::too_many_arguments)] // the inputs of `from_plan`, the availability and the stretch
pub fn stretch(
    robot: &Robot,
    limits: LimitSet,
    path: &ToolPath,
    plan: &Plan,
    availability: &Availability,
    settings: &PlanSettings,
    trajectory: &Settings,
    stretch: Run,
) -> Result<Trajectory> {
    let n = plan.len();
    let bad = |reason: String| Error::invalid_setting("stretch", format!("{}-{}", stretch.first, stretch.last), reason);
    if stretch.first < 1 || stretch.first > stretch.last || stretch.last > n {
        return Err(bad(format!("outside the plan's points 1..={n}")));
    }
    let range = stretch.first - 1..stretch.last;
    if let Some(i) = range.clone().find(|&i| plan.point(i).is_none()) {
        return Err(bad(format!("point {} is uncovered", i + 1)));
    }
    if range.len() == n && path.len() == n {
        return from_plan(robot, limits, path, plan, settings, trajectory);
    }
    let sub_av = Availability::new(availability.set(), availability.points()[range.clone()].to_vec())?;
    let choice = plan.choice()[range.clone()].to_vec();
    let sub_settings = settings.restricted(range.clone());
    let sub_plan = Plan::from_choice(plan.strategy.clone(), &sub_av, &sub_settings, choice)?;
    let sub_path = ToolPath::new(path.name(), path.poses()[range].to_vec())?;
    from_plan(robot, limits, &sub_path, &sub_plan, settings, trajectory)
}

/// The trajectory of every covered stretch of `plan` ([`covered_stretches`]), each on its own
/// ([`stretch`]), in path order.
///
/// # Errors
/// As [`stretch`].
///
/// # Complexity
/// That of [`from_plan`] summed over the stretches.
///
/// # Example
/// ```
/// use ikpath::{trajectory, execute::plan_path, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
/// let (robot, path) = (Robot::akb_irv1(), experiment(3, 100).unwrap());
/// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
/// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
/// let plan = plan_path(&robot, &path, &o).unwrap();
/// let ts = trajectory::Settings::default();
/// let parts = trajectory::from_plan_stretches(&robot, LimitSet::Survey, &path, &plan, &av, &s, &ts).unwrap();
/// assert_eq!(parts.len(), trajectory::covered_stretches(&plan).len());
/// ```
pub fn from_plan_stretches(
    robot: &Robot,
    limits: LimitSet,
    path: &ToolPath,
    plan: &Plan,
    availability: &Availability,
    settings: &PlanSettings,
    trajectory: &Settings,
) -> Result<Vec<Stretch>> {
    covered_stretches(plan)
        .into_iter()
        .map(|s| {
            Ok(Stretch {
                stretch: s,
                trajectory: stretch(robot, limits, path, plan, availability, settings, trajectory, s)?,
            })
        })
        .collect()
}

/// One trajectory of a whole plan with uncovered points: its executed stretches (in path order,
/// as [`from_plan_stretches`] returns them) chained in time, each joined to the next by a
/// **transit** (`transit1`, ...: the rest-to-rest, time-optimal, jerk-limited joint motion from
/// the last joint vector of one stretch to the first of the next, as a reconfiguration moves; in a
/// cell a detour where that direct motion is not clear, [`super::free_space`]), then sampled and verified as one ([`super::build`]'s stages 6 and 7: in
/// a cell the transits are checked against the scene like every other sample). Segment numbers run
/// on along the path (`track1`, `reconf1`, `track2`, `transit1`, `track3`, ...); the summary lists
/// the transits and the points the trajectory does not track ([`super::Summary::uncovered`]). A
/// single stretch that spans the whole path is returned as it is.
///
/// # Errors
/// [`Error::InvalidSetting`] (field `stretches`) for no stretch, stretches out of path order or
/// outside the path; as [`super::build`] (the robot's rates, the settings).
///
/// # Complexity
/// `O(pieces)` to chain, one Ruckig motion per transit, then `O(samples)` for the verification.
///
/// # Example
/// ```
/// use ikpath::{candidates::{Availability, CandidateSet}, plan::{plan, Exact, PlanSettings, Problem}};
/// use ikpath::{path::experiments::experiment, robot::{LimitSet, Robot}, trajectory::{self, SegmentId}};
/// let (robot, path) = (Robot::akb_irv1(), experiment(1, 30).unwrap());
/// let full = Availability::compute(&robot, &path, LimitSet::Survey, CandidateSet::Paper4).unwrap();
/// // points 11-15 uncovered
/// let points = full.points().iter().enumerate().map(|(i, p)| if (10..15).contains(&i) { vec![] } else { p.clone() }).collect();
/// let av = Availability::new(CandidateSet::Paper4, points).unwrap();
/// let s = PlanSettings::for_path(&robot, LimitSet::Survey, ikpath::plan::Criterion::Reconfiguration, &path, &Default::default()).unwrap();
/// let p = plan(&Exact::default(), &Problem::new(&av, &s)).unwrap();
/// let ts = trajectory::Settings::default();
/// let parts = trajectory::from_plan_stretches(&robot, LimitSet::Survey, &path, &p, &av, &s, &ts).unwrap();
/// let t = trajectory::join_stretches(&robot, LimitSet::Survey, &path, &parts, &ts).unwrap();
/// assert!(t.summary().verified.ok);
/// assert_eq!(t.summary().transits.len(), 1);
/// assert_eq!(t.summary().uncovered, vec![ikpath::candidates::Run { first: 11, last: 15 }]);
/// assert!(t.pieces().iter().any(|p| p.segment() == SegmentId::Transit(1)));
/// ```
pub fn join(
    robot: &Robot,
    limits: LimitSet,
    path: &ToolPath,
    stretches: &[Stretch],
    settings: &Settings,
) -> Result<Trajectory> {
    let n = path.len();
    let bad = |reason: &str| Error::invalid_setting("stretches", stretches.len(), reason.to_string());
    let Some(first) = stretches.first() else {
        return Err(bad("no covered stretch of at least 2 points to execute"));
    };
    if stretches.len() == 1 && first.stretch.first == 1 && first.stretch.last == n {
        return Ok(first.trajectory.clone());
    }
    if stretches.windows(2).any(|w| w[1].stretch.first <= w[0].stretch.last)
        || stretches.iter().any(|s| s.stretch.last > n)
    {
        return Err(bad("stretches must be disjoint, in path order, inside the path"));
    }
    settings.validate()?;
    let rates = RateLimits::of_robot(robot)?;
    let context = settings.checker.as_ref().map(|c| DetourContext {
        checker: c,
        limits: robot.limits_for(limits),
        settings: &settings.detour,
    });
    let mut segments = Vec::new();
    let mut pieces = Vec::new();
    let mut reconfigurations = Vec::new();
    let mut tracks = Vec::new();
    let mut transits = Vec::new();
    let mut stop_duration = 0.0;
    let mut clock = 0.0;
    for (i, st) in stretches.iter().enumerate() {
        let t = &st.trajectory;
        let at = st.stretch.first - 1;
        let (seg0, track0, reconf0) = (segments.len(), tracks.len(), reconfigurations.len());
        let renumber = |id: SegmentId| match id {
            SegmentId::Track(k) => SegmentId::Track(k + track0),
            SegmentId::Reconf(k) => SegmentId::Reconf(k + reconf0),
            SegmentId::Transit(k) => SegmentId::Transit(k + transits.len()),
            end => end,
        };
        for p in &t.pieces {
            pieces.push(Piece {
                segment: renumber(p.segment),
                start: p.start + clock,
                end: p.end + clock,
                source: match &p.source {
                    Source::Track { segment, offset } => Source::Track {
                        segment: segment + seg0,
                        offset: *offset,
                    },
                    Source::Stop(m) => Source::Stop(m.clone()),
                    Source::Blend { blend, origin } => Source::Blend {
                        blend: blend.clone(),
                        origin: origin + clock,
                    },
                },
            });
        }
        let s = &t.summary;
        for r in &s.reconfigurations {
            reconfigurations.push(Reconfiguration {
                at: r.at + at,
                start: r.start + clock,
                end: r.end + clock,
                ..r.clone()
            });
        }
        for k in &s.segments {
            tracks.push(TrackSummary {
                name: renumber(k.name),
                first: k.first + at,
                last: k.last + at,
                start: k.start + clock,
                end: k.end + clock,
                ..k.clone()
            });
        }
        segments.extend(t.segments.iter().map(|g| Segment {
            first: g.first + at,
            last: g.last + at,
            timed: g.timed.clone(),
            own: g.own.clone(),
        }));
        stop_duration += s.stop_duration;
        clock += t.duration();
        if let Some(next) = stretches.get(i + 1) {
            let from = t.sample(t.duration()).0;
            let to = next.trajectory.sample(0.0).0;
            let m = free_motion(&rates, &from, &to, context.as_ref())?;
            let name = SegmentId::Transit(transits.len() + 1);
            push_legs(&mut pieces, name, clock, &m);
            transits.push(Transit {
                name,
                from_point: st.stretch.last,
                to_point: next.stretch.first,
                start: clock,
                end: clock + m.duration(),
                method: m.method_name().into(),
                detour: m.detour.clone(),
            });
            stop_duration += m.duration();
            clock += m.duration();
        }
    }
    let mut tracked = vec![false; n];
    for st in stretches {
        tracked[st.stretch.first - 1..st.stretch.last].fill(true);
    }
    let uncovered = runs_of(&tracked.iter().map(|t| !t).collect::<Vec<_>>());
    let s = &first.trajectory.summary;
    let mut traj = Trajectory {
        robot: robot.clone(),
        poses: Arc::new(path.poses().to_vec()),
        segments,
        pieces,
        summary: Summary {
            duration: clock,
            speed: s.speed,
            limits: s.limits,
            verified: Default::default(),
            reconfigurations,
            rate: settings.rate,
            samples: 0,
            stop_duration,
            segments: tracks,
            transits,
            uncovered,
            ends: Vec::new(),
        },
    };
    traj.summary.duration = traj.duration();
    verify_all(&mut traj, limits, &rates, settings)?;
    Ok(traj)
}
