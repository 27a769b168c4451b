//! The binary's stdout handling: a reader that goes away (`ikpath ... | head -1`) is a clean exit,
//! not a "failed printing to stdout" panic; negative and non-finite numbers on the command line
//! (`-inf`, `-1e-3`) are values, not flags.

use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_ikpath");

/// Runs `ikpath args` with stdout a pipe whose read end is closed at once, so every write fails
/// with EPIPE (Rust ignores SIGPIPE, so `println!` would panic). Returns (exit code, stderr).
fn with_closed_stdout(args: &[&str]) -> (Option<i32>, String) {
    let mut child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn a_closed_stdout_is_a_clean_exit_for_every_printing_path() {
    let cases: &[&[&str]] = &[
        &["ik", "--pose", "0.5", "0", "0.6", "0", "0", "1", "--json"],
        &["ik", "--pose", "0.5", "0", "0.6", "0", "0", "1"],
        &["fk", "--joints", "0", "0.1", "0", "0", "0.5", "0", "--json"],
        &["fk", "--joints", "0", "0.1", "0", "0", "0.5", "0"],
        &[
            "availability",
            "--experiment",
            "1",
            "--points",
            "20",
            "--limits",
            "survey",
            "--json",
        ],
        &[
            "availability",
            "--experiment",
            "1",
            "--points",
            "20",
            "--limits",
            "survey",
        ],
        &[
            "plan",
            "--experiment",
            "1",
            "--points",
            "20",
            "--limits",
            "survey",
            "--strategy",
            "exact",
            "--json",
        ],
        &[
            "plan",
            "--experiment",
            "1",
            "--points",
            "20",
            "--limits",
            "survey",
            "--strategy",
            "paper",
        ],
    ];
    for args in cases {
        let (code, stderr) = with_closed_stdout(args);
        assert!(!stderr.contains("panicked"), "ikpath {}: {stderr}", args.join(" "));
        assert_eq!(code, Some(0), "ikpath {}: {stderr}", args.join(" "));
        assert!(stderr.is_empty(), "ikpath {}: {stderr}", args.join(" "));
    }
}

/// Runs `ikpath args`; returns (exit code, stdout, stderr).
fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(BIN).args(args).output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn minus_inf_is_a_value_and_rejected_as_not_finite() {
    let (code, stdout, stderr) = run(&["ik", "--pose", "0.5", "0", "0.6", "0", "0", "-inf", "--json"]);
    assert_eq!(code, Some(2));
    assert!(stdout.is_empty());
    assert_eq!(stderr, "ikpath: error: pose.rpy[2] is not finite (-inf)\n");
    let (code, _, stderr) = run(&["fk", "--joints", "-inf", "0", "0", "0", "0", "0"]);
    assert_eq!(code, Some(2));
    assert_eq!(stderr, "ikpath: error: joints[0] is not finite (-inf)\n");
    let (code, _, stderr) = run(&["ik", "--pose", "0.5", "-NaN", "0.6", "0", "0", "0"]);
    assert_eq!(code, Some(2));
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("ikpath: error: pose.position[1] is not finite"),
        "{stderr}"
    );
}

/// Negative numbers in every position still parse, and the flag after six values is a flag.
#[test]
fn negative_values_parse_and_the_next_flag_is_a_flag() {
    let (code, stdout, stderr) = run(&["fk", "--joints", "-0.1", "-1e-3", "-0", "-1", "-0.5", "-3", "--json"]);
    assert_eq!(code, Some(0), "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    // The pose FK printed (some of its coordinates are negative), fed back to `ik`.
    let pose: Vec<String> = ["position", "rpy"]
        .iter()
        .flat_map(|k| v[k].as_array().unwrap().iter().map(|x| x.to_string()))
        .collect();
    assert!(pose.iter().any(|x| x.starts_with('-')), "{pose:?}");
    let mut args = vec!["ik", "--pose"];
    args.extend(pose.iter().map(String::as_str));
    args.push("--json");
    let (code, stdout, stderr) = run(&args);
    assert_eq!(code, Some(0), "{stderr}");
    let w: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(w["solutions"].as_array().unwrap().len(), 8);
}
