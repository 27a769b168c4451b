//! Smooth a plan: time the exact plan of Experiment 1 (n = 20, survey limits, all 8 branches) and
//! replace each reconfiguration by a jerk-minimising joint move solved as a conic program.
//!
//! `cargo run --release --example smooth_plan`. Prints, per reconfiguration, the solver status and
//! the added duration, then the verified figures of the whole trajectory (the witness: every joint
//! inside its limits, velocities and accelerations within the robot's rates, the tool on the path at
//! every tracking sample, checked by FK on the final samples, not taken from the solver).

use ikpath::path::experiments;
use ikpath::smooth::{smooth_plan, SmoothSettings};
use ikpath::{plan_path, LimitSet, PlanOptions, Robot};

fn main() -> Result<(), ikpath::Error> {
    let robot = Robot::akb_irv1();
    let limits = LimitSet::Survey;
    let path = experiments::experiment(1, 20)?;

    // Plan with the reconfiguration criterion (the default): label switches and same-label joint
    // jumps both count; the continuity bound comes from the same timing the smoother uses.
    let smoothing = SmoothSettings::default();
    let options = PlanOptions {
        limits,
        timing: smoothing.timing,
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
        println!("the path has uncovered points: nothing to smooth");
        return Ok(());
    }

    let r = smooth_plan(&robot, limits, path.poses(), &exact, &smoothing)?;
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
