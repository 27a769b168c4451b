//! Motions off the path: from rest at one joint vector to rest at another (a reconfiguration, a
//! transit, the move from the start configuration and the move home), direct where that is clear
//! and a detour where it is not.
//!
//! - **Direct**: the rest-to-rest, time-optimal, jerk-limited joint motion ([`Motion`], Ruckig's
//!   phase-synchronised profile: a straight line in joint space). Without a checker every motion
//!   is direct.
//! - **Detour**: in a cell, when the checker cannot certify the straight motion clear
//!   ([`Checker::certify_straight`]), a clear joint-space polyline is searched
//!   ([`crate::detour::plan_detour_checked`]: RRT-Connect with shortcutting, every edge certified)
//!   and each of its edges is timed rest to rest like a direct motion (a *leg*), so the robot
//!   stops at every waypoint and the motion follows the certified edges. The detour's duration is
//!   the sum of its legs'.
//! - **No detour found** within the budget ([`DetourSettings`]): the direct motion is kept, and
//!   its [`DetourSummary`] says why no detour was found; the trajectory's collision check then
//!   fails on it (exit 3 on the command line): the report names the motion, never hides it.

use serde::{Deserialize, Serialize};

use super::reconfigure::Motion;
use crate::collision::Checker;
use crate::detour::{plan_detour_checked, DetourProblem, DetourSettings};
use crate::error::Result;
use crate::motion_time::RateLimits;
use crate::robot::{JointLimit, Joints};

/// What the detour search of a motion found (the JSON summary's `detour` of a reconfiguration,
/// transit or free-space motion whose direct motion is not clear). Deterministic for a seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DetourSummary {
    /// Whether a clear detour was found (and is the motion executed).
    pub found: bool,
    /// The detour's waypoints, start and goal included, radians (empty when none was found).
    pub waypoints: Vec<Joints>,
    /// Why none was found (`None` when one was).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Tree-growing iterations of the search.
    pub iterations: usize,
    /// Motion checks of the search (tree edges, connections, shortcuts, certificates).
    pub motion_checks: usize,
    /// The seed of the search.
    pub seed: u64,
    /// Wall time of the search, seconds (the one field that is not deterministic).
    #[serde(default)]
    pub planning_seconds: f64,
}

/// A motion from rest to rest: its legs (one for a direct motion) and what the detour search
/// found where one was needed.
#[derive(Debug, Clone)]
pub(crate) struct FreeMotion {
    /// The legs in time order, each from rest to rest.
    pub(crate) legs: Vec<Motion>,
    /// The direct motion's duration, seconds (the one leg's for a direct motion).
    pub(crate) direct_duration: f64,
    /// `Some` where the direct motion is not clear: the search's result.
    pub(crate) detour: Option<DetourSummary>,
}

impl FreeMotion {
    /// The total duration, seconds.
    pub(crate) fn duration(&self) -> f64 {
        self.legs.iter().map(Motion::duration).sum()
    }

    /// Whether the motion is a found detour.
    pub(crate) fn is_detour(&self) -> bool {
        self.detour.as_ref().is_some_and(|d| d.found)
    }

    /// The motion's method name in the summary: `direct` or `detour`.
    pub(crate) fn method_name(&self) -> &'static str {
        if self.is_detour() {
            "detour"
        } else {
            "direct"
        }
    }

    /// The one leg of a direct motion.
    pub(crate) fn direct(&self) -> Option<&Motion> {
        match self.legs.as_slice() {
            [m] if !self.is_detour() => Some(m),
            _ => None,
        }
    }
}

/// Where detours are planned: the checker, the joint limits the detour must stay inside, and the
/// search's settings.
#[derive(Debug, Clone, Copy)]
pub(crate) struct DetourContext<'a> {
    pub(crate) checker: &'a Checker,
    pub(crate) limits: [JointLimit; 6],
    pub(crate) settings: &'a DetourSettings,
}

/// The motion from rest at `from` to rest at `to` (module docs): direct without a context or
/// where the checker certifies the straight motion clear, else a detour where one is found.
///
/// # Errors
/// As [`Motion::rest_to_rest`] and [`plan_detour_checked`] (bad settings, non-finite values).
pub(crate) fn free_motion(
    rates: &RateLimits,
    from: &Joints,
    to: &Joints,
    context: Option<&DetourContext<'_>>,
) -> Result<FreeMotion> {
    let direct = Motion::rest_to_rest(rates, from, to)?;
    let direct_duration = direct.duration();
    let plain = |direct: Motion| FreeMotion {
        legs: vec![direct],
        direct_duration,
        detour: None,
    };
    let Some(cx) = context else {
        return Ok(plain(direct));
    };
    if from == to || cx.checker.certify_straight(from, to).is_clear() {
        return Ok(plain(direct));
    }
    let problem = DetourProblem::new(*from, *to, cx.limits);
    let d = plan_detour_checked(&problem, cx.settings, cx.checker)?;
    let (legs, summary) = match &d.path {
        Ok(w) => {
            let legs = w
                .windows(2)
                .map(|e| Motion::rest_to_rest(rates, &e[0], &e[1]))
                .collect::<Result<Vec<_>>>()?;
            let s = DetourSummary {
                found: true,
                waypoints: w.clone(),
                reason: None,
                iterations: d.iterations,
                motion_checks: d.motion_checks,
                seed: cx.settings.seed,
                planning_seconds: d.planning_seconds,
            };
            (legs, s)
        }
        Err(why) => {
            let s = DetourSummary {
                found: false,
                waypoints: Vec::new(),
                reason: Some(why.text().to_string()),
                iterations: d.iterations,
                motion_checks: d.motion_checks,
                seed: cx.settings.seed,
                planning_seconds: d.planning_seconds,
            };
            (vec![direct], s)
        }
    };
    Ok(FreeMotion {
        legs,
        direct_duration,
        detour: Some(summary),
    })
}
