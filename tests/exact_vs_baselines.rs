//! The exact planner's primary cost is never above any baseline's: on random
//! availability tables and on random smooth paths from the seeded generator.
//!
//! A baseline that leaves coverable points uncovered (`fixed` does, by design) solves a smaller
//! problem: pairs touching an uncovered point cost nothing, so its count is not comparable. For
//! those the test checks only that its uncovered runs contain the unavoidable ones; `paper` and
//! `nearest` cover every coverable point and are always compared.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`).

use std::collections::BTreeMap;

use ikpath::baselines::{Fixed, Nearest, Paper};
use ikpath::candidates::{Availability, CandidateSet, Run};
use ikpath::kinematics::Branch;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::plan::Timing;
use ikpath::plan::{plan, Criterion, Exact, Metrics, PlanSettings, Problem, Strategy as PlanStrategy};
use ikpath::robot::{LimitSet, Robot};
use proptest::prelude::*;

mod common;
use common::{cert, runner};

/// Relative tolerance between two summation orders of one travel total.
const SUM_ORDER: f64 = 1e-9;

/// The baselines, and whether each is expected to cover every coverable point. `nearest` needs
/// joint values, so it runs only where the availability has them.
fn baselines(with_joints: bool) -> Vec<(Box<dyn PlanStrategy>, bool)> {
    let mut v: Vec<(Box<dyn PlanStrategy>, bool)> =
        vec![(Box::new(Paper::default()), true), (Box::new(Fixed::default()), false)];
    if with_joints {
        v.push((Box::new(Nearest::default()), true));
    }
    v
}

fn primary_of(m: &Metrics, criterion: Criterion) -> f64 {
    m.primary_count(criterion) as f64
}

fn never_worse(problem: &Problem<'_>) -> Result<(), TestCaseError> {
    let exact = Exact::default().solve(problem).unwrap();
    let unavoidable = problem.availability.uncovered();
    let criterion = problem.settings.criterion;
    for (b, covers) in baselines(problem.availability.has_joints()) {
        let p = plan(b.as_ref(), problem).unwrap();
        let left: Vec<usize> = p.metrics.uncovered.iter().flat_map(|r| r.first..=r.last).collect();
        for r in &unavoidable {
            prop_assert!(
                (r.first..=r.last).all(|i| left.contains(&i)),
                "{} covers an uncoverable point",
                p.strategy
            );
        }
        if p.metrics.uncovered != unavoidable {
            prop_assert!(
                !covers,
                "{} left coverable points uncovered: {:?}",
                p.strategy,
                p.metrics.uncovered
            );
            continue;
        }
        let base = primary_of(&p.metrics, criterion);
        prop_assert!(
            cert(&exact).cost.primary <= base,
            "exact {} > {} {}",
            cert(&exact).cost.primary,
            p.strategy,
            base
        );
        if cert(&exact).cost.primary == base {
            if let Some(t) = p.metrics.joint_travel {
                prop_assert!(
                    cert(&exact).cost.secondary <= t * (1.0 + SUM_ORDER) + SUM_ORDER,
                    "{}: travel",
                    p.strategy
                );
            }
        }
    }
    Ok(())
}

/// Random published-style availability: per label a few random runs over n points (no joints).
fn run_table() -> impl Strategy<Value = (Availability, Criterion)> {
    (2usize..300, any::<bool>(), any::<bool>())
        .prop_flat_map(|(n, all8, label)| {
            let set = if all8 { CandidateSet::All8 } else { CandidateSet::Paper4 };
            let run = (1..=n, 0..n).prop_map(move |(f, len)| Run {
                first: f,
                last: (f + len / 3).min(n),
            });
            let runs = prop::collection::vec(prop::collection::vec(run, 0..5), set.size());
            let criterion = if label {
                Criterion::Label
            } else {
                Criterion::Reconfiguration
            };
            (Just(n), Just(set), runs, Just(criterion))
        })
        .prop_map(|(n, set, runs, criterion)| {
            let table: BTreeMap<Branch, Vec<Run>> = set.branches().iter().copied().zip(runs).collect();
            (Availability::from_runs(set, n, &table).unwrap(), criterion)
        })
}

#[test]
fn never_worse_than_baselines_on_tables() {
    runner(2000)
        .run(&run_table(), |(a, criterion)| {
            let settings = PlanSettings {
                criterion,
                ..PlanSettings::default()
            };
            never_worse(&Problem::new(&a, &settings))
        })
        .unwrap();
}

#[test]
fn never_worse_than_baselines_on_random_paths() {
    let robot = Robot::akb_irv1();
    let limits = prop_oneof![Just(LimitSet::None), Just(LimitSet::Survey), Just(LimitSet::Table1)];
    let set = prop_oneof![Just(CandidateSet::Paper4), Just(CandidateSet::All8)];
    runner(300)
        .run(
            &(any::<u64>(), 2usize..200, limits, set, any::<bool>()),
            |(seed, n, limits, set, label)| {
                let path = random_path(
                    &robot,
                    &RandomPathSettings {
                        seed,
                        points: n,
                        ..RandomPathSettings::default()
                    },
                )
                .unwrap();
                let a = Availability::compute(&robot, &path, limits, set).unwrap();
                let criterion = if label {
                    Criterion::Label
                } else {
                    Criterion::Reconfiguration
                };
                let dt = Timing::default().time_step(&path).unwrap();
                let settings = PlanSettings::for_robot(&robot, limits, criterion, Some(dt)).unwrap();
                never_worse(&Problem::new(&a, &settings))
            },
        )
        .unwrap();
}
