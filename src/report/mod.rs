//! The experiment runner and the reproducible comparison report: scenario files ([`Scenario`]),
//! running them ([`run_scenario`]), the whole comparison into its report folder ([`reproduce()`]):
//! a one-screen summary, the paper's tables beside ours, the details of every scenario and suite,
//! and their figures. Suites as data: their seed ranges ([`SuiteSpec`]), shards and their merge
//! ([`run_part`], [`merge`]), their results as rows ([`suite_rows`]) and the results database
//! ([`db`]).
//!
//! `write.rs` drives the sections (`summary.rs`, `paper.rs`, `scenarios.rs`, `cells.rs`, `suites.rs` and the
//! parts they call); the sections take their helpers from below them: the folder being written
//! (`folder.rs`), text (`text.rs`), tables (`table.rs`), figures (`svg.rs`, `arm.rs`), never from
//! `write.rs`.
mod arm;
mod cells;
pub mod db;
pub(crate) mod executed;
mod experiment_notes;
mod experiments;
mod facts;
mod folder;
pub(crate) mod freedom;
mod paper;
// The command line's folder commands (run FILE, --shard, merge, --view) are used by `cli` alone.
#[cfg_attr(not(feature = "cli"), allow(dead_code, unused_imports))]
pub(crate) mod reproduce;
pub(crate) mod rows;
pub(crate) mod run;
pub(crate) mod scenario;
mod scenarios;
pub(crate) mod seeds;
// The command line's folder commands (run FILE, --shard, merge, --view) are used by `cli` alone.
#[cfg_attr(not(feature = "cli"), allow(dead_code, unused_imports))]
pub(crate) mod shard;
mod suites;
mod summary;
mod svg;
pub(crate) mod table;
mod text;
pub(crate) mod time;
// The command line's folder commands (run FILE, --shard, merge, --view) are used by `cli` alone.
#[cfg_attr(not(feature = "cli"), allow(dead_code, unused_imports))]
mod viewer;
pub(crate) mod write;

pub use reproduce::{reproduce, reproduce_with_progress, Progress, ReproduceSettings};
pub use rows::{rows, suite_rows, totals, RowTotals, SuiteRow};
pub use run::{
    compare_suite, primary_count, run_scenario, CellResult, Comparison, Outcome, RunSettings, ScenarioResult,
    SingleResult, SmoothOutcome, StrategyResult, SuiteEntry, SuitePath, SuiteResult,
};
pub use scenario::{EndsOverride, PathSource, Scenario, SmoothingSection};
pub use seeds::{run_range, scenario_text, SuiteSpec};
pub use shard::{merge, run_part, PartSettings, SuitePart};
pub use write::Environment;
