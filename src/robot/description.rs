//! The immutable robot: the OPW model the solver reads, optional fixed base and tool frames, joint
//! limits, rates and provenance, validated once when it is built ([`Robot::new`] from DH rows,
//! [`Robot::from_opw`] from OPW parameters; the loaders and presets call one of the two).

use super::dh::{check_dh_class, check_dh_finite, to_opw, DhRow};
use super::joint_limits::{check_limits, JointLimit, LimitSet, LimitViolation, SURVEY_LIMITS};
use super::joints::Joints;
use super::opw::{Model, OpwParameters};
use super::provenance::Provenance;
use super::ranges::{check_dh_ranges, check_ranges};
use super::rates::{check_rates, Rates};
use crate::error::{Error, Result};
use crate::pose::Pose;
use crate::tol;

/// An immutable, validated 6-axis robot of the OPW class.
///
/// Build it with a preset ([`Robot::akb_irv1`], [`Robot::preset`]), from a file ([`Robot::load`]),
/// from DH rows ([`Robot::new`]) or from OPW parameters ([`Robot::from_opw`]); all routes run the
/// same validation and produce the same model.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    pub(super) name: String,
    pub(super) source: String,
    pub(super) provenance: Provenance,
    pub(super) dh: Option<[DhRow; 6]>,
    pub(super) model: Model,
    pub(super) limits: [JointLimit; 6],
    pub(super) rates: Rates,
    /// The joints' own names (a URDF's), `None` for robots that do not name them.
    pub(super) joint_names: Option<[String; 6]>,
}

/// The joint names of a robot whose description does not name its joints: ROS-Industrial's
/// `joint_1` .. `joint_6` (the names its support packages give most six-axis arms).
pub const DEFAULT_JOINT_NAMES: [&str; 6] = ["joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"];

impl Robot {
    /// Builds and validates a robot from standard-DH rows of the paper's class (converted to OPW
    /// parameters, [`to_opw`](super::to_opw); the rows are kept for display, [`Robot::dh`]).
    ///
    /// `rates` are optional per-joint magnitudes: velocity (rad/s), acceleration (rad/s^2) and jerk
    /// (rad/s^3).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN in any row or rate; [`Error::InvalidSetting`] naming the field
    /// for a badly scaled number ([`check_dh_ranges`](super::check_dh_ranges), then [`check_ranges`](super::check_ranges): lengths, offsets,
    /// twists, limits, and limits whose `2pi` copies would exceed
    /// [`crate::tol::MAX_CANDIDATES_PER_POINT`]); [`Error::UnsupportedStructure`] naming the
    /// first DH entry outside the supported class; [`Error::InvalidLimits`] for `min > max` or a NaN
    /// limit; [`Error::InvalidSetting`] for a non-positive rate.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::Robot;
    /// let akb = Robot::akb_irv1();
    /// let copy = Robot::new("copy", "test", *akb.dh().unwrap(), *akb.limits(), Default::default()).unwrap();
    /// assert_eq!(copy.opw(), akb.opw());
    /// ```
    pub fn new(name: &str, source: &str, dh: [DhRow; 6], limits: [JointLimit; 6], rates: Rates) -> Result<Robot> {
        check_dh_finite(&dh)?;
        check_dh_ranges(&dh)?;
        check_dh_class(&dh)?;
        let mut r = Robot::from_opw(name, source, to_opw(&dh), limits, rates)?;
        r.dh = Some(dh);
        Ok(r)
    }

    /// Builds and validates a robot from OPW parameters (model base frame = base frame, flange =
    /// tool frame; see [`Robot::with_frames`] for others).
    ///
    /// # Errors
    /// The errors of [`OpwParameters::validate`]; [`Error::InvalidSetting`] naming the field for a
    /// badly scaled number ([`check_ranges`](super::check_ranges): lengths, offsets, one-sided or far-off limits, limits
    /// whose `2pi` copies would exceed [`crate::tol::MAX_CANDIDATES_PER_POINT`]);
    /// [`Error::InvalidLimits`] for `min > max` or a NaN limit; [`Error::InvalidSetting`] for a
    /// non-positive or NaN rate.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::{JointLimit, OpwParameters, Robot};
    /// let p = OpwParameters { a1: 0.1, a2: -0.135, c1: 0.615, c2: 0.705, c3: 0.755, c4: 0.085,
    ///     offsets: [0.0, 0.0, -std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0], ..Default::default() };
    /// let r = Robot::from_opw("irb2400", "doc", p, [JointLimit::NONE; 6], Default::default()).unwrap();
    /// assert!(r.dh().is_none());
    /// ```
    pub fn from_opw(
        name: &str,
        source: &str,
        opw: OpwParameters,
        limits: [JointLimit; 6],
        rates: Rates,
    ) -> Result<Robot> {
        opw.validate()?;
        check_ranges(&opw, &limits)?;
        check_limits(&limits)?;
        check_rates(&rates)?;
        Ok(Robot {
            name: name.to_string(),
            source: source.to_string(),
            provenance: Provenance {
                geometry: Some(source.to_string()),
                ..Default::default()
            },
            dh: None,
            model: Model::new(opw, None, None),
            limits,
            rates,
            joint_names: None,
        })
    }

    /// The same robot with a fixed base frame (the OPW model's base frame expressed in the robot's
    /// base frame) and a fixed tool frame (the tool frame expressed in the OPW flange frame): FK
    /// then reports `base * flange(q) * tool`, and IK takes poses of that tool frame. `None` is the
    /// identity. Positions in metres.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite entry; [`Error::InvalidSetting`] (field `base` or
    /// `tool`) for a matrix that is not a rotation.
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::{fk, Pose}, robot::Robot};
    /// let tool = Pose::from_xyz_rpy([0.0, 0.0, 0.1], [0.0, 0.0, 0.0]).unwrap();
    /// let r = Robot::akb_irv1().with_frames(None, Some(tool)).unwrap();
    /// let (a, b) = (fk(&Robot::akb_irv1(), &[0.0; 6]).unwrap(), fk(&r, &[0.0; 6]).unwrap());
    /// // 0.1 m further along the approach axis, which points down (-z0) at q = 0
    /// assert!((a.position.z - b.position.z - 0.1).abs() < 1e-12);
    /// ```
    pub fn with_frames(mut self, base: Option<Pose>, tool: Option<Pose>) -> Result<Robot> {
        for (what, frame) in [("base", &base), ("tool", &tool)] {
            if let Some(f) = frame {
                crate::error::check_finite(&format!("{what}.position"), f.position.as_slice())?;
                crate::error::check_finite(&format!("{what}.rotation"), f.rotation.matrix().as_slice())?;
                let m = f.rotation.matrix();
                let worst = (m.transpose() * m - nalgebra::Matrix3::identity()).abs().max();
                if worst > tol::ROTATION_ORTHONORMAL || m.determinant() < 0.0 {
                    return Err(Error::invalid_setting(
                        what,
                        format!("{:?}", m.as_slice()),
                        "not a rotation matrix",
                    ));
                }
            }
        }
        self.dh = self.dh.filter(|_| base.is_none() && tool.is_none());
        self.model = Model::new(self.model.opw, base, tool);
        Ok(self)
    }

    /// The same robot with its joints named (joint 1 first), as a URDF names them.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `joint_names`) for an empty name or a name given twice.
    ///
    /// # Example
    /// ```
    /// let names = ["a1", "a2", "a3", "a4", "a5", "a6"].map(String::from);
    /// let r = ikpath::robot::Robot::akb_irv1().with_joint_names(names).unwrap();
    /// assert_eq!(r.joint_names()[5], "a6");
    /// let twice = ["a", "a", "b", "c", "d", "e"].map(String::from);
    /// assert!(ikpath::robot::Robot::akb_irv1().with_joint_names(twice).is_err());
    /// ```
    pub fn with_joint_names(mut self, names: [String; 6]) -> Result<Robot> {
        for (i, n) in names.iter().enumerate() {
            if n.is_empty() || names[..i].contains(n) {
                return Err(Error::invalid_setting(
                    format!("joint_names[{i}]"),
                    format!("'{n}'"),
                    "every joint needs a name of its own",
                ));
            }
        }
        self.joint_names = Some(names);
        Ok(self)
    }

    /// The joints' names, joint 1 first: the robot file's own (a URDF's joint names), else
    /// [`DEFAULT_JOINT_NAMES`] (`joint_1` .. `joint_6`; the presets and the other robot files name
    /// no joints).
    ///
    /// # Example
    /// ```
    /// assert_eq!(ikpath::robot::Robot::akb_irv1().joint_names()[0], "joint_1");
    /// ```
    pub fn joint_names(&self) -> [&str; 6] {
        match &self.joint_names {
            Some(names) => std::array::from_fn(|i| names[i].as_str()),
            None => DEFAULT_JOINT_NAMES,
        }
    }

    /// The same robot with other rate limits (a MoveIt `joint_limits.yaml` over a URDF's, see
    /// [`crate::moveit::RateOverrides::apply`]), validated as [`Robot::new`] validates them.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a rate that is not positive and finite.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::{Rates, Robot};
    /// let r = Robot::akb_irv1().with_rates(Rates { velocity: Some([1.0; 6]), ..Default::default() }).unwrap();
    /// assert_eq!(r.max_velocity(), Some(&[1.0; 6]));
    /// assert!(Robot::akb_irv1().with_rates(Rates { jerk: Some([0.0; 6]), ..Default::default() }).is_err());
    /// ```
    pub fn with_rates(mut self, rates: Rates) -> Result<Robot> {
        check_rates(&rates)?;
        self.rates = rates;
        Ok(self)
    }

    /// The same robot with another name and provenance (where each number comes from).
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::{Provenance, Robot};
    /// let p = Provenance { maker: Some("nobody".into()), ..Default::default() };
    /// let r = Robot::akb_irv1().with_provenance("copy", p);
    /// assert_eq!((r.name(), r.provenance().maker.as_deref()), ("copy", Some("nobody")));
    /// ```
    pub fn with_provenance(mut self, name: &str, provenance: Provenance) -> Robot {
        self.name = name.to_string();
        self.provenance = provenance;
        self
    }

    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Where the numbers come from, in one line.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Where each group of numbers comes from, and the maker and model.
    pub fn provenance(&self) -> &Provenance {
        &self.provenance
    }

    /// The six DH rows (metres, radians) when the robot was described by them (and has no base or
    /// tool frame of its own); `None` for robots given by OPW parameters, YAML or URDF.
    pub fn dh(&self) -> Option<&[DhRow; 6]> {
        self.dh.as_ref()
    }

    /// The OPW parameters: the kinematic model every computation uses.
    pub fn opw(&self) -> &OpwParameters {
        &self.model.opw
    }

    /// The OPW model's base frame in the robot's base frame, if they differ.
    pub fn base_frame(&self) -> Option<&Pose> {
        self.model.base.as_ref()
    }

    /// The tool frame in the OPW flange frame, if they differ.
    pub fn tool_frame(&self) -> Option<&Pose> {
        self.model.tool.as_ref()
    }

    /// The robot's own limits (radians): what [`LimitSet::Table1`] selects.
    pub fn limits(&self) -> &[JointLimit; 6] {
        &self.limits
    }

    /// Per-joint velocity magnitude limits, rad/s, where known.
    pub fn max_velocity(&self) -> Option<&[f64; 6]> {
        self.rates.velocity.as_ref()
    }

    /// Per-joint acceleration magnitude limits, rad/s^2, where known.
    pub fn max_acceleration(&self) -> Option<&[f64; 6]> {
        self.rates.acceleration.as_ref()
    }

    /// Per-joint jerk magnitude limits, rad/s^3, where known.
    pub fn max_jerk(&self) -> Option<&[f64; 6]> {
        self.rates.jerk.as_ref()
    }

    /// All rate limits.
    pub fn rates(&self) -> &Rates {
        &self.rates
    }

    pub(crate) fn model(&self) -> &Model {
        &self.model
    }

    /// The wrist centre `C` (metres, in the OPW model's base frame) of a tool pose given in the
    /// robot's base frame: where the axes of joints 4, 5 and 6 meet when the tool is at `pose`.
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::fk, robot::Robot};
    /// let r = Robot::akb_irv1();
    /// let p = fk(&r, &[0.0; 6]).unwrap();
    /// assert!((r.wrist_centre(&p).x - (0.1 + 0.3 + 0.11136)).abs() < 1e-12);
    /// ```
    pub fn wrist_centre(&self, pose: &Pose) -> nalgebra::Vector3<f64> {
        let f = self.model.flange_of(pose);
        f.position - self.model.opw.c4 * f.rotation.matrix().column(2)
    }

    /// The limits that a limit set selects for this robot.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::{Robot, LimitSet};
    /// let r = Robot::akb_irv1();
    /// assert!(r.limits_for(LimitSet::None)[0].is_unbounded());
    /// assert_eq!(r.limits_for(LimitSet::Table1), *r.limits());
    /// ```
    pub fn limits_for(&self, set: LimitSet) -> [JointLimit; 6] {
        match set {
            LimitSet::None => [JointLimit::NONE; 6],
            LimitSet::Survey => SURVEY_LIMITS,
            LimitSet::Table1 => self.limits,
        }
    }

    /// Whether `q` is inside the selected limits in every joint.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::{Robot, LimitSet};
    /// let r = Robot::akb_irv1();
    /// assert!(r.within_limits(&[0.0; 6], LimitSet::Table1));
    /// assert!(!r.within_limits(&[0.0, 0.0, 1.2, 0.0, 0.0, 0.0], LimitSet::Table1)); // q3 > 60 deg
    /// ```
    pub fn within_limits(&self, q: &Joints, set: LimitSet) -> bool {
        let l = self.limits_for(set);
        q.iter().zip(l.iter()).all(|(v, l)| l.contains(*v))
    }

    /// Every joint of `q` outside the selected limits, with how far out it is.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::{Robot, LimitSet};
    /// let v = Robot::akb_irv1().limit_violations(&[0.0, 0.0, 1.2, 0.0, 0.0, 0.0], LimitSet::Table1);
    /// assert_eq!(v.len(), 1);
    /// assert_eq!(v[0].joint, 3);
    /// assert!((v[0].excess - (1.2 - 60f64.to_radians())).abs() < 1e-12);
    /// ```
    pub fn limit_violations(&self, q: &Joints, set: LimitSet) -> Vec<LimitViolation> {
        let l = self.limits_for(set);
        (0..6)
            .filter(|&i| !l[i].contains(q[i]))
            .map(|i| LimitViolation {
                joint: i + 1,
                value: q[i],
                min: l[i].min,
                max: l[i].max,
                excess: if q[i] < l[i].min {
                    l[i].min - q[i]
                } else {
                    q[i] - l[i].max
                },
            })
            .collect()
    }
}
