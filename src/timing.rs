//! Path timing at the tool-speed cap, and the continuity bound of the reconfiguration criterion.
//!
//! The tool speed is a **cap** (a process speed such as a weld or glue speed is an upper bound, not a
//! schedule): a trajectory ([`crate::trajectory`]) tracks the path as fast as the joint limits allow
//! and never faster than the cap, [`DEFAULT_SPEED`] unless told otherwise (`ikpath smooth --speed`).
//!
//! The **nominal step** of a path ([`Timing::time_step`]) is the time one point step takes at a tool
//! speed: the path's length over the speed, divided by its `n - 1` steps. At the reference speed
//! [`DEFAULT_SPEED`] it sets the reconfiguration criterion's default continuity bound
//! ([`continuity_bound`]: velocity limit x nominal step): a step that would need more than a joint's
//! velocity limit at the reference speed is a jump. The bound is a property of the plan: `plan` and
//! `smooth` compute it the same way whatever `--speed` the trajectory is later run at, so both count
//! the same reconfigurations.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::path::ToolPath;
use crate::robot::Robot;
use crate::tol;

/// The default tool-speed cap and the reference speed of the continuity bound, m/s.
pub const DEFAULT_SPEED: f64 = 0.1;

/// A tool speed to time a path's point steps at. Plain data with [`Timing::validate`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Timing {
    /// Tool-point speed along the path, m/s.
    pub tool_speed: f64,
}

impl Default for Timing {
    /// [`DEFAULT_SPEED`]: the reference the continuity bound is measured at.
    fn default() -> Self {
        Timing {
            tool_speed: DEFAULT_SPEED,
        }
    }
}

impl Timing {
    /// Checks the field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `timing.tool_speed`) for a non-positive or non-finite speed.
    ///
    /// # Example
    /// ```
    /// assert!(ikpath::plan::Timing::default().validate().is_ok());
    /// assert!(ikpath::plan::Timing { tool_speed: 0.0 }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        if !(self.tool_speed.is_finite() && self.tool_speed > 0.0) {
            return Err(Error::invalid_setting(
                "timing.tool_speed",
                self.tool_speed,
                "must be a positive speed in m/s",
            ));
        }
        Ok(())
    }

    /// The nominal step of `path` at this speed, seconds: `length / (tool_speed (n - 1))`, at least
    /// [`tol::MIN_TIME_STEP`] (a path that does not move the tool point, such as a pure
    /// reorientation, would otherwise get a zero step).
    ///
    /// # Errors
    /// As [`Timing::validate`]; [`Error::InvalidSetting`] naming `timing.tool_speed` when the step
    /// is not finite (a tool speed of `1e-310` m/s).
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::Pose, path::ToolPath, plan::Timing};
    /// let a = Pose::from_xyz_rpy([0.5, 0.0, 0.6], [0.0; 3]).unwrap();
    /// let b = Pose::from_xyz_rpy([0.5, 0.1, 0.6], [0.0; 3]).unwrap();
    /// let path = ToolPath::new("two", vec![a, b]).unwrap();
    /// assert!((Timing::default().time_step(&path).unwrap() - 1.0).abs() < 1e-12);
    /// ```
    pub fn time_step(&self, path: &ToolPath) -> Result<f64> {
        self.validate()?;
        let duration = path.length() / self.tool_speed;
        let dt = (duration / (path.len() - 1) as f64).max(tol::MIN_TIME_STEP);
        if !dt.is_finite() {
            return Err(Error::invalid_setting(
                "timing.tool_speed",
                format!("{:?}", self.tool_speed),
                format!(
                    "gives a time step of {dt} s on this path of {} points and {:.3} m",
                    path.len(),
                    path.length()
                ),
            ));
        }
        Ok(dt)
    }
}

/// The default continuity bound of the reconfiguration criterion: per joint, the largest step its
/// velocity limit allows in one time step `dt` (radians). `None` when the robot has no velocity
/// limits.
///
/// # Errors
/// [`Error::InvalidSetting`] for a non-positive or non-finite `dt`.
///
/// # Example
/// ```
/// let r = ikpath::robot::Robot::akb_irv1();
/// let b = ikpath::plan::continuity_bound(&r, 0.01).unwrap().unwrap();
/// assert!((b[0] - 156f64.to_radians() * 0.01).abs() < 1e-12);
/// ```
pub fn continuity_bound(robot: &Robot, dt: f64) -> Result<Option<[f64; 6]>> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(Error::invalid_setting(
            "time_step",
            dt,
            "must be a positive number of seconds",
        ));
    }
    Ok(robot.max_velocity().map(|v| v.map(|v| v * dt)))
}
