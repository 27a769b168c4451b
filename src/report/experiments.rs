//! The paper's Experiments 1-4 among a run's results, as the summary and its notes read them: per
//! experiment its scenarios on the survey limits with all 8 branches (label and reconfiguration
//! criteria), and the rows of the summary table.

use super::facts::Facts;
use super::run::{Outcome, ScenarioResult, SingleResult, StrategyResult};
use super::scenario::PathSource;
use crate::candidates::CandidateSet;
use crate::plan::registry::StrategyKind;
use crate::plan::Criterion;
use crate::robot::{LimitSet, Robot};

/// One experiment of the summary: its scenarios (label criterion, reconfiguration criterion).
pub(super) struct Experiment<'a> {
    pub(super) number: u8,
    pub(super) points: usize,
    pub(super) label: Option<(&'a ScenarioResult, &'a SingleResult)>,
    pub(super) reconfiguration: Option<(&'a ScenarioResult, &'a SingleResult)>,
}

/// The rows of the summary: the strategies, with the exact planner once per criterion.
pub(super) const ROWS: [(&str, StrategyKind, Criterion); 6] = [
    ("paper", StrategyKind::Paper, Criterion::Label),
    ("exact (label)", StrategyKind::Exact, Criterion::Label),
    (
        "exact (reconfiguration)",
        StrategyKind::Exact,
        Criterion::Reconfiguration,
    ),
    ("exact (time)", StrategyKind::Exact, Criterion::Time),
    ("nearest", StrategyKind::Nearest, Criterion::Label),
    ("fixed", StrategyKind::Fixed, Criterion::Label),
];

/// Per experiment 1-4, the scenarios on the survey limits with all 8 branches, at the largest point
/// count present.
pub(super) fn experiments(results: &[ScenarioResult]) -> Vec<Experiment<'_>> {
    let mut out = Vec::new();
    for number in crate::path::experiments::NUMBERS {
        let of = |criterion: Criterion, points: Option<usize>| {
            results
                .iter()
                .filter_map(|r| match (&r.outcome, &r.scenario.source) {
                    (Outcome::Single(s), PathSource::Experiment { number: e, points: n })
                        if *e == number
                            && r.scenario.limits == LimitSet::Survey
                            && r.scenario.candidates == CandidateSet::All8
                            && r.scenario.criterion == criterion
                            && points.map_or(true, |p| p == *n) =>
                    {
                        Some((r, s.as_ref(), *n))
                    }
                    _ => None,
                })
                .max_by_key(|x| x.2)
        };
        let label = of(Criterion::Label, None);
        let points = label
            .map(|x| x.2)
            .or_else(|| of(Criterion::Reconfiguration, None).map(|x| x.2));
        let Some(points) = points else { continue };
        let reconfiguration = of(Criterion::Reconfiguration, Some(points));
        out.push(Experiment {
            number,
            points,
            label: label.filter(|x| x.2 == points).map(|x| (x.0, x.1)),
            reconfiguration: reconfiguration.map(|x| (x.0, x.1)),
        });
    }
    out
}

impl Experiment<'_> {
    /// The facts of one summary row, where its scenario ran and its strategy planned.
    pub(super) fn row(&self, kind: StrategyKind, criterion: Criterion) -> Option<Facts> {
        let (s, sr) = self.result(kind, criterion)?;
        Facts::of(s, sr)
    }

    /// The result of one summary row: the exact planner under the reconfiguration criterion from
    /// that scenario, under the time criterion the time plan run beside it, the others from the
    /// label scenario (else the reconfiguration one).
    pub(super) fn result(&self, kind: StrategyKind, criterion: Criterion) -> Option<(&SingleResult, &StrategyResult)> {
        let (_, s) = match (kind, criterion) {
            (StrategyKind::Exact, Criterion::Reconfiguration) => self.reconfiguration?,
            (StrategyKind::Exact, Criterion::Time) => {
                let (_, s) = self.reconfiguration.or(self.label)?;
                return Some((s, s.exact_time.as_ref()?));
            }
            _ => self.label.or(self.reconfiguration)?,
        };
        Some((s, s.strategies.iter().find(|x| x.strategy == kind)?))
    }

    pub(super) fn robot(&self) -> Option<&Robot> {
        self.label.or(self.reconfiguration).map(|(r, _)| &r.scenario.robot)
    }

    /// Points of the path no candidate covers.
    pub(super) fn uncoverable(&self) -> usize {
        self.label
            .or(self.reconfiguration)
            .map_or(0, |(_, s)| s.availability.uncovered().iter().map(|r| r.len()).sum())
    }

    pub(super) fn availability_points(&self) -> usize {
        self.label
            .or(self.reconfiguration)
            .map_or(0, |(_, s)| s.availability.len())
    }
}
