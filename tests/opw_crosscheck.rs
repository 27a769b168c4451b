//! Cross-check against an independent implementation: rs-opw-kinematics 3.0.0 (a Rust port of the
//! OPW closed form, Brandstoetter et al. 2014), a dev-dependency only, on every robot ikpath ships:
//! the AKB-IRV1 (converted from its DH rows at load) and the 26 industrial presets.
//!
//! 1. The presets' numbers are rs-opw-kinematics' constructors' (transcription check).
//! 2. The DH -> OPW conversion is FK-exact against a standard-DH chain written here.
//! 3. FK equals rs-opw-kinematics' `forward` (the flange pose) on seeded random joint vectors.
//! 4. IK solution sets equal its `inverse` (mod 2pi), one for one, on random poses.
//! 5. At singular poses (wrist `m5 = 0, pi`, elbow stretched and folded, wrist centre on the base
//!    axis or on the cylinder `rho = |b|`): both sides FK-exact, and equal as sets once the
//!    undetermined part is factored out (at the wrist only `m4 + m6` or `m4 - m6` is determined;
//!    coincident elbows count once); where a joint is free (`q1` with the wrist centre on the base
//!    axis, `q2` at the folded elbow of an arm with `c2 = k`) each side returns members of a
//!    one-parameter family and FK-exactness is the comparison.
//! 6. With the robots' limits as rs-opw-kinematics constraints, both keep the same solutions.

use std::f64::consts::PI;

use ikpath::kinematics::{fk, ik, IkSolutions, Pose};
use ikpath::robot::{wrap, DhRow, JointLimit, LimitSet, OpwParameters, Robot};
use ikpath::tol;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use rs_opw_kinematics::kinematic_traits::Kinematics;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;

mod common;
use common::runner;

#[path = "common/opw.rs"]
mod opw;
use opw::{from_opw, opw_parameters, rs_opw_presets, to_opw};

/// rs-opw-kinematics accepts a solution whose FK is within 1e-6 (relative to the arm's size) and
/// 1e-6 rad of the pose; near a stretched elbow its `acos` loses half the digits (~1.5e-8).
const THEIRS_FK: f64 = 1e-6;

/// Two IK answers at a singular pose are the same joint vector (radians, each joint mod 2pi). At the
/// elbow singularity `beta` is resolved to ~1e-8 (the square root of rounding, on both sides), and
/// `q2` moves by `k / |c2 - k|` times that: 100x at the folded elbow of the IRB 1200-7/0.7
/// (`c2 = 0.350`, `k = 0.3535`), so the two libraries' answers there differ by ~1.5e-6 while both
/// are FK-exact.
const SAME_SINGULAR: f64 = 1e-5;

/// `|sin m5|` below this is a wrist singularity for the set comparison: at a stretched elbow
/// rs-opw-kinematics' wrist lands ~1.5e-8 off the pole (its own FK tolerance is 1e-6).
const WRIST_POLE: f64 = 1e-6;

fn robots() -> Vec<Robot> {
    let mut v = vec![Robot::akb_irv1()];
    v.extend(rs_opw_presets().iter().map(|(n, _)| Robot::preset(n).unwrap()));
    v
}

fn same(a: &[f64; 6], b: &[f64; 6], eps: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| wrap(x - y).abs() <= eps)
}

fn joints(lo: f64, hi: f64) -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(lo..=hi)
}

/// Check 1: Every preset's parameters are exactly rs-opw-kinematics' constructor's (offsets written in
/// degrees in the preset files agree to the last bits of the conversion).
#[test]
fn preset_parameters_equal_rs_opw_constructors() {
    for (name, theirs) in rs_opw_presets() {
        let r = Robot::preset(name).unwrap();
        let ours = opw_parameters(&r);
        for (k, a, b) in [
            ("a1", ours.a1, theirs.a1),
            ("a2", ours.a2, theirs.a2),
            ("b", ours.b, theirs.b),
            ("c1", ours.c1, theirs.c1),
            ("c2", ours.c2, theirs.c2),
            ("c3", ours.c3, theirs.c3),
            ("c4", ours.c4, theirs.c4),
        ] {
            assert_eq!(a, b, "{name}: {k}");
        }
        for i in 0..6 {
            assert!(
                (ours.offsets[i] - theirs.offsets[i]).abs() < 1e-15,
                "{name}: offset {i}"
            );
        }
        assert_eq!(ours.sign_corrections, theirs.sign_corrections, "{name}");
        assert_eq!(theirs.dof, 6);
    }
    assert_eq!(rs_opw_presets().len(), 26);
}

/// The standard (Spong) DH chain, written here independently of ikpath's FK.
fn dh_fk(dh: &[DhRow; 6], q: &[f64; 6]) -> Pose {
    let mut r = Matrix3::identity();
    let mut p = Vector3::zeros();
    for (row, qi) in dh.iter().zip(q) {
        let (st, ct) = (qi + row.offset).sin_cos();
        let (sa, ca) = row.alpha.sin_cos();
        let a = Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca);
        p += r * Vector3::new(row.a * ct, row.a * st, row.d);
        r *= a;
    }
    Pose::from_parts(p, r).unwrap()
}

/// Check 2: A DH robot of the paper's class is converted to OPW parameters at load: the converted
/// robot's FK equals the DH chain's, for the AKB-IRV1 and for random robots of the class (signed
/// lengths, any offsets).
#[test]
fn dh_conversion_is_fk_exact() {
    let akb = Robot::akb_irv1();
    runner(2000)
        .run(&joints(-PI, PI), |q| {
            let (dp, dr) = fk(&akb, &q).unwrap().distance(&dh_fk(akb.dh().unwrap(), &q));
            prop_assert!(dp < 1e-14 && dr < 1e-14, "q = {:?}: {:e} m, {:e} rad", q, dp, dr);
            Ok(())
        })
        .unwrap();
    let len = |lo: f64, hi: f64| lo..=hi;
    let class = (
        (len(-0.4, 0.4), len(0.05, 1.0), len(-0.4, 0.4)),
        (len(-0.5, 1.0), len(0.05, 1.0), len(-0.3, 0.3)),
        proptest::array::uniform6(-PI..=PI),
        proptest::bool::ANY,
        joints(-PI, PI),
    );
    runner(2000)
        .run(&class, |((a1, a2, a3), (d1, d4, d6), off, neg, q)| {
            let a = [a1, if neg { -a2 } else { a2 }, a3, 0.0, 0.0, 0.0];
            let d = [d1, 0.0, 0.0, if neg { -d4 } else { d4 }, 0.0, d6];
            let dh = std::array::from_fn(|i| DhRow {
                a: a[i],
                alpha: ikpath::robot::DH_TWISTS[i],
                d: d[i],
                offset: off[i],
            });
            let r = Robot::new("random", "proptest", dh, [JointLimit::NONE; 6], Default::default()).unwrap();
            let (dp, dr) = fk(&r, &q).unwrap().distance(&dh_fk(&dh, &q));
            prop_assert!(
                dp < 1e-13 && dr < 1e-13,
                "{:?} q = {:?}: {:e} m, {:e} rad",
                dh,
                q,
                dp,
                dr
            );
            Ok(())
        })
        .unwrap();
}

/// Check 3: FK equals rs-opw-kinematics' `forward` on every robot, with its constructor's parameters for
/// the presets and with ikpath's converted parameters for the AKB-IRV1.
#[test]
fn fk_agrees_with_rs_opw_on_every_robot() {
    let ctors = rs_opw_presets();
    for robot in robots() {
        let params = ctors
            .iter()
            .find(|(n, _)| *n == robot.name())
            .map_or_else(|| opw_parameters(&robot), |(_, p)| *p);
        let theirs = OPWKinematics::new(params);
        runner(500)
            .run(&joints(-PI, PI), |q| {
                let (dp, dr) = fk(&robot, &q).unwrap().distance(&from_opw(&theirs.forward(&q)));
                // their pose goes through a quaternion: a few ulps of rotation
                prop_assert!(
                    dp < 1e-12 && dr < 1e-12,
                    "{} q = {:?}: {:e} m, {:e} rad",
                    robot.name(),
                    q,
                    dp,
                    dr
                );
                Ok(())
            })
            .unwrap();
    }
}

/// One-for-one match of two solution lists (each joint mod 2pi).
fn one_for_one(ours: &[[f64; 6]], theirs: &[[f64; 6]], eps: f64) -> std::result::Result<(), String> {
    if ours.len() != theirs.len() {
        return Err(format!("{} solutions vs {}", ours.len(), theirs.len()));
    }
    let mut used = vec![false; theirs.len()];
    for s in ours {
        match (0..theirs.len()).find(|&k| !used[k] && same(s, &theirs[k], eps)) {
            Some(k) => used[k] = true,
            None => return Err(format!("{s:?} not among {theirs:?}")),
        }
    }
    Ok(())
}

fn flat(sols: &IkSolutions) -> Vec<[f64; 6]> {
    sols.solutions.iter().flatten().map(|s| s.q).collect()
}

/// Check 4: On random poses (FK of random joints) the two solution sets are equal, solution for solution.
#[test]
fn ik_sets_agree_on_random_poses() {
    for robot in robots() {
        let theirs = OPWKinematics::new(opw_parameters(&robot));
        let compared = std::cell::Cell::new(0usize);
        runner(400)
            .run(&joints(-PI, PI), |q| {
                let target = fk(&robot, &q).unwrap();
                let ours = ik(&robot, &target).unwrap();
                if ours.solutions.iter().flatten().any(|s| s.singularity.any()) {
                    return Ok(()); // compared in `ik_sets_agree_at_singular_poses`
                }
                let t = theirs.inverse(&to_opw(&target));
                let r = one_for_one(&flat(&ours), &t, tol::SAME_JOINTS);
                prop_assert!(r.is_ok(), "{} q = {:?}: {}", robot.name(), q, r.unwrap_err());
                compared.set(compared.get() + 1);
                Ok(())
            })
            .unwrap();
        let n = compared.get();
        assert!(
            n > 380 || std::env::var("IKPATH_CASES").is_ok(),
            "{}: {n} compared",
            robot.name()
        );
    }
}

/// A solution with its undetermined part factored out, for set comparisons at singular poses: at a
/// wrist singularity (model `m5` = 0 or pi, to within [`WRIST_POLE`]) `q4` and `q6` are replaced by the one
/// determined combination `m4 + m6` (or `m4 - m6`), wrapped.
fn canonical(p: &OpwParameters, q: &[f64; 6]) -> [f64; 6] {
    let m = p.model_angles(q);
    if m[4].sin().abs() < WRIST_POLE {
        let phase = if m[4].cos() > 0.0 { m[3] + m[5] } else { m[3] - m[5] };
        [q[0], q[1], q[2], wrap(phase), q[4], 0.0]
    } else {
        *q
    }
}

/// Every element of `a` is near some element of `b` (multiplicities ignored).
fn covered(a: &[[f64; 6]], b: &[[f64; 6]], eps: f64) -> bool {
    a.iter().all(|x| b.iter().any(|y| same(x, y, eps)))
}

/// Check 5: Singular poses of each kind on every robot.
#[test]
fn ik_sets_agree_at_singular_poses() {
    let mut cases = 0;
    for robot in robots() {
        let p = *robot.opw();
        let theirs = OPWKinematics::new(opw_parameters(&robot));
        let q_of = |m: [f64; 6]| -> [f64; 6] { std::array::from_fn(|i| ikpath::robot::joint_from_model(&p, i, m[i])) };
        let psi3 = p.a2.atan2(p.c3);
        let mut poses: Vec<(&str, Pose)> = Vec::new();
        for (k, m) in [
            ("wrist m5 = 0", [0.3, 0.2, -0.4, 0.7, 0.0, -0.5]),
            ("wrist m5 = pi", [0.3, 0.2, -0.4, 0.7, PI, -0.5]),
            ("elbow stretched", [0.2, 0.4, -psi3, 0.3, 0.6, -0.2]),
            ("elbow folded", [0.2, 0.4, PI - psi3, 0.3, 0.6, -0.2]),
            ("elbow + wrist", [-1.0, 0.9, -psi3, 0.0, 0.0, 1.0]),
        ] {
            poses.push((k, fk(&robot, &q_of(m)).unwrap()));
        }
        // the wrist centre on the base axis (b = 0) or on the cylinder rho = |b|
        let base = fk(&robot, &q_of([0.4, 0.3, 0.5, 0.2, 0.9, -0.3])).unwrap();
        let z = base.rotation.matrix().column(2).into_owned();
        let c = Vector3::new(-p.b * 0.6, p.b * 0.8, p.c1 + 0.5 * (p.c2 + p.c3));
        poses.push((
            "shoulder",
            Pose {
                position: c + p.c4 * z,
                ..base
            },
        ));
        for (kind, target) in poses {
            let ours = ik(&robot, &target).unwrap();
            let t = theirs.inverse(&to_opw(&target));
            let o = flat(&ours);
            let ctx = format!("{} {kind}", robot.name());
            for s in &o {
                let (dp, dr) = fk(&robot, s).unwrap().distance(&target);
                assert!(dp <= tol::FK_POSITION && dr <= tol::FK_ROTATION, "{ctx}: ours {s:?}");
            }
            for s in &t {
                let (dp, dr) = fk(&robot, s).unwrap().distance(&target);
                assert!(dp < THEIRS_FK && dr < THEIRS_FK, "{ctx}: theirs {s:?}: {dp:e} {dr:e}");
            }
            if kind == "elbow folded" && o.is_empty() && t.is_empty() {
                continue; // a folded elbow out of reach of the arm (c1, a1 put it below the base)
            }
            assert!(
                !o.is_empty() && !t.is_empty(),
                "{ctx}: ours {} theirs {}",
                o.len(),
                t.len()
            );
            if kind == "shoulder" && p.b == 0.0 {
                // q1 is free: a one-parameter family each side; FK-exactness is the comparison
                assert!(ours.solutions.iter().flatten().all(|s| s.singularity.shoulder), "{ctx}");
                continue;
            }
            if kind == "elbow folded" && (p.c2 - p.a2.hypot(p.c3)).abs() < 1e-12 {
                // c2 = k (Staubli TX2-140): folded, the wrist centre is on joint 2's axis and q2
                // is free as well; rs-opw-kinematics samples that family, ikpath returns one member
                assert!(ours.solutions.iter().flatten().any(|s| s.singularity.elbow), "{ctx}");
                continue;
            }
            let (oc, tc): (Vec<_>, Vec<_>) = (
                o.iter().map(|q| canonical(&p, q)).collect(),
                t.iter().map(|q| canonical(&p, q)).collect(),
            );
            assert!(covered(&oc, &tc, SAME_SINGULAR), "{ctx}: ours {oc:?}\n theirs {tc:?}");
            assert!(covered(&tc, &oc, SAME_SINGULAR), "{ctx}: theirs {tc:?}\n ours {oc:?}");
            cases += 1;
        }
    }
    assert!(cases > 100, "{cases} singular cases compared");
}

/// Check 6: With the robot's limits as rs-opw-kinematics constraints, both keep the same solutions: ours
/// are those with a copy inside the limits ([`ikpath::kinematics::expand_copies`]), theirs the
/// solutions within its circular constraint ranges.
#[test]
fn limit_filtering_agrees() {
    use rs_opw_kinematics::constraints::Constraints;
    for robot in robots() {
        let l = robot.limits();
        let from: [f64; 6] = std::array::from_fn(|i| l[i].min);
        let to: [f64; 6] = std::array::from_fn(|i| l[i].max);
        let theirs = OPWKinematics::new_with_constraints(opw_parameters(&robot), Constraints::new(from, to, 0.0));
        runner(300)
            .run(&joints(-PI, PI), |q| {
                let target = fk(&robot, &q).unwrap();
                let ours = ik(&robot, &target).unwrap();
                if ours.solutions.iter().flatten().any(|s| s.singularity.any()) {
                    return Ok(());
                }
                let kept: Vec<[f64; 6]> = ours
                    .solutions
                    .iter()
                    .flatten()
                    .filter(|s| !ikpath::kinematics::expand_copies(&robot, LimitSet::Table1, &s.q).is_empty())
                    .map(|s| s.q)
                    .collect();
                let t = theirs.inverse(&to_opw(&target));
                let r = one_for_one(&kept, &t, tol::SAME_JOINTS);
                prop_assert!(r.is_ok(), "{} q = {:?}: {}", robot.name(), q, r.unwrap_err());
                Ok(())
            })
            .unwrap();
    }
}
