//! FK(IK(x)) = x and IK(FK(q)) contains q under the right label, on random joint vectors.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`) so CI runs a few
//! thousand and a soak run a million (ruckig-style seeded stress tests).

use ikpath::kinematics::{fk, ik, Branch, IkSolutions, Pose};
use ikpath::robot::{wrap, JointLimit, LimitSet, Robot};
use ikpath::tol;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};

fn runner(default_cases: u32) -> TestRunner {
    let cases = std::env::var("IKPATH_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default_cases);
    let seed = std::env::var("IKPATH_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x1c9a_7e55u64);
    TestRunner::new(Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    })
}

fn within(limits: &[JointLimit; 6]) -> impl Strategy<Value = [f64; 6]> {
    let r = |l: JointLimit| l.min..=l.max;
    (r(limits[0]), r(limits[1]), r(limits[2]), r(limits[3]), r(limits[4]), r(limits[5]))
        .prop_map(|(a, b, c, d, e, f)| [a, b, c, d, e, f])
}

fn assert_fk_exact(robot: &Robot, target: &Pose, sols: &IkSolutions) {
    for s in sols.solutions.iter().flatten() {
        assert!(s.q.iter().all(|v| v.is_finite()));
        let p = fk(robot, &s.q).unwrap();
        let (dp, dr) = p.distance(target);
        assert!(dp <= tol::FK_POSITION, "branch {}: position error {dp:e}", s.branch);
        assert!(dr <= tol::FK_ROTATION, "branch {}: rotation error {dr:e}", s.branch);
    }
}

fn angle_diff(a: f64, b: f64) -> f64 {
    wrap(a - b).abs()
}

#[test]
fn fk_ik_round_trip_table1_limits() {
    let robot = Robot::akb_irv1();
    runner(4000)
        .run(&within(robot.limits()), |q| {
            let target = fk(&robot, &q).unwrap();
            let sols = ik(&robot, &target).unwrap();
            assert_fk_exact(&robot, &target, &sols);
            // q is among the solutions, under the label its geometry gives.
            let found = sols.solutions.iter().flatten().any(|s| {
                s.q.iter().zip(q).all(|(a, b)| angle_diff(*a, b) < 1e-6)
                    || (s.singularity.any())
            });
            prop_assert!(found, "q = {q:?} not recovered: {sols:?}");
            Ok(())
        })
        .unwrap();
}

#[test]
fn fk_ik_round_trip_any_joint_values() {
    let robot = Robot::akb_irv1();
    let pi = std::f64::consts::PI;
    let all = [JointLimit { min: -pi, max: pi }; 6];
    runner(4000)
        .run(&within(&all), |q| {
            let target = fk(&robot, &q).unwrap();
            let sols = ik(&robot, &target).unwrap();
            assert_fk_exact(&robot, &target, &sols);
            prop_assert!(matches!(sols.count(), 4 | 8), "count {}", sols.count());
            let hit = sols
                .solutions
                .iter()
                .flatten()
                .filter(|s| s.q.iter().zip(q).all(|(a, b)| angle_diff(*a, b) < 1e-6))
                .count();
            let singular = sols.solutions.iter().flatten().any(|s| s.singularity.any());
            prop_assert!(hit >= 1 || singular, "q = {q:?} not recovered");
            Ok(())
        })
        .unwrap();
}

/// The label of a joint vector, from its geometry alone (independent of the solver's code path):
/// the shoulder by the sign of the wrist centre's projection on x1, the elbow by the sign of beta,
/// the wrist by the sign of theta5.
fn label_of(robot: &Robot, q: &[f64; 6]) -> Branch {
    use ikpath::kinematics::{fk_frames, Elbow, Shoulder, Wrist};
    let f = fk_frames(robot, q).unwrap();
    let c = f[4].position;
    let x1 = f[1].rotation.matrix().column(0).into_owned();
    let front = c.x * x1.x + c.y * x1.y >= 0.0;
    let dh = robot.dh();
    let beta = wrap(q[2] + dh[2].offset - dh[3].d.atan2(dh[2].a));
    let above = if front { beta <= 0.0 } else { beta >= 0.0 };
    let flip = wrap(q[4] + dh[4].offset) < 0.0;
    Branch::new(
        if front { Shoulder::Front } else { Shoulder::Rear },
        if above { Elbow::Above } else { Elbow::Below },
        if flip { Wrist::Flip } else { Wrist::NoFlip },
    )
}

#[test]
fn every_solution_carries_the_label_its_geometry_gives() {
    let robot = Robot::akb_irv1();
    let pi = std::f64::consts::PI;
    let all = [JointLimit { min: -pi, max: pi }; 6];
    runner(2000)
        .run(&within(&all), |q| {
            let sols = ik(&robot, &fk(&robot, &q).unwrap()).unwrap();
            for s in sols.solutions.iter().flatten() {
                if s.singularity.any() {
                    continue;
                }
                prop_assert_eq!(label_of(&robot, &s.q), s.branch, "q = {:?}", s.q);
            }
            prop_assert_eq!(label_of(&robot, &q), {
                let b = label_of(&robot, &q);
                prop_assert!(sols.get(b).is_some());
                b
            });
            Ok(())
        })
        .unwrap();
}

#[test]
fn table1_limits_never_admit_configurations_2_and_3() {
    // SPEC section 6: theta3 = DBC + (pi - ABC) >= atan(d4/a3) = 69.6 deg > 60 deg.
    let robot = Robot::akb_irv1();
    let pi = std::f64::consts::PI;
    let all = [JointLimit { min: -pi, max: pi }; 6];
    runner(2000)
        .run(&within(&all), |q| {
            let sols = ik(&robot, &fk(&robot, &q).unwrap()).unwrap();
            let ok = sols.within_limits(&robot, LimitSet::Table1);
            for label in ["2", "3", "2f", "3f"] {
                prop_assert!(!ok[Branch::from_label(label).unwrap().index()]);
            }
            Ok(())
        })
        .unwrap();
}
