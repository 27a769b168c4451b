//! Smooth a plan: time the exact plan of Experiment 1 (n = 20, survey limits, all 8 branches) and
//! replace each reconfiguration by a jerk-minimising joint move solved as a conic program.
//!
//! `cargo run --release --example smooth_plan`. Prints, per reconfiguration, the solver status and
//! the added duration, then the verified figures of the whole trajectory (the witness: every joint
//! inside its limits, velocities and accelerations within the robot's rates, the tool on the path at
//! every tracking sample, checked by FK on the final samples, not taken from the solver).

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::path::experiments;
use ikpath::plan::{Criterion, Exact, PlanSettings, Problem};
use ikpath::robot::{LimitSet, Robot};
use ikpath::smooth::{smooth_plan, SmoothSettings};

fn main() -> Result<(), ikpath::Error> {
    let robot = Robot::akb_irv1();
    let limits = LimitSet::Survey;
    let path = experiments::experiment(1, 20)?;
    let availability = Availability::compute(&robot, &path, limits, CandidateSet::All8)?;

    // Plan with the reconfiguration criterion: label switches and same-label joint jumps both count.
    let smoothing = SmoothSettings::default();
    let dt = smoothing.timing.time_step(&path)?;
    let settings = PlanSettings::for_robot(&robot, limits, Criterion::Reconfiguration, Some(dt))?;
    let exact = Exact::default().solve(&Problem {
        availability: &availability,
        settings: &settings,
    })?;
    println!(
        "exact plan: status {:?}, {} reconfiguration(s), certified cost {}",
        exact.status,
        exact.plan.metrics.reconfigurations.unwrap_or_default(),
        exact.cost.primary
    );
    if !exact.plan.metrics.feasible {
        println!("the path has uncovered points: nothing to smooth");
        return Ok(());
    }

    let r = smooth_plan(&robot, limits, path.poses(), &exact.plan, &availability, &smoothing)?;
    let s = &r.summary;
    for (k, sw) in s.switches.iter().enumerate() {
        println!(
            "  reconfiguration {}: solver {:?} after {} iteration(s)",
            k + 1,
            sw.status,
            sw.iterations
        );
    }
    let v = &s.verified;
    println!(
        "{} samples at h = {:.4} s: duration {:.3} s (nominal {:.3} s); all solved {}",
        s.samples, s.h, s.duration, s.nominal_duration, s.all_solved
    );
    println!(
        "verified: limits ok {} (position {}, velocity {}, acceleration {}, tool {}); tool deviation {:.2e} m, {:.2e} rad",
        v.limits_ok,
        v.position_ok,
        v.velocity_ok,
        v.acceleration_ok,
        v.tool_deviation_ok,
        v.max_tool_position_deviation_m,
        v.max_tool_orientation_deviation_rad
    );
    Ok(())
}
