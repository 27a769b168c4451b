//! The lexicographic cost the exact planner minimises, and the cost of one transition.

use std::cmp::Ordering;
use std::ops::Add;

use serde::Serialize;

use super::settings::{Criterion, PlanSettings};
use crate::candidates::Candidate;

/// A lexicographic plan cost: the primary criterion, then weighted joint travel (radians).
///
/// `primary` is a count of label switches ([`Criterion::Label`]) or reconfigurations
/// ([`Criterion::Reconfiguration`]), or a duration in seconds ([`Criterion::Time`]). It is held as
/// an `f64` so that every criterion shares one type; a count is an integer below `2^53`, which
/// `f64` represents and adds exactly, so for counts the comparison is as exact as an integer one.
///
/// Ordered lexicographically ([`Cost::lex_cmp`]): `primary` first, then `secondary`; `==` is the
/// same relation (so it is an [`Eq`]/[`Ord`] and a petgraph `Measure`).
///
/// # Example
/// ```
/// use ikpath::plan::Cost;
/// let a = Cost { primary: 1.0, secondary: 0.0 };
/// let b = Cost { primary: 0.0, secondary: 100.0 };
/// assert!(b < a);
/// assert_eq!(a + b, Cost { primary: 1.0, secondary: 100.0 });
/// ```
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Cost {
    /// The primary criterion's value: a count (label switches or reconfigurations) or seconds.
    pub primary: f64,
    /// Weighted joint travel, radians (0 without joint values).
    pub secondary: f64,
}

impl Cost {
    /// The zero cost.
    pub const ZERO: Cost = Cost {
        primary: 0.0,
        secondary: 0.0,
    };

    /// The cost of the transition between two candidates at consecutive points under the count
    /// criteria: exactly `(settings.primary(a, b), settings.secondary(a, b))`, with the joint step
    /// computed once. Under [`Criterion::Time`] the primary is a duration that depends on the path
    /// step: see [`Cost::edge`] (this function then counts reconfigurations).
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::Candidate, kinematics::Branch, plan::{Cost, PlanSettings}};
    /// let a = Candidate::new(Branch::ALL[0], [0.0; 6]);
    /// let b = Candidate::new(Branch::ALL[4], [0.5; 6]);
    /// let s = PlanSettings::default();
    /// assert_eq!(Cost::transition(&s, &a, &b), Cost { primary: 1.0, secondary: 3.0 });
    /// ```
    #[inline]
    pub fn transition(settings: &PlanSettings, a: &Candidate, b: &Candidate) -> Cost {
        let switch = a.branch != b.branch;
        let (Some(qa), Some(qb)) = (&a.q, &b.q) else {
            return Cost {
                primary: f64::from(u8::from(switch)),
                secondary: 0.0,
            };
        };
        let joints = settings.joint_step();
        let dq = joints.step(qa, qb);
        let secondary = joints.travel_of(&dq);
        let jump = matches!(settings.criterion, Criterion::Reconfiguration | Criterion::Time) && joints.exceeds(&dq);
        Cost {
            primary: f64::from(u8::from(switch || jump)),
            secondary,
        }
    }

    /// The cost of path step `step` (0-based: from point `step + 1` to point `step + 2`, 1-based)
    /// from candidate `a` to candidate `b`: the edge cost every planner and the reference graph use.
    /// Under [`Criterion::Time`] with joint values and a time model, the primary is the step's
    /// duration ([`crate::plan::TimeModel::step`]) and the secondary the weighted joint travel;
    /// otherwise it is [`Cost::transition`].
    ///
    /// # Panics
    /// Under [`Criterion::Time`] if `step` is not below the time model's number of step times
    /// (the planners check the model against the availability first).
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::Candidate, kinematics::Branch, plan::{Cost, Criterion, PlanSettings, TimeModel}, trajectory::RateLimits};
    /// let rates = RateLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None };
    /// let s = PlanSettings { criterion: Criterion::Time, time: Some(TimeModel { rates, step_time: vec![0.5] }), ..PlanSettings::default() };
    /// let (a, b) = (Candidate::new(Branch::ALL[0], [0.0; 6]), Candidate::new(Branch::ALL[0], [0.1; 6]));
    /// let e = Cost::edge(&s, 0, &a, &b); // a continuous step: the path's 0.5 s, joints need 0.1 s
    /// assert_eq!(e.primary, 0.5);
    /// assert!((e.secondary - 0.6).abs() < 1e-12);
    /// ```
    #[inline]
    pub fn edge(settings: &PlanSettings, step: usize, a: &Candidate, b: &Candidate) -> Cost {
        Cost::charged_edge(settings, step, a, b, 0.0, 0.0)
    }

    /// [`Cost::edge`] with the time criterion's stop charges of `a` (`stop`, braking at it) and `b`
    /// (`resume`, starting from it) added to a reconfiguration ([`crate::plan::TimeModel::charged_step`];
    /// [`crate::plan::StopCharges`] holds them per candidate). Under the count criteria the charges
    /// are ignored.
    ///
    /// # Panics
    /// As [`Cost::edge`].
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::Candidate, kinematics::Branch, plan::{Cost, Criterion, PlanSettings, TimeModel}, trajectory::RateLimits};
    /// let rates = RateLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None };
    /// let s = PlanSettings { criterion: Criterion::Time, time: Some(TimeModel { rates, step_time: vec![0.5] }), ..PlanSettings::default() };
    /// let (a, b) = (Candidate::new(Branch::ALL[0], [0.0; 6]), Candidate::new(Branch::ALL[1], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    /// assert_eq!(Cost::charged_edge(&s, 0, &a, &b, 0.5, 0.25).primary, 0.5 + 2.0 + 0.25);
    /// ```
    #[inline]
    pub fn charged_edge(
        settings: &PlanSettings,
        step: usize,
        a: &Candidate,
        b: &Candidate,
        stop: f64,
        resume: f64,
    ) -> Cost {
        let t = Cost::transition(settings, a, b);
        match (settings.criterion, &settings.time) {
            (Criterion::Time, Some(m)) => match m.charged_step(&settings.joint_step(), step, a, b, stop, resume) {
                Some(primary) => Cost {
                    primary,
                    secondary: t.secondary,
                },
                None => t,
            },
            _ => t,
        }
    }

    /// Lexicographic comparison: the primary, then the secondary, each by `<` and `==` (so `-0.0`
    /// and `0.0` are equal). Costs are sums of finite non-negative terms, never NaN, so this is a
    /// total order on them.
    ///
    /// # Example
    /// ```
    /// use ikpath::plan::Cost;
    /// assert!(Cost { primary: 0.0, secondary: 2.0 }.lex_cmp(&Cost { primary: 1.0, secondary: 0.0 }).is_lt());
    /// ```
    #[inline]
    pub fn lex_cmp(&self, other: &Cost) -> Ordering {
        let cmp = |a: f64, b: f64| {
            if a < b {
                Ordering::Less
            } else if a > b {
                Ordering::Greater
            } else {
                Ordering::Equal
            }
        };
        cmp(self.primary, other.primary).then(cmp(self.secondary, other.secondary))
    }

    /// Whether the two costs agree within `rel` relative to the larger magnitude (or absolutely below
    /// `rel`), each component on its own. For comparing two routes to one optimum whose sums run in
    /// different orders.
    ///
    /// # Example
    /// ```
    /// use ikpath::plan::Cost;
    /// let a = Cost { primary: 1.0, secondary: 1.0 };
    /// assert!(a.approx_eq(&Cost { primary: 1.0, secondary: 1.0 + 1e-12 }, 1e-9));
    /// ```
    pub fn approx_eq(&self, other: &Cost, rel: f64) -> bool {
        let close = |a: f64, b: f64| (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0);
        close(self.primary, other.primary) && close(self.secondary, other.secondary)
    }
}

impl Add for Cost {
    type Output = Cost;
    #[inline]
    fn add(self, rhs: Cost) -> Cost {
        Cost {
            primary: self.primary + rhs.primary,
            secondary: self.secondary + rhs.secondary,
        }
    }
}

impl PartialEq for Cost {
    fn eq(&self, other: &Cost) -> bool {
        self.lex_cmp(other) == Ordering::Equal
    }
}

impl Eq for Cost {}

impl PartialOrd for Cost {
    fn partial_cmp(&self, other: &Cost) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Cost {
    fn cmp(&self, other: &Cost) -> Ordering {
        self.lex_cmp(other)
    }
}
