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
//!   forearm level): around the base, turret and upper arm, and the window the forearm and wrist
//!   pass through, 3 cm to spare around each. A detour through the window is found for several
//!   seeds, verified as above and repeatable; with the window closed (its panes added) none is
//!   claimed.

use ikpath::collision::Checker;
use ikpath::detour::{plan_detour, plan_detour_checked, Detour, DetourProblem, DetourSettings, NotFound};
use ikpath::geometry::{Placed, RobotGeometry, Shape};
use ikpath::kinematics::{fk, ik};
use ikpath::robot::{JointLimit, Joints, Robot};
use ikpath::scene::{Scene, SceneObject};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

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

/// Points whose convex hull, widened by the returned radius, holds `p`'s shape when `p` is placed
/// in `frame`.
fn hull(p: &Placed, frame: &Isometry3<f64>) -> (Vec<Point3<f64>>, f64) {
    let at = |v: [f64; 3]| frame * (p.origin * Point3::from(v));
    let corners = |h: [f64; 3]| -> Vec<Point3<f64>> {
        (0..8)
            .map(|i| {
                let s = |bit: usize, x: f64| if i & bit == 0 { -x } else { x };
                at([s(1, h[0]), s(2, h[1]), s(4, h[2])])
            })
            .collect()
    };
    match &p.shape {
        Shape::Box { size } => (corners(size.map(|x| x / 2.0)), 0.0),
        Shape::Cylinder { radius, length } => (corners([*radius, *radius, length / 2.0]), 0.0),
        Shape::Sphere { radius } => (vec![at([0.0; 3])], *radius),
        Shape::Capsule { radius, length } => (
            vec![at([0.0, 0.0, -length / 2.0]), at([0.0, 0.0, length / 2.0])],
            *radius,
        ),
        Shape::Mesh(m) => (m.vertices().iter().map(|v| at(*v)).collect(), 0.0),
    }
}

/// Every collision shape of the robot at `q`, the links' and the tool's (which rides on body 6),
/// as its body and [`hull`].
fn robot_parts(g: &RobotGeometry, tool: Option<&Placed>, q: &Joints) -> Vec<(usize, Vec<Point3<f64>>, f64)> {
    let frames = g.link_frames(q);
    let mut out = Vec::new();
    for (l, f) in g.links().iter().zip(&frames) {
        for p in &l.collision {
            let (points, radius) = hull(p, f);
            out.push((l.body, points, radius));
        }
    }
    if let Some(t) = tool {
        let (points, radius) = hull(t, &g.chain().tool(q));
        out.push((6, points, radius));
    }
    out
}

/// A rectangle in the wall's plane: `x` along the wall from the base axis, `z` up (metres).
#[derive(Debug, Clone, Copy)]
struct Rect {
    x: (f64, f64),
    z: (f64, f64),
}

impl Rect {
    const EMPTY: Rect = Rect {
        x: (f64::INFINITY, f64::NEG_INFINITY),
        z: (f64::INFINITY, f64::NEG_INFINITY),
    };

    fn holds(&self, x: f64, z: f64) -> bool {
        (self.x.0..=self.x.1).contains(&x) && (self.z.0..=self.z.1).contains(&z)
    }

    fn widened(self, x: f64, z: f64, by: f64) -> Rect {
        Rect {
            x: (self.x.0.min(x - by), self.x.1.max(x + by)),
            z: (self.z.0.min(z - by), self.z.1.max(z + by)),
        }
    }
}

/// A wall of thin boxes with one window, built by [`window_wall`].
struct WindowWall {
    /// The wall's boxes (the window open).
    wall: Vec<SceneObject>,
    /// The boxes that close the window.
    panes: Vec<SceneObject>,
    /// The wall's plane: its direction along the wall from the base axis (horizontal).
    along: Vector3<f64>,
    /// The opening around the base and turret (their radius about the axis, both sides), the
    /// upper arm and the elbow.
    around_base: Vec<Rect>,
    /// The window: around the forearm, the wrist and the flange with the tool.
    window: Vec<Rect>,
}

/// The wall through the base axis in the plane of the arm at `pass`, which every base rotation
/// from one side of that plane to the other must cross (the arm's chain, `b = 0`, lies in a plane
/// of the base axis at every configuration, so at the wall's base angle the whole chain from
/// shoulder to wrist lies in the wall's middle plane). The wall reaches beyond anything the robot
/// can reach, on both sides of the base, above and below: a bound from the robot's own geometry,
/// the distances between consecutive joint origins (fixed) plus each body's extent from its
/// joint. It is open, with `spare` metres to spare around the robot's parts in the wall's plane,
/// in one rectangle per body: around the base and turret at every base angle (their radius about
/// the axis), and around the upper arm and the elbow at `pass`; and the window, around the
/// forearm, the wrist and the flange with the tool at `pass`. Everything else is boxes
/// `thickness` thick: the cells of the grid of the rectangles' edges, merged.
fn window_wall(g: &RobotGeometry, tool: Option<&Placed>, pass: &Joints, spare: f64, thickness: f64) -> WindowWall {
    let bodies = g.chain().frames(pass);
    let wrist = bodies[5].translation.vector;
    let along = Vector3::new(wrist.x, wrist.y, 0.0).normalize();
    let parts = robot_parts(g, tool, pass);
    let of_body = |k: usize| parts.iter().filter(move |(b, _, _)| *b == k);
    let bound = |k: usize| {
        of_body(k).fold(Rect::EMPTY, |r, (_, points, radius)| {
            points
                .iter()
                .fold(r, |r, p| r.widened(p.coords.dot(&along), p.z, radius + spare))
        })
    };
    let turret_radius = parts
        .iter()
        .filter(|(b, _, _)| *b <= 1)
        .flat_map(|(_, points, radius)| points.iter().map(move |p| p.x.hypot(p.y) + radius))
        .fold(0.0, f64::max);
    let turret = Rect {
        x: (-turret_radius - spare, turret_radius + spare),
        z: (bound(0).z.0.min(bound(1).z.0), bound(0).z.1.max(bound(1).z.1)),
    };
    let around_base = vec![turret, bound(2), bound(3)];
    let window: Vec<Rect> = (4..7).map(bound).collect();
    // the reach: a point of body k is within the joint distances up to joint k plus its distance
    // from joint k, at every configuration
    let (mut chain, mut reach) = (0.0, 0.0_f64);
    for (k, frame) in bodies.iter().enumerate() {
        let joint = Point3::from(frame.translation.vector);
        let extent = of_body(k)
            .flat_map(|(_, points, radius)| points.iter().map(move |p| (p - joint).norm() + radius))
            .fold(0.0, f64::max);
        reach = reach.max(chain + extent);
        if let Some(next) = bodies.get(k + 1) {
            chain += (next.translation.vector - frame.translation.vector).norm();
        }
    }
    let outer = reach + spare;
    let opening: Vec<Rect> = around_base.iter().chain(&window).copied().collect();
    let edges = |f: &dyn Fn(&Rect) -> [f64; 2]| {
        let mut e: Vec<f64> = opening.iter().flat_map(f).chain([-outer, outer]).collect();
        e.sort_by(f64::total_cmp);
        // edges that differ by rounding only (the same joint's offset reached two ways) are one
        e.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        e
    };
    let xs = edges(&|r| [r.x.0, r.x.1]);
    let zs = edges(&|r| [r.z.0, r.z.1]);
    let slab = |name: String, x: (f64, f64), z: (f64, f64)| SceneObject {
        name,
        placed: Placed::new(
            Shape::Box {
                size: [x.1 - x.0, thickness, z.1 - z.0],
            },
            Isometry3::from_parts(
                Translation3::from(along * ((x.0 + x.1) / 2.0) + Vector3::z() * ((z.0 + z.1) / 2.0)),
                UnitQuaternion::from_euler_angles(0.0, 0.0, along.y.atan2(along.x)),
            ),
        ),
        file: None,
    };
    // the grid's cells for which `solid` holds (at their centres): runs along x, then runs of the
    // same extent in consecutive rows, merged
    let boxes = |solid: &dyn Fn(f64, f64) -> bool, name: &str| {
        let mut runs: Vec<((f64, f64), (f64, f64))> = Vec::new();
        for z in zs.windows(2) {
            let mut run: Option<(f64, f64)> = None;
            for x in xs.windows(2) {
                if solid((x[0] + x[1]) / 2.0, (z[0] + z[1]) / 2.0) {
                    run = Some((run.map_or(x[0], |r| r.0), x[1]));
                } else if let Some(r) = run.take() {
                    runs.push((r, (z[0], z[1])));
                }
            }
            runs.extend(run.map(|r| (r, (z[0], z[1]))));
        }
        let mut merged: Vec<((f64, f64), (f64, f64))> = Vec::new();
        for (x, z) in runs {
            match merged.iter_mut().find(|(mx, mz)| *mx == x && mz.1 == z.0) {
                Some(m) => m.1 .1 = z.1,
                None => merged.push((x, z)),
            }
        }
        merged
            .into_iter()
            .enumerate()
            .map(|(i, (x, z))| slab(format!("{name} {i}"), x, z))
            .collect::<Vec<_>>()
    };
    let inside = |rs: &[Rect], x: f64, z: f64| rs.iter().any(|r| r.holds(x, z));
    WindowWall {
        wall: boxes(&|x, z| !inside(&opening, x, z), "wall"),
        panes: boxes(&|x, z| inside(&window, x, z) && !inside(&around_base, x, z), "pane"),
        along,
        around_base,
        window,
    }
}

/// The spare room around the robot's parts in the wall's opening, metres.
const SPARE: f64 = 0.03;

/// The wall-with-a-window cell: the checker with the window open and with it closed, the ends of
/// a base rotation through the wall's plane, and the pass posture.
struct WindowCell {
    robot: Robot,
    open: Checker,
    closed: Checker,
    start: Joints,
    goal: Joints,
    pass: Joints,
}

/// At `q` with joint 1 set to `base`.
fn turned(q: &Joints, base: f64) -> Joints {
    let mut out = *q;
    out[0] = base;
    out
}

fn window_cell() -> WindowCell {
    let robot = Robot::preset(ROBOT).unwrap();
    let g = RobotGeometry::approximate(&robot);
    // Upper arm upright, forearm level and the wrist straight: OPW model angles (0, 0, pi/2, 0, 0)
    // on joints 2..6, in the preset's joint coordinates.
    let p = robot.opw();
    let model = [0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0];
    let pass: Joints = std::array::from_fn(|i| (model[i] + p.offsets[i]) / f64::from(p.sign_corrections[i]));
    let bodies = g.chain().frames(&pass);
    let at = |k: usize| bodies[k].translation.vector;
    assert!(
        (at(3).x - at(2).x).abs() < 1e-12,
        "the upper arm is upright at the pass"
    );
    assert!((at(5).z - at(4).z).abs() < 1e-12, "the forearm is level at the pass");
    let w = window_wall(&g, None, &pass, SPARE, 0.02);
    let normal = Vector3::z().cross(&w.along);
    assert!(
        (1..7).all(|k| at(k).dot(&normal).abs() < 1e-12),
        "the chain lies in the wall's plane at the pass"
    );
    let reach_x = |rs: &[Rect]| rs.iter().map(|r| r.x.1).fold(f64::NEG_INFINITY, f64::max);
    assert!(
        reach_x(&w.window) > reach_x(&w.around_base) + 0.1,
        "the window reaches out of the opening around the base"
    );
    let scene = |objects: Vec<SceneObject>| Scene {
        clearance: 0.005,
        objects,
        ..Scene::empty()
    };
    let open = Checker::new(&g, &scene(w.wall.clone())).unwrap();
    let closed = Checker::new(&g, &scene([w.wall.clone(), w.panes.clone()].concat())).unwrap();
    // a base rotation by 1.8 rad across the wall in a working posture (wrist low, bent)
    let posture: Joints = [0.0, -1.1, 1.5, 0.0, 0.7, 0.0];
    let (start, goal) = (turned(&posture, pass[0] - 0.9), turned(&posture, pass[0] + 0.9));
    for c in [&open, &closed] {
        assert!(
            c.is_clear(&start) && c.is_clear(&goal),
            "the ends are clear (the base is off the wall)"
        );
        assert!(
            !c.is_clear(&lerp(&start, &goal, 0.5)),
            "the direct motion collides where it crosses the wall"
        );
    }
    // A detour exists: into the pass posture, through the window, out of it (re-sampled at 2000
    // points per edge; the detours the planner finds are also certified)
    let witness = [start, turned(&pass, start[0]), turned(&pass, goal[0]), goal];
    for (k, e) in witness.windows(2).enumerate() {
        for i in 0..=2000 {
            let q = lerp(&e[0], &e[1], i as f64 / 2000.0);
            assert!(
                open.is_clear(&q),
                "the way through the window, edge {k}, collides at {q:?}"
            );
        }
    }
    // The window is narrow: with the forearm tilted so that the wrist centre moves by twice the
    // spare room, up or down, the arm hits the wall at the wall's base angle; with the window
    // closed the pass posture does.
    let tilt = 2.0 * SPARE / (at(5) - at(3)).norm();
    for sign in [-1.0, 1.0] {
        let mut q = pass;
        q[2] += sign * tilt;
        assert!(
            !open.is_clear(&q),
            "the forearm tilted by {:.3} rad passes",
            sign * tilt
        );
    }
    assert!(
        open.is_clear(&pass) && !closed.is_clear(&pass),
        "the arm passes through the window"
    );
    WindowCell {
        robot,
        open,
        closed,
        start,
        goal,
        pass,
    }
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
    let cell = window_cell();
    let limits = *cell.robot.limits();
    for seed in [1, 2, 3, 4, 5] {
        let d = search_checked(&cell.open, cell.start, cell.goal, limits, seed);
        let what = format!("window, seed {seed}");
        assert_verified(&cell.open, &d, &cell.start, &cell.goal, &what);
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
            !cell.closed.is_clear(&crossing),
            "{what}: the crossing {crossing:?} is not in the window"
        );
        let again = search_checked(&cell.open, cell.start, cell.goal, limits, seed);
        assert_eq!(d.path, again.path, "{what}: the same seed gives the same detour");
        assert_eq!(d.iterations, again.iterations);
    }
}

#[test]
fn no_detour_is_claimed_when_the_window_is_closed() {
    let cell = window_cell();
    let limits = *cell.robot.limits();
    for seed in [1, 2] {
        let d = search_checked(&cell.closed, cell.start, cell.goal, limits, seed);
        assert_eq!(
            d.path,
            Err(NotFound::Iterations),
            "seed {seed}: a detour was claimed through a closed wall"
        );
    }
}
