//! The continuous motion certificate against the pose check: every motion certified clear is
//! clear at 2000 samples and at the certificate's own step points; every reported collision is a
//! real violation at its `s`; a motion whose two ends are clear but which passes through an
//! obstacle is reported colliding (a vertex-only check would pass it); the two-ended sample bound
//! and a general motion with its own travel bound agree with dense sampling.

use std::path::{Path, PathBuf};

use ikpath::collision::{Checker, JointMotion, MotionStatus, Straight};
use ikpath::geometry::RobotGeometry;
use ikpath::moveit::Srdf;
use ikpath::robot::Robot;
use ikpath::scene::Scene;

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn irb2400_cell() -> (Robot, Checker) {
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
    let scene = Scene::from_file(repo("tests/data/cells/irb2400_cell.toml")).unwrap();
    let c = Checker::new(&g, &scene).unwrap();
    (robot, c)
}

struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn within(&mut self, robot: &Robot) -> [f64; 6] {
        let l = robot.limits();
        std::array::from_fn(|i| {
            let (a, b) = (l[i].min.max(-3.2), l[i].max.min(3.2));
            a + (b - a) * self.unit()
        })
    }
}

fn cases() -> usize {
    std::env::var("IKPATH_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(150)
}

/// Dense samples of a certified-clear motion are clear; a reported collision is real.
fn check_against_samples(c: &Checker, m: &impl JointMotion, what: &str) -> MotionStatus {
    let cert = c.certify(m);
    match cert.status {
        MotionStatus::Clear { .. } => {
            for k in 0..=2000 {
                let s = k as f64 / 2000.0;
                assert!(
                    c.is_clear(&m.at(s)),
                    "{what}: certified clear, but s = {s} is not: {:?}",
                    c.violation(&m.at(s))
                );
            }
            for &s in &cert.points {
                assert!(
                    c.is_clear(&m.at(s)),
                    "{what}: certified clear, but its own step point s = {s} is not"
                );
            }
            assert!(cert.points.windows(2).all(|w| w[0] < w[1]) && cert.points[0] == 0.0);
        }
        MotionStatus::Collides { s, at } => {
            let v = c.violation(&m.at(s));
            assert!(
                v.is_some(),
                "{what}: reported colliding at s = {s} ({at:?}), but the pose check finds it clear"
            );
            assert!(at.violates());
        }
        MotionStatus::NotCertified { .. } => {}
    }
    cert.status
}

#[test]
fn certified_motions_are_clear_when_resampled_densely() {
    let (robot, c) = irb2400_cell();
    let mut rng = Rng(0xc0ffee);
    let (mut clear, mut collide, mut other) = (0, 0, 0);
    let mut tries = 0;
    while clear + collide < cases() && tries < 20 * cases() {
        tries += 1;
        let a = rng.within(&robot);
        if !c.is_clear(&a) {
            continue;
        }
        // a motion of up to about a radian per joint
        let b: [f64; 6] = std::array::from_fn(|i| a[i] + (rng.unit() * 2.0 - 1.0) * 1.2);
        if !c.is_clear(&b) {
            continue;
        }
        match check_against_samples(&c, &Straight { from: a, to: b }, &format!("{a:?} -> {b:?}")) {
            MotionStatus::Clear { .. } => clear += 1,
            MotionStatus::Collides { .. } => collide += 1,
            MotionStatus::NotCertified { .. } => other += 1,
        }
    }
    // both outcomes occur in this cell (the test would prove nothing otherwise)
    assert!(
        clear >= cases() / 4 && collide >= 5,
        "clear {clear}, collide {collide}, not certified {other}"
    );
    assert!(other <= (clear + collide) / 20, "too many not certified: {other}");
}

#[test]
fn clear_ends_with_an_obstacle_between_are_reported_colliding() {
    let (_, c) = irb2400_cell();
    // the arm reaching forward over the table at table height, swung about joint 1 through the post
    let a = [1.35, 0.6, 0.1, 0.0, 0.6, 0.0];
    let b = [0.3, 0.6, 0.1, 0.0, 0.6, 0.0];
    assert!(
        c.is_clear(&a) && c.is_clear(&b),
        "{:?} / {:?}",
        c.violation(&a),
        c.violation(&b)
    );
    let m = Straight { from: a, to: b };
    // dense sampling sees the post between them: the motion really collides
    let hit = (0..=2000).map(|k| k as f64 / 2000.0).find(|&s| !c.is_clear(&m.at(s)));
    assert!(hit.is_some(), "the constructed motion does not pass through anything");
    match c.certify(&m).status {
        MotionStatus::Collides { s, at } => {
            let (x, y) = c.pair_names(at.pair);
            assert!(y == "post" || x == "post", "{x} - {y}");
            assert!(s > 0.0 && s < 1.0);
        }
        other => panic!("expected Collides, got {other:?}"),
    }
}

/// A motion that is not straight: each joint follows `a + (b - a) s + w sin(pi s)`, with the travel
/// bound `|b - a| ds + |w| pi ds` over `[s, s + ds]`.
struct Bulge {
    a: [f64; 6],
    b: [f64; 6],
    w: [f64; 6],
}

impl JointMotion for Bulge {
    fn at(&self, s: f64) -> [f64; 6] {
        std::array::from_fn(|j| self.a[j] + (self.b[j] - self.a[j]) * s + self.w[j] * (std::f64::consts::PI * s).sin())
    }
    fn travel(&self, s0: f64, s1: f64) -> [f64; 6] {
        let ds = (s1 - s0).max(0.0);
        std::array::from_fn(|j| ((self.b[j] - self.a[j]).abs() + self.w[j].abs() * std::f64::consts::PI) * ds)
    }
}

#[test]
fn a_general_motion_with_its_travel_bound() {
    let (robot, c) = irb2400_cell();
    let mut rng = Rng(0xbead);
    let mut seen = [0usize; 3];
    for _ in 0..cases() {
        let a = rng.within(&robot);
        let b: [f64; 6] = std::array::from_fn(|i| a[i] + (rng.unit() * 2.0 - 1.0) * 0.8);
        let w: [f64; 6] = std::array::from_fn(|_| (rng.unit() * 2.0 - 1.0) * 0.3);
        if !c.is_clear(&a) {
            continue;
        }
        let k = match check_against_samples(&c, &Bulge { a, b, w }, "bulge") {
            MotionStatus::Clear { .. } => 0,
            MotionStatus::Collides { .. } => 1,
            MotionStatus::NotCertified { .. } => 2,
        };
        seen[k] += 1;
    }
    assert!(seen[0] > 10 && seen[1] > 0, "{seen:?}");
}

#[test]
fn two_samples_and_a_travel_bound() {
    let (robot, c) = irb2400_cell();
    let mut rng = Rng(0xfeed);
    let mut certified = 0;
    for _ in 0..cases() {
        let a = rng.within(&robot);
        if !c.is_clear(&a) {
            continue;
        }
        // samples 4 ms apart at up to 2 rad/s, 10 rad/s^2
        let dt = 0.004;
        let qd: [f64; 6] = std::array::from_fn(|_| (rng.unit() * 2.0 - 1.0) * 2.0);
        let b: [f64; 6] = std::array::from_fn(|j| a[j] + qd[j] * dt);
        let travel: [f64; 6] = std::array::from_fn(|j| qd[j].abs() * dt + 10.0 * dt * dt / 2.0);
        let cert = c.certify_step(&a, &b, &travel);
        if cert.is_clear() {
            certified += 1;
            // any motion within the travel bound is clear: the straight one, and one that overshoots
            for k in 0..=200 {
                let s = k as f64 / 200.0;
                let q: [f64; 6] = std::array::from_fn(|j| a[j] + (b[j] - a[j]) * s);
                let over: [f64; 6] = std::array::from_fn(|j| {
                    a[j] + (b[j] - a[j]) * s
                        + 0.5 * (travel[j] - (b[j] - a[j]).abs()) * (std::f64::consts::PI * s).sin()
                });
                assert!(
                    c.is_clear(&q) && c.is_clear(&over),
                    "certified step not clear at s = {s}"
                );
            }
        }
    }
    assert!(certified > 10, "{certified}");
}

#[test]
fn the_approximate_model_is_certified_too() {
    for name in ["abb-irb2400-10", "kuka-kr6-r700-sixx", "akb-irv1"] {
        let robot = Robot::preset(name).unwrap();
        let g = RobotGeometry::approximate(&robot);
        let reach = robot.opw().c2 + robot.opw().c3;
        let scene = Scene::from_toml_str(
            &format!(
                "clearance = 0.005\n[[object]]\nname = \"wall\"\nbox = [0.05, 2, 2]\npose = [{}, 0, 0.5, 0, 0, 0]\n",
                0.6 * reach
            ),
            "cell.toml".as_ref(),
        )
        .unwrap();
        let c = Checker::new(&g, &scene).unwrap();
        let mut rng = Rng(0xabc);
        let mut seen = [0usize; 3];
        for _ in 0..cases() / 2 {
            let a = rng.within(&robot);
            let b: [f64; 6] = std::array::from_fn(|i| a[i] + (rng.unit() * 2.0 - 1.0) * 1.0);
            if !c.is_clear(&a) {
                continue;
            }
            let k = match check_against_samples(&c, &Straight { from: a, to: b }, name) {
                MotionStatus::Clear { .. } => 0,
                MotionStatus::Collides { .. } => 1,
                MotionStatus::NotCertified { .. } => 2,
            };
            seen[k] += 1;
        }
        assert!(seen[0] > 3 && seen[1] > 0, "{name}: {seen:?}");
    }
}

/// Two checks whose distances agree to 1e-13 but are not equal: each proves a step to a hair
/// apart from the other's. The certificate advances past both instead of stopping at a step below
/// the floor far from any contact (a symmetric pair of walls the arm turns between).
#[test]
fn nearly_equal_limits_of_two_checks_do_not_stop_the_certificate() {
    let robot = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let g = RobotGeometry::approximate(&robot);
    let walls = |dx: f64| {
        Scene::from_toml_str(
            &format!(
                "clearance = 0.005\n\
                 [[object]]\nname = \"low\"\nbox = [1.2, 0.02, 0.16]\npose = [-1.0, 0.0, 0.56, 0, 0, 0]\n\
                 [[object]]\nname = \"high\"\nbox = [1.2, 0.02, 0.18]\npose = [{}, 0.0, 0.75, 0, 0, 0]\n",
                -1.0 + dx
            ),
            "walls.toml".as_ref(),
        )
        .unwrap()
    };
    let pose = |t: f64| {
        [
            t,
            -std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
            0.0,
            0.0,
            0.0,
        ]
    };
    let m = Straight {
        from: pose(-0.9),
        to: pose(0.9),
    };
    for dx in [0.0, 1e-13, 1e-9] {
        let c = Checker::new(&g, &walls(dx)).unwrap();
        let status = check_against_samples(&c, &m, &format!("walls {dx:e} apart"));
        assert!(
            matches!(status, MotionStatus::Clear { .. }),
            "walls {dx:e} apart: {status:?}"
        );
    }
}
