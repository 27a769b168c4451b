//! The `fixed` baseline: one configuration for the whole path.

use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::plan::{Problem, Strategy};

/// One label for the whole path, as an expert-trained cell runs (the paper's Section 3 remarks
/// that configuration 1 is "typically" chosen by expert experience; that is the default). Points
/// where the label is not available are left uncovered, so the plan is then infeasible; within the
/// label, `2pi` copies are picked by the rule of [`crate::baselines`] (nearest continuation).
///
/// # Example
/// ```
/// use ikpath::{baselines::Fixed, candidates::{Availability, Candidate, CandidateSet}, kinematics::Branch, plan::{plan, PlanSettings, Problem}};
/// let c = |k: usize| Candidate::labelled(Branch::PAPER[k]);
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0)], vec![c(1)], vec![c(0), c(1)]]).unwrap();
/// let p = plan(&Fixed::default(), &Problem::new(&a, &PlanSettings::default())).unwrap();
/// assert_eq!(p.choice(), vec![Some(0), None, Some(0)]);
/// assert!(!p.metrics.feasible);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fixed {
    /// The one label used.
    pub label: Branch,
}

impl Default for Fixed {
    /// Configuration 1 (front-above).
    fn default() -> Self {
        Fixed {
            label: Branch::PAPER[0],
        }
    }
}

impl Strategy for Fixed {
    fn name(&self) -> String {
        "fixed".into()
    }

    /// # Errors
    /// [`Error::InvalidSetting`] when the label is not in the availability's candidate set (a
    /// flipped label with the 4-candidate set).
    fn choose(&self, problem: &Problem<'_>) -> Result<Vec<Option<usize>>> {
        let a = problem.availability;
        if !a.set().branches().contains(&self.label) {
            return Err(Error::InvalidSetting {
                field: "fixed".into(),
                value: self.label.label().into(),
                reason: format!("label not in the {}-candidate set", a.set().size()),
            });
        }
        let labels = vec![Some(self.label); a.len()];
        Ok(super::pick::indices_for_labels(a.points(), &labels, problem.settings))
    }
}
