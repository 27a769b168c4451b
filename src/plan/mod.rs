//! Planning: the strategy interface and metrics ([`strategy`]), the layered graph ([`graph`]) and
//! the exact planner ([`exact`]).

pub mod exact;
pub mod graph;
pub mod strategy;

pub use exact::{Cost, Exact, ExactSolution, ExactStatus, StretchOptimum};
pub use graph::LayeredGraph;
pub use strategy::{evaluate, plan, Block, Criterion, Metrics, Plan, PlanSettings, Problem, Strategy, Switch};
