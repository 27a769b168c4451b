//! The OPW-class solver on every preset and on random arms of the class (lateral offset `b`, sign
//! corrections, offsets, base and tool frames): FK(IK(x)) = x on every branch, IK(FK(q)) holds `q`
//! under the label its geometry gives (`tests/common/labels.rs`), each slot's structure, the
//! Jacobian against finite differences; and, for the AKB-IRV1, the same joint values under the same
//! labels as the previous DH-only solver (`tests/common/ik_dh_reference.rs`), so the labels keep
//! their meaning.

use std::f64::consts::PI;

use ikpath::kinematics::{fk, fk_frames, ik, jacobian, Branch, IkSolution, IkSolutions, Pose};
use ikpath::robot::{wrap, JointLimit, OpwParameters, Robot, PRESETS};
use ikpath::tol;
use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

mod common;
use common::runner;

#[path = "common/labels.rs"]
mod labels;
use labels::geometric_label;

#[path = "common/ik_dh_reference.rs"]
mod reference;

/// Joint agreement of a recovered solution, radians (see `tests/ik_roundtrip.rs`).
const RECOVER: f64 = 1e-6;

fn all_presets() -> Vec<Robot> {
    PRESETS.iter().map(|n| Robot::preset(n).unwrap()).collect()
}

fn any_joints() -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(-PI..=PI)
}

fn within(limits: &[JointLimit; 6]) -> impl Strategy<Value = [f64; 6]> {
    let r = |l: JointLimit| l.min.max(-4.0 * PI)..=l.max.min(4.0 * PI);
    (
        r(limits[0]),
        r(limits[1]),
        r(limits[2]),
        r(limits[3]),
        r(limits[4]),
        r(limits[5]),
    )
        .prop_map(|(a, b, c, d, e, f)| [a, b, c, d, e, f])
}

fn fk_exact(robot: &Robot, target: &Pose, sols: &IkSolutions) -> Result<(), TestCaseError> {
    for s in sols.solutions.iter().flatten() {
        prop_assert!(s.q.iter().all(|v| v.is_finite() && *v > -PI && *v <= PI), "{:?}", s.q);
        let (dp, dr) = fk(robot, &s.q).unwrap().distance(target);
        prop_assert!(
            dp <= tol::FK_POSITION && dr <= tol::FK_ROTATION,
            "{} branch {}: {:e} m, {:e} rad",
            robot.name(),
            s.branch,
            dp,
            dr
        );
    }
    Ok(())
}

/// Whether `s` is `q` up to what a singularity leaves undetermined (as in `tests/ik_roundtrip.rs`,
/// with the wrist's determined combination taken in model angles).
fn recovers(robot: &Robot, s: &IkSolution, q: &[f64; 6], sols: &IkSolutions) -> bool {
    let same = |a: &[f64; 6], idx: &[usize]| idx.iter().all(|&i| wrap(a[i] - q[i]).abs() < RECOVER);
    if same(&s.q, &[0, 1, 2, 3, 4, 5]) {
        return true;
    }
    let sg = s.singularity;
    if sg.shoulder {
        return true;
    }
    if sg.elbow {
        let partner = Branch::PAPER[(s.branch.index() % 4) ^ 1];
        let partner = if s.branch.is_flip() { partner.flipped() } else { partner };
        if sols.get(partner).is_some_and(|p| same(&p.q, &[0, 1, 2, 3, 4, 5])) {
            return true;
        }
    }
    if sg.wrist && same(&s.q, &[0, 1, 2, 4]) {
        let p = robot.opw();
        let (ms, mq) = (p.model_angles(&s.q), p.model_angles(q));
        let sum = if ms[4].cos() > 0.0 { 1.0 } else { -1.0 };
        return wrap(ms[3] + sum * ms[5] - (mq[3] + sum * mq[5])).abs() < RECOVER;
    }
    false
}

/// Slots hold their own branch; elbows and flips come in pairs; the flip is `(m4 + pi, -m5, m6 +
/// pi)` of its partner in model angles; a non-singular pose's solutions are distinct.
fn structure(robot: &Robot, sols: &IkSolutions) -> Result<(), TestCaseError> {
    let p = robot.opw();
    for (i, s) in sols.solutions.iter().enumerate() {
        if let Some(s) = s {
            prop_assert_eq!(s.branch.index(), i);
        }
        prop_assert_eq!(s.is_some(), sols.solutions[Branch::ALL[i].flipped().index()].is_some());
        prop_assert_eq!(s.is_some(), sols.solutions[(i & 4) | ((i % 4) ^ 1)].is_some());
    }
    for b in Branch::PAPER {
        if let (Some(n), Some(f)) = (sols.get(b), sols.get(b.flipped())) {
            prop_assert!((0..3).all(|i| n.q[i] == f.q[i]));
            let (mn, mf) = (p.model_angles(&n.q), p.model_angles(&f.q));
            prop_assert!(wrap(mf[3] - mn[3] - PI).abs() < 1e-12);
            prop_assert!(wrap(mf[4] + mn[4]).abs() < 1e-12);
            prop_assert!(wrap(mf[5] - mn[5] - PI).abs() < 1e-12);
        }
    }
    let all: Vec<&IkSolution> = sols.solutions.iter().flatten().collect();
    if all.iter().all(|s| !s.singularity.any()) {
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                let d = (0..6).map(|k| wrap(a.q[k] - b.q[k]).abs()).fold(0.0, f64::max);
                prop_assert!(d > tol::SAME_JOINTS, "{} and {} coincide", a.branch, b.branch);
            }
        }
    }
    Ok(())
}

/// The whole property on one robot and one joint vector.
fn round_trip(robot: &Robot, q: &[f64; 6]) -> Result<(), TestCaseError> {
    let target = fk(robot, q).unwrap();
    let sols = ik(robot, &target).unwrap();
    fk_exact(robot, &target, &sols)?;
    prop_assert!(
        matches!(sols.count(), 4 | 8),
        "{}: {} solutions",
        robot.name(),
        sols.count()
    );
    let (b, margin) = geometric_label(robot, q);
    let s = sols.get(b);
    prop_assert!(s.is_some(), "{} q = {:?}: branch {} missing", robot.name(), q, b);
    let ok = recovers(robot, s.unwrap(), q, &sols) || margin < 1e-9;
    prop_assert!(ok, "{} q = {:?} not recovered on {}: {:?}", robot.name(), q, b, sols);
    for s in sols.solutions.iter().flatten() {
        let (label, margin) = geometric_label(robot, &s.q);
        if !s.singularity.any() && margin > 1e-9 {
            prop_assert_eq!(label, s.branch, "{} q = {:?}", robot.name(), s.q);
        }
    }
    structure(robot, &sols)
}

/// Every preset: random joints within its limits and anywhere in `(-pi, pi]^6`.
#[test]
fn every_preset_round_trips_under_geometric_labels() {
    for robot in all_presets() {
        let name = robot.name().to_string();
        runner(300)
            .run(&within(robot.limits()), |q| round_trip(&robot, &q))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        runner(300)
            .run(&any_joints(), |q| round_trip(&robot, &q))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

/// Random arms of the whole class: any lengths with `b != 0` half the time, any offsets and sign
/// corrections, and base and tool frames a third of the time.
#[test]
fn random_arms_of_the_class_round_trip() {
    let len = |lo: f64, hi: f64| lo..=hi;
    let arm = (
        (len(-0.4, 0.6), len(-0.3, 0.3), len(-0.3, 0.3), len(-0.5, 1.0)),
        (len(0.1, 1.2), len(-0.2, 1.2), len(-0.2, 0.3)),
        proptest::array::uniform6(-PI..=PI),
        proptest::array::uniform6(proptest::bool::ANY),
        (0u8..6, proptest::array::uniform6(-1.0f64..=1.0)),
    );
    runner(3000)
        .run(
            &(arm, any_joints()),
            |(((a1, a2, b, c1), (c2, c3, c4), offsets, neg, (mode, f)), q)| {
                let b = if mode % 2 == 0 { 0.0 } else { b };
                prop_assume!(a2.hypot(c3) > 0.02);
                let p = OpwParameters {
                    a1,
                    a2,
                    b,
                    c1,
                    c2,
                    c3,
                    c4,
                    offsets,
                    sign_corrections: neg.map(|n| if n { -1 } else { 1 }),
                };
                let mut robot =
                    Robot::from_opw("random", "proptest", p, [JointLimit::NONE; 6], Default::default()).unwrap();
                if mode >= 4 {
                    let base = Pose::from_xyz_rpy([f[0], f[1], 0.2 * f[2]], [f[3], 0.5 * f[4], f[5]]).unwrap();
                    let tool =
                        Pose::from_xyz_rpy([0.05 * f[1], 0.05 * f[2], 0.1 * f[0].abs()], [f[5], f[4], f[3]]).unwrap();
                    robot = robot.with_frames(Some(base), Some(tool)).unwrap();
                }
                round_trip(&robot, &q).map_err(|e| TestCaseError::fail(format!("{p:?} mode {mode}: {e}")))
            },
        )
        .unwrap();
}

/// The AKB-IRV1 keeps its labels: on random poses (FK images, singular ones included, and poses that
/// may be out of reach) the OPW solver returns, slot by slot, the previous DH solver's answer.
#[test]
fn akb_irv1_labels_match_the_previous_solver() {
    let akb = Robot::akb_irv1();
    let old = reference::DhRobot::new(akb.dh().unwrap());
    let stretched = akb.dh().unwrap()[3].d.atan2(akb.dh().unwrap()[2].a);
    let strategy = (any_joints(), 0u8..5, proptest::array::uniform6(-1.0f64..=1.0));
    let compared = std::cell::Cell::new(0usize);
    runner(20_000)
        .run(&strategy, |(mut q, kind, r)| {
            match kind {
                1 => q[4] = 0.0,
                2 => q[2] = stretched,
                _ => {}
            }
            let target = if kind == 4 {
                Pose::from_xyz_rpy(
                    [0.8 * r[0], 0.8 * r[1], 0.4 + 0.6 * r[2]],
                    [PI * r[3], PI * r[4], PI * r[5]],
                )
                .unwrap()
            } else {
                fk(&akb, &q).unwrap()
            };
            let (new, was) = (ik(&akb, &target).unwrap(), reference::ik_reference(&old, &target));
            for b in Branch::ALL {
                match (new.get(b), was.get(b)) {
                    (None, None) => {}
                    (Some(n), Some(w)) => {
                        prop_assert_eq!(n.singularity, w.singularity, "{}", b);
                        let d = (0..6).map(|i| wrap(n.q[i] - w.q[i]).abs()).fold(0.0, f64::max);
                        // at an elbow singularity beta is resolved to ~1e-8 either way
                        let eps = if n.singularity.elbow { 1e-6 } else { 1e-9 };
                        prop_assert!(d < eps, "{} {:?} vs {:?}", b, n.q, w.q);
                        compared.set(compared.get() + 1);
                    }
                    (n, w) => prop_assert!(false, "{}: new {:?} old {:?}", b, n, w),
                }
            }
            Ok(())
        })
        .unwrap();
    assert!(compared.get() > 100_000 || std::env::var("IKPATH_CASES").is_ok());
}

/// Two routes to the same quantity on arms with sign corrections, `b` and frames: the Jacobian
/// against central differences of FK, and FK against the last of `fk_frames`.
#[test]
fn jacobian_and_frames_agree_with_fk() {
    let mut robots = vec![
        Robot::preset("staubli-tx40").unwrap(),
        Robot::preset("fanuc-m20ia").unwrap(),
        Robot::preset("kuka-kr6-r700-sixx").unwrap(),
    ];
    robots.push(
        Robot::preset("staubli-tx40")
            .unwrap()
            .with_frames(
                Some(Pose::from_xyz_rpy([0.3, -0.2, 0.1], [0.1, -0.2, 0.7]).unwrap()),
                Some(Pose::from_xyz_rpy([0.01, 0.02, 0.15], [0.3, 0.4, -0.5]).unwrap()),
            )
            .unwrap(),
    );
    for robot in &robots {
        for q in [[0.3, -0.4, 0.2, 0.7, -0.9, 1.1], [-1.2, 0.5, -0.8, 2.0, 0.4, -2.5]] {
            let f = fk_frames(robot, &q).unwrap();
            let p0 = fk(robot, &q).unwrap();
            let (dp, dr) = p0.distance(&f[6]);
            assert!(dp < 1e-14 && dr < 1e-14, "{}", robot.name());
            let j = jacobian(robot, &q).unwrap();
            let h = 1e-6;
            for i in 0..6 {
                let (mut qp, mut qm) = (q, q);
                qp[i] += h;
                qm[i] -= h;
                let (a, b) = (fk(robot, &qp).unwrap(), fk(robot, &qm).unwrap());
                let dpos = (a.position - b.position) / (2.0 * h);
                let m = (b.rotation.inverse() * a.rotation).into_inner();
                let drot =
                    Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)]) / (4.0 * h);
                let drot = p0.rotation * drot;
                for k in 0..3 {
                    assert!((dpos[k] - j[(k, i)]).abs() < 1e-7, "{} lin {k},{i}", robot.name());
                    assert!((drot[k] - j[(k + 3, i)]).abs() < 1e-6, "{} ang {k},{i}", robot.name());
                }
            }
        }
    }
}

/// An arm with `b != 0` cannot reach a wrist centre closer to the base axis than `|b|`; on the
/// cylinder `rho = |b|` its front and rear shoulders coincide and are flagged.
#[test]
fn lateral_offset_reach_and_cylinder() {
    let r = Robot::preset("staubli-tx40").unwrap();
    let p = *r.opw();
    let base = fk(&r, &[0.4, 0.3, 0.5, 0.2, 0.9, -0.3]).unwrap();
    let z = base.rotation.matrix().column(2).into_owned();
    for (rho, count) in [(0.5 * p.b, 0), (p.b * (1.0 - 1e-6), 0), (p.b, 8), (2.0 * p.b, 8)] {
        let c = Vector3::new(rho * 0.6, rho * 0.8, p.c1 + 0.3);
        let target = Pose {
            position: c + p.c4 * z,
            ..base
        };
        let sols = ik(&r, &target).unwrap();
        assert_eq!(sols.count(), count, "rho = {rho}");
        fk_exact(&r, &target, &sols).unwrap();
        if rho == p.b {
            assert!(sols.solutions.iter().flatten().all(|s| s.singularity.shoulder));
            let (front, rear) = (sols.solutions[0].unwrap(), sols.solutions[2].unwrap());
            assert!(wrap(front.q[0] - rear.q[0]).abs() < 1e-12);
        }
    }
}
