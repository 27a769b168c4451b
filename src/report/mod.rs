//! The experiment runner and the reproducible comparison report: scenario files ([`scenario`]),
//! running them ([`run`]), writing the report folder ([`mod@write`]): a one-screen summary, the
//! paper's tables beside ours, the details of every scenario and suite, and their figures; the plans
//! in seconds ([`time`]).
mod arm;
pub mod executed;
mod experiment_notes;
mod facts;
pub mod freedom;
mod paper;
pub mod reproduce;
pub mod run;
pub mod scenario;
mod scenarios;
mod suites;
mod summary;
mod svg;
pub(crate) mod table;
pub mod time;
pub mod write;
