//! A free rotation about the tool z axis, end to end through the library:
//!
//! - sampling: `360 / step` angles over the whole turn, angle 0 among them, ranges respected;
//! - candidates: at every point the fixed-orientation candidates are a subset of the free ones, and
//!   every candidate's joints reach the path's pose turned by its angle (FK to 1e-9);
//! - exactness on the enlarged graph: the DP equals brute-force enumeration on small cases, and
//!   petgraph's Dijkstra bit for bit on larger ones;
//! - every strategy's plan: FK of its joints gives the path's position and tool z axis to 1e-9, and
//!   the rotation about z equals the plan's reported tool angle;
//! - the freedom is never worse: the exact optimum with the free axis is at most the fixed one's;
//! - the baselines get the same candidates and the exact plan is never worse than theirs.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`).

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::kinematics::Pose;
use ikpath::path::experiments::experiment;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::path::{angle_about_z, rotated, ToolAxis};
use ikpath::plan::LayeredGraph;
use ikpath::plan::{Cost, Exact, Plan, PlanSettings, Problem, StrategyKind};
use ikpath::{
    execute::plan_path,
    kinematics::fk,
    path::ToolPath,
    plan::{Criterion, PlanOptions},
    robot::{LimitSet, Robot},
};
use proptest::prelude::*;

mod common;
use common::{cert, runner};

fn axis(step_deg: f64, range_deg: Option<[f64; 2]>) -> ToolAxis {
    ToolAxis { step_deg, range_deg }
}

fn path(seed: u64, points: usize) -> ToolPath {
    random_path(
        &Robot::akb_irv1(),
        &RandomPathSettings {
            seed,
            points,
            ..RandomPathSettings::default()
        },
    )
    .unwrap()
}

/// Angle between two unit vectors, radians.
fn angle_between(a: nalgebra::Vector3<f64>, b: nalgebra::Vector3<f64>) -> f64 {
    a.cross(&b).norm().atan2(a.dot(&b))
}

/// Position error (m), tool z axis error (rad) and the rotation about z (rad) of `q` against `pose`.
fn reach(robot: &Robot, q: &[f64; 6], pose: &Pose) -> (f64, f64, f64) {
    let f = fk(robot, q).unwrap();
    let dp = (f.position - pose.position).norm();
    let dz = angle_between(
        f.rotation.matrix().column(2).into(),
        pose.rotation.matrix().column(2).into(),
    );
    (dp, dz, angle_about_z(pose, &f))
}

fn wrapped_gap(a: f64, b: f64) -> f64 {
    ikpath::robot::wrap(a - b).abs()
}

#[test]
fn sampling_counts_and_ranges() {
    for (step, n) in [(10.0, 36), (90.0, 4), (7.0, 51), (360.0, 1), (0.5, 720)] {
        let a = axis(step, None).samples().unwrap();
        assert_eq!(a.len(), n, "step {step}");
        assert!(a.contains(&0.0), "step {step}: angle 0 is sampled");
        assert!(a.windows(2).all(|w| w[0] < w[1]));
        assert!(a
            .iter()
            .all(|&x| x > -std::f64::consts::PI - 1e-12 && x <= std::f64::consts::PI + 1e-12));
    }
    let r = axis(15.0, Some([-45.0, 45.0])).samples().unwrap();
    assert_eq!(r.len(), 7);
    assert!((r[0] + 45f64.to_radians()).abs() < 1e-15 && (r[6] - 45f64.to_radians()).abs() < 1e-15);
    assert_eq!(
        axis(50.0, Some([10.0, 60.0])).samples().unwrap(),
        vec![50f64.to_radians()]
    );
    for bad in [
        axis(0.0, None),
        axis(-1.0, None),
        axis(f64::NAN, None),
        axis(400.0, None),
        axis(0.01, None),
        axis(10.0, Some([20.0, 10.0])),
        axis(10.0, Some([-200.0, 10.0])),
        axis(50.0, Some([10.0, 40.0])),
    ] {
        let e = bad.validate().unwrap_err().to_string();
        assert!(e.contains("tool_axis_free."), "{bad:?}: {e}");
    }
}

/// The cap on candidates per point counts every `2pi` copy a wide joint holds: joint 6 in
/// `[-6.5pi, 6.5pi]` holds 7 copies of every `|q6| <= pi/2` (the count once stopped at 5), so 20
/// tool-axis samples (8 x 20 x 7 = 1120 > 1024 candidates per point) are refused before any IK.
#[test]
fn the_cap_per_point_counts_every_copy_of_a_wide_joint() {
    use ikpath::robot::JointLimit;
    use ikpath::tol::MAX_CANDIDATES_PER_POINT;
    let akb = Robot::akb_irv1();
    let mut limits = *akb.limits();
    limits[5] = JointLimit {
        min: -6.5 * std::f64::consts::PI,
        max: 6.5 * std::f64::consts::PI,
    };
    let wide = Robot::new("wide", "test", *akb.dh().unwrap(), limits, Default::default()).unwrap();
    assert_eq!(limits[5].most_copies(), 7);
    let q = [0.1, 0.2, -0.3, 0.1, 0.5, 0.3];
    let mut q2 = q;
    q2[0] += 0.05;
    let path = ToolPath::new("two", vec![fk(&wide, &q).unwrap(), fk(&wide, &q2).unwrap()]).unwrap();
    // the count is attained: the branch of `q` has 7 candidates at the first point
    let av = Availability::compute_with(&wide, &path, LimitSet::Table1, CandidateSet::All8, None).unwrap();
    let first = &av.points()[0];
    let most = first
        .iter()
        .map(|c| first.iter().filter(|d| d.branch == c.branch).count())
        .max();
    assert_eq!(most, Some(7));
    let samples = axis(18.0, None);
    assert_eq!(samples.samples().unwrap().len(), 20);
    const { assert!(8 * 20 * 7 > MAX_CANDIDATES_PER_POINT && 8 * 20 * 5 <= MAX_CANDIDATES_PER_POINT) };
    let e = Availability::compute_with(&wide, &path, LimitSet::Table1, CandidateSet::All8, Some(&samples)).unwrap_err();
    assert!(e.to_string().contains("candidates per point = 1120"), "{e}");
}

#[test]
fn candidates_reach_the_turned_poses_and_contain_the_fixed_ones() {
    let robot = Robot::akb_irv1();
    for (seed, limits, set) in [
        (1, LimitSet::Survey, CandidateSet::All8),
        (2, LimitSet::None, CandidateSet::All8),
        (3, LimitSet::Table1, CandidateSet::Paper4),
    ] {
        let p = path(seed, 30);
        let t = axis(30.0, None);
        let fixed = Availability::compute(&robot, &p, limits, set).unwrap();
        let free = Availability::compute_with(&robot, &p, limits, set, Some(&t)).unwrap();
        let samples = t.samples().unwrap();
        for (i, (f, g)) in fixed.points().iter().zip(free.points()).enumerate() {
            assert!(f.iter().all(|c| g.contains(c)), "point {}", i + 1);
            assert!(g.len() <= set.size() * samples.len() * 3usize.pow(6));
            // Ordered by branch, then angle.
            assert!(g
                .windows(2)
                .all(|w| (w[0].branch, w[0].tool_angle) <= (w[1].branch, w[1].tool_angle)));
            for c in g {
                assert!(samples.contains(&c.tool_angle));
                let q = c.q.unwrap();
                assert!(robot.within_limits(&q, limits));
                let (dp, dr) = fk(&robot, &q).unwrap().distance(&rotated(&p.poses()[i], c.tool_angle));
                assert!(dp < 1e-9 && dr < 1e-9, "point {}: {dp} {dr}", i + 1);
            }
        }
        // The path's own declaration is what `compute` uses.
        let declared = p.clone().with_tool_axis(Some(t)).unwrap();
        assert_eq!(Availability::compute(&robot, &declared, limits, set).unwrap(), free);
    }
}

/// Lexicographic optimum over every candidate sequence of each covered stretch (pairs touching an
/// uncovered point cost nothing), summed left to right.
fn brute_force(av: &Availability, s: &PlanSettings) -> Cost {
    let pts = av.points();
    let mut total = Cost::ZERO;
    let mut i = 0;
    while i < pts.len() {
        if pts[i].is_empty() {
            i += 1;
            continue;
        }
        let first = i;
        while i < pts.len() && !pts[i].is_empty() {
            i += 1;
        }
        let mut best: Option<Cost> = None;
        let mut idx = vec![0usize; i - first];
        loop {
            let mut c = Cost::ZERO;
            for k in 1..idx.len() {
                c = c + Cost::transition(s, &pts[first + k - 1][idx[k - 1]], &pts[first + k][idx[k]]);
            }
            if best.map_or(true, |b| c < b) {
                best = Some(c);
            }
            let mut k = 0;
            loop {
                if k == idx.len() {
                    total = total + best.expect("one sequence at least");
                    break;
                }
                idx[k] += 1;
                if idx[k] < pts[first + k].len() {
                    break;
                }
                idx[k] = 0;
                k += 1;
            }
            if k == idx.len() {
                break;
            }
        }
    }
    total
}

#[test]
fn dp_equals_brute_force_with_the_free_axis() {
    let robot = Robot::akb_irv1();
    let case = (
        any::<u64>(),
        3usize..=5,
        prop_oneof![Just(90.0), Just(120.0), Just(180.0), Just(60.0)],
        prop::option::of(prop_oneof![
            Just([-90.0, 90.0]),
            Just([0.0, 180.0]),
            Just([-180.0, 0.0])
        ]),
        prop_oneof![Just(LimitSet::Survey), Just(LimitSet::None), Just(LimitSet::Table1)],
        prop_oneof![Just(Criterion::Label), Just(Criterion::Reconfiguration)],
        prop_oneof![Just(CandidateSet::All8), Just(CandidateSet::Paper4)],
    );
    let wide = std::sync::atomic::AtomicUsize::new(0);
    runner(150)
        .run(&case, |(seed, n, step, range, limits, criterion, set)| {
            let p = path(seed % 10_000, n);
            let options = PlanOptions {
                limits,
                criterion,
                candidates: set,
                tool_axis: Some(axis(step, range)),
                ..PlanOptions::default()
            };
            let av = options.availability(&robot, &p).unwrap();
            let product = av
                .points()
                .iter()
                .fold(1u64, |a, c| a.saturating_mul(c.len().max(1) as u64));
            prop_assume!(product <= 300_000);
            if av.points().iter().any(|c| c.len() > 8) {
                wide.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            let s = options.settings(&robot, &p).unwrap();
            let dp = Exact::default().solve(&Problem::new(&av, &s)).unwrap();
            let bf = brute_force(&av, &s);
            prop_assert!(
                cert(&dp).cost.approx_eq(&bf, 1e-9),
                "dp {:?} vs brute force {bf:?}",
                cert(&dp).cost
            );
            prop_assert_eq!(cert(&dp).cost.primary, bf.primary);
            Ok(())
        })
        .unwrap();
    // More candidates than branches at some point: the angles enlarge the graph.
    assert!(wide.into_inner() >= 30, "too few cases with the enlarged graph");
}

#[test]
fn dp_equals_dijkstra_with_the_free_axis() {
    let robot = Robot::akb_irv1();
    for (seed, step, limits) in [
        (11, 10.0, LimitSet::Survey),
        (12, 10.0, LimitSet::None),
        (13, 15.0, LimitSet::Table1),
        (14, 5.0, LimitSet::Survey),
    ] {
        let p = path(seed, 40);
        for criterion in [Criterion::Label, Criterion::Reconfiguration] {
            let options = PlanOptions {
                limits,
                criterion,
                tool_axis: Some(axis(step, None)),
                ..PlanOptions::default()
            };
            let av = options.availability(&robot, &p).unwrap();
            let s = options.settings(&robot, &p).unwrap();
            let dp = Exact::default().solve(&Problem::new(&av, &s)).unwrap();
            let dj = LayeredGraph::build(&av, &s).unwrap().shortest_cost();
            let c = cert(&dp).cost;
            if av.uncovered().is_empty() {
                assert_eq!(
                    (c.primary.to_bits(), c.secondary.to_bits()),
                    (dj.primary.to_bits(), dj.secondary.to_bits()),
                    "seed {seed} {limits:?} {criterion:?}"
                );
            } else {
                assert!(c.approx_eq(&dj, 1e-9));
            }
        }
    }
}

/// Every covered point of `plan` reaches the path's position and tool z axis, and turns about z by
/// the reported angle.
fn check_reach(robot: &Robot, p: &ToolPath, plan: &Plan) -> usize {
    let mut covered = 0;
    for i in 0..plan.len() {
        let Some(pt) = plan.point(i) else { continue };
        covered += 1;
        let (dp, dz, about) = reach(robot, &pt.joints.unwrap(), &p.poses()[i]);
        assert!(dp < 1e-9, "{} point {}: position {dp}", plan.strategy, i + 1);
        assert!(dz < 1e-9, "{} point {}: tool z axis {dz}", plan.strategy, i + 1);
        assert!(
            wrapped_gap(about, pt.tool_angle) < 1e-9,
            "{} point {}: turned {about}, reported {}",
            plan.strategy,
            i + 1,
            pt.tool_angle
        );
    }
    covered
}

#[test]
fn every_strategy_reaches_position_and_tool_axis_with_the_reported_angle() {
    let robot = Robot::akb_irv1();
    let mut turned = 0;
    for seed in 20..26 {
        let p = path(seed, 120);
        for kind in StrategyKind::ALL {
            let plan = plan_path(
                &robot,
                &p,
                &PlanOptions {
                    strategy: kind,
                    limits: LimitSet::Survey,
                    tool_axis: Some(axis(10.0, None)),
                    ..PlanOptions::default()
                },
            )
            .unwrap();
            assert!(
                check_reach(&robot, &p, &plan) > 0,
                "seed {seed} {kind}: nothing covered"
            );
            turned += plan.points().iter().flatten().filter(|pt| pt.tool_angle != 0.0).count();
        }
    }
    assert!(turned > 0, "some plan uses a turned tool");
}

#[test]
fn the_freedom_is_never_worse() {
    let robot = Robot::akb_irv1();
    let mut better = 0;
    let mut cases = Vec::new();
    for seed in 30..42 {
        cases.push(path(seed, 150));
    }
    for n in 1..=4 {
        cases.push(experiment(n, 300).unwrap());
    }
    for p in &cases {
        for (limits, criterion) in [
            (LimitSet::Survey, Criterion::Reconfiguration),
            (LimitSet::Survey, Criterion::Label),
            (LimitSet::Table1, Criterion::Reconfiguration),
        ] {
            let fixed_options = PlanOptions {
                limits,
                criterion,
                ..PlanOptions::default()
            };
            let fixed = plan_path(&robot, p, &fixed_options).unwrap();
            for step in [10.0, 45.0, 120.0] {
                let free = plan_path(
                    &robot,
                    p,
                    &PlanOptions {
                        tool_axis: Some(axis(step, None)),
                        ..fixed_options.clone()
                    },
                )
                .unwrap();
                // Fewer points can only become coverable, never more uncoverable.
                assert!(free.metrics.uncovered_points() <= fixed.metrics.uncovered_points());
                if free.metrics.uncovered == fixed.metrics.uncovered {
                    // The fixed plan is a path of the free graph with the same edge costs, bit for
                    // bit (angle 0 is sampled), so the free optimum is at most its cost, exactly.
                    assert!(
                        cert(&free).cost <= cert(&fixed).cost,
                        "{}: step {step}: {:?} > {:?}",
                        p.name(),
                        cert(&free).cost,
                        cert(&fixed).cost
                    );
                    better += usize::from(cert(&free).cost.primary < cert(&fixed).cost.primary);
                }
            }
        }
    }
    assert!(better > 0, "the freedom removes a reconfiguration somewhere");
}

#[test]
fn baselines_get_the_same_candidates_and_exact_is_never_worse() {
    let robot = Robot::akb_irv1();
    for seed in 50..58 {
        let p = path(seed, 150);
        let options = PlanOptions {
            limits: LimitSet::Survey,
            tool_axis: Some(axis(10.0, None)),
            ..PlanOptions::default()
        };
        let av = options.availability(&robot, &p).unwrap();
        let s = options.settings(&robot, &p).unwrap();
        let exact = plan_path(&robot, &p, &options).unwrap();
        for kind in [StrategyKind::Paper, StrategyKind::Nearest] {
            let b = plan_path(
                &robot,
                &p,
                &PlanOptions {
                    strategy: kind,
                    ..options.clone()
                },
            )
            .unwrap();
            assert_eq!(
                b.metrics.uncovered,
                av.uncovered(),
                "{kind} covers every coverable point"
            );
            assert!(
                exact.metrics.reconfigurations <= b.metrics.reconfigurations,
                "seed {seed} {kind}"
            );
            if kind == StrategyKind::Paper {
                // Within its label the paper's rule continues to the nearest candidate (any angle).
                for i in 1..b.len() {
                    let (Some(prev), Some(here)) = (b.point(i - 1), b.point(i)) else {
                        continue;
                    };
                    let d = s.travel(&prev.joints.unwrap(), &here.joints.unwrap());
                    for o in av.points()[i].iter().filter(|o| o.branch == here.label) {
                        assert!(
                            d <= s.travel(&prev.joints.unwrap(), &o.q.unwrap()),
                            "seed {seed} point {}",
                            i + 1
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn a_path_file_declares_the_free_axis() {
    let p = experiment(2, 20)
        .unwrap()
        .with_tool_axis(Some(axis(15.0, Some([-45.0, 45.0]))))
        .unwrap();
    let text = ikpath::path::io::to_json(&p);
    assert!(text.contains("\"tool_axis_free\""), "{text}");
    let back = ikpath::path::io::parse_json(&text, "p.json").unwrap();
    assert_eq!(back.tool_axis(), p.tool_axis());
    let bad = text.replace("\"step_deg\": 15.0", "\"step_deg\": -15.0");
    let e = ikpath::path::io::parse_json(&bad, "p.json").unwrap_err().to_string();
    assert!(e.starts_with("p.json") && e.contains("tool_axis_free.step_deg"), "{e}");
}

#[test]
fn too_many_candidates_is_a_clear_error() {
    let robot = Robot::akb_irv1();
    // Per point: 8 branches x 360 angles = 2880 > tol::MAX_CANDIDATES_PER_POINT, refused before IK.
    let p = experiment(1, 20).unwrap();
    let e = Availability::compute_with(&robot, &p, LimitSet::None, CandidateSet::All8, Some(&axis(1.0, None)))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("candidates per point") && e.contains("MAX_CANDIDATES_PER_POINT"),
        "{e}"
    );
    // In total: 200 000 points x 288 > tol::MAX_CANDIDATES, refused before IK.
    let p = experiment(1, 200_000).unwrap();
    let e = Availability::compute_with(&robot, &p, LimitSet::None, CandidateSet::All8, Some(&axis(10.0, None)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("candidates") && e.contains("tol::MAX_CANDIDATES"), "{e}");
}
