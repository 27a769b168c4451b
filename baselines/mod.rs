//! Baseline selection strategies, each implementing [`crate::plan::Strategy`] so that every report
//! compares them with the exact planner by the same metrics ([`crate::plan::evaluate`]):
//!
//! - [`paper::Paper`]: the paper's pair-priority rule, Steps 1-4 (Section 4; docs/conventions.md section 5);
//! - [`fixed::Fixed`]: one configuration for the whole path (what an expert-trained cell does);
//! - [`nearest::Nearest`]: at each point the candidate nearest in joint space to the previous one
//!   (what a seeded-IK controller such as MoveIt's Cartesian planner does).
//!
//! The folder sits at the top level of the repository (the layout is fixed by the project), and is
//! compiled as the module `ikpath::baselines` of the library. `baselines/data/` holds the paper's
//! published data: its Table 5 availability runs (`table5.json`, readable with
//! [`crate::Availability::read_json`]) and its reported selected sequences (`paper_sequences.json`).
//!
//! Within one label, when several candidates (`2pi` copies) are available at a point, every baseline
//! picks deterministically: the one with least weighted joint travel
//! ([`crate::plan::PlanSettings::travel`]) from the previous point's choice, and the first in order
//! where there is no previous choice or no joint values ([`pick_in_label`]).

pub mod fixed;
pub mod nearest;
pub mod paper;

pub use fixed::Fixed;
pub use nearest::Nearest;
pub use paper::Paper;

use crate::candidates::Candidate;
use crate::kinematics::Branch;
use crate::plan::PlanSettings;

/// Index of the candidate of `label` in `here` (one point's candidates) with least joint travel from
/// `prev`; the first in order on ties, without a previous choice, or without joint values. `None`
/// when `label` is not available here.
///
/// # Complexity
/// `O(len(here))`.
///
/// # Example
/// ```
/// use ikpath::{baselines::pick_in_label, candidates::Candidate, kinematics::Branch, plan::PlanSettings};
/// let b = Branch::PAPER[0];
/// let here = [Candidate { branch: b, q: Some([0.0; 6]) }, Candidate { branch: b, q: Some([6.0, 0.0, 0.0, 0.0, 0.0, 0.0]) }];
/// let prev = Candidate { branch: b, q: Some([5.5, 0.0, 0.0, 0.0, 0.0, 0.0]) };
/// assert_eq!(pick_in_label(&here, b, Some(&prev), &PlanSettings::default()), Some(1));
/// assert_eq!(pick_in_label(&here, b, None, &PlanSettings::default()), Some(0));
/// ```
pub fn pick_in_label(
    here: &[Candidate],
    label: Branch,
    prev: Option<&Candidate>,
    settings: &PlanSettings,
) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (k, c) in here.iter().enumerate() {
        if c.branch != label {
            continue;
        }
        let cost = match (prev.and_then(|p| p.q), c.q) {
            (Some(a), Some(b)) => settings.travel(&a, &b),
            _ => 0.0,
        };
        if best.map_or(true, |(_, b)| cost < b) {
            best = Some((k, cost));
        }
    }
    best.map(|(k, _)| k)
}

/// Turns one label per point into candidate indices with [`pick_in_label`], walking forward.
pub(crate) fn indices_for_labels(
    points: &[Vec<Candidate>],
    labels: &[Option<Branch>],
    settings: &PlanSettings,
) -> Vec<Option<usize>> {
    let mut out = Vec::with_capacity(points.len());
    let mut prev: Option<&Candidate> = None;
    for (here, label) in points.iter().zip(labels) {
        let k = label.and_then(|l| pick_in_label(here, l, prev, settings));
        prev = k.map(|k| &here[k]);
        out.push(k);
    }
    out
}
