#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

// `baselines/` sits at the top level of the repository because the user fixed the layout; its
// strategies implement the library's `Strategy` trait, so they compile as a module of the library.
#[path = "../baselines/mod.rs"]
pub mod baselines;
pub mod builtin;
pub mod candidates;
pub mod cell;
pub mod collision;
pub mod detour;
pub mod error;
pub mod execute;
pub mod fsio;
pub mod geometry;
pub mod kinematics;
pub mod limits;
pub mod motion_time;
pub mod moveit;
pub mod path;
pub mod plan;
mod pose;
#[cfg(feature = "report")]
pub mod report;
pub mod robot;
pub mod ros;
pub mod scene;
mod strict;
pub mod survey;
pub mod timing;
pub mod tol;
pub mod tool_axis;
pub mod trajectory;
pub mod viewer;

pub use candidates::{Availability, Candidate, CandidateSet, Run};
pub use error::{Error, Result};
pub use execute::plan_path;
pub use kinematics::{fk, ik, Branch, IkSolution, IkSolutions, Pose};
pub use path::ToolPath;
pub use plan::{compare, plan, Criterion, Plan, PlanOptions, PlanSettings, Problem, Strategy};
pub use robot::{Joints, LimitSet, Robot};
