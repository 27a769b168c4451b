//! The checker's fast queries against its exhaustive reference, on seeded random joint vectors:
//! the IRB 2400 with its own collision meshes in the benchmark cell (a table, a post, a ring mesh
//! of 3000 triangles, a torch), at clearance 0 and at clearances of a centimetre and 5 mm, and the
//! approximate capsule models of presets in a cell of primitives and a mesh. For every joint
//! vector:
//! - `is_clear` and `violation` give the verdict of every pair's exact distance
//!   (`pair_distances`: no broad phase, every part pair's narrow phase);
//! - `violation` names the first violating pair in pair order, with a violating distance no
//!   smaller than that pair's exact one;
//! - `clearance` finds the smallest margin of all pairs (to 1e-9 m), with its pair where that
//!   minimum is unique.
//!
//! A joint vector where some pair's margin is within 1e-9 m of its clearance is ambiguous for two
//! narrow phases that differ by rounding; those are counted and must be rare. Case counts come
//! from `IKPATH_CASES` (per robot and scene).

use std::sync::Arc;

use ikpath::collision::{Checker, PairDistance};
use ikpath::geometry::{Placed, RobotGeometry, Shape};
use ikpath::robot::{Joints, Robot};
use ikpath::scene::{Scene, SceneObject};

#[path = "../benches/support/irb2400_cell.rs"]
mod irb2400_cell;
use irb2400_cell::{cell, iso, torus, Rng};

fn cases(default: usize) -> usize {
    std::env::var("IKPATH_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// How far apart two narrow phases may put one distance, metres.
const TOL: f64 = 1e-9;

/// Checks one joint vector; `false` when it is ambiguous (a margin within [`TOL`] of 0).
fn agree(checker: &Checker, q: &Joints, what: &str) -> bool {
    let all: Vec<PairDistance> = checker.pair_distances(q);
    assert_eq!(all.len(), checker.pair_count());
    // a distance within TOL of its clearance, or of touching, is not decided the same way by two
    // narrow phases that differ by rounding (a distance of exactly 0 is an intersection)
    if all
        .iter()
        .any(|d| d.distance > 0.0 && (d.margin().abs() <= TOL || d.distance <= TOL))
    {
        return false;
    }
    let clear = all.iter().all(|d| !d.violates());
    assert_eq!(
        checker.is_clear(q),
        clear,
        "{what}: is_clear at {q:?}; exhaustive {all:?}"
    );
    let first = all.iter().find(|d| d.violates());
    match (checker.violation(q), first) {
        (None, None) => {}
        (Some(v), Some(f)) => {
            assert_eq!(v.pair, f.pair, "{what}: first violating pair at {q:?}");
            assert!(v.violates(), "{what}: a violation that does not violate: {v:?}");
            assert!(
                v.distance >= f.distance - TOL,
                "{what}: violation distance {} below the pair's exact {} at {q:?}",
                v.distance,
                f.distance
            );
        }
        (v, f) => panic!("{what}: violation {v:?}, exhaustive first violation {f:?} at {q:?}"),
    }
    let c = checker.clearance(q);
    assert_eq!(c.clear, clear, "{what}: clearance().clear at {q:?}");
    let min = all.iter().map(|d| d.margin()).fold(f64::INFINITY, f64::min);
    let closest = c.closest.expect("pairs are checked");
    assert!(
        (closest.margin() - min).abs() <= TOL,
        "{what}: clearance margin {} against the exhaustive minimum {min} at {q:?}",
        closest.margin()
    );
    let at_min: Vec<usize> = all.iter().filter(|d| d.margin() <= min + TOL).map(|d| d.pair).collect();
    if at_min.len() == 1 {
        assert_eq!(closest.pair, at_min[0], "{what}: closest pair at {q:?}");
    }
    true
}

fn run(checker: &Checker, robot: &Robot, seed: u64, n: usize, what: &str) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut clear, mut ambiguous) = (0, 0);
    for _ in 0..n {
        let q = rng.within(robot);
        if agree(checker, &q, what) {
            clear += usize::from(checker.is_clear(&q));
        } else {
            ambiguous += 1;
        }
    }
    assert!(ambiguous * 100 <= n.max(100), "{what}: {ambiguous} ambiguous of {n}");
    (clear, ambiguous)
}

#[test]
fn fast_queries_equal_the_exhaustive_ones_on_the_irb2400_cell() {
    let c = cell();
    let n = cases(400);
    for (clearance, self_clearance) in [(0.0, 0.0), (0.01, 0.005)] {
        let mut scene = c.scene.clone();
        scene.clearance = clearance;
        scene.self_clearance = self_clearance;
        let checker = Checker::new(&c.geometry, &scene).unwrap();
        let what = format!("IRB 2400 cell at clearance {clearance} / {self_clearance}");
        let (clear, _) = run(&checker, &c.robot, 0x5eed_0001, n, &what);
        // both verdicts occur, so both sides of every comparison are exercised
        assert!(clear > 0 && clear < n, "{what}: {clear} clear of {n}");
    }
}

/// A cell of primitives and a mesh scaled to the robot's reach, with a tool.
fn primitive_cell(robot: &Robot) -> Scene {
    let p = robot.opw();
    let reach = p.c2 + p.a2.hypot(p.c3);
    let object = |name: &str, shape: Shape, xyz: [f64; 3], rpy: [f64; 3]| SceneObject {
        name: name.into(),
        placed: Placed::new(shape, iso(xyz.map(|x| x * reach), rpy)),
        file: None,
    };
    Scene {
        source: "test cell".into(),
        clearance: 0.01 * reach,
        self_clearance: 0.005 * reach,
        allow: vec![],
        objects: vec![
            object(
                "table",
                Shape::Box {
                    size: [0.5 * reach, reach, 0.05 * reach],
                },
                [0.7, 0.0, 0.2],
                [0.0, 0.0, 0.3],
            ),
            object(
                "post",
                Shape::Cylinder {
                    radius: 0.06 * reach,
                    length: reach,
                },
                [0.0, 0.7, 0.5],
                [0.2, 0.0, 0.0],
            ),
            object(
                "ball",
                Shape::Sphere { radius: 0.1 * reach },
                [-0.5, -0.4, 0.6],
                [0.0; 3],
            ),
            object(
                "ring",
                Shape::Mesh(Arc::new(torus(40, 16, 0.2 * reach, 0.03 * reach))),
                [0.6, -0.2, 0.6],
                [1.2, 0.3, 0.0],
            ),
        ],
        tool: Some(object(
            "torch",
            Shape::Cylinder {
                radius: 0.015 * reach,
                length: 0.1 * reach,
            },
            [0.0, 0.0, 0.05],
            [0.0; 3],
        )),
    }
}

#[test]
fn fast_queries_equal_the_exhaustive_ones_on_capsule_robots() {
    let n = cases(400);
    for (k, name) in ["akb-irv1", "kuka-kr6-r700-sixx", "staubli-tx40"].iter().enumerate() {
        let robot = Robot::preset(name).unwrap();
        let checker = Checker::new(&RobotGeometry::approximate(&robot), &primitive_cell(&robot)).unwrap();
        assert!(checker.is_approximate());
        let what = format!("{name} (capsules)");
        let (clear, _) = run(&checker, &robot, 0x5eed_0100 + k as u64, n, &what);
        assert!(clear > 0 && clear < n, "{what}: {clear} clear of {n}");
    }
}

/// Motions certified clear between clear joint vectors of the IRB 2400 cell stay clear when
/// re-sampled densely (the certificate's early outs on the convex hulls bound the meshes'
/// distances from below); the samples are checked by `clearance`, which the tests above hold to
/// the exhaustive reference.
#[test]
fn certified_motions_are_clear_when_resampled_on_the_irb2400_cell() {
    let c = cell();
    let mut scene = c.scene.clone();
    scene.clearance = 0.01;
    let checker = Checker::new(&c.geometry, &scene).unwrap();
    let mut rng = Rng(0x5eed_0200);
    let (mut certified, mut tried) = (0, 0);
    while tried < cases(40) {
        let a = rng.within(&c.robot);
        if !checker.is_clear(&a) {
            continue;
        }
        // a short motion from a clear joint vector, up to half a radian per joint
        let b: Joints = std::array::from_fn(|j| a[j] + (rng.unit() - 0.5));
        tried += 1;
        if !checker.certify_straight(&a, &b).is_clear() {
            continue;
        }
        certified += 1;
        for s in 0..=200 {
            let t = s as f64 / 200.0;
            let q: Joints = std::array::from_fn(|j| a[j] + t * (b[j] - a[j]));
            let worst = checker.clearance(&q).closest.map_or(f64::INFINITY, |d| d.margin());
            assert!(
                worst >= -TOL,
                "certified motion {a:?} -> {b:?} has margin {worst} at s = {t}"
            );
        }
    }
    assert!(certified > 0, "no motion certified of {tried}");
}
