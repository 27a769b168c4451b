//! The strategies by name: one enum that the command line and serde understand (built by
//! `crate::execute::strategy`, above the baselines), so that new strategies slot in and every report
//! compares all of them.

use serde::{Deserialize, Serialize};

use crate::kinematics::Branch;
use crate::robot::Joints;

/// A strategy name, as on the command line (`--strategy`) and in JSON: [`crate::baselines::Paper`],
/// [`crate::plan::Exact`], [`crate::baselines::Fixed`], [`crate::baselines::Nearest`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum StrategyKind {
    /// The paper's pair-priority rule.
    Paper,
    /// The exact planner, provably optimal.
    Exact,
    /// One configuration for the whole path.
    Fixed,
    /// Greedy nearest in joint space.
    Nearest,
}

/// Options of the strategies that take any. Plain data with `Default`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StrategyOptions {
    /// The label of [`crate::baselines::Fixed`] (default configuration 1).
    pub fixed: Branch,
    /// The home joint vector of [`crate::baselines::Nearest`], radians (default zeros).
    pub home: Joints,
}

impl Default for StrategyOptions {
    fn default() -> Self {
        StrategyOptions {
            fixed: Branch::PAPER[0],
            home: [0.0; 6],
        }
    }
}

impl StrategyKind {
    /// All strategies, in report order.
    pub const ALL: [StrategyKind; 4] = [
        StrategyKind::Paper,
        StrategyKind::Exact,
        StrategyKind::Fixed,
        StrategyKind::Nearest,
    ];

    /// The name (`paper`, `exact`, `fixed`, `nearest`).
    pub fn name(self) -> &'static str {
        match self {
            StrategyKind::Paper => "paper",
            StrategyKind::Exact => "exact",
            StrategyKind::Fixed => "fixed",
            StrategyKind::Nearest => "nearest",
        }
    }
}

impl std::fmt::Display for StrategyKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
