#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod error;
pub mod kinematics;
pub mod robot;
pub mod tol;

pub use error::{Error, Result};
pub use kinematics::{fk, ik, Branch, IkSolution, IkSolutions, Pose};
pub use robot::{Joints, LimitSet, Robot};
