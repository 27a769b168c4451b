//! The paper's pair-priority rule (Section 4, Steps 1-4 and its Algorithm box; docs/conventions.md section 5).
//!
//! The paper states the rule in four sentences and an 18-line pseudo-code; it leaves several
//! choices open. Each reading ikpath takes is documented on the item that implements it:
//! - the **pairs** with 8 candidates: [`Pair`];
//! - **Step 2 counting** (what "the longest segments" means, and ties): `priority_pair` below;
//! - **Step 3** ("switching points at the beginning and end of the determined segment", "reaches
//!   furthest", fill from the other pair, tie-breaks): `step3` below;
//! - **Step 4** (which "adjustment" reduces transitions, merge order): `step4` below.
//!
//! Each stage's result is public through [`Paper::trace`] ([`PaperTrace`]); the stages themselves
//! are internal.
//!
//! # On the paper's Table 5 data
//! Runs 1: `[532, 1000]`, 2: `[1, 457]`, 3: `[389, 873]`, 4: `[168, 436]` (n = 1000). Step 2: the
//! front pair covers 457 + 469 = 926 points, the rear pair 706 (168..=873); the paper writes 925
//! and 705, one less each (it seems to count `last - first` per segment), and picks the front pair,
//! as we do. Step 3: configuration 2 on `[1, 457]`; points 458..=531 are covered by neither front
//! member and are filled from the rear pair with 3 (its run reaches 873, 4's only 436); from 532,
//! configuration 1 (a front member) is available again and takes over to the end. Step 4 changes
//! nothing (3's block `[458, 531]` is covered by neither 2 nor 1; 1's block is not covered by 3
//! beyond 873). Result: 2 -> 3 -> 1 with 2 transitions, the paper's answer. Our switches, stated as
//! the first point of the new block (the `at` of docs/conventions.md section 7), are at **458** (2 -> 3) and **532**
//! (3 -> 1). The paper says it "transitions to configuration 3 at the 457th point" and "to
//! configuration 1 at the 532nd point": its 457 is the last point of configuration 2's segment
//! (the transition happens between 457 and 458), its 532 the first point of configuration 1's; so
//! both boundaries coincide with ours, named from different sides.

use crate::candidates::{Availability, Run};
use crate::error::Result;
use crate::kinematics::{Branch, Shoulder};
use crate::plan::{Problem, Strategy};

/// The paper's pair-priority rule. Labels only: it never looks at joint values (so it behaves the
/// same on computed and published availability) and ignores [`crate::plan::Criterion`]; it
/// minimises nothing, it follows Steps 1-4. Within a label, `2pi` copies are picked by
/// the rule of [`crate::baselines`] (nearest continuation).
///
/// # Example
/// ```
/// let a = ikpath::candidates::Availability::read_json(concat!(env!("CARGO_MANIFEST_DIR"), "/baselines/data/table5.json")).unwrap();
/// let p = ikpath::plan::plan(&ikpath::baselines::Paper::default(), &ikpath::plan::Problem::new(&a, &Default::default())).unwrap();
/// assert_eq!(p.metrics.label_switches, 2);
/// assert_eq!(p.metrics.switches.iter().map(|s| s.at).collect::<Vec<_>>(), vec![458, 532]);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Paper {}

/// A configuration pair of Step 2.
///
/// Reading (8 candidates): the paper's pairs are front {1, 2} and rear {3, 4}, i.e. grouped by
/// shoulder. With all eight branches the wrist-flipped partners join their shoulder's pair: front
/// {1, 2, 1f, 2f}, rear {3, 4, 3f, 4f}. Each branch stays its own label (1 -> 1f is a label
/// switch).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Pair {
    /// Front shoulder: configurations 1, 2 (and 1f, 2f).
    Front,
    /// Rear shoulder: configurations 3, 4 (and 3f, 4f).
    Rear,
}

impl Pair {
    /// Whether `b` belongs to this pair.
    pub fn contains(self, b: Branch) -> bool {
        matches!(
            (self, b.shoulder()),
            (Pair::Front, Shoulder::Front) | (Pair::Rear, Shoulder::Rear)
        )
    }

    /// The other pair.
    pub fn other(self) -> Pair {
        match self {
            Pair::Front => Pair::Rear,
            Pair::Rear => Pair::Front,
        }
    }
}

/// Every stage's result, named after the paper's steps, so a test or a report can say which
/// stage did what.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperTrace {
    /// Step 1: runs of availability per label.
    pub runs: std::collections::BTreeMap<Branch, Vec<Run>>,
    /// Step 2: points covered by the front pair and by the rear pair.
    pub coverage: (usize, usize),
    /// Step 2: the priority pair.
    pub priority: Pair,
    /// Step 3: the label per point (0-based index; `None` = no candidate at all).
    pub step3: Vec<Option<Branch>>,
    /// Step 4: the label per point after the merges.
    pub step4: Vec<Option<Branch>>,
}

/// Step 2: the priority pair and the coverage of (front, rear).
///
/// Reading: "the pair with the longest segments" is the pair covering **more points**, a point
/// counting once when either member (any member, with 8 candidates) is available there. Tie: front
/// (the paper calls configuration 1 the primary one). The paper's own numbers (925 vs 705 on Table
/// 5) are coverage counts, which is why this reading is taken. The other reading, "the pair owning
/// the single longest segment", would pick the *rear* pair on Table 5 (3's run has 485 points, 1's
/// 469), contradicting the paper's choice.
///
/// # Complexity
/// `O(n * k)` for `k` candidates per point.
pub(crate) fn priority_pair(a: &Availability) -> (Pair, (usize, usize)) {
    let count = |pair: Pair| {
        a.points()
            .iter()
            .filter(|p| p.iter().any(|c| pair.contains(c.branch)))
            .count()
    };
    let (front, rear) = (count(Pair::Front), count(Pair::Rear));
    (if rear > front { Pair::Rear } else { Pair::Front }, (front, rear))
}

/// For each label, per point, the last point (0-based) of the run containing it.
fn reaches(a: &Availability) -> Vec<(Branch, Vec<Option<usize>>)> {
    a.set()
        .branches()
        .iter()
        .map(|&b| {
            let mask = a.mask(b);
            let mut reach = vec![None; mask.len()];
            let mut end = None;
            for i in (0..mask.len()).rev() {
                if mask[i] {
                    end = end.or(Some(i));
                } else {
                    end = None;
                }
                reach[i] = end;
            }
            (b, reach)
        })
        .collect()
}

/// Step 3: the label per point.
///
/// Reading ("create the path plan using the priority pair, with switching points at the beginning
/// and end of the determined segment of the preferred configurations; empty path segments are
/// filled with the matching configuration from the remaining pair"), walking the points in order:
/// - where some priority-pair member is available, the plan uses the priority pair: it keeps the
///   current label if that is a priority member available here, else switches to the available
///   priority member whose run from here **reaches furthest** (the largest last point of the run
///   containing this point);
/// - points no priority member covers (the "empty path segments") are filled from the other pair
///   in the same way (keep the current label while it is an available member of the other pair,
///   else its member reaching furthest). The fill ends where the priority pair becomes available
///   again: that is the "end of the determined segment" switching point (on Table 5, 3 -> 1 at 532
///   rather than at 874 where 3's run ends);
/// - points with no candidate at all are left uncovered (`None`), and the walk restarts after them;
/// - ties in reach go to the lower branch index (order 1, 2, 3, 4, 1f, 2f, 3f, 4f).
///
/// # Complexity
/// `O(n * k)`.
pub(crate) fn step3(a: &Availability, priority: Pair) -> Vec<Option<Branch>> {
    let reach = reaches(a);
    let mut out = Vec::with_capacity(a.len());
    let mut current: Option<Branch> = None;
    for i in 0..a.len() {
        let avail = |b: Branch| reach.iter().any(|(l, r)| *l == b && r[i].is_some());
        let pick = |pair: Pair| -> Option<Branch> {
            if let Some(c) = current {
                if pair.contains(c) && avail(c) {
                    return Some(c);
                }
            }
            let mut best: Option<(Branch, usize)> = None;
            for (b, r) in &reach {
                if let (true, Some(end)) = (pair.contains(*b), r[i]) {
                    if best.map_or(true, |(_, e)| end > e) {
                        best = Some((*b, end));
                    }
                }
            }
            best.map(|(b, _)| b)
        };
        current = pick(priority).or_else(|| pick(priority.other()));
        out.push(current);
    }
    out
}

/// Maximal runs of one label (0-based inclusive index ranges), broken by uncovered points.
fn blocks(labels: &[Option<Branch>]) -> Vec<(Branch, usize, usize)> {
    let mut out: Vec<(Branch, usize, usize)> = Vec::new();
    for (i, l) in labels.iter().enumerate() {
        let Some(l) = *l else { continue };
        match out.last_mut() {
            Some((b, _, last)) if *b == l && *last + 1 == i => *last = i,
            _ => out.push((l, i, i)),
        }
    }
    out
}

/// Step 4: merges that reduce the number of transitions, repeated until nothing changes.
///
/// Reading ("adjust the path plan to reduce the number of configuration transitions"; the
/// Algorithm box's "while criteria is not minimum: update sw_points_temp"): a block whose whole
/// extent is also covered by an **adjacent** block's label (available at every point of the block)
/// takes that label, which removes at least one transition. Blocks separated by an uncovered point
/// are not adjacent. The first such block from the start of the path is merged first, and its
/// previous (left) neighbour is preferred over its next one; then the blocks are recomputed and the
/// scan restarts. Every merge removes a block, so this ends after fewer merges than there are
/// blocks. It is a local rule: it does not promise the minimum number of transitions (the exact
/// planner does).
///
/// # Complexity
/// `O(B^2 * n)` in the worst case for `B` blocks from Step 3.
pub(crate) fn step4(a: &Availability, mut labels: Vec<Option<Branch>>) -> Vec<Option<Branch>> {
    let masks: Vec<(Branch, Vec<bool>)> = a.set().branches().iter().map(|&b| (b, a.mask(b))).collect();
    let covers =
        |l: Branch, first: usize, last: usize| masks.iter().any(|(b, m)| *b == l && m[first..=last].iter().all(|&x| x));
    loop {
        let bs = blocks(&labels);
        let mut merged = false;
        for k in 0..bs.len() {
            let (_, first, last) = bs[k];
            let left = (k > 0 && bs[k - 1].2 + 1 == first).then(|| bs[k - 1].0);
            let right = (k + 1 < bs.len() && bs[k + 1].1 == last + 1).then(|| bs[k + 1].0);
            let target = [left, right].into_iter().flatten().find(|&l| covers(l, first, last));
            if let Some(l) = target {
                for x in &mut labels[first..=last] {
                    *x = Some(l);
                }
                merged = true;
                break;
            }
        }
        if !merged {
            return labels;
        }
    }
}

impl Paper {
    /// Runs Steps 1-4 and returns every stage's result.
    ///
    /// # Example
    /// ```
    /// use ikpath::baselines::{Pair, Paper};
    /// let t = Paper::default().trace(&ikpath::candidates::Availability::read_json(concat!(env!("CARGO_MANIFEST_DIR"), "/baselines/data/table5.json")).unwrap());
    /// assert_eq!(t.priority, Pair::Front);
    /// assert_eq!(t.coverage, (926, 706));
    /// ```
    pub fn trace(&self, a: &Availability) -> PaperTrace {
        let runs = a.runs();
        let (priority, coverage) = priority_pair(a);
        let s3 = step3(a, priority);
        let s4 = step4(a, s3.clone());
        PaperTrace {
            runs,
            coverage,
            priority,
            step3: s3,
            step4: s4,
        }
    }
}

impl Strategy for Paper {
    fn name(&self) -> String {
        "paper".into()
    }

    fn choose(&self, problem: &Problem<'_>) -> Result<Vec<Option<usize>>> {
        let a = problem.availability;
        let t = self.trace(a);
        Ok(super::pick::indices_for_labels(a.points(), &t.step4, problem.settings))
    }
}
