//! Forward kinematics: the tool pose, the frames on every joint axis, the geometric Jacobian.
//!
//! The closed-form chain is the robot model's own ([`crate::robot::opw`]: the flange and the axis
//! frames of the OPW arm, wrapped in the robot's base and tool frames); these functions check their
//! input and add what is derived from it.

use nalgebra::{Matrix4, Matrix6};

use crate::error::{check_finite, Result};
use crate::pose::Pose;
use crate::robot::{Joints, Robot};

/// One frame on every joint axis, in the base frame, at joint vector `q` (radians): `frames[0]` is
/// the base (the model base frame, identity unless the robot has a base frame), `frames[1]` sits on
/// joint 2's axis at the OPW point `A` (its `y` axis is joint 2's), `frames[2]` on joint 3's at `B`
/// (`y`), `frames[3]` at the wrist centre `C` with `z` along joint 4's axis (the forearm frame),
/// `frames[4]` at `C` after joint 4 (`y` = joint 5's axis), `frames[5]` at `C` after joint 5 (`z` =
/// joint 6's axis), `frames[6]` is the tool pose. Positions in metres. Joint `i`'s axis turns
/// positively with `q_i` when its sign correction is `+1`, negatively otherwise.
///
/// # Errors
/// [`crate::Error::NonFinite`] if a joint value is NaN or infinite.
///
/// # Complexity
/// A dozen 3x3 products: constant time.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, kinematics::fk_frames};
/// let f = fk_frames(&Robot::akb_irv1(), &[0.0; 6]).unwrap();
/// assert_eq!(f[0].position.norm(), 0.0);
/// assert!((f[1].position.z - 0.370).abs() < 1e-15); // joint 2's axis is 0.37 m up
/// ```
pub fn fk_frames(robot: &Robot, q: &Joints) -> Result<[Pose; 7]> {
    check_finite("joints", q)?;
    Ok(robot.model().frames(q))
}

/// The tool pose `base_T_tool` at joint vector `q` (radians).
///
/// # Errors
/// [`crate::Error::NonFinite`] if a joint value is NaN or infinite.
///
/// # Complexity
/// Constant time: six `sin_cos`, one 3x3 product.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, kinematics::fk};
/// // all joints zero: the arm stretches along x0, the wrist points along x0.
/// let p = fk(&Robot::akb_irv1(), &[0.0; 6]).unwrap();
/// assert!((p.position.x - (0.1 + 0.3 + 0.11136)).abs() < 1e-12);
/// ```
pub fn fk(robot: &Robot, q: &Joints) -> Result<Pose> {
    check_finite("joints", q)?;
    Ok(robot.model().tool_pose(q))
}

/// The tool pose as a 4x4 homogeneous matrix.
///
/// # Errors
/// As [`fk`].
///
/// # Example
/// ```
/// let m = ikpath::kinematics::fk_matrix(&ikpath::robot::Robot::akb_irv1(), &[0.0; 6]).unwrap();
/// assert_eq!(m[(3, 3)], 1.0);
/// ```
pub fn fk_matrix(robot: &Robot, q: &Joints) -> Result<Matrix4<f64>> {
    Ok(fk(robot, q)?.matrix())
}

/// The geometric Jacobian at `q`, in the base frame, for the tool point (the tool frame's origin):
/// rows 0-2 map joint rates (rad/s) to the tool point's linear velocity (m/s), rows 3-5 to the
/// tool's angular velocity (rad/s). Column `i` is `s_i [a_i x (p_tool - o_i); a_i]` with `a_i` the
/// unit axis of joint `i`, `o_i` a point on it ([`fk_frames`]) and `s_i` its sign correction.
///
/// # Errors
/// As [`fk`].
///
/// # Complexity
/// Constant time.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, kinematics::jacobian};
/// let j = jacobian(&Robot::akb_irv1(), &[0.0; 6]).unwrap();
/// assert_eq!(j.column(0)[5], 1.0); // joint 1 spins about z0
/// ```
pub fn jacobian(robot: &Robot, q: &Joints) -> Result<Matrix6<f64>> {
    let frames = fk_frames(robot, q)?;
    let pe = frames[6].position;
    let sign = robot.opw().sign_corrections;
    // which axis of frames[i] is joint i + 1's: z, y, y, z, y, z
    let axis = [2, 1, 1, 2, 1, 2];
    let mut j = Matrix6::zeros();
    for i in 0..6 {
        let z = frames[i].rotation.matrix().column(axis[i]) * f64::from(sign[i]);
        let o = frames[i].position;
        let lin = z.cross(&(pe - o));
        j.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
        j.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
    }
    Ok(j)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// Two routes to the same quantity: the Jacobian against central differences of FK.
    #[test]
    fn jacobian_matches_finite_differences() {
        let robot = Robot::akb_irv1();
        let q = [0.3, -0.4, 0.2, 0.7, -0.9, 1.1];
        let j = jacobian(&robot, &q).unwrap();
        let h = 1e-6;
        let p0 = fk(&robot, &q).unwrap();
        for i in 0..6 {
            let (mut qp, mut qm) = (q, q);
            qp[i] += h;
            qm[i] -= h;
            let (a, b) = (fk(&robot, &qp).unwrap(), fk(&robot, &qm).unwrap());
            let dp = (a.position - b.position) / (2.0 * h);
            // The rotation vector of R(q-h)^T R(q+h) from its skew part: nalgebra's `scaled_axis`
            // takes the angle from acos(trace), which near identity loses ~1e-5 relative here
            // (this test failed on the Jacobian's correct angular rows because of it).
            let m = (b.rotation.inverse() * a.rotation).into_inner();
            let dr = Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)]) / (4.0 * h);
            let dr_base = p0.rotation * dr; // body-frame difference expressed in base
            for k in 0..3 {
                assert!((dp[k] - j[(k, i)]).abs() < 1e-7, "lin {k},{i}");
                assert!((dr_base[k] - j[(k + 3, i)]).abs() < 1e-6, "ang {k},{i}");
            }
        }
    }
}
