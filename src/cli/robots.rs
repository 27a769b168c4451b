//! `ikpath robots`: the built-in robots, with where their numbers come from.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;

use crate::robot::preset_info;

use super::output::{outln, print_json};

/// Arguments of `ikpath robots`.
#[derive(Debug, Args)]
pub struct RobotsArgs {
    /// Print one JSON document (an array of presets) instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn robots(a: RobotsArgs) -> Result<ExitCode> {
    let all = preset_info();
    if a.json {
        print_json(&all)?;
        return Ok(ExitCode::SUCCESS);
    }
    let yes_no = |assumed: bool| if assumed { "assumed" } else { "sourced" };
    outln!(
        "{:<20} {:<8} {:<28} {:>7}  {:<8} {:<8} {:<8} {:<8}  geometry source",
        "name",
        "maker",
        "model",
        "b (m)",
        "limits",
        "velocity",
        "accel",
        "jerk"
    );
    for p in &all {
        outln!(
            "{:<20} {:<8} {:<28} {:>7.3}  {:<8} {:<8} {:<8} {:<8}  {}",
            p.name,
            p.maker.as_deref().unwrap_or("-"),
            p.model.as_deref().unwrap_or("-"),
            p.b,
            yes_no(p.limits_assumed),
            yes_no(p.velocity_assumed),
            yes_no(p.acceleration_assumed),
            yes_no(p.jerk_assumed),
            p.source
        );
    }
    outln!();
    outln!(
        "{} robots; use one with --robot NAME. Each value's source is named in robots/presets/NAME.toml;",
        all.len()
    );
    outln!("'assumed' values follow a stated rule (see the file), not a datasheet. --robot also reads");
    outln!("a robot TOML, a ROS-Industrial opw_kinematics YAML (.yaml) or a URDF (.urdf).");
    Ok(ExitCode::SUCCESS)
}
