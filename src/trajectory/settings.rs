//! The settings of the whole trajectory pipeline: tool-speed cap, output rate, deviation bound,
//! the time parameterisation's settings and the blend's.

use std::sync::Arc;

use super::blend::BlendSettings;
use super::param::ParamSettings;
use super::path::DeviationBound;
use crate::collision::Checker;
use crate::detour::DetourSettings;
use crate::error::{check_finite, Error, Result};
use crate::robot::Joints;
use crate::timing;

/// A collision checker shared by reference count, so that settings that carry one stay cheap to
/// clone; two are equal when they are the same checker.
///
/// # Example
/// ```
/// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene, trajectory::SharedChecker};
/// let c = SharedChecker::new(Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap());
/// assert_eq!(c.clone(), c);
/// ```
#[derive(Debug, Clone)]
pub struct SharedChecker(pub Arc<Checker>);

impl SharedChecker {
    /// Shares a checker.
    pub fn new(checker: Checker) -> SharedChecker {
        SharedChecker(Arc::new(checker))
    }
}

impl std::ops::Deref for SharedChecker {
    type Target = Checker;
    fn deref(&self) -> &Checker {
        &self.0
    }
}

impl PartialEq for SharedChecker {
    fn eq(&self, other: &SharedChecker) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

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
    /// The collision checker of the cell (`None`, the default: nothing is checked): every
    /// trajectory is then verified against it on every sample and between samples
    /// ([`super::clearance`]), and the exact planner's motions are checked with it where a plan is
    /// made for these settings (the execute layer's selection).
    pub checker: Option<SharedChecker>,
    /// The detour search of a motion off the path whose direct motion is not clear (in a cell
    /// only; [`super::free_space`]): its seed, iteration cap and time budget.
    pub detour: DetourSettings,
    /// Where the executed trajectory of a whole plan starts and ends off the path (start,
    /// approach, retreat, home; default none): the execute layer adds them to the joined
    /// trajectory ([`super::with_ends`]) and plans knowing them. [`super::build`] of a stretch
    /// ignores them.
    pub ends: Ends,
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
            checker: None,
            detour: DetourSettings::default(),
            ends: Ends::default(),
        }
    }
}

impl Settings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field (`speed`, `rate`, `deviation.*`,
    /// `param.*`, `blend.*`, `detour *`).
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
        self.blend.validate()?;
        self.detour.validate()?;
        self.ends.validate()
    }
}

/// Where the trajectory starts and ends off the path. Plain data; all `None` is the path's
/// trajectory alone.
///
/// # Example
/// ```
/// let e = ikpath::trajectory::Ends { approach: Some(0.05), ..Default::default() };
/// assert!(e.validate().is_ok() && !e.is_empty());
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Ends {
    /// The configuration the robot stands in before the trajectory, radians (`--start`).
    pub start: Option<Joints>,
    /// Length of the approach line onto the first tracked point, metres (`--approach`, `> 0`).
    pub approach: Option<f64>,
    /// Length of the retreat line off the last tracked point, metres (`--retreat`, `> 0`).
    pub retreat: Option<f64>,
    /// The configuration the robot goes to after the trajectory, radians (`--home`).
    pub home: Option<Joints>,
}

impl Ends {
    /// Whether nothing is added to the path's trajectory.
    pub fn is_empty(&self) -> bool {
        *self == Ends::default()
    }

    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `approach` or `retreat` for a length that is not a positive
    /// number of metres; [`Error::NonFinite`] naming `start` or `home`.
    pub fn validate(&self) -> Result<()> {
        for (field, d) in [("approach", self.approach), ("retreat", self.retreat)] {
            if let Some(d) = d {
                if !(d.is_finite() && d > 0.0) {
                    return Err(Error::invalid_setting(field, d, "must be a positive number of metres"));
                }
            }
        }
        if let Some(q) = &self.start {
            check_finite("start", q)?;
        }
        if let Some(q) = &self.home {
            check_finite("home", q)?;
        }
        Ok(())
    }
}
