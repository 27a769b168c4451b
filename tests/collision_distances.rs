//! An independent check of the checker's geometry: distances between primitives placed by the
//! chain, computed here another way than parry3d (closed forms, clamping in the box frame, a
//! convex line search for capsules), on random joint vectors; and the clearance rule at its edges
//! (equality, touching).

use ikpath::collision::Checker;
use ikpath::geometry::{PackageResolver, RobotGeometry};
use ikpath::kinematics::fk;
use ikpath::robot::Robot;
use ikpath::scene::Scene;
use nalgebra::{Point3, Rotation3, Vector3};

/// The KUKA KR 6 R700 sixx's chain as a URDF, with `extra` inside links `l2` and `l6`.
fn urdf(l2: &str, l6: &str) -> String {
    let joint = |n: usize, xyz: &str, axis: &str| {
        format!(
            r#"<joint name="a{n}" type="revolute"><origin xyz="{xyz}"/><parent link="l{}"/><child link="l{n}"/>
               <axis xyz="{axis}"/><limit lower="-3" upper="3" effort="0" velocity="6"/></joint>"#,
            n - 1
        )
    };
    let links: String = (0..7)
        .map(|i| match i {
            2 => format!(r#"<link name="l2">{l2}</link>"#),
            6 => format!(r#"<link name="l6">{l6}</link>"#),
            _ => format!(r#"<link name="l{i}"/>"#),
        })
        .collect();
    format!(
        r#"<robot name="kr6">{links}{}{}{}{}{}{}</robot>"#,
        joint(1, "0 0 0.4", "0 0 -1"),
        joint(2, "0.025 0 0", "0 1 0"),
        joint(3, "0.315 0 0", "0 1 0"),
        joint(4, "0 0 0.035", "-1 0 0"),
        joint(5, "0.365 0 0", "0 1 0"),
        joint(6, "0.08 0 0", "-1 0 0")
    )
}

fn model(l2: &str, l6: &str) -> (Robot, RobotGeometry) {
    let text = urdf(l2, l6);
    let robot = Robot::from_urdf_str(&text, "kr6.urdf").unwrap();
    let g = RobotGeometry::from_urdf_str(
        &robot,
        &text,
        "kr6.urdf".as_ref(),
        &PackageResolver::new(".".as_ref(), &[]),
    )
    .unwrap();
    (robot, g)
}

fn scene(text: &str) -> Scene {
    Scene::from_toml_str(
        text,
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/cell.toml")
            .as_path(),
    )
    .unwrap()
}

struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
    fn joints(&mut self) -> [f64; 6] {
        std::array::from_fn(|_| self.range(-3.0, 3.0))
    }
}

/// The one checked pair's exact distance at `q`.
fn distance(c: &Checker, q: &[f64; 6]) -> f64 {
    assert_eq!(c.pair_count(), 1);
    c.clearance(q).closest.unwrap().distance
}

#[test]
fn sphere_sphere() {
    let (robot, g) = model("", "");
    let mut rng = Rng(11);
    for _ in 0..200 {
        let (r1, r2) = (rng.range(0.01, 0.1), rng.range(0.01, 0.2));
        let c = [rng.range(-0.8, 0.8), rng.range(-0.8, 0.8), rng.range(0.0, 1.0)];
        let s = scene(&format!(
            "[[object]]\nname = \"ball\"\nsphere = {{ radius = {r2} }}\npose = [{}, {}, {}, 0, 0, 0]\n\
             [tool]\nname = \"tip\"\nsphere = {{ radius = {r1} }}\npose = [0, 0, 0.05, 0, 0, 0]\n",
            c[0], c[1], c[2]
        ));
        let checker = Checker::new(&g, &s).unwrap();
        let q = rng.joints();
        let t = fk(&robot, &q).unwrap();
        let tip = t.position + t.rotation * Vector3::new(0.0, 0.0, 0.05);
        let want = ((tip - Vector3::from(c)).norm() - r1 - r2).max(0.0);
        let got = distance(&checker, &q);
        assert!((got - want).abs() < 1e-9, "sphere-sphere: {got} vs {want}");
        assert_eq!(checker.is_clear(&q), want > 0.0);
    }
}

#[test]
fn sphere_box_and_sphere_mesh_cube() {
    let (robot, g) = model("", "");
    let mut rng = Rng(12);
    for k in 0..300 {
        let r = rng.range(0.01, 0.1);
        let size = [rng.range(0.05, 0.6), rng.range(0.05, 0.6), rng.range(0.05, 0.6)];
        let c = [rng.range(-0.6, 0.6), rng.range(-0.6, 0.6), rng.range(0.0, 1.0)];
        let rpy = [rng.range(-3.0, 3.0), rng.range(-1.5, 1.5), rng.range(-3.0, 3.0)];
        // the same box as a primitive and as the unit-cube STL scaled to its size
        let shape = if k % 2 == 0 {
            format!("box = [{}, {}, {}]", size[0], size[1], size[2])
        } else {
            format!(
                "mesh = \"meshes/cube.stl\"\nscale = [{}, {}, {}]",
                size[0], size[1], size[2]
            )
        };
        let s = scene(&format!(
            "[[object]]\nname = \"block\"\n{shape}\npose = [{}, {}, {}, {}, {}, {}]\n\
             [tool]\nname = \"tip\"\nsphere = {{ radius = {r} }}\npose = [0, 0, 0, 0, 0, 0]\n",
            c[0], c[1], c[2], rpy[0], rpy[1], rpy[2]
        ));
        let checker = Checker::new(&g, &s).unwrap();
        let q = rng.joints();
        let tip = fk(&robot, &q).unwrap().position;
        // in the box frame: clamp to the half extents
        let rot = Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]);
        let local = rot.inverse() * (tip - Vector3::from(c));
        let h = Vector3::from(size) / 2.0;
        let outside = Vector3::from_fn(|i, _| (local[i].abs() - h[i]).max(0.0));
        let inside = (0..3).all(|i| local[i].abs() <= h[i]);
        let got = distance(&checker, &q);
        if k % 2 == 0 {
            let want = if inside { 0.0 } else { (outside.norm() - r).max(0.0) };
            assert!((got - want).abs() < 1e-9, "sphere-box: {got} vs {want}");
        } else if !inside {
            // a mesh is its surface; outside the cube the distance is the box's
            let want = (outside.norm() - r).max(0.0);
            assert!((got - want).abs() < 1e-6, "sphere-mesh cube: {got} vs {want}");
        }
    }
}

#[test]
fn box_box_along_an_axis() {
    let (robot, g) = model("", "");
    let mut rng = Rng(13);
    for _ in 0..200 {
        let q = rng.joints();
        let t = fk(&robot, &q).unwrap();
        // the tool's box turned so that it is aligned with the base frame at this q
        let [roll, pitch, yaw] = ikpath::kinematics::Pose {
            position: Vector3::zeros(),
            rotation: t.rotation.inverse(),
        }
        .rpy();
        let a = [rng.range(0.02, 0.2), rng.range(0.02, 0.2), rng.range(0.02, 0.2)];
        let b = [rng.range(0.02, 0.4), rng.range(0.3, 0.6), rng.range(0.3, 0.6)];
        let gap = rng.range(-0.05, 0.3);
        let x = t.position.x + a[0] / 2.0 + b[0] / 2.0 + gap;
        let s = scene(&format!(
            "[[object]]\nname = \"block\"\nbox = [{}, {}, {}]\npose = [{x}, {}, {}, 0, 0, 0]\n\
             [tool]\nname = \"tip\"\nbox = [{}, {}, {}]\npose = [0, 0, 0, {roll}, {pitch}, {yaw}]\n",
            b[0], b[1], b[2], t.position.y, t.position.z, a[0], a[1], a[2]
        ));
        let checker = Checker::new(&g, &s).unwrap();
        let want = gap.max(0.0);
        let got = distance(&checker, &q);
        assert!((got - want).abs() < 1e-7, "box-box: {got} vs {want} (gap {gap})");
    }
}

/// Distance between segments by a convex line search: `f(s) = dist(p(s), [q0, q1])` is convex.
fn segments(p0: Point3<f64>, p1: Point3<f64>, q0: Point3<f64>, q1: Point3<f64>) -> f64 {
    let point_segment = |x: Point3<f64>| {
        let d = q1 - q0;
        let t = if d.norm_squared() > 0.0 {
            ((x - q0).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (x - (q0 + d * t)).norm()
    };
    let f = |s: f64| point_segment(p0 + (p1 - p0) * s);
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..200 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if f(m1) <= f(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    f(0.5 * (lo + hi)).min(f(0.0)).min(f(1.0))
}

#[test]
fn capsule_capsule_between_links() {
    let cap = |r: f64, l: f64, xyz: &str, rpy: &str| {
        format!(
            r#"<collision><origin xyz="{xyz}" rpy="{rpy}"/><geometry><capsule radius="{r}" length="{l}"/></geometry></collision>"#
        )
    };
    let (r1, l1, r2, l2) = (0.04, 0.3, 0.03, 0.12);
    let (g2, g6) = (
        cap(r1, l1, "0.15 0 0", "0 1.5707963267948966 0"),
        cap(r2, l2, "0.02 0.01 0", "0.3 0 0"),
    );
    let (_, g) = model(&g2, &g6);
    let checker = Checker::new(&g, &Scene::empty()).unwrap();
    let (i2, i6) = (g.link_index("l2").unwrap(), g.link_index("l6").unwrap());
    let end = |link: usize, frames: &[nalgebra::Isometry3<f64>], half: f64| {
        let o = frames[link] * g.links()[link].collision[0].origin;
        (o * Point3::new(0.0, 0.0, -half), o * Point3::new(0.0, 0.0, half))
    };
    let mut rng = Rng(14);
    let mut close = 0;
    for _ in 0..400 {
        let q = rng.joints();
        let f = g.link_frames(&q);
        let (a0, a1) = end(i2, &f, l1 / 2.0);
        let (b0, b1) = end(i6, &f, l2 / 2.0);
        let want = (segments(a0, a1, b0, b1) - r1 - r2).max(0.0);
        let got = distance(&checker, &q);
        assert!((got - want).abs() < 1e-7, "capsule-capsule: {got} vs {want}");
        close += usize::from(want < 0.05);
    }
    assert!(
        close > 5,
        "the random joint vectors brought the capsules close {close} times only"
    );
}

#[test]
fn cylinder_along_its_local_z() {
    let (robot, g) = model("", "");
    let q = [0.2, -0.5, 0.4, 0.1, 0.6, -0.3];
    let t = fk(&robot, &q).unwrap();
    // a cylinder of length 0.2 along the tool's z, centred 0.1 out; a ball on its axis beyond the cap
    let ball = t.position + t.rotation * Vector3::new(0.0, 0.0, 0.2 + 0.05 + 0.03);
    let s = scene(&format!(
        "[[object]]\nname = \"ball\"\nsphere = {{ radius = 0.05 }}\npose = [{}, {}, {}, 0, 0, 0]\n\
         [tool]\nname = \"torch\"\ncylinder = {{ radius = 0.02, length = 0.2 }}\npose = [0, 0, 0.1, 0, 0, 0]\n",
        ball.x, ball.y, ball.z
    ));
    let checker = Checker::new(&g, &s).unwrap();
    assert!((distance(&checker, &q) - 0.03).abs() < 1e-9);
}

#[test]
fn clearance_rule_at_equality_and_touching() {
    let (robot, g) = model("", "");
    let q = [0.0; 6];
    let tip = fk(&robot, &q).unwrap().position;
    // two spheres of radius 0.1 and 0.05 whose centres are 0.2 apart along the base y axis: d = 0.05 (a
    // gap that floats represent exactly enough for the rule's edge: checked as below, not bitwise)
    let cell = |clearance: f64, gap: f64| {
        let s = scene(&format!(
            "clearance = {clearance}\n[[object]]\nname = \"ball\"\nsphere = {{ radius = 0.1 }}\npose = [{}, {}, {}, 0, 0, 0]\n\
             [tool]\nname = \"tip\"\nsphere = {{ radius = 0.05 }}\npose = [0, 0, 0, 0, 0, 0]\n",
            tip.x,
            tip.y + 0.15 + gap,
            tip.z
        ));
        Checker::new(&g, &s).unwrap()
    };
    let c = cell(0.01, 0.02);
    let p = c.clearance(&q);
    assert!(p.clear && c.is_clear(&q) && (p.closest.unwrap().margin() - 0.01).abs() < 1e-9);
    let c = cell(0.03, 0.02);
    let p = c.clearance(&q);
    assert!(!p.clear && !c.is_clear(&q));
    let v = c.violation(&q).unwrap();
    assert!((v.distance - 0.02).abs() < 1e-9 && v.required == 0.03);
    assert_eq!(c.pair_names(v.pair), ("tip", "ball"));
    // overlapping spheres with clearance 0: distance 0, not clear
    let c = cell(0.0, -0.01);
    assert!(!c.is_clear(&q) && c.clearance(&q).closest.unwrap().distance == 0.0);
    // a positive gap with clearance 0 is clear
    assert!(cell(0.0, 1e-6).is_clear(&q));
}

#[test]
fn allow_removes_a_pair_and_unknown_names_are_refused() {
    let (_, g) = model("", "");
    let s = scene("allow = [[\"tip\", \"ball\"]]\n[[object]]\nname = \"ball\"\nsphere = { radius = 0.1 }\npose = [0, 0, 0, 0, 0, 0]\n\
                   [tool]\nname = \"tip\"\nsphere = { radius = 0.05 }\npose = [0, 0, 0, 0, 0, 0]\n");
    assert_eq!(Checker::new(&g, &s).unwrap().pair_count(), 0);
    let s = scene("allow = [[\"tip\", \"nope\"]]\n[tool]\nname = \"tip\"\nsphere = { radius = 0.05 }\npose = [0, 0, 0, 0, 0, 0]\n");
    let e = Checker::new(&g, &s).unwrap_err().to_string();
    assert_eq!(
        e,
        "invalid setting allow = [tip, nope]: 'nope' is no object, tool or link of robot kr6 in this scene"
    );
    let s = scene("[[object]]\nname = \"l3\"\nsphere = { radius = 0.1 }\npose = [0, 0, 0, 0, 0, 0]\n");
    assert!(Checker::new(&g, &s)
        .unwrap_err()
        .to_string()
        .contains("has a link of that name"));
}
