//! Tool poses in the base frame (docs/conventions.md section 1).

use nalgebra::{Matrix3, Matrix4, Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{check_finite, Result};

/// A pose of the tool frame (DH frame 6, origin at the end-effector point E) in the base frame
/// (DH frame 0): `base_T_tool`. Position in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Position of E in the base frame, metres.
    pub position: Vector3<f64>,
    /// Orientation `R06` of the tool frame in the base frame.
    pub rotation: Rotation3<f64>,
}

impl Pose {
    /// A pose from a position (metres) and roll, pitch, yaw (radians) with `R = Rz(yaw) Ry(pitch)
    /// Rx(roll)`, the paper's Eq. 8.
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`] if any of the six numbers is NaN or infinite.
    ///
    /// # Example
    /// ```
    /// let p = ikpath::kinematics::Pose::from_xyz_rpy([0.5, 0.0, 0.6], [0.1, 0.2, 0.3]).unwrap();
    /// let rpy = p.rpy();
    /// assert!((rpy[0] - 0.1).abs() < 1e-12 && (rpy[1] - 0.2).abs() < 1e-12 && (rpy[2] - 0.3).abs() < 1e-12);
    /// ```
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Result<Pose> {
        check_finite("pose.position", &xyz)?;
        check_finite("pose.rpy", &rpy)?;
        Ok(Pose {
            position: Vector3::from(xyz),
            rotation: Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]),
        })
    }

    /// A pose from a position and a rotation matrix (assumed orthonormal).
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`] if any entry is NaN or infinite.
    ///
    /// # Example
    /// ```
    /// use nalgebra::{Matrix3, Vector3};
    /// let p = ikpath::kinematics::Pose::from_parts(Vector3::new(0.5, 0.0, 0.6), Matrix3::identity()).unwrap();
    /// assert_eq!(p.rpy(), [0.0, 0.0, 0.0]);
    /// ```
    pub fn from_parts(position: Vector3<f64>, rotation: Matrix3<f64>) -> Result<Pose> {
        check_finite("pose.position", position.as_slice())?;
        check_finite("pose.rotation", rotation.as_slice())?;
        Ok(Pose {
            position,
            rotation: Rotation3::from_matrix_unchecked(rotation),
        })
    }

    /// (roll, pitch, yaw), radians, with `R = Rz(yaw) Ry(pitch) Rx(roll)`; pitch in `[-pi/2, pi/2]`.
    pub fn rpy(&self) -> [f64; 3] {
        let (r, p, y) = self.rotation.euler_angles();
        [r, p, y]
    }

    /// The 4x4 homogeneous matrix.
    pub fn matrix(&self) -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(self.rotation.matrix());
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.position);
        m
    }

    /// Distance to another pose: (position error in metres, rotation angle of `R_a^T R_b` in radians).
    ///
    /// # Example
    /// ```
    /// let a = ikpath::kinematics::Pose::from_xyz_rpy([0.5, 0.0, 0.6], [0.0, 0.0, 0.0]).unwrap();
    /// let b = ikpath::kinematics::Pose::from_xyz_rpy([0.5, 0.0, 0.7], [0.0, 0.0, 0.2]).unwrap();
    /// let (dp, dr) = a.distance(&b);
    /// assert!((dp - 0.1).abs() < 1e-12 && (dr - 0.2).abs() < 1e-12);
    /// ```
    pub fn distance(&self, other: &Pose) -> (f64, f64) {
        let dp = (self.position - other.position).norm();
        let m = (self.rotation.inverse() * other.rotation).into_inner();
        // atan2(|sin|, cos) stays accurate near 0, where acos((trace - 1) / 2) loses half the digits.
        let sin = 0.5
            * ((m[(2, 1)] - m[(1, 2)]).powi(2) + (m[(0, 2)] - m[(2, 0)]).powi(2) + (m[(1, 0)] - m[(0, 1)]).powi(2))
                .sqrt();
        let cos = 0.5 * (m.trace() - 1.0);
        (dp, sin.atan2(cos))
    }
}

/// Serde form of a pose: `{ "position": [x, y, z], "rpy": [roll, pitch, yaw] }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseRecord {
    /// Metres.
    pub position: [f64; 3],
    /// Radians, `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub rpy: [f64; 3],
}
