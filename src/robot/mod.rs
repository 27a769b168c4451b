//! The immutable robot description: the arm's OPW parameters (the one kinematic model the solver
//! reads), optional fixed base and tool frames, joint limits, rates and where each number comes from.
//!
//! Conventions: lengths in metres, angles in radians; limits are inclusive and apply to joint
//! values `q`. A `Robot` is validated once, at construction, and never changes: the kinematics
//! functions take it by reference (Pinocchio's model / data split).
//!
//! Every robot is of the OPW class (an ortho-parallel base and a spherical wrist, see [`opw`]'s
//! docs and [`OpwParameters`]); robot *kinds* are loaders that produce the same `Robot`:
//! - presets compiled into the binary ([`Robot::preset`], [`PRESETS`]): the paper's AKB-IRV1 and
//!   every arm parameter set rs-opw-kinematics 3.0.0 ships (`robots/presets/*.toml`);
//! - ikpath robot TOML files, either standard-DH rows of the paper's class (converted to OPW at
//!   load: [`to_opw`]) or OPW parameters ([`Robot::from_toml_str`]);
//! - ROS-Industrial opw_kinematics parameter YAML ([`Robot::from_yaml_str`]);
//! - URDF ([`Robot::from_urdf_str`]), whose tool link (e.g. `tool0`) becomes the tool frame.
//!
//! The solver never asks where a robot came from. The tool pose ikpath reports (`base_T_tool`) is
//! the tool frame in the base frame: the OPW flange (for a DH robot, DH frame 6) unless a loader set a
//! tool frame, in the model base frame unless a loader set a base frame.

use std::f64::consts::PI;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::kinematics::Pose;
use crate::tol;

mod dh;
mod file;
pub mod opw;
mod presets;
mod ranges;
mod urdf;
mod yaml;

pub use dh::{check_dh_class, to_opw, DhRow, DH_TWISTS};
pub use file::to_opw_toml;
pub(crate) use opw::Model;
pub use opw::{joint_from_model, OpwParameters};
pub use presets::{preset_info, PresetInfo, PRESETS};
pub use ranges::{check_dh_ranges, check_ranges};

/// A joint vector: six joint values, radians.
pub type Joints = [f64; 6];

/// Inclusive limits of one joint, radians. `min = -inf, max = inf` means unlimited.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointLimit {
    /// Lower limit, radians (inclusive).
    pub min: f64,
    /// Upper limit, radians (inclusive).
    pub max: f64,
}

impl JointLimit {
    /// No limit at all.
    pub const NONE: JointLimit = JointLimit {
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
    };

    /// Whether `q` (radians) lies inside `[min, max]`, with [`tol::LIMIT_SLACK`].
    ///
    /// # Example
    /// ```
    /// let l = ikpath::robot::JointLimit { min: -1.0, max: 1.0 };
    /// assert!(l.contains(1.0) && !l.contains(1.1));
    /// ```
    pub fn contains(&self, q: f64) -> bool {
        q >= self.min - tol::LIMIT_SLACK && q <= self.max + tol::LIMIT_SLACK
    }

    /// Width of the range, radians (`inf` when unlimited).
    pub fn width(&self) -> f64 {
        self.max - self.min
    }

    /// Whether the range reaches outside `[-pi, pi]` (so that a joint value wrapped to `(-pi, pi]`
    /// may lie outside the range while its copy at `+-2pi` lies inside).
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::JointLimit;
    /// assert!(!JointLimit { min: -std::f64::consts::PI, max: std::f64::consts::PI }.reaches_past_pi());
    /// assert!(JointLimit { min: -3.3, max: 0.8 }.reaches_past_pi());
    /// ```
    pub fn reaches_past_pi(&self) -> bool {
        self.min < -PI || self.max > PI
    }

    /// Whether the joint is unbounded on both sides (a continuous joint: travel is wrap-aware).
    pub fn is_unbounded(&self) -> bool {
        self.min == f64::NEG_INFINITY && self.max == f64::INFINITY
    }
}

/// Which set of joint limits a computation uses (docs/conventions.md section 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum LimitSet {
    /// No limits: every joint is continuous.
    None,
    /// The paper's Section 3.2.1 survey limits: -pi < q1, q4, q6 < pi and |q2|, |q3|, |q5| <= 5pi/6.
    ///
    /// Joint values are wrapped to `(-pi, pi]`, so the open bounds on q1, q4, q6 exclude only `q = pi`
    /// exactly; ikpath treats them as the closed interval `[-pi, pi]` (a set of measure zero apart).
    Survey,
    /// The robot description's own limits (for the akb-irv1 preset: the paper's Table 1).
    #[serde(alias = "robot")]
    Table1,
}

impl LimitSet {
    /// All three, in the fixed report order `none`, `survey`, `table1`.
    pub const ALL: [LimitSet; 3] = [LimitSet::None, LimitSet::Survey, LimitSet::Table1];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            LimitSet::None => "none",
            LimitSet::Survey => "survey",
            LimitSet::Table1 => "table1",
        }
    }
}

impl std::fmt::Display for LimitSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for LimitSet {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "none" => Ok(LimitSet::None),
            "survey" => Ok(LimitSet::Survey),
            "table1" | "robot" => Ok(LimitSet::Table1),
            _ => Err(Error::InvalidSetting {
                field: "limits".into(),
                value: s.into(),
                reason: "expected one of none, survey, table1".into(),
            }),
        }
    }
}

/// The paper's Section 3.2.1 survey limits, radians.
pub const SURVEY_LIMITS: [JointLimit; 6] = {
    const P: JointLimit = JointLimit { min: -PI, max: PI };
    const F: JointLimit = JointLimit {
        min: -5.0 * PI / 6.0,
        max: 5.0 * PI / 6.0,
    };
    [P, F, F, P, F, P]
};

/// Where a robot's numbers come from, field by field. A text that begins with `assumed` marks a
/// value that no public source gave (the text then states the rule used).
///
/// # Example
/// ```
/// let r = ikpath::robot::Robot::preset("kuka-kr6-r700-sixx").unwrap();
/// assert_eq!(r.provenance().maker.as_deref(), Some("KUKA"));
/// assert!(!r.provenance().limits_assumed() && r.provenance().acceleration_assumed());
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    /// The manufacturer.
    pub maker: Option<String>,
    /// The model as the manufacturer names it.
    pub model: Option<String>,
    /// Source of the kinematic parameters.
    pub geometry: Option<String>,
    /// Source of the joint limits.
    pub limits: Option<String>,
    /// Source of the velocity limits.
    pub velocity: Option<String>,
    /// Source of the acceleration limits.
    pub acceleration: Option<String>,
    /// Source of the jerk limits.
    pub jerk: Option<String>,
}

impl Provenance {
    fn assumed(s: &Option<String>) -> bool {
        s.as_deref()
            .is_some_and(|s| s.trim_start().to_lowercase().starts_with("assumed"))
    }

    /// Whether the joint limits are assumed (not from a public source).
    pub fn limits_assumed(&self) -> bool {
        Provenance::assumed(&self.limits)
    }

    /// Whether the velocity limits are assumed.
    pub fn velocity_assumed(&self) -> bool {
        Provenance::assumed(&self.velocity)
    }

    /// Whether the acceleration limits are assumed.
    pub fn acceleration_assumed(&self) -> bool {
        Provenance::assumed(&self.acceleration)
    }

    /// Whether the jerk limits are assumed.
    pub fn jerk_assumed(&self) -> bool {
        Provenance::assumed(&self.jerk)
    }
}

/// An immutable, validated 6-axis robot of the OPW class.
///
/// Build it with a preset ([`Robot::akb_irv1`], [`Robot::preset`]), from a file ([`Robot::load`]),
/// from DH rows ([`Robot::new`]) or from OPW parameters ([`Robot::from_opw`]); all routes run the
/// same validation and produce the same model.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    name: String,
    source: String,
    provenance: Provenance,
    dh: Option<[DhRow; 6]>,
    model: Model,
    limits: [JointLimit; 6],
    rates: Rates,
    /// The joints' own names (a URDF's), `None` for robots that do not name them.
    joint_names: Option<[String; 6]>,
}

/// The joint names of a robot whose description does not name its joints: ROS-Industrial's
/// `joint_1` .. `joint_6` (the names its support packages give most six-axis arms).
pub const DEFAULT_JOINT_NAMES: [&str; 6] = ["joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"];

/// Per-joint rate limits (magnitudes), where known: velocity rad/s, acceleration rad/s^2, jerk
/// rad/s^3. Each is given for all six joints or not at all.
///
/// # Example
/// ```
/// let r = ikpath::robot::Rates { velocity: Some([1.0; 6]), ..Default::default() };
/// assert!(r.acceleration.is_none() && r.jerk.is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Rates {
    /// Velocity limits, rad/s.
    pub velocity: Option<[f64; 6]>,
    /// Acceleration limits, rad/s^2.
    pub acceleration: Option<[f64; 6]>,
    /// Jerk limits, rad/s^3.
    pub jerk: Option<[f64; 6]>,
}

const AKB_SOURCE: &str = "Table 1 of 'Automated inverse kinematics configuration selection for path planning of a 6-DOF robot' (AKB-IRV1); rates are assumptions, see robots/akb-irv1.toml";

impl Robot {
    /// Builds and validates a robot from standard-DH rows of the paper's class (converted to OPW
    /// parameters, [`to_opw`]; the rows are kept for display, [`Robot::dh`]).
    ///
    /// `rates` are optional per-joint magnitudes: velocity (rad/s), acceleration (rad/s^2) and jerk
    /// (rad/s^3).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN in any row or rate; [`Error::InvalidSetting`] naming the field
    /// for a badly scaled number ([`check_dh_ranges`], then [`check_ranges`]: lengths, offsets,
    /// twists, limits, and limits whose `2pi` copies would exceed
    /// [`crate::limits::MAX_CANDIDATES_PER_POINT`]); [`Error::UnsupportedStructure`] naming the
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
        dh::check_dh_finite(&dh)?;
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
    /// badly scaled number ([`check_ranges`]: lengths, offsets, one-sided or far-off limits, limits
    /// whose `2pi` copies would exceed [`crate::limits::MAX_CANDIDATES_PER_POINT`]);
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
                    return Err(Error::InvalidSetting {
                        field: what.into(),
                        value: format!("{:?}", m.as_slice()),
                        reason: "not a rotation matrix".into(),
                    });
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

    /// The AKB-IRV1 exactly as in the paper's Table 1 (docs/conventions.md section 2): all offsets 0, Table 1
    /// limits, and assumed rates (not in the paper; see `robots/akb-irv1.toml`).
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::akb_irv1();
    /// assert_eq!(r.dh().unwrap()[0].d, 0.370);
    /// assert_eq!(r.limits()[2].max, 60f64.to_radians());
    /// ```
    pub fn akb_irv1() -> Robot {
        let deg = |v: f64| v.to_radians();
        let row = |a: f64, alpha: f64, d: f64| DhRow {
            a,
            alpha,
            d,
            offset: 0.0,
        };
        let lim = |min: f64, max: f64| JointLimit {
            min: deg(min),
            max: deg(max),
        };
        let dh = [
            row(0.100, std::f64::consts::PI / 2.0, 0.370),
            row(0.300, 0.0, 0.0),
            row(0.11136, std::f64::consts::PI / 2.0, 0.0),
            row(0.0, -std::f64::consts::PI / 2.0, 0.300),
            row(0.0, std::f64::consts::PI / 2.0, 0.0),
            row(0.0, 0.0, 0.105),
        ];
        let limits = [
            lim(-132.0, 132.0),
            lim(-90.0, 90.0),
            lim(-90.0, 60.0),
            lim(-130.0, 130.0),
            lim(-100.0, 100.0),
            lim(-180.0, 180.0),
        ];
        let rates = Rates {
            velocity: Some(AKB_VELOCITY_DEG.map(deg)),
            acceleration: Some(AKB_ACCELERATION_DEG.map(deg)),
            jerk: Some(AKB_JERK_DEG.map(deg)),
        };
        let assumed = "assumed: see robots/akb-irv1.toml (of the order of 15 kg-class arms)";
        let provenance = Provenance {
            maker: None,
            model: Some("AKB-IRV1".into()),
            geometry: Some("the paper's Table 1 (standard DH)".into()),
            limits: Some("the paper's Table 1".into()),
            velocity: Some(assumed.into()),
            acceleration: Some(assumed.into()),
            jerk: Some(assumed.into()),
        };
        Robot::new("akb-irv1", AKB_SOURCE, dh, limits, rates)
            .expect("the paper's Table 1 is of the supported class")
            .with_provenance("akb-irv1", provenance)
    }

    /// The AKB-IRV1 with the paper's Section 3.2.1 survey limits as its own limits.
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::akb_irv1_survey();
    /// assert_eq!(r.limits()[1].max, 5.0 * std::f64::consts::PI / 6.0);
    /// ```
    pub fn akb_irv1_survey() -> Robot {
        let mut r = Robot::akb_irv1();
        r.name = "akb-irv1-survey".into();
        r.limits = SURVEY_LIMITS;
        r.provenance.limits = Some("the paper's Section 3.2.1 (survey limits)".into());
        r
    }

    /// A preset by name: `akb-irv1`, `akb-irv1-survey`, or one of the industrial arms of
    /// [`PRESETS`] (compiled into the binary from `robots/presets/*.toml`).
    ///
    /// # Errors
    /// [`Error::UnknownPreset`] for any other name.
    ///
    /// # Example
    /// ```
    /// assert!(ikpath::robot::Robot::preset("akb-irv1").is_ok());
    /// assert_eq!(ikpath::robot::Robot::preset("staubli-tx40").unwrap().opw().b, 0.035);
    /// assert!(ikpath::robot::Robot::preset("puma").is_err());
    /// ```
    pub fn preset(name: &str) -> Result<Robot> {
        match name {
            "akb-irv1" => Ok(Robot::akb_irv1()),
            "akb-irv1-survey" => Ok(Robot::akb_irv1_survey()),
            _ => presets::load(name),
        }
    }

    /// A preset name or a robot file: a name ending in `.toml`, `.yaml`, `.yml` or `.urdf`, or
    /// naming an existing file, is read as a file ([`Robot::from_file`]); anything else is a preset.
    ///
    /// # Errors
    /// As [`Robot::preset`] and [`Robot::from_file`].
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::load("akb-irv1").unwrap();
    /// assert_eq!(r.name(), "akb-irv1");
    /// ```
    pub fn load(name_or_path: &str) -> Result<Robot> {
        let p = Path::new(name_or_path);
        let file_like = [".toml", ".yaml", ".yml", ".urdf"]
            .iter()
            .any(|e| name_or_path.to_ascii_lowercase().ends_with(e));
        if file_like || p.is_file() {
            Robot::from_file(p)
        } else {
            Robot::preset(name_or_path)
        }
    }

    /// Reads a robot file, by extension: `.yaml` / `.yml` is ROS-Industrial opw_kinematics
    /// parameters ([`Robot::from_yaml_str`]), `.urdf` a URDF ([`Robot::from_urdf_str`]), anything
    /// else ikpath's robot TOML ([`Robot::from_toml_str`]; format: `robots/akb-irv1.toml` for DH
    /// rows, `robots/presets/*.toml` for OPW parameters).
    ///
    /// # Errors
    /// The errors of [`crate::fsio::read_text`] (unreadable, too large, not UTF-8 text); otherwise
    /// the errors of the format's parser, as [`Error::RobotFile`] naming the file.
    ///
    /// # Example
    /// ```
    /// let f = std::env::temp_dir().join("ikpath-doc-akb-irv1.toml");
    /// std::fs::write(&f, ikpath::builtin::AKB_IRV1_TOML).unwrap(); // the repository's robots/akb-irv1.toml
    /// let r = ikpath::robot::Robot::from_file(&f).unwrap();
    /// assert_eq!(r.dh(), ikpath::robot::Robot::akb_irv1().dh());
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<Robot> {
        let path = path.as_ref();
        Robot::from_file_text(&crate::fsio::read_text(path)?, path)
    }

    /// Parses the text of a robot file named `path` (its extension chooses the format, as in
    /// [`Robot::from_file`]; the path names it in errors). For text that is not read from disk: a
    /// compiled-in file ([`crate::builtin`]), a download.
    ///
    /// # Errors
    /// The errors of the format's parser, as [`Error::RobotFile`] naming `path`.
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::from_file_text(ikpath::builtin::AKB_IRV1_TOML, "akb-irv1.toml".as_ref()).unwrap();
    /// assert_eq!(r.name(), "akb-irv1");
    /// ```
    pub fn from_file_text(text: &str, path: &Path) -> Result<Robot> {
        let origin = path.display().to_string();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .unwrap_or_default();
        match ext.as_str() {
            "yaml" | "yml" => Robot::from_yaml_str(text, &origin),
            "urdf" => Robot::from_urdf_str(text, &origin),
            _ => Robot::from_toml_str(text, &origin),
        }
    }

    /// Parses robot TOML text; `origin` names it in errors. Two forms: DH rows (`[[joints]]` with
    /// `a`, `alpha`, `d`, `offset` and per-joint limits and rates, `robots/akb-irv1.toml`) or OPW
    /// parameters (`[opw]`, `[limits]`, `[rates]`, `robots/presets/*.toml`); `[sources]` may name
    /// where each group of numbers comes from.
    ///
    /// # Errors
    /// [`Error::RobotFile`] naming the line or field for a syntax error, an unknown key, a wrong
    /// joint count, a mix of the two forms; the validation errors of [`Robot::new`] /
    /// [`Robot::from_opw`], wrapped in [`Error::RobotFile`] with the origin.
    ///
    /// # Example
    /// ```
    /// let text = ikpath::builtin::AKB_IRV1_TOML; // the repository's robots/akb-irv1.toml
    /// assert!(ikpath::robot::Robot::from_toml_str(text, "akb-irv1.toml").is_ok());
    /// assert!(ikpath::robot::Robot::from_toml_str("name = 1", "bad.toml").is_err());
    /// ```
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Robot> {
        file::parse(text, origin)
    }

    /// Parses a ROS-Industrial opw_kinematics parameter YAML (`opw_kinematics_geometric_parameters`
    /// with `a1, a2, b, c1, c2, c3, c4`; optional `opw_kinematics_joint_offsets` and
    /// `opw_kinematics_joint_sign_corrections`, six each; numbers or rosparam's `deg(x)` / `rad(x)`);
    /// `origin` names it in errors and, by its file stem, names the robot. The optional `dof: 6` and
    /// rs-opw-kinematics' `constraints: {from: [...], to: [...]}` (joint limits) are read too.
    ///
    /// # Errors
    /// [`Error::RobotFile`] naming the key for a missing parameter, an unknown key, a wrong count, a
    /// value that is not a number, a YAML syntax error (with its line); then the errors of
    /// [`Robot::from_opw`].
    ///
    /// # Example
    /// ```
    /// let yaml = "opw_kinematics_geometric_parameters: {a1: 0.1, a2: -0.135, b: 0, c1: 0.615, c2: 0.705, c3: 0.755, c4: 0.085}\n\
    ///             opw_kinematics_joint_offsets: [0, 0, deg(-90), 0, 0, 0]\n";
    /// let r = ikpath::robot::Robot::from_yaml_str(yaml, "irb2400.yaml").unwrap();
    /// assert_eq!(r.name(), "irb2400");
    /// assert!((r.opw().offsets[2] + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Robot> {
        yaml::parse(text, origin)
    }

    /// Parses a URDF: the serial chain from the root link to the tool link (`tool0` if the file has
    /// it, else `flange`, else the chain's one leaf) must have six revolute joints forming an OPW arm;
    /// the OPW parameters are extracted from the joint origins and axes, the tool link becomes the
    /// tool frame (FK reports its pose in the root link's frame), and the `<limit>`s become joint
    /// limits and velocity limits.
    ///
    /// # Errors
    /// [`Error::RobotFile`] with a one-line message naming the joint that puts the arm outside the
    /// class (a prismatic joint, a seventh axis, wrist axes that do not intersect, non-parallel or
    /// non-perpendicular axes, ...) or the XML error; then the errors of [`Robot::from_opw`].
    ///
    /// # Example
    /// ```
    /// // the KUKA KR 6 R700 sixx's chain, joint by joint: origin (metres) and axis
    /// let joint = |n: usize, xyz: &str, axis: &str| format!(
    ///     r#"<joint name="a{n}" type="revolute"><origin xyz="{xyz}"/><parent link="l{}"/><child link="l{n}"/>
    ///        <axis xyz="{axis}"/><limit lower="-3" upper="3" effort="0" velocity="6"/></joint>"#, n - 1);
    /// let links: String = (0..7).map(|i| format!(r#"<link name="l{i}"/>"#)).collect();
    /// let urdf = format!(r#"<robot name="kr6">{links}{}{}{}{}{}{}</robot>"#,
    ///     joint(1, "0 0 0.4", "0 0 -1"), joint(2, "0.025 0 0", "0 1 0"), joint(3, "0.315 0 0", "0 1 0"),
    ///     joint(4, "0 0 0.035", "-1 0 0"), joint(5, "0.365 0 0", "0 1 0"), joint(6, "0.08 0 0", "-1 0 0"));
    /// let r = ikpath::robot::Robot::from_urdf_str(&urdf, "kr6.urdf").unwrap();
    /// assert!((r.opw().c2 - 0.315).abs() < 1e-12);
    /// ```
    pub fn from_urdf_str(text: &str, origin: &str) -> Result<Robot> {
        urdf::parse(text, origin)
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

/// One joint outside its limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LimitViolation {
    /// 1-based joint number.
    pub joint: usize,
    /// The joint value, radians.
    pub value: f64,
    /// Lower limit, radians.
    pub min: f64,
    /// Upper limit, radians.
    pub max: f64,
    /// How far outside, radians (positive).
    pub excess: f64,
}

/// Assumed AKB-IRV1 velocity limits, deg/s (not in the paper; see `robots/akb-irv1.toml`).
const AKB_VELOCITY_DEG: [f64; 6] = [156.0, 156.0, 156.0, 330.0, 330.0, 615.0];
/// Assumed AKB-IRV1 acceleration limits, deg/s^2 (not in the paper; see `robots/akb-irv1.toml`).
const AKB_ACCELERATION_DEG: [f64; 6] = [500.0, 500.0, 500.0, 1000.0, 1000.0, 1500.0];
/// Assumed AKB-IRV1 jerk limits, deg/s^3 (not in the paper; see `robots/akb-irv1.toml`).
const AKB_JERK_DEG: [f64; 6] = [5000.0, 5000.0, 5000.0, 10000.0, 10000.0, 15000.0];

/// Wraps an angle to `(-pi, pi]`.
///
/// # Example
/// ```
/// use std::f64::consts::PI;
/// assert_eq!(ikpath::robot::wrap(PI), PI);
/// assert_eq!(ikpath::robot::wrap(-PI), PI);
/// assert!((ikpath::robot::wrap(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
/// ```
pub fn wrap(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    // One period away: the subtraction is exact (Sterbenz), so this equals the general path below.
    if angle > PI && angle <= 3.0 * PI {
        return angle - 2.0 * PI;
    }
    if angle <= -PI && angle > -3.0 * PI {
        return angle + 2.0 * PI;
    }
    let mut a = angle.rem_euclid(2.0 * PI); // [0, 2pi)
    if a > PI {
        a -= 2.0 * PI;
    }
    if a <= -PI {
        a += 2.0 * PI;
    }
    a
}

/// Refuses inverted or NaN limits.
fn check_limits(limits: &[JointLimit; 6]) -> Result<()> {
    for (i, l) in limits.iter().enumerate() {
        if l.min.is_nan() || l.max.is_nan() || l.min > l.max {
            return Err(Error::InvalidLimits {
                joint: i + 1,
                min: l.min,
                max: l.max,
            });
        }
    }
    Ok(())
}

/// Refuses a rate that is not a positive, finite number.
fn check_rates(rates: &Rates) -> Result<()> {
    for (what, values) in [
        ("max_velocity", &rates.velocity),
        ("max_acceleration", &rates.acceleration),
        ("max_jerk", &rates.jerk),
    ] {
        if let Some(r) = values {
            for (i, v) in r.iter().enumerate() {
                if !(v.is_finite() && *v > 0.0) {
                    return Err(Error::InvalidSetting {
                        field: format!("joint {} {what}", i + 1),
                        value: v.to_string(),
                        reason: "must be a positive, finite number".into(),
                    });
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn shipped_files_equal_presets() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/");
        for name in ["akb-irv1", "akb-irv1-survey"] {
            let file = Robot::from_file(format!("{dir}{name}.toml")).unwrap();
            let preset = Robot::preset(name).unwrap();
            assert_eq!(file.name(), preset.name());
            for i in 0..6 {
                let (f, p) = (file.dh().unwrap()[i], preset.dh().unwrap()[i]);
                assert!((f.a - p.a).abs() < 1e-15 && (f.d - p.d).abs() < 1e-15);
                assert!((f.alpha - p.alpha).abs() < 1e-15 && (f.offset - p.offset).abs() < 1e-15);
                assert!((file.limits()[i].min - preset.limits()[i].min).abs() < 1e-15);
                assert!((file.limits()[i].max - preset.limits()[i].max).abs() < 1e-15);
                let (fv, pv) = (file.max_velocity().unwrap(), preset.max_velocity().unwrap());
                assert!((fv[i] - pv[i]).abs() < 1e-12);
                let (fa, pa) = (file.max_acceleration().unwrap(), preset.max_acceleration().unwrap());
                assert!((fa[i] - pa[i]).abs() < 1e-12);
                let (fj, pj) = (file.max_jerk().unwrap(), preset.max_jerk().unwrap());
                assert!((fj[i] - pj[i]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn wrap_stays_in_half_open_interval() {
        for k in -1000..1000 {
            let a = k as f64 * 0.0137;
            let w = wrap(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            assert!(((a - w) / (2.0 * PI)).fract().abs() < 1e-9 || ((a - w) / (2.0 * PI)).fract().abs() > 1.0 - 1e-9);
        }
    }
}
