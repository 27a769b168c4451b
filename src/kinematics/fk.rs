//! Forward kinematics: tool pose, every intermediate frame, the geometric Jacobian.

use nalgebra::{Matrix3, Matrix4, Matrix6, Rotation3, Vector3};

use super::pose::Pose;
use crate::error::{check_finite, Result};
use crate::robot::{Joints, Robot};

/// `A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)` as (rotation, translation).
#[inline]
fn dh_transform(theta: f64, d: f64, a: f64, alpha: f64) -> (Matrix3<f64>, Vector3<f64>) {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    (
        Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca),
        Vector3::new(a * ct, a * st, d),
    )
}

/// Every DH frame in the base frame: `frames[0]` is the base (identity), `frames[i]` is `0_T_i`,
/// `frames[6]` is the tool pose. Positions in metres.
///
/// # Errors
/// [`crate::Error::NonFinite`] if a joint value is NaN or infinite.
///
/// # Complexity
/// Six 4x4 products: constant time.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, kinematics::fk_frames};
/// let f = fk_frames(&Robot::akb_irv1(), &[0.0; 6]).unwrap();
/// assert_eq!(f[0].position.norm(), 0.0);
/// assert!((f[1].position.z - 0.370).abs() < 1e-15);
/// ```
pub fn fk_frames(robot: &Robot, q: &Joints) -> Result<[Pose; 7]> {
    check_finite("joints", q)?;
    let mut frames = [Pose {
        position: Vector3::zeros(),
        rotation: Rotation3::identity(),
    }; 7];
    let mut r = Matrix3::identity();
    let mut p = Vector3::zeros();
    for (i, row) in robot.dh().iter().enumerate() {
        let (ri, pi) = dh_transform(q[i] + row.offset, row.d, row.a, row.alpha);
        p += r * pi;
        r *= ri;
        frames[i + 1] = Pose {
            position: p,
            rotation: Rotation3::from_matrix_unchecked(r),
        };
    }
    Ok(frames)
}

/// The tool pose `base_T_tool` at joint vector `q` (radians).
///
/// # Errors
/// [`crate::Error::NonFinite`] if a joint value is NaN or infinite.
///
/// # Complexity
/// Constant time.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, kinematics::fk};
/// // all joints zero: the arm stretches along x0, the wrist points along x0.
/// let p = fk(&Robot::akb_irv1(), &[0.0; 6]).unwrap();
/// assert!((p.position.x - (0.1 + 0.3 + 0.11136)).abs() < 1e-12);
/// ```
pub fn fk(robot: &Robot, q: &Joints) -> Result<Pose> {
    Ok(fk_frames(robot, q)?[6])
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

/// The geometric Jacobian at `q`, in the base frame, for the tool point E: rows 0-2 map joint rates
/// (rad/s) to E's linear velocity (m/s), rows 3-5 to the tool's angular velocity (rad/s).
/// Column `i` is `[z_{i-1} x (p_E - o_{i-1}); z_{i-1}]`.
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
    let mut j = Matrix6::zeros();
    for (i, frame) in frames.iter().take(6).enumerate() {
        let z = frame.rotation.matrix().column(2).into_owned();
        let o = frame.position;
        let lin = z.cross(&(pe - o));
        j.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
        j.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
    }
    Ok(j)
}

#[cfg(test)]
mod tests {
    use super::*;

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
