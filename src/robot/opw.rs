//! The OPW parameters (Brandstötter, Angerer, Hofbaur 2014): the kinematic class of every robot
//! ikpath solves, and the constants the solver derives from them once.
//!
//! An OPW arm has an ortho-parallel base and a spherical wrist. In its *model* angles
//! `m_i = s_i q_i - o_i` (joint value `q_i`, sign correction `s_i = +-1`, joint offset `o_i`; the
//! convention of ROS-Industrial's opw_kinematics and of rs-opw-kinematics), with every model angle
//! zero the arm points straight up, and the chain from the base frame is
//!
//! `Rz(m1) . T(a1, b, c1) . Ry(m2) . T(0, 0, c2) . Ry(m3) . T(a2, 0, 0) . Rz(m4) . T(0, 0, c3) . Ry(m5) . T(0, 0, c4) . Rz(m6)`
//!
//! (lengths in metres): joint 1 turns about the base `z` axis; joint 2's axis is horizontal, at
//! `a1` ahead of the base axis, `b` to its side and `c1` above the base; `c2` is the upper arm
//! (joint 2 to joint 3, both axes parallel); `a2` the elbow offset and `c3` the forearm, from joint
//! 3 to the wrist centre `C` where the axes of joints 4, 5, 6 meet; `c4` is the distance from `C`
//! to the flange along joint 6's axis. The flange frame is the tool frame of an OPW robot.
//!
//! The chain's forward kinematics lives with the model (`Model::tool_pose`, `Model::frames`):
//! in model angles, `C = Rz(m1) (a1 + c2 sin m2 + a2 cos g + c3 sin g, b, c2 cos m2 - a2 sin g + c3
//! cos g) + (0, 0, c1)` with `g = m2 + m3`, the forearm frame `R0c = Rz(m1) Ry(g)`, the wrist `Rce =
//! Rz(m4) Ry(m5) Rz(m6)`, the flange at `C + c4 z_e`; the robot's base and tool frames, where set,
//! wrap the model's. The kinematics functions ([`crate::kinematics::fk`]) and the loaders that check
//! a fitted model against its source (URDF) both read it here.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Rotation3, Vector3};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::pose::Pose;
use crate::tol;

/// The OPW parameters of one arm: seven lengths (metres), six joint offsets (radians) and six sign
/// corrections, with model angle `m_i = sign_corrections[i] * q_i - offsets[i]`.
///
/// # Example
/// ```
/// use ikpath::robot::OpwParameters;
/// let p = OpwParameters { a1: 0.1, a2: -0.135, c1: 0.615, c2: 0.705, c3: 0.755, c4: 0.085, ..Default::default() };
/// assert!(p.validate().is_ok());
/// assert_eq!(p.sign_corrections, [1; 6]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OpwParameters {
    /// Shoulder offset ahead of the base axis (along the arm plane's `x1`), metres.
    pub a1: f64,
    /// Elbow offset: from joint 3 to the forearm's axis (joint 4's), perpendicular to it, metres.
    pub a2: f64,
    /// Lateral offset of the arm plane from the base axis (along joint 2's axis), metres.
    pub b: f64,
    /// Height of joint 2's axis above the base frame, metres.
    pub c1: f64,
    /// Upper arm: distance between the parallel axes of joints 2 and 3, metres (positive).
    pub c2: f64,
    /// Forearm: from joint 3 (plus `a2`) to the wrist centre along joint 4's axis, metres.
    pub c3: f64,
    /// Wrist centre to flange along joint 6's axis, metres.
    pub c4: f64,
    /// Joint offsets `o_i`, radians.
    pub offsets: [f64; 6],
    /// Sign corrections `s_i`, each `1` or `-1`.
    pub sign_corrections: [i8; 6],
}

impl Default for OpwParameters {
    /// All lengths 0, offsets 0, signs `+1` (not a valid arm by itself: set the lengths).
    fn default() -> Self {
        OpwParameters {
            a1: 0.0,
            a2: 0.0,
            b: 0.0,
            c1: 0.0,
            c2: 0.0,
            c3: 0.0,
            c4: 0.0,
            offsets: [0.0; 6],
            sign_corrections: [1; 6],
        }
    }
}

impl OpwParameters {
    /// The seven lengths with their names, in the order `a1, a2, b, c1, c2, c3, c4`.
    pub fn lengths(&self) -> [(&'static str, f64); 7] {
        [
            ("a1", self.a1),
            ("a2", self.a2),
            ("b", self.b),
            ("c1", self.c1),
            ("c2", self.c2),
            ("c3", self.c3),
            ("c4", self.c4),
        ]
    }

    /// Checks that the parameters describe an arm the solver handles.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite length or offset (named `opw.<field>`);
    /// [`Error::InvalidSetting`] for a sign correction other than `+-1`, an upper arm `c2` that is
    /// not positive, or a forearm with `a2 = c3 = 0`.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::OpwParameters;
    /// let bad = OpwParameters { c2: 0.0, c3: 0.5, ..Default::default() };
    /// assert!(bad.validate().unwrap_err().to_string().contains("opw.c2"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        for (name, v) in self.lengths() {
            if !v.is_finite() {
                return Err(Error::NonFinite {
                    what: format!("opw.{name}"),
                    index: 0,
                    value: v,
                });
            }
        }
        crate::error::check_finite("opw.offsets", &self.offsets)?;
        if let Some(i) = self.sign_corrections.iter().position(|s| *s != 1 && *s != -1) {
            return Err(Error::invalid_setting(
                format!("opw.sign_corrections[{i}]"),
                self.sign_corrections[i],
                "a sign correction is 1 or -1",
            ));
        }
        if self.c2 <= tol::STRUCTURE {
            return Err(Error::invalid_setting(
                "opw.c2",
                self.c2,
                "the upper arm (distance between the axes of joints 2 and 3) must be positive",
            ));
        }
        if self.a2.hypot(self.c3) <= tol::STRUCTURE {
            return Err(Error::invalid_setting(
                "opw.c3",
                self.c3,
                "the forearm from joint 3 to the wrist centre (a2, c3) must not vanish",
            ));
        }
        Ok(())
    }

    /// Model angles `m_i = s_i q_i - o_i` of the joint vector `q` (radians).
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::OpwParameters;
    /// let p = OpwParameters { offsets: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0], sign_corrections: [1, 1, 1, -1, 1, 1], ..Default::default() };
    /// assert_eq!(p.model_angles(&[0.0, 0.0, 0.0, 0.5, 0.0, 0.0])[2..4], [1.0, -0.5]);
    /// ```
    pub fn model_angles(&self, q: &[f64; 6]) -> [f64; 6] {
        std::array::from_fn(|i| f64::from(self.sign_corrections[i]) * q[i] - self.offsets[i])
    }
}

/// What the solver needs of a robot, derived once from its OPW parameters and frames (the
/// "data" half of Pinocchio's model / data split is the caller's stack; this is model).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Model {
    /// The parameters themselves.
    pub opw: OpwParameters,
    /// Length of the virtual forearm from joint 3 to the wrist centre, `k = sqrt(a2^2 + c3^2)`, metres.
    pub forearm: f64,
    /// `(cos, sin)` of `psi3 = atan2(a2, c3)`, the forearm's angle against joint 4's axis, i.e.
    /// `(c3 / k, a2 / k)`.
    pub forearm_dir: (f64, f64),
    /// `psi3 = atan2(a2, c3)`, radians.
    pub psi3: f64,
    /// Whether the noflip slot takes the model wrist with `m5` in `[-pi, 0]` (joint 5's sign
    /// correction is `-1`): "noflip" means the bend of joint 5 in the direction its value increases.
    pub swap_wrist: bool,
    /// The IK's nine joint values of an arm, `q1, q2, q3`, the noflip wrist `q4, q5, q6` and the flip
    /// wrist, are `+-angle_i + add[i]` of the model angles `m1, m2, m3, m4, m5, m6, m4, m5, m6` (the
    /// model's wrist with `m5` in `[0, pi]`): `q = s (m + o)` with the flip `(m4 + pi, -m5, m6 + pi)`
    /// and the swap of [`Model::swap_wrist`] folded in. The sign is applied as a flip of the sign bit
    /// (`negate[i]` is `1 << 63` or 0), which is what multiplying by `-1` or `1` gives for every
    /// number but a NaN, without a multiplication's latency.
    pub negate: [u64; 9],
    /// See [`Model::negate`].
    pub add: [f64; 9],
    /// `(cos, sin)` of the model angle `m4` at which the noflip solution's joint 4 reads 0, used at
    /// the wrist singularity (`m4 = -o4`, or `pi - o4` when the wrists are swapped).
    pub pin4: (f64, f64),
    /// The model base frame in the robot's base frame, when they differ.
    pub base: Option<Pose>,
    /// The robot's tool frame in the model's flange frame, when they differ.
    pub tool: Option<Pose>,
}

impl Model {
    /// Derives the solver constants. The parameters must be validated.
    pub fn new(opw: OpwParameters, base: Option<Pose>, tool: Option<Pose>) -> Model {
        let forearm = opw.a2.hypot(opw.c3);
        let sign = opw.sign_corrections.map(f64::from);
        let swap_wrist = sign[4] < 0.0;
        // noflip = (m4 + d, e m5, m6 + d), flip = (m4 + pi - d, -e m5, m6 + pi - d): d = 0, e = 1, or
        // d = pi, e = -1 when swapped
        let (d, e) = if swap_wrist { (PI, -1.0) } else { (0.0, 1.0) };
        let o = &opw.offsets;
        let mul = [
            sign[0],
            sign[1],
            sign[2],
            sign[3],
            sign[4] * e,
            sign[5],
            sign[3],
            -sign[4] * e,
            sign[5],
        ];
        let add = [
            sign[0] * o[0],
            sign[1] * o[1],
            sign[2] * o[2],
            sign[3] * (d + o[3]),
            sign[4] * o[4],
            sign[5] * (d + o[5]),
            sign[3] * (PI - d + o[3]),
            sign[4] * o[4],
            sign[5] * (PI - d + o[5]),
        ];
        let pin = -opw.offsets[3] + if swap_wrist { PI } else { 0.0 };
        let (s, c) = pin.sin_cos();
        Model {
            opw,
            forearm,
            forearm_dir: (opw.c3 / forearm, opw.a2 / forearm),
            psi3: opw.a2.atan2(opw.c3),
            swap_wrist,
            negate: mul.map(|m| if m < 0.0 { 1 << 63 } else { 0 }),
            add,
            pin4: (c, s),
            base,
            tool,
        }
    }

    /// Whether the robot's frames differ from the model's (a base or tool transform applies).
    #[inline]
    pub fn has_frames(&self) -> bool {
        self.base.is_some() || self.tool.is_some()
    }

    /// The model flange pose (model base frame) of a tool pose given in the robot's base frame.
    #[inline]
    pub fn flange_of(&self, pose: &Pose) -> Pose {
        let mut p = *pose;
        if let Some(b) = &self.base {
            let rt = b.rotation.inverse();
            p = Pose {
                position: rt * (p.position - b.position),
                rotation: rt * p.rotation,
            };
        }
        if let Some(t) = &self.tool {
            let rotation = p.rotation * t.rotation.inverse();
            p = Pose {
                position: p.position - rotation * t.position,
                rotation,
            };
        }
        p
    }

    /// The tool pose in the robot's base frame of a model flange pose.
    #[inline]
    pub fn tool_of(&self, flange: &Pose) -> Pose {
        let mut p = *flange;
        if let Some(t) = &self.tool {
            p = Pose {
                position: p.position + p.rotation * t.position,
                rotation: p.rotation * t.rotation,
            };
        }
        if let Some(b) = &self.base {
            p = Pose {
                position: b.position + b.rotation * p.position,
                rotation: b.rotation * p.rotation,
            };
        }
        p
    }
}

impl Model {
    /// The model flange pose (model base frame) at joint vector `q` (radians, finite): the
    /// closed-form chain of the module docs.
    #[inline]
    pub fn flange(&self, q: &[f64; 6]) -> Pose {
        let p = &self.opw;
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
        Pose {
            position: c + p.c4 * r.column(2),
            rotation: Rotation3::from_matrix_unchecked(r),
        }
    }

    /// The tool pose `base_T_tool` (the robot's base frame) at joint vector `q` (radians, finite).
    #[inline]
    pub fn tool_pose(&self, q: &[f64; 6]) -> Pose {
        let flange = self.flange(q);
        if self.has_frames() {
            self.tool_of(&flange)
        } else {
            flange
        }
    }

    /// One frame on every joint axis, in the robot's base frame, at joint vector `q` (radians,
    /// finite): the base, then the frames at `A` (joint 2's axis along `y`), `B` (joint 3's, `y`),
    /// the wrist centre `C` (joint 4's, `z`), `C` after joint 4 (joint 5's, `y`), `C` after joint
    /// 5 (joint 6's, `z`), and the tool pose.
    pub fn frames(&self, q: &[f64; 6]) -> [Pose; 7] {
        let p = &self.opw;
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
        let frames = [
            (Matrix3::identity(), Vector3::zeros()),
            (r1, a),
            (r2, b),
            (r3, c),
            (r4, c),
            (r5, c),
            (r6, f),
        ];
        let mut out = frames.map(|(r, p)| Pose {
            position: p,
            rotation: Rotation3::from_matrix_unchecked(r),
        });
        out[6] = self.tool_of(&out[6]);
        if let Some(b) = &self.base {
            for f in out.iter_mut().take(6) {
                *f = Pose {
                    position: b.position + b.rotation * f.position,
                    rotation: b.rotation * f.rotation,
                };
            }
        }
        out
    }
}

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

/// The joint value `q_i = s_i (m_i + o_i)` (radians) of joint `joint` (0-based) at model angle
/// `model_angle`: the inverse of [`OpwParameters::model_angles`].
///
/// # Example
/// ```
/// use ikpath::robot::{joint_from_model, OpwParameters};
/// let p = OpwParameters { offsets: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0], sign_corrections: [1, 1, -1, 1, 1, 1], ..Default::default() };
/// let q = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
/// let m = p.model_angles(&q);
/// assert!((joint_from_model(&p, 2, m[2]) - 0.3).abs() < 1e-15);
/// ```
pub fn joint_from_model(opw: &OpwParameters, joint: usize, model_angle: f64) -> f64 {
    f64::from(opw.sign_corrections[joint]) * (model_angle + opw.offsets[joint])
}
