//! Within one label, which candidate a baseline takes: the nearest continuation of the previous
//! choice (least weighted joint travel), else the one closest to the path's own orientation (least
//! `|tool angle|`), the first in order on ties.

use crate::candidates::Candidate;
use crate::kinematics::Branch;
use crate::plan::PlanSettings;

/// Index of the candidate of `label` in `here` (one point's candidates) with least joint travel from
/// `prev`; without a previous choice or without joint values, the one with least `|tool angle|`;
/// the first in order on ties. `None` when `label` is not available here.
pub(crate) fn pick_in_label(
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
            _ => c.tool_angle.abs(),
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

#[cfg(test)]
mod tests {
    use super::*;

    fn b(l: &str) -> Branch {
        Branch::from_label(l).expect("a valid label")
    }

    #[test]
    fn pick_in_label_nearest_continuation_then_first() {
        let one = b("1");
        let here = [
            Candidate::new(one, [0.0; 6]),
            Candidate::new(one, [6.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
            Candidate::new(b("2"), [5.5, 0.0, 0.0, 0.0, 0.0, 0.0]),
        ];
        let prev = Candidate::new(one, [5.5, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let s = PlanSettings::default();
        assert_eq!(pick_in_label(&here, one, Some(&prev), &s), Some(1));
        assert_eq!(pick_in_label(&here, one, None, &s), Some(0));
        assert_eq!(pick_in_label(&here, b("3"), None, &s), None);
        // equal travel: the first in order
        let tie = [Candidate::new(one, [1.0; 6]), Candidate::new(one, [-1.0; 6])];
        assert_eq!(
            pick_in_label(&tie, one, Some(&Candidate::new(one, [0.0; 6])), &s),
            Some(0)
        );
    }

    #[test]
    fn pick_in_label_starts_nearest_the_paths_orientation() {
        let one = b("1");
        let at = |angle: f64| Candidate {
            branch: one,
            q: Some([angle; 6]),
            tool_angle: angle,
        };
        let here = [at(-0.5), at(0.2), at(-0.2), at(1.0)];
        assert_eq!(pick_in_label(&here, one, None, &PlanSettings::default()), Some(1));
    }
}
