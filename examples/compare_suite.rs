//! Compare strategies on a suite: the exact planner against every baseline on seeded random
//! availability tables, counted as win / tie / loss.
//!
//! `cargo run --release --example compare_suite`. The suite is a scenario (the same TOML the
//! `experiments/` folder holds), given here inline: 20 random tables of 200 points, the paper's 4
//! configurations. The exact planner is optimal, so it never loses: a loss would be a bug.

use ikpath::report::Scenario;
use ikpath::report::{compare_suite, run_scenario, Outcome, RunSettings};

const SCENARIO: &str = r#"
name = "example-suite"
description = "20 random availability tables, 4 candidates"
candidates = "4"
criterion = "label"
strategies = ["paper", "exact", "fixed"]

[path]
random_availability = { seed = 42, count = 20, points = 200 }

[smoothing]
enabled = false
"#;

fn main() -> Result<(), ikpath::Error> {
    let scenario = Scenario::from_toml_str(SCENARIO, "example-suite.toml".as_ref())?;
    let result = run_scenario(&scenario, &RunSettings::default())?;
    let Outcome::Suite(suite) = &result.outcome else {
        unreachable!("a random_availability source is a suite")
    };
    println!("{} tables, {:.3} s", suite.entries.len(), suite.time_s);
    let mut losses = 0;
    for c in compare_suite(&suite.entries, scenario.criterion) {
        let saved: i64 = c.savings.iter().sum();
        println!(
            "exact vs {:<6} win {:>3}  tie {:>3}  loss {:>3}  not run {:>3}  switches saved {saved:>4}  extra uncovered (baseline) {}",
            c.baseline, c.wins, c.ties, c.losses, c.not_run, c.extra_uncovered
        );
        losses += c.losses;
    }
    assert_eq!(losses, 0, "the exact planner lost to a baseline: a bug");
    Ok(())
}
