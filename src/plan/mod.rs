//! Planning: choose one candidate per path point.
//!
//! - [`plan_path`] with [`PlanOptions`]: robot + path -> [`Plan`] in one call;
//! - the pieces it is made of: the criterion and settings ([`settings`]), the strategy interface
//!   ([`strategy`]), the shared metrics ([`metrics`]), the plan type every strategy returns
//!   ([`result`]), the exact planner ([`exact`]) and its cost ([`cost`]), the timing model of the
//!   time criterion ([`time`]), the strategies by name
//!   ([`registry`]), the petgraph reference graph ([`graph`]) and plan comparison ([`compare()`]).

pub mod compare;
pub mod cost;
pub mod exact;
pub mod graph;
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
pub use metrics::{evaluate, Block, Metrics, Switch};
pub use options::{plan_path, PlanOptions};
pub use registry::{StrategyKind, StrategyOptions};
pub use result::{Certificate, ExactStatus, Plan, PlanPoint, StretchOptimum};
pub use settings::{Criterion, PlanSettings};
pub use strategy::{plan, Problem, Strategy};
pub use time::{StopCharges, TimeModel};
