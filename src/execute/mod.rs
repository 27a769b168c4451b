//! Executing plans: the one layer between planning ([`crate::plan`]) and timed trajectories
//! ([`crate::trajectory`]) that the command line, the Python module and the report call.
//!
//! The data flow of the crate runs one way, and this layer is where a plan becomes motion:
//!
//! ```text
//!   robot + path -> availability -> plan::  (strategies, the exact planner, the timing model)
//!                                     |
//!                                     v
//!                   execute::execute(problem, settings) -> solution
//!                       1. plan      every source: a strategy under a criterion, or a given plan;
//!                                    the exact planner under the time criterion is the executed
//!                                    selection (selection: plan the contenders, execute each,
//!                                    keep per stretch the fastest verified one)
//!                       2. execute   each plan stretch by stretch (trajectory::stretches), taking
//!                                    the trajectories a selection already built for its choice
//!                                     |
//!                                     v
//!                   report / cli / python (tables, files, summaries)
//! ```
//!
//! The split follows Clarabel's: an [`ExecuteProblem`] (robot, path, availability, plan settings,
//! the [`Source`]s of the plans), [`ExecuteSettings`] (which plans to execute, the trajectory
//! settings, whether the time criterion's exact plan is the executed selection) and an
//! [`ExecuteSolution`] (per source an [`ExecutedPlan`]: the plan or why it could not be made, the
//! selection it came from, its executed stretches, phase timers). `Err` is for a malformed call
//! only; a strategy that cannot plan and a trajectory that cannot be built are recorded in the
//! solution.
//!
//! [`plan_path`] is the one call from [`crate::plan::PlanOptions`] to a plan, on top of [`execute`].
//!
//! # Example
//! ```
//! use ikpath::execute::{execute, ExecuteProblem, ExecuteSettings, Execution, Source};
//! use ikpath::{path::experiments::experiment, plan::{PlanOptions, StrategyKind}, robot::{LimitSet, Robot}};
//! let (robot, path) = (Robot::akb_irv1(), experiment(3, 100).unwrap());
//! let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
//! let (av, s) = (o.availability(&robot, &path).unwrap(), o.settings(&robot, &path).unwrap());
//! let sources = StrategyKind::ALL.iter().map(|&k| Source::strategy(k)).collect();
//! let problem = ExecuteProblem::new(&robot, LimitSet::Survey, Some(&path), &av, &s, sources);
//! let settings = ExecuteSettings { execution: Execution::Stretches, ..Default::default() };
//! for run in execute(&problem, &settings).unwrap().plans {
//!     let plan = run.plan.unwrap();
//!     let stretches = run.stretches.unwrap().unwrap();
//!     assert_eq!(stretches.len(), ikpath::trajectory::covered_stretches(&plan).len());
//! }
//! ```

mod pipeline;
pub(crate) mod selection;
mod strategies;

pub use pipeline::{
    execute, plan_path, ExecuteProblem, ExecuteSettings, ExecuteSolution, ExecutedPlan, Execution, Source,
};
pub use selection::{select, Executed, Selection, SelectionInput, SelectionReport, MODEL_OPTIMUM};
pub use strategies::strategy;
