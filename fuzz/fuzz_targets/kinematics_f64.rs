//! FK, Jacobian and IK on arbitrary f64 bit patterns (NaN, inf, huge, denormal, -0). The first
//! byte picks the mode; the rest is read as little-endian f64s. Properties: no panic; `Err` exactly
//! for non-finite input (or a non-rotation matrix); no NaN or infinity in any returned value; IK of
//! a valid pose and of an FK image is FK-exact.
#![no_main]

use ikpath::kinematics::{fk, ik, jacobian, Pose};
use ikpath::robot::Robot;
use ikpath::tol;
use libfuzzer_sys::fuzz_target;
use nalgebra::{Matrix3, Rotation3, Vector3};

fn floats(data: &[u8]) -> Vec<f64> {
    data.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect()
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn check(robot: &Robot, pose: &Pose, exact: bool) {
    if let Ok(sols) = ik(robot, pose) {
        for s in sols.solutions.iter().flatten() {
            assert!(finite(&s.q), "{:?} at {pose:?}", s.q);
            if exact {
                let (dp, dr) = fk(robot, &s.q).unwrap().distance(pose);
                assert!(dp <= tol::FK_POSITION && dr <= tol::FK_ROTATION, "{dp:e} {dr:e} at {pose:?}");
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else { return };
    let v = floats(rest);
    let robot = Robot::akb_irv1();
    match mode % 3 {
        0 if v.len() >= 6 => {
            let q: [f64; 6] = v[..6].try_into().unwrap();
            match fk(&robot, &q) {
                Ok(p) => {
                    assert!(finite(&q));
                    assert!(finite(p.position.as_slice()) && finite(p.rotation.matrix().as_slice()));
                    assert!(finite(jacobian(&robot, &q).unwrap().as_slice()));
                    let sols = ik(&robot, &p).expect("FK image is a valid pose");
                    assert!(sols.count() >= 4, "FK image unreachable: {q:?}");
                    check(&robot, &p, true);
                }
                Err(_) => assert!(!finite(&q)),
            }
        }
        1 if v.len() >= 6 => match Pose::from_xyz_rpy([v[0], v[1], v[2]], [v[3], v[4], v[5]]) {
            Ok(p) => check(&robot, &p, true),
            Err(_) => assert!(!finite(&v[..6])),
        },
        2 if v.len() >= 12 => {
            let pose = Pose {
                position: Vector3::new(v[0], v[1], v[2]),
                rotation: Rotation3::from_matrix_unchecked(Matrix3::from_column_slice(&v[3..12])),
            };
            check(&robot, &pose, false);
        }
        _ => {}
    }
});
