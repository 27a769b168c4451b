//! Forward kinematics of the OPW model: tool pose, the frames on every joint axis, the geometric
//! Jacobian.
//!
//! In model angles `m = s q - o` ([`crate::robot::OpwParameters`]): `C = Rz(m1) (a1 + c2 sin m2 +
//! a2 cos g + c3 sin g, b, c2 cos m2 - a2 sin g + c3 cos g) + (0, 0, c1)` with `g = m2 + m3`, the
//! forearm frame `R0c = Rz(m1) Ry(g)`, the wrist `Rce = Rz(m4) Ry(m5) Rz(m6)`, the flange at
//! `C + c4 z_e`; the robot's base and tool frames, where set, wrap the model's.

use nalgebra::{Matrix3, Matrix4, Matrix6, Rotation3, Vector3};

use super::pose::Pose;
use crate::error::{check_finite, Result};
use crate::robot::{Joints, Robot};

#[inline]
fn rz(t: f64) -> Matrix3<f64> {
    let (s, c) = t.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

#[inline]
fn ry(t: f64) -> Matrix3<f64> {
    let (s, c) = t.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// The frames of the model chain in the model base frame: `[base, A, B, C (forearm), C (after joint
/// 4), C (after joint 5), flange]`.
fn model_frames(robot: &Robot, q: &Joints) -> [(Matrix3<f64>, Vector3<f64>); 7] {
    let p = robot.opw();
    let m = p.model_angles(q);
    let r1 = rz(m[0]);
    let a = r1 * Vector3::new(p.a1, p.b, p.c1);
    let r2 = r1 * ry(m[1]);
    let b = a + r2 * Vector3::new(0.0, 0.0, p.c2);
    let r3 = r2 * ry(m[2]);
    let c = b + r3 * Vector3::new(p.a2, 0.0, p.c3);
    let r4 = r3 * rz(m[3]);
    let r5 = r4 * ry(m[4]);
    let r6 = r5 * rz(m[5]);
    let f = c + p.c4 * r6.column(2);
    [
        (Matrix3::identity(), Vector3::zeros()),
        (r1, a),
        (r2, b),
        (r3, c),
        (r4, c),
        (r5, c),
        (r6, f),
    ]
}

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
    let model = robot.model();
    let frames = model_frames(robot, q);
    let mut out = frames.map(|(r, p)| Pose {
        position: p,
        rotation: Rotation3::from_matrix_unchecked(r),
    });
    out[6] = model.tool_of(&out[6]);
    if let Some(b) = &model.base {
        for f in out.iter_mut().take(6) {
            *f = Pose {
                position: b.position + b.rotation * f.position,
                rotation: b.rotation * f.rotation,
            };
        }
    }
    Ok(out)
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
    let model = robot.model();
    let p = &model.opw;
    let m = p.model_angles(q);
    let (s1, c1) = m[0].sin_cos();
    let (s2, c2) = m[1].sin_cos();
    let (s3, c3) = m[2].sin_cos();
    // g = m2 + m3 by angle addition: the sum of two huge finite angles may overflow
    let (sg, cg) = (s2 * c3 + c2 * s3, c2 * c3 - s2 * s3);
    let (s4, c4) = m[3].sin_cos();
    let (s5, c5) = m[4].sin_cos();
    let (s6, c6) = m[5].sin_cos();
    // wrist centre in the arm plane (x1, z), then turned by m1
    let x = p.a1 + p.c2 * s2 + p.a2 * cg + p.c3 * sg;
    let z = p.c1 + p.c2 * c2 - p.a2 * sg + p.c3 * cg;
    let c = Vector3::new(c1 * x - s1 * p.b, s1 * x + c1 * p.b, z);
    #[rustfmt::skip]
    let r0c = Matrix3::new(
        c1 * cg, -s1, c1 * sg,
        s1 * cg, c1, s1 * sg,
        -sg, 0.0, cg,
    );
    #[rustfmt::skip]
    let rce = Matrix3::new(
        c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5,
        s4 * c5 * c6 + c4 * s6, -s4 * c5 * s6 + c4 * c6, s4 * s5,
        -s5 * c6, s5 * s6, c5,
    );
    let r = r0c * rce;
    let flange = Pose {
        position: c + p.c4 * r.column(2),
        rotation: Rotation3::from_matrix_unchecked(r),
    };
    Ok(if model.has_frames() {
        model.tool_of(&flange)
    } else {
        flange
    })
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
