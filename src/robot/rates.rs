//! Per-joint rate limits: the velocity, acceleration and jerk magnitudes a robot may reach, where
//! known, and their validation.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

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

/// Refuses a rate that is not a positive, finite number.
pub(super) fn check_rates(rates: &Rates) -> Result<()> {
    for (what, values) in [
        ("max_velocity", &rates.velocity),
        ("max_acceleration", &rates.acceleration),
        ("max_jerk", &rates.jerk),
    ] {
        if let Some(r) = values {
            for (i, v) in r.iter().enumerate() {
                if !(v.is_finite() && *v > 0.0) {
                    return Err(Error::invalid_setting(
                        format!("joint {} {what}", i + 1),
                        v,
                        "must be a positive, finite number",
                    ));
                }
            }
        }
    }
    Ok(())
}
