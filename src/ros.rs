//! Trajectories in the ROS convention: the `trajectory_msgs/msg/JointTrajectory` message, the form a
//! `control_msgs/action/FollowJointTrajectory` goal and MoveIt's `RobotTrajectory.joint_trajectory`
//! carry, as a JSON or YAML document (`ikpath smooth --format ros`).
//!
//! The types mirror the ROS 2 message definitions field for field (names, order, integer widths):
//!
//! ```text
//! trajectory_msgs/JointTrajectory       std_msgs/Header header, string[] joint_names,
//!                                       JointTrajectoryPoint[] points
//! trajectory_msgs/JointTrajectoryPoint  float64[] positions, float64[] velocities,
//!                                       float64[] accelerations, float64[] effort,
//!                                       builtin_interfaces/Duration time_from_start
//! std_msgs/Header                       builtin_interfaces/Time stamp, string frame_id
//! builtin_interfaces/Time, Duration     int32 sec, uint32 nanosec (in [0, 1e9))
//! ```
//!
//! A trajectory's document ([`JointTrajectory::from_samples`]) has one point per output sample, in
//! time order: positions (rad), velocities (rad/s) and accelerations (rad/s^2) of the six joints in
//! the order of `joint_names`, `effort` empty (the message's "positions, velocities,
//! accelerations" form), and `time_from_start` the sample's time rounded to the nearest nanosecond
//! (ties to even), strictly increasing; the first point is the start state at time 0. The header is
//! ROS's default: stamp zero (a trajectory controller then starts the trajectory on receipt) and an
//! empty `frame_id` (joint trajectories have no frame). Every field of the messages is written,
//! as `ros2 topic echo` prints them.
//!
//! **Formats.** JSON (serde's, numbers in shortest round-trip form), or YAML in the block style of
//! ROS's message YAML with every float written with a decimal point and a signed exponent
//! (`1.0e-7`), so that YAML 1.1 readers (PyYAML, which `ros2` and `rosidl_runtime_py` use) read
//! numbers and never strings. Both read back to the same `f64`s, bit for bit.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::robot::Robot;
use crate::trajectory::{Sample, Trajectory};

/// Nanoseconds per second.
const NANOS_PER_SEC: i128 = 1_000_000_000;

/// `builtin_interfaces/msg/Time`: seconds and nanoseconds since an epoch (`0, 0`: unset).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Time {
    /// Seconds.
    pub sec: i32,
    /// Nanoseconds added to `sec`, in `[0, 1e9)`.
    pub nanosec: u32,
}

/// `builtin_interfaces/msg/Duration`: `sec + nanosec / 1e9` seconds, `nanosec` in `[0, 1e9)`
/// (a negative duration has a negative `sec`: -1.7 s is `{sec: -2, nanosec: 300000000}`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Duration {
    /// Seconds.
    pub sec: i32,
    /// Nanoseconds added to `sec`, in `[0, 1e9)`.
    pub nanosec: u32,
}

impl Duration {
    /// `seconds` rounded to the nearest nanosecond, ties to even, computed exactly from the
    /// binary value of the `f64` (no rounding error of a product `seconds * 1e9`).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `time`) for a non-finite time or one outside what an
    /// `int32` of seconds holds (about +-68 years).
    ///
    /// # Complexity
    /// Constant time.
    ///
    /// # Example
    /// ```
    /// use ikpath::ros::Duration;
    /// assert_eq!(Duration::from_secs_f64(1.5).unwrap(), Duration { sec: 1, nanosec: 500_000_000 });
    /// // 0.3 is 0.29999999999999998889... in binary: the nearest nanosecond is 300000000
    /// assert_eq!(Duration::from_secs_f64(0.3).unwrap().nanosec, 300_000_000);
    /// assert_eq!(Duration::from_secs_f64(-1.7).unwrap(), Duration { sec: -2, nanosec: 300_000_000 });
    /// // 1/1024 s is exactly 976562.5 ns: the tie goes to the even 976562
    /// assert_eq!(Duration::from_secs_f64(1.0 / 1024.0).unwrap().nanosec, 976_562);
    /// assert!(Duration::from_secs_f64(f64::NAN).is_err());
    /// ```
    pub fn from_secs_f64(seconds: f64) -> Result<Duration> {
        let bad = |reason: &str| Error::invalid_setting("time", seconds, reason);
        if !seconds.is_finite() {
            return Err(bad("a ROS duration needs a finite time"));
        }
        if seconds.abs() >= 4.0e9 {
            return Err(bad("outside the int32 seconds of a ROS duration"));
        }
        let nanos = nanos_nearest(seconds);
        let sec = nanos.div_euclid(NANOS_PER_SEC);
        let nanosec = nanos.rem_euclid(NANOS_PER_SEC);
        match (i32::try_from(sec), u32::try_from(nanosec)) {
            (Ok(sec), Ok(nanosec)) => Ok(Duration { sec, nanosec }),
            _ => Err(bad("outside the int32 seconds of a ROS duration")),
        }
    }

    /// The duration in nanoseconds.
    ///
    /// # Example
    /// ```
    /// let d = ikpath::ros::Duration { sec: -2, nanosec: 300_000_000 };
    /// assert_eq!(d.as_nanos(), -1_700_000_000);
    /// ```
    pub fn as_nanos(self) -> i64 {
        i64::from(self.sec) * 1_000_000_000 + i64::from(self.nanosec)
    }

    /// The duration in seconds (the nearest `f64`).
    ///
    /// # Example
    /// ```
    /// assert_eq!(ikpath::ros::Duration { sec: 2, nanosec: 250_000_000 }.as_secs_f64(), 2.25);
    /// ```
    pub fn as_secs_f64(self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) / 1e9
    }
}

/// The exact `seconds * 1e9` rounded to the nearest integer, ties to even (`|seconds| < 4e9`).
fn nanos_nearest(seconds: f64) -> i128 {
    let bits = seconds.to_bits();
    let negative = bits >> 63 == 1;
    let exponent = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    // seconds = mantissa * 2^power exactly
    let (mantissa, power) = if exponent == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u64 << 52), exponent - 1075)
    };
    let scaled = u128::from(mantissa) * NANOS_PER_SEC as u128; // < 2^83
    let magnitude = if power >= 0 {
        // |seconds| < 4e9 < 2^32 bounds power to < 32 - 52 here; kept general
        scaled << power.min(40)
    } else {
        let shift = (-power) as u32;
        if shift >= 100 {
            0 // below 2^-17 ns
        } else {
            let whole = scaled >> shift;
            let rest = scaled & ((1u128 << shift) - 1);
            let half = 1u128 << (shift - 1);
            if rest > half || (rest == half && whole % 2 == 1) {
                whole + 1
            } else {
                whole
            }
        }
    };
    let m = magnitude as i128;
    if negative {
        -m
    } else {
        m
    }
}

/// `std_msgs/msg/Header`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    /// The reference time of the trajectory's durations (zero: start on receipt).
    pub stamp: Time,
    /// The coordinate frame (empty: joint space has none).
    pub frame_id: String,
}

/// `trajectory_msgs/msg/JointTrajectoryPoint`: the joints' state at one time, in the order of
/// [`JointTrajectory::joint_names`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointTrajectoryPoint {
    /// Joint positions, radians.
    pub positions: Vec<f64>,
    /// Joint velocities, rad/s.
    pub velocities: Vec<f64>,
    /// Joint accelerations, rad/s^2.
    pub accelerations: Vec<f64>,
    /// Joint efforts (empty: ikpath plans motions, not torques).
    pub effort: Vec<f64>,
    /// When the joints are at this state, from the trajectory's start.
    pub time_from_start: Duration,
}

/// `trajectory_msgs/msg/JointTrajectory`: see the module docs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointTrajectory {
    /// Stamp zero, empty frame.
    pub header: Header,
    /// The joints, in the order of every point's arrays.
    pub joint_names: Vec<String>,
    /// The states, in time order, the first at time 0.
    pub points: Vec<JointTrajectoryPoint>,
}

/// The two encodings of a ROS document.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// JSON.
    Json,
    /// YAML (block style, YAML 1.1-safe numbers).
    Yaml,
}

impl Format {
    /// The format a file name asks for: YAML for `.yaml` / `.yml` (any case), JSON otherwise.
    ///
    /// # Example
    /// ```
    /// use ikpath::ros::Format;
    /// assert_eq!(Format::for_path("traj.YML".as_ref()), Format::Yaml);
    /// assert_eq!(Format::for_path("traj.json".as_ref()), Format::Json);
    /// ```
    pub fn for_path(path: &Path) -> Format {
        match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase) {
            Some(e) if e == "yaml" || e == "yml" => Format::Yaml,
            _ => Format::Json,
        }
    }
}

impl JointTrajectory {
    /// The document of `samples` (uniform output samples, time order) for joints named `names`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`]: field `samples` when there are none; `samples[K].time` for a
    /// time that is not finite or not later than the previous sample's by at least one nanosecond
    /// after rounding (ROS controllers need strictly increasing times: a sample rate above 1 GHz);
    /// `time` for a time beyond an `int32` of seconds.
    ///
    /// # Complexity
    /// O(samples).
    ///
    /// # Example
    /// ```
    /// use ikpath::{ros::JointTrajectory, robot::DEFAULT_JOINT_NAMES};
    /// use ikpath::trajectory::{Sample, SegmentId};
    /// let at = |time: f64| Sample { time, q: [0.1; 6], qd: [0.0; 6], qdd: [0.0; 6], segment: SegmentId::Track(1) };
    /// let doc = JointTrajectory::from_samples(DEFAULT_JOINT_NAMES, &[at(0.0), at(0.004)]).unwrap();
    /// assert_eq!(doc.points[1].time_from_start.nanosec, 4_000_000);
    /// assert!(JointTrajectory::from_samples(DEFAULT_JOINT_NAMES, &[at(0.0), at(0.0)]).is_err());
    /// ```
    pub fn from_samples(names: [&str; 6], samples: &[Sample]) -> Result<JointTrajectory> {
        if samples.is_empty() {
            return Err(Error::invalid_setting(
                "samples",
                0,
                "a trajectory needs at least one sample",
            ));
        }
        let mut points = Vec::with_capacity(samples.len());
        let mut last: Option<Duration> = None;
        for (k, s) in samples.iter().enumerate() {
            if !s.time.is_finite() {
                return Err(Error::invalid_setting(
                    format!("samples[{k}].time"),
                    s.time,
                    "not a finite time",
                ));
            }
            let t = Duration::from_secs_f64(s.time)?;
            if last.is_some_and(|l| t <= l) {
                return Err(Error::invalid_setting(
                    format!("samples[{k}].time"),
                    s.time,
                    "not a nanosecond after the previous sample: ROS times must increase strictly",
                ));
            }
            last = Some(t);
            points.push(JointTrajectoryPoint {
                positions: s.q.to_vec(),
                velocities: s.qd.to_vec(),
                accelerations: s.qdd.to_vec(),
                effort: Vec::new(),
                time_from_start: t,
            });
        }
        Ok(JointTrajectory {
            header: Header::default(),
            joint_names: names.iter().map(|n| n.to_string()).collect(),
            points,
        })
    }

    /// The document of a trajectory's output samples ([`Trajectory::samples`]), with the robot's
    /// joint names ([`Robot::joint_names`]).
    ///
    /// # Errors
    /// Those of [`Trajectory::samples`] and [`JointTrajectory::from_samples`].
    ///
    /// # Complexity
    /// O(samples).
    ///
    /// # Example
    /// ```
    /// use ikpath::path::experiments::experiment;
    /// use ikpath::{trajectory, execute::plan_path, plan::PlanOptions, robot::{LimitSet, Robot}, ros::JointTrajectory};
    /// let robot = Robot::akb_irv1();
    /// let path = experiment(1, 20).unwrap();
    /// let options = PlanOptions { limits: LimitSet::Survey, ..PlanOptions::default() };
    /// let plan = plan_path(&robot, &path, &options).unwrap();
    /// let settings = options.settings(&robot, &path).unwrap();
    /// let traj = trajectory::from_plan(&robot, options.limits, &path, &plan, &settings, &Default::default()).unwrap();
    /// let doc = JointTrajectory::from_trajectory(&robot, &traj).unwrap();
    /// assert_eq!(doc.joint_names[0], "joint_1");
    /// assert_eq!(doc.points[0].time_from_start.as_nanos(), 0);
    /// ```
    pub fn from_trajectory(robot: &Robot, trajectory: &Trajectory) -> Result<JointTrajectory> {
        JointTrajectory::from_samples(robot.joint_names(), &trajectory.samples()?)
    }

    /// The document as text in `format`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] (naming `points[K].positions`, ...) for a non-finite number, which
    /// JSON cannot carry.
    ///
    /// # Example
    /// ```
    /// use ikpath::ros::{Format, JointTrajectory};
    /// let doc = JointTrajectory { header: Default::default(), joint_names: vec!["j".into()], points: vec![] };
    /// let yaml = doc.to_text(Format::Yaml).unwrap();
    /// assert!(yaml.starts_with("header:\n  stamp:\n    sec: 0\n"));
    /// assert_eq!(JointTrajectory::parse(&yaml, Format::Yaml, "doc").unwrap(), doc);
    /// ```
    pub fn to_text(&self, format: Format) -> Result<String> {
        self.check_finite()?;
        Ok(match format {
            Format::Json => {
                let mut s = serde_json::to_string_pretty(self)
                    .map_err(|e| Error::invalid_setting("points", "?", e.to_string()))?;
                s.push('\n');
                s
            }
            Format::Yaml => self.yaml(),
        })
    }

    fn check_finite(&self) -> Result<()> {
        for (k, p) in self.points.iter().enumerate() {
            for (what, v) in [
                ("positions", &p.positions),
                ("velocities", &p.velocities),
                ("accelerations", &p.accelerations),
                ("effort", &p.effort),
            ] {
                crate::error::check_finite(&format!("points[{k}].{what}"), v)?;
            }
        }
        Ok(())
    }

    /// The YAML text (see the module docs); every number finite.
    fn yaml(&self) -> String {
        use std::fmt::Write as _;
        let list = |v: &[f64]| v.iter().map(|x| yaml_float(*x)).collect::<Vec<_>>().join(", ");
        let mut s = String::new();
        let h = &self.header;
        let _ = write!(
            s,
            "header:\n  stamp:\n    sec: {}\n    nanosec: {}\n  frame_id: {}\n",
            h.stamp.sec,
            h.stamp.nanosec,
            yaml_string(&h.frame_id)
        );
        s.push_str("joint_names:\n");
        for n in &self.joint_names {
            let _ = writeln!(s, "  - {}", yaml_string(n));
        }
        s.push_str(if self.points.is_empty() {
            "points: []\n"
        } else {
            "points:\n"
        });
        for p in &self.points {
            let _ = write!(
                s,
                "  - positions: [{}]\n    velocities: [{}]\n    accelerations: [{}]\n    effort: [{}]\n    time_from_start:\n      sec: {}\n      nanosec: {}\n",
                list(&p.positions),
                list(&p.velocities),
                list(&p.accelerations),
                list(&p.effort),
                p.time_from_start.sec,
                p.time_from_start.nanosec
            );
        }
        s
    }

    /// Reads a document written by [`JointTrajectory::to_text`] (or by ROS's own tools, with every
    /// field present); `origin` names it in errors.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming `origin` for a syntax error, a missing or unknown field, a
    /// value of the wrong type or range (a `nanosec` outside `[0, 1e9)` included).
    ///
    /// # Example
    /// ```
    /// use ikpath::ros::{Format, JointTrajectory};
    /// let bad = r#"{"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}, "joint_names": [], "points": [], "extra": 1}"#;
    /// assert!(JointTrajectory::parse(bad, Format::Json, "x.json").unwrap_err().to_string().contains("extra"));
    /// ```
    pub fn parse(text: &str, format: Format, origin: &str) -> Result<JointTrajectory> {
        let bad = |message: String| Error::InputFile {
            path: origin.to_string(),
            message,
        };
        let text = crate::fsio::strip_bom(text);
        let doc: JointTrajectory = match format {
            Format::Json => serde_json::from_str(text).map_err(|e| bad(format!("not a JointTrajectory: {e}")))?,
            Format::Yaml => serde_norway::from_str(text).map_err(|e| bad(format!("not a JointTrajectory: {e}")))?,
        };
        let stamps =
            std::iter::once(doc.header.stamp.nanosec).chain(doc.points.iter().map(|p| p.time_from_start.nanosec));
        if let Some(n) = stamps.into_iter().find(|n| i128::from(*n) >= NANOS_PER_SEC) {
            return Err(bad(format!("nanosec = {n} is outside [0, 1e9)")));
        }
        Ok(doc)
    }

    /// Writes the document to `path` atomically, as YAML when the name ends in `.yaml` / `.yml`,
    /// else as JSON ([`Format::for_path`]).
    ///
    /// # Errors
    /// Those of [`JointTrajectory::to_text`]; [`Error::Io`] naming the file.
    ///
    /// # Example
    /// ```
    /// use ikpath::ros::{Format, JointTrajectory};
    /// let dir = tempfile::tempdir().unwrap();
    /// let doc = JointTrajectory { header: Default::default(), joint_names: vec!["j".into()], points: vec![] };
    /// doc.write(&dir.path().join("t.yaml")).unwrap();
    /// assert_eq!(JointTrajectory::read(&dir.path().join("t.yaml")).unwrap(), doc);
    /// ```
    pub fn write(&self, path: &Path) -> Result<()> {
        let text = self.to_text(Format::for_path(path))?;
        crate::fsio::write_file(path, text.as_bytes())
    }

    /// Reads a document from `path` ([`Format::for_path`] decides the encoding).
    ///
    /// # Errors
    /// [`Error::Io`] naming the file; those of [`JointTrajectory::parse`].
    pub fn read(path: &Path) -> Result<JointTrajectory> {
        let text = crate::fsio::read_text(path)?;
        JointTrajectory::parse(&text, Format::for_path(path), &path.display().to_string())
    }
}

/// A finite float as YAML 1.1 and 1.2 read it back, bit for bit: the shortest round-trip digits
/// with a decimal point always, and an exponent, where there is one, with its sign (`1.0e-7`,
/// `2.5e+20`, `-0.0`).
fn yaml_float(v: f64) -> String {
    // serde_json writes the shortest round-trip form (ryu): `1.0`, `0.25`, `1e-5`, `2.5e20`
    let text = serde_json::to_string(&v).unwrap_or_else(|_| v.to_string());
    let (digits, exponent) = match text.split_once(['e', 'E']) {
        Some((d, e)) => (d.to_string(), Some(e.to_string())),
        None => (text, None),
    };
    let digits = if digits.contains('.') {
        digits
    } else {
        format!("{digits}.0")
    };
    match exponent {
        None => digits,
        Some(e) if e.starts_with(['-', '+']) => format!("{digits}e{e}"),
        Some(e) => format!("{digits}e+{e}"),
    }
}

/// A string as a YAML double-quoted scalar (JSON's escapes, which YAML shares).
fn yaml_string(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| format!("{s:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_nanosecond_is_exact() {
        // against exact decimal arithmetic on the f64's value: t = m 2^e, so t 1e9 = m 5^9 2^(e+9)
        for &t in &[
            0.0,
            4e-3,
            0.004,
            1.0 / 3.0,
            2.0 / 3.0,
            12.345678901234,
            1e-10,
            4.9999999e-10,
            5e-10,
            1e-300,
            2.0e9,
            123456.789,
        ] {
            let (m, e) = {
                let b: f64 = t;
                let bits = b.to_bits();
                let ex = ((bits >> 52) & 0x7ff) as i32;
                let fr = bits & ((1u64 << 52) - 1);
                if ex == 0 {
                    (fr, -1074)
                } else {
                    (fr | 1 << 52, ex - 1075)
                }
            };
            let d = Duration::from_secs_f64(t).unwrap().as_nanos() as f64;
            // |exact - d| <= 1/2: compare through floats with a margin far below the granularity
            let approx = (m as f64) * 1e9 * 2f64.powi(e);
            assert!(
                (approx - d).abs() <= 0.5 + approx * 1e-15,
                "t = {t}: {d} ns vs {approx}"
            );
        }
        assert_eq!(
            Duration::from_secs_f64(5e-10).unwrap().as_nanos(),
            1,
            "5e-10 is a little above 0.5 ns"
        );
        assert_eq!(Duration::from_secs_f64(-0.0).unwrap(), Duration::default());
        assert!(Duration::from_secs_f64(3.0e9).is_err());
        assert!(Duration::from_secs_f64(f64::INFINITY).is_err());
    }

    #[test]
    fn yaml_floats_keep_a_point_and_a_signed_exponent() {
        assert_eq!(yaml_float(1.0), "1.0");
        assert_eq!(yaml_float(-0.0), "-0.0");
        assert_eq!(yaml_float(1e-5), "0.00001");
        assert_eq!(yaml_float(1e-7), "1.0e-7");
        assert_eq!(yaml_float(2.5e20), "2.5e+20");
        assert_eq!(yaml_float(0.25), "0.25");
        for v in [
            1e-5,
            1e-7,
            2.5e20,
            0.1,
            -3.0e-17,
            1.0 / 3.0,
            f64::MIN_POSITIVE,
            f64::MAX,
        ] {
            let back: f64 = serde_norway::from_str(&yaml_float(v)).unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{v}");
        }
    }
}
