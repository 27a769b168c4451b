//! The options of planning a path in one call (`ikpath::execute::plan_path`): [`PlanOptions`], and the
//! availability and plan settings they give on a path.

use serde::{Deserialize, Serialize};

use super::registry::{StrategyKind, StrategyOptions};
use super::settings::{Criterion, PlanSettings};
use crate::candidates::{Availability, CandidateSet};
use crate::error::Result;
use crate::path::ToolPath;
use crate::robot::{LimitSet, Robot};
use crate::timing::Timing;
use crate::tool_axis::ToolAxis;

/// Everything `ikpath::execute::plan_path` needs besides the robot and the path. Plain data with `Default` and
/// [`PlanOptions::validate`].
///
/// The defaults plan what a cell would run: the exact planner, minimising reconfigurations (the
/// motions that leave the path), over all eight branches with their `2pi` copies, inside the robot's
/// own limits ([`LimitSet::Table1`]), at the default process speed ([`Timing::default`]).
///
/// # Example
/// ```
/// use ikpath::{plan::{PlanOptions, StrategyKind}, robot::LimitSet};
/// let o = PlanOptions { strategy: StrategyKind::Paper, limits: LimitSet::Survey, ..PlanOptions::default() };
/// assert!(o.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanOptions {
    /// The selection strategy (default [`StrategyKind::Exact`]).
    pub strategy: StrategyKind,
    /// The primary criterion (default [`Criterion::Reconfiguration`]): what the exact planner
    /// minimises and the baselines are measured by.
    pub criterion: Criterion,
    /// The joint-limit set candidates must lie in (default [`LimitSet::Table1`], the robot's own).
    pub limits: LimitSet,
    /// The candidate set (default [`CandidateSet::All8`]).
    pub candidates: CandidateSet,
    /// Path timing: the nominal time step that sets the continuity bound (default 0.1 m/s).
    pub timing: Timing,
    /// Per-joint weights of joint travel, the secondary cost (default all 1).
    pub weights: [f64; 6],
    /// Options of the `fixed` and `nearest` strategies (label, home joint vector).
    pub strategy_options: StrategyOptions,
    /// A free rotation about the tool z axis to sample; `None` (the default): the path's own
    /// declaration ([`ToolPath::tool_axis`]), fixed orientation if it declares none.
    pub tool_axis: Option<ToolAxis>,
    /// Under [`Criterion::Time`] with the exact planner: return the executed selection's plan (the
    /// execute layer's, `ikpath::execute::`), the fastest verified executed plan among the
    /// model optimum and the other strategies' plans, per covered stretch (default `true`). `false`: the model
    /// optimum itself, exactly the exact planner's plan. Ignored under the other criteria and
    /// strategies.
    #[serde(default = "executed_selection_default")]
    pub executed_selection: bool,
}

/// The default of [`PlanOptions::executed_selection`]: on.
fn executed_selection_default() -> bool {
    true
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            strategy: StrategyKind::Exact,
            criterion: Criterion::Reconfiguration,
            limits: LimitSet::Table1,
            candidates: CandidateSet::All8,
            timing: Timing::default(),
            weights: [1.0; 6],
            strategy_options: StrategyOptions::default(),
            tool_axis: None,
            executed_selection: true,
        }
    }
}

impl PlanOptions {
    /// Checks every field.
    ///
    /// # Errors
    /// [`crate::Error::InvalidSetting`] naming the field: the timing ([`Timing::validate`]), a weight
    /// ([`PlanSettings::validate`]) or the tool axis ([`ToolAxis::validate`]).
    ///
    /// # Example
    /// ```
    /// let mut o = ikpath::plan::PlanOptions::default();
    /// o.weights[0] = f64::NAN;
    /// assert!(o.validate().unwrap_err().to_string().contains("weights[0]"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.timing.validate()?;
        PlanSettings {
            weights: self.weights,
            ..PlanSettings::default()
        }
        .validate()?;
        if let Some(t) = &self.tool_axis {
            t.validate()?;
        }
        Ok(())
    }

    /// The plan settings these options give on `path`: the criterion, the weights, wrap-awareness
    /// from the limit set, the continuity bound from the nominal time step and the path's timing
    /// model ([`PlanSettings::for_path`]).
    ///
    /// # Errors
    /// As [`PlanOptions::validate`] and [`PlanSettings::for_path`] ([`Criterion::Time`] for a robot
    /// without velocity or acceleration limits: [`crate::Error::MissingRates`] naming the field).
    ///
    /// # Example
    /// ```
    /// let path = ikpath::path::experiments::experiment(1, 20).unwrap();
    /// let s = ikpath::plan::PlanOptions::default().settings(&ikpath::robot::Robot::akb_irv1(), &path).unwrap();
    /// assert!(s.continuity.is_some());
    /// ```
    pub fn settings(&self, robot: &Robot, path: &ToolPath) -> Result<PlanSettings> {
        self.validate()?;
        let mut s = PlanSettings::for_path(robot, self.limits, self.criterion, path, &self.timing)?;
        s.weights = self.weights;
        Ok(s)
    }

    /// The availability these options give on `path`: every candidate of the set inside the limits at
    /// every point, at every sampled tool angle when the tool axis is free (these options' or the
    /// path's).
    ///
    /// # Errors
    /// As [`PlanOptions::validate`] and [`Availability::compute_with`].
    ///
    /// # Example
    /// ```
    /// let path = ikpath::path::experiments::experiment(1, 20).unwrap();
    /// let o = ikpath::plan::PlanOptions { limits: ikpath::robot::LimitSet::Survey, ..Default::default() };
    /// assert_eq!(o.availability(&ikpath::robot::Robot::akb_irv1(), &path).unwrap().len(), 20);
    /// ```
    pub fn availability(&self, robot: &Robot, path: &ToolPath) -> Result<Availability> {
        self.validate()?;
        let axis = self.tool_axis.or(path.tool_axis());
        Availability::compute_with(robot, path, self.limits, self.candidates, axis.as_ref())
    }
}
