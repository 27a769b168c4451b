//! The arm as a serial chain of six revolute joints: the link frames as a function of the joint
//! vector.
//!
//! Body 0 is the base (the robot's base frame, fixed); body `i` (1..=6) is what joint `i` moves.
//! Joint `i` sits at a fixed transform `origin_i` from body `i - 1`'s frame and turns body `i`
//! about its unit `axis_i` (in that frame) by the angle `sign_i q_i - offset_i`:
//!
//! `base_T_body_i(q) = base_T_body_{i-1}(q) . origin_i . Rot(axis_i, sign_i q_i - offset_i)`,
//! and the tool frame is `base_T_body_6(q) . tool`.
//!
//! A URDF chain has `sign = 1`, `offset = 0` (ikpath's joint value is the URDF's); a robot given by
//! OPW parameters ([`Chain::from_robot`]) has the OPW model's chain, with its signs, offsets and
//! base and tool frames. Either way the tool frame equals [`crate::kinematics::fk`] (tested).

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::robot::{Joints, Robot};

/// One revolute joint of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainJoint {
    /// The joint's name (the URDF's, or `joint_1` .. `joint_6`).
    pub name: String,
    /// The joint frame in the previous body's frame.
    pub origin: Isometry3<f64>,
    /// The unit axis, in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// The joint angle is `sign * q - offset` (radians).
    pub sign: f64,
    /// See `sign`.
    pub offset: f64,
}

/// Six revolute joints and the tool frame on the last body.
///
/// # Example
/// ```
/// use ikpath::{geometry::Chain, kinematics::fk, robot::Robot};
/// let r = Robot::akb_irv1();
/// let c = Chain::from_robot(&r);
/// let q = [0.1, -0.2, 0.3, 0.4, -0.5, 0.6];
/// let (t, f) = (c.tool(&q), fk(&r, &q).unwrap());
/// assert!((t.translation.vector - f.position).norm() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// Joints 1 to 6.
    pub joints: [ChainJoint; 6],
    /// The tool frame in body 6's frame.
    pub tool: Isometry3<f64>,
}

impl Chain {
    /// The chain of a robot's OPW model: `Rz(m1) . T(a1, b, c1) . Ry(m2) . T(0, 0, c2) . Ry(m3) .
    /// T(a2, 0, 0) . Rz(m4) . T(0, 0, c3) . Ry(m5) . T(0, 0, c4) . Rz(m6)` with model angles
    /// `m = s q - o`, inside the robot's base frame and before its tool frame. Joint 4's frame
    /// sits at the elbow point (after `a2`), joint 5's at the wrist centre, joint 6's at the
    /// flange.
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let c = ikpath::geometry::Chain::from_robot(&ikpath::robot::Robot::akb_irv1());
    /// assert_eq!(c.joints[1].origin.translation.vector.z, 0.370);
    /// ```
    pub fn from_robot(robot: &Robot) -> Chain {
        let p = robot.opw();
        let t = |x: f64, y: f64, z: f64| Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::identity());
        let iso = |pose: Option<&crate::kinematics::Pose>| {
            pose.map_or_else(Isometry3::identity, |f| {
                Isometry3::from_parts(
                    Translation3::from(f.position),
                    UnitQuaternion::from_rotation_matrix(&f.rotation),
                )
            })
        };
        let origins = [
            iso(robot.base_frame()),
            t(p.a1, p.b, p.c1),
            t(0.0, 0.0, p.c2),
            t(p.a2, 0.0, 0.0),
            t(0.0, 0.0, p.c3),
            t(0.0, 0.0, p.c4),
        ];
        let axes = [
            Vector3::z_axis(),
            Vector3::y_axis(),
            Vector3::y_axis(),
            Vector3::z_axis(),
            Vector3::y_axis(),
            Vector3::z_axis(),
        ];
        let joints = std::array::from_fn(|i| ChainJoint {
            name: format!("joint_{}", i + 1),
            origin: origins[i],
            axis: axes[i],
            sign: f64::from(p.sign_corrections[i]),
            offset: p.offsets[i],
        });
        Chain {
            joints,
            tool: iso(robot.tool_frame()),
        }
    }

    /// The frames of bodies 0 to 6 in the base frame at joint vector `q` (radians); `[0]` is the
    /// identity.
    ///
    /// # Complexity
    /// Six rotations and six products.
    ///
    /// # Example
    /// ```
    /// let c = ikpath::geometry::Chain::from_robot(&ikpath::robot::Robot::akb_irv1());
    /// let f = c.frames(&[0.0; 6]);
    /// assert_eq!(f[0], nalgebra::Isometry3::identity());
    /// ```
    pub fn frames(&self, q: &Joints) -> [Isometry3<f64>; 7] {
        let mut out = [Isometry3::identity(); 7];
        for (i, j) in self.joints.iter().enumerate() {
            let angle = j.sign * q[i] - j.offset;
            out[i + 1] = out[i] * j.origin * UnitQuaternion::from_axis_angle(&j.axis, angle);
        }
        out
    }

    /// The tool frame in the base frame at `q`.
    ///
    /// # Example
    /// ```
    /// let c = ikpath::geometry::Chain::from_robot(&ikpath::robot::Robot::akb_irv1());
    /// assert!((c.tool(&[0.0; 6]).translation.vector.x - 0.51136).abs() < 1e-12);
    /// ```
    pub fn tool(&self, q: &Joints) -> Isometry3<f64> {
        self.frames(q)[6] * self.tool
    }

    /// The joints' names, in order.
    pub fn joint_names(&self) -> [&str; 6] {
        std::array::from_fn(|i| self.joints[i].name.as_str())
    }
}
