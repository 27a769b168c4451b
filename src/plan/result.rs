//! What every strategy returns: a [`Plan`] (per point the chosen label, joints and tool angle, the
//! shared metrics) and, from the exact planner, a [`Certificate`] of optimality inside it.

use serde::Serialize;

use super::cost::Cost;
use super::metrics::{chosen_candidates, evaluate_chosen, Block, Metrics};
use super::settings::PlanSettings;
use crate::candidates::{Availability, Run};
use crate::error::Result;
use crate::kinematics::{Branch, Pose};
use crate::path::ToolPath;
use crate::robot::Joints;

/// The candidate a plan uses at one point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlanPoint {
    /// Position of the candidate in its point's list of the availability the plan was made on
    /// ([`Availability::points`]).
    pub candidate: usize,
    /// The branch label.
    pub label: Branch,
    /// Joint values, radians (`None` for published availability, which gives labels only).
    pub joints: Option<Joints>,
    /// Rotation about the tool z axis, radians, that the joints realise on top of the path's pose
    /// (0 unless the path's tool axis is free).
    pub tool_angle: f64,
}

/// Whether the exact plan covers the whole path.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(tag = "status", rename_all = "lowercase")]
pub enum ExactStatus {
    /// Every point is covered and the plan is a global optimum.
    Optimal,
    /// Some points have no available candidate: the path as a whole is infeasible. Each covered
    /// stretch between them is still planned optimally (see [`Certificate::stretches`]).
    Infeasible {
        /// The uncovered runs (1-based, inclusive).
        uncovered: Vec<Run>,
    },
}

/// The optimum of one covered stretch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StretchOptimum {
    /// The stretch: a maximal run of covered points (1-based, inclusive).
    pub run: Run,
    /// Its optimal cost.
    pub cost: Cost,
}

/// The exact planner's certificate: the optimal cost its dynamic programme proves, per covered
/// stretch and in total, and the status. A plan from any other strategy has none.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Certificate {
    /// Optimal, or infeasible with the uncovered runs.
    #[serde(flatten)]
    pub status: ExactStatus,
    /// Sum of the stretch optima (secondary summed in stretch order).
    pub cost: Cost,
    /// Per covered stretch, in path order, its optimal cost.
    pub stretches: Vec<StretchOptimum>,
    /// In a cell (a plan made with a collision checker): the 1-based points `at` such that no
    /// clear motion reaches any candidate of point `at` from the start of its stretch; the stretch
    /// is planned as two, before and from `at`, and the motion from `at - 1` to `at` is not clear
    /// ([`crate::plan::clear`]). Empty otherwise.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub blocked: Vec<usize>,
    /// In a cell: what the lazy edge checks took ([`crate::plan::clear`]); `None` without a checker.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub motions: Option<MotionChecks>,
}

/// The exact planner's motion checks in a cell ([`crate::plan::clear`]).
///
/// # Example
/// ```
/// let m = ikpath::plan::MotionChecks { certified: 10, colliding: 2, rounds: 3, ..Default::default() };
/// assert!(m.colliding <= m.certified);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct MotionChecks {
    /// Straight joint motions certified (each edge once).
    pub certified: usize,
    /// Of those, the ones that collide or could not be certified clear (no longer edges).
    pub colliding: usize,
    /// Dynamic programmes solved (the last one's plan is clear).
    pub rounds: usize,
    /// Of the colliding ones, the reconfigurations kept as edges by a detour found around the
    /// obstacle (with detours, [`crate::plan::Problem::detours`]).
    #[serde(skip_serializing_if = "is_zero")]
    pub detours_found: usize,
    /// The plan's reconfigurations that are detours (their direct motion is not clear).
    #[serde(skip_serializing_if = "is_zero")]
    pub detours: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// A strategy's plan: per point the chosen candidate (label, joint values, tool angle), the metrics
/// every strategy is judged by, and the exact planner's certificate where there is one.
///
/// Indices `i` of the accessors are 0-based positions along the path (point `i + 1` in everything a
/// user sees, such as [`Block`] and [`crate::plan::Switch`]).
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::{Plan, PlanSettings};
/// let c = |k: usize, q1: f64| Candidate::new(Branch::PAPER[k], [q1, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0, 0.0)], vec![c(0, 0.1), c(1, 0.2)], vec![c(1, 0.3)]]).unwrap();
/// let p = Plan::from_choice("mine", &a, &PlanSettings::default(), vec![Some(0), Some(1), Some(0)]).unwrap();
/// assert_eq!(p.label(1), Some(Branch::PAPER[1]));
/// assert_eq!(p.joints(2).map(|q| q[0]), Some(0.3));
/// assert_eq!(p.block(0).map(|b| (b.first, b.last)), Some((1, 1)));
/// assert_eq!(p.metrics.label_switches, 1);
/// assert!(p.certificate.is_none());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The strategy's name.
    pub strategy: String,
    /// The evaluation ([`crate::plan::evaluate`]).
    pub metrics: Metrics,
    /// The exact planner's certificate of optimality; `None` for every other strategy.
    pub certificate: Option<Certificate>,
    points: Vec<Option<PlanPoint>>,
}

impl Plan {
    /// A plan from a choice of candidate indices (per point an index into
    /// `availability.points()[i]`, or `None` to leave the point uncovered), evaluated with
    /// [`crate::plan::evaluate`]. No certificate.
    ///
    /// # Errors
    /// [`crate::Error::InvalidSetting`] for a choice of the wrong length or naming a missing candidate,
    /// or a time model that does not fit the availability ([`crate::plan::TimeModel::validate_for`]).
    ///
    /// # Complexity
    /// `O(n)`.
    ///
    /// # Example
    /// See [`Plan`].
    pub fn from_choice(
        strategy: impl Into<String>,
        availability: &Availability,
        settings: &PlanSettings,
        choice: Vec<Option<usize>>,
    ) -> Result<Plan> {
        let chosen = chosen_candidates(availability, &choice)?;
        if let Some(t) = &settings.time {
            t.validate_for(availability.len())?;
        }
        let metrics = evaluate_chosen(availability, settings, &choice, &chosen);
        let points = choice
            .iter()
            .zip(chosen)
            .map(|(k, c)| {
                Some(PlanPoint {
                    candidate: (*k)?,
                    label: c?.branch,
                    joints: c?.q,
                    tool_angle: c?.tool_angle,
                })
            })
            .collect();
        Ok(Plan {
            strategy: strategy.into(),
            metrics,
            certificate: None,
            points,
        })
    }

    /// The same plan with a certificate attached.
    pub(crate) fn with_certificate(mut self, certificate: Certificate) -> Plan {
        self.certificate = Some(certificate);
        self
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Always false: a plan has at least two points (as its availability has).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Whether every point is covered (`metrics.feasible`).
    pub fn is_feasible(&self) -> bool {
        self.metrics.feasible
    }

    /// Per point, the chosen candidate (`None` = uncovered).
    pub fn points(&self) -> &[Option<PlanPoint>] {
        &self.points
    }

    /// The chosen candidate at 0-based point `i`; `None` where uncovered or past the end.
    pub fn point(&self, i: usize) -> Option<&PlanPoint> {
        self.points.get(i).and_then(Option::as_ref)
    }

    /// The label at 0-based point `i`; `None` where uncovered or past the end.
    pub fn label(&self, i: usize) -> Option<Branch> {
        self.point(i).map(|p| p.label)
    }

    /// The joint vector at 0-based point `i` (radians); `None` where uncovered, past the end, or
    /// without joint values.
    pub fn joints(&self, i: usize) -> Option<Joints> {
        self.point(i).and_then(|p| p.joints)
    }

    /// The tool angle at 0-based point `i` (radians about the tool z axis, relative to the path's
    /// pose); `None` where uncovered or past the end.
    pub fn tool_angle(&self, i: usize) -> Option<f64> {
        self.point(i).map(|p| p.tool_angle)
    }

    /// The block containing 0-based point `i`; `None` where uncovered or past the end.
    ///
    /// # Complexity
    /// `O(log blocks)`.
    pub fn block(&self, i: usize) -> Option<&Block> {
        let p = i + 1;
        let blocks = &self.metrics.blocks;
        let k = blocks.partition_point(|b| b.last < p);
        blocks.get(k).filter(|b| b.first <= p)
    }

    /// Per point, the chosen candidate's index (`None` = uncovered): the choice the plan was made from.
    pub fn choice(&self) -> Vec<Option<usize>> {
        self.points.iter().map(|p| p.map(|p| p.candidate)).collect()
    }

    /// Per point, the label (`None` = uncovered).
    pub fn labels(&self) -> Vec<Option<Branch>> {
        self.points.iter().map(|p| p.map(|p| p.label)).collect()
    }

    /// Per point, the joint vector (`None` = uncovered or no joint values).
    pub fn joint_vectors(&self) -> Vec<Option<Joints>> {
        self.points.iter().map(|p| p.and_then(|p| p.joints)).collect()
    }

    /// The tool pose the plan makes the robot reach at 0-based point `i` of `path`: the path's pose
    /// turned about its own z axis by the point's tool angle, `path_i * Rz(tool_angle)` (base frame).
    /// The path's pose itself where the angle is 0. `None` where uncovered or past either end.
    ///
    /// # Example
    /// ```
    /// use ikpath::{execute::plan_path, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
    /// let path = experiment(1, 20).unwrap();
    /// let p = plan_path(&Robot::akb_irv1(), &path, &PlanOptions { limits: LimitSet::Survey, ..PlanOptions::default() }).unwrap();
    /// assert_eq!(p.pose(0, &path), Some(path.poses()[0]));
    /// ```
    pub fn pose(&self, i: usize, path: &ToolPath) -> Option<Pose> {
        let p = self.point(i)?;
        let pose = path.poses().get(i)?;
        Some(crate::tool_axis::rotated(pose, p.tool_angle))
    }
}
