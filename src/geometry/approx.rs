//! The approximate geometry of a robot without meshes: capsules along the OPW chain.
//!
//! The rule, from the OPW parameters alone (metres): with the arm's reach `L = c2 + sqrt(a2^2 +
//! c3^2)` the arm radius is `r = L / 15` (about 0.1 m for an arm of 1.5 m reach), the wrist's
//! `0.6 r`, the flange's `0.5 r`, the base's `1.5 r`. The links, each in its body's frame
//! ([`super::Chain::from_robot`]'s joint frames):
//! - `base_link` (body 0): a cylinder of radius `1.5 r` along the base axis from the base plane
//!   `z = 0` up to `c1 / 2` (flat at the bottom, so that a floor at `z = 0` touches it and
//!   nothing else);
//! - `link_1` (body 1, the turret): a capsule of radius `r` along the base axis from
//!   `max(c1 / 2, r)` to `c1`, and one from there to joint 2's axis point `A = (a1, b, c1)`;
//! - `link_2` (body 2, the upper arm): a capsule of radius `r` from `A` to joint 3's axis point
//!   `B` (`c2` along the arm);
//! - `link_3` (body 3, the elbow): a capsule of radius `r` over the elbow offset `a2`;
//! - `link_4` (body 4, the forearm): a capsule of radius `r` from the elbow point towards the
//!   wrist centre `C`, ending `r` short of it (so that its end cap reaches `C`, and the wrist is
//!   `link_5`'s);
//! - `link_5` (body 5, the wrist): a capsule of radius `0.6 r` from `C` to the flange (`c4`);
//! - `link_6` (body 6, the flange): a capsule of radius `0.5 r` over the last half of `c4`
//!   (a sphere at the flange when `c4 = 0`).
//!
//! Segments of zero length are spheres. This is not the robot's shape: it is a documented
//! stand-in so that every robot can be checked, and every model built from it is flagged
//! approximate. Capsules of links two joints apart overlap where the joint between them is short
//! (the elbow offset); such pairs are never checked in an approximate model when they touch at the
//! zero joint vector, as MoveIt's setup assistant disables the pairs in collision in the default
//! pose.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use super::link::Link;
use super::shape::{Placed, Shape};
use crate::robot::Robot;

/// A capsule between two points of one frame.
fn capsule(a: Point3<f64>, b: Point3<f64>, radius: f64) -> Placed {
    let d = b - a;
    let length = d.norm();
    let rotation = if length > 0.0 {
        UnitQuaternion::rotation_between(&Vector3::z(), &d).unwrap_or_else(|| {
            // d points along -z: any half turn about a horizontal axis
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
        })
    } else {
        UnitQuaternion::identity()
    };
    let mid = nalgebra::center(&a, &b);
    Placed::new(
        Shape::Capsule { radius, length },
        Isometry3::from_parts(Translation3::from(mid.coords), rotation),
    )
}

/// The links of the approximate model of `robot`.
pub(super) fn links(robot: &Robot) -> Vec<Link> {
    let p = robot.opw();
    let reach = p.c2 + p.a2.hypot(p.c3);
    let r = reach / 15.0;
    let o = Point3::origin();
    let pt = |x: f64, y: f64, z: f64| Point3::new(x, y, z);
    let link = |name: &str, body: usize, collision: Vec<Placed>| Link {
        name: name.to_string(),
        body,
        offset: Isometry3::identity(),
        collision,
        visual: Vec::new(),
    };
    let base_h = p.c1 / 2.0;
    let base = Placed::new(
        Shape::Cylinder {
            radius: 1.5 * r,
            length: base_h.max(r),
        },
        Isometry3::translation(0.0, 0.0, base_h.max(r) / 2.0),
    );
    let turret_from = pt(0.0, 0.0, base_h.max(r));
    let turret_to = pt(0.0, 0.0, p.c1.max(base_h.max(r)));
    let mut turret = vec![capsule(turret_from, turret_to, r)];
    if p.a1 != 0.0 || p.b != 0.0 {
        turret.push(capsule(turret_to, pt(p.a1, p.b, p.c1), r));
    }
    vec![
        link("base_link", 0, vec![base]),
        link("link_1", 1, turret),
        // bodies 2 .. 6 sit at the joint frames of the chain: A, B, the elbow point, C, the flange
        link("link_2", 2, vec![capsule(o, pt(0.0, 0.0, p.c2), r)]),
        link("link_3", 3, vec![capsule(o, pt(p.a2, 0.0, 0.0), r)]),
        link(
            "link_4",
            4,
            vec![capsule(o, pt(0.0, 0.0, (p.c3.abs() - r).max(0.0).copysign(p.c3)), r)],
        ),
        link("link_5", 5, vec![capsule(o, pt(0.0, 0.0, p.c4), 0.6 * r)]),
        link("link_6", 6, vec![capsule(pt(0.0, 0.0, -p.c4 / 2.0), o, 0.5 * r)]),
    ]
}
