//! `--tool-axis-free STEP_DEG` (and `--tool-axis-range MIN_DEG MAX_DEG`) on the command line: the
//! availability and plan subcommands take it, the freedom never plans worse than the fixed
//! orientation, a path file's `tool_axis_free` field is honoured, and bad values are one-line errors
//! naming the flag with exit code 2.

use serde_json::Value;

#[path = "common/cli.rs"]
mod cli;
use cli::{ikpath, json};

const EXP4: [&str; 10] = [
    "--experiment",
    "4",
    "--points",
    "300",
    "--limits",
    "survey",
    "--candidates",
    "8",
    "--criterion",
    "reconfiguration",
];

fn args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec!["plan", "--strategy", "exact", "--json"];
    v.extend_from_slice(&EXP4);
    v.extend_from_slice(extra);
    v
}

#[test]
fn plan_with_the_free_axis_is_never_worse() {
    let fixed = json(&args(&[]));
    let free = json(&args(&["--tool-axis-free", "10"]));
    let partial = json(&args(&["--tool-axis-free", "15", "--tool-axis-range", "-45", "45"]));
    for v in [&fixed, &free, &partial] {
        assert_eq!(v["feasible"], fixed["feasible"]);
    }
    let r = |v: &Value| v["reconfigurations"].as_u64().unwrap();
    assert!(
        r(&free) <= r(&partial) && r(&partial) <= r(&fixed),
        "{} {} {}",
        r(&free),
        r(&partial),
        r(&fixed)
    );
    assert!(
        r(&free) < r(&fixed),
        "on Experiment 4 the freedom removes a reconfiguration"
    );
}

#[test]
fn availability_reports_the_free_axis() {
    let mut a = vec!["availability", "--json"];
    a.extend_from_slice(&EXP4[..8]);
    let fixed = json(&a);
    assert!(fixed.get("tool_axis_free").is_none());
    a.extend_from_slice(&["--tool-axis-free", "30"]);
    let free = json(&a);
    assert_eq!(free["tool_axis_free"]["step_deg"], 30.0);
    // A label available somewhere at the fixed orientation is available there with the freedom.
    let fixed_runs = fixed["runs"].as_object().unwrap();
    for (label, runs) in fixed_runs {
        for run in runs.as_array().unwrap() {
            let (first, last) = (run[0].as_u64().unwrap(), run[1].as_u64().unwrap());
            let covered = free["runs"][label]
                .as_array()
                .unwrap()
                .iter()
                .any(|r| r[0].as_u64().unwrap() <= first && last <= r[1].as_u64().unwrap());
            assert!(covered, "label {label} run {first}-{last}");
        }
    }
}

#[test]
fn a_path_file_declares_the_free_axis() {
    let dir = std::env::temp_dir().join(format!("ikpath-cli-free-axis-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("exp4.json");
    let p = ikpath::path::experiments::experiment(4, 300)
        .unwrap()
        .with_tool_axis(Some(ikpath::path::ToolAxis {
            step_deg: 10.0,
            range_deg: None,
        }))
        .unwrap();
    ikpath::path::io::write(&p, &file).unwrap();
    let from_file = json(&[
        "plan",
        "--strategy",
        "exact",
        "--json",
        "--path",
        file.to_str().unwrap(),
        "--limits",
        "survey",
        "--candidates",
        "8",
        "--criterion",
        "reconfiguration",
    ]);
    let from_flag = json(&args(&["--tool-axis-free", "10"]));
    assert_eq!(from_file["reconfigurations"], from_flag["reconfigurations"]);
    assert_eq!(from_file["blocks"], from_flag["blocks"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_tool_axis_flags_name_the_flag() {
    for (extra, flag) in [
        (vec!["--tool-axis-free", "0"], "--tool-axis-free"),
        (vec!["--tool-axis-free", "-5"], "--tool-axis-free"),
        (vec!["--tool-axis-free", "nan"], "--tool-axis-free"),
        (
            vec!["--tool-axis-free", "10", "--tool-axis-range", "50", "-50"],
            "--tool-axis-range",
        ),
        (
            vec!["--tool-axis-free", "100", "--tool-axis-range", "10", "40"],
            "--tool-axis-range",
        ),
        (vec!["--tool-axis-range", "-45", "45"], "--tool-axis-free"),
    ] {
        let (code, out, err) = ikpath(&args(&extra));
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(out.is_empty());
        assert!(err.contains(flag), "{extra:?}: {err}");
    }
    let table5 = concat!(env!("CARGO_MANIFEST_DIR"), "/baselines/data/table5.json");
    let (code, _, err) = ikpath(&[
        "plan",
        "--availability",
        table5,
        "--strategy",
        "paper",
        "--tool-axis-free",
        "10",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--tool-axis-free") && err.trim().lines().count() == 1,
        "{err}"
    );
}
