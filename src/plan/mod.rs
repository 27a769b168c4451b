//! Planning: the strategy interface and metrics ([`strategy`]), the layered graph and the exact
//! planner ([`exact`]).

pub mod exact;
pub mod registry;
pub mod strategy;

pub use exact::Exact;
pub use strategy::{evaluate, plan, Block, Criterion, Metrics, Plan, PlanSettings, Problem, Strategy, Switch};
