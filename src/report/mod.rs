//! The experiment runner and the reproducible comparison report.
pub mod run;
pub mod scenario;
pub mod svg;
pub mod table;
