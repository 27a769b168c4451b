//! Plan a path read from a CSV file, with the exact planner and the paper's rule, and compare them.
//!
//! `cargo run --example plan_csv_path [FILE.csv]`. Writes the paper's Experiment 1 at 50 points as
//! CSV (`x,y,z,roll,pitch,yaw`, metres and radians) to FILE (default: a file in the temporary
//! folder), reads it back as a user's file would be read, and plans it in one call per strategy
//! (survey limits, the paper's four configurations, label switches). The witness: the exact plan's
//! certified optimal cost (the dynamic programme's value) equals its measured switch count, is never
//! above the paper rule's, and FK of every planned joint vector reproduces its path pose.

use ikpath::path::{experiments, io};
use ikpath::plan::StrategyKind;
use ikpath::{
    candidates::CandidateSet,
    execute::plan_path,
    kinematics::fk,
    plan::{compare, Criterion, PlanOptions},
    robot::{LimitSet, Robot},
};

fn main() -> Result<(), ikpath::Error> {
    let file = match std::env::args().nth(1) {
        Some(f) => std::path::PathBuf::from(f),
        None => std::env::temp_dir().join(format!("ikpath-example-path-{}.csv", std::process::id())),
    };
    // 1. A CSV path file (here written by ikpath itself; any file in this format works).
    io::write(&experiments::experiment(1, 50)?, &file)?;
    let path = io::read(&file)?;
    println!("read {} points from {}", path.len(), file.display());

    // 2. One call per strategy: availability, settings and the plan.
    let robot = Robot::akb_irv1();
    let options = PlanOptions {
        limits: LimitSet::Survey,
        candidates: CandidateSet::Paper4,
        criterion: Criterion::Label,
        ..PlanOptions::default()
    };
    let exact = plan_path(&robot, &path, &options)?;
    let paper = plan_path(
        &robot,
        &path,
        &PlanOptions {
            strategy: StrategyKind::Paper,
            ..options.clone()
        },
    )?;

    // 3. Per point: label and joints; per plan: blocks; and the comparison table.
    for p in [&exact, &paper] {
        let blocks: Vec<String> = p
            .metrics
            .blocks
            .iter()
            .map(|b| format!("{}:{}-{}", b.label, b.first, b.last))
            .collect();
        println!("{:<6} blocks {}", p.strategy, blocks.join(" "));
    }
    println!("{}", compare(&[exact.clone(), paper.clone()]));
    let mut worst = 0.0f64;
    for i in 0..exact.len() {
        if let (Some(q), Some(pose)) = (exact.joints(i), exact.pose(i, &path)) {
            worst = worst.max(fk(&robot, &q)?.distance(&pose).0);
        }
    }
    let cert = exact
        .certificate
        .as_ref()
        .expect("the exact planner certifies its plan");
    println!(
        "exact status {:?}, certified optimal cost: {} switches, joint travel {:.4} rad; worst FK residual {worst:.1e} m",
        cert.status, cert.cost.primary, cert.cost.secondary
    );
    assert_eq!(cert.cost.primary as usize, exact.metrics.label_switches);
    assert!(exact.metrics.label_switches <= paper.metrics.label_switches);
    assert!(worst < ikpath::tol::FK_POSITION);
    Ok(())
}
