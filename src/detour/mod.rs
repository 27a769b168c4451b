//! Detours: a clear joint-space path between two configurations when the direct motion between
//! them is not clear.
//!
//! A reconfiguration or a transit leaves the tool path: the arm stops, moves to another joint
//! vector and resumes. The direct motion is the straight line in joint space; when a collision
//! check refuses it, [`plan_detour`] searches for a polyline `start = w_0, w_1, ..., w_m = goal`
//! whose every straight edge the caller's motion check accepts.
//!
//! # Method
//! **RRT-Connect** (Kuffner and LaValle, ICRA 2000): two trees grow from the start and the goal.
//! Each iteration draws a joint vector uniformly inside the sampling box, extends one tree towards
//! it by at most [`DetourSettings::step`] (in the weighted Euclidean metric of
//! [`DetourProblem::weights`]), and, when that edge is clear, pulls the other tree towards the new
//! node edge by edge until it is reached or an edge is refused; then the trees swap roles. When the
//! trees meet, the path through both is **shortcut**: seeded random pairs of waypoints are joined
//! directly when the motion between them is clear, then one greedy pass from the start joins each
//! waypoint to the furthest later one it reaches. Every edge of the result has been accepted by the
//! caller's motion check (`clear_motion`), and only edges so accepted are ever kept, so the path is
//! exactly as clear as that check certifies.
//!
//! The search is deterministic for a seed ([`DetourSettings::seed`]: a SplitMix64 stream; ties in
//! the nearest-neighbour scan go to the older node) as long as it ends within
//! [`DetourSettings::max_iterations`]; [`DetourSettings::budget_ms`] additionally bounds the wall
//! time, and a search it stops says so ([`NotFound::Budget`]). "No detour found" is a status, not
//! an error: a sampling planner cannot prove that none exists.
//!
//! The `rrt` crate (openrr) implements the same algorithm, but it validates points only (edges are
//! implied by the extension length) and its path smoothing draws from the thread's random
//! generator, so its results could neither be certified edge by edge nor repeated for a seed.
//!
//! # Complexity
//! `O(I * (N + C))` for `I` iterations, `N` tree nodes (the nearest-neighbour scan is linear; trees
//! stay in the hundreds of nodes for the budgets used here) and `C` the cost of one motion check,
//! which dominates.

use std::time::Instant;

use crate::collision::Checker;
use crate::error::{Error, Result};
use crate::path::random::SplitMix64;
use crate::robot::{JointLimit, Joints};

/// How hard [`plan_detour`] searches. Plain data with `Default` and [`DetourSettings::validate`].
///
/// # Example
/// ```
/// let s = ikpath::detour::DetourSettings { seed: 7, ..Default::default() };
/// assert!(s.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetourSettings {
    /// Seed of the sampling stream (default 1).
    pub seed: u64,
    /// The most tree-growing iterations (default 4000). Within it the search is deterministic.
    pub max_iterations: usize,
    /// Wall-time budget of one search, milliseconds (default 500); `None`: no time bound.
    pub budget_ms: Option<f64>,
    /// The longest tree edge, in the weighted metric of [`DetourProblem::weights`] (radians when
    /// the weights are 1; default 0.35).
    pub step: f64,
    /// Random shortcut attempts after the trees meet (default 60).
    pub shortcut_attempts: usize,
}

impl Default for DetourSettings {
    fn default() -> Self {
        DetourSettings {
            seed: 1,
            max_iterations: 4000,
            budget_ms: Some(500.0),
            step: 0.35,
            shortcut_attempts: 60,
        }
    }
}

impl DetourSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first field out of its domain: `max_iterations = 0`, a
    /// non-positive or non-finite `step` or `budget_ms`.
    pub fn validate(&self) -> Result<()> {
        if self.max_iterations == 0 {
            return Err(Error::invalid_setting("detour max_iterations", 0, "must be at least 1"));
        }
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(Error::invalid_setting(
                "detour step",
                self.step,
                "must be a positive number",
            ));
        }
        if let Some(ms) = self.budget_ms {
            if !(ms.is_finite() && ms > 0.0) {
                return Err(Error::invalid_setting(
                    "detour budget",
                    ms,
                    "must be a positive number of milliseconds",
                ));
            }
        }
        Ok(())
    }
}

/// Detours for a caller that plans many (the planner's edges, a trajectory's motions): the
/// search's settings and the joint limits every detour stays inside.
///
/// # Example
/// ```
/// use ikpath::detour::{DetourOptions, DetourSettings};
/// let o = DetourOptions { settings: DetourSettings::default(), limits: *ikpath::robot::Robot::akb_irv1().limits() };
/// assert!(o.settings.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetourOptions {
    /// How each search runs.
    pub settings: DetourSettings,
    /// The joint limits (inclusive) the detours stay inside.
    pub limits: [JointLimit; 6],
}

/// What to connect: two joint vectors and the box samples are drawn from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetourProblem {
    /// Where the motion starts (radians).
    pub start: Joints,
    /// Where it must end (radians).
    pub goal: Joints,
    /// Joint limits the path must stay inside (inclusive). An unbounded side is replaced, for
    /// sampling only, by the start's and goal's extent widened by `pi`.
    pub limits: [JointLimit; 6],
    /// Per-joint weights of the distance metric (positive; e.g. `1 / max_velocity` so that distance
    /// approximates time). All 1 weighs every joint alike.
    pub weights: [f64; 6],
}

impl DetourProblem {
    /// The problem with unit weights.
    ///
    /// # Example
    /// ```
    /// use ikpath::detour::DetourProblem;
    /// use ikpath::robot::JointLimit;
    /// let p = DetourProblem::new([0.0; 6], [1.0; 6], [JointLimit::NONE; 6]);
    /// assert_eq!(p.weights, [1.0; 6]);
    /// ```
    pub fn new(start: Joints, goal: Joints, limits: [JointLimit; 6]) -> DetourProblem {
        DetourProblem {
            start,
            goal,
            limits,
            weights: [1.0; 6],
        }
    }

    fn validate(&self) -> Result<()> {
        crate::error::check_finite("detour start", &self.start)?;
        crate::error::check_finite("detour goal", &self.goal)?;
        for (j, w) in self.weights.iter().enumerate() {
            if !(w.is_finite() && *w > 0.0) {
                return Err(Error::invalid_setting(
                    format!("detour weights[{j}]"),
                    w,
                    "must be a positive number",
                ));
            }
        }
        Ok(())
    }

    /// The weighted Euclidean distance between two joint vectors.
    fn distance(&self, a: &Joints, b: &Joints) -> f64 {
        let mut s = 0.0;
        for j in 0..6 {
            let d = (a[j] - b[j]) * self.weights[j];
            s += d * d;
        }
        s.sqrt()
    }

    /// The sampling box: the limits, with unbounded sides replaced by the ends' extent `+- pi`.
    fn sampling_box(&self) -> [(f64, f64); 6] {
        let mut out = [(0.0, 0.0); 6];
        for (j, slot) in out.iter_mut().enumerate() {
            let lo_end = self.start[j].min(self.goal[j]) - std::f64::consts::PI;
            let hi_end = self.start[j].max(self.goal[j]) + std::f64::consts::PI;
            let lo = if self.limits[j].min.is_finite() {
                self.limits[j].min
            } else {
                lo_end
            };
            let hi = if self.limits[j].max.is_finite() {
                self.limits[j].max
            } else {
                hi_end
            };
            *slot = (lo, hi);
        }
        out
    }
}

/// Why no detour was returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NotFound {
    /// The start configuration itself is not clear.
    StartBlocked,
    /// The goal configuration itself is not clear.
    GoalBlocked,
    /// The start or goal lies outside the joint limits.
    OutsideLimits,
    /// [`DetourSettings::max_iterations`] ran out before the trees met.
    Iterations,
    /// [`DetourSettings::budget_ms`] ran out before the trees met.
    Budget,
}

impl NotFound {
    /// A short text for reports and messages.
    pub fn text(self) -> &'static str {
        match self {
            NotFound::StartBlocked => "the start configuration is not clear",
            NotFound::GoalBlocked => "the goal configuration is not clear",
            NotFound::OutsideLimits => "the start or goal is outside the joint limits",
            NotFound::Iterations => "no clear path within the iteration budget",
            NotFound::Budget => "no clear path within the time budget",
        }
    }
}

/// The result of [`plan_detour`].
#[derive(Debug, Clone, PartialEq)]
pub struct Detour {
    /// `Ok(waypoints)`: the clear polyline from start to goal, both included (two waypoints when
    /// the direct motion is clear); `Err(why)` when none was found.
    pub path: std::result::Result<Vec<Joints>, NotFound>,
    /// Tree-growing iterations used.
    pub iterations: usize,
    /// Motion checks made (tree edges, connections, shortcuts).
    pub motion_checks: usize,
    /// Waypoints of the path before shortcutting (0 when none was found).
    pub raw_waypoints: usize,
    /// Wall time of the search, seconds (the only field that is not deterministic).
    pub planning_seconds: f64,
}

impl Detour {
    /// Adds `other`'s search effort (iterations, motion checks, wall time) to this one's.
    fn add_effort(&mut self, other: &Detour) {
        self.iterations += other.iterations;
        self.motion_checks += other.motion_checks;
        self.planning_seconds += other.planning_seconds;
    }

    /// The waypoints, if a path was found.
    pub fn waypoints(&self) -> Option<&[Joints]> {
        self.path.as_deref().ok()
    }
}

/// One tree of RRT-Connect: nodes and their parents.
struct Tree {
    nodes: Vec<Joints>,
    parent: Vec<usize>,
}

impl Tree {
    fn new(root: Joints) -> Tree {
        Tree {
            nodes: vec![root],
            parent: vec![0],
        }
    }

    fn nearest(&self, problem: &DetourProblem, q: &Joints) -> usize {
        let mut best = 0;
        let mut best_d = f64::INFINITY;
        for (i, n) in self.nodes.iter().enumerate() {
            let d = problem.distance(n, q);
            if d < best_d {
                best_d = d;
                best = i;
            }
        }
        best
    }

    fn add(&mut self, q: Joints, parent: usize) -> usize {
        self.nodes.push(q);
        self.parent.push(parent);
        self.nodes.len() - 1
    }

    /// The nodes from the root to `i`.
    fn branch(&self, mut i: usize) -> Vec<Joints> {
        let mut out = vec![self.nodes[i]];
        while i != 0 {
            i = self.parent[i];
            out.push(self.nodes[i]);
        }
        out.reverse();
        out
    }
}

/// The outcome of one extension of a tree towards a target.
enum Extend {
    /// An edge was refused: nothing added.
    Trapped,
    /// A new node was added short of the target.
    Advanced(usize),
    /// The target itself was added.
    Reached(usize),
}

/// The search state shared by the extension steps: the problem, the settings and the counters.
struct Search<'a, M> {
    problem: &'a DetourProblem,
    step: f64,
    clear_motion: M,
    checks: usize,
}

impl<M: FnMut(&Joints, &Joints) -> bool> Search<'_, M> {
    fn check(&mut self, a: &Joints, b: &Joints) -> bool {
        self.checks += 1;
        (self.clear_motion)(a, b)
    }

    /// One step of at most `step` from the node nearest `target` towards it.
    fn extend(&mut self, tree: &mut Tree, target: &Joints) -> Extend {
        let near = tree.nearest(self.problem, target);
        let from = tree.nodes[near];
        let d = self.problem.distance(&from, target);
        let (to, reached) = if d <= self.step {
            (*target, true)
        } else {
            let f = self.step / d;
            let mut q = from;
            for j in 0..6 {
                q[j] = from[j] + f * (target[j] - from[j]);
            }
            (q, false)
        };
        if !self.check(&from, &to) {
            return Extend::Trapped;
        }
        let i = tree.add(to, near);
        if reached {
            Extend::Reached(i)
        } else {
            Extend::Advanced(i)
        }
    }

    /// Extends towards `target` until it is reached or an edge is refused.
    fn connect(&mut self, tree: &mut Tree, target: &Joints) -> Extend {
        loop {
            match self.extend(tree, target) {
                Extend::Advanced(_) => continue,
                other => return other,
            }
        }
    }
}

/// Searches a clear joint-space polyline from `problem.start` to `problem.goal`.
///
/// `clear_pose(q)` says whether a configuration is clear; `clear_motion(a, b)` whether the straight
/// joint-space motion from `a` to `b` is clear (a continuous certificate, not a few samples: the
/// returned path is exactly as safe as this check). Both ends are checked first; the direct motion
/// next, so a clear direct motion returns `[start, goal]` after one motion check.
///
/// # Errors
/// [`Error::InvalidSetting`] for settings out of their domain, [`Error::NonFinite`] for a
/// non-finite joint value. Not finding a path is not an error: see [`Detour::path`].
///
/// # Complexity
/// See the [module docs](self): at most `max_iterations` extensions, each a linear
/// nearest-neighbour scan and one motion check, and their connections.
///
/// # Example
/// A wall across joint 1 with a gap at `q2 in [0.8, 1.2]`: the direct motion from `q1 = -1` to
/// `q1 = 1` crosses it, the detour goes through the gap.
/// ```
/// use ikpath::detour::{plan_detour, DetourProblem, DetourSettings};
/// use ikpath::robot::JointLimit;
/// let wall = |q: &[f64; 6]| q[0].abs() < 0.1 && !(0.8..=1.2).contains(&q[1]);
/// // The motion check samples finely enough for this example's wall (0.2 rad thick).
/// let clear = |a: &[f64; 6], b: &[f64; 6]| {
///     (0..=50).all(|k| {
///         let s = k as f64 / 50.0;
///         let q: [f64; 6] = std::array::from_fn(|j| a[j] + s * (b[j] - a[j]));
///         !wall(&q)
///     })
/// };
/// let limits = [JointLimit { min: -2.0, max: 2.0 }; 6];
/// let mut start = [0.0; 6];
/// start[0] = -1.0;
/// let mut goal = [0.0; 6];
/// goal[0] = 1.0;
/// let d = plan_detour(&DetourProblem::new(start, goal, limits), &DetourSettings::default(), |q| !wall(q), clear)
///     .unwrap();
/// let w = d.waypoints().unwrap();
/// assert_eq!((w[0], *w.last().unwrap()), (start, goal));
/// assert!(w.windows(2).all(|e| clear(&e[0], &e[1])));
/// ```
pub fn plan_detour<P, M>(
    problem: &DetourProblem,
    settings: &DetourSettings,
    mut clear_pose: P,
    clear_motion: M,
) -> Result<Detour>
where
    P: FnMut(&Joints) -> bool,
    M: FnMut(&Joints, &Joints) -> bool,
{
    settings.validate()?;
    problem.validate()?;
    let started = Instant::now();
    let mut search = Search {
        problem,
        step: settings.step,
        clear_motion,
        checks: 0,
    };
    let finish = |path, iterations, checks, raw| Detour {
        path,
        iterations,
        motion_checks: checks,
        raw_waypoints: raw,
        planning_seconds: started.elapsed().as_secs_f64(),
    };
    let inside = |q: &Joints| q.iter().zip(&problem.limits).all(|(v, l)| l.contains(*v));
    if !inside(&problem.start) || !inside(&problem.goal) {
        return Ok(finish(Err(NotFound::OutsideLimits), 0, 0, 0));
    }
    if !clear_pose(&problem.start) {
        return Ok(finish(Err(NotFound::StartBlocked), 0, 0, 0));
    }
    if !clear_pose(&problem.goal) {
        return Ok(finish(Err(NotFound::GoalBlocked), 0, 0, 0));
    }
    if search.check(&problem.start, &problem.goal) {
        return Ok(finish(Ok(vec![problem.start, problem.goal]), 0, search.checks, 2));
    }

    let bounds = problem.sampling_box();
    let mut rng = SplitMix64::new(settings.seed);
    // Tree `a` grows towards the sample, tree `b` connects to it; they swap every iteration.
    let mut from_start = Tree::new(problem.start);
    let mut from_goal = Tree::new(problem.goal);
    let mut start_side_grows = true;
    for iteration in 1..=settings.max_iterations {
        if let Some(ms) = settings.budget_ms {
            if started.elapsed().as_secs_f64() * 1e3 > ms {
                return Ok(finish(Err(NotFound::Budget), iteration - 1, search.checks, 0));
            }
        }
        let sample: Joints = std::array::from_fn(|j| rng.uniform(bounds[j].0, bounds[j].1));
        let (grow, other) = if start_side_grows {
            (&mut from_start, &mut from_goal)
        } else {
            (&mut from_goal, &mut from_start)
        };
        let new = match search.extend(grow, &sample) {
            Extend::Trapped => None,
            Extend::Advanced(i) | Extend::Reached(i) => Some(i),
        };
        if let Some(i) = new {
            let q = grow.nodes[i];
            if let Extend::Reached(j) = search.connect(other, &q) {
                let (si, gi) = if start_side_grows { (i, j) } else { (j, i) };
                let mut path = from_start.branch(si);
                let mut back = from_goal.branch(gi);
                back.reverse();
                // The meeting node is in both branches.
                path.extend(back.into_iter().skip(1));
                let raw = path.len();
                let path = shortcut(path, settings, &mut rng, &mut search);
                return Ok(finish(Ok(path), iteration, search.checks, raw));
            }
        }
        start_side_grows = !start_side_grows;
    }
    Ok(finish(
        Err(NotFound::Iterations),
        settings.max_iterations,
        search.checks,
        0,
    ))
}

/// Shortens a clear polyline: seeded random shortcuts, then a greedy pass from the start. Only
/// edges the motion check accepts replace the ones they skip.
fn shortcut<M: FnMut(&Joints, &Joints) -> bool>(
    mut path: Vec<Joints>,
    settings: &DetourSettings,
    rng: &mut SplitMix64,
    search: &mut Search<'_, M>,
) -> Vec<Joints> {
    for _ in 0..settings.shortcut_attempts {
        if path.len() <= 2 {
            break;
        }
        let i = rng.below(path.len());
        let j = rng.below(path.len());
        let (i, j) = (i.min(j), i.max(j));
        if j < i + 2 {
            continue;
        }
        if search.check(&path[i], &path[j]) {
            path.drain(i + 1..j);
        }
    }
    // Greedy: from each kept waypoint, the furthest later waypoint reachable directly.
    let mut out = vec![path[0]];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut next = i + 1;
        for j in (i + 2..path.len()).rev() {
            if search.check(&path[i], &path[j]) {
                next = j;
                break;
            }
        }
        out.push(path[next]);
        i = next;
    }
    out
}

/// [`plan_detour`] with a collision checker: a joint vector is clear when
/// [`Checker::is_clear`] says so, and every edge of the returned path is certified clear by
/// [`Checker::certify_straight`] (the continuous certificate: clear between the ends too, not only
/// at them).
///
/// Certificates of long motions cost far more than pose checks, so the search is lazy: it first
/// runs with a discrete edge check (poses every [`crate::tol::DETOUR_PROBE_STEP`] radians of the
/// largest joint travel), then certifies the edges of the path it found. An edge the certificate
/// refuses (the probes stepped over a thin obstacle) is searched again between its own two ends
/// with the certificate on every edge, and the piece found is spliced in; only when such a piece
/// is not found does the whole search run again with the certificate on every edge. The answer
/// is certified either way and deterministic for a seed (each search is bounded by the budget on
/// its own).
///
/// # Errors
/// Those of [`plan_detour`] (settings or problem out of their domain).
///
/// # Complexity
/// That of [`plan_detour`] with `O(travel / DETOUR_PROBE_STEP)` pose checks per motion check,
/// plus one certificate per edge of the path found, a short certified search per refused edge,
/// and at worst the whole search again with certificates.
///
/// # Example
/// ```
/// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
/// use ikpath::detour::{plan_detour_checked, DetourProblem, DetourSettings};
/// let robot = Robot::preset("kuka-kr6-r700-sixx").unwrap();
/// let c = Checker::new(&RobotGeometry::approximate(&robot), &Scene::empty()).unwrap();
/// let a = [0.0, -1.0, 1.4, 0.0, 0.8, 0.0];
/// let mut b = a;
/// b[0] = 1.0;
/// let problem = DetourProblem::new(a, b, *robot.limits());
/// let d = plan_detour_checked(&problem, &DetourSettings::default(), &c).unwrap();
/// assert_eq!(d.waypoints().unwrap(), &[a, b]); // the direct motion is clear
/// ```
pub fn plan_detour_checked(problem: &DetourProblem, settings: &DetourSettings, checker: &Checker) -> Result<Detour> {
    let probes_clear = |a: &Joints, b: &Joints| {
        let travel = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        let n = (travel / crate::tol::DETOUR_PROBE_STEP).ceil().max(1.0) as usize;
        (1..n).all(|k| {
            let s = k as f64 / n as f64;
            checker.is_clear(&std::array::from_fn(|j| a[j] + s * (b[j] - a[j])))
        })
    };
    let certified = |a: &Joints, b: &Joints| checker.certify_straight(a, b).is_clear();
    let mut lazy = plan_detour(problem, settings, |q| checker.is_clear(q), probes_clear)?;
    let Ok(path) = &lazy.path else {
        return Ok(lazy);
    };
    // each edge the certificate refuses is searched again between its own ends (clear poses,
    // near each other) with the certificate on every edge, and the pieces are spliced in; where
    // a piece is not found, the whole search runs again with certificates
    let certified_search = |p: &DetourProblem| {
        plan_detour(
            p,
            settings,
            |q| checker.is_clear(q),
            |a, b| probes_clear(a, b) && certified(a, b),
        )
    };
    let path = path.clone();
    let mut spliced = vec![path[0]];
    for e in path.windows(2) {
        lazy.motion_checks += 1;
        if certified(&e[0], &e[1]) {
            spliced.push(e[1]);
            continue;
        }
        let piece = certified_search(&DetourProblem {
            start: e[0],
            goal: e[1],
            ..*problem
        })?;
        lazy.add_effort(&piece);
        let Ok(w) = &piece.path else {
            let mut full = certified_search(problem)?;
            full.add_effort(&lazy);
            return Ok(full);
        };
        spliced.extend_from_slice(&w[1..]);
    }
    lazy.path = Ok(spliced);
    Ok(lazy)
}

/// The length of a polyline in the problem's weighted metric.
///
/// # Example
/// ```
/// use ikpath::detour::{path_length, DetourProblem};
/// use ikpath::robot::JointLimit;
/// let p = DetourProblem::new([0.0; 6], [0.0; 6], [JointLimit::NONE; 6]);
/// let mut a = [0.0; 6];
/// a[0] = 3.0;
/// assert_eq!(path_length(&p, &[[0.0; 6], a, [0.0; 6]]), 6.0);
/// ```
pub fn path_length(problem: &DetourProblem, path: &[Joints]) -> f64 {
    path.windows(2).map(|w| problem.distance(&w[0], &w[1])).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits() -> [JointLimit; 6] {
        [JointLimit { min: -2.0, max: 2.0 }; 6]
    }

    /// A joint-space wall at `|q1| < 0.1` with an opening of `q2 in gap` (other joints free).
    fn wall(gap: (f64, f64)) -> impl Fn(&Joints) -> bool + Copy {
        move |q: &Joints| q[0].abs() < 0.1 && !(gap.0..=gap.1).contains(&q[1])
    }

    /// A motion check exact for the wall: the straight segment meets the slab `|q1| < 0.1` on an
    /// interval of `s`, where `q2` must stay inside the gap (it is linear, so its ends decide).
    fn exact_clear(gap: (f64, f64)) -> impl Fn(&Joints, &Joints) -> bool + Copy {
        move |a: &Joints, b: &Joints| {
            let (a0, b0) = (a[0], b[0]);
            let d = b0 - a0;
            let (s0, s1) = if d.abs() < 1e-300 {
                if a0.abs() < 0.1 {
                    (0.0, 1.0)
                } else {
                    return true;
                }
            } else {
                let t1 = (-0.1 - a0) / d;
                let t2 = (0.1 - a0) / d;
                (t1.min(t2).max(0.0), t1.max(t2).min(1.0))
            };
            if s0 >= s1 {
                return true;
            }
            let q2 = |s: f64| a[1] + s * (b[1] - a[1]);
            (gap.0..=gap.1).contains(&q2(s0)) && (gap.0..=gap.1).contains(&q2(s1))
        }
    }

    fn ends() -> (Joints, Joints) {
        let mut s = [0.0; 6];
        s[0] = -1.0;
        s[1] = -1.0;
        let mut g = [0.0; 6];
        g[0] = 1.0;
        g[1] = -1.0;
        (s, g)
    }

    #[test]
    fn finds_the_gap_and_every_edge_is_clear() {
        let gap = (0.9, 1.1);
        let (s, g) = ends();
        for seed in 1..=20 {
            let settings = DetourSettings {
                seed,
                budget_ms: None,
                ..Default::default()
            };
            let d = plan_detour(
                &DetourProblem::new(s, g, limits()),
                &settings,
                |q| !wall(gap)(q),
                exact_clear(gap),
            )
            .unwrap();
            let w = d.waypoints().unwrap_or_else(|| panic!("seed {seed}: {:?}", d.path));
            assert_eq!((w[0], w[w.len() - 1]), (s, g));
            assert!(w.len() >= 3, "the direct motion crosses the wall");
            for e in w.windows(2) {
                assert!(exact_clear(gap)(&e[0], &e[1]));
                // And densely re-sampled, by the pose test alone.
                for k in 0..=1000 {
                    let t = k as f64 / 1000.0;
                    let q: Joints = std::array::from_fn(|j| e[0][j] + t * (e[1][j] - e[0][j]));
                    assert!(!wall(gap)(&q), "seed {seed}: waypoint edge hits the wall at {q:?}");
                    assert!(q.iter().zip(&limits()).all(|(v, l)| l.contains(*v)));
                }
            }
        }
    }

    #[test]
    fn deterministic_for_a_seed() {
        let gap = (0.9, 1.1);
        let (s, g) = ends();
        let settings = DetourSettings {
            seed: 42,
            budget_ms: None,
            ..Default::default()
        };
        let p = DetourProblem::new(s, g, limits());
        let a = plan_detour(&p, &settings, |q| !wall(gap)(q), exact_clear(gap)).unwrap();
        let b = plan_detour(&p, &settings, |q| !wall(gap)(q), exact_clear(gap)).unwrap();
        assert_eq!(a.path, b.path);
        assert_eq!((a.iterations, a.motion_checks), (b.iterations, b.motion_checks));
        let other = DetourSettings { seed: 43, ..settings };
        let c = plan_detour(&p, &other, |q| !wall(gap)(q), exact_clear(gap)).unwrap();
        assert!(c.waypoints().is_some());
    }

    #[test]
    fn a_closed_wall_is_never_crossed() {
        // No gap at all (the gap lies outside the limits): no path may be claimed.
        let gap = (5.0, 6.0);
        let (s, g) = ends();
        let settings = DetourSettings {
            max_iterations: 1500,
            budget_ms: None,
            ..Default::default()
        };
        let d = plan_detour(
            &DetourProblem::new(s, g, limits()),
            &settings,
            |q| !wall(gap)(q),
            exact_clear(gap),
        )
        .unwrap();
        assert_eq!(d.path, Err(NotFound::Iterations));
        assert_eq!(d.iterations, 1500);
    }

    #[test]
    fn blocked_ends_are_named() {
        let gap = (0.9, 1.1);
        let (s, g) = ends();
        let mut inside = s;
        inside[0] = 0.0;
        let p = DetourProblem::new(inside, g, limits());
        let d = plan_detour(&p, &DetourSettings::default(), |q| !wall(gap)(q), exact_clear(gap)).unwrap();
        assert_eq!(d.path, Err(NotFound::StartBlocked));
        let p = DetourProblem::new(s, inside, limits());
        let d = plan_detour(&p, &DetourSettings::default(), |q| !wall(gap)(q), exact_clear(gap)).unwrap();
        assert_eq!(d.path, Err(NotFound::GoalBlocked));
        let mut far = g;
        far[2] = 3.0;
        let p = DetourProblem::new(s, far, limits());
        let d = plan_detour(&p, &DetourSettings::default(), |_| true, |_, _| true).unwrap();
        assert_eq!(d.path, Err(NotFound::OutsideLimits));
    }

    #[test]
    fn a_clear_direct_motion_is_returned_after_one_check() {
        let (s, g) = ends();
        let d = plan_detour(
            &DetourProblem::new(s, g, limits()),
            &DetourSettings::default(),
            |_| true,
            |_, _| true,
        )
        .unwrap();
        assert_eq!(d.path, Ok(vec![s, g]));
        assert_eq!(d.motion_checks, 1);
    }

    #[test]
    fn found_paths_respect_the_length_bound() {
        let gap = (0.9, 1.1);
        let (s, g) = ends();
        let p = DetourProblem::new(s, g, limits());
        // Any path passes the slab inside the gap, at some (x, y >= 0.9): by the triangle
        // inequality it is at least sqrt(2^2 + (2 (0.9 + 1))^2) long.
        let lower = (4.0f64 + (2.0f64 * 1.9).powi(2)).sqrt();
        for seed in 1..=10 {
            let settings = DetourSettings {
                seed,
                budget_ms: None,
                ..Default::default()
            };
            let d = plan_detour(&p, &settings, |q| !wall(gap)(q), exact_clear(gap)).unwrap();
            let l = path_length(&p, d.waypoints().unwrap());
            assert!(l >= lower - 1e-9, "seed {seed}: {l} below the bound {lower}");
            assert!(d.raw_waypoints >= d.waypoints().unwrap().len());
        }
    }

    #[test]
    fn shortcutting_never_lengthens_and_keeps_edges_clear() {
        let gap = (0.9, 1.1);
        let (s, g) = ends();
        let p = DetourProblem::new(s, g, limits());
        // A clear zig-zag around the wall's opening: up the left side, through the gap, down.
        let corners = [s, [-1.0, 1.0, 0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0, 0.0, 0.0], g];
        let mut rng = SplitMix64::new(5);
        let mut path = vec![s];
        for c in corners.windows(2) {
            for k in 1..=10 {
                let t = k as f64 / 10.0;
                let mut q: Joints = std::array::from_fn(|j| c[0][j] + t * (c[1][j] - c[0][j]));
                if k < 10 {
                    q[2] += rng.uniform(-0.2, 0.2);
                }
                path.push(q);
            }
        }
        let clear = exact_clear(gap);
        assert!(path.windows(2).all(|e| clear(&e[0], &e[1])));
        for attempts in [0, 5, 60] {
            let settings = DetourSettings {
                shortcut_attempts: attempts,
                ..Default::default()
            };
            let mut search = Search {
                problem: &p,
                step: settings.step,
                clear_motion: clear,
                checks: 0,
            };
            let mut rng = SplitMix64::new(9);
            let out = shortcut(path.clone(), &settings, &mut rng, &mut search);
            assert_eq!((out[0], out[out.len() - 1]), (s, g));
            assert!(out.windows(2).all(|e| clear(&e[0], &e[1])));
            assert!(path_length(&p, &out) <= path_length(&p, &path) + 1e-12);
            assert!(out.len() < path.len());
        }
    }

    #[test]
    fn bad_settings_are_refused() {
        let (s, g) = ends();
        let p = DetourProblem::new(s, g, limits());
        for bad in [
            DetourSettings {
                step: 0.0,
                ..Default::default()
            },
            DetourSettings {
                step: f64::NAN,
                ..Default::default()
            },
            DetourSettings {
                max_iterations: 0,
                ..Default::default()
            },
            DetourSettings {
                budget_ms: Some(-1.0),
                ..Default::default()
            },
        ] {
            let e = plan_detour(&p, &bad, |_| true, |_, _| true).unwrap_err();
            assert!(e.to_string().starts_with("invalid setting detour"), "{e}");
        }
        let mut nan = s;
        nan[3] = f64::NAN;
        assert!(plan_detour(
            &DetourProblem::new(nan, g, limits()),
            &DetourSettings::default(),
            |_| true,
            |_, _| true
        )
        .is_err());
    }
}
