//! The immutable robot description: six standard-DH rows, joint offsets, limits and rates.
//!
//! Conventions (docs/conventions.md section 2): standard (Spong) DH, `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`,
//! joint value `q_i = theta_i - offset_i`, lengths in metres, angles in radians. Limits are inclusive
//! and apply to joint values `q`. A `Robot` is validated once, at construction, and never changes: the
//! kinematics functions take it by reference (Pinocchio's model / data split).
//!
//! The analytic IK solver supports the class of the paper's AKB-IRV1: twists
//! `(pi/2, 0, pi/2, -pi/2, pi/2, 0)`, `a4 = a5 = a6 = 0`, `d2 = d3 = d5 = 0` (a spherical wrist on an
//! offset-shoulder planar arm), with any lengths and offsets. Anything else is refused at load time.

use std::f64::consts::PI;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::limits::{MAX_ARM_SCALE, MAX_DH_ANGLE, MAX_LIMIT_ANGLE, MIN_ARM_SCALE, MIN_LENGTH_RATIO};
use crate::tol;

/// A joint vector: six joint values, radians, `q_i = theta_i - offset_i`.
pub type Joints = [f64; 6];

/// One standard-DH row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DhRow {
    /// Link length `a_i` along `x_i`, metres.
    pub a: f64,
    /// Link twist `alpha_i` about `x_i`, radians.
    pub alpha: f64,
    /// Link offset `d_i` along `z_{i-1}`, metres.
    pub d: f64,
    /// Joint offset, radians: `theta_i = q_i + offset_i`.
    pub offset: f64,
}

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

/// Derived constants of the arm used by the IK solver, computed once at construction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ArmGeometry {
    /// Length of the virtual forearm B -> C, `sqrt(a3^2 + d4^2)`, metres.
    pub forearm: f64,
    /// `atan2(d4, a3)`: the angle between link 3's x axis and the virtual forearm (the paper's DBC).
    pub forearm_angle: f64,
}

/// An immutable, validated 6-axis robot of the supported class.
///
/// Build it with a preset ([`Robot::akb_irv1`]), from a TOML file ([`Robot::load`]) or from rows
/// ([`Robot::new`]); all routes run the same validation.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    name: String,
    source: String,
    dh: [DhRow; 6],
    limits: [JointLimit; 6],
    rates: Rates,
    geometry: ArmGeometry,
}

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

/// The names of the built-in presets.
pub const PRESETS: [&str; 2] = ["akb-irv1", "akb-irv1-survey"];

const AKB_SOURCE: &str = "Table 1 of 'Automated inverse kinematics configuration selection for path planning of a 6-DOF robot' (AKB-IRV1); rates are assumptions, see robots/akb-irv1.toml";

impl Robot {
    /// Builds and validates a robot.
    ///
    /// `rates` are optional per-joint magnitudes: velocity (rad/s), acceleration (rad/s^2) and jerk
    /// (rad/s^3).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN in any row or rate; [`Error::InvalidSetting`] naming the field
    /// for a badly scaled number ([`check_ranges`]: lengths, offsets, twists, limits, and limits
    /// whose `2pi` copies would exceed [`crate::limits::MAX_CANDIDATES_PER_POINT`]);
    /// [`Error::UnsupportedStructure`] naming the first DH entry outside the supported class;
    /// [`Error::InvalidLimits`] for `min > max` or a NaN limit; [`Error::InvalidSetting`] for a
    /// non-positive rate.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::Robot;
    /// let akb = Robot::akb_irv1();
    /// let copy = Robot::new("copy", "test", *akb.dh(), *akb.limits(), Default::default()).unwrap();
    /// assert_eq!(copy.dh(), akb.dh());
    /// ```
    pub fn new(name: &str, source: &str, dh: [DhRow; 6], limits: [JointLimit; 6], rates: Rates) -> Result<Robot> {
        for (i, row) in dh.iter().enumerate() {
            check_finite_field(i, "a", row.a)?;
            check_finite_field(i, "alpha", row.alpha)?;
            check_finite_field(i, "d", row.d)?;
            check_finite_field(i, "offset", row.offset)?;
        }
        check_ranges(&dh, &limits)?;
        let alphas = [PI / 2.0, 0.0, PI / 2.0, -PI / 2.0, PI / 2.0, 0.0];
        for (i, (row, want)) in dh.iter().zip(alphas).enumerate() {
            if (wrap(row.alpha - want)).abs() > tol::STRUCTURE {
                return Err(Error::UnsupportedStructure {
                    joint: i + 1,
                    field: "alpha",
                    value: row.alpha,
                    expected: format!("{want} rad (twists pi/2, 0, pi/2, -pi/2, pi/2, 0)"),
                });
            }
        }
        for (i, field) in [(3, "a"), (4, "a"), (5, "a"), (1, "d"), (2, "d"), (4, "d")] {
            let value = if field == "a" { dh[i].a } else { dh[i].d };
            if value.abs() > tol::STRUCTURE {
                return Err(Error::UnsupportedStructure {
                    joint: i + 1,
                    field,
                    value,
                    expected: "0 m (a4 = a5 = a6 = 0, d2 = d3 = d5 = 0: spherical wrist, planar arm)".into(),
                });
            }
        }
        if dh[1].a.abs() <= tol::STRUCTURE {
            return Err(Error::UnsupportedStructure {
                joint: 2,
                field: "a",
                value: dh[1].a,
                expected: "a non-zero upper-arm length".into(),
            });
        }
        let forearm = dh[2].a.hypot(dh[3].d);
        if forearm <= tol::STRUCTURE {
            return Err(Error::UnsupportedStructure {
                joint: 4,
                field: "d",
                value: dh[3].d,
                expected: "a non-zero forearm (a3, d4 not both 0)".into(),
            });
        }
        for (i, l) in limits.iter().enumerate() {
            if l.min.is_nan() || l.max.is_nan() || l.min > l.max {
                return Err(Error::InvalidLimits {
                    joint: i + 1,
                    min: l.min,
                    max: l.max,
                });
            }
        }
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
        Ok(Robot {
            name: name.to_string(),
            source: source.to_string(),
            dh,
            limits,
            rates,
            geometry: ArmGeometry {
                forearm,
                forearm_angle: dh[3].d.atan2(dh[2].a),
            },
        })
    }

    /// The AKB-IRV1 exactly as in the paper's Table 1 (docs/conventions.md section 2): all offsets 0, Table 1
    /// limits, and assumed rates (not in the paper; see `robots/akb-irv1.toml`).
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::akb_irv1();
    /// assert_eq!(r.dh()[0].d, 0.370);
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
            row(0.100, PI / 2.0, 0.370),
            row(0.300, 0.0, 0.0),
            row(0.11136, PI / 2.0, 0.0),
            row(0.0, -PI / 2.0, 0.300),
            row(0.0, PI / 2.0, 0.0),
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
        Robot {
            name: "akb-irv1".into(),
            source: AKB_SOURCE.into(),
            geometry: ArmGeometry {
                forearm: dh[2].a.hypot(dh[3].d),
                forearm_angle: dh[3].d.atan2(dh[2].a),
            },
            dh,
            limits,
            rates: Rates {
                velocity: Some(AKB_VELOCITY_DEG.map(deg)),
                acceleration: Some(AKB_ACCELERATION_DEG.map(deg)),
                jerk: Some(AKB_JERK_DEG.map(deg)),
            },
        }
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
        r
    }

    /// A preset by name (`akb-irv1`, `akb-irv1-survey`).
    ///
    /// # Errors
    /// [`Error::UnknownPreset`] for any other name.
    ///
    /// # Example
    /// ```
    /// assert!(ikpath::robot::Robot::preset("akb-irv1").is_ok());
    /// assert!(ikpath::robot::Robot::preset("puma").is_err());
    /// ```
    pub fn preset(name: &str) -> Result<Robot> {
        match name {
            "akb-irv1" => Ok(Robot::akb_irv1()),
            "akb-irv1-survey" => Ok(Robot::akb_irv1_survey()),
            _ => Err(Error::UnknownPreset {
                name: name.into(),
                known: PRESETS.join(", "),
            }),
        }
    }

    /// A preset name or a robot-file path (anything ending in `.toml` or naming an existing file).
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
        if name_or_path.ends_with(".toml") || p.is_file() {
            Robot::from_file(p)
        } else {
            Robot::preset(name_or_path)
        }
    }

    /// Reads a robot TOML file (format: `robots/akb-irv1.toml`).
    ///
    /// # Errors
    /// [`Error::Io`] if unreadable; [`Error::RobotFile`] naming the line or field for a syntax error,
    /// an unknown key, a wrong joint count; the validation errors of [`Robot::new`], wrapped in
    /// [`Error::RobotFile`] with the path.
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
        let text = crate::fsio::read_text(path)?;
        Robot::from_toml_str(&text, &path.display().to_string())
    }

    /// Parses robot TOML text; `origin` names it in errors.
    ///
    /// # Errors
    /// As [`Robot::from_file`], without the I/O error.
    ///
    /// # Example
    /// ```
    /// let text = ikpath::builtin::AKB_IRV1_TOML; // the repository's robots/akb-irv1.toml
    /// assert!(ikpath::robot::Robot::from_toml_str(text, "akb-irv1.toml").is_ok());
    /// assert!(ikpath::robot::Robot::from_toml_str("name = 1", "bad.toml").is_err());
    /// ```
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Robot> {
        let text = crate::fsio::strip_bom(text);
        let file_err = |message: String| Error::RobotFile {
            path: origin.to_string(),
            message,
        };
        let file: RobotFile = toml::from_str(text).map_err(|e| {
            let msg = e.message().to_string();
            match e.span() {
                Some(span) => {
                    let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
                    file_err(format!("line {line}: {msg}"))
                }
                None => file_err(msg),
            }
        })?;
        if file.joints.len() != 6 {
            return Err(file_err(format!(
                "expected 6 [[joints]] rows, found {}",
                file.joints.len()
            )));
        }
        let scale = match file.angle_unit {
            AngleUnit::Radians => 1.0,
            AngleUnit::Degrees => PI / 180.0,
        };
        let mut dh = [DhRow {
            a: 0.0,
            alpha: 0.0,
            d: 0.0,
            offset: 0.0,
        }; 6];
        let mut limits = [JointLimit::NONE; 6];
        let mut vel = [0.0; 6];
        let mut acc = [0.0; 6];
        let mut jerk = [0.0; 6];
        let (mut nvel, mut nacc, mut njerk) = (0, 0, 0);
        for (i, j) in file.joints.iter().enumerate() {
            dh[i] = DhRow {
                a: j.a,
                alpha: j.alpha * scale,
                d: j.d,
                offset: j.offset * scale,
            };
            limits[i] = JointLimit {
                min: j.min.map_or(f64::NEG_INFINITY, |v| v * scale),
                max: j.max.map_or(f64::INFINITY, |v| v * scale),
            };
            if let Some(v) = j.max_velocity {
                vel[i] = v * scale;
                nvel += 1;
            }
            if let Some(v) = j.max_acceleration {
                acc[i] = v * scale;
                nacc += 1;
            }
            if let Some(v) = j.max_jerk {
                jerk[i] = v * scale;
                njerk += 1;
            }
        }
        let rates = |n: usize, what: &str, v: [f64; 6]| -> Result<Option<[f64; 6]>> {
            match n {
                0 => Ok(None),
                6 => Ok(Some(v)),
                _ => Err(file_err(format!(
                    "{what} is given for {n} of 6 joints: give it for all or none"
                ))),
            }
        };
        let rates = Rates {
            velocity: rates(nvel, "max_velocity", vel)?,
            acceleration: rates(nacc, "max_acceleration", acc)?,
            jerk: rates(njerk, "max_jerk", jerk)?,
        };
        let name = file.name.unwrap_or_else(|| origin.to_string());
        Robot::new(&name, file.source.as_deref().unwrap_or(origin), dh, limits, rates)
            .map_err(|e| file_err(e.to_string()))
    }

    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Where the numbers come from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The six DH rows (metres, radians).
    pub fn dh(&self) -> &[DhRow; 6] {
        &self.dh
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

    pub(crate) fn geometry(&self) -> &ArmGeometry {
        &self.geometry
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

/// Number of `2pi` copies of one joint value that limits of width `w` can hold, at most:
/// `floor(w / 2pi) + 1` for a joint limited on both sides and wider than one turn, else 1 (an
/// unlimited joint is wrap-aware and has one value).
fn copies_within(l: &JointLimit) -> u64 {
    let two_pi = 2.0 * PI;
    if l.is_unbounded() || l.width() <= two_pi {
        1
    } else {
        (l.width() / two_pi).floor() as u64 + 1
    }
}

/// Checks that a robot's numbers are sensibly scaled, naming the field at fault, before anything
/// uses them (called by [`Robot::new`], so every way of loading a robot runs it):
///
/// - the largest length `|a_i|`, `|d_i|` lies in [`MIN_ARM_SCALE`]..=[`MAX_ARM_SCALE`] metres and
///   every non-zero length is at least [`MIN_LENGTH_RATIO`] times it;
/// - `|offset_i|` and `|alpha_i|` are at most [`MAX_DH_ANGLE`];
/// - each joint is limited on both sides or on neither, finite limits within
///   `+-`[`MAX_LIMIT_ANGLE`];
/// - the 8 branches times every joint's `2pi` copies inside its limits stay within
///   [`crate::limits::MAX_CANDIDATES_PER_POINT`] (`+-1000` degrees on every joint would give
///   373 248 candidates per point); the refusal names the joint with the most copies.
///
/// # Errors
/// [`Error::InvalidSetting`] naming the joint and field (for example `joint 2 a`).
///
/// # Example
/// ```
/// use ikpath::robot::{check_ranges, Robot};
/// let r = Robot::akb_irv1();
/// assert!(check_ranges(r.dh(), r.limits()).is_ok());
/// let mut dh = *r.dh();
/// dh[1].a = 1e100;
/// assert!(check_ranges(&dh, r.limits()).unwrap_err().to_string().contains("joint 2 a"));
/// ```
pub fn check_ranges(dh: &[DhRow; 6], limits: &[JointLimit; 6]) -> Result<()> {
    let bad = |joint: usize, field: &str, value: f64, reason: String| Error::InvalidSetting {
        field: format!("joint {} {field}", joint + 1),
        value: format!("{value:?}"), // shortest form: 1e100, not a hundred digits
        reason,
    };
    let lengths: Vec<(usize, &str, f64)> = dh
        .iter()
        .enumerate()
        .flat_map(|(i, r)| [(i, "a", r.a.abs()), (i, "d", r.d.abs())])
        .collect();
    let &(li, lf, largest) = lengths.iter().max_by(|x, y| x.2.total_cmp(&y.2)).expect("six rows");
    if largest > MAX_ARM_SCALE {
        return Err(bad(
            li,
            lf,
            if lf == "a" { dh[li].a } else { dh[li].d },
            format!("the largest length of an arm may be at most {MAX_ARM_SCALE} m (limits::MAX_ARM_SCALE)"),
        ));
    }
    if largest < MIN_ARM_SCALE {
        return Err(bad(
            li,
            lf,
            largest,
            format!("the largest length of an arm must be at least {MIN_ARM_SCALE} m (limits::MIN_ARM_SCALE)"),
        ));
    }
    for &(i, f, v) in &lengths {
        if v != 0.0 && v < largest * MIN_LENGTH_RATIO {
            return Err(bad(
                i,
                f,
                if f == "a" { dh[i].a } else { dh[i].d },
                format!(
                    "below {MIN_LENGTH_RATIO:?} x the largest length (joint {} {lf} = {largest:?} m): badly scaled; write 0 for a length that vanishes",
                    li + 1
                ),
            ));
        }
    }
    for (i, r) in dh.iter().enumerate() {
        for (f, v) in [("offset", r.offset), ("alpha", r.alpha)] {
            if v.abs() > MAX_DH_ANGLE {
                return Err(bad(i, f, v, "beyond one turn (2pi rad): a unit mistake?".into()));
            }
        }
    }
    for (i, l) in limits.iter().enumerate() {
        if l.min.is_infinite() != l.max.is_infinite() && !l.min.is_nan() && !l.max.is_nan() {
            let (f, v) = if l.min.is_infinite() {
                ("min", l.min)
            } else {
                ("max", l.max)
            };
            return Err(bad(
                i,
                f,
                v,
                "a joint is limited on both sides or on neither (an endless joint)".into(),
            ));
        }
        for (f, v) in [("min", l.min), ("max", l.max)] {
            if v.is_finite() && v.abs() > MAX_LIMIT_ANGLE {
                return Err(bad(
                    i,
                    f,
                    v,
                    "beyond 32 turns (limits::MAX_LIMIT_ANGLE); give an endless joint no limits".into(),
                ));
            }
        }
    }
    let copies: Vec<u64> = limits.iter().map(copies_within).collect();
    let mut factors = vec![8u64];
    factors.extend(&copies);
    if let Err(e) = crate::limits::check_candidates_per_point(&factors, "8 branches x each joint's 2pi copies") {
        let (i, n) = copies
            .iter()
            .enumerate()
            .max_by_key(|(i, n)| (**n, std::cmp::Reverse(*i)))
            .map(|(i, n)| (i, *n))
            .expect("six joints");
        let l = limits[i];
        return Err(Error::InvalidSetting {
            field: format!("joint {} limits", i + 1),
            value: format!("[{:.4}, {:.4}] rad", l.min, l.max),
            reason: format!(
                "{n} copies 2pi apart fit; 8 branches x copies ({}) = {} per point > limits::MAX_CANDIDATES_PER_POINT = {}",
                copies.iter().map(u64::to_string).collect::<Vec<_>>().join(" x "),
                match e {
                    Error::InvalidSetting { value, .. } => value,
                    other => other.to_string(),
                },
                crate::limits::MAX_CANDIDATES_PER_POINT
            ),
        });
    }
    Ok(())
}

fn check_finite_field(row: usize, field: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite {
            what: format!("joint {} {field}", row + 1),
            index: row,
            value,
        })
    }
}

#[derive(Debug, Deserialize, Default, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum AngleUnit {
    #[default]
    Radians,
    Degrees,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotFile {
    name: Option<String>,
    source: Option<String>,
    #[serde(default)]
    angle_unit: AngleUnit,
    #[serde(default)]
    joints: Vec<JointFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct JointFile {
    a: f64,
    alpha: f64,
    d: f64,
    #[serde(default)]
    offset: f64,
    min: Option<f64>,
    max: Option<f64>,
    max_velocity: Option<f64>,
    max_acceleration: Option<f64>,
    max_jerk: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_files_equal_presets() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/");
        for name in PRESETS {
            let file = Robot::from_file(format!("{dir}{name}.toml")).unwrap();
            let preset = Robot::preset(name).unwrap();
            assert_eq!(file.name(), preset.name());
            for i in 0..6 {
                let (f, p) = (file.dh()[i], preset.dh()[i]);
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
