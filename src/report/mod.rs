//! The experiment runner and the reproducible comparison report: scenario files ([`scenario`]),
//! running them ([`run`]), writing the report folder ([`mod@write`]), its tables and figures
//! ([`svg`]); what the free tool axis saves ([`freedom`]) and the plans in seconds ([`time`]).
pub mod freedom;
pub mod reproduce;
pub mod run;
pub mod scenario;
pub mod svg;
pub(crate) mod table;
pub mod time;
pub mod write;
