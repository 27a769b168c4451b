//! The experiment runner and the reproducible comparison report: scenario files ([`scenario`]),
//! running them ([`run`]), writing the report folder ([`mod@write`]): a one-screen summary, the
//! paper's tables beside ours, the details of every scenario and suite, and their figures; the plans
//! in seconds ([`time`]). Suites as data: their seed ranges ([`seeds`]), shards and their merge
//! ([`shard`]), their results as rows ([`rows`]) and the results database ([`db`]).
//!
//! `write.rs` drives the sections (`summary.rs`, `paper.rs`, `scenarios.rs`, `cells.rs`, `suites.rs` and the
//! parts they call); the sections take their helpers from below them: the folder being written
//! (`folder.rs`), text (`text.rs`), tables (`table.rs`), figures (`svg.rs`, `arm.rs`), never from
//! `write.rs`.
mod arm;
mod cells;
pub mod db;
pub mod executed;
mod experiment_notes;
mod experiments;
mod facts;
mod folder;
pub mod freedom;
mod paper;
pub mod reproduce;
pub mod rows;
pub mod run;
pub mod scenario;
mod scenarios;
pub mod seeds;
pub mod shard;
mod suites;
mod summary;
mod svg;
pub(crate) mod table;
mod text;
pub mod time;
mod viewer;
pub mod write;
