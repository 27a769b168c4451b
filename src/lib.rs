#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod candidates;
pub mod error;
pub mod kinematics;
pub mod path;
pub mod plan;
pub mod report;
pub mod robot;
pub mod timing;
pub mod tol;

pub use candidates::{Availability, Candidate, CandidateSet, Run};
pub use error::{Error, Result};
pub use kinematics::{fk, ik, Branch, IkSolution, IkSolutions, Pose};
pub use path::Path;
pub use plan::{plan, Criterion, Plan, PlanSettings, Problem, Strategy};
pub use robot::{Joints, LimitSet, Robot};
