//! The metrics every strategy is judged by, computed by one function ([`evaluate`]) for all of them.
//!
//! Pairs of consecutive points that touch an uncovered point are neither switches nor jumps: the path
//! is broken there and the plan is infeasible. Blocks are maximal runs of covered points with one
//! label; an uncovered point ends a block.

use serde::{Deserialize, Serialize};

use super::settings::PlanSettings;
use super::time::StopCharges;
use crate::candidates::{Availability, Candidate, Run};
use crate::error::{Error, Result};
use crate::kinematics::Branch;

/// One block of a plan: a maximal run of covered points with one label.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Block {
    /// The label.
    pub label: Branch,
    /// First point, 1-based.
    pub first: usize,
    /// Last point, 1-based.
    pub last: usize,
}

/// One label switch: at 1-based point `at` (the first point of the new block) the label changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Switch {
    /// First point of the new block, 1-based.
    pub at: usize,
    /// Label before.
    pub from: Branch,
    /// Label from `at` on.
    pub to: Branch,
}

/// What a plan achieves; the same evaluation for every strategy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Every point covered.
    pub feasible: bool,
    /// Runs of points left uncovered.
    pub uncovered: Vec<Run>,
    /// Number of label switches.
    pub label_switches: usize,
    /// Number of same-label or cross-label jumps beyond the continuity bound; `None` without joint
    /// values or without a continuity bound.
    pub jumps: Option<usize>,
    /// Number of reconfigurations (label switch or jump); `None` where no joint values are known.
    pub reconfigurations: Option<usize>,
    /// Weighted joint travel over covered consecutive pairs, radians; `None` without joint values.
    pub joint_travel: Option<f64>,
    /// The blocks, in order.
    pub blocks: Vec<Block>,
    /// The label switches, in order.
    pub switches: Vec<Switch>,
    /// The plan's duration under the timing model of [`crate::plan::time`], seconds: per covered
    /// stretch, in path order, the resume charge of its first point, its steps' durations
    /// ([`crate::plan::TimeModel::charged_step`]) and the stop charge of its last point
    /// ([`crate::plan::StopCharges`]). `None` without a time model or without joint values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model_duration: Option<f64>,
    /// The duration of the plan's executed trajectory (time-parameterised, verified), seconds, once
    /// one has been computed from it ([`Metrics::with_executed_duration`]); `None` until then.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub executed_duration: Option<f64>,
}

impl Metrics {
    /// Number of uncovered points (the sum of the lengths of [`Metrics::uncovered`]).
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, Candidate, CandidateSet};
    /// use ikpath::plan::{evaluate, PlanSettings};
    /// let c = Candidate::labelled(ikpath::kinematics::Branch::PAPER[0]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![], vec![]]).unwrap();
    /// assert_eq!(evaluate(&a, &PlanSettings::default(), &[Some(0), None, None]).unwrap().uncovered_points(), 2);
    /// ```
    pub fn uncovered_points(&self) -> usize {
        self.uncovered.iter().map(Run::len).sum()
    }

    /// The metrics with the executed duration of the plan's trajectory (seconds) recorded.
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, Candidate, CandidateSet};
    /// use ikpath::plan::{evaluate, PlanSettings};
    /// let c = Candidate::labelled(ikpath::kinematics::Branch::PAPER[0]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
    /// let m = evaluate(&a, &PlanSettings::default(), &[Some(0), Some(0)]).unwrap().with_executed_duration(2.5);
    /// assert_eq!(m.executed_duration, Some(2.5));
    /// ```
    pub fn with_executed_duration(mut self, seconds: f64) -> Metrics {
        self.executed_duration = Some(seconds);
        self
    }

    /// The primary count under a criterion: label switches, or reconfigurations (label switches
    /// where no joint values are known). Under [`Criterion::Time`](super::settings::Criterion::Time),
    /// whose primary is a duration ([`Metrics::model_duration`]), the count of reconfigurations.
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, Candidate, CandidateSet};
    /// use ikpath::plan::{evaluate, Criterion, PlanSettings};
    /// let c = |k| Candidate::labelled(ikpath::kinematics::Branch::PAPER[k]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0)], vec![c(1)]]).unwrap();
    /// let m = evaluate(&a, &PlanSettings::default(), &[Some(0), Some(0)]).unwrap();
    /// assert_eq!(m.primary_count(Criterion::Reconfiguration), 1);
    /// ```
    pub fn primary_count(&self, criterion: super::settings::Criterion) -> usize {
        match criterion {
            super::settings::Criterion::Label => self.label_switches,
            super::settings::Criterion::Reconfiguration | super::settings::Criterion::Time => {
                self.reconfigurations.unwrap_or(self.label_switches)
            }
        }
    }
}

/// Evaluates a choice (see the module docs for the definitions).
///
/// # Errors
/// [`Error::InvalidSetting`] if the choice has the wrong length or names a candidate that does not
/// exist at its point, or if the settings' time model does not fit the availability
/// ([`crate::plan::TimeModel::validate_for`]).
///
/// # Complexity
/// `O(n)`.
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::{evaluate, PlanSettings};
/// let (c1, c2) = (Candidate::labelled(Branch::PAPER[0]), Candidate::labelled(Branch::PAPER[1]));
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c1], vec![c1, c2], vec![c2]]).unwrap();
/// let m = evaluate(&a, &PlanSettings::default(), &[Some(0), Some(1), Some(0)]).unwrap();
/// assert_eq!(m.label_switches, 1);
/// assert_eq!(m.switches[0].at, 2);
/// ```
pub fn evaluate(availability: &Availability, settings: &PlanSettings, choice: &[Option<usize>]) -> Result<Metrics> {
    let chosen = chosen_candidates(availability, choice)?;
    if let Some(t) = &settings.time {
        t.validate_for(availability.len())?;
    }
    Ok(evaluate_chosen(availability, settings, choice, &chosen))
}

/// [`evaluate`] of checked chosen candidates (`chosen[i]` is the candidate `choice[i]` names; a
/// time model of the settings fits the availability).
pub(crate) fn evaluate_chosen(
    availability: &Availability,
    settings: &PlanSettings,
    choice: &[Option<usize>],
    chosen: &[Option<&Candidate>],
) -> Metrics {
    let has_joints = availability.has_joints();
    let joints = settings.joint_step();
    // The time model's stop charges of the chosen candidates (StopCharges::of, point by point).
    let stop = |i: usize| match (&settings.time, choice[i]) {
        (Some(m), Some(k)) => StopCharges::stop_of(&joints, m, availability, i, k),
        _ => 0.0,
    };
    let resume = |i: usize| match (&settings.time, choice[i]) {
        (Some(m), Some(k)) => StopCharges::resume_of(&joints, m, availability, i, k),
        _ => 0.0,
    };
    let mut label_switches = 0;
    let mut jumps = 0;
    let mut reconfigurations = 0;
    let mut travel = 0.0;
    let mut duration = 0.0;
    let mut blocks: Vec<Block> = Vec::new();
    let mut switches = Vec::new();
    for i in 0..chosen.len() {
        let Some(c) = chosen[i] else { continue };
        let prev = if i > 0 { chosen[i - 1] } else { None };
        match prev {
            Some(p) => {
                let switch = p.branch != c.branch;
                let jump = match (p.q, c.q) {
                    (Some(a), Some(b)) => {
                        let dq = joints.step(&a, &b);
                        travel += joints.travel_of(&dq);
                        joints.exceeds(&dq)
                    }
                    _ => false,
                };
                let charged = switch || jump;
                let (s_p, r_c) = if charged { (stop(i - 1), resume(i)) } else { (0.0, 0.0) };
                if let Some(t) = settings
                    .time
                    .as_ref()
                    .and_then(|m| m.charged_step(&joints, i - 1, p, c, s_p, r_c))
                {
                    duration += t;
                }
                label_switches += usize::from(switch);
                jumps += usize::from(jump);
                reconfigurations += usize::from(switch || jump);
                if switch {
                    switches.push(Switch {
                        at: i + 1,
                        from: p.branch,
                        to: c.branch,
                    });
                    blocks.push(Block {
                        label: c.branch,
                        first: i + 1,
                        last: i + 1,
                    });
                } else if let Some(b) = blocks.last_mut() {
                    b.last = i + 1;
                }
            }
            None => {
                // A covered stretch starts: the tracking segment starts from rest.
                duration += resume(i);
                blocks.push(Block {
                    label: c.branch,
                    first: i + 1,
                    last: i + 1,
                })
            }
        }
        if chosen.get(i + 1).copied().flatten().is_none() {
            // ... and ends at rest.
            duration += stop(i);
        }
    }
    // The moves from the start and to home, where the settings have them (as the time criterion's
    // start and end charges: the first and last covered points).
    if let Some(m) = &settings.time {
        let q_of = |c: Option<&Option<&Candidate>>| c.and_then(|c| c.and_then(|c| c.q));
        let covered = |i: &usize| !availability.points()[*i].is_empty();
        let first = (0..chosen.len()).find(covered);
        let last = (0..chosen.len()).rev().find(covered);
        let timer = crate::motion_time::RestToRest::new(&m.rates);
        if let (Some(s), Some(q)) = (&settings.start, q_of(first.and_then(|i| chosen.get(i)))) {
            duration += timer.duration(s, &q);
        }
        if let (Some(h), Some(q)) = (&settings.home, q_of(last.and_then(|i| chosen.get(i)))) {
            duration += timer.duration(&q, h);
        }
    }
    let mask: Vec<bool> = chosen.iter().map(|c| c.is_none()).collect();
    let uncovered = crate::candidates::runs_of(&mask);
    Metrics {
        feasible: uncovered.is_empty(),
        uncovered,
        label_switches,
        jumps: (has_joints && settings.continuity.is_some()).then_some(jumps),
        reconfigurations: has_joints.then_some(reconfigurations),
        joint_travel: has_joints.then_some(travel),
        blocks,
        switches,
        model_duration: (has_joints && settings.time.is_some()).then_some(duration),
        executed_duration: None,
    }
}

/// The candidate each entry of `choice` names, checked: one entry per point, each index inside its
/// point's candidate list.
pub(crate) fn chosen_candidates<'a>(
    availability: &'a Availability,
    choice: &[Option<usize>],
) -> Result<Vec<Option<&'a Candidate>>> {
    let pts = availability.points();
    if choice.len() != pts.len() {
        return Err(Error::invalid_setting(
            "choice",
            choice.len(),
            format!("expected one entry per point ({})", pts.len()),
        ));
    }
    choice
        .iter()
        .enumerate()
        .map(|(i, c)| match c {
            None => Ok(None),
            Some(k) => pts[i].get(*k).map(Some).ok_or_else(|| {
                Error::invalid_setting(
                    format!("choice[point {}]", i + 1),
                    k,
                    format!("only {} candidate(s) available there", pts[i].len()),
                )
            }),
        })
        .collect()
}
