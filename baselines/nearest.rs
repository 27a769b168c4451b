//! The `nearest` baseline: greedy nearest candidate in joint space.

use crate::candidates::Candidate;
use crate::error::{check_finite, Error, Result};
use crate::plan::{Problem, Strategy};
use crate::robot::Joints;

/// At each point, the available candidate nearest (least weighted joint travel,
/// [`crate::plan::PlanSettings::travel`]) to the previous point's choice: what a seeded-IK
/// controller such as MoveIt's Cartesian planner does, each IK seeded with the last solution. The
/// first point, and every point after an uncovered one, starts from the candidate nearest the home
/// joint vector. Ties go to the first candidate in order. It covers every coverable point.
///
/// # Example
/// ```
/// use ikpath::{baselines::Nearest, candidates::{Availability, Candidate, CandidateSet}, kinematics::Branch, plan::{plan, PlanSettings, Problem}};
/// let c = |k: usize, q1: f64| Candidate::new(Branch::PAPER[k], [q1, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0, 0.1), c(2, 3.0)], vec![c(0, 2.0), c(2, 2.9)]]).unwrap();
/// let p = plan(&Nearest::default(), &Problem::new(&a, &PlanSettings::default())).unwrap();
/// assert_eq!(p.choice(), vec![Some(0), Some(0)]); // 0.1 -> 2.0 beats 0.1 -> 2.9
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// The home joint vector, radians.
    pub home: Joints,
}

impl Default for Nearest {
    /// Home at all zeros.
    fn default() -> Self {
        Nearest { home: [0.0; 6] }
    }
}

impl Strategy for Nearest {
    fn name(&self) -> String {
        "nearest".into()
    }

    /// # Errors
    /// [`Error::NonFinite`] (naming `home`) for a NaN or infinite home joint value (every distance
    /// from it would be NaN, and the first choice arbitrary); [`Error::InvalidSetting`] when the
    /// availability has no joint values (published availability such as the paper's Table 5):
    /// nearness in joint space needs them.
    fn choose(&self, problem: &Problem<'_>) -> Result<Vec<Option<usize>>> {
        check_finite("home", &self.home)?;
        let a = problem.availability;
        let s = problem.settings;
        if !a.has_joints() {
            return Err(Error::InvalidSetting {
                field: "strategy".into(),
                value: "nearest".into(),
                reason: "the nearest baseline needs joint values; published availability (labels only) \
                         has none: plan from a path (--experiment or --path) instead"
                    .into(),
            });
        }
        let mut out = Vec::with_capacity(a.len());
        let mut prev: Option<Joints> = None;
        for here in a.points() {
            let from = prev.unwrap_or(self.home);
            let k = nearest(here, &from, |x, y| s.travel(x, y));
            prev = k.and_then(|k| here[k].q);
            out.push(k);
        }
        Ok(out)
    }
}

fn nearest(here: &[Candidate], from: &Joints, travel: impl Fn(&Joints, &Joints) -> f64) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (k, c) in here.iter().enumerate() {
        let Some(q) = c.q else { continue };
        let d = travel(from, &q);
        if best.map_or(true, |(_, b)| d < b) {
            best = Some((k, d));
        }
    }
    best.map(|(k, _)| k)
}
