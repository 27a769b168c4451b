//! Executing a plan stretch by stretch: a plan with uncovered points cannot be followed across
//! them, so each maximal run of covered points (a *stretch*, at least 2 points) becomes a
//! trajectory of its own, from rest to rest, timed and verified on its own.
//!
//! A stretch's trajectory is [`from_plan`] of the plan restricted to the stretch: the same
//! candidates on the same availability, the plan settings restricted to the stretch
//! ([`PlanSettings::restricted`]), the stretch's poses. A feasible plan has one stretch, the whole
//! path, whose trajectory is exactly [`from_plan`] of the plan.

use super::joint_trajectory::Trajectory;
use super::settings::Settings;
use super::stages::from_plan;
use crate::candidates::{runs_of, Availability, Run};
use crate::error::{Error, Result};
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
/// use ikpath::{plan_path, LimitSet, PlanOptions, Robot, path::experiments::experiment};
/// let path = experiment(1, 20).unwrap();
/// let plan = plan_path(&Robot::akb_irv1(), &path, &PlanOptions { limits: LimitSet::Survey, ..Default::default() }).unwrap();
/// let s = ikpath::trajectory::stretches::covered_stretches(&plan);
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
/// use ikpath::{candidates::Run, plan_path, trajectory, LimitSet, PlanOptions, Robot, path::experiments::experiment};
/// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
/// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
/// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
/// let plan = plan_path(&robot, &path, &o).unwrap();
/// let ts = trajectory::Settings::default();
/// let part = trajectory::stretches::stretch(&robot, LimitSet::Survey, &path, &plan, &av, &s, &ts, Run { first: 5, last: 12 }).unwrap();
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
/// use ikpath::{plan_path, trajectory, LimitSet, PlanOptions, Robot, path::experiments::experiment};
/// let (robot, path) = (Robot::akb_irv1(), experiment(3, 100).unwrap());
/// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
/// let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
/// let plan = plan_path(&robot, &path, &o).unwrap();
/// let ts = trajectory::Settings::default();
/// let parts = trajectory::stretches::from_plan_stretches(&robot, LimitSet::Survey, &path, &plan, &av, &s, &ts).unwrap();
/// assert_eq!(parts.len(), trajectory::stretches::covered_stretches(&plan).len());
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
