//! The timing model of [`Criterion::Time`](crate::plan::Criterion::Time): the duration, in seconds,
//! of every step of a plan, separable (one step depends on its two candidates only, plus per-candidate
//! charges computed once from the availability), so that the exact planner minimises the plan's
//! model duration exactly.
//!
//! # The model (docs/conventions.md, section "Plans in seconds")
//! A path of points `1..n` has steps `i -> i + 1`. For the step from candidate `a` at point `i` to
//! candidate `b` at point `i + 1`, with joint step `dq = |q_b - q_a|` per joint (the short way round
//! on wrap-aware joints, as [`JointStep::step`]):
//!
//! - **continuous step** (same label, no jump beyond the continuity bound): the shortest time the
//!   step can take under the tool-speed cap and the joint velocity limits,
//!   `t_c = max(ds_i / v_tool, max_j dq_j / v_j)`, where `ds_i` is the tool point's distance between
//!   the two points (metres; [`TimeModel::step_time`] holds `ds_i / v_tool`) and `v_j` the velocity
//!   limit of joint `j` (rad/s; `dq_j / v_j` is computed as `dq_j * (1 / v_j)`);
//! - **reconfiguration** (label switch or jump, [`JointStep::is_jump`]): stop on the path at `a`,
//!   the rest-to-rest, time-optimal, jerk-limited joint motion from `a` to `b`, resume at `b`:
//!   `t_stop(a) + T(dq) + t_resume(b)`. `T(dq)` is the exact duration of that motion: per joint the
//!   closed form of the velocity-, acceleration- and (where the robot has them) jerk-limited
//!   motion from rest to rest, the slowest joint's time (equal to Ruckig's, see
//!   [`crate::motion_time`]).
//! - **stops on the path** ([`StopCharges`]): `t_stop(a)` is the time braking to rest at `a` adds
//!   over crossing at speed, `stop_resume_time(qd) / 2`
//!   ([`crate::motion_time::stop_resume_time`]) for the joint velocity
//!   `qd = dq / t_c` of the continuous step into `a`; `t_resume(b)` the same for the continuous step
//!   out of `b`. A candidate has several possible neighbours, so each charge is the least over the
//!   continuous steps into (out of) it: a lower bound on the charge of the step a plan takes, and
//!   separable. Every tracking segment runs from rest to rest, so each covered stretch also pays
//!   `t_resume` at its first point and `t_stop` at its last. A candidate without a continuous
//!   neighbour on that side (it cannot be tracked through) is charged 0 there.
//!
//! The model duration of a plan is the sum of its stretches: per covered stretch `t_resume(first)`,
//! then its steps' durations in path order, then `t_stop(last)`. It is a model: the executed
//! duration of a trajectory (`crate::trajectory`) also follows the path's curvature and the jerk
//! of the tracking motion, which no separable cost can hold; the charges are exact for a straight
//! joint path at constant speed.

use serde::{Deserialize, Serialize};

use super::joint_step::JointStep;
use crate::candidates::{Availability, Candidate};
use crate::error::{Error, Result};
use crate::motion_time::{stop_resume_time, RateLimits, RestToRest};
use crate::path::ToolPath;
use crate::robot::{Joints, Robot};
use crate::timing::Timing;

/// The data of the timing model. Plain data with [`TimeModel::validate`].
///
/// # Example
/// ```
/// use ikpath::plan::TimeModel;
/// let path = ikpath::path::experiments::experiment(1, 20).unwrap();
/// let m = TimeModel::for_path(&ikpath::robot::Robot::akb_irv1(), &path, &ikpath::plan::Timing::default()).unwrap();
/// assert_eq!(m.step_time.len(), 19);
/// // a small joint step takes the path's time; a large one the joint's
/// assert_eq!(m.continuous(0, &[0.0; 6]), m.step_time[0]);
/// assert!(m.continuous(0, &[3.0, 0.0, 0.0, 0.0, 0.0, 0.0]) > 1.0);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeModel {
    /// The joint rate limits (velocity rad/s, acceleration rad/s^2, optional jerk rad/s^3).
    pub rates: RateLimits,
    /// Per path step `i -> i + 1` (0-based `i`, one entry fewer than points): the time the tool
    /// point needs at the tool-speed cap, seconds (`ds_i / v_tool`, `>= 0`).
    pub step_time: Vec<f64>,
}

impl TimeModel {
    /// The model of `path` for `robot`: its rate limits, and the step times at the timing's tool
    /// speed (`timing.tool_speed`).
    ///
    /// # Errors
    /// [`Error::MissingRates`] naming `max_velocity` or `max_acceleration` when the robot file has
    /// no such limits; as [`Timing::validate`].
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::{TimeModel, Timing}, robot::Robot};
    /// let akb = Robot::akb_irv1();
    /// let bare = Robot::new("bare", "test", *akb.dh().unwrap(), *akb.limits(), Default::default()).unwrap();
    /// let path = ikpath::path::experiments::experiment(1, 20).unwrap();
    /// let e = TimeModel::for_path(&bare, &path, &Timing::default()).unwrap_err().to_string();
    /// assert!(e.contains("max_velocity"), "{e}");
    /// ```
    pub fn for_path(robot: &Robot, path: &ToolPath, timing: &Timing) -> Result<TimeModel> {
        timing.validate()?;
        let rates = RateLimits::of_robot(robot)?;
        let speed = timing.tool_speed;
        let step_time = path
            .poses()
            .windows(2)
            .map(|w| {
                let ds = (w[1].position - w[0].position).norm();
                if ds == 0.0 {
                    0.0
                } else {
                    ds / speed
                }
            })
            .collect();
        let m = TimeModel { rates, step_time };
        m.validate()?;
        Ok(m)
    }

    /// Checks every field.
    ///
    /// # Errors
    /// As [`RateLimits::validate`]; [`Error::InvalidSetting`] naming `time.step_time[i]` for a
    /// negative or non-finite step time.
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::TimeModel, trajectory::RateLimits};
    /// let rates = RateLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None };
    /// let m = TimeModel { rates, step_time: vec![0.1, f64::NAN] };
    /// assert!(m.validate().unwrap_err().to_string().contains("time.step_time[1]"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.rates.validate()?;
        if let Some(i) = self.step_time.iter().position(|t| !(t.is_finite() && *t >= 0.0)) {
            return Err(Error::invalid_setting(
                format!("time.step_time[{i}]"),
                self.step_time[i],
                "a step time must be finite and >= 0 seconds",
            ));
        }
        Ok(())
    }

    /// Checks that the model fits a path of `points` points (one step time per step).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `time.step_time` when the lengths differ.
    pub fn validate_for(&self, points: usize) -> Result<()> {
        if self.step_time.len() + 1 != points.max(1) {
            return Err(Error::invalid_setting(
                "time.step_time",
                format!("{} steps", self.step_time.len()),
                format!("the availability has {points} points: one step time per step expected"),
            ));
        }
        Ok(())
    }

    /// `1 / v_j` per joint, as the continuous step uses it.
    pub(crate) fn inverse_velocity(&self) -> Joints {
        self.rates.velocity.map(|v| 1.0 / v)
    }

    /// Duration of continuous step `step` (0-based) with joint step `dq` (magnitudes, radians):
    /// `max(step_time[step], max_j dq_j * (1 / v_j))`, seconds. `step` must be below the number of
    /// step times.
    ///
    /// # Complexity
    /// Constant.
    pub fn continuous(&self, step: usize, dq: &Joints) -> f64 {
        let inv = self.inverse_velocity();
        (0..6).fold(self.step_time[step], |t, j| t.max(dq[j] * inv[j]))
    }

    /// Duration of the rest-to-rest motion of a reconfiguration with joint step `dq` (radians),
    /// seconds ([`ReconfigurationTimer::time`]); the stop before it and the resume after it are the
    /// candidates' [`StopCharges`].
    ///
    /// # Complexity
    /// Constant (builds a [`ReconfigurationTimer`]; keep one for repeated calls).
    pub fn reconfiguration(&self, dq: &Joints) -> f64 {
        ReconfigurationTimer::new(&self.rates).time(dq)
    }

    /// The duration of the step from `a` (point `step + 1`, 1-based) to `b` (the next point), seconds,
    /// without stop charges: a reconfiguration's rest-to-rest motion when their labels differ or the
    /// step is a jump under `joints` (the plan settings' [`JointStep`]), a continuous step otherwise.
    /// `None` when a candidate has no joint values. [`TimeModel::charged_step`] adds the charges.
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::Candidate, kinematics::Branch, plan::{PlanSettings, TimeModel}, trajectory::RateLimits};
    /// let rates = RateLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None };
    /// let m = TimeModel { rates, step_time: vec![0.1] };
    /// let s = PlanSettings::default().joint_step();
    /// let (a, b) = (Candidate::new(Branch::ALL[0], [0.0; 6]), Candidate::new(Branch::ALL[0], [0.05; 6]));
    /// assert_eq!(m.step(&s, 0, &a, &b), Some(0.1)); // the path's time
    /// let c = Candidate::new(Branch::ALL[1], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// assert!((m.step(&s, 0, &a, &c).unwrap() - 2.0).abs() < 1e-12); // 1 rad from rest to rest at 1 rad/s^2
    /// ```
    pub fn step(&self, joints: &JointStep, step: usize, a: &Candidate, b: &Candidate) -> Option<f64> {
        self.charged_step(joints, step, a, b, 0.0, 0.0)
    }

    /// [`TimeModel::step`] with the stop charges: a reconfiguration costs
    /// `(stop + T(dq)) + resume` (summed in that order), with `stop` the charge of braking at `a`
    /// ([`StopCharges::stop`]) and `resume` that of starting at `b` ([`StopCharges::resume`]); a
    /// continuous step is unchanged.
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::Candidate, kinematics::Branch, plan::{PlanSettings, TimeModel}, trajectory::RateLimits};
    /// let rates = RateLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None };
    /// let m = TimeModel { rates, step_time: vec![0.1] };
    /// let (a, b) = (Candidate::new(Branch::ALL[0], [0.0; 6]), Candidate::new(Branch::ALL[1], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    /// let s = PlanSettings::default().joint_step();
    /// assert_eq!(m.charged_step(&s, 0, &a, &b, 0.25, 0.5), Some(0.25 + 2.0 + 0.5));
    /// ```
    pub fn charged_step(
        &self,
        joints: &JointStep,
        step: usize,
        a: &Candidate,
        b: &Candidate,
        stop: f64,
        resume: f64,
    ) -> Option<f64> {
        let (qa, qb) = (a.q.as_ref()?, b.q.as_ref()?);
        let dq = joints.step(qa, qb);
        Some(if a.branch != b.branch || joints.exceeds(&dq) {
            stop + self.reconfiguration(&dq) + resume
        } else {
            self.continuous(step, &dq)
        })
    }

    /// The charge of stopping at one end of continuous step `step` with joint step `dq`: half of
    /// [`stop_resume_time`] at the step's joint
    /// velocity `dq / t_c` (`t_c` = [`TimeModel::continuous`]), seconds; 0 for a step of zero
    /// duration.
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::TimeModel, trajectory::RateLimits};
    /// let rates = RateLimits { velocity: [1.0; 6], acceleration: [2.0; 6], jerk: None };
    /// let m = TimeModel { rates, step_time: vec![0.2] };
    /// // 0.1 rad in 0.2 s: 0.5 rad/s, braking at 2 rad/s^2 takes 0.25 s and adds half of it
    /// assert!((m.end_charge(0, &[0.1, 0.0, 0.0, 0.0, 0.0, 0.0]) - 0.125).abs() < 1e-12);
    /// ```
    pub fn end_charge(&self, step: usize, dq: &Joints) -> f64 {
        let t = self.continuous(step, dq);
        if t <= 0.0 {
            return 0.0;
        }
        stop_resume_time(&self.rates, &dq.map(|d| d / t)) / 2.0
    }
}

/// The rest-to-rest part of a reconfiguration's duration, with the per-joint constants of the rate
/// limits computed once: the edge cost the planner evaluates per candidate pair.
#[derive(Debug, Clone, Copy)]
pub struct ReconfigurationTimer {
    rest_to_rest: RestToRest,
}

impl ReconfigurationTimer {
    /// The timer of `rates` (not validated here: see [`RateLimits::validate`]).
    pub fn new(rates: &RateLimits) -> ReconfigurationTimer {
        ReconfigurationTimer {
            rest_to_rest: RestToRest::new(rates),
        }
    }

    /// Duration, seconds, of the reconfiguration with joint step `dq` (radians, signs ignored):
    /// `0 + T(dq) + 0`, with `T` the rest-to-rest time of
    /// [`rest_to_rest_duration`](crate::motion_time::rest_to_rest_duration).
    ///
    /// # Complexity
    /// Constant: six closed forms.
    #[inline]
    pub fn time(&self, dq: &Joints) -> f64 {
        self.rest_to_rest.duration(&[0.0; 6], dq)
    }
}

/// Per candidate of an availability, the seconds the timing model charges for stopping on the path
/// at it and for starting from rest at it (module docs): the least [`TimeModel::end_charge`] over
/// the continuous steps into it (`stop`) and out of it (`resume`), 0 where there is none.
///
/// # Example
/// ```
/// use ikpath::{candidates::{Availability, Candidate, CandidateSet}, kinematics::Branch};
/// use ikpath::{plan::{PlanSettings, StopCharges, TimeModel}, trajectory::RateLimits};
/// let rates = RateLimits { velocity: [1.0; 6], acceleration: [2.0; 6], jerk: None };
/// let m = TimeModel { rates, step_time: vec![0.2] };
/// let c = |q1: f64| Candidate::new(Branch::ALL[0], [q1, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// let a = Availability::new(CandidateSet::All8, vec![vec![c(0.0)], vec![c(0.1)]]).unwrap();
/// let ch = StopCharges::of(&PlanSettings::default().joint_step(), &m, &a);
/// assert!((ch.resume(0, 0) - 0.125).abs() < 1e-12); // the step out of point 1
/// assert!((ch.stop(1, 0) - 0.125).abs() < 1e-12); // the step into point 2
/// assert_eq!((ch.stop(0, 0), ch.resume(1, 0)), (0.0, 0.0)); // no step before / after
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StopCharges {
    /// Per point, the index of its first candidate in `stop` and `resume` (one more entry at the
    /// end: the total).
    offsets: Vec<usize>,
    stop: Vec<f64>,
    resume: Vec<f64>,
}

impl StopCharges {
    /// The charges of every candidate of `availability` (with joint values; a candidate without
    /// has none) under `joints` (continuity bound, wrap) and `model` (which must fit the
    /// availability: [`TimeModel::validate_for`]).
    ///
    /// # Complexity
    /// `O(sum_i |C_i| |C_{i+1}|)` label comparisons, a joint step and a charge per same-label pair;
    /// memory two numbers per candidate.
    pub fn of(joints: &JointStep, model: &TimeModel, availability: &Availability) -> StopCharges {
        let pts = availability.points();
        let mut offsets = Vec::with_capacity(pts.len() + 1);
        let mut total = 0;
        for p in pts {
            offsets.push(total);
            total += p.len();
        }
        offsets.push(total);
        let mut stop = vec![f64::INFINITY; total];
        let mut resume = vec![f64::INFINITY; total];
        for i in 1..pts.len() {
            let (o_a, o_b) = (offsets[i - 1], offsets[i]);
            for (j, a) in pts[i - 1].iter().enumerate() {
                let Some(qa) = &a.q else { continue };
                for (k, b) in pts[i].iter().enumerate() {
                    let Some(qb) = &b.q else { continue };
                    if a.branch != b.branch {
                        continue;
                    }
                    let dq = joints.step(qa, qb);
                    if joints.exceeds(&dq) {
                        continue;
                    }
                    let e = model.end_charge(i - 1, &dq);
                    resume[o_a + j] = resume[o_a + j].min(e);
                    stop[o_b + k] = stop[o_b + k].min(e);
                }
            }
        }
        for x in stop.iter_mut().chain(resume.iter_mut()) {
            if x.is_infinite() {
                *x = 0.0;
            }
        }
        StopCharges { offsets, stop, resume }
    }

    /// The slot of candidate `k` at `point`, if the table has one.
    #[inline]
    fn slot(&self, point: usize, k: usize) -> Option<usize> {
        let (first, end) = (*self.offsets.get(point)?, *self.offsets.get(point + 1)?);
        // `k` may be a padding lane's index of the kernel (`usize::MAX`): no slot.
        let slot = first.checked_add(k)?;
        (slot < end).then_some(slot)
    }

    /// The stop charge of candidate `k` at 0-based point `point` alone, as [`StopCharges::of`] gives
    /// it (the same value), without the whole table: `O(|C_{point-1}|)`.
    pub(crate) fn stop_of(
        joints: &JointStep,
        model: &TimeModel,
        availability: &Availability,
        point: usize,
        k: usize,
    ) -> f64 {
        let pts = availability.points();
        match (point.checked_sub(1), pts.get(point).and_then(|p| p.get(k))) {
            (Some(i), Some(b)) => least_charge(joints, model, i, pts[i].iter().map(|a| (a, b))),
            _ => 0.0,
        }
    }

    /// The resume charge of candidate `k` at 0-based point `point` alone, as [`StopCharges::of`]
    /// gives it (the same value): `O(|C_{point+1}|)`.
    pub(crate) fn resume_of(
        joints: &JointStep,
        model: &TimeModel,
        availability: &Availability,
        point: usize,
        k: usize,
    ) -> f64 {
        let pts = availability.points();
        match (pts.get(point).and_then(|p| p.get(k)), pts.get(point + 1)) {
            (Some(a), Some(next)) => least_charge(joints, model, point, next.iter().map(|b| (a, b))),
            _ => 0.0,
        }
    }

    /// The charge of braking to rest at candidate `k` of 0-based point `point`, seconds (0 for a
    /// point or candidate the availability does not have).
    #[inline]
    pub fn stop(&self, point: usize, k: usize) -> f64 {
        self.slot(point, k).map_or(0.0, |i| self.stop[i])
    }

    /// The charge of starting from rest at candidate `k` of 0-based point `point`, seconds (0 for a
    /// point or candidate the availability does not have).
    #[inline]
    pub fn resume(&self, point: usize, k: usize) -> f64 {
        self.slot(point, k).map_or(0.0, |i| self.resume[i])
    }
}

/// The least [`TimeModel::end_charge`] over the continuous steps `a -> b` (same label, no jump,
/// both with joint values) among `pairs` at path step `step`; 0 when there is none.
fn least_charge<'a>(
    joints: &JointStep,
    model: &TimeModel,
    step: usize,
    pairs: impl Iterator<Item = (&'a Candidate, &'a Candidate)>,
) -> f64 {
    let least = pairs
        .filter_map(|(a, b)| match (&a.q, &b.q) {
            (Some(qa), Some(qb)) if a.branch == b.branch => {
                let dq = joints.step(qa, qb);
                (!joints.exceeds(&dq)).then(|| model.end_charge(step, &dq))
            }
            _ => None,
        })
        .fold(f64::INFINITY, f64::min);
    if least.is_finite() {
        least
    } else {
        0.0
    }
}

/// Checks that the time criterion can plan `availability` with `time`: joint values everywhere and
/// one step time per step.
///
/// # Errors
/// [`Error::InvalidSetting`] naming `criterion` (no joint values) or `time.step_time`.
pub(crate) fn check_time(availability: &Availability, time: &TimeModel) -> Result<()> {
    if !availability.has_joints() {
        return Err(Error::invalid_setting(
            "criterion",
            "time",
            "the time criterion needs joint values, which this availability (labels only) does not have",
        ));
    }
    time.validate_for(availability.len())
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn time_271() {
        use crate::trajectory::RateLimits;
        let t = ReconfigurationTimer::new(&RateLimits {
            velocity: [1.0; 6],
            acceleration: [1.0; 6],
            jerk: None,
        });
        assert!((t.time(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]) - 2.0).abs() < 1e-12);
    }
}
