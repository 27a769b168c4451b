//! ikpath's robot TOML, in two forms.
//!
//! A third form names a preset (`preset = "kuka-kr10-r1420"`) and adds only frames, name and
//! sources: the arm, its limits and its rates are the preset's.
//!
//! DH rows of the paper's class (`robots/akb-irv1.toml`): `[[joints]]` six times, each with `a`,
//! `alpha`, `d`, `offset` and optionally `min`, `max`, `max_velocity`, `max_acceleration`,
//! `max_jerk`. OPW parameters (`robots/presets/*.toml`): an `[opw]` table (`a1, a2, b, c1, c2, c3,
//! c4`, `offsets`, `sign_corrections`) with `[limits]` (`min`, `max`: six each) and `[rates]`
//! (`max_velocity`, `max_acceleration`, `max_jerk`: six each), all optional but `[opw]`. Both forms
//! take `name`, `source`, `angle_unit` (`radians`, the default, or `degrees`: then every angle and
//! rate in the file is in degrees), a `[sources]` table (`maker`, `model`, `geometry`,
//! `limits`, `velocity`, `acceleration`, `jerk`: where each number comes from, `assumed: <rule>`
//! where no public source gives it), and optional fixed frames `[tool]` (the tool frame in the
//! flange frame, e.g. a torch's TCP) and `[base]` (the arm's base in the cell frame), each with
//! `xyz` (metres) and `rpy` (roll, pitch, yaw with `R = Rz(yaw) Ry(pitch) Rx(roll)`). Unknown keys
//! are errors.

use std::f64::consts::PI;

use serde::Deserialize;

use super::{DhRow, JointLimit, OpwParameters, Provenance, Rates, Robot};
use crate::error::{Error, Result};

impl Robot {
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
    /// let text = &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/akb-irv1.toml")).unwrap(); // the repository's robots/akb-irv1.toml
    /// assert!(ikpath::robot::Robot::from_toml_str(text, "akb-irv1.toml").is_ok());
    /// assert!(ikpath::robot::Robot::from_toml_str("name = 1", "bad.toml").is_err());
    /// ```
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Robot> {
        parse(text, origin)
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
    preset: Option<String>,
    source: Option<String>,
    #[serde(default)]
    angle_unit: AngleUnit,
    joints: Option<Vec<JointFile>>,
    opw: Option<OpwFile>,
    limits: Option<LimitsFile>,
    rates: Option<RatesFile>,
    sources: Option<Provenance>,
    base: Option<FrameFile>,
    tool: Option<FrameFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FrameFile {
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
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

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct OpwFile {
    a1: f64,
    a2: f64,
    b: f64,
    c1: f64,
    c2: f64,
    c3: f64,
    c4: f64,
    #[serde(default)]
    offsets: [f64; 6],
    #[serde(default = "plus_ones")]
    sign_corrections: [i8; 6],
}

fn plus_ones() -> [i8; 6] {
    [1; 6]
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsFile {
    min: [f64; 6],
    max: [f64; 6],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RatesFile {
    max_velocity: Option<[f64; 6]>,
    max_acceleration: Option<[f64; 6]>,
    max_jerk: Option<[f64; 6]>,
}

/// See [`Robot::from_toml_str`].
fn parse(text: &str, origin: &str) -> Result<Robot> {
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
    let scale = match file.angle_unit {
        AngleUnit::Radians => 1.0,
        AngleUnit::Degrees => PI / 180.0,
    };
    let name = file.name.clone().unwrap_or_else(|| origin.to_string());
    let source = file.source.clone().unwrap_or_else(|| origin.to_string());
    let robot = match (&file.joints, &file.opw) {
        _ if file.preset.is_some() => {
            if file.joints.is_some() || file.opw.is_some() || file.limits.is_some() || file.rates.is_some() {
                return Err(file_err(
                    "preset = ... takes the arm, its limits and its rates from the preset: give no [[joints]], [opw], [limits] or [rates]".into(),
                ));
            }
            let p = file.preset.as_deref().unwrap_or_default();
            let r = Robot::preset(p).map_err(|e| file_err(format!("preset: {e}")))?;
            let provenance = r.provenance().clone();
            let name = file.name.clone().unwrap_or_else(|| r.name().to_string());
            r.with_provenance(&name, provenance)
        }
        (Some(_), Some(_)) => {
            return Err(file_err(
                "both [[joints]] (DH rows) and [opw]: give the arm one way".into(),
            ))
        }
        (None, Some(opw)) => {
            let (limits, rates) = opw_limits_and_rates(&file, scale).map_err(&file_err)?;
            let p = OpwParameters {
                a1: opw.a1,
                a2: opw.a2,
                b: opw.b,
                c1: opw.c1,
                c2: opw.c2,
                c3: opw.c3,
                c4: opw.c4,
                offsets: opw.offsets.map(|o| o * scale),
                sign_corrections: opw.sign_corrections,
            };
            Robot::from_opw(&name, &source, p, limits, rates).map_err(|e| file_err(e.to_string()))?
        }
        (joints, None) => {
            if file.limits.is_some() || file.rates.is_some() {
                return Err(file_err(
                    "[limits] and [rates] go with [opw]; DH rows carry their limits and rates in [[joints]]".into(),
                ));
            }
            let joints = joints.as_deref().unwrap_or_default();
            dh_robot(joints, scale, &name, &source).map_err(&file_err)?
        }
    };
    let frame = |f: &Option<FrameFile>, what: &str| -> Result<Option<crate::pose::Pose>> {
        f.as_ref()
            .map(|f| {
                crate::pose::Pose::from_xyz_rpy(f.xyz, f.rpy.map(|a| a * scale))
                    .map_err(|e| file_err(format!("[{what}]: {e}")))
            })
            .transpose()
    };
    let (base, tool) = (frame(&file.base, "base")?, frame(&file.tool, "tool")?);
    let robot = if base.is_some() || tool.is_some() {
        robot.with_frames(base, tool).map_err(|e| file_err(e.to_string()))?
    } else {
        robot
    };
    let mut provenance = match (file.sources, file.preset.is_some()) {
        (Some(s), _) => s,
        (None, true) => robot.provenance().clone(),
        (None, false) => Provenance::default(),
    };
    if provenance.geometry.is_none() {
        provenance.geometry = Some(source);
    }
    Ok(robot.with_provenance(&name, provenance))
}

/// Limits and rates of the OPW form, radians.
fn opw_limits_and_rates(file: &RobotFile, scale: f64) -> std::result::Result<([JointLimit; 6], Rates), String> {
    let limits = match &file.limits {
        Some(l) => std::array::from_fn(|i| JointLimit {
            min: l.min[i] * scale,
            max: l.max[i] * scale,
        }),
        None => [JointLimit::NONE; 6],
    };
    let rates = match &file.rates {
        Some(r) => Rates {
            velocity: r.max_velocity.map(|v| v.map(|x| x * scale)),
            acceleration: r.max_acceleration.map(|v| v.map(|x| x * scale)),
            jerk: r.max_jerk.map(|v| v.map(|x| x * scale)),
        },
        None => Rates::default(),
    };
    Ok((limits, rates))
}

/// The DH form: six rows with per-joint limits and rates.
fn dh_robot(joints: &[JointFile], scale: f64, name: &str, source: &str) -> std::result::Result<Robot, String> {
    if joints.len() != 6 {
        return Err(format!("expected 6 [[joints]] rows, found {}", joints.len()));
    }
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
    for (i, j) in joints.iter().enumerate() {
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
    let rates = |n: usize, what: &str, v: [f64; 6]| -> std::result::Result<Option<[f64; 6]>, String> {
        match n {
            0 => Ok(None),
            6 => Ok(Some(v)),
            _ => Err(format!("{what} is given for {n} of 6 joints: give it for all or none")),
        }
    };
    let rates = Rates {
        velocity: rates(nvel, "max_velocity", vel)?,
        acceleration: rates(nacc, "max_acceleration", acc)?,
        jerk: rates(njerk, "max_jerk", jerk)?,
    };
    Robot::new(name, source, dh, limits, rates).map_err(|e| e.to_string())
}

/// The OPW-form TOML of a robot (radians), as `robots/presets/*.toml` are written: parses back to
/// the same robot (without base or tool frame, which the TOML form does not hold).
///
/// # Example
/// ```
/// let r = ikpath::robot::Robot::preset("abb-irb2400-10").unwrap();
/// let back = ikpath::robot::Robot::from_toml_str(&ikpath::robot::to_opw_toml(&r), "x.toml").unwrap();
/// assert_eq!(back.opw(), r.opw());
/// assert_eq!(back.limits(), r.limits());
/// ```
pub fn to_opw_toml(robot: &Robot) -> String {
    let p = robot.opw();
    let arr = |v: &[f64; 6]| format!("[{}]", v.map(|x| format!("{x:?}")).join(", "));
    let mut s = format!(
        "name = {:?}\nsource = {:?}\nangle_unit = \"radians\"\n\n[opw]\na1 = {:?}\na2 = {:?}\nb = {:?}\nc1 = {:?}\nc2 = {:?}\nc3 = {:?}\nc4 = {:?}\noffsets = {}\nsign_corrections = [{}]\n",
        robot.name(),
        robot.source(),
        p.a1,
        p.a2,
        p.b,
        p.c1,
        p.c2,
        p.c3,
        p.c4,
        arr(&p.offsets),
        p.sign_corrections.map(|x| x.to_string()).join(", ")
    );
    let l = robot.limits();
    if l.iter().any(|l| !l.is_unbounded()) {
        let f = |v: f64| {
            if v.is_infinite() {
                if v > 0.0 {
                    "inf".to_string()
                } else {
                    "-inf".to_string()
                }
            } else {
                format!("{v:?}")
            }
        };
        s += &format!(
            "\n[limits]\nmin = [{}]\nmax = [{}]\n",
            l.map(|l| f(l.min)).join(", "),
            l.map(|l| f(l.max)).join(", ")
        );
    }
    let r = robot.rates();
    if r.velocity.is_some() || r.acceleration.is_some() || r.jerk.is_some() {
        s += "\n[rates]\n";
        for (k, v) in [
            ("max_velocity", &r.velocity),
            ("max_acceleration", &r.acceleration),
            ("max_jerk", &r.jerk),
        ] {
            if let Some(v) = v {
                s += &format!("{k} = {}\n", arr(v));
            }
        }
    }
    s
}
