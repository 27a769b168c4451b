//! Nominal timing of a path: the time step between consecutive points.
//!
//! The paper gives no timing. ikpath visits the points at a constant nominal time step, from a path
//! duration or a tool speed; it sets the reconfiguration criterion's default continuity bound
//! (velocity limit x time step) and the smoothing problem's sampling.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::path::ToolPath;
use crate::robot::Robot;
use crate::tol;

/// How long the path takes. Plain data with [`Timing::validate`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Timing {
    /// Total duration of the path, seconds. When `None`, the duration is the tool-point path length
    /// divided by `tool_speed`.
    pub duration: Option<f64>,
    /// Tool-point speed along the path, m/s (used when `duration` is `None`).
    pub tool_speed: f64,
}

impl Default for Timing {
    /// 0.1 m/s along the path, a typical process speed.
    fn default() -> Self {
        Timing {
            duration: None,
            tool_speed: 0.1,
        }
    }
}

impl Timing {
    /// Checks the fields.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a non-positive or non-finite duration or tool speed.
    ///
    /// # Example
    /// ```
    /// assert!(ikpath::timing::Timing::default().validate().is_ok());
    /// assert!(ikpath::timing::Timing { duration: Some(0.0), tool_speed: 0.1 }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        if let Some(d) = self.duration {
            if !(d.is_finite() && d > 0.0) {
                return Err(Error::InvalidSetting {
                    field: "timing.duration".into(),
                    value: d.to_string(),
                    reason: "must be a positive number of seconds".into(),
                });
            }
        }
        if !(self.tool_speed.is_finite() && self.tool_speed > 0.0) {
            return Err(Error::InvalidSetting {
                field: "timing.tool_speed".into(),
                value: self.tool_speed.to_string(),
                reason: "must be a positive speed in m/s".into(),
            });
        }
        Ok(())
    }

    /// The nominal time step between consecutive points of `path`, seconds:
    /// `duration / (n - 1)`, at least [`tol::MIN_TIME_STEP`] (a path that does not move the tool
    /// point, such as a pure reorientation, would otherwise get a zero step).
    ///
    /// # Errors
    /// As [`Timing::validate`]; [`Error::InvalidSetting`] naming `timing.tool_speed` (or
    /// `timing.duration`) when the step is not finite (a tool speed of `1e-310` m/s).
    ///
    /// # Example
    /// ```
    /// use ikpath::{path::ToolPath, kinematics::Pose, timing::Timing};
    /// let a = Pose::from_xyz_rpy([0.5, 0.0, 0.6], [0.0; 3]).unwrap();
    /// let b = Pose::from_xyz_rpy([0.5, 0.1, 0.6], [0.0; 3]).unwrap();
    /// let path = ToolPath::new("two", vec![a, b]).unwrap();
    /// assert!((Timing::default().time_step(&path).unwrap() - 1.0).abs() < 1e-12);
    /// ```
    pub fn time_step(&self, path: &ToolPath) -> Result<f64> {
        self.validate()?;
        let duration = self.duration.unwrap_or_else(|| path.length() / self.tool_speed);
        let dt = (duration / (path.len() - 1) as f64).max(tol::MIN_TIME_STEP);
        if !dt.is_finite() {
            let (field, value) = match self.duration {
                Some(d) => ("timing.duration", d),
                None => ("timing.tool_speed", self.tool_speed),
            };
            return Err(Error::InvalidSetting {
                field: field.into(),
                value: format!("{value:?}"),
                reason: format!(
                    "gives a time step of {dt} s on this path of {} points and {:.3} m",
                    path.len(),
                    path.length()
                ),
            });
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
/// let b = ikpath::timing::continuity_bound(&r, 0.01).unwrap().unwrap();
/// assert!((b[0] - 156f64.to_radians() * 0.01).abs() < 1e-12);
/// ```
pub fn continuity_bound(robot: &Robot, dt: f64) -> Result<Option<[f64; 6]>> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(Error::InvalidSetting {
            field: "time_step".into(),
            value: dt.to_string(),
            reason: "must be a positive number of seconds".into(),
        });
    }
    Ok(robot.max_velocity().map(|v| v.map(|v| v * dt)))
}
