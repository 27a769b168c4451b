//! Where a robot's numbers come from: the source of each group of numbers (geometry, limits,
//! rates), the maker and the model, and which of them are assumptions.

use serde::{Deserialize, Serialize};

/// Where a robot's numbers come from, field by field. A text that begins with `assumed` marks a
/// value that no public source gave (the text then states the rule used).
///
/// # Example
/// ```
/// let r = ikpath::robot::Robot::preset("kuka-kr6-r700-sixx").unwrap();
/// assert_eq!(r.provenance().maker.as_deref(), Some("KUKA"));
/// assert!(!r.provenance().limits_assumed() && r.provenance().acceleration_assumed());
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    /// The manufacturer.
    pub maker: Option<String>,
    /// The model as the manufacturer names it.
    pub model: Option<String>,
    /// Source of the kinematic parameters.
    pub geometry: Option<String>,
    /// Source of the joint limits.
    pub limits: Option<String>,
    /// Source of the velocity limits.
    pub velocity: Option<String>,
    /// Source of the acceleration limits.
    pub acceleration: Option<String>,
    /// Source of the jerk limits.
    pub jerk: Option<String>,
}

impl Provenance {
    fn assumed(s: &Option<String>) -> bool {
        s.as_deref()
            .is_some_and(|s| s.trim_start().to_lowercase().starts_with("assumed"))
    }

    /// Whether the joint limits are assumed (not from a public source).
    pub fn limits_assumed(&self) -> bool {
        Provenance::assumed(&self.limits)
    }

    /// Whether the velocity limits are assumed.
    pub fn velocity_assumed(&self) -> bool {
        Provenance::assumed(&self.velocity)
    }

    /// Whether the acceleration limits are assumed.
    pub fn acceleration_assumed(&self) -> bool {
        Provenance::assumed(&self.acceleration)
    }

    /// Whether the jerk limits are assumed.
    pub fn jerk_assumed(&self) -> bool {
        Provenance::assumed(&self.jerk)
    }
}
