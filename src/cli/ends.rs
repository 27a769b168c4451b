//! The ends of a trajectory off the path on the command line: `--start`, `--approach`,
//! `--retreat`, `--home` and the detour search's `--detour-budget` (smooth and run take the same
//! names; scenario files the keys `start`, `approach`, `retreat`, `home`, `detour_budget`).

use anyhow::{bail, Result};
use clap::Args;

use crate::cell::Cell;
use crate::detour::DetourSettings;
use crate::trajectory::Ends;

use super::units::UnitArgs;

/// Where the trajectory starts and ends off the path, and how hard detours are searched.
#[derive(Debug, Clone, Args)]
pub struct EndsArgs {
    /// The configuration the robot starts in: six joint values (radians; degrees with --degrees)
    /// or the name of a group_state of --srdf. The trajectory begins there and moves (a detour
    /// where the direct motion is not clear) onto the path; the plan knows the move.
    #[arg(long, num_args = 1..=6, allow_negative_numbers = true, value_name = "Q1..Q6|NAME")]
    pub start: Option<Vec<String>>,
    /// Approach the first tracked point along the tool axis from DIST metres back along the
    /// tool's -z (a tracked line, checked like the path).
    #[arg(long, value_name = "DIST", allow_negative_numbers = true)]
    pub approach: Option<f64>,
    /// Leave the last tracked point along the tool axis, DIST metres back along the tool's -z.
    #[arg(long, value_name = "DIST", allow_negative_numbers = true)]
    pub retreat: Option<f64>,
    /// The configuration the robot goes to at the end (as --start); the nearest strategy also
    /// starts its search from it when there is no --start.
    #[arg(long, num_args = 1..=6, allow_negative_numbers = true, value_name = "Q1..Q6|NAME")]
    pub home: Option<Vec<String>>,
    /// Wall-time budget of one detour search, milliseconds (in a cell, where a motion off the
    /// path is not clear directly; default 500).
    #[arg(long, value_name = "MS", allow_negative_numbers = true)]
    pub detour_budget: Option<f64>,
}

impl EndsArgs {
    /// The ends, with names resolved in `cell`'s SRDF and angles in `units`.
    pub fn ends(&self, cell: &Cell, units: UnitArgs) -> Result<Ends> {
        let conf = |flag: &str, v: &Option<Vec<String>>| -> Result<Option<[f64; 6]>> {
            match v {
                None => Ok(None),
                Some(words) => {
                    let words: Vec<&str> = words.iter().map(String::as_str).collect();
                    Ok(Some(cell.configuration(flag, &words, |x| units.input(x))?))
                }
            }
        };
        for (flag, d) in [("--approach", self.approach), ("--retreat", self.retreat)] {
            if let Some(d) = d {
                if !(d.is_finite() && d > 0.0) {
                    bail!("{flag} must be a positive number of metres, got {d}");
                }
            }
        }
        Ok(Ends {
            start: conf("--start", &self.start)?,
            approach: self.approach,
            retreat: self.retreat,
            home: conf("--home", &self.home)?,
        })
    }

    /// The detour search's settings.
    pub fn detour(&self) -> Result<DetourSettings> {
        let d = DetourSettings::default();
        let Some(ms) = self.detour_budget else {
            return Ok(d);
        };
        if !(ms.is_finite() && ms > 0.0) {
            bail!("--detour-budget must be a positive number of milliseconds, got {ms}");
        }
        Ok(DetourSettings {
            budget_ms: Some(ms),
            ..d
        })
    }

    /// The budget in use, milliseconds.
    pub fn budget_ms(&self) -> f64 {
        self.detour_budget
            .or(DetourSettings::default().budget_ms)
            .unwrap_or(f64::INFINITY)
    }

    /// What `run` replaces in its scenario (checked when the scenario is loaded).
    pub fn overrides(&self) -> crate::report::scenario::EndsOverride {
        crate::report::scenario::EndsOverride {
            start: self.start.clone(),
            approach: self.approach,
            retreat: self.retreat,
            home: self.home.clone(),
            detour_budget: self.detour_budget,
        }
    }
}
