//! Singular poses of each kind (docs/conventions.md section 3) and numerical edge cases: poses exactly at and
//! 1e-12 away from each singularity, limits hit exactly, out-of-range inputs. Each case states the
//! status it must produce: which flag, which branches exist, and that every returned solution is
//! finite and FK-exact (`tol::FK_POSITION`, `tol::FK_ROTATION`).

use std::f64::consts::PI;

use ikpath::kinematics::{fk, fk_frames, ik, Branch, IkSolutions, Pose};
use ikpath::robot::{wrap, LimitSet, Robot};
use ikpath::{tol, Error};
use nalgebra::{Matrix3, Rotation3, Vector3};

fn robot() -> Robot {
    Robot::akb_irv1()
}

/// The DH angle of the fully stretched elbow, `theta3 = atan2(d4, a3)` (beta = 0).
fn stretched_q3(r: &Robot) -> f64 {
    r.dh().unwrap()[3].d.atan2(r.dh().unwrap()[2].a)
}

fn label(l: &str) -> Branch {
    Branch::from_label(l).unwrap()
}

/// Every returned solution is finite and reproduces `target`.
fn assert_fk_exact(r: &Robot, target: &Pose, sols: &IkSolutions) {
    for s in sols.solutions.iter().flatten() {
        assert!(s.q.iter().all(|v| v.is_finite()), "branch {}: {:?}", s.branch, s.q);
        let (dp, dr) = fk(r, &s.q).unwrap().distance(target);
        assert!(dp <= tol::FK_POSITION, "branch {}: position error {dp:e}", s.branch);
        assert!(dr <= tol::FK_ROTATION, "branch {}: rotation error {dr:e}", s.branch);
    }
}

fn same_joints(a: &[f64; 6], b: &[f64; 6], eps: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| wrap(x - y).abs() <= eps)
}

fn ik_of(r: &Robot, q: &[f64; 6]) -> (Pose, IkSolutions) {
    let target = fk(r, q).unwrap();
    let sols = ik(r, &target).unwrap();
    assert_fk_exact(r, &target, &sols);
    (target, sols)
}

// ---------------------------------------------------------------- wrist: sin(theta5) = 0

/// theta5 = 0 exactly: joints 4 and 6 align. The branch of q is flagged, pins theta4 = 0, keeps q1..q3
/// and q5, and carries q4 + q6 in theta6; its flip has theta4 = pi. Both FK-exact.
#[test]
fn wrist_singular_theta5_zero() {
    let r = robot();
    let q = [0.3, 0.2, -0.4, 0.7, 0.0, -0.5];
    let (_, sols) = ik_of(&r, &q);
    let s = sols.get(label("1")).expect("front-above exists");
    assert!(s.singularity.wrist && !s.singularity.shoulder && !s.singularity.elbow);
    assert_eq!(s.q[3], 0.0);
    assert!(same_joints(
        &[s.q[0], s.q[1], s.q[2], 0.0, s.q[4], 0.0],
        &[q[0], q[1], q[2], 0.0, q[4], 0.0],
        1e-9
    ));
    assert!(wrap(s.q[3] + s.q[5] - (q[3] + q[5])).abs() < 1e-9);
    let f = sols.get(label("1f")).unwrap();
    assert!(f.singularity.wrist);
    assert!((f.q[3] - PI).abs() < 1e-12);
    // the same arm on the other branches is not at its wrist singularity in general
    assert!(!sols.get(label("2")).unwrap().singularity.wrist);
}

/// theta5 = pi exactly (outside every limit set, but a pose like any other without limits):
/// flagged, FK-exact; q4 - q6 is what is determined.
#[test]
fn wrist_singular_theta5_pi() {
    let r = robot();
    let q = [0.3, 0.2, -0.4, 0.7, PI, -0.5];
    let (_, sols) = ik_of(&r, &q);
    let s = sols.get(label("1")).unwrap();
    assert!(s.singularity.wrist);
    assert!((s.q[4].abs() - PI).abs() < 1e-9);
    assert!(wrap((s.q[3] - s.q[5]) - (q[3] - q[5])).abs() < 1e-9);
}

/// 1e-12 away from the wrist singularity: still inside `tol::WRIST_SINGULAR`, flagged, FK-exact.
/// 1e-8 away: not flagged, FK-exact, and q is recovered to the accuracy the conditioning allows.
#[test]
fn wrist_near_singular() {
    let r = robot();
    for (q5, flagged) in [
        (1e-12, true),
        (-1e-12, true),
        (1e-8, false),
        (-1e-8, false),
        (PI - 1e-12, true),
    ] {
        let q = [0.3, 0.2, -0.4, 0.7, q5, -0.5];
        let (_, sols) = ik_of(&r, &q);
        let b = if q5 < 0.0 { label("1f") } else { label("1") };
        let s = sols.get(b).unwrap();
        assert_eq!(s.singularity.wrist, flagged, "q5 = {q5:e}");
        // q1..q3 always determined exactly
        assert!(same_joints(
            &[s.q[0], s.q[1], s.q[2], 0., 0., 0.],
            &[q[0], q[1], q[2], 0., 0., 0.],
            1e-9
        ));
        if !flagged {
            assert!(same_joints(&s.q, &q, 1e-6), "q5 = {q5:e}: {:?}", s.q);
        }
    }
}

// ---------------------------------------------------------------- shoulder: C on the base axis

/// A pose whose wrist centre is `c` (base frame), orientation `rot`.
fn pose_with_centre(r: &Robot, c: Vector3<f64>, rot: Rotation3<f64>) -> Pose {
    let z6 = rot.matrix().column(2).into_owned();
    Pose {
        position: c + r.dh().unwrap()[5].d * z6,
        rotation: rot,
    }
}

/// Wrist centre exactly on z0: q1 is free; every solution is flagged shoulder, finite and FK-exact.
/// The front and rear shoulders then differ by pi in q1 (both valid, both returned).
#[test]
fn shoulder_singular_exact() {
    let r = robot();
    let rot = Rotation3::from_euler_angles(0.4, -0.3, 1.2);
    for z in [0.55, 0.75, 0.37 + 0.5] {
        let target = pose_with_centre(&r, Vector3::new(0.0, 0.0, z), rot);
        let sols = ik(&r, &target).unwrap();
        assert_fk_exact(&r, &target, &sols);
        assert_eq!(sols.count(), 8, "z = {z}");
        for s in sols.solutions.iter().flatten() {
            assert!(s.singularity.shoulder, "{} at z = {z}", s.branch);
        }
        let (f, b) = (sols.get(label("1")).unwrap(), sols.get(label("3")).unwrap());
        assert!((wrap(f.q[0] - b.q[0]).abs() - PI).abs() < 1e-12);
    }
}

/// 1e-12 m off the axis: flagged (inside `tol::SHOULDER_SINGULAR`) and FK-exact whatever direction
/// the offset points in. 1e-6 m off: not flagged, q1 points at the wrist centre.
#[test]
fn shoulder_near_singular() {
    let r = robot();
    let rot = Rotation3::from_euler_angles(-0.2, 0.5, 0.1);
    for (rho, flagged) in [(1e-12, true), (1e-6, false)] {
        for k in 0..8 {
            let a = k as f64 * PI / 4.0 + 0.1;
            let c = Vector3::new(rho * a.cos(), rho * a.sin(), 0.7);
            let target = pose_with_centre(&r, c, rot);
            let sols = ik(&r, &target).unwrap();
            assert_fk_exact(&r, &target, &sols);
            assert_eq!(sols.count(), 8);
            let front = sols.get(label("1")).unwrap();
            assert_eq!(front.singularity.shoulder, flagged, "rho = {rho:e}");
            if !flagged {
                // pointing at C: the wrist-centre frame 4 origin lies on q1's ray
                let c4 = fk_frames(&r, &front.q).unwrap()[4].position;
                assert!((c4 - c).norm() < 1e-12);
                assert!(wrap(front.q[0] - a).abs() < 1e-6);
            }
        }
    }
}

// ---------------------------------------------------------------- elbow: full stretch / fold

/// Full stretch (beta = 0): front-above and front-below coincide, both flagged, FK-exact.
#[test]
fn elbow_stretched_exact() {
    let r = robot();
    let q = [0.2, 0.4, stretched_q3(&r), 0.3, 0.6, -0.2];
    let (_, sols) = ik_of(&r, &q);
    let (a, b) = (sols.get(label("1")).unwrap(), sols.get(label("2")).unwrap());
    assert!(a.singularity.elbow && b.singularity.elbow);
    assert!(same_joints(&a.q, &b.q, 1e-6), "{:?} vs {:?}", a.q, b.q);
    assert!(same_joints(&a.q, &q, 1e-6));
    // the rear arm reaches back over the base: farther, and not stretched
    assert!(sols.get(label("3")).is_none_or(|s| !s.singularity.elbow));
}

/// Fully folded (beta = pi): also an elbow singularity; flagged and FK-exact.
#[test]
fn elbow_folded_exact() {
    let r = robot();
    let q = [0.2, 0.4, stretched_q3(&r) + PI, 0.3, 0.6, -0.2];
    let (_, sols) = ik_of(&r, &q);
    let front: Vec<_> = [label("1"), label("2")].iter().filter_map(|b| sols.get(*b)).collect();
    assert_eq!(front.len(), 2);
    assert!(front.iter().all(|s| s.singularity.elbow));
}

/// The AKB-IRV1 with its upper arm as long as its virtual forearm (`a2 = L`).
fn a2_equals_forearm() -> Robot {
    let akb = robot();
    let mut dh = *akb.dh().unwrap();
    dh[1].a = dh[2].a.hypot(dh[3].d);
    Robot::new("a2-equals-forearm", "test", dh, *akb.limits(), Default::default()).unwrap()
}

/// Regression: a robot whose upper arm equals its virtual forearm (`a2 = L`) puts the wrist centre
/// on joint 2's axis at the folded elbow, where `theta2` is free. There the elbow vector `(u, v)`
/// of `theta2` is a pair of signed zeros: IK once built `R03` for `theta2 = 0` but reported
/// `atan2(0, -0) = pi`, an answer 0.2 m and pi rad away from the pose. Every branch is FK-exact.
#[test]
fn elbow_folded_onto_joint_two() {
    let r = a2_equals_forearm();
    for q in [
        [0.3, 0.2, stretched_q3(&r) + PI, 0.4, 0.5, 0.6],
        [0.3, 1.2, stretched_q3(&r) + PI, -0.4, 1.5, 0.6],
        [0.0, 0.0, stretched_q3(&r) + PI, 0.0, 0.0, 0.0],
    ] {
        let (_, sols) = ik_of(&r, &q);
        assert_eq!(sols.count(), 8, "{q:?}");
        assert!(sols.get(label("1")).unwrap().singularity.elbow);
    }
}

/// Near the fold of a robot whose upper arm equals its virtual forearm, the wrist centre comes
/// arbitrarily close to joint 2's axis: the length of the arm's elbow vector, which IK takes from
/// the law of cosines where that is accurate, must be computed directly there. Every branch stays
/// FK-exact from a tenth of a radian before the fold down to a microradian (closer still, the
/// resolution of `beta` near the fold, about `sqrt(2 eps)`, moves this robot's wrist by a few nm).
#[test]
fn elbow_nearly_folded_onto_joint_two() {
    let r = a2_equals_forearm();
    for e in 1..=6 {
        for sign in [1.0, -1.0] {
            let delta = sign * 10f64.powi(-e);
            for q in [
                [0.3, 0.2, stretched_q3(&r) + PI + delta, 0.4, 0.5, 0.6],
                [-1.1, 1.2, stretched_q3(&r) + PI + delta, -0.4, 1.5, 2.6],
            ] {
                let (_, sols) = ik_of(&r, &q);
                assert_eq!(sols.count(), 8, "{q:?}");
            }
        }
    }
}

/// Beyond full stretch: 1e-12 m further out is treated as at full stretch (flagged, FK-exact to
/// 1e-12 m); 1e-6 m further out is unreachable for the front arm (None, not an error, not NaN).
#[test]
fn elbow_beyond_reach() {
    let r = robot();
    let q = [0.2, 0.4, stretched_q3(&r), 0.3, 0.6, -0.2];
    let f = fk_frames(&r, &q).unwrap();
    let (b, c) = (f[1].position, f[4].position); // joint 2 axis point and the wrist centre
    let out = (c - b).normalize();
    for (delta, reachable) in [(1e-12, true), (1e-6, false)] {
        let target = Pose {
            position: f[6].position + delta * out,
            rotation: f[6].rotation,
        };
        let sols = ik(&r, &target).unwrap();
        for s in sols.solutions.iter().flatten() {
            assert!(s.q.iter().all(|v| v.is_finite()));
            let (dp, dr) = fk(&r, &s.q).unwrap().distance(&target);
            assert!(dp <= delta.min(1e-9) + 1e-12 && dr <= tol::FK_ROTATION);
        }
        assert_eq!(sols.get(label("1")).is_some(), reachable, "delta {delta:e}");
        assert_eq!(sols.get(label("2")).is_some(), reachable, "delta {delta:e}");
        if reachable {
            assert!(sols.get(label("1")).unwrap().singularity.elbow);
        }
    }
}

/// 1e-12 rad inside full stretch: flagged (|sin beta| < `tol::ELBOW_SINGULAR`); 1e-6 rad inside:
/// two distinct elbow solutions, neither flagged, both FK-exact, one of them q.
#[test]
fn elbow_near_stretched() {
    let r = robot();
    for (dbeta, flagged) in [(1e-12, true), (-1e-12, true), (1e-6, false), (-1e-6, false)] {
        let q = [0.2, 0.4, stretched_q3(&r) + dbeta, 0.3, 0.6, -0.2];
        let (_, sols) = ik_of(&r, &q);
        let (a, b) = (sols.get(label("1")).unwrap(), sols.get(label("2")).unwrap());
        assert_eq!(a.singularity.elbow, flagged, "dbeta {dbeta:e}");
        assert_eq!(b.singularity.elbow, flagged, "dbeta {dbeta:e}");
        if !flagged {
            let mine = if dbeta < 0.0 { a } else { b }; // front-above has beta <= 0
            assert!(same_joints(&mine.q, &q, 1e-6), "{:?}", mine.q);
            assert!(!same_joints(&a.q, &b.q, 1e-7));
        }
    }
}

/// Every singularity at once: wrist centre on the axis, stretched elbow, theta5 = 0.
#[test]
fn all_singularities_at_once() {
    let r = robot();
    // q2 such that the stretched arm puts C on z0: a1 + (a2 + L) cos(theta2) = 0.
    let dh = r.dh().unwrap();
    let l = dh[2].a.hypot(dh[3].d);
    let t2 = (-dh[0].a / (dh[1].a + l)).acos();
    let q = [0.0, t2, stretched_q3(&r), 0.0, 0.0, 0.3];
    let (_, sols) = ik_of(&r, &q);
    // q1 is free here and ikpath keeps atan2(Cy, Cx) of a centre ~1e-17 m off the axis, so the
    // wrist of the returned solution need not be the (singular) wrist of q: only the shoulder and
    // the elbow flags are implied by the pose.
    assert!(sols.solutions.iter().flatten().all(|s| s.singularity.shoulder));
    for b in ["1", "2"] {
        assert!(sols.get(label(b)).unwrap().singularity.elbow, "{b}");
    }
}

// ---------------------------------------------------------------- limits hit exactly

/// A joint exactly at its limit is inside; 1e-12 rad inside is inside; 1e-9 rad outside is out,
/// with the violation naming the joint and the excess.
#[test]
fn limits_hit_exactly() {
    let r = robot();
    let lim = *r.limits();
    // q3 = 60 deg upper limit, q1 = -132 deg lower limit, q5 = 100 deg.
    for (joint, value) in [(2, lim[2].max), (0, lim[0].min), (4, lim[4].max), (1, lim[1].min)] {
        for (delta, inside) in [(0.0, true), (-1e-12, true), (1e-9, false)] {
            let mut q = [0.1, 0.2, -0.3, 0.4, 0.5, 0.6];
            let towards_out = if value == lim[joint].max { 1.0 } else { -1.0 };
            q[joint] = value + towards_out * delta;
            assert_eq!(
                r.within_limits(&q, LimitSet::Table1),
                inside,
                "joint {} delta {delta:e}",
                joint + 1
            );
            // The IK solution recovering q carries the same verdict (rounding inside LIMIT_SLACK).
            let (_, sols) = ik_of(&r, &q);
            let s = sols
                .solutions
                .iter()
                .flatten()
                .find(|s| same_joints(&s.q, &q, 1e-9))
                .unwrap();
            assert_eq!(sols.within_limits(&r, LimitSet::Table1)[s.branch.index()], inside);
            let v = r.limit_violations(&q, LimitSet::Table1);
            if inside {
                assert!(v.is_empty());
            } else {
                assert_eq!(v.len(), 1);
                assert_eq!(v[0].joint, joint + 1);
                assert!((v[0].excess - 1e-9).abs() < 1e-15);
            }
        }
    }
}

// ---------------------------------------------------------------- inputs outside the domain

/// NaN and infinities are errors naming the input; huge finite numbers are unreachable (all None).
#[test]
fn non_finite_and_huge_inputs() {
    let r = robot();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            fk(&r, &[0.0, bad, 0.0, 0.0, 0.0, 0.0]),
            Err(Error::NonFinite { index: 1, .. })
        ));
        assert!(matches!(
            Pose::from_xyz_rpy([bad, 0.0, 0.0], [0.0; 3]),
            Err(Error::NonFinite { .. })
        ));
        let p = Pose {
            position: Vector3::new(0.5, bad, 0.5),
            rotation: Rotation3::identity(),
        };
        assert!(matches!(ik(&r, &p), Err(Error::NonFinite { index: 1, .. })));
    }
    for big in [1e3, 1e150, 1e200, 1e300, f64::MAX, -f64::MAX] {
        let p = Pose::from_xyz_rpy([big, big, big], [0.1, 0.2, 0.3]).unwrap();
        assert_eq!(ik(&r, &p).unwrap().count(), 0, "{big:e}");
    }
    // Denormal and tiny positions are ordinary (near-axis) poses.
    for tiny in [f64::MIN_POSITIVE, 5e-324, 1e-300] {
        let p = Pose::from_xyz_rpy([tiny, tiny, 0.6], [0.0, PI, 0.0]).unwrap();
        let sols = ik(&r, &p).unwrap();
        assert_fk_exact(&r, &p, &sols);
    }
    // Huge joint values are finite inputs: FK is periodic, IK recovers the wrapped angles.
    let q = [1e6, -2e5, 3e4, 0.1, 0.2, 0.3];
    let (_, sols) = ik_of(&r, &q);
    assert!(sols.solutions.iter().flatten().any(|s| same_joints(&s.q, &q, 1e-6)));
    let _ = Matrix3::<f64>::identity();
}

/// Regression (bug found in review): the elbow flag tested `|sin(beta)| < 1e-9`, but `acos` of a
/// rounded `cos(beta)` near 1 resolves beta only to `sqrt(2 eps) ~ 2e-8`, so poses exactly at full
/// stretch were flagged or not depending on the last bit of `cos(beta)`. Every exactly-stretched (and
/// exactly-folded) arm from FK must be flagged on both elbows of its shoulder.
#[test]
fn elbow_flag_is_reliable_at_exact_stretch() {
    let r = robot();
    let mut missed = 0;
    for k in 0..2000 {
        let t = k as f64;
        let fold = if k % 2 == 0 { 0.0 } else { PI };
        let q = [
            (t * 0.37).sin() * 3.0,
            (t * 0.73).sin() * 1.5,
            stretched_q3(&r) + fold,
            (t * 1.31).sin() * 3.0,
            (t * 0.53).cos() * 1.5,
            (t * 0.91).sin() * 3.0,
        ];
        let (_, sols) = ik_of(&r, &q);
        let s = sols
            .solutions
            .iter()
            .flatten()
            .find(|s| same_joints(&s.q, &q, 1e-6))
            .expect("q recovered");
        let partner = Branch::PAPER[(s.branch.index() % 4) ^ 1];
        if !(s.singularity.elbow && sols.get(partner).is_some_and(|p| p.singularity.elbow)) {
            missed += 1;
        }
    }
    assert_eq!(missed, 0, "stretched/folded poses not flagged");
}

// ---------------------------------------------------------------- 2pi copies at the limits

/// Candidate expansion against brute force: for joints whose range exceeds 2pi, every copy
/// `q + 2pi k` inside the limits is listed (limits hit exactly included), nothing else is, every copy
/// has q's pose, the original comes first when it is inside, and nothing is listed twice.
#[test]
fn two_pi_copies_match_brute_force() {
    use ikpath::kinematics::expand_copies;
    use ikpath::robot::JointLimit;
    let akb = robot();
    let mut limits = *akb.limits();
    limits[3] = JointLimit {
        min: -2.0 * PI,
        max: 2.0 * PI,
    }; // width 4pi: up to 3 values
    limits[5] = JointLimit {
        min: -1.5 * PI,
        max: 2.5 * PI,
    }; // asymmetric, width 4pi
    let wide = Robot::new("wide", "test", *akb.dh().unwrap(), limits, Default::default()).unwrap();
    for q4 in [0.0, 1.0, -PI + 1e-12, PI, -1.0] {
        for q6 in [0.5 * PI, -0.5 * PI, 0.0, 2.5 * PI - 2.0 * PI, 1.0] {
            let q = [0.1, 0.2, -0.3, q4, 0.5, q6];
            let copies = expand_copies(&wide, LimitSet::Table1, &q);
            let count = |i: usize| {
                (-2..=2)
                    .filter(|k| limits[i].contains(q[i] + *k as f64 * 2.0 * PI))
                    .count()
            };
            assert_eq!(copies.len(), count(3) * count(5), "q4 {q4} q6 {q6}: {copies:?}");
            assert_eq!(copies[0], q);
            let p = fk(&wide, &q).unwrap();
            for (i, c) in copies.iter().enumerate() {
                assert!(wide.within_limits(c, LimitSet::Table1));
                let (dp, dr) = fk(&wide, c).unwrap().distance(&p);
                assert!(dp < 1e-12 && dr < 1e-12);
                for d in &copies[i + 1..] {
                    assert!(c != d);
                }
            }
        }
    }
    // exactly at the limit: q4 = 0 has copies at -2pi and +2pi, both limits hit exactly
    let c = expand_copies(&wide, LimitSet::Table1, &[0.1, 0.2, -0.3, 0.0, 0.5, 1.0]);
    assert!(c.iter().any(|c| c[3] == -2.0 * PI) && c.iter().any(|c| c[3] == 2.0 * PI));
    // widths of exactly 2pi (Table 1's q6, the survey set) and LimitSet::None make no copies
    assert_eq!(
        expand_copies(&akb, LimitSet::Table1, &[0.1, 0.2, -0.3, 0.4, 0.5, PI]).len(),
        1
    );
    assert_eq!(
        expand_copies(&wide, LimitSet::None, &[0.1, 0.2, -0.3, 0.4, 0.5, 1.0]).len(),
        1
    );
}
