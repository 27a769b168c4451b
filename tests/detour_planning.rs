//! The exact planner with detours, on the constructed cell of `detour_trajectories.rs` (a sphere on
//! the KUKA-style arm's forearm half-way along a base rotation):
//!
//! - point 1 holds the start configuration; points 2 and 3 hold `X` (the base rotated, reached by a
//!   jump whose direct motion collides, so only by a detour) and `Y` (the same rotation with the
//!   shoulder raised: more joint travel, but a clear direct motion that is faster than `X`'s
//!   detour). Under the reconfiguration criterion both are one reconfiguration and the travel
//!   tie-break takes `X`, a detour; under the time criterion the detour's duration is charged and
//!   the plan avoids it.
//! - brute force: every choice of the small availability, each motion clear, a detour (charged its
//!   extra seconds under time) or no edge, gives the optimum the planner certifies.

use ikpath::candidates::{Availability, Candidate, CandidateSet};
use ikpath::collision::Checker;
use ikpath::detour::{plan_detour_checked, DetourOptions, DetourProblem, DetourSettings};
use ikpath::geometry::RobotGeometry;
use ikpath::kinematics::{fk, ik, Branch};
use ikpath::plan::{plan, Criterion, Exact, Plan, PlanSettings, Problem, TimeModel};
use ikpath::robot::{Joints, Robot};
use ikpath::scene::Scene;
use ikpath::trajectory::{rest_to_rest_duration, RateLimits};

const START: Joints = [-0.8, -1.1, 1.5, 0.0, 0.7, 0.0];

fn lerp(a: &Joints, b: &Joints, s: f64) -> Joints {
    std::array::from_fn(|j| a[j] + s * (b[j] - a[j]))
}

fn x_goal() -> Joints {
    let mut g = START;
    g[0] = 0.8;
    g
}

fn cell(robot: &Robot) -> Checker {
    let g = RobotGeometry::approximate(robot);
    let frames = g.link_frames(&lerp(&START, &x_goal(), 0.5));
    let origin = |body: usize| {
        frames[g.links().iter().position(|l| l.body == body).unwrap()]
            .translation
            .vector
    };
    let m = (origin(3) + origin(4)) * 0.5;
    let text = format!(
        "clearance = 0.005\n[[object]]\nname = \"ball\"\nsphere = {{ radius = 0.06 }}\npose = [{}, {}, {}, 0, 0, 0]\n",
        m.x, m.y, m.z
    );
    Checker::new(
        &g,
        &Scene::from_toml_str(&text, std::path::Path::new("ball.toml")).unwrap(),
    )
    .unwrap()
}

fn detour_settings() -> DetourSettings {
    DetourSettings {
        seed: 11,
        budget_ms: None,
        max_iterations: 3000,
        ..Default::default()
    }
}

/// The detour's rest-to-rest legs' seconds beyond the direct motion's, `None` without a detour.
fn detour_extra(c: &Checker, robot: &Robot, rates: &RateLimits, a: &Joints, b: &Joints) -> Option<f64> {
    let p = DetourProblem::new(*a, *b, *robot.limits());
    let d = plan_detour_checked(&p, &detour_settings(), c).unwrap();
    let w = d.waypoints()?;
    let legs: f64 = w.windows(2).map(|e| rest_to_rest_duration(rates, &e[0], &e[1])).sum();
    Some((legs - rest_to_rest_duration(rates, a, b)).max(0.0))
}

fn nudge(q: Joints) -> Joints {
    let mut q = q;
    q[5] += 0.005;
    q
}

fn label(robot: &Robot) -> Branch {
    let sols = ik(robot, &fk(robot, &START).unwrap()).unwrap();
    Branch::ALL
        .into_iter()
        .find(|&b| {
            sols.get(b)
                .is_some_and(|s| s.q.iter().zip(&START).all(|(a, b)| (a - b).abs() < 1e-6))
        })
        .unwrap()
}

struct Case {
    robot: Robot,
    checker: Checker,
    rates: RateLimits,
    av: Availability,
    y: Joints,
}

/// The construction of the module docs (`Y` searched among shoulder and elbow raises).
fn case() -> Case {
    let robot = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let c = cell(&robot);
    let rates = RateLimits::of_robot(&robot).unwrap();
    let x = x_goal();
    assert!(c.is_clear(&START) && c.is_clear(&x) && !c.certify_straight(&START, &x).is_clear());
    let extra = detour_extra(&c, &robot, &rates, &START, &x).expect("X has a detour");
    let t_x = rest_to_rest_duration(&rates, &START, &x) + extra;
    // the first Y on a grid of shoulder and elbow raises, nearest the rotation first
    let mut y = None;
    let mut grid: Vec<(f64, f64)> = (-8..=8)
        .flat_map(|i| (-8..=8).map(move |k| (0.2 * i as f64, 0.2 * k as f64)))
        .filter(|&(a, b)| (a, b) != (0.0, 0.0))
        .collect();
    grid.sort_by(|p, q| (p.0.abs() + p.1.abs()).total_cmp(&(q.0.abs() + q.1.abs())));
    for (d2, d3) in grid {
        let mut q = x;
        q[1] += d2;
        q[2] += d3;
        let t = rest_to_rest_duration(&rates, &START, &q);
        let inside = q.iter().zip(robot.limits()).all(|(v, l)| l.contains(*v));
        if inside
            && c.is_clear(&q)
            && c.is_clear(&nudge(q))
            && c.certify_straight(&START, &q).is_clear()
            && t < t_x - 1e-3
        {
            y = Some(q);
            break;
        }
    }
    let y = y.expect("a clear Y faster than X's detour");
    let l = label(&robot);
    let cand = |q: Joints| Candidate {
        branch: l,
        q: Some(q),
        tool_angle: 0.0,
    };
    let av = Availability::new(
        CandidateSet::Paper4,
        vec![
            vec![cand(START)],
            vec![cand(x), cand(y)],
            vec![cand(nudge(x)), cand(nudge(y))],
        ],
    )
    .unwrap();
    Case {
        robot,
        checker: c,
        rates,
        av,
        y,
    }
}

fn settings(case: &Case, criterion: Criterion) -> PlanSettings {
    PlanSettings {
        criterion,
        continuity: Some([0.1; 6]),
        time: Some(TimeModel {
            rates: case.rates,
            step_time: vec![0.01, 0.01],
        }),
        ..PlanSettings::default()
    }
}

fn exact(case: &Case, s: &PlanSettings) -> Plan {
    let o = DetourOptions {
        settings: detour_settings(),
        limits: *case.robot.limits(),
    };
    plan(
        &Exact::default(),
        &Problem::new(&case.av, s)
            .with_checker(Some(&case.checker))
            .with_detours(Some(&o)),
    )
    .unwrap()
}

/// The primary cost of `choice` in the cell, or `None` when some motion is no edge: the model's
/// cost of the plan, plus under time each detour's extra seconds.
fn true_cost(case: &Case, s: &PlanSettings, choice: &[usize]) -> Option<(f64, usize)> {
    let p = Plan::from_choice("brute", &case.av, s, choice.iter().map(|&k| Some(k)).collect()).unwrap();
    let mut extra = 0.0;
    let mut detours = 0;
    for i in 0..choice.len() - 1 {
        let a = case.av.points()[i][choice[i]].q.unwrap();
        let b = case.av.points()[i + 1][choice[i + 1]].q.unwrap();
        if case.checker.certify_straight(&a, &b).is_clear() {
            continue;
        }
        if !s.is_jump(&a, &b) {
            return None; // along the path: no detour
        }
        extra += detour_extra(&case.checker, &case.robot, &case.rates, &a, &b)?;
        detours += 1;
    }
    let primary = match s.criterion {
        Criterion::Time => p.metrics.model_duration.unwrap() + extra,
        Criterion::Label => p.metrics.label_switches as f64,
        _ => p.metrics.reconfigurations.unwrap() as f64,
    };
    Some((primary, detours))
}

#[test]
fn the_time_criterion_charges_detours_and_avoids_a_slower_one() {
    let case = case();
    let by_count = exact(&case, &settings(&case, Criterion::Reconfiguration));
    let by_time = exact(&case, &settings(&case, Criterion::Time));
    // one reconfiguration either way; by count the least travel, through X's detour
    assert_eq!(by_count.metrics.reconfigurations, Some(1));
    assert_eq!(
        by_count.choice()[1],
        Some(0),
        "the count criterion takes X (less travel)"
    );
    let m = by_count.certificate.as_ref().unwrap().motions.unwrap();
    assert_eq!(m.detours, 1, "{m:?}");
    // by time, Y: its direct motion beats X's detour
    assert_eq!(by_time.choice()[1], Some(1), "the time criterion takes Y");
    assert_eq!(by_time.joints(1), Some(case.y));
    assert_eq!(by_time.certificate.as_ref().unwrap().motions.unwrap().detours, 0);
}

#[test]
fn the_exact_plan_with_detours_is_the_brute_force_optimum() {
    let case = case();
    for criterion in [Criterion::Time, Criterion::Reconfiguration, Criterion::Label] {
        let s = settings(&case, criterion);
        let p = exact(&case, &s);
        let cert = p.certificate.as_ref().unwrap();
        let mut best: Option<(f64, usize)> = None;
        for a in 0..2 {
            for b in 0..2 {
                if let Some(c) = true_cost(&case, &s, &[0, a, b]) {
                    if best.map_or(true, |(x, _)| c.0 < x - 1e-12) {
                        best = Some(c);
                    }
                }
            }
        }
        let (best, _) = best.expect("some plan is clear");
        assert!(
            (cert.cost.primary - best).abs() < 1e-9,
            "{criterion:?}: certified {} vs brute force {best}",
            cert.cost.primary
        );
        let chosen: Vec<usize> = p.choice().iter().map(|k| k.unwrap()).collect();
        let (own, detours) = true_cost(&case, &s, &chosen).expect("the plan is clear");
        assert!((own - best).abs() < 1e-9, "{criterion:?}: the plan's own cost {own}");
        assert_eq!(cert.motions.unwrap().detours, detours);
    }
}

#[test]
fn without_detours_the_colliding_motion_is_no_edge() {
    let case = case();
    let s = settings(&case, Criterion::Reconfiguration);
    let p = plan(
        &Exact::default(),
        &Problem::new(&case.av, &s).with_checker(Some(&case.checker)),
    )
    .unwrap();
    assert_eq!(p.choice()[1], Some(1), "only Y is reachable");
}
