//! The IRB 2400 with its MoveIt SRDF: at `q = 0` no checked pair is in collision; folding the
//! forearm down into the base is detected, and every self-collision the checker reports is
//! confirmed by a brute-force test of its own (an edge of one mesh piercing a triangle of the
//! other), written here without parry.

use std::path::{Path, PathBuf};

use ikpath::collision::{BodyKind, Checker};
use ikpath::geometry::{RobotGeometry, Shape};
use ikpath::moveit::Srdf;
use ikpath::robot::Robot;
use ikpath::scene::Scene;
use nalgebra::{Point3, Vector3};

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn model() -> (Robot, RobotGeometry) {
    let urdf = repo("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf");
    let robot = Robot::from_file(&urdf).unwrap();
    let srdf = Srdf::from_file(repo(
        "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf",
    ))
    .unwrap();
    let g = RobotGeometry::from_urdf_file(&robot, &urdf, &[])
        .unwrap()
        .with_disabled_pairs(&srdf.disabled_pairs())
        .unwrap();
    (robot, g)
}

/// The triangles of a link's mesh in the base frame at `q`.
fn world_triangles(g: &RobotGeometry, link: &str, q: &[f64; 6]) -> Vec<[Point3<f64>; 3]> {
    let i = g.link_index(link).unwrap();
    let f = g.link_frames(q)[i] * g.links()[i].collision[0].origin;
    let Shape::Mesh(m) = &g.links()[i].collision[0].shape else {
        panic!()
    };
    m.triangles()
        .iter()
        .map(|t| t.map(|k| f * Point3::from(m.vertices()[k as usize])))
        .collect()
}

/// Whether segment `p q` crosses triangle `t` (Moller-Trumbore on the segment's parameter).
fn pierces(p: Point3<f64>, q: Point3<f64>, t: &[Point3<f64>; 3]) -> bool {
    let d: Vector3<f64> = q - p;
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let h = d.cross(&e2);
    let a = e1.dot(&h);
    if a.abs() < 1e-15 {
        return false;
    }
    let f = 1.0 / a;
    let s = p - t[0];
    let u = f * s.dot(&h);
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let qv = s.cross(&e1);
    let v = f * d.dot(&qv);
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    let k = f * e2.dot(&qv);
    (0.0..=1.0).contains(&k)
}

/// Two triangle meshes intersect when an edge of one pierces a triangle of the other.
fn meshes_intersect(a: &[[Point3<f64>; 3]], b: &[[Point3<f64>; 3]]) -> bool {
    let hit = |x: &[[Point3<f64>; 3]], y: &[[Point3<f64>; 3]]| {
        x.iter()
            .any(|t| (0..3).any(|e| y.iter().any(|u| pierces(t[e], t[(e + 1) % 3], u))))
    };
    hit(a, b) || hit(b, a)
}

#[test]
fn no_self_collision_at_zero() {
    let (_, g) = model();
    let c = Checker::new(&g, &Scene::empty()).unwrap();
    let p = c.clearance(&[0.0; 6]);
    assert!(p.clear, "{:?}", p.closest.map(|d| (c.pair_names(d.pair), d.distance)));
    // every checked pair at zero is apart by a real gap
    assert!(p.closest.unwrap().distance > 0.01, "{:?}", p.closest);
    // and the brute-force test agrees pair by pair
    for (i, j) in g.self_pairs() {
        let (a, b) = (&g.links()[i].name, &g.links()[j].name);
        assert!(
            !meshes_intersect(&world_triangles(&g, a, &[0.0; 6]), &world_triangles(&g, b, &[0.0; 6])),
            "{a}-{b}"
        );
    }
}

#[test]
fn folding_the_forearm_into_the_base_is_detected_and_real() {
    let (robot, g) = model();
    let c = Checker::new(&g, &Scene::empty()).unwrap();
    let mut folded = 0;
    let mut within_limits = 0;
    // shoulder and elbow over a grid of full turns, the wrist bent: the forearm and wrist swing
    // down past the base
    for i in 0..=36 {
        for j in 0..=36 {
            let q2 = -std::f64::consts::PI + i as f64 * std::f64::consts::PI / 18.0;
            let q3 = -std::f64::consts::PI + j as f64 * std::f64::consts::PI / 18.0;
            let q = [0.0, q2, q3, 0.0, 1.0, 0.0];
            let Some(v) = c.violation(&q) else { continue };
            let (a, b) = c.pair_names(v.pair);
            assert_eq!(c.pair_kinds(v.pair), (BodyKind::Link, BodyKind::Link));
            // every reported self-collision is one the brute-force test finds too (an overlap: the
            // clearance is 0, so a violation is a distance of 0)
            assert_eq!(v.distance, 0.0);
            assert!(
                meshes_intersect(&world_triangles(&g, a, &q), &world_triangles(&g, b, &q)),
                "reported {a}-{b} at {q:?}, but no edge pierces a triangle"
            );
            if ["base_link", "link_1"].contains(&a) {
                folded += 1;
                within_limits += usize::from(robot.within_limits(&q, ikpath::robot::LimitSet::Table1));
            }
        }
    }
    assert!(folded >= 10, "only {folded} folded configurations detected");
    println!("{folded} folded configurations detected, {within_limits} of them within the URDF's limits");
}

#[test]
fn every_clear_grid_pose_has_no_intersection_by_brute_force() {
    let (_, g) = model();
    let c = Checker::new(&g, &Scene::empty()).unwrap();
    // a coarse grid: the checker's "clear" is never a brute-force intersection
    for i in 0..8 {
        for j in 0..8 {
            let q = [0.0, -3.0 + 0.8 * i as f64, -3.0 + 0.8 * j as f64, 0.7, 1.2, 0.0];
            if c.is_clear(&q) {
                for (a, b) in g.self_pairs() {
                    let (a, b) = (&g.links()[a].name, &g.links()[b].name);
                    assert!(
                        !meshes_intersect(&world_triangles(&g, a, &q), &world_triangles(&g, b, &q)),
                        "{a}-{b} at {q:?}"
                    );
                }
            }
        }
    }
}
