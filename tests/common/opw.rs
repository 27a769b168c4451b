//! The AKB-IRV1 class in rs-opw-kinematics' parameters, shared by `tests/opw_crosscheck.rs` (which
//! derives and proves the mapping: FK equality on random joints) and `benches/ik.rs` (which times
//! both solvers on the same poses). Included with `#[path]`, not as a test target of its own.

use std::f64::consts::PI;

use ikpath::kinematics::Pose;
use ikpath::robot::Robot;
use rs_opw_kinematics::glam::{DMat3, DQuat, DVec3};
use rs_opw_kinematics::kinematic_traits::Pose as OpwPose;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;

/// The OPW parameters of a robot of ikpath's class (all DH offsets 0), per the derivation in
/// `tests/opw_crosscheck.rs`.
pub fn opw_parameters(robot: &Robot) -> Parameters {
    let dh = robot.dh();
    Parameters {
        a1: dh[0].a,
        a2: -dh[2].a,
        b: 0.0,
        c1: dh[0].d,
        c2: dh[1].a,
        c3: dh[3].d,
        c4: dh[5].d,
        offsets: [0.0, -PI / 2.0, -PI / 2.0, PI, 0.0, 0.0],
        sign_corrections: [1, -1, -1, 1, 1, 1],
        dof: 6,
    }
}

/// Our pose as an OPW (glam) pose; nalgebra and glam are both column-major.
pub fn to_opw(p: &Pose) -> OpwPose {
    let cols: [f64; 9] = p
        .rotation
        .matrix()
        .as_slice()
        .try_into()
        .expect("a 3x3 matrix has 9 entries");
    OpwPose::from_parts(
        DVec3::new(p.position.x, p.position.y, p.position.z),
        DQuat::from_mat3(&DMat3::from_cols_array(&cols)),
    )
}
