//! The settings of the whole trajectory pipeline: tool-speed cap, output rate, deviation bound,
//! the time parameterisation's settings and the blend's.

use super::blend::BlendSettings;
use super::param::ParamSettings;
use super::path::DeviationBound;
use crate::error::{Error, Result};
use crate::timing;

/// Settings of the whole pipeline. Plain data with [`Default`] and [`Settings::validate`].
///
/// # Example
/// ```
/// let mut s = ikpath::trajectory::Settings::default();
/// assert_eq!((s.speed, s.rate), (0.1, 250.0));
/// s.rate = 0.0;
/// assert!(s.validate().unwrap_err().to_string().contains("rate"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Cap on the tool point's speed while tracking, m/s (`> 0`): a process speed (weld, glue) is
    /// an upper bound, not a schedule; the segment runs slower where the joints require it.
    pub speed: f64,
    /// Output sample rate, Hz (`> 0`): the samples [`Trajectory::samples`] returns, and on which
    /// the [`Summary`] was verified.
    pub rate: f64,
    /// How far the tool may leave the Cartesian path while tracking.
    pub deviation: DeviationBound,
    /// The time parameterisation's grid and checks.
    pub param: ParamSettings,
    /// The optional blend through reconfigurations.
    pub blend: BlendSettings,
}

impl Default for Settings {
    /// [`timing::DEFAULT_SPEED`] (0.1 m/s), 250 Hz, 1 mm / 5 mrad, default parameterisation and
    /// blend.
    fn default() -> Self {
        Settings {
            speed: timing::DEFAULT_SPEED,
            rate: 250.0,
            deviation: DeviationBound::default(),
            param: ParamSettings::default(),
            blend: BlendSettings::default(),
        }
    }
}

impl Settings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field (`speed`, `rate`, `deviation.*`,
    /// `param.*`, `blend.*`).
    pub fn validate(&self) -> Result<()> {
        for (field, v, unit) in [("speed", self.speed, "m/s"), ("rate", self.rate, "Hz")] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid_setting(
                    field,
                    v,
                    format!("must be a positive number of {unit}"),
                ));
            }
        }
        self.deviation.validate()?;
        self.param.validate()?;
        self.blend.validate()
    }
}
