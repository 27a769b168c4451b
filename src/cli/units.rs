//! The angle unit of the command line: radians by default, degrees with `--degrees`.
//!
//! The flag changes the angles typed on the command line and the angles printed (text and JSON, whose
//! `angle_unit` field names the unit); files (path, plan and trajectory CSV, survey results) stay in
//! radians whatever the flag says, so a file never depends on how it was written.

use clap::Args;
use serde::Serialize;

/// The `--degrees` flag.
#[derive(Debug, Clone, Copy, Args)]
pub struct UnitArgs {
    /// Angles on the command line and in the printed output (text and JSON) in degrees instead of
    /// radians. Files stay in radians.
    #[arg(long)]
    pub degrees: bool,
}

/// The unit name in text and JSON, the words robot files use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    /// Radians (the default).
    Radians,
    /// Degrees (`--degrees`).
    Degrees,
}

impl UnitArgs {
    /// The unit in use.
    pub fn unit(self) -> AngleUnit {
        if self.degrees {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        }
    }

    /// An angle typed on the command line, in radians.
    pub fn input(self, v: f64) -> f64 {
        if self.degrees {
            v.to_radians()
        } else {
            v
        }
    }

    /// An angle in radians, in the output unit.
    pub fn output(self, v: f64) -> f64 {
        if self.degrees {
            v.to_degrees()
        } else {
            v
        }
    }

    /// The short unit for text headers: `rad` or `deg`.
    pub fn short(self) -> &'static str {
        if self.degrees {
            "deg"
        } else {
            "rad"
        }
    }
}
