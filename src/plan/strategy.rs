//! The selection-strategy interface, plans, and the metrics every strategy is judged by.
//!
//! A strategy only *chooses* a candidate per point ([`Strategy::choose`]); [`plan`] checks the
//! choice (every choice is an available candidate, every coverable point is covered) and evaluates it
//! with [`evaluate`], so that the paper's rule, the baselines and the exact planner are measured by
//! exactly the same code.
//!
//! Definitions (SPEC section 5): a **label switch** is a pair of consecutive points with different
//! branch labels; a **jump** is a pair of consecutive points whose joint step exceeds the continuity
//! bound in some joint; a **reconfiguration** is a pair that is a label switch or a jump. Pairs that
//! touch an uncovered point are neither: the path is broken there and the plan is infeasible. Blocks
//! are maximal runs of covered points with one label; an uncovered point ends a block.

use serde::{Deserialize, Serialize};

use crate::candidates::{Availability, Candidate, Run};
use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::robot::{wrap, Joints, LimitSet, Robot};

/// What the first (primary) cost counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Criterion {
    /// Label switches (the paper's "configuration transitions").
    Label,
    /// Reconfigurations: label switches or jumps beyond the continuity bound.
    Reconfiguration,
}

/// Settings shared by all strategies. Plain data with documented fields and [`PlanSettings::validate`]
/// (Clarabel's settings pattern).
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
}

impl Default for PlanSettings {
    fn default() -> Self {
        PlanSettings {
            criterion: Criterion::Label,
            weights: [1.0; 6],
            continuity: None,
            wrap: [false; 6],
        }
    }
}

impl PlanSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field (negative or non-finite weight,
    /// non-positive or non-finite continuity bound).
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
                return Err(Error::InvalidSetting {
                    field: format!("weights[{i}]"),
                    value: w.to_string(),
                    reason: "a joint weight must be finite and >= 0".into(),
                });
            }
        }
        if let Some(c) = &self.continuity {
            for (i, b) in c.iter().enumerate() {
                if !(b.is_finite() && *b > 0.0) {
                    return Err(Error::InvalidSetting {
                        field: format!("continuity[{i}]"),
                        value: b.to_string(),
                        reason: "a continuity bound must be finite and > 0 (radians per step)".into(),
                    });
                }
            }
        }
        Ok(())
    }

    /// The settings a path run uses: `criterion`, unit weights, wrap-awareness from the limit set
    /// ([`PlanSettings::wrap_for`]) and, when the nominal time step `dt` (seconds) is known, the
    /// default continuity bound: what each joint's velocity limit allows in one step
    /// ([`crate::timing::continuity_bound`]).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a non-positive or non-finite `dt`.
    ///
    /// # Example
    /// ```
    /// use ikpath::{plan::{Criterion, PlanSettings}, robot::{Robot, LimitSet}};
    /// let s = PlanSettings::for_robot(&Robot::akb_irv1(), LimitSet::Survey, Criterion::Reconfiguration, Some(0.01)).unwrap();
    /// assert!(s.continuity.is_some() && s.wrap == [false; 6]);
    /// ```
    pub fn for_robot(robot: &Robot, limits: LimitSet, criterion: Criterion, dt: Option<f64>) -> Result<PlanSettings> {
        Ok(PlanSettings {
            criterion,
            weights: [1.0; 6],
            continuity: match dt {
                Some(dt) => crate::timing::continuity_bound(robot, dt)?,
                None => None,
            },
            wrap: PlanSettings::wrap_for(robot, limits),
        })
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

    /// Joint step `|q_b - q_a|` per joint, the short way round on wrap-aware joints.
    pub fn step(&self, a: &Joints, b: &Joints) -> Joints {
        std::array::from_fn(|i| {
            let d = b[i] - a[i];
            if self.wrap[i] {
                wrap(d).abs()
            } else {
                d.abs()
            }
        })
    }

    /// Weighted joint travel between two joint vectors.
    pub fn travel(&self, a: &Joints, b: &Joints) -> f64 {
        let s = self.step(a, b);
        (0..6).map(|i| self.weights[i] * s[i]).sum()
    }

    /// Whether the step `a -> b` is a jump (exceeds the continuity bound in some joint).
    pub fn is_jump(&self, a: &Joints, b: &Joints) -> bool {
        match &self.continuity {
            None => false,
            Some(c) => {
                let s = self.step(a, b);
                (0..6).any(|i| s[i] > c[i])
            }
        }
    }

    /// Primary cost of the transition between two candidates at consecutive points: 1 for a
    /// label switch (either criterion) or, under [`Criterion::Reconfiguration`], for a jump; else 0.
    pub fn primary(&self, a: &Candidate, b: &Candidate) -> u64 {
        if a.branch != b.branch {
            return 1;
        }
        match (self.criterion, a.q, b.q) {
            (Criterion::Reconfiguration, Some(qa), Some(qb)) => u64::from(self.is_jump(&qa, &qb)),
            _ => 0,
        }
    }

    /// Secondary cost of the transition: weighted joint travel (0 without joint values).
    pub fn secondary(&self, a: &Candidate, b: &Candidate) -> f64 {
        match (a.q, b.q) {
            (Some(qa), Some(qb)) => self.travel(&qa, &qb),
            _ => 0.0,
        }
    }
}

/// What a strategy plans on: the availability and the settings.
#[derive(Debug, Clone, Copy)]
pub struct Problem<'a> {
    /// Per-point candidates.
    pub availability: &'a Availability,
    /// Settings (validated by [`plan`]).
    pub settings: &'a PlanSettings,
}

/// A configuration-selection strategy. Implementations: the exact planner ([`crate::plan::Exact`])
/// and the baselines in `baselines/` (the paper's pair-priority rule, `fixed`, `nearest`).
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
}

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
}

/// A strategy's plan with its evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The strategy's name.
    pub strategy: String,
    /// Per point, the chosen candidate index (`None` = uncovered).
    pub choice: Vec<Option<usize>>,
    /// The evaluation.
    pub metrics: Metrics,
}

impl Plan {
    /// The chosen candidate at 0-based point `i`.
    pub fn candidate<'a>(&self, availability: &'a Availability, i: usize) -> Option<&'a Candidate> {
        self.choice[i].map(|k| &availability.points()[i][k])
    }

    /// The chosen joint vectors, where known (`None` at uncovered points or without joint values).
    pub fn joints(&self, availability: &Availability) -> Vec<Option<Joints>> {
        (0..self.choice.len())
            .map(|i| self.candidate(availability, i).and_then(|c| c.q))
            .collect()
    }
}

/// Evaluates a choice (see the module docs for the definitions).
///
/// # Errors
/// [`Error::InvalidSetting`] if the choice has the wrong length or names a candidate that does not
/// exist at its point.
///
/// # Complexity
/// `O(n)`.
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::{evaluate, PlanSettings};
/// let (c1, c2) = (Candidate { branch: Branch::PAPER[0], q: None }, Candidate { branch: Branch::PAPER[1], q: None });
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c1], vec![c1, c2], vec![c2]]).unwrap();
/// let m = evaluate(&a, &PlanSettings::default(), &[Some(0), Some(1), Some(0)]).unwrap();
/// assert_eq!(m.label_switches, 1);
/// assert_eq!(m.switches[0].at, 2);
/// ```
pub fn evaluate(availability: &Availability, settings: &PlanSettings, choice: &[Option<usize>]) -> Result<Metrics> {
    let pts = availability.points();
    if choice.len() != pts.len() {
        return Err(Error::InvalidSetting {
            field: "choice".into(),
            value: choice.len().to_string(),
            reason: format!("expected one entry per point ({})", pts.len()),
        });
    }
    let mut chosen: Vec<Option<&Candidate>> = Vec::with_capacity(pts.len());
    for (i, c) in choice.iter().enumerate() {
        match c {
            None => chosen.push(None),
            Some(k) => match pts[i].get(*k) {
                Some(cand) => chosen.push(Some(cand)),
                None => {
                    return Err(Error::InvalidSetting {
                        field: format!("choice[point {}]", i + 1),
                        value: k.to_string(),
                        reason: format!("only {} candidate(s) available there", pts[i].len()),
                    })
                }
            },
        }
    }
    let has_joints = availability.has_joints();
    let mut label_switches = 0;
    let mut jumps = 0;
    let mut reconfigurations = 0;
    let mut travel = 0.0;
    let mut blocks: Vec<Block> = Vec::new();
    let mut switches = Vec::new();
    for i in 0..pts.len() {
        let Some(c) = chosen[i] else { continue };
        let prev = if i > 0 { chosen[i - 1] } else { None };
        match prev {
            Some(p) => {
                let switch = p.branch != c.branch;
                let jump = match (p.q, c.q) {
                    (Some(a), Some(b)) => {
                        travel += settings.travel(&a, &b);
                        settings.is_jump(&a, &b)
                    }
                    _ => false,
                };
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
            None => blocks.push(Block {
                label: c.branch,
                first: i + 1,
                last: i + 1,
            }),
        }
    }
    let mask: Vec<bool> = chosen.iter().map(|c| c.is_none()).collect();
    let uncovered = crate::candidates::runs_of(&mask);
    Ok(Metrics {
        feasible: uncovered.is_empty(),
        uncovered,
        label_switches,
        jumps: (has_joints && settings.continuity.is_some()).then_some(jumps),
        reconfigurations: has_joints.then_some(reconfigurations),
        joint_travel: has_joints.then_some(travel),
        blocks,
        switches,
    })
}

/// Runs a strategy and evaluates its choice.
///
/// A strategy may leave points uncovered that other candidates could cover (the `fixed` baseline
/// does, by design); the metrics report them and the plan is then infeasible.
///
/// # Errors
/// [`Error::InvalidSetting`] for invalid settings (see [`PlanSettings::validate`]) or a choice that
/// names a missing candidate; any error of the strategy itself.
///
/// # Complexity
/// The strategy's, plus `O(n)` for the evaluation.
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::{plan, Exact, PlanSettings, Problem};
/// let c = |k: usize| Candidate { branch: Branch::PAPER[k], q: None };
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0)], vec![c(0), c(1)], vec![c(1)]]).unwrap();
/// let p = plan(&Exact::default(), &Problem { availability: &a, settings: &PlanSettings::default() }).unwrap();
/// assert_eq!(p.metrics.label_switches, 1);
/// ```
pub fn plan(strategy: &dyn Strategy, problem: &Problem<'_>) -> Result<Plan> {
    problem.settings.validate()?;
    let choice = strategy.choose(problem)?;
    let metrics = evaluate(problem.availability, problem.settings, &choice)?;
    Ok(Plan {
        strategy: strategy.name(),
        choice,
        metrics,
    })
}
