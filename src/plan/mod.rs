//! Planning: the strategy interface and metrics ([`strategy`]), the layered graph ([`graph`]), the
//! exact planner ([`exact`]) and the strategies by name ([`registry`]).

pub mod exact;
pub mod graph;
pub mod registry;
pub mod strategy;

pub use exact::{Cost, Exact, ExactSolution, ExactStatus, StretchOptimum};
pub use graph::LayeredGraph;
pub use strategy::{evaluate, plan, Block, Criterion, Metrics, Plan, PlanSettings, Problem, Strategy, Switch};
