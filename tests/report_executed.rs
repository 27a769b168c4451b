//! The report's executed durations: a random suite run with smoothing records, per strategy and
//! path, the duration of the plan's trajectory, and that number is the trajectory's own (built here
//! a second way, through the public planning and trajectory API).

use ikpath::candidates::Availability;
use ikpath::execute::strategy;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::plan::StrategyOptions;
use ikpath::plan::{plan, PlanSettings, Problem};
use ikpath::report::Scenario;
use ikpath::report::{run_scenario, Outcome, RunSettings};
use ikpath::trajectory;

const SUITE: &str = r#"
name = "executed-suite"
description = "three short random paths, survey limits, 8 candidates"
limits = "survey"
candidates = "8"

[path]
random = { seed = 4000, count = 3, quick_count = 3, points = 30 }

[smoothing]
enabled = true
"#;

#[test]
fn suite_entries_carry_each_plans_executed_duration() {
    let scenario = Scenario::from_toml_str(SUITE, "executed.toml".as_ref()).unwrap();
    let settings = RunSettings::default();
    let r = run_scenario(&scenario, &settings).unwrap();
    let Outcome::Suite(suite) = r.outcome else {
        panic!("a random suite")
    };
    assert_eq!(suite.entries.len(), 3);
    let mut executed = 0;
    for e in &suite.entries {
        assert_eq!(e.executed.len(), scenario.strategies.len());
        let path = random_path(
            &scenario.robot,
            &RandomPathSettings {
                seed: e.seed,
                points: 30,
                ..RandomPathSettings::default()
            },
        )
        .unwrap();
        let av = Availability::compute(&scenario.robot, &path, scenario.limits, scenario.candidates).unwrap();
        let dt = scenario.time_step(&path).unwrap();
        let ps = PlanSettings::for_robot(&scenario.robot, scenario.limits, scenario.criterion, Some(dt)).unwrap();
        for (k, kind) in scenario.strategies.iter().enumerate() {
            let Ok(p) = plan(&*strategy(*kind, &StrategyOptions::default()), &Problem::new(&av, &ps)) else {
                assert!(e.executed[k].is_none(), "seed {}: {kind:?} did not plan", e.seed);
                continue;
            };
            if !p.metrics.feasible || p.points().iter().any(|x| x.is_some_and(|x| x.joints.is_none())) {
                continue; // stretches timed one by one; the whole-path check below needs coverage
            }
            let mut ts = settings.trajectory.clone();
            ts.speed = scenario.timing.tool_speed;
            let traj = trajectory::from_plan(&scenario.robot, scenario.limits, &path, &p, &ps, &ts).unwrap();
            let x = e.executed[k].unwrap_or_else(|| panic!("seed {}: {kind:?} has no executed duration", e.seed));
            assert!(x.duration > 0.0);
            assert_eq!(x.duration, traj.duration(), "seed {}: {kind:?}", e.seed);
            assert_eq!(x.verified, traj.summary().verified.ok, "seed {}: {kind:?}", e.seed);
            executed += 1;
        }
    }
    assert!(executed >= 3, "only {executed} plans executed");
}

#[test]
fn suites_without_smoothing_record_no_executed_duration() {
    let text = SUITE.replace("enabled = true", "enabled = false");
    let scenario = Scenario::from_toml_str(&text, "executed.toml".as_ref()).unwrap();
    let r = run_scenario(&scenario, &RunSettings::default()).unwrap();
    let Outcome::Suite(suite) = r.outcome else {
        panic!("a random suite")
    };
    assert!(suite.entries.iter().all(|e| e.executed.iter().all(Option::is_none)));
}
