//! Detours on constructed cells, with the real collision checker: the motion check of
//! `ikpath::detour::plan_detour` is the checker's continuous certificate of a straight joint motion,
//! and `plan_detour_checked` is the library's own search over the same checker.
//!
//! - **Around one obstacle** (a shoulder switch, KUKA-style arm): two IK configurations of one pose,
//!   both clear, and a sphere placed on the wrist part-way along the direct joint motion (off the
//!   base axis), so that the direct motion collides. A detour is found; its every edge is certified
//!   clear by the checker and, re-sampled at 2000 points per edge, every sample is clear; the same
//!   seed gives the same waypoints, bit for bit.
//! - **Enclosed**: a sphere on the forearm's arc in a pure base rotation, with the other joints held
//!   to within 0.01 rad by their limits, so every motion between the ends sweeps the forearm
//!   through it; no detour is claimed.
//! - **Past one obstacle by bending**: the same rotation with the other joints free: the arm bends
//!   past the sphere, and the detour is verified as above.
//! - **A wall with a window** (the narrow passage): a thin wall through the base axis that every
//!   base rotation between the ends must cross, reaching beyond the arm's reach on every side, with
//!   one opening built from the robot's own geometry in one pass posture (upper arm upright,
//!   forearm level): around the base, turret, upper arm and elbow, and the window the forearm and
//!   wrist pass through, 3 cm to spare around each (`window_wall` and `window_passage` of
//!   `benches/support/irb2400_cell.rs`, which the detour bench builds the same way on the IRB 2400,
//!   and which assert what makes it a narrow passage). A detour through the window is found for
//!   five seeds, verified as above, repeatable, and where it crosses the wall's base angle the arm
//!   is in the window; with the window closed (its panes added) none is claimed within 10000
//!   iterations.

use ikpath::collision::Checker;
use ikpath::detour::{plan_detour, plan_detour_checked, Detour, DetourProblem, DetourSettings, NotFound};
use ikpath::geometry::RobotGeometry;
use ikpath::kinematics::{fk, ik};
use ikpath::robot::{JointLimit, Joints, Robot};
use ikpath::scene::Scene;

#[path = "../benches/support/irb2400_cell.rs"]
mod irb2400_cell;
use irb2400_cell::{window_passage, WindowPassage};

const ROBOT: &str = "kuka-kr6-r700-sixx";

/// A scene with one sphere of `radius` at `centre` (robot base frame, metres).
fn sphere_scene(centre: [f64; 3], radius: f64) -> Scene {
    let text = format!(
        "clearance = 0.005\n[[object]]\nname = \"ball\"\nsphere = {{ radius = {radius} }}\npose = [{}, {}, {}, 0, 0, 0]\n",
        centre[0], centre[1], centre[2]
    );
    Scene::from_toml_str(&text, std::path::Path::new("ball.toml")).unwrap()
}

fn lerp(a: &Joints, b: &Joints, s: f64) -> Joints {
    std::array::from_fn(|j| a[j] + s * (b[j] - a[j]))
}

/// The origin of the first link on `body` at `q`.
fn origin(g: &RobotGeometry, q: &Joints, body: usize) -> nalgebra::Vector3<f64> {
    let i = g.links().iter().position(|l| l.body == body).unwrap();
    g.link_frames(q)[i].translation.vector
}

/// The middle of the forearm (between the origins of the links on bodies 3 and 4) at `q`.
fn forearm_middle(g: &RobotGeometry, q: &Joints) -> [f64; 3] {
    let m = (origin(g, q, 3) + origin(g, q, 4)) * 0.5;
    [m.x, m.y, m.z]
}

/// The wrist (the origin of the link on body 5) at `q`.
fn wrist(g: &RobotGeometry, q: &Joints) -> [f64; 3] {
    let m = origin(g, q, 5);
    [m.x, m.y, m.z]
}

fn search(c: &Checker, start: Joints, goal: Joints, limits: [JointLimit; 6], seed: u64) -> Detour {
    let settings = DetourSettings {
        seed,
        budget_ms: None,
        max_iterations: 3000,
        ..Default::default()
    };
    plan_detour(
        &DetourProblem::new(start, goal, limits),
        &settings,
        |q| c.is_clear(q),
        |a, b| c.certify_straight(a, b).is_clear(),
    )
    .unwrap()
}

/// Every edge certified by the checker and clear at 2000 samples; ends as asked.
fn assert_verified(c: &Checker, d: &Detour, start: &Joints, goal: &Joints, what: &str) {
    let w = d
        .waypoints()
        .unwrap_or_else(|| panic!("{what}: no detour: {:?}", d.path));
    assert_eq!((w[0], *w.last().unwrap()), (*start, *goal), "{what}: ends");
    for (k, e) in w.windows(2).enumerate() {
        assert!(
            c.certify_straight(&e[0], &e[1]).is_clear(),
            "{what}: edge {k} not certified"
        );
        for i in 0..=2000 {
            let q = lerp(&e[0], &e[1], i as f64 / 2000.0);
            assert!(
                c.is_clear(&q),
                "{what}: edge {k} collides at s = {}: {:?}",
                i as f64 / 2000.0,
                c.violation(&q)
            );
        }
    }
}

/// A shoulder-switch query whose direct motion collides with a sphere on its wrist part-way.
fn shoulder_switch_cell() -> (Robot, Checker, Joints, Joints) {
    let robot = Robot::preset(ROBOT).unwrap();
    let g = RobotGeometry::approximate(&robot);
    let empty = Checker::new(&g, &Scene::empty()).unwrap();
    let seeds: [Joints; 4] = [
        [0.4, -1.2, 1.6, 0.3, 0.8, 0.2],
        [-0.3, -1.0, 1.3, -0.2, 0.6, 0.0],
        [0.8, -1.4, 1.9, 0.5, 1.0, -0.4],
        [0.0, -0.9, 1.2, 0.0, 0.9, 0.0],
    ];
    for q0 in seeds {
        let sols = ik(&robot, &fk(&robot, &q0).unwrap()).unwrap();
        let within: Vec<Joints> = sols
            .solutions
            .iter()
            .flatten()
            .map(|s| s.q)
            .filter(|q| q.iter().zip(robot.limits()).all(|(v, l)| l.contains(*v)) && empty.is_clear(q))
            .collect();
        for a in &within {
            for b in &within {
                // a shoulder switch: the base turns by more than 2 rad
                if (a[0] - b[0]).abs() < 2.0 {
                    continue;
                }
                // on the wrist part-way, off the base axis (a shoulder switch passes the arm
                // over the axis, where no base rotation carries it around an obstacle)
                for s in [0.25, 0.75, 0.2, 0.8] {
                    let centre = wrist(&g, &lerp(a, b, s));
                    if centre[0].hypot(centre[1]) < 0.3 {
                        continue;
                    }
                    let c = Checker::new(&g, &sphere_scene(centre, 0.06)).unwrap();
                    if c.is_clear(a) && c.is_clear(b) && !c.certify_straight(a, b).is_clear() {
                        return (robot, c, *a, *b);
                    }
                }
            }
        }
    }
    panic!("no shoulder switch of the seeds gives the construction: change the seeds");
}

#[test]
fn a_detour_around_one_obstacle_is_found_verified_and_repeatable() {
    let (robot, c, a, b) = shoulder_switch_cell();
    let limits = *robot.limits();
    let d = search(&c, a, b, limits, 7);
    assert_verified(&c, &d, &a, &b, "shoulder switch");
    let again = search(&c, a, b, limits, 7);
    assert_eq!(d.path, again.path, "the same seed gives the same detour");
    assert_eq!(d.iterations, again.iterations);
}

/// A base rotation by 1.6 rad whose middle configuration has the sphere on its forearm.
fn rotation_cell() -> (Robot, Checker, Joints, Joints) {
    let robot = Robot::preset(ROBOT).unwrap();
    let g = RobotGeometry::approximate(&robot);
    let start: Joints = [-0.8, -1.1, 1.5, 0.0, 0.7, 0.0];
    let mut goal = start;
    goal[0] = 0.8;
    let scene = sphere_scene(forearm_middle(&g, &lerp(&start, &goal, 0.5)), 0.06);
    let c = Checker::new(&g, &scene).unwrap();
    assert!(c.is_clear(&start) && c.is_clear(&goal), "the ends are clear");
    assert!(
        !c.certify_straight(&start, &goal).is_clear(),
        "the direct motion collides"
    );
    (robot, c, start, goal)
}

#[test]
fn no_detour_is_claimed_when_the_limits_enclose_the_arm() {
    let (robot, c, start, goal) = rotation_cell();
    let mut limits = *robot.limits();
    for j in 1..6 {
        limits[j] = JointLimit {
            min: start[j] - 0.01,
            max: start[j] + 0.01,
        };
    }
    // With joints 2..6 within 0.01 rad the forearm's middle moves at most a few millimetres off
    // its arc, and the arc passes through the sphere's centre: every motion between the ends
    // collides, so any path claimed would be a checker or planner error.
    let d = search(&c, start, goal, limits, 3);
    assert!(
        d.path.is_err(),
        "a detour was claimed through an enclosed passage: {:?}",
        d.path
    );
}

#[test]
fn a_detour_bends_past_the_obstacle_when_the_joints_are_free() {
    let (robot, c, start, goal) = rotation_cell();
    let limits = *robot.limits();
    for seed in [1, 2, 3] {
        let d = search(&c, start, goal, limits, seed);
        assert_verified(&c, &d, &start, &goal, &format!("rotation, seed {seed}"));
    }
}

/// The spare room around the robot's parts in the wall's opening, metres.
const SPARE: f64 = 0.03;

/// The wall-with-a-window cell on the KUKA-style arm: a base rotation by 1.8 rad across the wall in
/// a working posture (wrist low, bent), the pass posture with the upper arm upright, the forearm
/// level and the wrist straight (OPW model angles (0, 0, pi/2, 0, 0) on joints 2..6, in the
/// preset's joint coordinates); a wall 2 cm thick. `window_passage` asserts what makes it a narrow
/// passage.
fn window_cell() -> (Robot, WindowPassage) {
    let robot = Robot::preset(ROBOT).unwrap();
    let g = RobotGeometry::approximate(&robot);
    let p = robot.opw();
    let model = [0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0];
    let pass: Joints = std::array::from_fn(|i| (model[i] + p.offsets[i]) / f64::from(p.sign_corrections[i]));
    let base = Scene {
        clearance: 0.005,
        ..Scene::empty()
    };
    let posture: Joints = [0.0, -1.1, 1.5, 0.0, 0.7, 0.0];
    let cell = window_passage(&g, &base, &pass, &posture, 0.9, SPARE, 0.02);
    (robot, cell)
}

fn search_checked(c: &Checker, start: Joints, goal: Joints, limits: [JointLimit; 6], seed: u64) -> Detour {
    let settings = DetourSettings {
        seed,
        budget_ms: None,
        max_iterations: 10_000,
        ..Default::default()
    };
    plan_detour_checked(&DetourProblem::new(start, goal, limits), &settings, c).unwrap()
}

#[test]
fn a_detour_through_a_window_in_a_wall_is_found_verified_and_repeatable() {
    let (robot, cell) = window_cell();
    let limits = *robot.limits();
    for seed in [1, 2, 3, 4, 5] {
        let d = search_checked(&cell.open_checker, cell.start, cell.goal, limits, seed);
        let what = format!("window, seed {seed}");
        assert_verified(&cell.open_checker, &d, &cell.start, &cell.goal, &what);
        // where the detour crosses the wall's base angle the arm is in the window: closing it
        // blocks that configuration
        let w = d.waypoints().unwrap();
        let crossing = w
            .windows(2)
            .find_map(|e| {
                let (a, b) = (e[0][0] - cell.pass[0], e[1][0] - cell.pass[0]);
                (a * b <= 0.0 && a != b).then(|| lerp(&e[0], &e[1], a / (a - b)))
            })
            .unwrap_or_else(|| panic!("{what}: the detour does not cross the wall's base angle"));
        assert!(
            !cell.closed_checker.is_clear(&crossing),
            "{what}: the crossing {crossing:?} is not in the window"
        );
        let again = search_checked(&cell.open_checker, cell.start, cell.goal, limits, seed);
        assert_eq!(d.path, again.path, "{what}: the same seed gives the same detour");
        assert_eq!(d.iterations, again.iterations);
    }
}

#[test]
fn no_detour_is_claimed_when_the_window_is_closed() {
    let (robot, cell) = window_cell();
    let limits = *robot.limits();
    for seed in [1, 2] {
        let d = search_checked(&cell.closed_checker, cell.start, cell.goal, limits, seed);
        assert_eq!(
            d.path,
            Err(NotFound::Iterations),
            "seed {seed}: a detour was claimed through a closed wall"
        );
    }
}
