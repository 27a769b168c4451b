//! The experiment runner and the reproducible comparison report: scenario files ([`scenario`]),
//! running them ([`run`]), writing the report folder ([`mod@write`]): a one-screen summary, the
//! paper's tables beside ours, the details of every scenario and suite, and their figures; the plans
//! in seconds ([`time`]).
//!
//! `write.rs` drives the sections (`summary.rs`, `paper.rs`, `scenarios.rs`, `cells.rs`, `suites.rs` and the
//! parts they call); the sections take their helpers from below them: the folder being written
//! (`folder.rs`), text (`text.rs`), tables (`table.rs`), figures (`svg.rs`, `arm.rs`), never from
//! `write.rs`.
mod arm;
mod cells;
pub mod executed;
mod experiment_notes;
mod experiments;
mod facts;
mod folder;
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
mod text;
pub mod time;
mod viewer;
pub mod write;
