//! Robustness on arbitrary inputs (the proptest twin of the cargo-fuzz targets in `fuzz/`, so that
//! CI exercises the same properties on stable without libFuzzer): arbitrary f64 bit patterns (NaN,
//! inf, huge, denormal, negative zero) into FK, the Jacobian, pose construction and IK, and
//! arbitrary bytes and mutated robot files into the robot TOML parser. Properties: no panic; an
//! `Err` or a value, never a NaN or infinity in a returned joint vector, pose or Jacobian; and where
//! the input is a valid pose, every IK answer is FK-exact.

use ikpath::kinematics::{fk, ik, jacobian, Pose};
use ikpath::robot::Robot;
use ikpath::tol;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

mod common;
use common::runner;

/// Any f64, weighted towards the awkward ones.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -4.0f64..4.0,
        1 => any::<u64>().prop_map(f64::from_bits),
        1 => prop::sample::select(vec![
            0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, f64::MIN, f64::MIN_POSITIVE,
            5e-324, -5e-324, 1e-300, 1e300, 1e154, 1e-154, std::f64::consts::PI, 1.0, -1.0,
        ]),
    ]
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The library-level check a fuzz target makes on one IK call.
fn check_ik(robot: &Robot, pose: &Pose) {
    let m = pose.rotation.matrix();
    let orthonormal =
        (m.transpose() * m - Matrix3::identity()).amax() <= tol::ROTATION_ORTHONORMAL && m.determinant() > 0.0;
    let r = ik(robot, pose);
    assert_eq!(
        r.is_ok(),
        orthonormal && finite(pose.position.as_slice()),
        "{pose:?}: {r:?}"
    );
    if let Ok(sols) = r {
        for s in sols.solutions.iter().flatten() {
            assert!(finite(&s.q), "non-finite joint {:?} for pose {pose:?}", s.q);
        }
    }
}

#[test]
fn fk_and_jacobian_on_arbitrary_joints() {
    let robot = Robot::akb_irv1();
    runner(20000)
        .run(&proptest::array::uniform6(any_f64()), |q| {
            match fk(&robot, &q) {
                Ok(p) => {
                    prop_assert!(finite(&q));
                    prop_assert!(finite(p.position.as_slice()) && finite(p.rotation.matrix().as_slice()));
                    let j = jacobian(&robot, &q).unwrap();
                    prop_assert!(finite(j.as_slice()));
                    // FK of any finite q is reachable: IK returns q's pose on some branch, FK-exact
                    // as long as the pose is of robot size (huge angles are fine, FK is periodic)
                    let sols = ik(&robot, &p).unwrap();
                    prop_assert!(sols.count() >= 4);
                    for s in sols.solutions.iter().flatten() {
                        let (dp, dr) = fk(&robot, &s.q).unwrap().distance(&p);
                        prop_assert!(
                            dp <= tol::FK_POSITION && dr <= tol::FK_ROTATION,
                            "{:?}: {:e} {:e}",
                            q,
                            dp,
                            dr
                        );
                    }
                }
                Err(_) => prop_assert!(!finite(&q)),
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn ik_on_arbitrary_xyz_rpy() {
    let robot = Robot::akb_irv1();
    runner(20000)
        .run(&proptest::array::uniform6(any_f64()), |v| {
            match Pose::from_xyz_rpy([v[0], v[1], v[2]], [v[3], v[4], v[5]]) {
                Ok(p) => {
                    prop_assert!(finite(&v));
                    check_ik(&robot, &p);
                    if let Ok(sols) = ik(&robot, &p) {
                        for s in sols.solutions.iter().flatten() {
                            let (dp, dr) = fk(&robot, &s.q).unwrap().distance(&p);
                            prop_assert!(
                                dp <= tol::FK_POSITION && dr <= tol::FK_ROTATION,
                                "{:?}: {:e} {:e}",
                                v,
                                dp,
                                dr
                            );
                        }
                    }
                }
                Err(_) => prop_assert!(!finite(&v)),
            }
            Ok(())
        })
        .unwrap();
}

/// A `Pose` has public fields, so IK can be handed any 3x3 matrix, orthonormal or not.
#[test]
fn ik_on_arbitrary_matrices() {
    let robot = Robot::akb_irv1();
    runner(20000)
        .run(
            &(
                proptest::array::uniform3(any_f64()),
                proptest::array::uniform9(any_f64()),
            ),
            |(p, m)| {
                if let Ok(pose) = Pose::from_parts(Vector3::from(p), Matrix3::from_column_slice(&m)) {
                    check_ik(&robot, &pose);
                }
                Ok(())
            },
        )
        .unwrap();
}

#[test]
fn robot_parser_on_arbitrary_bytes() {
    runner(5000)
        .run(&proptest::collection::vec(any::<u8>(), 0..400), |bytes| {
            let text = String::from_utf8_lossy(&bytes);
            let _ = Robot::from_toml_str(&text, "fuzz.toml");
            Ok(())
        })
        .unwrap();
}

/// Mutations of a valid robot file: every numeric value replaced by an arbitrary f64 (written as
/// TOML, including `nan` and `inf`). The parser either refuses with an error or returns a robot
/// that IK handles without NaN.
#[test]
fn robot_parser_on_mutated_files() {
    let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/akb-irv1.toml")).unwrap();
    let lines: Vec<String> = base.lines().map(str::to_string).collect();
    let numeric: Vec<usize> = (0..lines.len())
        .filter(|&i| !lines[i].starts_with('#') && lines[i].contains(" = ") && !lines[i].contains('"'))
        .collect();
    runner(5000)
        .run(
            &(
                proptest::sample::subsequence(numeric.clone(), 1..4),
                proptest::collection::vec(any_f64(), 4),
            ),
            |(which, vals)| {
                let mut l = lines.clone();
                for (k, &i) in which.iter().enumerate() {
                    let key = l[i].split(" = ").next().unwrap().to_string();
                    let v = vals[k];
                    let text = if v.is_nan() {
                        "nan".into()
                    } else if v.is_infinite() {
                        if v > 0.0 {
                            "inf".into()
                        } else {
                            "-inf".into()
                        }
                    } else {
                        format!("{v:?}")
                    };
                    l[i] = format!("{key} = {text}");
                }
                let text = l.join("\n");
                match Robot::from_toml_str(&text, "mutated.toml") {
                    Ok(r) => {
                        for row in r.dh().into_iter().flatten() {
                            prop_assert!(
                                row.a.is_finite()
                                    && row.d.is_finite()
                                    && row.alpha.is_finite()
                                    && row.offset.is_finite()
                            );
                        }
                        for lim in r.limits() {
                            prop_assert!(lim.min <= lim.max);
                        }
                        for q in [[0.0; 6], [0.3, -0.2, 0.4, 1.0, -0.5, 2.0]] {
                            let p = fk(&r, &q).unwrap();
                            check_ik(&r, &p);
                        }
                    }
                    Err(e) => {
                        let msg = e.to_string();
                        prop_assert!(msg.starts_with("mutated.toml: ") && !msg.contains('\n'), "{}", msg);
                    }
                }
                Ok(())
            },
        )
        .unwrap();
}

/// Targeted: a reachable wrist centre with a sane approach axis but an arbitrary (huge, denormal,
/// zero) first column, the part of the matrix the reach test does not see.
#[test]
fn ik_on_reachable_centre_with_arbitrary_x_axis() {
    let robot = Robot::akb_irv1();
    runner(20000)
        .run(
            &(
                proptest::array::uniform3(any_f64()),
                proptest::array::uniform3(any_f64()),
                proptest::array::uniform3(-1.0f64..1.0),
            ),
            |(x, y, z)| {
                let m = Matrix3::from_columns(&[Vector3::from(x), Vector3::from(y), Vector3::from(z)]);
                if let Ok(pose) = Pose::from_parts(Vector3::new(0.4, 0.1, 0.5), m) {
                    check_ik(&robot, &pose);
                }
                Ok(())
            },
        )
        .unwrap();
}

/// Regression (found by the fuzz property `ik_on_arbitrary_matrices`' targeted twin below): columns
/// at the top of the f64 range made the R36 dot products overflow, and `inf - inf` in theta6's
/// inputs reached q6 as NaN. `ik` now refuses a matrix that is not a rotation, with an error.
#[test]
fn ik_overflowing_matrix_entries() {
    let robot = Robot::akb_irv1();
    let big = [f64::MAX, -f64::MAX, 1e308, f64::INFINITY];
    for &a in &big {
        for &b in &big {
            for z in [[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 0.0, 0.0]] {
                let m = Matrix3::new(a, b, z[0], b, a, z[1], a, a, z[2]);
                let pose = Pose {
                    position: Vector3::new(0.4, 0.1, 0.5),
                    rotation: nalgebra::Rotation3::from_matrix_unchecked(m),
                };
                check_ik(&robot, &pose);
                let m = Matrix3::new(a, 0.0, z[0], -a, 0.0, z[1], a, 0.0, z[2]);
                let pose = Pose {
                    position: Vector3::new(0.4, 0.1, 0.5),
                    rotation: nalgebra::Rotation3::from_matrix_unchecked(m),
                };
                check_ik(&robot, &pose);
            }
        }
    }
}

/// A hand-built `Pose` whose matrix is a reflection, scaled, or only nearly orthonormal: refused
/// with an error naming `pose.rotation` beyond `tol::ROTATION_ORTHONORMAL`, accepted inside it.
#[test]
fn non_rotation_matrices_are_refused_by_name() {
    let robot = Robot::akb_irv1();
    let at = |m: Matrix3<f64>| Pose {
        position: Vector3::new(0.4, 0.1, 0.5),
        rotation: nalgebra::Rotation3::from_matrix_unchecked(m),
    };
    let reflection = Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0);
    for m in [
        reflection,
        Matrix3::identity() * 2.0,
        Matrix3::zeros(),
        Matrix3::identity() * (1.0 + 1e-5),
    ] {
        match ik(&robot, &at(m)) {
            Err(ikpath::Error::InvalidSetting { field, .. }) => assert_eq!(field, "pose.rotation"),
            other => panic!("{m}: {other:?}"),
        }
    }
    let nearly = Matrix3::identity() * (1.0 + 1e-8);
    assert!(ik(&robot, &at(nearly)).is_ok());
}
