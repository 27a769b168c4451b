//! Availability: per path point, the IK candidates inside the limits, with their joint values
//! (SPEC section 4); runs of availability per label (the paper's Table 5) and uncovered runs.
//!
//! Published availability (runs without joint values, such as the paper's Table 5) is an
//! [`Availability`] too, whose candidates carry `q = None`, so every planner runs on both.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::robot::Joints;

/// Which candidates a computation considers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, clap::ValueEnum)]
pub enum CandidateSet {
    /// The paper's four configurations (noflip wrist): labels `1`..`4`.
    #[serde(rename = "4")]
    #[value(name = "4")]
    Paper4,
    /// All eight branches with their `2pi` copies: labels `1`..`4`, `1f`..`4f`.
    #[serde(rename = "8")]
    #[value(name = "8")]
    All8,
}

impl CandidateSet {
    /// The branches in this set, in index order.
    pub fn branches(self) -> &'static [Branch] {
        match self {
            CandidateSet::Paper4 => &Branch::PAPER,
            CandidateSet::All8 => &Branch::ALL,
        }
    }

    /// `4` or `8`.
    pub fn size(self) -> usize {
        self.branches().len()
    }
}

/// One available candidate at one point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// Its IK branch (the label).
    pub branch: Branch,
    /// Joint values (radians), or `None` for published availability that gives only labels.
    pub q: Option<Joints>,
}

/// An inclusive run of path points, 1-based: `[first, last]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Run {
    /// First point, 1-based.
    pub first: usize,
    /// Last point, 1-based, `>= first`.
    pub last: usize,
}

impl Run {
    /// Number of points in the run.
    pub fn len(&self) -> usize {
        self.last + 1 - self.first
    }

    /// Always false: a run has at least one point.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Whether 1-based point `p` lies in the run.
    pub fn contains(&self, p: usize) -> bool {
        self.first <= p && p <= self.last
    }
}

impl Serialize for Run {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        [self.first, self.last].serialize(s)
    }
}

impl<'de> Deserialize<'de> for Run {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Run, D::Error> {
        let [first, last] = <[usize; 2]>::deserialize(d)?;
        if first == 0 || last < first {
            return Err(serde::de::Error::custom(format!(
                "run [{first}, {last}] is not a 1-based inclusive run (need 1 <= first <= last)"
            )));
        }
        Ok(Run { first, last })
    }
}

/// Maximal runs of `true` in a per-point mask, as 1-based inclusive runs.
///
/// # Complexity
/// `O(n)`.
///
/// # Example
/// ```
/// use ikpath::candidates::{runs_of, Run};
/// assert_eq!(runs_of(&[false, true, true, false, true]), vec![Run { first: 2, last: 3 }, Run { first: 5, last: 5 }]);
/// ```
pub fn runs_of(mask: &[bool]) -> Vec<Run> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, &m) in mask.iter().enumerate() {
        match (m, start) {
            (true, None) => start = Some(i + 1),
            (false, Some(s)) => {
                out.push(Run { first: s, last: i });
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push(Run {
            first: s,
            last: mask.len(),
        });
    }
    out
}

/// Per point, the available candidates, in a deterministic order (branch index, then copy order of
/// [`crate::kinematics::expand_copies`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Availability {
    set: CandidateSet,
    points: Vec<Vec<Candidate>>,
}

impl Availability {
    /// Availability from per-point candidate lists.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] when there are fewer than 2 points, or a candidate's branch is not in
    /// `set`.
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, Candidate, CandidateSet};
    /// use ikpath::kinematics::Branch;
    /// let c = Candidate { branch: Branch::PAPER[0], q: None };
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![], vec![c]]).unwrap();
    /// assert_eq!(a.uncovered().len(), 1);
    /// ```
    pub fn new(set: CandidateSet, points: Vec<Vec<Candidate>>) -> Result<Availability> {
        if points.len() < 2 {
            return Err(Error::InvalidSetting {
                field: "points".into(),
                value: points.len().to_string(),
                reason: "availability needs at least 2 points".into(),
            });
        }
        for (i, p) in points.iter().enumerate() {
            for c in p {
                if !set.branches().contains(&c.branch) {
                    return Err(Error::InvalidSetting {
                        field: format!("point {} candidate", i + 1),
                        value: c.branch.label().into(),
                        reason: format!("not in the {}-candidate set", set.size()),
                    });
                }
                if let Some(q) = c.q {
                    crate::error::check_finite(&format!("point {} joints", i + 1), &q)?;
                }
            }
        }
        Ok(Availability { set, points })
    }

    /// Availability from published runs per label (no joint values): `n` points, 1-based runs.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a run beyond `n`, `n < 2`, or a label outside `set`.
    ///
    /// # Example
    /// ```
    /// use std::collections::BTreeMap;
    /// use ikpath::candidates::{Availability, CandidateSet, Run};
    /// use ikpath::kinematics::Branch;
    /// let mut runs = BTreeMap::new();
    /// runs.insert(Branch::PAPER[0], vec![Run { first: 1, last: 3 }]);
    /// let a = Availability::from_runs(CandidateSet::Paper4, 4, &runs).unwrap();
    /// assert_eq!(a.uncovered(), vec![Run { first: 4, last: 4 }]);
    /// ```
    pub fn from_runs(set: CandidateSet, n: usize, runs: &BTreeMap<Branch, Vec<Run>>) -> Result<Availability> {
        let mut points = vec![Vec::new(); n];
        for (&branch, rs) in runs {
            for r in rs {
                if r.first == 0 || r.last < r.first || r.last > n {
                    return Err(Error::InvalidSetting {
                        field: format!("runs.{}", branch.label()),
                        value: format!("[{}, {}]", r.first, r.last),
                        reason: format!("runs are 1-based inclusive within 1..={n}"),
                    });
                }
                for p in &mut points[r.first - 1..r.last] {
                    if !p.iter().any(|c: &Candidate| c.branch == branch) {
                        p.push(Candidate { branch, q: None });
                    }
                }
            }
        }
        for p in &mut points {
            p.sort_by_key(|c| c.branch);
        }
        Availability::new(set, points)
    }

    /// The candidate set.
    pub fn set(&self) -> CandidateSet {
        self.set
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Always false (at least 2 points).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Per point (0-based index here), the available candidates.
    pub fn points(&self) -> &[Vec<Candidate>] {
        &self.points
    }

    /// Whether every candidate carries joint values.
    pub fn has_joints(&self) -> bool {
        self.points.iter().flatten().all(|c| c.q.is_some())
    }

    /// Per branch of the set, whether it is available at each point.
    pub fn mask(&self, branch: Branch) -> Vec<bool> {
        self.points
            .iter()
            .map(|p| p.iter().any(|c| c.branch == branch))
            .collect()
    }

    /// Runs of availability per label (the paper's Table 5), for every branch of the set (a branch
    /// that is never available maps to an empty list).
    pub fn runs(&self) -> BTreeMap<Branch, Vec<Run>> {
        self.set
            .branches()
            .iter()
            .map(|&b| (b, runs_of(&self.mask(b))))
            .collect()
    }

    /// Runs of points with no available candidate.
    pub fn uncovered(&self) -> Vec<Run> {
        let mask: Vec<bool> = self.points.iter().map(|p| p.is_empty()).collect();
        runs_of(&mask)
    }
}

/// JSON form of availability (SPEC section 7): `points`, `runs` from label to 1-based runs, and
/// `uncovered`. Written by `ikpath availability --json`, read by `--availability FILE`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AvailabilityRecord {
    /// Number of path points.
    pub points: usize,
    /// The candidate set (`"4"` or `"8"`); when absent on reading, `"8"` if any flipped label
    /// appears, else `"4"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub candidates: Option<CandidateSet>,
    /// Runs per label.
    pub runs: BTreeMap<Branch, Vec<Run>>,
    /// Runs where no candidate is available (derived; checked on reading when present).
    #[serde(default)]
    pub uncovered: Vec<Run>,
}
