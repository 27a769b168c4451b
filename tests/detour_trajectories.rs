//! Detours inside trajectories, on a constructed cell (the KUKA-style arm, a sphere on its forearm
//! half-way along a base rotation: a wall in the way, with a gap the arm reaches by bending).
//!
//! The plan data are four points: two near the start configuration, two near the goal, the step
//! between them a jump (a reconfiguration under the continuity bound). Properties:
//! - the reconfiguration is executed as a detour, and the trajectory verifies, the scene included;
//! - independently of every certificate, the trajectory sampled densely (2 kHz) is clear at every
//!   sample by the checker's distance query ([`Checker::clearance`]), and it starts and ends where
//!   the plan says;
//! - the same seed gives the same trajectory, sample for sample;
//! - where the joint limits enclose the arm (joints 2-6 held within 0.01 rad), no detour is
//!   claimed: the summary says none was found, and the collision check fails on the direct motion.
//! - the ends: from a start configuration, along an approach line, and home, with detours where
//!   the direct motions collide, everything verified.

use ikpath::collision::Checker;
use ikpath::detour::DetourSettings;
use ikpath::geometry::RobotGeometry;
use ikpath::kinematics::ik;
use ikpath::kinematics::{fk, Branch};
use ikpath::plan::PlanSettings;
use ikpath::robot::{Joints, LimitSet, Robot};
use ikpath::scene::Scene;
use ikpath::trajectory::{self, Ends, Method, PlanData, SegmentId, Settings, SharedChecker, Trajectory};

fn lerp(a: &Joints, b: &Joints, s: f64) -> Joints {
    std::array::from_fn(|j| a[j] + s * (b[j] - a[j]))
}

const START: Joints = [-0.8, -1.1, 1.5, 0.0, 0.7, 0.0];

fn goal() -> Joints {
    let mut g = START;
    g[0] = 0.8;
    g
}

/// The KUKA preset with joints 2-6 held within 0.01 rad of the start (degrees in the file).
fn enclosed_robot() -> Robot {
    let text = include_str!("../robots/presets/kuka-kr6-r700-sixx.toml");
    let deg = |r: f64| r.to_degrees();
    let min: Vec<String> = (0..6)
        .map(|j| {
            if j == 0 {
                "-170".into()
            } else {
                format!("{}", deg(START[j] - 0.01))
            }
        })
        .collect();
    let max: Vec<String> = (0..6)
        .map(|j| {
            if j == 0 {
                "170".into()
            } else {
                format!("{}", deg(START[j] + 0.01))
            }
        })
        .collect();
    let text = text
        .replace(
            "min = [-170, -190, -120, -185, -120, -350]",
            &format!("min = [{}]", min.join(", ")),
        )
        .replace(
            "max = [170, 45, 156, 185, 120, 350]",
            &format!("max = [{}]", max.join(", ")),
        );
    assert!(text.contains(&min.join(", ")), "the limits were replaced");
    Robot::from_toml_str(&text, "enclosed.toml").unwrap()
}

/// The checker of the cell: a sphere on the forearm's middle half-way along the rotation.
fn cell(robot: &Robot) -> Checker {
    let g = RobotGeometry::approximate(robot);
    let q = lerp(&START, &goal(), 0.5);
    let frames = g.link_frames(&q);
    let origin = |body: usize| {
        let i = g.links().iter().position(|l| l.body == body).unwrap();
        frames[i].translation.vector
    };
    let m = (origin(3) + origin(4)) * 0.5;
    let text = format!(
        "clearance = 0.005\n[[object]]\nname = \"ball\"\nsphere = {{ radius = 0.06 }}\npose = [{}, {}, {}, 0, 0, 0]\n",
        m.x, m.y, m.z
    );
    let scene = Scene::from_toml_str(&text, std::path::Path::new("ball.toml")).unwrap();
    let c = Checker::new(&g, &scene).unwrap();
    assert!(c.is_clear(&START) && c.is_clear(&goal()));
    assert!(
        !c.certify_straight(&START, &goal()).is_clear(),
        "the direct motion collides"
    );
    c
}

/// The label of `q`'s IK branch.
fn branch(robot: &Robot, q: &Joints) -> Branch {
    let sols = ik(robot, &fk(robot, q).unwrap()).unwrap();
    Branch::ALL
        .into_iter()
        .find(|&b| {
            sols.get(b).is_some_and(|s| {
                s.q.iter()
                    .zip(q)
                    .all(|(a, b)| (ikpath::robot::wrap(a - b)).abs() < 1e-6)
            })
        })
        .unwrap()
}

/// Two points near the start, two near the goal (joint 6 moving by 0.005 rad on each pair).
fn plan_data(robot: &Robot) -> PlanData {
    let nudge = |q: Joints| {
        let mut q = q;
        q[5] += 0.005;
        q
    };
    let joints = vec![START, nudge(START), goal(), nudge(goal())];
    PlanData {
        poses: joints.iter().map(|q| fk(robot, q).unwrap()).collect(),
        labels: joints.iter().map(|q| branch(robot, q)).collect(),
        joints,
    }
}

fn plan_settings() -> PlanSettings {
    PlanSettings {
        continuity: Some([0.1; 6]),
        ..PlanSettings::default()
    }
}

fn settings(c: Checker, seed: u64) -> Settings {
    Settings {
        checker: Some(SharedChecker::new(c)),
        detour: DetourSettings {
            seed,
            budget_ms: None,
            max_iterations: 3000,
            ..Default::default()
        },
        ..Settings::default()
    }
}

/// Every sample at 2 kHz is clear by the distance query, and the checker's margins are positive.
fn assert_densely_clear(t: &Trajectory, c: &Checker, what: &str) {
    let n = (t.duration() * 2000.0).ceil() as usize;
    for k in 0..=n {
        let time = t.duration() * k as f64 / n as f64;
        let q = t.sample(time).0;
        let cl = c.clearance(&q);
        assert!(
            cl.clear && cl.closest.as_ref().map_or(true, |w| !w.violates()),
            "{what}: collides at t = {time}: {:?}",
            c.violation(&q)
        );
    }
}

#[test]
fn a_colliding_reconfiguration_is_executed_as_a_verified_detour() {
    let robot = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let c = cell(&robot);
    let data = plan_data(&robot);
    let t = trajectory::build(
        &robot,
        LimitSet::Table1,
        &data,
        &plan_settings(),
        &settings(c.clone(), 5),
    )
    .unwrap();
    let s = t.summary();
    assert_eq!(s.reconfigurations.len(), 1);
    let r = &s.reconfigurations[0];
    assert_eq!(r.method, Method::Detour, "{r:?}");
    let d = r.detour.as_ref().unwrap();
    assert!(d.found && d.waypoints.len() >= 3, "{d:?}");
    // the detour runs between the two joint vectors, and takes longer than the direct motion
    assert_eq!(d.waypoints[0], t.sample(r.start).0);
    assert_eq!(*d.waypoints.last().unwrap(), t.sample(r.end).0);
    assert!(r.stop_time > r.rest_to_rest_duration && (r.end - r.start - r.stop_time).abs() < 1e-9);
    assert_eq!(s.verified.collision_ok, Some(true), "{:?}", s.verified.failures);
    assert!(s.verified.ok, "{:?}", s.verified.failures);
    assert_densely_clear(&t, &c, "detour");
    // the samples during the reconfiguration are its, and at rest at every waypoint
    assert_eq!(t.segment_at(0.5 * (r.start + r.end)), SegmentId::Reconf(1));
    for w in &d.waypoints {
        let at = (0..=4000)
            .map(|k| r.start + (r.end - r.start) * k as f64 / 4000.0)
            .map(|time| t.sample(time))
            .map(|(q, _, _)| q.iter().zip(w).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max))
            .fold(f64::INFINITY, f64::min);
        assert!(at < 1e-3, "the trajectory passes waypoint {w:?} (closest {at})");
    }
}

/// `v` without its `planning_seconds` fields (the one part of a summary that is not deterministic).
fn strip_planning_seconds(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            m.remove("planning_seconds");
            m.values_mut().for_each(strip_planning_seconds);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_planning_seconds),
        _ => {}
    }
}

#[test]
fn the_same_seed_gives_the_same_trajectory() {
    let robot = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let c = cell(&robot);
    let data = plan_data(&robot);
    let a = trajectory::build(
        &robot,
        LimitSet::Table1,
        &data,
        &plan_settings(),
        &settings(c.clone(), 9),
    )
    .unwrap();
    let b = trajectory::build(&robot, LimitSet::Table1, &data, &plan_settings(), &settings(c, 9)).unwrap();
    // everything but the searches' wall times
    let untimed = |t: &Trajectory| {
        let mut v = serde_json::to_value(t.summary()).unwrap();
        strip_planning_seconds(&mut v);
        v
    };
    assert_eq!(untimed(&a), untimed(&b));
    let (sa, sb) = (a.samples().unwrap(), b.samples().unwrap());
    assert_eq!(sa.len(), sb.len());
    assert!(sa.iter().zip(&sb).all(|(x, y)| x.q == y.q && x.qd == y.qd));
}

#[test]
fn no_detour_is_claimed_where_the_limits_enclose_the_arm() {
    let robot = enclosed_robot();
    let c = cell(&robot);
    let data = plan_data(&robot);
    let mut s = settings(c, 3);
    s.detour.max_iterations = 1500;
    let t = trajectory::build(&robot, LimitSet::Table1, &data, &plan_settings(), &s).unwrap();
    let r = &t.summary().reconfigurations[0];
    assert_eq!(r.method, Method::Direct);
    let d = r.detour.as_ref().expect("the search ran");
    assert!(!d.found && d.waypoints.is_empty() && d.reason.is_some(), "{d:?}");
    assert_eq!(t.summary().verified.collision_ok, Some(false));
    assert!(!t.summary().verified.ok);
}

#[test]
fn start_approach_and_home_with_detours_verify() {
    let robot = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let c = cell(&robot);
    // the path's trajectory: the two points near the goal only
    let full = plan_data(&robot);
    let data = PlanData {
        poses: full.poses[2..].to_vec(),
        joints: full.joints[2..].to_vec(),
        labels: full.labels[2..].to_vec(),
    };
    let mut s = settings(c.clone(), 4);
    let path_only = trajectory::build(&robot, LimitSet::Table1, &data, &plan_settings(), &s).unwrap();
    // from the start, whose direct motion to the path collides, and home there again
    s.ends = Ends {
        start: Some(START),
        approach: Some(0.03),
        retreat: Some(0.02),
        home: Some(START),
    };
    let t = trajectory::with_ends(&robot, LimitSet::Table1, &path_only, &s.ends, &s).unwrap();
    let sum = t.summary();
    assert!(sum.verified.ok, "{:?}", sum.verified.failures);
    assert_eq!(sum.verified.collision_ok, Some(true));
    assert_eq!(t.sample(0.0).0, START);
    let end = t.sample(t.duration()).0;
    assert!(
        end.iter().zip(START).all(|(a, b)| (a - b).abs() < 1e-9),
        "ends at {end:?}"
    );
    let names: Vec<String> = sum.ends.iter().map(|m| m.name.to_string()).collect();
    assert_eq!(names, ["approach", "approach", "retreat", "home"]);
    // a joint motion is a detour exactly where its direct motion is not clear
    for m in [&sum.ends[0], &sum.ends[3]] {
        let direct_clear = c.certify_straight(&m.from, &m.to).is_clear();
        assert_eq!(m.method, if direct_clear { "direct" } else { "detour" }, "{m:?}");
        assert_eq!(m.detour.is_some(), !direct_clear);
    }
    assert!(
        sum.ends.iter().any(|m| m.method == "detour"),
        "the construction needs a detour: {:?}",
        sum.ends
    );
    assert_eq!(
        (sum.ends[1].method.as_str(), sum.ends[2].method.as_str()),
        ("line", "line")
    );
    // the approach line ends on the first point, starting 3 cm back along the tool's -z
    let line = &sum.ends[1];
    let on = fk(&robot, &line.to).unwrap();
    let back = fk(&robot, &line.from).unwrap();
    assert!((on.position - data.poses[0].position).norm() < 1e-6);
    let axis = on.rotation * nalgebra::Vector3::z();
    assert!((back.position - (on.position - axis * 0.03)).norm() < 1e-6);
    // the path's own trajectory runs after the approach, as it was
    assert!((sum.duration - path_only.duration() - sum.ends.iter().map(|m| m.end - m.start).sum::<f64>()).abs() < 1e-9);
    assert_eq!(t.segment_at(sum.ends[1].end + 1e-6), SegmentId::Track(1));
    assert_densely_clear(&t, &c, "ends");
}
