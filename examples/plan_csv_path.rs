//! Plan a path read from a CSV file, with the exact planner and the paper's rule.
//!
//! `cargo run --example plan_csv_path [FILE.csv]`. Writes the paper's Experiment 1 at 50 points as
//! CSV (`x,y,z,roll,pitch,yaw`, metres and radians) to FILE (default: a file in the temporary folder), reads it
//! back as a user's file would be read, computes availability under the survey limits and plans it
//! with `exact` and `paper`. The witness: the exact plan's certified optimal cost (the dynamic
//! programme's value) equals its measured switch count, and is never above the paper rule's.

use ikpath::baselines::Paper;
use ikpath::candidates::{Availability, CandidateSet};
use ikpath::path::{experiments, io};
use ikpath::plan::{plan, Criterion, Exact, PlanSettings, Problem};
use ikpath::robot::{LimitSet, Robot};
use ikpath::timing::Timing;

fn main() -> Result<(), ikpath::Error> {
    let file = match std::env::args().nth(1) {
        Some(f) => std::path::PathBuf::from(f),
        None => std::env::temp_dir().join(format!("ikpath-example-path-{}.csv", std::process::id())),
    };
    // 1. A CSV path file (here written by ikpath itself; any file in this format works).
    io::write(&experiments::experiment(1, 50)?, &file)?;
    let path = io::read(&file)?;
    println!("read {} points from {}", path.len(), file.display());

    // 2. Availability of the paper's four configurations at every point, survey limits.
    let robot = Robot::akb_irv1();
    let limits = LimitSet::Survey;
    let availability = Availability::compute(&robot, &path, limits, CandidateSet::Paper4)?;
    println!("uncovered runs: {:?}", availability.uncovered());

    // 3. Plan settings from the robot: continuity bound from velocity limits x the time step.
    let dt = Timing::default().time_step(&path)?;
    let settings = PlanSettings::for_robot(&robot, limits, Criterion::Label, Some(dt))?;
    let problem = Problem {
        availability: &availability,
        settings: &settings,
    };

    // 4. The exact planner (with its optimality certificate) and the paper's pair-priority rule.
    let exact = Exact::default().solve(&problem)?;
    let paper = plan(&Paper::default(), &problem)?;
    for p in [&exact.plan, &paper] {
        let blocks: Vec<String> = p
            .metrics
            .blocks
            .iter()
            .map(|b| format!("{}:{}-{}", b.label.label(), b.first, b.last))
            .collect();
        println!(
            "{:<6} feasible {:<5} label switches {}  blocks {}",
            p.strategy,
            p.metrics.feasible,
            p.metrics.label_switches,
            blocks.join(" ")
        );
    }
    println!(
        "exact status {:?}, certified optimal cost: {} switches, joint travel {:.4} rad",
        exact.status, exact.cost.primary, exact.cost.secondary
    );
    assert_eq!(exact.cost.primary as usize, exact.plan.metrics.label_switches);
    assert!(exact.plan.metrics.label_switches <= paper.metrics.label_switches);
    Ok(())
}
