//! The library's planning API: `plan_path` in one call, the one `Plan` type every strategy returns
//! with its per-point accessors, and `compare`.
//!
//! - per point, the plan's label / joints / tool angle are those of the candidate it names, FK of
//!   the joints reproduces the pose the plan reaches, and `block(i)` is the block holding point i;
//! - `plan_path` equals the step-by-step route (availability, settings, strategy) it replaces;
//! - every strategy returns the same type; only the exact planner's carries a certificate, and the
//!   certificate's cost is what the metrics measure;
//! - `compare` marks as best exactly the plans with the lowest value among those covering the most
//!   points, and the exact plan is always among the best for its criterion;
//! - bad options are errors naming the field.

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::execute::strategy;
use ikpath::path::experiments::experiment;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::plan::{plan, Metric, Plan, PlanSettings, Problem, StrategyKind};
use ikpath::{
    execute::plan_path,
    kinematics::fk,
    plan::{compare, Criterion, PlanOptions},
    robot::{LimitSet, Robot},
};

mod common;
use common::cert;

fn all_plans(robot: &Robot, path: &ikpath::path::ToolPath, options: &PlanOptions) -> Vec<Plan> {
    StrategyKind::ALL
        .iter()
        .map(|&strategy| {
            plan_path(
                robot,
                path,
                &PlanOptions {
                    strategy,
                    ..options.clone()
                },
            )
            .unwrap()
        })
        .collect()
}

/// The accessors agree with the availability the plan was made on, and FK agrees with the path.
fn check_accessors(robot: &Robot, path: &ikpath::path::ToolPath, av: &Availability, p: &Plan) {
    assert_eq!(p.len(), path.len());
    for i in 0..p.len() {
        match p.point(i) {
            None => {
                assert_eq!(p.choice()[i], None);
                assert!(p.label(i).is_none() && p.joints(i).is_none() && p.block(i).is_none());
            }
            Some(pt) => {
                let c = &av.points()[i][pt.candidate];
                assert_eq!((pt.label, pt.joints, pt.tool_angle), (c.branch, c.q, c.tool_angle));
                assert_eq!(p.label(i), Some(c.branch));
                let b = p.block(i).expect("a covered point lies in a block");
                assert!(b.first <= i + 1 && i < b.last && b.label == c.branch);
                let q = p.joints(i).expect("computed availability has joints");
                let reached = p.pose(i, path).expect("covered");
                let (dp, dr) = fk(robot, &q).unwrap().distance(&reached);
                assert!(
                    dp < ikpath::tol::FK_POSITION && dr < ikpath::tol::FK_ROTATION,
                    "point {}: {dp} {dr}",
                    i + 1
                );
            }
        }
    }
    assert!(p.block(p.len()).is_none());
}

#[test]
fn plan_path_gives_labels_joints_and_metrics_for_every_strategy() {
    let robot = Robot::akb_irv1();
    for (n, limits) in [
        (1, LimitSet::Survey),
        (3, LimitSet::Survey),
        (4, LimitSet::None),
        (2, LimitSet::Survey),
    ] {
        let path = experiment(n, 80).unwrap();
        let options = PlanOptions {
            limits,
            ..PlanOptions::default()
        };
        let av = options.availability(&robot, &path).unwrap();
        for p in all_plans(&robot, &path, &options) {
            check_accessors(&robot, &path, &av, &p);
            assert_eq!(p.certificate.is_some(), p.strategy == "exact", "{}", p.strategy);
        }
    }
}

#[test]
fn plan_path_equals_the_step_by_step_route() {
    let robot = Robot::akb_irv1();
    for seed in 0..6 {
        let path = random_path(
            &robot,
            &RandomPathSettings {
                seed,
                points: 60,
                ..RandomPathSettings::default()
            },
        )
        .unwrap();
        for criterion in [Criterion::Label, Criterion::Reconfiguration, Criterion::Time] {
            // The strategy's own plan (under the time criterion the executed selection would replace
            // it: tests/time_selection.rs).
            let options = PlanOptions {
                criterion,
                limits: LimitSet::Survey,
                candidates: CandidateSet::All8,
                executed_selection: false,
                ..PlanOptions::default()
            };
            let av = Availability::compute(&robot, &path, options.limits, options.candidates).unwrap();
            let settings = PlanSettings::for_path(&robot, options.limits, criterion, &path, &options.timing).unwrap();
            for kind in StrategyKind::ALL {
                let one = plan_path(
                    &robot,
                    &path,
                    &PlanOptions {
                        strategy: kind,
                        ..options.clone()
                    },
                )
                .unwrap();
                let steps = plan(&*strategy(kind, &Default::default()), &Problem::new(&av, &settings)).unwrap();
                assert_eq!(one, steps, "seed {seed} {kind}");
            }
        }
    }
}

#[test]
fn the_certificate_is_what_the_metrics_measure() {
    let robot = Robot::akb_irv1();
    for n in 1..=4 {
        let path = experiment(n, 200).unwrap();
        for criterion in [Criterion::Label, Criterion::Reconfiguration] {
            let p = plan_path(
                &robot,
                &path,
                &PlanOptions {
                    criterion,
                    limits: LimitSet::Survey,
                    ..PlanOptions::default()
                },
            )
            .unwrap();
            let c = cert(&p);
            assert_eq!(c.cost.primary, p.metrics.primary_count(criterion) as f64);
            if p.metrics.feasible {
                let t = p.metrics.joint_travel.unwrap();
                assert!((c.cost.secondary - t).abs() <= 1e-9 * t.max(1.0));
            }
        }
    }
}

#[test]
fn compare_marks_the_best_plans() {
    let robot = Robot::akb_irv1();
    for seed in 0..8 {
        let path = random_path(
            &robot,
            &RandomPathSettings {
                seed,
                points: 80,
                ..RandomPathSettings::default()
            },
        )
        .unwrap();
        let plans = all_plans(
            &robot,
            &path,
            &PlanOptions {
                limits: LimitSet::Survey,
                ..PlanOptions::default()
            },
        );
        let table = compare(&plans);
        assert_eq!(table.rows.len(), plans.len());
        let fewest = plans.iter().map(|p| p.metrics.uncovered_points()).min().unwrap();
        for (row, p) in table.rows.iter().zip(&plans) {
            assert_eq!(row.strategy, p.strategy);
            assert_eq!(row.label_switches, p.metrics.label_switches);
            assert_eq!(row.reconfigurations, p.metrics.reconfigurations);
            assert_eq!(row.uncovered_points, p.metrics.uncovered_points());
        }
        let eligible: Vec<usize> = (0..plans.len())
            .filter(|&i| plans[i].metrics.uncovered_points() == fewest)
            .collect();
        let low = eligible
            .iter()
            .map(|&i| plans[i].metrics.reconfigurations.unwrap())
            .min()
            .unwrap();
        let want: Vec<usize> = eligible
            .iter()
            .copied()
            .filter(|&i| plans[i].metrics.reconfigurations == Some(low))
            .collect();
        assert_eq!(table.best_for(Metric::Reconfigurations), want.as_slice(), "seed {seed}");
        // The exact plan (index 1 in StrategyKind::ALL) covers every coverable point and minimises
        // reconfigurations: it is always among the best.
        assert_eq!(plans[1].strategy, "exact");
        assert!(table.best_for(Metric::UncoveredPoints).contains(&1));
        assert!(want.contains(&1), "seed {seed}: {table}");
        let text = table.to_string();
        assert_eq!(text.lines().count(), plans.len() + 2, "{text}");
    }
}

#[test]
fn compare_of_nothing_is_empty() {
    let t = compare(&[]);
    assert!(t.rows.is_empty());
    assert!(t.best.iter().all(|b| b.plans.is_empty()));
}

#[test]
fn bad_options_name_the_field() {
    let robot = Robot::akb_irv1();
    let path = experiment(1, 20).unwrap();
    let mut o = PlanOptions::default();
    o.weights[3] = -1.0;
    let e = plan_path(&robot, &path, &o).unwrap_err().to_string();
    assert!(e.contains("weights[3]"), "{e}");
    let o = PlanOptions {
        timing: ikpath::plan::Timing { tool_speed: 0.0 },
        ..PlanOptions::default()
    };
    let e = plan_path(&robot, &path, &o).unwrap_err().to_string();
    assert!(e.contains("tool_speed"), "{e}");
    let o = PlanOptions {
        tool_axis: Some(ikpath::path::ToolAxis {
            step_deg: -5.0,
            range_deg: None,
        }),
        ..PlanOptions::default()
    };
    let e = plan_path(&robot, &path, &o).unwrap_err().to_string();
    assert!(e.contains("tool_axis_free.step_deg"), "{e}");
    // The fixed baseline with a flipped label on the 4-candidate set is a malformed call.
    let o = PlanOptions {
        strategy: StrategyKind::Fixed,
        candidates: CandidateSet::Paper4,
        strategy_options: ikpath::plan::StrategyOptions {
            fixed: ikpath::kinematics::Branch::from_label("1f").unwrap(),
            home: [0.0; 6],
        },
        ..PlanOptions::default()
    };
    assert!(plan_path(&robot, &path, &o).is_err());
}
