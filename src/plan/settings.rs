//! What every strategy is measured by: the criterion and the settings that define a transition's cost.
//!
//! Definitions (the conventions document, section "Plans and switches"): a **label switch** is a pair
//! of consecutive points with different branch labels; a **jump** is a pair of consecutive points whose
//! joint step exceeds the continuity bound in some joint; a **reconfiguration** is a pair that is a
//! label switch or a jump.

use serde::{Deserialize, Serialize};

use super::joint_step::JointStep;
use super::time::TimeModel;
use crate::candidates::Candidate;
use crate::error::{Error, Result};
use crate::path::ToolPath;
use crate::robot::{Joints, LimitSet, Robot};
use crate::timing::Timing;

/// What the first (primary) cost counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum Criterion {
    /// Label switches (the paper's "configuration transitions").
    Label,
    /// Reconfigurations: label switches or jumps beyond the continuity bound.
    Reconfiguration,
    /// Seconds: the plan's duration under the timing model of [`crate::plan::time`] (needs the
    /// robot's velocity and acceleration limits, the path and joint values).
    Time,
}

impl Criterion {
    /// The name used on the command line, in scenario files and in JSON (`label`,
    /// `reconfiguration`, `time`).
    ///
    /// # Example
    /// ```
    /// assert_eq!(ikpath::plan::Criterion::Time.name(), "time");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Criterion::Label => "label",
            Criterion::Reconfiguration => "reconfiguration",
            Criterion::Time => "time",
        }
    }
}

impl std::fmt::Display for Criterion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Settings shared by all strategies. Plain data with documented fields and [`PlanSettings::validate`].
///
/// # Example
/// ```
/// use ikpath::plan::{Criterion, PlanSettings};
/// let s = PlanSettings { criterion: Criterion::Reconfiguration, continuity: Some([0.1; 6]), ..PlanSettings::default() };
/// assert!(s.is_jump(&[0.0; 6], &[0.0, 0.0, 0.0, 0.0, 0.0, 0.2]));
/// assert!((s.travel(&[0.0; 6], &[0.1; 6]) - 0.6).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanSettings {
    /// The primary criterion.
    pub criterion: Criterion,
    /// Per-joint weights of joint travel (dimensionless, `>= 0`): travel is `sum_i w_i |dq_i|`.
    pub weights: [f64; 6],
    /// Per-joint continuity bound, radians per point step: a step larger than this in any joint is a
    /// jump. `None`: no jumps are counted (reconfigurations = label switches).
    pub continuity: Option<[f64; 6]>,
    /// Which joints are continuous, so that their travel is measured the short way round (wrap-aware).
    /// Set from the limit set with [`PlanSettings::wrap_for`]: only unbounded joints wrap.
    pub wrap: [bool; 6],
    /// The timing model of the path ([`crate::plan::time`]): the primary cost of
    /// [`Criterion::Time`], and every plan's model duration. `None`: no durations (required by
    /// [`Criterion::Time`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<TimeModel>,
    /// The configuration the robot stands in before the path, radians (`--start`): under
    /// [`Criterion::Time`] the first covered point's candidate is charged the rest-to-rest time
    /// of the move from it (the move is part of the plan's duration). `None`: no move.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Joints>,
    /// The configuration the robot goes to after the path (`--home`): under [`Criterion::Time`]
    /// the last covered point's candidate is charged the move to it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home: Option<Joints>,
}

impl Default for PlanSettings {
    fn default() -> Self {
        PlanSettings {
            criterion: Criterion::Label,
            weights: [1.0; 6],
            continuity: None,
            wrap: [false; 6],
            time: None,
            start: None,
            home: None,
        }
    }
}

impl PlanSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field (negative or non-finite weight,
    /// non-positive or non-finite continuity bound, a bad time model ([`TimeModel::validate`]),
    /// `criterion` time without a time model).
    ///
    /// # Example
    /// ```
    /// let mut s = ikpath::plan::PlanSettings::default();
    /// assert!(s.validate().is_ok());
    /// s.weights[2] = -1.0;
    /// assert!(s.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        for (i, w) in self.weights.iter().enumerate() {
            if !(w.is_finite() && *w >= 0.0) {
                return Err(Error::invalid_setting(
                    format!("weights[{i}]"),
                    w,
                    "a joint weight must be finite and >= 0",
                ));
            }
        }
        for (field, q) in [("start", &self.start), ("home", &self.home)] {
            if let Some(q) = q {
                crate::error::check_finite(field, q)?;
            }
        }
        if let Some(c) = &self.continuity {
            for (i, b) in c.iter().enumerate() {
                if !(b.is_finite() && *b > 0.0) {
                    return Err(Error::invalid_setting(
                        format!("continuity[{i}]"),
                        b,
                        "a continuity bound must be finite and > 0 (radians per step)",
                    ));
                }
            }
        }
        match &self.time {
            Some(t) => t.validate()?,
            None if self.criterion == Criterion::Time => {
                return Err(Error::invalid_setting("criterion", "time", "the time criterion needs a timing model: the robot's rates and the path's steps (PlanSettings::for_path)"))
            }
            None => {}
        }
        Ok(())
    }

    /// The settings a path run uses: `criterion`, unit weights, wrap-awareness from the limit set
    /// ([`PlanSettings::wrap_for`]) and, when the nominal time step `dt` (seconds) is known, the
    /// default continuity bound: what each joint's velocity limit allows in one step
    /// ([`crate::timing::continuity_bound`]).
    ///
    /// Without a path there is no timing model: [`Criterion::Time`] needs
    /// [`PlanSettings::for_path`].
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a non-positive or non-finite `dt`, or for [`Criterion::Time`]
    /// (no path to time).
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::{Criterion, PlanSettings}, robot::{Robot, LimitSet}};
    /// let s = PlanSettings::for_robot(&Robot::akb_irv1(), LimitSet::Survey, Criterion::Reconfiguration, Some(0.01)).unwrap();
    /// assert!(s.continuity.is_some() && s.wrap == [false; 6]);
    /// assert!(PlanSettings::for_robot(&Robot::akb_irv1(), LimitSet::Survey, Criterion::Time, None).is_err());
    /// ```
    pub fn for_robot(robot: &Robot, limits: LimitSet, criterion: Criterion, dt: Option<f64>) -> Result<PlanSettings> {
        if criterion == Criterion::Time {
            return Err(Error::invalid_setting(
                "criterion",
                "time",
                "the time criterion needs a path to time (plan a path, not an availability table)",
            ));
        }
        Ok(PlanSettings {
            criterion,
            weights: [1.0; 6],
            continuity: match dt {
                Some(dt) => crate::timing::continuity_bound(robot, dt)?,
                None => None,
            },
            wrap: PlanSettings::wrap_for(robot, limits),
            time: None,
            start: None,
            home: None,
        })
    }

    /// The settings a run of `path` uses: as [`PlanSettings::for_robot`] with the nominal time step
    /// of `timing` ([`Timing::time_step`]), and the path's timing model ([`TimeModel::for_path`])
    /// whenever the robot has velocity and acceleration limits, so that every plan carries its
    /// model duration.
    ///
    /// # Errors
    /// As [`Timing::time_step`]; for [`Criterion::Time`], [`Error::MissingRates`] naming the missing
    /// field of the robot file (`max_velocity`, `max_acceleration`).
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::{Criterion, PlanSettings, Timing}, robot::{LimitSet, Robot}};
    /// let path = ikpath::path::experiments::experiment(1, 20).unwrap();
    /// let s = PlanSettings::for_path(&Robot::akb_irv1(), LimitSet::Survey, Criterion::Time, &path, &Timing::default()).unwrap();
    /// assert_eq!(s.time.unwrap().step_time.len(), 19);
    /// ```
    pub fn for_path(
        robot: &Robot,
        limits: LimitSet,
        criterion: Criterion,
        path: &ToolPath,
        timing: &Timing,
    ) -> Result<PlanSettings> {
        let dt = timing.time_step(path)?;
        let base = if criterion == Criterion::Time {
            Criterion::Reconfiguration
        } else {
            criterion
        };
        let mut s = PlanSettings::for_robot(robot, limits, base, Some(dt))?;
        s.criterion = criterion;
        s.time = match TimeModel::for_path(robot, path, timing) {
            Ok(m) => Some(m),
            Err(e) if criterion == Criterion::Time => return Err(e),
            Err(Error::MissingRates { .. }) => None,
            Err(e) => return Err(e),
        };
        Ok(s)
    }

    /// The settings of a stretch of the path, points `points` (0-based, half-open): the same, with
    /// the time model's step times of that stretch only.
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::{Criterion, PlanSettings, Timing}, robot::{LimitSet, Robot}};
    /// let path = ikpath::path::experiments::experiment(1, 20).unwrap();
    /// let s = PlanSettings::for_path(&Robot::akb_irv1(), LimitSet::Survey, Criterion::Time, &path, &Timing::default()).unwrap();
    /// assert_eq!(s.restricted(5..10).time.unwrap().step_time.len(), 4);
    /// ```
    pub fn restricted(&self, points: std::ops::Range<usize>) -> PlanSettings {
        let mut s = self.clone();
        // the start move leads into the first point only, the home move out of the last
        if points.start > 0 {
            s.start = None;
        }
        if self.time.as_ref().is_some_and(|t| points.end <= t.step_time.len()) {
            s.home = None;
        }
        if let Some(t) = &mut s.time {
            let last = points.end.saturating_sub(1).min(t.step_time.len());
            t.step_time = t.step_time[points.start.min(last)..last].to_vec();
        }
        s
    }

    /// Wrap-awareness per joint for a limit set: a joint is continuous only when it is unbounded.
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::PlanSettings, robot::{Robot, LimitSet}};
    /// let r = Robot::akb_irv1();
    /// assert_eq!(PlanSettings::wrap_for(&r, LimitSet::None), [true; 6]);
    /// assert_eq!(PlanSettings::wrap_for(&r, LimitSet::Table1), [false; 6]);
    /// ```
    pub fn wrap_for(robot: &Robot, set: LimitSet) -> [bool; 6] {
        robot.limits_for(set).map(|l| l.is_unbounded())
    }

    /// The joint step these settings measure: their weights, wrap-awareness and continuity bound
    /// ([`JointStep`], the one definition of the weighted, wrap-aware step and of a jump).
    ///
    /// # Complexity
    /// Constant (a copy of 13 numbers).
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::PlanSettings { continuity: Some([0.1; 6]), ..Default::default() };
    /// assert_eq!(s.joint_step().continuity, Some([0.1; 6]));
    /// ```
    #[inline]
    pub fn joint_step(&self) -> JointStep {
        JointStep {
            weights: self.weights,
            wrap: self.wrap,
            continuity: self.continuity,
        }
    }

    /// Joint step `|q_b - q_a|` per joint (radians), the short way round on wrap-aware joints
    /// ([`JointStep::step`]).
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::PlanSettings { wrap: [true; 6], ..Default::default() };
    /// let d = s.step(&[3.0; 6], &[-3.0; 6]);
    /// assert!((d[0] - (2.0 * std::f64::consts::PI - 6.0)).abs() < 1e-12);
    /// ```
    #[inline]
    pub fn step(&self, a: &Joints, b: &Joints) -> Joints {
        self.joint_step().step(a, b)
    }

    /// Weighted joint travel between two joint vectors, radians: `sum_i w_i |dq_i|` (summed in joint
    /// order; [`JointStep::travel`]).
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::PlanSettings::default();
    /// assert_eq!(s.travel(&[0.0; 6], &[0.5; 6]), 3.0);
    /// ```
    #[inline]
    pub fn travel(&self, a: &Joints, b: &Joints) -> f64 {
        self.joint_step().travel(a, b)
    }

    /// Whether the step `a -> b` is a jump (exceeds the continuity bound in some joint;
    /// [`JointStep::is_jump`]).
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::PlanSettings { continuity: Some([0.1; 6]), ..Default::default() };
    /// assert!(!s.is_jump(&[0.0; 6], &[0.1; 6]));
    /// ```
    #[inline]
    pub fn is_jump(&self, a: &Joints, b: &Joints) -> bool {
        self.joint_step().is_jump(a, b)
    }

    /// Primary count of the transition between two candidates at consecutive points: 1 for a
    /// label switch (any criterion) or, under [`Criterion::Reconfiguration`] and [`Criterion::Time`],
    /// for a jump (a reconfiguration); else 0. The time criterion's primary cost is the step's
    /// duration ([`TimeModel::step`]).
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::Candidate, kinematics::Branch, plan::PlanSettings};
    /// let (a, b) = (Candidate::labelled(Branch::ALL[0]), Candidate::labelled(Branch::ALL[1]));
    /// assert_eq!(PlanSettings::default().primary(&a, &b), 1);
    /// ```
    pub fn primary(&self, a: &Candidate, b: &Candidate) -> u64 {
        if a.branch != b.branch {
            return 1;
        }
        match (self.criterion, a.q, b.q) {
            (Criterion::Reconfiguration | Criterion::Time, Some(qa), Some(qb)) => u64::from(self.is_jump(&qa, &qb)),
            _ => 0,
        }
    }

    /// Secondary cost of the transition: weighted joint travel, radians (0 without joint values).
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::Candidate, kinematics::Branch, plan::PlanSettings};
    /// let a = Candidate::new(Branch::ALL[0], [0.0; 6]);
    /// let b = Candidate::new(Branch::ALL[0], [0.5; 6]);
    /// assert_eq!(PlanSettings::default().secondary(&a, &b), 3.0);
    /// ```
    pub fn secondary(&self, a: &Candidate, b: &Candidate) -> f64 {
        match (a.q, b.q) {
            (Some(qa), Some(qb)) => self.travel(&qa, &qb),
            _ => 0.0,
        }
    }
}
