//! Execute a plan: the exact plan of Experiment 1 (n = 20, survey limits, all 8 branches) turned
//! into the trajectory a controller can run, sampled at 250 Hz.
//!
//! `cargo run --release --example smooth_plan`. Prints, per reconfiguration, how it is executed
//! (`stop`: a rest-to-rest Ruckig motion; `blend`: a verified faster window through it), then the
//! duration and the verified figures (the witness: every sample within every joint limit, by its
//! columns and by finite differences; the tool within the cap and on the path by FK; rest at both
//! ends; checked on the output samples, not taken from the pieces).

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::path::experiments;
use ikpath::plan::{Criterion, Exact, PlanSettings, Problem};
use ikpath::robot::{LimitSet, Robot};
use ikpath::timing::Timing;
use ikpath::trajectory::{self, Settings};

fn main() -> Result<(), ikpath::Error> {
    let robot = Robot::akb_irv1();
    let limits = LimitSet::Survey;
    let path = experiments::experiment(1, 20)?;
    let availability = Availability::compute(&robot, &path, limits, CandidateSet::All8)?;

    // Plan with the reconfiguration criterion: label switches and same-label joint jumps both count.
    let dt = Timing::default().time_step(&path)?;
    let plan_settings = PlanSettings::for_robot(&robot, limits, Criterion::Reconfiguration, Some(dt))?;
    let exact = Exact::default().solve(&Problem {
        availability: &availability,
        settings: &plan_settings,
    })?;
    println!(
        "exact plan: status {:?}, {} reconfiguration(s), certified cost {}",
        exact.status,
        exact.plan.metrics.reconfigurations.unwrap_or_default(),
        exact.cost.primary
    );
    if !exact.plan.metrics.feasible {
        println!("the path has uncovered points: nothing to execute");
        return Ok(());
    }

    let settings = Settings::default();
    let traj = trajectory::from_plan(
        &robot,
        limits,
        &path,
        &exact.plan,
        &availability,
        &plan_settings,
        &settings,
    )?;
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
