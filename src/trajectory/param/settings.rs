//! What a parameterisation is asked and answers: the path state, the tracking limits, the
//! settings, the status and the limit ratios; the tool point's velocity they are checked with.

use crate::error::{Error, Result};
use crate::kinematics::jacobian;
use crate::robot::{Joints, Robot};
use crate::tol;

/// Joint state: position (rad), velocity (rad/s), acceleration (rad/s^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Joint values, radians.
    pub q: Joints,
    /// Joint velocities, rad/s.
    pub qd: Joints,
    /// Joint accelerations, rad/s^2.
    pub qdd: Joints,
}

/// The limits a tracking segment is timed under.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, trajectory::TrackingLimits};
/// let limits = TrackingLimits::from_robot(&Robot::akb_irv1(), Some(0.1)).unwrap();
/// assert!(limits.jerk.is_some() && limits.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingLimits {
    /// Per-joint velocity limits, rad/s, > 0.
    pub velocity: Joints,
    /// Per-joint acceleration limits, rad/s^2, > 0.
    pub acceleration: Joints,
    /// Per-joint jerk limits, rad/s^3, > 0; `None`: velocity and acceleration only (the acceleration
    /// then jumps, and the segment ends are at rest in velocity only).
    pub jerk: Option<Joints>,
    /// Cap on the tool point's speed, m/s, > 0; `None`: no cap.
    pub tool_speed: Option<f64>,
}

impl TrackingLimits {
    /// The robot's own rates (velocity, acceleration and, where the robot has them, jerk) with a
    /// tool-speed cap.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `limits.velocity` or `limits.acceleration`) when the robot has
    /// no such rates, and as [`TrackingLimits::validate`].
    pub fn from_robot(robot: &Robot, tool_speed: Option<f64>) -> Result<TrackingLimits> {
        let missing =
            |field: &str| Error::invalid_setting(field, "none", format!("robot '{}' has no such rates", robot.name()));
        let limits = TrackingLimits {
            velocity: *robot.max_velocity().ok_or_else(|| missing("limits.velocity"))?,
            acceleration: *robot.max_acceleration().ok_or_else(|| missing("limits.acceleration"))?,
            jerk: robot.max_jerk().copied(),
            tool_speed,
        };
        limits.validate()?;
        Ok(limits)
    }

    /// Checks every limit.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the field (`limits.velocity`, `limits.acceleration`,
    /// `limits.jerk`, `limits.tool_speed`; the value names the 1-based joint) of the first value that
    /// is not a positive finite number.
    ///
    /// # Example
    /// ```
    /// use ikpath::trajectory::TrackingLimits;
    /// let mut l = TrackingLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None, tool_speed: Some(0.1) };
    /// assert!(l.validate().is_ok());
    /// l.acceleration[2] = f64::NAN;
    /// assert!(l.validate().unwrap_err().to_string().contains("limits.acceleration"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, value: String| Error::invalid_setting(field, value, "must be a positive finite number");
        let mut groups = vec![
            ("limits.velocity", self.velocity),
            ("limits.acceleration", self.acceleration),
        ];
        if let Some(j) = self.jerk {
            groups.push(("limits.jerk", j));
        }
        for (field, values) in groups {
            for (i, v) in values.iter().enumerate() {
                if !(v.is_finite() && *v > 0.0) {
                    return Err(bad(field, format!("{v} (joint {})", i + 1)));
                }
            }
        }
        if let Some(v) = self.tool_speed {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad("limits.tool_speed", v.to_string()));
            }
        }
        Ok(())
    }
}

/// How the parameterisation discretises and checks. Plain data with [`Default`] and
/// [`ParamSettings::validate`].
///
/// # Example
/// ```
/// let s = ikpath::trajectory::ParamSettings::default();
/// assert!(s.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSettings {
    /// Grid intervals per knot interval of the joint path (>= 1).
    pub subdivisions: usize,
    /// Without jerk limits the grid has about this many intervals (>= 4) when the path has fewer
    /// knot intervals: each knot interval is split into `round(min_grid_intervals / knot
    /// intervals)` parts (at least `subdivisions`). The grid problem's solution is slower than the
    /// optimum by about `C / n` on `n` intervals (`C` up to about 5 on the tests' short segments,
    /// where the acceleration limits bind along a curved path; far smaller per interval on long
    /// segments, whose knot intervals are short), so the default, 1000, keeps it within about
    /// 0.5 % and leaves a 1000-point segment at one interval per knot interval.
    pub min_grid_intervals: usize,
    /// With jerk limits the grid has about this many intervals (>= 4, as `min_grid_intervals`), before the jerk stage's
    /// own refinements (graded ends, splits where the speed changes fast). The jerk stage's cost
    /// grows with the grid faster than linearly and its result does not improve past a few hundred
    /// intervals on short paths (its linearised jerk bound dominates the loss), hence the default, 100.
    pub min_jerk_grid_intervals: usize,
    /// Relative safety margin: the grid problem is solved with every limit times `1 - margin`
    /// (`0 <= margin <= 0.5`). See [`tol::PARAM_MARGIN`].
    pub margin: f64,
    /// How many times the grid problem is re-solved with locally tightened limits when the
    /// continuous-time check finds an excess, before the whole profile is slowed down uniformly.
    pub max_tightenings: usize,
    /// Passes of the jerk stage (>= 1), each with the previous pass's speed profile in the jerk bound.
    pub jerk_iterations: usize,
}

impl Default for ParamSettings {
    fn default() -> Self {
        ParamSettings {
            subdivisions: 1,
            min_grid_intervals: 1000,
            min_jerk_grid_intervals: 100,
            margin: tol::PARAM_MARGIN,
            max_tightenings: 16,
            jerk_iterations: 2,
        }
    }
}

impl ParamSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first field out of its domain (`param.subdivisions`,
    /// `param.min_grid_intervals`, `param.min_jerk_grid_intervals`, `param.margin`,
    /// `param.jerk_iterations`).
    ///
    /// # Example
    /// ```
    /// use ikpath::trajectory::ParamSettings;
    /// let s = ParamSettings { margin: -0.1, ..Default::default() };
    /// assert!(s.validate().unwrap_err().to_string().contains("param.margin"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, value: String, reason: &str| Err(Error::invalid_setting(field, value, reason));
        if self.subdivisions == 0 || self.subdivisions > tol::PARAM_MAX_GRID {
            return bad(
                "param.subdivisions",
                self.subdivisions.to_string(),
                "must be at least 1 and at most the grid cap",
            );
        }
        if self.min_grid_intervals < 4 || self.min_grid_intervals > tol::PARAM_MAX_GRID {
            return bad(
                "param.min_grid_intervals",
                self.min_grid_intervals.to_string(),
                "must be at least 4 and at most the grid cap",
            );
        }
        if self.min_jerk_grid_intervals < 4 || self.min_jerk_grid_intervals > tol::PARAM_MAX_GRID {
            return bad(
                "param.min_jerk_grid_intervals",
                self.min_jerk_grid_intervals.to_string(),
                "must be at least 4 and at most the grid cap",
            );
        }
        if !(self.margin >= 0.0 && self.margin <= 0.5) {
            return bad("param.margin", self.margin.to_string(), "must be in [0, 0.5]");
        }
        if self.jerk_iterations == 0 {
            return bad("param.jerk_iterations", "0".into(), "must be at least 1");
        }
        Ok(())
    }
}

/// How the parameterisation ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamStatus {
    /// A single point: duration 0.
    Point,
    /// The grid problem's solution held every limit in continuous time after `tightenings` re-solves.
    Solved {
        /// Re-solves with locally tightened limits.
        tightenings: usize,
    },
    /// The tightening cap was reached and the profile was slowed down uniformly to hold every limit.
    Slowed,
    /// A conservative closed-form profile (one smooth rest-to-rest curve in `s`, limits bounded by the
    /// path's largest derivatives).
    Conservative,
}

/// Largest ratios |value| / limit over the continuous-time trajectory, as bounded by the
/// parameterisation's own check (see the module docs), and the tool's largest speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitRatios {
    /// Per joint, velocity.
    pub velocity: Joints,
    /// Per joint, acceleration.
    pub acceleration: Joints,
    /// Per joint, jerk (`None` when jerk was not limited).
    pub jerk: Option<Joints>,
    /// Largest tool speed, m/s.
    pub tool_speed: f64,
}

/// `J_p(q) w`: the tool point's linear velocity (base frame) for joint rates `w`.
pub(crate) fn tool_velocity(robot: &Robot, q: &Joints, w: &Joints) -> nalgebra::Vector3<f64> {
    let jac = jacobian(robot, q).expect("joint path values are finite");
    let mut v = nalgebra::Vector3::zeros();
    for (c, &wc) in w.iter().enumerate() {
        v += jac.fixed_view::<3, 1>(0, c) * wc;
    }
    v
}
