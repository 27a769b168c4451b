#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

// `baselines/` sits at the top level of the repository because the user fixed the layout; its
// strategies implement the library's `Strategy` trait, so they compile as a module of the library.
#[path = "../baselines/mod.rs"]
pub mod baselines;
pub mod builtin;
pub mod candidates;
pub mod error;
pub mod fsio;
pub mod kinematics;
pub mod limits;
pub mod path;
pub mod plan;
#[cfg(feature = "report")]
pub mod report;
pub mod robot;
pub mod ros;
pub mod smooth;
mod strict;
pub mod survey;
pub mod timing;
pub mod tol;
pub mod tool_axis;
pub mod trajectory;

pub use candidates::{Availability, Candidate, CandidateSet, Run};
pub use error::{Error, Result};
pub use kinematics::{fk, ik, Branch, IkSolution, IkSolutions, Pose};
pub use path::ToolPath;
pub use plan::{compare, plan, plan_path, Criterion, Plan, PlanOptions, PlanSettings, Problem, Strategy};
pub use robot::{Joints, LimitSet, Robot};
