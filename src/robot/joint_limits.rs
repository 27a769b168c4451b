//! Joint limits: the inclusive range of one joint ([`JointLimit`], with the `2pi` copies of a joint
//! value inside it), the sets of limits a computation selects ([`LimitSet`], the paper's
//! [`SURVEY_LIMITS`]) and a joint found outside them ([`LimitViolation`]).

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::tol;

/// Inclusive limits of one joint, radians. `min = -inf, max = inf` means unlimited.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointLimit {
    /// Lower limit, radians (inclusive).
    pub min: f64,
    /// Upper limit, radians (inclusive).
    pub max: f64,
}

impl JointLimit {
    /// No limit at all.
    pub const NONE: JointLimit = JointLimit {
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
    };

    /// Whether `q` (radians) lies inside `[min, max]`, with [`tol::LIMIT_SLACK`].
    ///
    /// # Example
    /// ```
    /// let l = ikpath::robot::JointLimit { min: -1.0, max: 1.0 };
    /// assert!(l.contains(1.0) && !l.contains(1.1));
    /// ```
    pub fn contains(&self, q: f64) -> bool {
        q >= self.min - tol::LIMIT_SLACK && q <= self.max + tol::LIMIT_SLACK
    }

    /// Width of the range, radians (`inf` when unlimited).
    pub fn width(&self) -> f64 {
        self.max - self.min
    }

    /// Whether the range reaches outside `[-pi, pi]` (so that a joint value wrapped to `(-pi, pi]`
    /// may lie outside the range while its copy at `+-2pi` lies inside).
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::JointLimit;
    /// assert!(!JointLimit { min: -std::f64::consts::PI, max: std::f64::consts::PI }.reaches_past_pi());
    /// assert!(JointLimit { min: -3.3, max: 0.8 }.reaches_past_pi());
    /// ```
    pub fn reaches_past_pi(&self) -> bool {
        self.min < -PI || self.max > PI
    }

    /// Whether the joint is unbounded on both sides (a continuous joint: travel is wrap-aware).
    pub fn is_unbounded(&self) -> bool {
        self.min == f64::NEG_INFINITY && self.max == f64::INFINITY
    }

    /// The copies `q + 2pi k` (whole turns `k`) of the joint value `q` (radians) that lie inside the
    /// limit, in the order `k = 0, -1, 1, -2, 2, ...` (docs/conventions.md section 3): every one of
    /// them for a range wider than one turn; only the first for a range of at most one turn, which
    /// holds each angle once, though not necessarily as the wrapped value (limits of `[190, 350]`
    /// degrees hold `q = -90` degrees as 270); `q` itself for an unbounded joint, which is
    /// continuous (its travel is wrap-aware instead). Empty when no copy is inside; at most
    /// [`crate::tol::MAX_CANDIDATES_PER_POINT`] copies (a limit open on one side only, which no
    /// robot has, would hold infinitely many).
    ///
    /// # Complexity
    /// `O(w / 2pi)` for a range of width `w`: a few turns for a robot that loaded
    /// ([`crate::robot::check_ranges`]).
    ///
    /// # Example
    /// ```
    /// use std::f64::consts::PI;
    /// use ikpath::robot::JointLimit;
    /// let two_turns = JointLimit { min: -2.0 * PI, max: 2.0 * PI };
    /// let c: Vec<f64> = two_turns.copies(1.0).collect();
    /// assert_eq!(c, vec![1.0, 1.0 - 2.0 * PI]);
    /// let kuka_a2 = JointLimit { min: (-190f64).to_radians(), max: 45f64.to_radians() };
    /// let c: Vec<f64> = kuka_a2.copies(175f64.to_radians()).collect();
    /// assert!(c.len() == 1 && (c[0] - (-185f64).to_radians()).abs() < 1e-12);
    /// assert_eq!(JointLimit::NONE.copies(7.0).collect::<Vec<_>>(), vec![7.0]);
    /// ```
    pub fn copies(&self, q: f64) -> impl Iterator<Item = f64> + '_ {
        let two_pi = 2.0 * PI;
        let unbounded = self.is_unbounded();
        // The turns k that can hold a copy, one more on each side for the slack and the rounding:
        // [lo, hi] (saturating for an open side); visited by |k|, -k before k.
        let (lo, hi) = if unbounded {
            (0, 0)
        } else {
            (
                (((self.min - q) / two_pi).ceil() as i64).saturating_sub(1),
                (((self.max - q) / two_pi).floor() as i64).saturating_add(1),
            )
        };
        let (near, far) = if lo > 0 {
            (lo, hi)
        } else if hi < 0 {
            (hi.saturating_neg(), lo.saturating_neg())
        } else {
            (0, lo.saturating_neg().max(hi))
        };
        let take = if unbounded || self.width() <= two_pi {
            1
        } else {
            crate::tol::MAX_CANDIDATES_PER_POINT as usize
        };
        (near..=far)
            .flat_map(|d| if d == 0 { [Some(0), None] } else { [Some(-d), Some(d)] })
            .flatten()
            .filter(move |k| (lo..=hi).contains(k))
            .map(move |k| if unbounded { q } else { q + k as f64 * two_pi })
            .filter(move |&c| unbounded || self.contains(c))
            .take(take)
    }

    /// Whether `q` (radians) or one of its copies `q + 2pi k` lies inside the limit: whether
    /// [`JointLimit::copies`] is non-empty, in constant time (an unbounded joint holds every value).
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::JointLimit;
    /// let l = JointLimit { min: 3.3, max: 4.0 }; // beyond pi: holds -2.9 as 3.38
    /// assert!(l.contains_copy(-2.9) && !l.contains_copy(0.0));
    /// ```
    #[inline]
    pub fn contains_copy(&self, q: f64) -> bool {
        if self.is_unbounded() || self.contains(q) {
            return true;
        }
        // The smallest copy at or above `min` is `q + k0 2pi`; one turn less covers the slack.
        let k0 = ((self.min - q) / (2.0 * PI)).ceil();
        [k0 - 1.0, k0].iter().any(|k| self.contains(q + k * (2.0 * PI)))
    }

    /// The most copies of one joint value that the limit can hold, the longest
    /// [`JointLimit::copies`]: `floor(w / 2pi) + 1` for a range of width `w` wider than one turn,
    /// else 1.
    ///
    /// # Example
    /// ```
    /// use std::f64::consts::PI;
    /// use ikpath::robot::JointLimit;
    /// assert_eq!(JointLimit { min: -2.0 * PI, max: 2.0 * PI }.most_copies(), 3);
    /// assert_eq!(JointLimit { min: -PI, max: PI }.most_copies(), 1);
    /// assert_eq!(JointLimit::NONE.most_copies(), 1);
    /// ```
    pub fn most_copies(&self) -> u64 {
        let two_pi = 2.0 * PI;
        if self.is_unbounded() || self.width() <= two_pi {
            1
        } else {
            ((self.width() / two_pi).floor() as u64).saturating_add(1)
        }
    }
}

/// Which set of joint limits a computation uses (docs/conventions.md section 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum LimitSet {
    /// No limits: every joint is continuous.
    None,
    /// The paper's Section 3.2.1 survey limits: -pi < q1, q4, q6 < pi and |q2|, |q3|, |q5| <= 5pi/6.
    ///
    /// Joint values are wrapped to `(-pi, pi]`, so the open bounds on q1, q4, q6 exclude only `q = pi`
    /// exactly; ikpath treats them as the closed interval `[-pi, pi]` (a set of measure zero apart).
    Survey,
    /// The robot description's own limits (for the akb-irv1 preset: the paper's Table 1).
    #[serde(alias = "robot")]
    Table1,
}

impl LimitSet {
    /// All three, in the fixed report order `none`, `survey`, `table1`.
    pub const ALL: [LimitSet; 3] = [LimitSet::None, LimitSet::Survey, LimitSet::Table1];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            LimitSet::None => "none",
            LimitSet::Survey => "survey",
            LimitSet::Table1 => "table1",
        }
    }
}

impl std::fmt::Display for LimitSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for LimitSet {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "none" => Ok(LimitSet::None),
            "survey" => Ok(LimitSet::Survey),
            "table1" | "robot" => Ok(LimitSet::Table1),
            _ => Err(Error::invalid_setting(
                "limits",
                s,
                "expected one of none, survey, table1",
            )),
        }
    }
}

/// The paper's Section 3.2.1 survey limits, radians.
pub const SURVEY_LIMITS: [JointLimit; 6] = {
    const P: JointLimit = JointLimit { min: -PI, max: PI };
    const F: JointLimit = JointLimit {
        min: -5.0 * PI / 6.0,
        max: 5.0 * PI / 6.0,
    };
    [P, F, F, P, F, P]
};

/// One joint outside its limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LimitViolation {
    /// 1-based joint number.
    pub joint: usize,
    /// The joint value, radians.
    pub value: f64,
    /// Lower limit, radians.
    pub min: f64,
    /// Upper limit, radians.
    pub max: f64,
    /// How far outside, radians (positive).
    pub excess: f64,
}

/// Refuses inverted or NaN limits.
pub(super) fn check_limits(limits: &[JointLimit; 6]) -> Result<()> {
    for (i, l) in limits.iter().enumerate() {
        if l.min.is_nan() || l.max.is_nan() || l.min > l.max {
            return Err(Error::InvalidLimits {
                joint: i + 1,
                min: l.min,
                max: l.max,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The copies by the definition: every turn `k` in `0, -1, 1, -2, 2, ...` up to the farthest
    /// limit, kept when inside, the first only for a range of at most one turn.
    fn copies_by_definition(l: &JointLimit, q: f64) -> Vec<f64> {
        if l.is_unbounded() {
            return vec![q];
        }
        let two_pi = 2.0 * PI;
        let reach = ((l.min - q).abs().max((l.max - q).abs()) / two_pi).ceil() as i64;
        let mut out = Vec::new();
        for k in (0..=reach).flat_map(|k| if k == 0 { vec![0] } else { vec![-k, k] }) {
            let c = q + k as f64 * two_pi;
            if l.contains(c) {
                out.push(c);
                if l.width() <= two_pi {
                    break;
                }
            }
        }
        out
    }

    /// `copies`, `contains_copy` and `most_copies` against the definition, bit for bit, on random
    /// limits within the robots' `+-64 pi` and joint values within a few turns, limits on exact
    /// multiples of `pi` included.
    #[test]
    fn copies_agree_with_the_definition() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut unit = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..20_000 {
            let (a, b) = if case % 4 == 0 {
                // on whole multiples of pi, where copies sit exactly on a limit
                ((unit() * 16.0).floor() - 8.0, (unit() * 16.0).floor() - 8.0)
            } else {
                (unit() * 40.0 - 20.0, unit() * 40.0 - 20.0)
            };
            let l = JointLimit {
                min: a.min(b) * PI,
                max: a.max(b) * PI,
            };
            let q = if case % 3 == 0 {
                (unit() * 8.0).floor() * PI / 4.0 - PI
            } else {
                (unit() * 6.0 - 3.0) * PI
            };
            let want = copies_by_definition(&l, q);
            let got: Vec<f64> = l.copies(q).collect();
            assert_eq!(
                got.iter().map(|c| c.to_bits()).collect::<Vec<_>>(),
                want.iter().map(|c| c.to_bits()).collect::<Vec<_>>(),
                "{l:?} at {q}"
            );
            assert_eq!(l.contains_copy(q), !want.is_empty(), "{l:?} at {q}");
            assert!(want.len() as u64 <= l.most_copies(), "{l:?} at {q}");
        }
        assert_eq!(
            JointLimit::NONE.copies(-0.0).next().map(f64::to_bits),
            Some((-0.0f64).to_bits())
        );
    }

    /// Limits no robot has (open on one side, NaN, far beyond any turn count) give a bounded answer.
    #[test]
    fn copies_are_bounded_for_any_limit() {
        let open = JointLimit {
            min: 0.0,
            max: f64::INFINITY,
        };
        assert_eq!(open.copies(1.0).count() as u64, crate::tol::MAX_CANDIDATES_PER_POINT);
        assert!(open.contains_copy(-1.0));
        assert_eq!(open.most_copies(), u64::MAX);
        let nan = JointLimit {
            min: f64::NAN,
            max: 1.0,
        };
        assert_eq!(nan.copies(0.5).count(), 0);
        let far = JointLimit { min: 1e300, max: 1e300 };
        assert_eq!(far.copies(0.0).count(), 0);
        let huge = JointLimit {
            min: -1e300,
            max: 1e300,
        };
        assert_eq!(huge.copies(0.0).count() as u64, crate::tol::MAX_CANDIDATES_PER_POINT);
    }
}
