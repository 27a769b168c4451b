//! What the pipeline consumes of a plan: per point the tool pose, joint vector and label
//! ([`PlanData`]), the reconfiguration points the plan settings define, and the wrap-aware joints
//! made continuous.

use crate::error::{Error, Result};
use crate::kinematics::{Branch, Pose};
use crate::path::ToolPath;
use crate::plan::{Plan, PlanSettings};
use crate::robot::{wrap, Joints};

/// A plan's tool poses, joint vectors and labels, one per path point: the pipeline's input.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanData {
    /// The tool pose the plan reaches at each point (base frame): the path's pose, turned about
    /// its own z axis by the point's tool angle where the path's tool axis is free.
    pub poses: Vec<Pose>,
    /// One joint vector per point, radians.
    pub joints: Vec<Joints>,
    /// One label per point.
    pub labels: Vec<Branch>,
}

impl PlanData {
    /// Extracts poses, joint vectors and labels from a strategy's plan on `path`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `plan`) naming the first point without a joint vector (an
    /// uncovered point, or a plan of published availability without joint values): such a plan
    /// cannot be executed; or a plan whose length is not the path's.
    ///
    /// # Example
    /// ```
    /// use ikpath::{execute::plan_path, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
    /// let path = experiment(1, 20).unwrap();
    /// let plan = plan_path(&Robot::akb_irv1(), &path, &PlanOptions { limits: LimitSet::Survey, ..Default::default() }).unwrap();
    /// let d = ikpath::trajectory::PlanData::from_plan(&plan, &path).unwrap();
    /// assert_eq!((d.poses.len(), d.joints.len(), d.labels.len()), (20, 20, 20));
    /// ```
    pub fn from_plan(plan: &Plan, path: &ToolPath) -> Result<PlanData> {
        if plan.len() != path.len() {
            return Err(Error::invalid_setting(
                "plan",
                format!("{} points", plan.len()),
                format!("the path has {} points", path.len()),
            ));
        }
        let mut data = PlanData {
            poses: Vec::with_capacity(plan.len()),
            joints: Vec::with_capacity(plan.len()),
            labels: Vec::with_capacity(plan.len()),
        };
        for i in 0..plan.len() {
            match (plan.point(i), plan.pose(i, path)) {
                (Some(p), Some(pose)) if p.joints.is_some() => {
                    data.poses.push(pose);
                    data.joints.push(p.joints.unwrap_or_default());
                    data.labels.push(p.label);
                }
                _ => {
                    return Err(Error::invalid_setting(
                        "plan",
                        format!("point {}", i + 1),
                        "no joint vector at this point (uncovered, or availability without joints)",
                    ))
                }
            }
        }
        Ok(data)
    }
}

/// The reconfigurations of a plan, as 1-based `at` (the first point of the new block): the pairs
/// `at - 1`, `at` whose labels differ or whose joint step is a jump under `settings`
/// ([`PlanSettings::is_jump`]: beyond the continuity bound in some joint, wrap-aware). This is
/// the definition [`crate::plan::evaluate`] counts, so the length of the result is the plan's
/// `metrics.reconfigurations`.
///
/// # Complexity
/// `O(n)`.
///
/// # Example
/// ```
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::PlanSettings;
/// let (a, b) = (Branch::PAPER[0], Branch::PAPER[1]);
/// let q = vec![[0.0; 6], [0.0; 6], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]];
/// let s = PlanSettings { continuity: Some([0.1; 6]), ..Default::default() };
/// assert_eq!(ikpath::trajectory::reconfiguration_points(&s, &[a, a, a, b], &q), vec![3, 4]);
/// ```
pub fn reconfiguration_points(settings: &PlanSettings, labels: &[Branch], joints: &[Joints]) -> Vec<usize> {
    (1..labels.len().min(joints.len()))
        .filter(|&k| labels[k] != labels[k - 1] || settings.is_jump(&joints[k - 1], &joints[k]))
        .map(|k| k + 1)
        .collect()
}

/// Makes the wrap-aware joints continuous along the plan (adds multiples of `2 pi`): a value
/// crossing `pi` is the same joint position, and a reconfiguration moves such a joint the short
/// way round.
pub(crate) fn unwrap_joints(joints: &[Joints], wrap_aware: &[bool; 6]) -> Vec<Joints> {
    let mut out = joints.to_vec();
    for i in (0..6).filter(|&i| wrap_aware[i]) {
        for k in 1..out.len() {
            out[k][i] = out[k - 1][i] + wrap(out[k][i] - out[k - 1][i]);
        }
    }
    out
}
