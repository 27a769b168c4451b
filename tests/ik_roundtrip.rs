//! FK(IK(x)) = x and IK(FK(q)) contains q under the right label, on random joint vectors.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`) so CI runs a few
//! thousand and a soak run a million (ruckig-style seeded stress tests).

use ikpath::kinematics::{fk, ik, Branch, IkSolution, IkSolutions, Pose};
use ikpath::robot::{wrap, JointLimit, LimitSet, Robot};
use ikpath::tol;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

mod common;
use common::runner;

fn within(limits: &[JointLimit; 6]) -> impl Strategy<Value = [f64; 6]> {
    let r = |l: JointLimit| l.min..=l.max;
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

/// Joint agreement for a recovered solution, radians. Random poses sit at a random distance from
/// the singularities; the error of an IK joint grows like `1e-16 / distance`, so 1e-6 leaves room
/// for poses 1e-9 from a singularity without excusing a wrong solution (wrong ones differ by O(1)).
const RECOVER: f64 = 1e-6;

/// Whether solution `s` is the joint vector `q`, up to what a singularity leaves undetermined:
/// at the wrist, only q4 + q6 (theta5 = 0) or q4 - q6 (theta5 = pi) is determined; at the elbow the
/// two elbow solutions coincide, so q may sit on the partner; at the shoulder q1 is free.
fn recovers(s: &IkSolution, q: &[f64; 6], sols: &IkSolutions) -> bool {
    let same = |a: &[f64; 6], idx: &[usize]| idx.iter().all(|&i| angle_diff(a[i], q[i]) < RECOVER);
    if same(&s.q, &[0, 1, 2, 3, 4, 5]) {
        return true;
    }
    let sg = s.singularity;
    if sg.shoulder {
        return true; // q1 free: every joint may differ; FK-exactness is checked separately
    }
    if sg.elbow {
        let partner = Branch::PAPER[(s.branch.index() % 4) ^ 1];
        let partner = if s.branch.is_flip() { partner.flipped() } else { partner };
        if sols.get(partner).is_some_and(|p| same(&p.q, &[0, 1, 2, 3, 4, 5])) {
            return true;
        }
    }
    if sg.wrist && same(&s.q, &[0, 1, 2, 4]) {
        let sum = if s.q[4].cos() > 0.0 { 1.0 } else { -1.0 };
        return angle_diff(s.q[3] + sum * s.q[5], q[3] + sum * q[5]) < RECOVER;
    }
    false
}

/// Structural invariants of one IK answer: each slot holds its own branch; front and rear arms
/// come in elbow pairs and with their flips (0, 4 or 8 solutions); a flip is exactly
/// `(theta4 + pi, -theta5, theta6 + pi)` of its partner; the eight solutions of a non-singular pose are distinct.
fn check_structure(robot: &Robot, sols: &IkSolutions) -> Result<(), TestCaseError> {
    let model = |q: &[f64; 6]| robot.opw().model_angles(q);
    for (i, s) in sols.solutions.iter().enumerate() {
        if let Some(s) = s {
            prop_assert_eq!(s.branch.index(), i);
        }
        let partner = &sols.solutions[Branch::ALL[i].flipped().index()];
        prop_assert_eq!(s.is_some(), partner.is_some());
        let elbow = &sols.solutions[(i & 4) | ((i % 4) ^ 1)];
        prop_assert_eq!(s.is_some(), elbow.is_some());
    }
    let pi = std::f64::consts::PI;
    for b in Branch::PAPER {
        if let (Some(n), Some(f)) = (sols.get(b), sols.get(b.flipped())) {
            prop_assert!((0..3).all(|i| n.q[i] == f.q[i]));
            // in model angles m = s q - o: (m4 + pi, -m5, m6 + pi)
            let (mn, mf) = (model(&n.q), model(&f.q));
            prop_assert!(angle_diff(mf[3], mn[3] + pi) < 1e-12);
            prop_assert!(angle_diff(mf[4], -mn[4]) < 1e-12);
            prop_assert!(angle_diff(mf[5], mn[5] + pi) < 1e-12);
        }
    }
    let all: Vec<&IkSolution> = sols.solutions.iter().flatten().collect();
    if all.iter().all(|s| !s.singularity.any()) {
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                let d = (0..6).map(|k| angle_diff(a.q[k], b.q[k])).fold(0.0, f64::max);
                prop_assert!(d > tol::SAME_JOINTS, "{} and {} coincide", a.branch, b.branch);
            }
        }
    }
    Ok(())
}

#[test]
fn fk_ik_round_trip_table1_limits() {
    let robot = Robot::akb_irv1();
    runner(4000)
        .run(&within(robot.limits()), |q| {
            let target = fk(&robot, &q).unwrap();
            let sols = ik(&robot, &target).unwrap();
            assert_fk_exact(&robot, &target, &sols);
            // q is among the solutions, under the label its geometry gives. No blanket excuse for
            // singular solutions: a singular pose only relaxes the joints it leaves undetermined.
            let b = label_of(&robot, &q);
            let s = sols.get(b);
            prop_assert!(s.is_some(), "q = {:?}: branch {} missing", q, b);
            prop_assert!(
                recovers(s.unwrap(), &q, &sols),
                "q = {:?} not recovered on {}: {:?}",
                q,
                b,
                sols
            );
            prop_assert!(sols.within_limits(&robot, LimitSet::Table1)[b.index()]);
            check_structure(&robot, &sols)?;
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
            let b = label_of(&robot, &q);
            let s = sols.get(b);
            prop_assert!(s.is_some(), "q = {:?}: branch {} missing", q, b);
            prop_assert!(recovers(s.unwrap(), &q, &sols), "q = {:?} not recovered on {}", q, b);
            check_structure(&robot, &sols)?;
            Ok(())
        })
        .unwrap();
}

#[path = "common/labels.rs"]
mod labels;

/// The label of a joint vector, from its geometry alone (independent of the solver's code path):
/// see `tests/common/labels.rs`.
fn label_of(robot: &Robot, q: &[f64; 6]) -> Branch {
    labels::geometric_label(robot, q).0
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
    // docs/conventions.md section 6: theta3 = DBC + (pi - ABC) >= atan(d4/a3) = 69.6 deg > 60 deg.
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

/// The class the solver covers is "the Table 1 structure with any lengths and offsets": the round
/// trip must hold on random robots of that class too (signed a1, a2, a3, d1, d4, d6; any offsets).
#[test]
fn fk_ik_round_trip_random_robots_of_the_class() {
    use ikpath::robot::DhRow;
    let pi = std::f64::consts::PI;
    let all = [JointLimit { min: -pi, max: pi }; 6];
    let len = |lo: f64, hi: f64| lo..=hi;
    let geometry = (
        (len(-0.4, 0.4), len(0.05, 1.0), len(-0.4, 0.4)),
        (len(-0.5, 1.0), len(0.05, 1.0), len(-0.3, 0.3)),
        proptest::array::uniform6(-pi..=pi),
        proptest::bool::ANY,
    );
    runner(2000)
        .run(
            &(geometry, within(&all)),
            |(((a1, a2, a3), (d1, d4, d6), off, neg), q)| {
                let alpha = [pi / 2.0, 0.0, pi / 2.0, -pi / 2.0, pi / 2.0, 0.0];
                let a = [a1, if neg { -a2 } else { a2 }, a3, 0.0, 0.0, 0.0];
                let d = [d1, 0.0, 0.0, if neg { -d4 } else { d4 }, 0.0, d6];
                let dh = std::array::from_fn(|i| DhRow {
                    a: a[i],
                    alpha: alpha[i],
                    d: d[i],
                    offset: off[i],
                });
                let robot = Robot::new("random", "proptest", dh, [JointLimit::NONE; 6], Default::default()).unwrap();
                let target = fk(&robot, &q).unwrap();
                let sols = ik(&robot, &target).unwrap();
                assert_fk_exact(&robot, &target, &sols);
                let b = label_of(&robot, &q);
                let s = sols.get(b);
                prop_assert!(s.is_some(), "q = {:?}: branch {} missing on {:?}", q, b, dh);
                prop_assert!(
                    recovers(s.unwrap(), &q, &sols),
                    "q = {:?} not recovered on {}, {:?}",
                    q,
                    b,
                    dh
                );
                check_structure(&robot, &sols)?;
                Ok(())
            },
        )
        .unwrap();
}

/// The paper's Section 3.1 point C: E at (0.12, -0.24, 0.82) m, (roll, pitch, yaw) = (pi/3, pi/5,
/// pi/4). The geometry, computed here independently of the solver, says that both shoulders reach
/// the wrist centre strictly inside the elbow's annulus `[|a2 - L|, a2 + L]`, so all four arm
/// configurations (and their flips) exist; each returned solution is FK-exact, its q1 points at (or
/// away from) the wrist centre, and its elbow distance is the law-of-cosines one.
#[test]
fn paper_section_3_1_point() {
    use std::f64::consts::PI;
    let robot = Robot::akb_irv1();
    let target = Pose::from_xyz_rpy([0.12, -0.24, 0.82], [PI / 3.0, PI / 5.0, PI / 4.0]).unwrap();
    let dh = robot.dh().unwrap();
    let z6 = target.rotation.matrix().column(2).into_owned();
    let c = target.position - dh[5].d * z6;
    let rho = c.x.hypot(c.y);
    let l = dh[2].a.hypot(dh[3].d);
    let (lo, hi) = ((dh[1].a - l).abs(), dh[1].a + l);
    for r in [rho - dh[0].a, -rho - dh[0].a] {
        let dist = r.hypot(c.z - dh[0].d);
        assert!(lo < dist && dist < hi, "shoulder-to-wrist {dist} outside ({lo}, {hi})");
    }
    let sols = ik(&robot, &target).unwrap();
    assert_eq!(sols.count(), 8);
    assert_fk_exact(&robot, &target, &sols);
    for s in sols.solutions.iter().flatten() {
        assert!(!s.singularity.any());
        let front = angle_diff(s.q[0], c.y.atan2(c.x)) < 1e-12;
        let rear = angle_diff(s.q[0], c.y.atan2(c.x) + PI) < 1e-12;
        assert_eq!(front, s.branch.shoulder() == ikpath::kinematics::Shoulder::Front);
        assert!(front || rear);
        assert_eq!(label_of(&robot, &s.q), s.branch);
    }
    // The four arm configurations are distinct in (q1, q2, q3).
    for i in 0..4 {
        for j in i + 1..4 {
            let (a, b) = (sols.solutions[i].unwrap().q, sols.solutions[j].unwrap().q);
            assert!((0..3).any(|k| angle_diff(a[k], b[k]) > 1e-3));
        }
    }
}
