//! The `ikpath` command line (feature `cli`): clap definitions and dispatch, each subcommand's
//! handler in its own file. The binary `src/main.rs` only calls [`main`].

use std::process::ExitCode;

use anyhow::Result;
use clap::{Parser, Subcommand};

mod cell;
mod ends;
mod kin;
mod merge;
mod output;
mod plan;
mod report;
mod robots;
mod selection;
mod smooth;
mod survey;
mod units;
mod values;
mod view;

/// ikpath: optimal IK configuration selection along Cartesian paths for 6-axis arms.
#[derive(Debug, Parser)]
#[command(name = "ikpath", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Forward kinematics: tool pose at a joint vector (radians).
    Fk(kin::FkArgs),
    /// Inverse kinematics: all eight labelled branches at a pose (metres, radians).
    Ik(kin::IkArgs),
    /// Availability of every candidate along a path: runs per label, uncovered runs.
    Availability(plan::AvailabilityArgs),
    /// Choose a candidate per path point (the exact planner by default) and report the plan's metrics.
    Plan(plan::PlanArgs),
    /// Plan and execute a path: a time-optimal, jerk-limited joint trajectory, verified on every sample, as CSV or a ROS JointTrajectory.
    Smooth(smooth::SmoothArgs),
    /// Workspace surveys (the paper's Tables 3 and 4): per grid point, which branches are available.
    Survey(survey::SurveyArgs),
    /// The whole comparison: every built-in scenario (or --experiments DIR), the surveys, the report in report/.
    Reproduce(report::ReproduceArgs),
    /// Run one scenario (a file or a built-in name) into a report folder.
    Run(report::RunArgs),
    /// Merge the shard folders of one suite (ikpath run --shard K/N) into the whole suite's report.
    Merge(merge::MergeArgs),
    /// The built-in robots (presets): name, maker, model, and whether limits and rates are sourced or assumed.
    Robots(robots::RobotsArgs),
}

/// Runs the command line of this process: parses `std::env::args`, runs the subcommand and
/// prints its output; an error is one line on stderr, at most `tol::MAX_MESSAGE_CHARS`
/// characters whatever the input held, with exit code 2. A reader of stdout that went away
/// (`ikpath ... | head`) is not a failure.
///
/// # Errors
/// None returned: every error becomes its message and exit code (2 for bad input, 3 for a
/// trajectory written that fails a check).
///
/// # Example
/// ```no_run
/// fn main() -> std::process::ExitCode {
///     ikpath::cli::main()
/// }
/// ```
pub fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(e) if output::is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            let message = format!("{e:#}");
            eprintln!(
                "ikpath: error: {}",
                crate::tol::clip(&message, crate::tol::MAX_MESSAGE_CHARS - "ikpath: error: ".len())
            );
            ExitCode::from(2)
        }
    }
}

/// Parses the command line and runs the subcommand.
fn run() -> Result<ExitCode> {
    let cli = Cli::parse();
    match cli.command {
        Command::Fk(a) => kin::fk(a),
        Command::Ik(a) => kin::ik(a),
        Command::Availability(a) => plan::availability(a),
        Command::Plan(a) => plan::plan(a),
        Command::Smooth(a) => smooth::smooth(a),
        Command::Survey(a) => survey::run(a),
        Command::Reproduce(a) => report::reproduce(a),
        Command::Run(a) => report::run(a),
        Command::Merge(a) => merge::merge(a),
        Command::Robots(a) => robots::robots(a),
    }
}
