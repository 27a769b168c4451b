//! Execute a plan: the exact plan of Experiment 1 (n = 20, survey limits, all 8 branches) turned
//! into the trajectory a controller can run, sampled at 250 Hz.
//!
//! `cargo run --release --example smooth_plan`. Prints, per reconfiguration, how it is executed
//! (`Stop`: a rest-to-rest Ruckig motion; `Blend`: a verified faster window through it), then the
//! duration and the verified figures (the witness: every sample within every joint limit, by its
//! columns and by finite differences; the tool within the cap and on the path by FK; rest at both
//! ends; checked on the output samples, not taken from the pieces).

use ikpath::path::experiments;
use ikpath::trajectory::{self, Settings};
use ikpath::{
    execute::plan_path,
    plan::PlanOptions,
    robot::{LimitSet, Robot},
};

fn main() -> Result<(), ikpath::Error> {
    let robot = Robot::akb_irv1();
    let limits = LimitSet::Survey;
    let path = experiments::experiment(1, 20)?;

    // Plan with the reconfiguration criterion (the default): label switches and same-label joint
    // jumps both count.
    let options = PlanOptions {
        limits,
        ..PlanOptions::default()
    };
    let exact = plan_path(&robot, &path, &options)?;
    let cert = exact
        .certificate
        .as_ref()
        .expect("the exact planner certifies its plan");
    println!(
        "exact plan: status {:?}, {} reconfiguration(s), certified cost {}",
        cert.status,
        exact.metrics.reconfigurations.unwrap_or_default(),
        cert.cost.primary
    );
    if !exact.metrics.feasible {
        println!("the path has uncovered points: nothing to execute");
        return Ok(());
    }

    // The plan's own settings: its continuity bound decides which steps are reconfigurations.
    let plan_settings = options.settings(&robot, &path)?;
    let settings = Settings::default();
    let traj = trajectory::from_plan(&robot, limits, &path, &exact, &plan_settings, &settings)?;
    let s = traj.summary();
    for r in &s.reconfigurations {
        println!(
            "  reconfiguration at point {} ({} -> {}): {:?}, {:.3} s off the path (rest to rest: {:.3} s)",
            r.at,
            r.from,
            r.to,
            r.method,
            r.end - r.start,
            r.rest_to_rest_duration
        );
    }
    let v = &s.verified;
    println!(
        "{} samples at {} Hz: duration {:.3} s (stopping at every reconfiguration: {:.3} s)",
        s.samples, s.rate, s.duration, s.stop_duration
    );
    let worst = |r: &[f64; 6]| r.iter().copied().fold(0.0, f64::max);
    println!(
        "verified: ok {}; peak velocity {:.3}, acceleration {:.3}, jerk {:.3} of the limits; tool speed {:.4} m/s \
         (cap {}); tool deviation {:.2e} m, {:.2e} rad",
        v.ok,
        worst(&v.max_velocity_ratio),
        worst(&v.max_acceleration_ratio),
        v.max_jerk_ratio.as_ref().map_or(0.0, worst),
        v.max_tool_speed,
        s.speed,
        v.max_tool_position_deviation_m,
        v.max_tool_orientation_deviation_rad
    );
    for f in &v.failures {
        println!("  failed: {}: {}", f.check, f.message);
    }
    Ok(())
}
