//! The values of the library's option enums on the command line: their names from the enum (its
//! `clap::ValueEnum`, the names of JSON and scenario files), their help texts written here for the
//! terminal, in plain words (the enums' own doc comments are written for rustdoc).

use clap::builder::{EnumValueParser, PossibleValue, TypedValueParser};
use clap::ValueEnum;

use crate::candidates::CandidateSet;
use crate::plan::Criterion;
use crate::plan::StrategyKind;
use crate::robot::LimitSet;

/// A value parser of the enum `T` that shows `help` beside each of its values.
pub struct Described<T> {
    help: fn(&T) -> &'static str,
}

impl<T> Clone for Described<T> {
    fn clone(&self) -> Self {
        Described { help: self.help }
    }
}

impl<T: ValueEnum + Clone + Send + Sync + 'static> TypedValueParser for Described<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<T, clap::Error> {
        EnumValueParser::<T>::new().parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(T::value_variants().iter().filter_map(move |v| {
            v.to_possible_value().map(|p| p.help((self.help)(v)))
        })))
    }
}

/// `--limits`.
pub fn limits() -> Described<LimitSet> {
    Described {
        help: |v| match v {
            LimitSet::None => "no joint limits: every joint is continuous",
            LimitSet::Survey => {
                "the paper's survey limits (its Section 3.2.1): q1, q4, q6 within (-pi, pi), |q2|, |q3|, |q5| <= 5pi/6"
            }
            LimitSet::Table1 => "the robot's own limits (for akb-irv1 the paper's Table 1; alias: robot)",
        },
    }
}

/// `--candidates`.
pub fn candidates() -> Described<CandidateSet> {
    Described {
        help: |v| match v {
            CandidateSet::Paper4 => "the paper's four arm configurations, wrist not flipped (labels 1-4)",
            CandidateSet::All8 => "all eight IK branches (1-4 and their wrist flips 1f-4f) with their 2pi copies",
        },
    }
}

/// `--criterion`.
pub fn criterion() -> Described<Criterion> {
    Described {
        help: |v| {
            match v {
            Criterion::Label => "label switches (the paper's configuration transitions)",
            Criterion::Reconfiguration => {
                "reconfigurations: label switches and joint jumps the velocity limits cannot make in one nominal time step (every motion that leaves the path)"
            }
            Criterion::Time => {
                "seconds: the plan's duration under the timing model (needs the robot's velocity and acceleration limits)"
            }
        }
        },
    }
}

/// `--strategy`.
pub fn strategy() -> Described<StrategyKind> {
    Described {
        help: |v| match v {
            StrategyKind::Paper => "the paper's pair-priority rule",
            StrategyKind::Exact => "the exact planner: provably minimises the criterion, then joint travel",
            StrategyKind::Fixed => "one label for the whole path (--fixed)",
            StrategyKind::Nearest => "greedy nearest in joint space, from --home",
        },
    }
}
