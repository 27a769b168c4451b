//! MoveIt's robot files, as MoveIt defines them: the SRDF (semantic robot description) and
//! `joint_limits.yaml`, read into plain data with strict checks.
//!
//! - [`Srdf`]: the `<disable_collisions link1 link2 reason/>` pairs (never checked for
//!   self-collision, [`crate::geometry::RobotGeometry::with_disabled_pairs`]) and the
//!   `<group_state name group>` named joint vectors (`<joint name value/>` by joint name). Other
//!   SRDF elements (groups, virtual joints, end effectors, ...) are accepted and not used, as
//!   MoveIt's own parser accepts them; an element ikpath uses with a missing or malformed
//!   attribute is an error naming it.
//! - [`JointLimitsFile`]: `joint_limits: {JOINT: {has_velocity_limits, max_velocity,
//!   has_acceleration_limits, max_acceleration, has_jerk_limits, max_jerk, ...}}` by joint name.
//!   A rate counts when its `has_*` flag is `true` (as in MoveIt; a flag `false` with a
//!   placeholder value is the setup assistant's way to say "none"); a flag `true` needs a finite,
//!   positive value. Keys MoveIt's joint limits do not have are refused (a typo would otherwise
//!   drop a limit silently). [`JointLimitsFile::rates_for`] maps it onto a robot's six joints and
//!   [`RateOverrides::apply`] onto its [`crate::robot::Rates`].

use std::collections::BTreeMap;
use std::path::Path;

use quick_xml::events::{BytesStart, Event};
use serde::Deserialize;

use crate::error::{Error, Result};
use crate::robot::{Joints, Rates};

/// A `disable_collisions` entry.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DisabledPair {
    /// First link.
    pub link1: String,
    /// Second link.
    pub link2: String,
    /// The setup assistant's reason (`Adjacent`, `Never`, `Default`, ...), if given.
    pub reason: Option<String>,
}

/// A named joint vector of a planning group.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupState {
    /// The state's name (`home`, `all-zeros`, ...).
    pub name: String,
    /// The planning group it belongs to.
    pub group: String,
    /// Joint values by joint name, radians, in the file's order.
    pub joints: Vec<(String, f64)>,
}

/// A parsed MoveIt SRDF.
///
/// # Example
/// ```
/// let s = ikpath::moveit::Srdf::from_str(r#"<robot name="r">
///   <group_state name="home" group="arm"><joint name="j1" value="0.5"/></group_state>
///   <disable_collisions link1="a" link2="b" reason="Never"/></robot>"#, "r.srdf").unwrap();
/// assert_eq!(s.disabled_pairs(), vec![("a".to_string(), "b".to_string())]);
/// assert_eq!(s.group_state("home").unwrap().joints[0].1, 0.5);
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Srdf {
    /// The `<robot name>`.
    pub robot: String,
    /// The `disable_collisions` entries, in file order.
    pub disabled: Vec<DisabledPair>,
    /// The `group_state` entries, in file order.
    pub group_states: Vec<GroupState>,
}

fn attrs(e: &BytesStart<'_>) -> std::result::Result<BTreeMap<String, String>, String> {
    let mut out = BTreeMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| format!("malformed attribute: {e}"))?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a
            .unescape_value()
            .map_err(|e| format!("attribute '{key}': {e}"))?
            .into_owned();
        out.insert(key, value);
    }
    Ok(out)
}

impl Srdf {
    /// Reads an SRDF file.
    ///
    /// # Errors
    /// The errors of [`crate::fsio::read_text`]; then those of [`Srdf::from_str`].
    ///
    /// # Example
    /// ```no_run
    /// let s = ikpath::moveit::Srdf::from_file("robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf").unwrap();
    /// assert!(!s.disabled.is_empty());
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<Srdf> {
        let path = path.as_ref();
        Srdf::from_str(&crate::fsio::read_text(path)?, &path.display().to_string())
    }

    /// Parses SRDF text; `origin` names it in errors.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming `origin` and the element for malformed XML, a root element other
    /// than `<robot>`, a `disable_collisions` without `link1` or `link2`, a `group_state` without
    /// `name` or `group`, a `joint` in it without `name` or with a `value` that is not one finite
    /// number, a joint given twice in one state, two states of one group with the same name.
    ///
    /// # Example
    /// ```
    /// let e = ikpath::moveit::Srdf::from_str(r#"<robot name="r"><disable_collisions link1="a"/></robot>"#, "r.srdf").unwrap_err();
    /// assert!(e.to_string().contains("link2"));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn from_str(text: &str, origin: &str) -> Result<Srdf> {
        let fail = |message: String| Error::InputFile {
            path: origin.to_string(),
            message,
        };
        let mut reader = quick_xml::Reader::from_str(crate::fsio::strip_bom(text));
        let mut out = Srdf::default();
        let mut depth = 0usize;
        let mut seen_root = false;
        let mut state: Option<GroupState> = None;
        loop {
            let pos = reader.buffer_position();
            let event = reader
                .read_event()
                .map_err(|e| fail(format!("not readable XML (byte {pos}): {e}")))?;
            let (e, empty) = match &event {
                Event::Start(e) => (Some(e), false),
                Event::Empty(e) => (Some(e), true),
                Event::End(_) => {
                    depth -= 1;
                    if depth == 1 {
                        if let Some(s) = state.take() {
                            out.push_state(s).map_err(&fail)?;
                        }
                    }
                    continue;
                }
                Event::Eof => break,
                _ => (None, false),
            };
            let Some(e) = e else { continue };
            let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
            let a = attrs(e).map_err(|m| fail(format!("<{name}>: {m}")))?;
            let need = |key: &str| {
                a.get(key)
                    .cloned()
                    .ok_or_else(|| fail(format!("<{name}> without its '{key}' attribute")))
            };
            match depth {
                0 => {
                    if name != "robot" || seen_root {
                        return Err(fail(format!("<{name}>: an SRDF is one <robot> element")));
                    }
                    seen_root = true;
                    out.robot = a.get("name").cloned().unwrap_or_default();
                }
                1 if name == "disable_collisions" => out.disabled.push(DisabledPair {
                    link1: need("link1")?,
                    link2: need("link2")?,
                    reason: a.get("reason").cloned(),
                }),
                1 if name == "group_state" => {
                    let s = GroupState {
                        name: need("name")?,
                        group: need("group")?,
                        joints: Vec::new(),
                    };
                    if empty {
                        out.push_state(s).map_err(&fail)?;
                    } else {
                        state = Some(s);
                    }
                }
                2 if name == "joint" => {
                    if let Some(s) = state.as_mut() {
                        let joint = need("name")?;
                        let value = need("value")?;
                        let v: f64 = value
                            .trim()
                            .parse()
                            .ok()
                            .filter(|v: &f64| v.is_finite())
                            .ok_or_else(|| {
                                fail(format!(
                                "group_state '{}': joint '{joint}' value '{value}' is not one finite number (radians)",
                                s.name
                            ))
                            })?;
                        if s.joints.iter().any(|(n, _)| *n == joint) {
                            return Err(fail(format!(
                                "group_state '{}': joint '{joint}' is given twice",
                                s.name
                            )));
                        }
                        s.joints.push((joint, v));
                    }
                }
                _ => {}
            }
            if !empty {
                depth += 1;
            }
        }
        if !seen_root {
            return Err(fail("no <robot> element".into()));
        }
        Ok(out)
    }

    fn push_state(&mut self, s: GroupState) -> std::result::Result<(), String> {
        if self.group_states.iter().any(|o| o.name == s.name && o.group == s.group) {
            return Err(format!(
                "group_state '{}' of group '{}' is given twice",
                s.name, s.group
            ));
        }
        self.group_states.push(s);
        Ok(())
    }

    /// The disabled link pairs, in file order.
    pub fn disabled_pairs(&self) -> Vec<(String, String)> {
        self.disabled
            .iter()
            .map(|d| (d.link1.clone(), d.link2.clone()))
            .collect()
    }

    /// The first group state of that name (any group).
    pub fn group_state(&self, name: &str) -> Option<&GroupState> {
        self.group_states.iter().find(|s| s.name == name)
    }

    /// A named state as a joint vector in the order of `joint_names` (the robot's six joints).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `group_state`) for an unknown state name (listing the
    /// known ones), a state joint the robot does not have, or one of the six it does not give.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::moveit::Srdf::from_str(r#"<robot name="r"><group_state name="z" group="g">
    ///   <joint name="a" value="0"/><joint name="b" value="1"/><joint name="c" value="0"/>
    ///   <joint name="d" value="0"/><joint name="e" value="0"/><joint name="f" value="2"/></group_state></robot>"#, "r.srdf").unwrap();
    /// let q = s.joints_of("z", ["a", "b", "c", "d", "e", "f"]).unwrap();
    /// assert_eq!(q, [0.0, 1.0, 0.0, 0.0, 0.0, 2.0]);
    /// assert!(s.joints_of("home", ["a", "b", "c", "d", "e", "f"]).is_err());
    /// ```
    pub fn joints_of(&self, name: &str, joint_names: [&str; 6]) -> Result<Joints> {
        let s = self.group_state(name).ok_or_else(|| {
            let known: Vec<&str> = self.group_states.iter().map(|s| s.name.as_str()).collect();
            Error::invalid_setting(
                "group_state",
                name,
                format!(
                    "the SRDF names no such state (states: {})",
                    if known.is_empty() {
                        "none".to_string()
                    } else {
                        known.join(", ")
                    }
                ),
            )
        })?;
        let mut q = [None; 6];
        for (joint, v) in &s.joints {
            let i = joint_names.iter().position(|n| n == joint).ok_or_else(|| {
                Error::invalid_setting(
                    "group_state",
                    name,
                    format!("joint '{joint}' is not one of the robot's ({})", joint_names.join(", ")),
                )
            })?;
            q[i] = Some(*v);
        }
        let mut out = [0.0; 6];
        for (i, v) in q.iter().enumerate() {
            out[i] = v.ok_or_else(|| {
                Error::invalid_setting(
                    "group_state",
                    name,
                    format!("gives no value for joint '{}'", joint_names[i]),
                )
            })?;
        }
        Ok(out)
    }
}

/// One joint's entry of `joint_limits.yaml`, as MoveIt names its keys. Every key MoveIt knows is
/// accepted; ikpath uses the velocity, acceleration and jerk.
#[allow(dead_code)]
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    has_velocity_limits: Option<bool>,
    max_velocity: Option<f64>,
    has_acceleration_limits: Option<bool>,
    max_acceleration: Option<f64>,
    has_deceleration_limits: Option<bool>,
    max_deceleration: Option<f64>,
    has_jerk_limits: Option<bool>,
    max_jerk: Option<f64>,
    has_position_limits: Option<bool>,
    min_position: Option<f64>,
    max_position: Option<f64>,
    has_effort_limits: Option<bool>,
    max_effort: Option<f64>,
    angle_wraps: Option<bool>,
    has_soft_limits: Option<bool>,
    k_position: Option<f64>,
    k_velocity: Option<f64>,
    soft_lower_limit: Option<f64>,
    soft_upper_limit: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileForm {
    #[serde(deserialize_with = "crate::strict::unique_map")]
    joint_limits: BTreeMap<String, Entry>,
    default_velocity_scaling_factor: Option<f64>,
    default_acceleration_scaling_factor: Option<f64>,
}

/// The rate limits of one joint that a `joint_limits.yaml` gives (magnitudes; `None`: not given).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointRateLimits {
    /// rad/s.
    pub velocity: Option<f64>,
    /// rad/s^2.
    pub acceleration: Option<f64>,
    /// rad/s^3.
    pub jerk: Option<f64>,
}

/// A parsed MoveIt `joint_limits.yaml`.
///
/// # Example
/// ```
/// let f = ikpath::moveit::JointLimitsFile::from_str(
///     "joint_limits:\n  j1: {has_velocity_limits: true, max_velocity: 2.0, has_acceleration_limits: false, max_acceleration: 0}\n",
///     "joint_limits.yaml").unwrap();
/// assert_eq!(f.joints["j1"].velocity, Some(2.0));
/// assert_eq!(f.joints["j1"].acceleration, None);
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JointLimitsFile {
    /// Where it was read from.
    pub source: String,
    /// Rates by joint name.
    pub joints: BTreeMap<String, JointRateLimits>,
    /// The file's `default_velocity_scaling_factor`, if given (in `(0, 1]`).
    pub default_velocity_scaling_factor: Option<f64>,
    /// The file's `default_acceleration_scaling_factor`, if given (in `(0, 1]`).
    pub default_acceleration_scaling_factor: Option<f64>,
}

impl JointLimitsFile {
    /// Reads a `joint_limits.yaml`.
    ///
    /// # Errors
    /// The errors of [`crate::fsio::read_text`]; then those of [`JointLimitsFile::from_str`].
    ///
    /// # Example
    /// ```no_run
    /// let f = ikpath::moveit::JointLimitsFile::from_file("robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml").unwrap();
    /// assert_eq!(f.joints.len(), 6);
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<JointLimitsFile> {
        let path = path.as_ref();
        JointLimitsFile::from_str(&crate::fsio::read_text(path)?, &path.display().to_string())
    }

    /// Parses the YAML text; `origin` names it in errors.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming `origin` (and the joint and key) for a YAML error, a key MoveIt's
    /// joint limits do not have, a joint given twice, a `has_*` flag `true` whose value is missing,
    /// not finite or not positive, a value given without its flag, a scaling factor outside `(0, 1]`.
    ///
    /// # Example
    /// ```
    /// use ikpath::moveit::JointLimitsFile;
    /// let e = JointLimitsFile::from_str("joint_limits:\n  j1: {has_velocity_limits: true, max_velocity: -1}\n", "l.yaml").unwrap_err();
    /// assert!(e.to_string().contains("j1.max_velocity"));
    /// assert!(JointLimitsFile::from_str("joint_limits:\n  j1: {max_velocty: 1}\n", "l.yaml").is_err());
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn from_str(text: &str, origin: &str) -> Result<JointLimitsFile> {
        let fail = |message: String| Error::InputFile {
            path: origin.to_string(),
            message,
        };
        let form: FileForm = serde_norway::from_str(crate::fsio::strip_bom(text)).map_err(|e| {
            let at = e.location().map(|l| format!("line {}: ", l.line())).unwrap_or_default();
            fail(format!("{at}{e}"))
        })?;
        let mut joints = BTreeMap::new();
        for (name, e) in &form.joint_limits {
            let rate = |flag: Option<bool>, value: Option<f64>, key: &str, flag_key: &str| -> Result<Option<f64>> {
                match (flag, value) {
                    (Some(true), Some(v)) if v.is_finite() && v > 0.0 => Ok(Some(v)),
                    (Some(true), Some(v)) => {
                        Err(fail(format!("{name}.{key} = {v}: a rate limit is finite and positive")))
                    }
                    (Some(true), None) => Err(fail(format!("{name}: {flag_key} is true but {key} is missing"))),
                    (Some(false), _) => Ok(None),
                    (None, Some(_)) => Err(fail(format!(
                        "{name}.{key} is given without {flag_key}: true (MoveIt would ignore it)"
                    ))),
                    (None, None) => Ok(None),
                }
            };
            joints.insert(
                name.clone(),
                JointRateLimits {
                    velocity: rate(
                        e.has_velocity_limits,
                        e.max_velocity,
                        "max_velocity",
                        "has_velocity_limits",
                    )?,
                    acceleration: rate(
                        e.has_acceleration_limits,
                        e.max_acceleration,
                        "max_acceleration",
                        "has_acceleration_limits",
                    )?,
                    jerk: rate(e.has_jerk_limits, e.max_jerk, "max_jerk", "has_jerk_limits")?,
                },
            );
        }
        for (key, v) in [
            ("default_velocity_scaling_factor", form.default_velocity_scaling_factor),
            (
                "default_acceleration_scaling_factor",
                form.default_acceleration_scaling_factor,
            ),
        ] {
            if let Some(v) = v {
                if !(v > 0.0 && v <= 1.0) {
                    return Err(fail(format!("{key} = {v}: a scaling factor lies in (0, 1]")));
                }
            }
        }
        Ok(JointLimitsFile {
            source: origin.to_string(),
            joints,
            default_velocity_scaling_factor: form.default_velocity_scaling_factor,
            default_acceleration_scaling_factor: form.default_acceleration_scaling_factor,
        })
    }

    /// The file's rates on a robot's six joints (by name, in the robot's order).
    ///
    /// # Errors
    /// [`Error::InputFile`] naming the file and a joint it gives that is not one of `joint_names`.
    ///
    /// # Example
    /// ```
    /// let f = ikpath::moveit::JointLimitsFile::from_str(
    ///     "joint_limits:\n  b: {has_velocity_limits: true, max_velocity: 2.0}\n", "l.yaml").unwrap();
    /// let o = f.rates_for(["a", "b", "c", "d", "e", "f"]).unwrap();
    /// assert_eq!(o.velocity, [None, Some(2.0), None, None, None, None]);
    /// assert!(f.rates_for(["a", "x", "c", "d", "e", "f"]).is_err());
    /// ```
    pub fn rates_for(&self, joint_names: [&str; 6]) -> Result<RateOverrides> {
        let mut out = RateOverrides::default();
        for (name, r) in &self.joints {
            let i = joint_names
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| Error::InputFile {
                    path: self.source.clone(),
                    message: format!(
                        "joint '{name}' is not one of the robot's joints ({})",
                        joint_names.join(", ")
                    ),
                })?;
            out.velocity[i] = r.velocity;
            out.acceleration[i] = r.acceleration;
            out.jerk[i] = r.jerk;
        }
        Ok(out)
    }
}

/// Per-joint rates to put over a robot's own ([`JointLimitsFile::rates_for`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RateOverrides {
    /// rad/s per joint, where given.
    pub velocity: [Option<f64>; 6],
    /// rad/s^2 per joint, where given.
    pub acceleration: [Option<f64>; 6],
    /// rad/s^3 per joint, where given.
    pub jerk: [Option<f64>; 6],
}

impl RateOverrides {
    /// The robot's rates with these on top: a given value replaces the robot's; a rate the robot
    /// lacks is set when all six joints are given.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the rate and the first joint missing when the robot lacks
    /// that rate and the overrides give it for some joints only.
    ///
    /// # Example
    /// ```
    /// use ikpath::{moveit::RateOverrides, robot::Rates};
    /// let o = RateOverrides { acceleration: [Some(1.0); 6], ..Default::default() };
    /// let r = o.apply(&Rates { velocity: Some([2.0; 6]), ..Default::default() }).unwrap();
    /// assert_eq!(r.acceleration, Some([1.0; 6]));
    /// assert_eq!(r.velocity, Some([2.0; 6]));
    /// ```
    pub fn apply(&self, rates: &Rates) -> Result<Rates> {
        let merge = |name: &str, own: Option<[f64; 6]>, given: &[Option<f64>; 6]| -> Result<Option<[f64; 6]>> {
            if given.iter().all(Option::is_none) {
                return Ok(own);
            }
            match own {
                Some(mut v) => {
                    for (i, g) in given.iter().enumerate() {
                        if let Some(x) = g {
                            v[i] = *x;
                        }
                    }
                    Ok(Some(v))
                }
                None => {
                    let mut v = [0.0; 6];
                    for (i, g) in given.iter().enumerate() {
                        v[i] = g.ok_or_else(|| {
                            Error::invalid_setting(
                                name,
                                format!("joint {}", i + 1),
                                "given for some joints only, and the robot has none of its own",
                            )
                        })?;
                    }
                    Ok(Some(v))
                }
            }
        };
        Ok(Rates {
            velocity: merge("max_velocity", rates.velocity, &self.velocity)?,
            acceleration: merge("max_acceleration", rates.acceleration, &self.acceleration)?,
            jerk: merge("max_jerk", rates.jerk, &self.jerk)?,
        })
    }
}
