//! Planning: choose one candidate per path point.
//!
//! The criterion and its settings ([`Criterion`], [`PlanSettings`], the joint step they measure,
//! [`JointStep`], and the path's sampling, [`Timing`]), the options of planning a path in one
//! call ([`PlanOptions`]), the strategy interface ([`Strategy`], [`plan()`], [`Problem`]), the
//! shared metrics ([`evaluate`]), the plan every strategy returns ([`Plan`]), the exact planner
//! ([`Exact`]) and its cost ([`Cost`]), the timing model of the time criterion ([`TimeModel`]),
//! the strategies by name ([`StrategyKind`]), the petgraph reference graph ([`LayeredGraph`]) and
//! plan comparison ([`compare()`]); in a cell, the exact planner's lazy edge checks against the
//! collision checker (the cell's checker in [`PlanSettings`]).
//!
//! Planning knows nothing of trajectories: the execute layer ([`crate::execute`]) plans a path in
//! one call (`plan_path`), executes plans, and makes the time criterion's executed selection.

pub(crate) mod clear;
pub(crate) mod compare;
pub(crate) mod cost;
mod dp;
pub(crate) mod exact;
pub(crate) mod graph;
pub(crate) mod joint_step;
mod kernel;
mod lanes;
pub(crate) mod metrics;
pub(crate) mod options;
pub(crate) mod registry;
pub(crate) mod result;
pub(crate) mod settings;
pub(crate) mod strategy;
pub(crate) mod time;
mod time_kernel;

pub use crate::timing::{continuity_bound, Timing};
pub use compare::{compare, Best, Comparison, ComparisonRow, Metric};
pub use cost::Cost;
pub use exact::Exact;
pub use graph::{LayeredGraph, Node};
pub use joint_step::JointStep;
pub use metrics::{evaluate, Block, Metrics, Switch};
pub use options::PlanOptions;
pub use registry::{StrategyKind, StrategyOptions};
pub use result::{Certificate, ExactStatus, MotionChecks, Plan, PlanPoint, StretchOptimum};
pub use settings::{Criterion, PlanSettings};
pub use strategy::{plan, Problem, Strategy};
pub use time::{StopCharges, TimeModel};
