//! The deterministic summary of a trajectory (the JSON of `ikpath smooth`, without timings): the
//! names of its segments ([`SegmentId`]), per reconfiguration how it was executed, per tracking
//! segment its span, the limits, and what the verification found on the output samples
//! ([`Verified`]).

use serde::{Deserialize, Serialize};

use super::free_space::DetourSummary;
use crate::kinematics::Branch;
use crate::robot::Joints;

/// Which piece of the trajectory a time belongs to (the CSV's `segment` column).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SegmentId {
    /// The `k`-th tracking segment (1-based, in path order).
    Track(usize),
    /// The `k`-th reconfiguration (1-based), between two tracking segments of one covered stretch.
    Reconf(usize),
    /// The `k`-th transit (1-based): the rest-to-rest joint motion from the end of one covered
    /// stretch of the path to the start of the next, across points no candidate covers.
    Transit(usize),
    /// From the start configuration to the first covered point: the joint motion from the start
    /// (direct or a detour) and the line along the tool axis onto the path (`--approach`).
    Approach,
    /// The line along the tool axis off the last covered point (`--retreat`).
    Retreat,
    /// The joint motion to the home configuration (direct or a detour).
    Home,
}

impl SegmentId {
    /// Whether the tool follows the path here.
    pub fn is_tracking(self) -> bool {
        matches!(self, SegmentId::Track(_))
    }

    /// Whether the segment is off the path at one of its ends (approach, retreat, home): it may
    /// hold a tracked line along the tool axis beside joint motions.
    pub fn is_end(self) -> bool {
        matches!(self, SegmentId::Approach | SegmentId::Retreat | SegmentId::Home)
    }
}

impl std::fmt::Display for SegmentId {
    /// `track1`, `reconf2`, `transit1`, ...
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SegmentId::Track(k) => write!(f, "track{k}"),
            SegmentId::Reconf(k) => write!(f, "reconf{k}"),
            SegmentId::Transit(k) => write!(f, "transit{k}"),
            SegmentId::Approach => f.write_str("approach"),
            SegmentId::Retreat => f.write_str("retreat"),
            SegmentId::Home => f.write_str("home"),
        }
    }
}

impl Serialize for SegmentId {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for SegmentId {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

impl std::str::FromStr for SegmentId {
    type Err = String;

    /// Parses `trackK` / `reconfK` / `transitK` (`K >= 1`), `approach`, `retreat`, `home`.
    ///
    /// # Example
    /// ```
    /// use ikpath::trajectory::SegmentId;
    /// assert_eq!("reconf3".parse::<SegmentId>(), Ok(SegmentId::Reconf(3)));
    /// assert!("track0".parse::<SegmentId>().is_err());
    /// ```
    fn from_str(s: &str) -> std::result::Result<SegmentId, String> {
        match s {
            "approach" => return Ok(SegmentId::Approach),
            "retreat" => return Ok(SegmentId::Retreat),
            "home" => return Ok(SegmentId::Home),
            _ => {}
        }
        let (kind, digits) = if let Some(d) = s.strip_prefix("track") {
            (SegmentId::Track as fn(usize) -> SegmentId, d)
        } else if let Some(d) = s.strip_prefix("reconf") {
            (SegmentId::Reconf as fn(usize) -> SegmentId, d)
        } else if let Some(d) = s.strip_prefix("transit") {
            (SegmentId::Transit as fn(usize) -> SegmentId, d)
        } else {
            return Err(format!(
                "segment '{s}' is none of trackK, reconfK, transitK, approach, retreat, home"
            ));
        };
        match digits.parse::<usize>() {
            Ok(k) if k >= 1 && digits.chars().all(|c| c.is_ascii_digit()) => Ok(kind(k)),
            _ => Err(format!("segment '{s}': expected a number >= 1 after the name")),
        }
    }
}

/// How a reconfiguration was executed (the JSON's `method`: `direct`, `detour`, `blend`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Stop on the path, the direct rest-to-rest joint motion (Ruckig), resume.
    Direct,
    /// Stop on the path, a clear detour through joint-space waypoints (each edge rest to rest,
    /// [`super::free_space`]), resume: the direct motion is not clear.
    Detour,
    /// A verified window through the reconfiguration without stopping ([`blend`]).
    Blend,
}

impl Method {
    /// The name the JSON and the tables write.
    ///
    /// # Example
    /// ```
    /// assert_eq!(ikpath::trajectory::Method::Detour.name(), "detour");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Method::Direct => "direct",
            Method::Detour => "detour",
            Method::Blend => "blend",
        }
    }
}

/// One reconfiguration in the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reconfiguration {
    /// 1-based point where the new branch starts (the tool leaves the path after point `at - 1`).
    pub at: usize,
    /// Label before.
    pub from: Branch,
    /// Label from `at` on.
    pub to: Branch,
    /// When the tool leaves the path at point `at - 1`, seconds.
    pub start: f64,
    /// When it is back on the path at point `at`, seconds.
    pub end: f64,
    /// How it was executed.
    pub method: Method,
    /// Duration of the direct rest-to-rest joint motion between the two joint vectors (Ruckig's),
    /// seconds (also for a detour, which takes `stop_time`).
    pub rest_to_rest_duration: f64,
    /// Seconds stop-move-resume needs over the stretch the kept method covers: the rest-to-rest
    /// motion for [`Method::Direct`], the detour's legs for [`Method::Detour`]; for
    /// [`Method::Blend`], its window's stretch (braking to rest on the old segment, the
    /// rest-to-rest motion, accelerating on the new one).
    pub stop_time: f64,
    /// Seconds the kept method saves against stop-move-resume (0 for [`Method::Direct`] and
    /// [`Method::Detour`]; the blend's window takes `stop_time - saved`, which includes its time
    /// off the path, `end - start`).
    pub saved: f64,
    /// In a cell, where the direct motion is not clear: what the detour search found (the
    /// detour's waypoints, or why none was found: the direct motion is then kept and fails the
    /// collision check).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detour: Option<DetourSummary>,
}

/// One tracking segment in the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackSummary {
    /// Its name (`track1`, ...).
    pub name: SegmentId,
    /// First path point, 1-based.
    pub first: usize,
    /// Last path point, 1-based.
    pub last: usize,
    /// When it starts, seconds.
    pub start: f64,
    /// When it ends, seconds.
    pub end: f64,
    /// IK solutions the joint path inserted between waypoints to keep the tool on the path.
    pub inserted_points: usize,
    /// How the time parameterisation ended (`point`, `solved`, `slowed`, `conservative`).
    pub timing: String,
}

/// The limits the trajectory was timed and verified under (the JSON summary's `limits`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LimitsSummary {
    /// Velocity limits, rad/s.
    pub velocity: Joints,
    /// Acceleration limits, rad/s^2.
    pub acceleration: Joints,
    /// Jerk limits, rad/s^3 (`null` without).
    pub jerk: Option<Joints>,
}

/// The deterministic summary of a trajectory (the JSON summary of `ikpath smooth`; no timings).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Summary {
    /// Duration, seconds.
    pub duration: f64,
    /// The tool-speed cap, m/s.
    pub speed: f64,
    /// The joint rate limits.
    pub limits: LimitsSummary,
    /// What the verification found on the output samples.
    pub verified: Verified,
    /// Per reconfiguration, in order.
    pub reconfigurations: Vec<Reconfiguration>,
    /// Output sample rate, Hz.
    pub rate: f64,
    /// Number of output samples.
    pub samples: usize,
    /// Duration had every reconfiguration stopped, seconds (`>= duration`).
    pub stop_duration: f64,
    /// Per tracking segment, in order.
    pub segments: Vec<TrackSummary>,
    /// The transits, in order: a plan with uncovered points executed as one trajectory, its
    /// covered stretches joined by rest-to-rest joint motions ([`crate::trajectory::join_stretches`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub transits: Vec<Transit>,
    /// The runs of path points (1-based) the trajectory does not track: no candidate covers them,
    /// or a covered point stands alone between them. Empty for a plan that covers every point.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub uncovered: Vec<crate::candidates::Run>,
    /// The motions off the path at its ends, in time order (a trajectory with a start, approach,
    /// retreat or home, [`super::with_ends`]); empty otherwise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub ends: Vec<EndMotion>,
}

/// One motion off the path at an end of the trajectory (the JSON summary's `ends`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EndMotion {
    /// `approach`, `retreat` or `home`.
    pub name: SegmentId,
    /// `direct` or `detour` (a joint motion, rest to rest), `line` (tracked along the tool axis).
    pub method: String,
    /// Start time, seconds.
    pub start: f64,
    /// End time, seconds.
    pub end: f64,
    /// Joint vector at the start, radians.
    pub from: Joints,
    /// Joint vector at the end, radians.
    pub to: Joints,
    /// A line's length along the tool axis, metres (`None` for a joint motion).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance_m: Option<f64>,
    /// Where the direct joint motion is not clear: what the detour search found.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detour: Option<DetourSummary>,
}

/// One transit in the summary: the motion across uncovered points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Transit {
    /// `transitK`.
    pub name: SegmentId,
    /// The last tracked point before it, 1-based.
    pub from_point: usize,
    /// The first tracked point after it, 1-based.
    pub to_point: usize,
    /// Start time, seconds.
    pub start: f64,
    /// End time, seconds.
    pub end: f64,
    /// How it moves: `direct` (the rest-to-rest, time-optimal, jerk-limited joint motion) or
    /// `detour` (in a cell, where the direct motion is not clear: rest to rest along a clear
    /// polyline, [`super::free_space`]).
    pub method: String,
    /// Where the direct motion is not clear: what the detour search found.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detour: Option<DetourSummary>,
}

/// A verification check, by name (the names printed on failure and written in JSON).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Check {
    /// Joint velocity limits.
    Velocity,
    /// Joint acceleration limits.
    Acceleration,
    /// Joint jerk limits.
    Jerk,
    /// The tool-speed cap on tracking samples.
    ToolSpeed,
    /// The tool-point deviation bound on tracking samples.
    ToolPositionDeviation,
    /// The tool-orientation deviation bound on tracking samples.
    ToolOrientationDeviation,
    /// Joint position limits.
    PositionLimits,
    /// Rest (velocity 0, and acceleration 0 under jerk limits) at the first sample.
    RestAtStart,
    /// Rest at the last sample.
    RestAtEnd,
    /// The scene's clearances on every sample and between samples (a cell's trajectory only).
    Collision,
}

impl std::fmt::Display for Check {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = serde_json::to_value(self)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default();
        f.write_str(&s)
    }
}

/// One failed check: the worst excess found.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Failure {
    /// Which check.
    pub check: Check,
    /// Where and by how much, in words (time, joint, value, limit).
    pub message: String,
}

/// What the verification found on the samples.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Verified {
    /// Every check passed.
    pub ok: bool,
    /// Per joint, the largest `|velocity| / limit` over the `qd` column and the finite differences.
    pub max_velocity_ratio: Joints,
    /// Per joint, the largest `|acceleration| / limit` (column and finite differences).
    pub max_acceleration_ratio: Joints,
    /// Per joint, the largest `|jerk| / limit` from finite differences; `None` without jerk limits.
    pub max_jerk_ratio: Option<Joints>,
    /// Largest tool-point speed on tracking samples, m/s (Jacobian and chord).
    pub max_tool_speed: f64,
    /// Largest FK distance of the tool point from the path on tracking samples, metres.
    pub max_tool_position_deviation_m: f64,
    /// Largest FK rotation angle of the tool from the path on tracking samples, radians.
    pub max_tool_orientation_deviation_rad: f64,
    /// Largest excess of a joint value over its position limit, radians (0 when inside).
    pub max_position_limit_excess_rad: f64,
    /// Largest per-joint jerk from finite differences, rad/s^3 (reported with or without limits).
    pub max_abs_jerk: Joints,
    /// Number of samples checked.
    pub samples: usize,
    /// The failed checks, in [`Check`] order (empty when `ok`).
    pub failures: Vec<Failure>,
    /// In a cell (a trajectory built with a checker): whether every sample and the motion between
    /// every two consecutive samples keep every clearance of the scene
    /// ([`super::clearance`]); `None` without a checker.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collision_ok: Option<bool>,
    /// In a cell: the distance, metres, of the pair closest to its required clearance (least
    /// margin) over the samples.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_clearance: Option<f64>,
    /// In a cell: that pair (robot side first).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_clearance_pair: Option<[String; 2]>,
    /// In a cell: the time of that sample, seconds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_clearance_time: Option<f64>,
    /// In a cell: whether the robot's shapes are the approximate capsule model (a robot without
    /// meshes of its own), so that the clearances are the model's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collision_approximate: Option<bool>,
}

/// Every motion of `summary` off the path whose direct motion was not clear, with its segment
/// name: what its detour search found (found or not), in the order reconfigurations, transits,
/// ends.
///
/// # Example
/// ```
/// let s = ikpath::trajectory::Summary::default();
/// assert!(ikpath::trajectory::detours_of(&s).is_empty());
/// ```
pub fn detours_of(summary: &Summary) -> Vec<(SegmentId, &DetourSummary)> {
    let mut out = Vec::new();
    for (k, r) in summary.reconfigurations.iter().enumerate() {
        if let Some(d) = &r.detour {
            out.push((SegmentId::Reconf(k + 1), d));
        }
    }
    for t in &summary.transits {
        if let Some(d) = &t.detour {
            out.push((t.name, d));
        }
    }
    for m in &summary.ends {
        if let Some(d) = &m.detour {
            out.push((m.name, d));
        }
    }
    out
}
