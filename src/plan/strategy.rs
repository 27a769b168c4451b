//! The selection-strategy interface.
//!
//! A strategy only *chooses* a candidate per point ([`Strategy::choose`]); [`plan`] checks the
//! choice (every choice is an available candidate) and evaluates it with
//! [`crate::plan::evaluate`], so that the paper's rule, the baselines and the exact planner are
//! measured by exactly the same code and return the same type ([`Plan`]).

use super::result::Plan;
use super::settings::PlanSettings;
use crate::candidates::Availability;
use crate::collision::Checker;
use crate::detour::DetourOptions;
use crate::error::Result;

/// What a strategy plans on: the availability, the settings and, in a cell with a scene, the
/// collision checker the exact planner certifies its motions with. Built with [`Problem::new`]
/// (and [`Problem::with_checker`]).
///
/// # Example
/// ```
/// use ikpath::{candidates::{Availability, Candidate, CandidateSet}, plan::{PlanSettings, Problem}};
/// let c = Candidate::labelled(ikpath::kinematics::Branch::PAPER[0]);
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
/// let s = PlanSettings::default();
/// assert_eq!(Problem::new(&a, &s).availability.len(), 2);
/// ```
#[derive(Debug, Clone, Copy)]
#[non_exhaustive]
pub struct Problem<'a> {
    /// Per-point candidates.
    pub availability: &'a Availability,
    /// Settings (validated by [`plan`]).
    pub settings: &'a PlanSettings,
    /// The collision checker of a cell: the exact planner then keeps only motions it certifies
    /// clear ([`crate::plan::clear`]); the other strategies choose on the availability alone.
    /// `None` (the default): nothing is checked.
    pub checker: Option<&'a Checker>,
    /// With a checker: detours for reconfigurations whose direct motion is not clear
    /// ([`crate::plan::clear`]: such a reconfiguration stays an edge, under the time criterion
    /// charged its detour's duration, while a detour is found). `None` (the default): a motion
    /// that is not clear is no edge.
    pub detours: Option<&'a DetourOptions>,
}

impl<'a> Problem<'a> {
    /// A problem from availability and settings, without a checker.
    pub fn new(availability: &'a Availability, settings: &'a PlanSettings) -> Problem<'a> {
        Problem {
            availability,
            settings,
            checker: None,
            detours: None,
        }
    }

    /// The same problem with a collision checker (or none).
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::{Availability, Candidate, CandidateSet}, plan::{PlanSettings, Problem}};
    /// let c = Candidate::labelled(ikpath::kinematics::Branch::PAPER[0]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
    /// let s = PlanSettings::default();
    /// assert!(Problem::new(&a, &s).with_checker(None).checker.is_none());
    /// ```
    pub fn with_checker(mut self, checker: Option<&'a Checker>) -> Problem<'a> {
        self.checker = checker;
        self
    }

    /// The same problem with detours for the reconfigurations whose direct motion is not clear
    /// (or none).
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::{Availability, Candidate, CandidateSet}, plan::{PlanSettings, Problem}};
    /// let c = Candidate::labelled(ikpath::kinematics::Branch::PAPER[0]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
    /// let s = PlanSettings::default();
    /// assert!(Problem::new(&a, &s).with_detours(None).detours.is_none());
    /// ```
    pub fn with_detours(mut self, detours: Option<&'a DetourOptions>) -> Problem<'a> {
        self.detours = detours;
        self
    }
}

/// A configuration-selection strategy. Implementations: the exact planner ([`crate::plan::Exact`])
/// and the baselines in `baselines/` (the paper's pair-priority rule, `fixed`, `nearest`).
///
/// # Example
/// ```
/// use ikpath::{candidates::{Availability, Candidate, CandidateSet}, plan::{plan, PlanSettings, Problem, Strategy}};
/// /// Always the first candidate.
/// struct First;
/// impl Strategy for First {
///     fn name(&self) -> String { "first".into() }
///     fn choose(&self, p: &Problem<'_>) -> ikpath::Result<Vec<Option<usize>>> {
///         Ok(p.availability.points().iter().map(|c| (!c.is_empty()).then_some(0)).collect())
///     }
/// }
/// let c = Candidate::labelled(ikpath::kinematics::Branch::PAPER[0]);
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
/// let p = plan(&First, &Problem::new(&a, &PlanSettings::default())).unwrap();
/// assert_eq!((p.strategy.as_str(), p.metrics.feasible), ("first", true));
/// ```
pub trait Strategy: Send + Sync {
    /// Its name, as on the command line (`paper`, `exact`, `fixed`, `nearest`, ...).
    fn name(&self) -> String;

    /// Per point, the index of the chosen candidate in `problem.availability.points()[i]`, or `None`
    /// where the strategy leaves the point uncovered.
    ///
    /// # Errors
    /// Only for a malformed call (for example settings the strategy cannot use); an uncoverable path
    /// is not an error.
    fn choose(&self, problem: &Problem<'_>) -> Result<Vec<Option<usize>>>;

    /// The plan: [`Strategy::choose`], evaluated ([`Plan::from_choice`]). A strategy that can prove
    /// something about its plan (the exact planner: its optimum) overrides this to attach it.
    ///
    /// # Errors
    /// As [`Strategy::choose`], and [`crate::Error::InvalidSetting`] for a choice naming a missing
    /// candidate.
    fn plan(&self, problem: &Problem<'_>) -> Result<Plan> {
        let choice = self.choose(problem)?;
        Plan::from_choice(self.name(), problem.availability, problem.settings, choice)
    }
}

/// Runs a strategy and evaluates its choice.
///
/// A strategy may leave points uncovered that other candidates could cover (the `fixed` baseline
/// does, by design); the metrics report them and the plan is then infeasible.
///
/// # Errors
/// [`crate::Error::InvalidSetting`] for invalid settings (see [`PlanSettings::validate`]) or a
/// choice that names a missing candidate; any error of the strategy itself.
///
/// # Complexity
/// The strategy's, plus `O(n)` for the evaluation.
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::{plan, Exact, PlanSettings, Problem};
/// let c = |k: usize| Candidate::labelled(Branch::PAPER[k]);
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0)], vec![c(0), c(1)], vec![c(1)]]).unwrap();
/// let p = plan(&Exact::default(), &Problem::new(&a, &PlanSettings::default())).unwrap();
/// assert_eq!(p.metrics.label_switches, 1);
/// assert!(p.certificate.is_some());
/// ```
pub fn plan(strategy: &dyn Strategy, problem: &Problem<'_>) -> Result<Plan> {
    problem.settings.validate()?;
    strategy.plan(problem)
}
