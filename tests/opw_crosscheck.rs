//! Cross-check against an independent implementation: rs-opw-kinematics 3.0.0 (a Rust port of the
//! OPW closed form, Brandstoetter et al. 2014), a dev-dependency only.
//!
//! # The mapping, derived
//! OPW (KUKA-style) measures joint 2 from the vertical and puts the elbow offset into `a2`, with
//! the forearm `k = sqrt(a2^2 + c3^2)` at angle `q2 + q3 + atan2(a2, c3)` from the vertical. Our
//! standard DH arm has the upper arm at `theta2` from the horizontal and the virtual forearm `L`
//! at `theta2 + theta3 - atan2(d4, a3)`. Matching the two:
//! - lengths: `a1 = a1`, `c1 = d1`, `c2 = a2(DH)`, `c3 = d4`, `c4 = d6`, `b = 0`,
//!   `a2(OPW) = -a3(DH)` (so that `atan2(a2, c3) = atan2(d4, a3) - pi/2`);
//! - joints (OPW internal angle `= j * sign - offset`): `q2 = pi/2 - theta2`, `q3 = pi/2 - theta3`,
//!   that is sign -1, offset -pi/2 on joints 2 and 3;
//! - wrist: our `R03 = Rz(theta1) Rx(pi/2) Rz(theta2 + theta3) Rx(pi/2)` equals OPW's `R0c * Rz(pi)`
//!   (column by column: x and y flip, z agrees), and our `R36 = Rz(theta4) Rx(-pi/2) Rz(theta5)
//!   Rx(pi/2) Rz(theta6) = Rz(theta4) Ry(theta5) Rz(theta6)` is OPW's ZYZ wrist, so `q4 = theta4 - pi`
//!   (offset pi), `q5 = theta5`, `q6 = theta6`; the tool frames coincide (no constant rotation).
//!
//! With these signs and offsets the external OPW joint vector is *our* joint vector, which
//! `fk_agrees_on_random_joints` proves before any IK comparison is trusted.

use std::f64::consts::PI;

use ikpath::kinematics::{fk, ik, Pose};
use ikpath::robot::{wrap, Robot};
use ikpath::tol;
use proptest::prelude::*;
use rs_opw_kinematics::glam::DMat3;
use rs_opw_kinematics::kinematic_traits::{Kinematics, Pose as OpwPose};
use rs_opw_kinematics::kinematics_impl::OPWKinematics;

mod common;
use common::runner;

#[path = "common/opw.rs"]
mod opw;
use opw::{opw_parameters, to_opw};

fn from_opw(p: &OpwPose) -> Pose {
    let m = DMat3::from_quat(p.rotation).to_cols_array();
    Pose::from_parts(
        nalgebra::Vector3::new(p.translation.x, p.translation.y, p.translation.z),
        nalgebra::Matrix3::from_column_slice(&m),
    )
    .unwrap()
}

fn joints(lo: f64, hi: f64) -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(lo..=hi)
}

fn same(a: &[f64; 6], b: &[f64; 6], eps: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| wrap(x - y).abs() <= eps)
}

/// Step 1, the mapping: for random joint vectors our FK and OPW's FK give the same tool pose.
#[test]
fn fk_agrees_on_random_joints() {
    let robot = Robot::akb_irv1();
    let opw = OPWKinematics::new(opw_parameters(&robot));
    runner(2000)
        .run(&joints(-PI, PI), |q| {
            let ours = fk(&robot, &q).unwrap();
            let theirs = from_opw(&opw.forward(&q));
            let (dp, dr) = ours.distance(&theirs);
            // OPW's pose goes through a quaternion: a few ulps of rotation, 1e-15 m of position.
            prop_assert!(dp < 1e-12 && dr < 1e-12, "q = {:?}: {:e} m, {:e} rad", q, dp, dr);
            Ok(())
        })
        .unwrap();
}

/// Step 2, IK: on random poses (FK of random joints), every one of our solutions is one of OPW's
/// and vice versa, solution for solution. OPW returns a `Vec` of FK-verified, de-duplicated
/// solutions (up to 8); away from singularities both sets have the same size.
#[test]
fn ik_solution_sets_agree_on_random_poses() {
    let robot = Robot::akb_irv1();
    let opw = OPWKinematics::new(opw_parameters(&robot));
    let compared = std::cell::Cell::new(0usize);
    runner(2000)
        .run(&joints(-PI, PI), |q| {
            let target = fk(&robot, &q).unwrap();
            let ours = ik(&robot, &target).unwrap();
            let theirs = opw.inverse(&to_opw(&target));
            if ours.solutions.iter().flatten().any(|s| s.singularity.any()) {
                return Ok(()); // compared in `singular_poses_both_fk_exact`
            }
            prop_assert_eq!(
                ours.count(),
                theirs.len(),
                "q = {:?}: ours {:?} theirs {:?}",
                q,
                ours,
                theirs
            );
            let mut used = [false; 8];
            for s in ours.solutions.iter().flatten() {
                let k = theirs
                    .iter()
                    .enumerate()
                    .position(|(k, t)| !used[k] && same(&s.q, t, tol::SAME_JOINTS));
                prop_assert!(
                    k.is_some(),
                    "q = {:?}: our {} {:?} not among OPW's {:?}",
                    q,
                    s.branch,
                    s.q,
                    theirs
                );
                used[k.unwrap()] = true;
            }
            compared.set(compared.get() + 1);
            Ok(())
        })
        .unwrap();
    let n = compared.get();
    assert!(
        n > 1900 || std::env::var("IKPATH_CASES").is_ok(),
        "only {n} poses compared"
    );
}

/// With the Table 1 limits as OPW constraints, both sides agree on which solutions are allowed.
#[test]
fn limit_filtering_agrees() {
    use rs_opw_kinematics::constraints::Constraints;
    let robot = Robot::akb_irv1();
    let l = robot.limits();
    let from: [f64; 6] = std::array::from_fn(|i| l[i].min);
    let to: [f64; 6] = std::array::from_fn(|i| l[i].max);
    let opw = OPWKinematics::new_with_constraints(opw_parameters(&robot), Constraints::new(from, to, 0.0));
    runner(1000)
        .run(&joints(-PI, PI), |q| {
            let target = fk(&robot, &q).unwrap();
            let ours = ik(&robot, &target).unwrap();
            if ours.solutions.iter().flatten().any(|s| s.singularity.any()) {
                return Ok(());
            }
            let ok = ours.within_limits(&robot, ikpath::LimitSet::Table1);
            let theirs = opw.inverse(&to_opw(&target));
            prop_assert_eq!(ok.iter().filter(|b| **b).count(), theirs.len());
            for (s, _) in ours.solutions.iter().zip(ok).filter(|(_, ok)| *ok) {
                let s = s.unwrap();
                prop_assert!(theirs.iter().any(|t| same(&s.q, t, tol::SAME_JOINTS)));
            }
            Ok(())
        })
        .unwrap();
}

/// At singular poses the two libraries legitimately differ in *which* joint vectors they return
/// (OPW de-duplicates coincident elbows and picks J4/J6 near zero; ikpath keeps all eight slots and
/// pins theta4 = 0): both must still be FK-exact, and every OPW solution's pose must be ours.
#[test]
fn singular_poses_both_fk_exact() {
    let robot = Robot::akb_irv1();
    let opw = OPWKinematics::new(opw_parameters(&robot));
    let stretched = robot.dh()[3].d.atan2(robot.dh()[2].a);
    for q in [
        [0.3, 0.2, -0.4, 0.7, 0.0, -0.5],      // wrist
        [0.2, 0.4, stretched, 0.3, 0.6, -0.2], // elbow
        [-1.0, 0.9, stretched, 0.0, 0.0, 1.0], // elbow + wrist
    ] {
        let target = fk(&robot, &q).unwrap();
        let ours = ik(&robot, &target).unwrap();
        let theirs = opw.inverse(&to_opw(&target));
        assert!(!theirs.is_empty());
        for t in &theirs {
            let (dp, dr) = fk(&robot, t).unwrap().distance(&target);
            assert!(dp < 1e-8 && dr < 1e-8, "OPW solution {t:?}: {dp:e} {dr:e}");
        }
        for s in ours.solutions.iter().flatten() {
            let (dp, dr) = fk(&robot, &s.q).unwrap().distance(&target);
            assert!(dp <= tol::FK_POSITION && dr <= tol::FK_ROTATION);
        }
        assert!(
            ours.count() >= theirs.len(),
            "{q:?}: ours {} < theirs {}",
            ours.count(),
            theirs.len()
        );
    }
}
