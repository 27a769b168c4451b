//! `--criterion time` on the command line: the model duration in the JSON, the certified optimum in
//! seconds, and clear one-line errors (exit code 2) where there is nothing to time.

#[path = "common/cli.rs"]
mod cli;
use cli::{ikpath, json, tmp};

const PLAN: [&str; 8] = [
    "plan",
    "--experiment",
    "3",
    "--points",
    "60",
    "--limits",
    "survey",
    "--json",
];

#[test]
fn the_time_plan_is_certified_in_seconds_and_never_slower() {
    let mut args = PLAN.to_vec();
    args.extend(["--criterion", "time"]);
    let t = json(&args);
    assert_eq!(t["criterion"], "time");
    let primary = t["certified_cost"]["primary"].as_f64().expect("seconds");
    let model = t["model_duration"].as_f64().expect("the preset has rates");
    assert!((primary - model).abs() <= 1e-9 * model.max(1.0), "{primary} vs {model}");
    for strategy in ["paper", "fixed", "nearest", "exact"] {
        for criterion in ["label", "reconfiguration", "time"] {
            let mut a = PLAN.to_vec();
            a.extend(["--strategy", strategy, "--criterion", criterion]);
            let v = json(&a);
            if v["feasible"] == true {
                let d = v["model_duration"].as_f64().expect("a model duration");
                assert!(
                    model <= d * (1.0 + 1e-12),
                    "{strategy}/{criterion}: {d} s < time plan {model} s"
                );
            }
        }
    }
}

#[test]
fn no_rates_in_the_robot_file_names_the_field() {
    let preset = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/akb-irv1.toml")).unwrap();
    let stripped: String = preset
        .lines()
        .filter(|l| !l.starts_with("max_acceleration") && !l.starts_with("max_jerk"))
        .map(|l| format!("{l}\n"))
        .collect();
    let f = tmp("no-acceleration.toml");
    std::fs::write(&f, stripped).unwrap();
    let mut args = PLAN.to_vec();
    args.extend(["--robot", f.to_str().unwrap(), "--criterion", "time"]);
    let (code, out, err) = ikpath(&args);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(
        err.contains("max_acceleration") && err.contains("--criterion time") && err.trim().lines().count() == 1,
        "{err}"
    );
    // The count criteria still plan with that robot.
    let mut args = PLAN.to_vec();
    args.extend(["--robot", f.to_str().unwrap()]);
    let v = json(&args);
    assert!(v["model_duration"].is_null());
}

#[test]
fn availability_tables_have_nothing_to_time() {
    let table5 = concat!(env!("CARGO_MANIFEST_DIR"), "/baselines/data/table5.json");
    let (code, _, err) = ikpath(&["plan", "--availability", table5, "--criterion", "time"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--criterion time") && err.contains("path"), "{err}");
}
