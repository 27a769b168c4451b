//! Planning: choose one candidate per path point.
//!
//! - the criterion and settings ([`settings`]) and the joint step they measure ([`joint_step`]), the
//!   options of planning a path in one call ([`options`]), the strategy interface ([`strategy`]),
//!   the shared metrics ([`metrics`]), the plan type every strategy returns ([`result`]), the exact
//!   planner ([`exact`]) and its cost ([`cost`]), the timing model of the time criterion
//!   ([`time`]), the strategies by name ([`registry`]), the petgraph reference graph ([`graph`])
//!   and plan comparison ([`compare()`]); in a cell, the exact planner's lazy edge checks against
//!   the collision checker ([`clear`]).
//!
//! Planning knows nothing of trajectories: the execute layer (`crate::execute`) plans a path in
//! one call (`plan_path`), executes plans, and makes the time criterion's executed selection.

pub mod clear;
pub mod compare;
pub mod cost;
mod dp;
pub mod exact;
pub mod graph;
pub mod joint_step;
mod kernel;
mod lanes;
pub mod metrics;
pub mod options;
pub mod registry;
pub mod result;
pub mod settings;
pub mod strategy;
pub mod time;
mod time_kernel;

pub use compare::{compare, Best, Comparison, ComparisonRow, Metric};
pub use cost::Cost;
pub use exact::Exact;
pub use graph::LayeredGraph;
pub use joint_step::JointStep;
pub use metrics::{evaluate, Block, Metrics, Switch};
pub use options::PlanOptions;
pub use registry::{StrategyKind, StrategyOptions};
pub use result::{Certificate, ExactStatus, MotionChecks, Plan, PlanPoint, StretchOptimum};
pub use settings::{Criterion, PlanSettings};
pub use strategy::{plan, Problem, Strategy};
pub use time::{StopCharges, TimeModel};
