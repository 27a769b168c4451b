//! The smoother on real plans: every strategy on the paper's Experiments 1-4 and on seeded random
//! paths, with 4 and 8 candidates. Each result is checked from its samples by a second route (own
//! finite differences, own FK), not only through `verify`'s flags:
//! - every joint inside its position limits; every velocity and acceleration within its limit except
//!   where all samples of the finite-difference stencil are the plan's own values at consecutive
//!   points (the smoother re-optimises only around reconfigurations and does not retime tracking
//!   segments: a plan too fast for the nominal timing there is reported by `limits_ok = false`,
//!   which this test checks against its own count);
//! - the tool deviation under true FK within the bound times `1 + SMOOTH_LINEARISATION_MARGIN`;
//! - boundary continuity: outside every window the samples are the plan's own joint values (mod 2pi
//!   on joints without position limits), so position, velocity and acceleration are continuous
//!   where the windows are spliced in; the switch end points are the plan's values;
//! - durations add up: samples = points + reconfiguration samples, each switch's `m h`.
//!
//! Infeasible plans (Experiment 2 under the survey limits has uncovered points 2-5 at n = 20) give an
//! `Err` from `smooth_plan`, never a panic.

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::kinematics::fk;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::path::{experiments, ToolPath};
use ikpath::plan::registry::{StrategyKind, StrategyOptions};
use ikpath::plan::{plan, PlanSettings, Problem};
use ikpath::robot::{LimitSet, Robot};
use ikpath::smooth::{smooth_plan, PlanData, SampleRole, SmoothResult, SmoothSettings, Status};
use ikpath::timing::continuity_bound;
use ikpath::tol;

/// Plans `path` with `kind`, or `None` when the plan leaves points uncovered.
fn plan_of(
    robot: &Robot,
    path: &ToolPath,
    limits: LimitSet,
    set: CandidateSet,
    kind: StrategyKind,
    settings: &SmoothSettings,
) -> (Availability, ikpath::plan::Plan) {
    let av = Availability::compute(robot, path, limits, set).unwrap();
    let h = settings.timing.time_step(path).unwrap();
    let ps = PlanSettings {
        wrap: PlanSettings::wrap_for(robot, limits),
        continuity: continuity_bound(robot, h).unwrap(),
        ..PlanSettings::default()
    };
    let strategy = kind.build(&StrategyOptions::default());
    let p = plan(strategy.as_ref(), &Problem::new(&av, &ps)).unwrap();
    (av, p)
}

/// Checks every property listed in the module docs; returns the number of reconfigurations.
fn check(
    robot: &Robot,
    limits: LimitSet,
    path: &ToolPath,
    data: &PlanData,
    r: &SmoothResult,
    s: &SmoothSettings,
) -> usize {
    let what = path.name();
    let sum = &r.summary;
    assert!(sum.all_solved, "{what}: {:?}", sum.switches);
    let samples = &r.trajectory.samples;
    let h = r.trajectory.h;
    let added: usize = sum.switches.iter().map(|s| s.samples).sum();
    assert_eq!(samples.len(), path.len() + added, "{what}");
    let pos = robot.limits_for(limits);
    let vel = robot.max_velocity().copied();
    let acc = robot.max_acceleration().copied();
    let slack = 1.0 + tol::SMOOTH_RATE_SLACK;
    let same = |x: f64, y: f64, i: usize| {
        let d = if pos[i].is_unbounded() {
            ikpath::robot::wrap(x - y)
        } else {
            x - y
        };
        d.abs() < 1e-7
    };
    // A sample the smoother left at the plan's value: a tracking sample equal to its point's joints.
    let plan_point = |k: usize| match samples[k].role {
        SampleRole::Tracking { point } if (0..6).all(|i| same(samples[k].q[i], data.joints[point - 1][i], i)) => {
            Some(point)
        }
        _ => None,
    };
    // A stencil is the plan's own motion at nominal timing when all its samples are plan values of
    // consecutive points: the smoother does not retime tracking segments, so a rate there is the
    // plan's and is reported (limits_ok false), not fixed. Every other stencil must be within limits.
    let plan_own = |ks: std::ops::RangeInclusive<usize>| {
        let pts: Option<Vec<usize>> = ks.map(plan_point).collect();
        pts.is_some_and(|p| p.windows(2).all(|w| w[1] == w[0] + 1))
    };
    let (mut vel_violations, mut acc_violations) = (0, 0);
    for (k, smp) in samples.iter().enumerate() {
        assert!((smp.time - k as f64 * h).abs() < 1e-9 * (1.0 + smp.time));
        for i in 0..6 {
            let q = smp.q[i];
            assert!(
                q >= pos[i].min - tol::SMOOTH_POSITION_SLACK && q <= pos[i].max + tol::SMOOTH_POSITION_SLACK,
                "{what}: sample {k} joint {i} = {q} outside {:?}",
                pos[i]
            );
            if let (Some(v), Some(next)) = (vel, samples.get(k + 1)) {
                let rate = (next.q[i] - q).abs() / h;
                if rate > v[i] * slack {
                    vel_violations += 1;
                    assert!(
                        plan_own(k..=k + 1),
                        "{what}: sample {k} joint {i} velocity {rate} > {}",
                        v[i]
                    );
                }
            }
            if let (Some(a), true) = (acc, k >= 1 && k + 1 < samples.len()) {
                let d2 = samples[k + 1].q[i] - 2.0 * q + samples[k - 1].q[i];
                let rate = d2.abs() / (h * h);
                if rate > a[i] * slack {
                    acc_violations += 1;
                    assert!(
                        plan_own(k - 1..=k + 1),
                        "{what}: sample {k} joint {i} acceleration {rate} > {}",
                        a[i]
                    );
                }
            }
        }
    }
    // Two routes to the same flags.
    assert_eq!(sum.verified.velocity_ok, vel_violations == 0, "{what}");
    assert_eq!(sum.verified.acceleration_ok, acc_violations == 0, "{what}");
    assert!(
        sum.verified.position_ok && sum.verified.tool_deviation_ok,
        "{what}: {:?}",
        sum.verified
    );
    if acc_violations > 0 {
        eprintln!("{what}: {acc_violations} acceleration excesses, all in the plan's own nominal timing");
    }
    // Tool deviation under true FK, on tracking samples, own route.
    let margin = 1.0 + tol::SMOOTH_LINEARISATION_MARGIN;
    for smp in samples {
        if let SampleRole::Tracking { point } = smp.role {
            let (dp, dr) = fk(robot, &smp.q).unwrap().distance(&path.poses()[point - 1]);
            assert!(
                dp <= s.max_position_deviation * margin + tol::FK_POSITION,
                "{what}: point {point}: {dp} m"
            );
            assert!(
                dr <= s.max_orientation_deviation * margin + tol::FK_ROTATION,
                "{what}: point {point}: {dr} rad"
            );
        }
    }
    // Boundary continuity: outside every window, and at the switch end points, the plan's values.
    let at: Vec<usize> = sum.switches.iter().map(|s| s.at).collect();
    let same = |x: f64, y: f64, i: usize| {
        let d = if pos[i].is_unbounded() {
            ikpath::robot::wrap(x - y)
        } else {
            x - y
        };
        d.abs() < 1e-7
    };
    for smp in samples {
        if let SampleRole::Tracking { point } = smp.role {
            let far = at.iter().all(|&a| point + s.window < a - 1 || point > a + s.window);
            let end = at.iter().any(|&a| point == a || point + 1 == a);
            if far || end {
                let q = data.joints[point - 1];
                assert!(
                    (0..6).all(|i| same(smp.q[i], q[i], i)),
                    "{what}: point {point} {:?} vs plan {q:?}",
                    smp.q
                );
            }
        }
    }
    for sw in &sum.switches {
        let v = &sw.verified;
        assert!(
            v.position_ok && v.tool_deviation_ok,
            "{what}: switch at {}: {v:?}",
            sw.at
        );
        assert!(sw.samples >= sw.lower_bound_samples);
        assert!((sw.added_duration - sw.samples as f64 * h).abs() < 1e-12);
    }
    sum.switches.len()
}

/// Smooths every strategy's plan with 4 and 8 candidates; returns (feasible plans, reconfigurations,
/// plans with an unsolved window). With `allow_unsolved`, a plan whose window does not solve is
/// accepted when its status is `Infeasible` (a mathematical outcome, see `random_paths`).
fn run_all(
    robot: &Robot,
    path: &ToolPath,
    limits: LimitSet,
    settings: &SmoothSettings,
    allow_unsolved: bool,
) -> (usize, usize, usize) {
    let (mut feasible, mut switches, mut unsolved) = (0, 0, 0);
    for set in [CandidateSet::Paper4, CandidateSet::All8] {
        for kind in StrategyKind::ALL {
            let (_, p) = plan_of(robot, path, limits, set, kind, settings);
            let r = smooth_plan(robot, limits, path.poses(), &p, settings);
            if !p.metrics.feasible {
                assert!(r.is_err(), "{}: an infeasible {kind} plan must not smooth", path.name());
                continue;
            }
            let r = r.unwrap_or_else(|e| panic!("{} {kind} {set:?}: {e}", path.name()));
            let data = PlanData::from_plan(&p).unwrap();
            feasible += 1;
            if allow_unsolved && !r.summary.all_solved {
                let bad: Vec<_> = r.summary.switches.iter().filter(|s| !s.status.is_solved()).collect();
                assert!(
                    bad.iter().all(|s| s.status == Status::Infeasible),
                    "{}: {bad:?}",
                    path.name()
                );
                unsolved += 1;
                continue;
            }
            switches += check(robot, limits, path, &data, &r, settings);
        }
    }
    (feasible, switches, unsolved)
}

#[test]
fn experiments_under_survey_limits() {
    let robot = Robot::akb_irv1();
    let s = SmoothSettings::default();
    let mut feasible = 0;
    for e in 1..=4 {
        let path = experiments::experiment(e, 20).unwrap();
        let (f, _, _) = run_all(&robot, &path, LimitSet::Survey, &s, false);
        feasible += f;
    }
    // Experiment 1 is coverable by every strategy; the others have uncovered points at n = 20.
    assert!(feasible >= 8, "{feasible}");
}

#[test]
fn experiment_2_infeasible_is_a_clean_error() {
    let robot = Robot::akb_irv1();
    let s = SmoothSettings::default();
    let path = experiments::experiment(2, 20).unwrap();
    let (_, p) = plan_of(
        &robot,
        &path,
        LimitSet::Survey,
        CandidateSet::Paper4,
        StrategyKind::Exact,
        &s,
    );
    assert!(!p.metrics.feasible);
    let e = smooth_plan(&robot, LimitSet::Survey, path.poses(), &p, &s).unwrap_err();
    assert!(e.to_string().contains("point 2"), "{e}");
}

#[test]
fn experiments_without_position_limits() {
    // Rate limits still apply; every experiment is coverable, several plans have switches on
    // consecutive points (a window of two pinned samples: the regression of `short` windows).
    let robot = Robot::akb_irv1();
    let s = SmoothSettings::default();
    let mut switches = 0;
    for e in 1..=4 {
        let path = experiments::experiment(e, 20).unwrap();
        let (f, n, _) = run_all(&robot, &path, LimitSet::None, &s, false);
        assert_eq!(f, 8, "experiment {e}");
        switches += n;
    }
    assert!(switches >= 10, "{switches}");
}

#[test]
fn experiment_1_at_1000_points() {
    let robot = Robot::akb_irv1();
    let s = SmoothSettings::default();
    let path = experiments::experiment(1, 1000).unwrap();
    let (_, p) = plan_of(
        &robot,
        &path,
        LimitSet::Survey,
        CandidateSet::Paper4,
        StrategyKind::Exact,
        &s,
    );
    assert!(p.metrics.feasible);
    let r = smooth_plan(&robot, LimitSet::Survey, path.poses(), &p, &s).unwrap();
    check(
        &robot,
        LimitSet::Survey,
        &path,
        &PlanData::from_plan(&p).unwrap(),
        &r,
        &s,
    );
}

#[test]
fn random_paths() {
    // Under the survey limits most random paths stay on one branch; Table 1's tighter limits make
    // more of them cross an availability boundary (and leave some uncovered: those must not smooth).
    // A random path may pass close to a wrist singularity where the plan's own joint motion at the
    // nominal timing (0.1 m/s) already exceeds an acceleration limit next to a reconfiguration; the
    // smoother does not retime tracking samples, so such a window is `Infeasible` (seen: seed 8,
    // survey, points 53-56, q4 at 17.8 rad/s^2 against 17.45 next to two jumps). Those are counted,
    // must be `Infeasible` (not a numerical failure), and must stay rare.
    let robot = Robot::akb_irv1();
    let s = SmoothSettings {
        max_reconfiguration_samples: 300,
        ..SmoothSettings::default()
    };
    let (mut feasible, mut switches, mut unsolved) = (0, 0, 0);
    for limits in [LimitSet::Survey, LimitSet::Table1] {
        for seed in 0..10 {
            let path = random_path(
                &robot,
                &RandomPathSettings {
                    seed,
                    points: 80,
                    ..Default::default()
                },
            )
            .unwrap();
            let (f, n, u) = run_all(&robot, &path, limits, &s, true);
            eprintln!("{limits} seed {seed}: {f} feasible plans, {n} reconfigurations, {u} with an infeasible window");
            feasible += f;
            switches += n;
            unsolved += u;
        }
    }
    assert!(
        feasible > 0 && switches > 0,
        "{feasible} feasible plans, {switches} reconfigurations"
    );
    assert!(
        unsolved * 10 <= feasible,
        "{unsolved} of {feasible} plans with an infeasible window"
    );
}
