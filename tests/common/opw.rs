//! rs-opw-kinematics at the test boundary, shared by `tests/opw_crosscheck.rs` and `benches/ik.rs`
//! (included with `#[path]`, not a test target of its own): ikpath's OPW parameters in its
//! `Parameters`, every preset's rs-opw-kinematics constructor, and pose conversions (glam's
//! matrices are column-major like nalgebra's; its quaternion order is x, y, z, w).

#![allow(dead_code)] // each including target uses a part

use ikpath::kinematics::Pose;
use ikpath::robot::Robot;
use rs_opw_kinematics::glam::{DMat3, DQuat, DVec3};
use rs_opw_kinematics::kinematic_traits::Pose as OpwPose;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;

/// A robot's OPW parameters as rs-opw-kinematics takes them (same convention: `m = s q - o`).
pub fn opw_parameters(robot: &Robot) -> Parameters {
    let p = robot.opw();
    Parameters {
        a1: p.a1,
        a2: p.a2,
        b: p.b,
        c1: p.c1,
        c2: p.c2,
        c3: p.c3,
        c4: p.c4,
        offsets: p.offsets,
        sign_corrections: p.sign_corrections,
        dof: 6,
    }
}

/// Every industrial preset with rs-opw-kinematics' own constructor of the same arm.
pub fn rs_opw_presets() -> Vec<(&'static str, Parameters)> {
    vec![
        ("igus-rebel", Parameters::igus_rebel()),
        ("abb-irb2400-10", Parameters::irb2400_10()),
        ("staubli-tx2-140", Parameters::staubli_tx2_140()),
        ("staubli-tx2-160", Parameters::staubli_tx2_160()),
        ("staubli-tx2-160l", Parameters::staubli_tx2_160l()),
        ("fanuc-r2000ib-200r", Parameters::fanuc_r2000ib_200r()),
        ("kuka-kr6-r700-sixx", Parameters::kuka_kr6_r700_sixx()),
        ("staubli-tx40", Parameters::staubli_tx40()),
        ("staubli-rx160", Parameters::staubli_rx160()),
        ("abb-irb2600-12-165", Parameters::irb2600_12_165()),
        ("abb-irb4600-60-205", Parameters::irb4600_60_205()),
        ("abb-irb120-3-58", Parameters::irb120_3_58()),
        ("abb-irb1200-5-90", Parameters::irb1200_5_90()),
        ("abb-irb1200-7-70", Parameters::irb1200_7_70()),
        ("abb-irb1600-6-120", Parameters::irb1600_6_120()),
        ("abb-irb4600-40-255", Parameters::irb4600_40_255()),
        ("fanuc-lrmate200ib", Parameters::fanuc_lrmate200ib()),
        ("fanuc-m6ib", Parameters::fanuc_m6ib()),
        ("fanuc-m10ia", Parameters::fanuc_m10ia()),
        ("fanuc-m16ib20", Parameters::fanuc_m16ib20()),
        ("fanuc-m20ia", Parameters::fanuc_m20ia()),
        ("fanuc-m20ib25", Parameters::fanuc_m20ib25()),
        ("kuka-kr6-r900-2", Parameters::kuka_kr6_r900_2()),
        ("kuka-kr10-r1420", Parameters::kuka_kr10_r1420()),
        ("kuka-kr150-r3100-2", Parameters::kuka_kr150_r3100_2()),
        ("abb-1600", Parameters::abb_1600()),
    ]
}

/// Our pose as an OPW (glam) pose.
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

/// An OPW (glam) pose as ours.
pub fn from_opw(p: &OpwPose) -> Pose {
    let m = DMat3::from_quat(p.rotation).to_cols_array();
    Pose::from_parts(
        nalgebra::Vector3::new(p.translation.x, p.translation.y, p.translation.z),
        nalgebra::Matrix3::from_column_slice(&m),
    )
    .unwrap()
}
