//! Availability: per path point, the IK candidates inside the limits, with their joint values
//! (docs/conventions.md section 4); runs of availability per label (the paper's Table 5) and uncovered runs.
//!
//! Published availability (runs without joint values, such as the paper's Table 5) is an
//! [`Availability`] too, whose candidates carry `q = None`, so every planner runs on both.
//!
//! In a cell with a scene, a candidate that violates a clearance is unavailable too
//! ([`Availability::without_collisions`]: the vertex filter); [`Unavailable`] says per point and
//! branch why a candidate is missing (no IK solution, the limits, or a collision with the pair and
//! its distance).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::collision::Checker;
use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::robot::Joints;

/// Which candidates a computation considers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum CandidateSet {
    /// The paper's four configurations (noflip wrist): labels 1..4.
    #[serde(rename = "4")]
    #[cfg_attr(feature = "cli", value(name = "4"))]
    Paper4,
    /// All eight branches with their 2pi copies: labels 1..4, 1f..4f.
    #[serde(rename = "8")]
    #[cfg_attr(feature = "cli", value(name = "8"))]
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
///
/// # Example
/// ```
/// use ikpath::{candidates::Candidate, kinematics::Branch};
/// let c = Candidate::new(Branch::ALL[0], [0.0; 6]);
/// assert_eq!((c.q, c.tool_angle), (Some([0.0; 6]), 0.0));
/// assert_eq!(Candidate::labelled(Branch::ALL[1]).q, None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// Its IK branch (the label).
    pub branch: Branch,
    /// Joint values (radians), or `None` for published availability that gives only labels.
    pub q: Option<Joints>,
    /// Rotation about the tool z axis (radians) of the pose this candidate reaches, relative to the
    /// path's pose: the candidate's joints give `pose * Rz(tool_angle)`. 0 unless the path declares
    /// the tool axis free.
    #[serde(default)]
    pub tool_angle: f64,
}

impl Candidate {
    /// A candidate with joint values at the path's own orientation (tool angle 0).
    pub fn new(branch: Branch, q: Joints) -> Candidate {
        Candidate {
            branch,
            q: Some(q),
            tool_angle: 0.0,
        }
    }

    /// A candidate known only by its label (published availability: no joint values).
    pub fn labelled(branch: Branch) -> Candidate {
        Candidate {
            branch,
            q: None,
            tool_angle: 0.0,
        }
    }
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

impl std::fmt::Display for Run {
    /// `first-last`, the form of the paper's Table 5 (`5-245`).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}-{}", self.first, self.last)
    }
}

/// Runs as text, in their order, comma-separated (`1-20, 31-40`); `none` when there are none
/// (the report writes an em dash, the command line `-`).
///
/// # Example
/// ```
/// use ikpath::candidates::{runs_text, Run};
/// let runs = [Run { first: 1, last: 20 }, Run { first: 31, last: 40 }];
/// assert_eq!(runs_text(&runs, "-"), "1-20, 31-40");
/// assert_eq!(runs_text(&[], "-"), "-");
/// ```
pub fn runs_text(runs: &[Run], none: &str) -> String {
    if runs.is_empty() {
        return none.to_string();
    }
    runs.iter().map(Run::to_string).collect::<Vec<_>>().join(", ")
}

impl Serialize for Run {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        [self.first, self.last].serialize(s)
    }
}

impl<'de> Deserialize<'de> for Run {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Run, D::Error> {
        // A list, not `[usize; 2]`: a run of three numbers then gets this message, not serde's
        // "trailing characters".
        let v = Vec::<usize>::deserialize(d)?;
        let [first, last] = v[..] else {
            return Err(serde::de::Error::custom(format!(
                "run {v:?} is not [first, last] (a run is two 1-based point numbers)"
            )));
        };
        if first == 0 || last < first {
            return Err(serde::de::Error::custom(format!(
                "run [{first}, {last}] is not a 1-based inclusive run (need 1 <= first <= last)"
            )));
        }
        Ok(Run { first, last })
    }
}

/// [`Error::InvalidSetting`] when a table would hold more than [`crate::tol::MAX_CANDIDATES`]
/// candidates; `what` says which count, for the message.
fn check_max_candidates(total: u64, what: &str) -> Result<()> {
    if total > crate::tol::MAX_CANDIDATES {
        return Err(Error::invalid_setting(
            "candidates",
            total,
            format!(
                "{what}: at most {} candidates in one table (tol::MAX_CANDIDATES)",
                crate::tol::MAX_CANDIDATES
            ),
        ));
    }
    Ok(())
}

/// [`Error::InvalidSetting`] on `points` above [`crate::tol::MAX_POINTS`], before anything is allocated.
fn check_max_points(n: usize) -> Result<()> {
    if n > crate::tol::MAX_POINTS {
        return Err(Error::invalid_setting(
            "points",
            n,
            format!("at most {} points (tol::MAX_POINTS)", crate::tol::MAX_POINTS),
        ));
    }
    Ok(())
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
    /// let c = Candidate::labelled(Branch::PAPER[0]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![], vec![c]]).unwrap();
    /// assert_eq!(a.uncovered().len(), 1);
    /// ```
    pub fn new(set: CandidateSet, points: Vec<Vec<Candidate>>) -> Result<Availability> {
        if points.len() < 2 {
            return Err(Error::invalid_setting(
                "points",
                points.len(),
                "availability needs at least 2 points",
            ));
        }
        for (i, p) in points.iter().enumerate() {
            for c in p {
                if !set.branches().contains(&c.branch) {
                    return Err(Error::invalid_setting(
                        format!("point {} candidate", i + 1),
                        c.branch.label(),
                        format!("not in the {}-candidate set", set.size()),
                    ));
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
    /// [`Error::InvalidSetting`] for a run beyond `n`, `n < 2`, `n` above [`crate::tol::MAX_POINTS`],
    /// runs whose lengths add up to more than [`crate::tol::MAX_CANDIDATES`] (both checked
    /// before anything is allocated), or a label outside `set`.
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
        check_max_points(n)?;
        let mut total: u64 = 0;
        for (&branch, rs) in runs {
            for r in rs {
                if r.first == 0 || r.last < r.first || r.last > n {
                    return Err(Error::invalid_setting(
                        format!("runs.{}", branch.label()),
                        format!("[{}, {}]", r.first, r.last),
                        format!("runs are 1-based inclusive within 1..={n}"),
                    ));
                }
                total = total.saturating_add(r.len() as u64);
            }
        }
        check_max_candidates(total, "the runs' lengths add up to this")?;
        let mut points = vec![Vec::new(); n];
        for (&branch, rs) in runs {
            for r in rs {
                for p in &mut points[r.first - 1..r.last] {
                    if !p.iter().any(|c: &Candidate| c.branch == branch) {
                        p.push(Candidate::labelled(branch));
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

/// JSON form of availability (docs/conventions.md section 7): `points`, `runs` from label to 1-based runs, and
/// `uncovered`. Written by `ikpath availability --json`, read by `--availability FILE`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AvailabilityRecord {
    /// Where published numbers come from (free text; not written for computed availability).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// The path's name, as `ikpath availability --json` prints it (informational, not checked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<String>,
    /// The robot's name, as `ikpath availability --json` prints it (informational, not checked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<String>,
    /// The limit set, as `ikpath availability --json` prints it (informational, not checked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<crate::robot::LimitSet>,
    /// Number of path points.
    pub points: usize,
    /// The candidate set (`"4"` or `"8"`); when absent on reading, `"8"` if any flipped label
    /// appears, else `"4"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub candidates: Option<CandidateSet>,
    /// Runs per label (a label given twice is an error on reading).
    #[serde(deserialize_with = "crate::strict::unique_map")]
    pub runs: BTreeMap<Branch, Vec<Run>>,
    /// Runs where no candidate is available (derived; checked on reading when present).
    #[serde(default)]
    pub uncovered: Vec<Run>,
    /// Why candidates are unavailable, as `ikpath availability --json` prints it ([`Unavailable`];
    /// informational, not checked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unavailable: Option<serde_json::Value>,
}

/// Why a candidate of the set is missing at one point.
///
/// # Example
/// ```
/// use ikpath::candidates::{Reason, Unavailable};
/// let u = Unavailable { point: 3, label: ikpath::kinematics::Branch::PAPER[1], reason: Reason::Limits };
/// assert_eq!(serde_json::to_string(&u).unwrap(), r#"{"point":3,"label":"2","reason":"limits"}"#);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Unavailable {
    /// The point, 1-based.
    pub point: usize,
    /// The candidate's branch label.
    pub label: Branch,
    /// Why.
    #[serde(flatten)]
    pub reason: Reason,
}

/// Why a candidate is unavailable ([`Unavailable`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "reason", rename_all = "lowercase")]
pub enum Reason {
    /// The branch has no IK solution at the point (at no sampled tool angle): out of reach or
    /// singular.
    Unreachable,
    /// The branch has a solution, but neither it nor any `2pi` copy lies inside the limits.
    Limits,
    /// This candidate violates a clearance of the scene.
    Collision {
        /// Its joint values, radians.
        joints: Joints,
        /// Its tool angle, radians (0 unless the tool axis is free).
        tool_angle: f64,
        /// The violating pair (robot side first: a link or the tool; then an object or a link).
        pair: [String; 2],
        /// Their distance, metres (0 when touching or overlapping).
        distance: f64,
        /// The pair's required clearance, metres.
        required: f64,
    },
}

impl Availability {
    /// Availability of every candidate at every point of `path` for `robot` under `limits`
    /// (docs/conventions.md section 4): branch `b` is available at point `i` when IK of pose `i` has
    /// branch `b` and its joint vector is inside the limits. With [`CandidateSet::Paper4`] each of the
    /// four configurations contributes its one IK solution if it is inside the limits; with
    /// [`CandidateSet::All8`] every branch contributes its solution and its `2pi` copies inside the
    /// limits ([`crate::kinematics::expand_copies`]), in that function's order. When the path declares
    /// its tool axis free ([`ToolPath::tool_axis`]), see [`Availability::compute_with`].
    ///
    /// [`ToolPath::tool_axis`]: crate::path::ToolPath::tool_axis
    ///
    /// # Errors
    /// As [`Availability::compute_with`].
    ///
    /// # Complexity
    /// `O(n)`: one IK per point (per tool-angle sample), at most `8 * 3^k` candidates per point and
    /// sample.
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::{Availability, CandidateSet}, robot::{Robot, LimitSet}, path::ToolPath, kinematics::{fk, Pose}};
    /// let r = Robot::akb_irv1();
    /// let a = fk(&r, &[0.1, 0.2, -0.3, 0.1, 0.5, 0.0]).unwrap();
    /// let b = fk(&r, &[0.2, 0.2, -0.3, 0.1, 0.5, 0.0]).unwrap();
    /// let av = Availability::compute(&r, &ToolPath::new("two", vec![a, b]).unwrap(), LimitSet::Table1, CandidateSet::Paper4).unwrap();
    /// assert_eq!(av.runs()[&ikpath::kinematics::Branch::PAPER[0]], vec![ikpath::candidates::Run { first: 1, last: 2 }]);
    /// assert!(av.has_joints());
    /// ```
    pub fn compute(
        robot: &crate::robot::Robot,
        path: &crate::path::ToolPath,
        limits: crate::robot::LimitSet,
        set: CandidateSet,
    ) -> Result<Availability> {
        Availability::compute_with(robot, path, limits, set, path.tool_axis().as_ref())
    }

    /// [`Availability::compute`] with an explicit tool axis: `None` plans the path's poses as given;
    /// a free axis ([`crate::tool_axis::ToolAxis`]) adds, per point, the candidates of every sampled
    /// pose `pose_i * Rz(theta_k)` ([`crate::tool_axis::rotated`]), each with its
    /// [`Candidate::tool_angle`]. Candidates at a point are ordered by branch index, then angle
    /// (ascending), then copy order, so per point there are up to branches x angle samples x copies.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for an invalid tool axis ([`crate::tool_axis::ToolAxis::validate`]);
    /// when branches x angle samples x each joint's most `2pi` copies exceed
    /// [`crate::tol::MAX_CANDIDATES_PER_POINT`] (field `candidates per point`, checked before
    /// anything is computed); when the candidates would exceed [`crate::tol::MAX_CANDIDATES`] in
    /// total (field `candidates`: checked first from one candidate per branch and sample, then as
    /// points are computed); the errors of [`crate::kinematics::ik`] are passed on (none in practice
    /// for a validated path).
    ///
    /// # Complexity
    /// `O(n s)` IK calls for `s` angle samples; memory `O(total candidates)`, about 72 bytes each.
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::{Availability, CandidateSet}, path::ToolAxis, robot::{LimitSet, Robot}};
    /// let (r, path) = (Robot::akb_irv1(), ikpath::path::experiments::experiment(1, 20).unwrap());
    /// let fixed = Availability::compute_with(&r, &path, LimitSet::Survey, CandidateSet::All8, None).unwrap();
    /// let axis = ToolAxis { step_deg: 30.0, range_deg: None };
    /// let free = Availability::compute_with(&r, &path, LimitSet::Survey, CandidateSet::All8, Some(&axis)).unwrap();
    /// // the fixed orientation is the sample at angle 0
    /// for (f, g) in fixed.points().iter().zip(free.points()) {
    ///     assert!(f.iter().all(|c| g.contains(c)));
    /// }
    /// ```
    pub fn compute_with(
        robot: &crate::robot::Robot,
        path: &crate::path::ToolPath,
        limits: crate::robot::LimitSet,
        set: CandidateSet,
        tool_axis: Option<&crate::tool_axis::ToolAxis>,
    ) -> Result<Availability> {
        let angles = match tool_axis {
            Some(t) => t.samples()?,
            None => vec![0.0],
        };
        // Per point: branches x tool-angle samples x each joint's most 2pi copies, before anything
        // is computed.
        let mut factors = vec![set.size() as u64, angles.len() as u64];
        if set == CandidateSet::All8 {
            factors.extend(robot.limits_for(limits).iter().map(|l| l.most_copies()));
        }
        crate::tol::check_candidates_per_point(&factors, "branches x tool-axis samples x 2pi copies")?;
        let too_many = |count: u64| {
            Error::invalid_setting(
                "candidates",
                count,
                format!(
                "more than {} candidates in total (tol::MAX_CANDIDATES): use fewer points, a coarser tool-axis step \
                 or a narrower tool-axis range",
                crate::tol::MAX_CANDIDATES
            ),
            )
        };
        let worst = (path.len() as u64)
            .saturating_mul(angles.len() as u64)
            .saturating_mul(set.size() as u64);
        if worst > crate::tol::MAX_CANDIDATES {
            return Err(too_many(worst));
        }
        let turns: Vec<_> = angles
            .iter()
            .map(|&a| nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), a))
            .collect();
        let mut total = 0u64;
        let mut points = Vec::with_capacity(path.len());
        let mut sols = Vec::with_capacity(angles.len());
        for pose in path.poses() {
            sols.clear();
            for (&angle, turn) in angles.iter().zip(&turns) {
                let turned = if angle == 0.0 {
                    *pose
                } else {
                    crate::pose::Pose {
                        position: pose.position,
                        rotation: pose.rotation * turn,
                    }
                };
                sols.push(crate::kinematics::ik(robot, &turned)?);
            }
            let mut here = Vec::new();
            for &branch in set.branches() {
                for (s, &tool_angle) in sols.iter().zip(&angles) {
                    let Some(s) = s.get(branch) else { continue };
                    match set {
                        CandidateSet::Paper4 => {
                            // One solution per configuration: the first copy inside the limits
                            // (the IK value itself when it is inside; a copy one turn away for
                            // limits outside (-pi, pi]).
                            if let Some(&q) = crate::kinematics::expand_copies(robot, limits, &s.q).first() {
                                here.push(Candidate {
                                    branch,
                                    q: Some(q),
                                    tool_angle,
                                });
                            }
                        }
                        CandidateSet::All8 => {
                            for q in crate::kinematics::expand_copies(robot, limits, &s.q) {
                                here.push(Candidate {
                                    branch,
                                    q: Some(q),
                                    tool_angle,
                                });
                            }
                        }
                    }
                }
            }
            total += here.len() as u64;
            if total > crate::tol::MAX_CANDIDATES {
                return Err(too_many(total));
            }
            points.push(here);
        }
        Availability::new(set, points)
    }

    /// The vertex filter: the same availability without the candidates that violate a clearance
    /// of `checker`'s scene ([`Checker::violation`]), and per removed candidate why (the pair and
    /// its distance), in point order. Candidate indices of the result are positions in its own
    /// lists.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `availability`) for candidates without joint values
    /// (published availability has nothing to check).
    ///
    /// # Complexity
    /// One pose check per candidate, in parallel (rayon).
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::{Availability, Candidate, CandidateSet}, collision::Checker, geometry::RobotGeometry};
    /// use ikpath::{kinematics::Branch, robot::Robot, scene::Scene};
    /// let scene = Scene::from_toml_str("[[object]]\nname = \"post\"\ncylinder = { radius = 0.05, length = 1.0 }\n\
    ///     pose = [0.45, 0, 0.5, 0, 0, 0]\n", "cell.toml".as_ref()).unwrap();
    /// let checker = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &scene).unwrap();
    /// let c = |q1: f64| Candidate::new(Branch::PAPER[0], [q1, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// let av = Availability::new(CandidateSet::Paper4, vec![vec![c(0.0)], vec![c(1.5)]]).unwrap();
    /// let (clear, removed) = av.without_collisions(&checker).unwrap();
    /// assert_eq!((clear.points()[0].len(), clear.points()[1].len()), (0, 1)); // q1 = 0 reaches through the post
    /// assert_eq!(removed[0].point, 1);
    /// ```
    pub fn without_collisions(&self, checker: &Checker) -> Result<(Availability, Vec<Unavailable>)> {
        if !self.has_joints() {
            return Err(Error::invalid_setting(
                "availability",
                "labels only",
                "collisions are checked on joint values, which published availability does not have",
            ));
        }
        let flat: Vec<Joints> = self.points.iter().flatten().filter_map(|c| c.q).collect();
        let mut verdicts = checker.violations(&flat).into_iter();
        let mut points = Vec::with_capacity(self.points.len());
        let mut removed = Vec::new();
        for (i, p) in self.points.iter().enumerate() {
            let mut here = Vec::with_capacity(p.len());
            for c in p {
                match verdicts.next().flatten() {
                    None => here.push(*c),
                    Some(v) => {
                        let (a, b) = checker.pair_names(v.pair);
                        removed.push(Unavailable {
                            point: i + 1,
                            label: c.branch,
                            reason: Reason::Collision {
                                joints: c.q.unwrap_or_default(),
                                tool_angle: c.tool_angle,
                                pair: [a.to_string(), b.to_string()],
                                distance: v.distance,
                                required: v.required,
                            },
                        });
                    }
                }
            }
            points.push(here);
        }
        Ok((Availability { set: self.set, points }, removed))
    }

    /// Why branches of the set have no candidate at points of `path` in `self` (computed by
    /// [`Availability::compute_with`] on `path` with this tool axis, before any collision filter):
    /// [`Reason::Unreachable`] where IK has no solution of the branch at any sampled tool angle,
    /// [`Reason::Limits`] where it has one but no copy lies inside the limits; in point order, then
    /// branch order.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `availability`) when `self` and the path differ in length;
    /// as [`Availability::compute_with`].
    ///
    /// # Complexity
    /// One IK per point with a missing branch and tool-angle sample.
    ///
    /// # Example
    /// ```
    /// use ikpath::{candidates::{Availability, CandidateSet, Reason}, path::experiments::experiment, robot::{LimitSet, Robot}};
    /// let (r, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
    /// let av = Availability::compute(&r, &path, LimitSet::Table1, CandidateSet::Paper4).unwrap();
    /// let why = av.missing_branches(&r, &path, None).unwrap();
    /// let missing: usize = av.points().iter().map(|p| 4 - p.len()).sum();
    /// assert_eq!(why.len(), missing);
    /// assert!(why.iter().all(|u| matches!(u.reason, Reason::Limits | Reason::Unreachable)));
    /// ```
    pub fn missing_branches(
        &self,
        robot: &crate::robot::Robot,
        path: &crate::path::ToolPath,
        tool_axis: Option<&crate::tool_axis::ToolAxis>,
    ) -> Result<Vec<Unavailable>> {
        if path.len() != self.len() {
            return Err(Error::invalid_setting(
                "availability",
                format!("{} points", self.len()),
                format!("the path has {} points", path.len()),
            ));
        }
        let angles = match tool_axis {
            Some(t) => t.samples()?,
            None => vec![0.0],
        };
        let mut out = Vec::new();
        for (i, (pose, here)) in path.poses().iter().zip(&self.points).enumerate() {
            let missing: Vec<Branch> = self
                .set
                .branches()
                .iter()
                .copied()
                .filter(|b| !here.iter().any(|c| c.branch == *b))
                .collect();
            if missing.is_empty() {
                continue;
            }
            let mut solved = vec![false; missing.len()];
            for &angle in &angles {
                let turned = crate::pose::Pose {
                    position: pose.position,
                    rotation: pose.rotation * nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), angle),
                };
                let sols = crate::kinematics::ik(robot, if angle == 0.0 { pose } else { &turned })?;
                for (k, b) in missing.iter().enumerate() {
                    solved[k] |= sols.get(*b).is_some();
                }
            }
            for (b, s) in missing.into_iter().zip(solved) {
                out.push(Unavailable {
                    point: i + 1,
                    label: b,
                    reason: if s { Reason::Limits } else { Reason::Unreachable },
                });
            }
        }
        Ok(out)
    }

    /// The JSON form (docs/conventions.md section 7): `points`, `candidates`, `runs` for every label of the set
    /// (empty lists included), `uncovered`.
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, AvailabilityRecord, CandidateSet, Candidate};
    /// let c = Candidate::labelled(ikpath::kinematics::Branch::PAPER[1]);
    /// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![]]).unwrap();
    /// let r = a.to_record();
    /// assert_eq!(r.points, 2);
    /// assert_eq!(r.uncovered, vec![ikpath::candidates::Run { first: 2, last: 2 }]);
    /// assert_eq!(Availability::from_record(&r).unwrap(), a);
    /// ```
    pub fn to_record(&self) -> AvailabilityRecord {
        AvailabilityRecord {
            source: None,
            path: None,
            robot: None,
            limits: None,
            points: self.len(),
            candidates: Some(self.set),
            runs: self.runs(),
            uncovered: self.uncovered(),
            unavailable: None,
        }
    }

    /// Published availability from its JSON form: labels only, no joint values.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the field: `points` below 2 or above [`crate::tol::MAX_POINTS`];
    /// `runs.<label>` outside `1..=points`, overlapping within a label, or a label outside the
    /// record's `candidates` set; `uncovered` non-empty and not equal to the points the runs leave uncovered (an empty list is
    /// indistinguishable from an absent field here; [`Availability::parse_json`] checks a present
    /// empty list too).
    ///
    /// # Example
    /// ```
    /// let text = r#"{"points": 4, "runs": {"1": [[1, 2]], "3": [[2, 4]]}, "uncovered": []}"#;
    /// let rec: ikpath::candidates::AvailabilityRecord = serde_json::from_str(text).unwrap();
    /// let a = ikpath::candidates::Availability::from_record(&rec).unwrap();
    /// assert_eq!(a.points()[1].len(), 2);
    /// ```
    pub fn from_record(record: &AvailabilityRecord) -> Result<Availability> {
        Availability::from_record_checked(record, !record.uncovered.is_empty())
    }

    /// [`Availability::from_record`], checking `uncovered` whenever `uncovered_present` (the record
    /// type cannot tell an absent field from an empty list).
    fn from_record_checked(record: &AvailabilityRecord, uncovered_present: bool) -> Result<Availability> {
        let set = record.candidates.unwrap_or(if record.runs.keys().any(|b| b.is_flip()) {
            CandidateSet::All8
        } else {
            CandidateSet::Paper4
        });
        if record.points < 2 {
            return Err(Error::invalid_setting(
                "points",
                record.points,
                "availability needs at least 2 points",
            ));
        }
        for branch in record.runs.keys() {
            if !set.branches().contains(branch) {
                return Err(Error::invalid_setting(
                    format!("runs.{}", branch.label()),
                    branch.label(),
                    format!("label not in the {}-candidate set", set.size()),
                ));
            }
        }
        // Ranges first (inside `from_runs`): after it every `last <= points`, so `last + 1` below
        // cannot overflow (a run ending at usize::MAX did; found while writing tests/data/bad_availability).
        let a = Availability::from_runs(set, record.points, &record.runs)?;
        for (branch, runs) in &record.runs {
            for w in runs.windows(2) {
                if w[1].first <= w[0].last + 1 {
                    return Err(Error::invalid_setting(
                        format!("runs.{}", branch.label()),
                        format!("[{}, {}], [{}, {}]", w[0].first, w[0].last, w[1].first, w[1].last),
                        "runs of one label must be sorted, disjoint and not adjacent",
                    ));
                }
            }
        }
        let derived = a.uncovered();
        if uncovered_present && record.uncovered != derived {
            return Err(Error::invalid_setting(
                "uncovered",
                serde_json::to_string(&record.uncovered).unwrap_or_default(),
                format!(
                    "inconsistent with the runs, which leave {} uncovered",
                    serde_json::to_string(&derived).unwrap_or_default()
                ),
            ));
        }
        Ok(a)
    }

    /// Reads published or computed availability from a JSON file (the form printed by
    /// `ikpath availability --json`).
    ///
    /// # Errors
    /// [`Error::Io`] if the file cannot be read; [`Error::InputFile`] naming the file and the line
    /// and column (malformed JSON, unknown label or field, a label given twice, bad run) or the field (see
    /// [`Availability::from_record`]).
    ///
    /// # Example
    /// ```
    /// let f = std::env::temp_dir().join("ikpath-doc-availability.json");
    /// std::fs::write(&f, r#"{"points": 3, "runs": {"2": [[1, 3]]}}"#).unwrap();
    /// assert_eq!(ikpath::candidates::Availability::read_json(&f).unwrap().len(), 3);
    /// ```
    pub fn read_json(file: impl AsRef<std::path::Path>) -> Result<Availability> {
        let file = file.as_ref();
        let origin = file.display().to_string();
        let text = crate::fsio::read_text(file)?;
        Availability::parse_json(&text, &origin)
    }

    /// Parses availability JSON text; `origin` names the file in errors. See [`Availability::read_json`].
    ///
    /// # Errors
    /// As [`Availability::read_json`], without the I/O error.
    ///
    /// # Example
    /// ```
    /// let e = ikpath::candidates::Availability::parse_json(r#"{"points": 3, "runs": {"9": [[1, 3]]}}"#, "a.json").unwrap_err();
    /// assert!(e.to_string().starts_with("a.json: line 1 column"));
    /// ```
    pub fn parse_json(text: &str, origin: &str) -> Result<Availability> {
        let text = crate::fsio::strip_bom(text);
        let rec: AvailabilityRecord = serde_json::from_str(text).map_err(|e| Error::InputFile {
            path: origin.to_string(),
            message: format!("line {} column {}: {}", e.line(), e.column(), e),
        })?;
        let present = serde_json::from_str::<serde_json::Value>(text)
            .ok()
            .is_some_and(|v| v.get("uncovered").is_some());
        Availability::from_record_checked(&rec, present).map_err(|e| Error::InputFile {
            path: origin.to_string(),
            message: e.to_string(),
        })
    }

    /// The JSON text of [`Availability::to_record`], pretty-printed.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_record()).expect("an availability record is always serialisable")
    }

    /// Like [`Availability::random`], then every uncovered run is closed by one more run of a random
    /// label that covers it and reaches a random distance (up to `points / 10`) beyond it on both
    /// sides, so that every point is coverable and the strategies compete on switches alone. The
    /// same arguments always give the same table.
    ///
    /// # Errors
    /// As [`Availability::random`].
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, CandidateSet};
    /// let a = Availability::random_coverable(7, 300, CandidateSet::All8, 3).unwrap();
    /// assert!(a.uncovered().is_empty());
    /// ```
    pub fn random_coverable(seed: u64, points: usize, set: CandidateSet, max_runs: usize) -> Result<Availability> {
        let base = Availability::random(seed, points, set, max_runs)?;
        let mut rng = crate::path::random::SplitMix64::new(seed ^ 0x9e37_79b9_7f4a_7c15);
        let mut table = base.points;
        let reach = (points / 10).max(1);
        for gap in runs_of(&table.iter().map(|p| p.is_empty()).collect::<Vec<_>>()) {
            let branch = set.branches()[rng.below(set.size())];
            let first = (gap.first - 1).saturating_sub(rng.below(reach + 1));
            let last = (gap.last - 1 + rng.below(reach + 1)).min(points - 1);
            for p in &mut table[first..=last] {
                if !p.iter().any(|c: &Candidate| c.branch == branch) {
                    p.push(Candidate::labelled(branch));
                    p.sort_by_key(|c| c.branch);
                }
            }
        }
        Availability::new(set, table)
    }

    /// A seeded random availability table for planner benchmarking: `points` points, and per label of
    /// `set` between 0 and `max_runs` runs at uniformly random places with lengths uniform in
    /// `1..=points / 2` (overlapping draws of one label merge). Labels only (`q = None`). The same
    /// arguments always give the same table ([`crate::path::random::SplitMix64`]).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for `points < 2` or above [`crate::tol::MAX_POINTS`], or `points`
    /// times the labels of `set` above [`crate::tol::MAX_CANDIDATES`].
    ///
    /// # Example
    /// ```
    /// use ikpath::candidates::{Availability, CandidateSet};
    /// let a = Availability::random(1, 200, CandidateSet::Paper4, 3).unwrap();
    /// assert_eq!(a, Availability::random(1, 200, CandidateSet::Paper4, 3).unwrap());
    /// assert!(!a.has_joints() || a.points().iter().all(|p| p.is_empty()));
    /// ```
    pub fn random(seed: u64, points: usize, set: CandidateSet, max_runs: usize) -> Result<Availability> {
        if points < 2 {
            return Err(Error::invalid_setting(
                "points",
                points,
                "availability needs at least 2 points",
            ));
        }
        check_max_points(points)?;
        check_max_candidates(
            (points as u64).saturating_mul(set.size() as u64),
            &format!("{points} points x {} labels", set.size()),
        )?;
        let mut rng = crate::path::random::SplitMix64::new(seed);
        let mut table = vec![Vec::new(); points];
        for &branch in set.branches() {
            let k = rng.below(max_runs + 1);
            for _ in 0..k {
                let len = 1 + rng.below((points / 2).max(1));
                let first = rng.below(points + 1 - len.min(points));
                for p in &mut table[first..(first + len).min(points)] {
                    if !p.iter().any(|c: &Candidate| c.branch == branch) {
                        p.push(Candidate::labelled(branch));
                    }
                }
            }
        }
        for p in &mut table {
            p.sort_by_key(|c| c.branch);
        }
        Availability::new(set, table)
    }
}
