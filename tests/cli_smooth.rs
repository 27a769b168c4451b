//! `ikpath smooth`: the JSON summary's fields, the CSV's header and row count against the summary,
//! the timing options, and one-line errors with a non-zero exit for bad or infeasible input.

use std::process::Command;

use serde_json::Value;

fn ikpath(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath")).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = ikpath(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-cli-smooth-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn fails_cleanly(args: &[&str], needle: &str) {
    let (code, out, err) = ikpath(args);
    assert_ne!(code, 0, "{args:?} should fail");
    assert!(out.is_empty(), "{args:?}: nothing on stdout, got {out}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: expected '{needle}' in: {err}");
}

#[test]
fn experiment_1_json_and_csv_agree() {
    let csv = tmp("e1.csv");
    let v = json(&[
        "smooth",
        "--experiment",
        "1",
        "--points",
        "20",
        "--limits",
        "survey",
        "--strategy",
        "exact",
        "--json",
        "--out",
        csv.to_str().unwrap(),
    ]);
    for field in [
        "strategy",
        "points",
        "h",
        "samples",
        "duration",
        "nominal_duration",
        "added_duration",
        "all_solved",
        "switches",
        "verified",
        "reconfigurations",
    ] {
        assert!(!v[field].is_null(), "field {field} missing: {v}");
    }
    assert_eq!(v["points"], 20);
    let switches = v["switches"].as_array().unwrap();
    assert_eq!(switches.len() as u64, v["reconfigurations"].as_u64().unwrap());
    let h = v["h"].as_f64().unwrap();
    let mut added = 0.0;
    for s in switches {
        for f in [
            "at",
            "from",
            "to",
            "added_duration",
            "status",
            "solve_time_s",
            "iterations",
            "verified",
        ] {
            assert!(!s[f].is_null(), "switch field {f} missing: {s}");
        }
        let ver = &s["verified"];
        for f in [
            "max_abs_velocity",
            "max_abs_acceleration",
            "max_abs_jerk",
            "velocity_limit",
            "acceleration_limit",
        ] {
            assert_eq!(ver[f].as_array().unwrap().len(), 6, "{f}");
        }
        assert!(ver["max_tool_position_deviation_m"].as_f64().is_some());
        assert_eq!(s["status"], "solved");
        assert_eq!(ver["limits_ok"], true);
        let m = s["samples"].as_f64().unwrap();
        assert!((s["added_duration"].as_f64().unwrap() - m * h).abs() < 1e-12);
        added += s["added_duration"].as_f64().unwrap();
    }
    assert_eq!(v["verified"]["limits_ok"], true);
    // Durations: total = nominal + sum of the per-switch additions = (samples - 1) h.
    let samples = v["samples"].as_u64().unwrap() as usize;
    assert!((v["duration"].as_f64().unwrap() - (samples - 1) as f64 * h).abs() < 1e-9);
    assert!((v["duration"].as_f64().unwrap() - v["nominal_duration"].as_f64().unwrap() - added).abs() < 1e-9);
    // The CSV: the header, one row per sample, times k h, segments even while tracking.
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time,q1,q2,q3,q4,q5,q6,segment"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), samples);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 8);
        assert!((r[0] - k as f64 * h).abs() < 1e-9);
    }
    assert_eq!(rows[0][7], 0.0);
    assert_eq!(rows[samples - 1][7], 2.0 * switches.len() as f64);
}

#[test]
fn duration_option_sets_the_step_and_the_table_prints() {
    let v = json(&[
        "smooth",
        "--experiment",
        "1",
        "--points",
        "20",
        "--limits",
        "survey",
        "--duration",
        "19",
        "--json",
    ]);
    assert!((v["h"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!((v["nominal_duration"].as_f64().unwrap() - 19.0).abs() < 1e-9);
    let (code, out, err) = ikpath(&["smooth", "--experiment", "1", "--points", "20", "--limits", "survey"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("all solved yes"), "{out}");
}

#[test]
fn infeasible_plan_and_bad_options_fail_with_one_line() {
    // Experiment 2 under the survey limits has uncovered points.
    fails_cleanly(
        &[
            "smooth",
            "--experiment",
            "2",
            "--points",
            "20",
            "--limits",
            "survey",
            "--json",
        ],
        "uncovered points 2-5",
    );
    fails_cleanly(
        &["smooth", "--experiment", "1", "--points", "20", "--duration", "0"],
        "timing.duration",
    );
    fails_cleanly(
        &["smooth", "--experiment", "1", "--points", "20", "--tool-speed", "-1"],
        "timing.tool_speed",
    );
    fails_cleanly(
        &["smooth", "--experiment", "1", "--points", "20", "--window", "1"],
        "window",
    );
    fails_cleanly(&["smooth", "--path", "/nonexistent/path.csv"], "/nonexistent/path.csv");
    fails_cleanly(&["smooth"], "--experiment");
    fails_cleanly(
        &[
            "smooth",
            "--experiment",
            "1",
            "--limits",
            "survey",
            "--points",
            "20",
            "--out",
            "/nonexistent/dir/t.csv",
        ],
        "/nonexistent/dir/t.csv",
    );
}

/// The summary without its timings (the only fields that differ from run to run).
fn without_timings(mut v: Value) -> Value {
    v.as_object_mut().unwrap().remove("total_time_s");
    for s in v["switches"].as_array_mut().unwrap() {
        let s = s.as_object_mut().unwrap();
        s.remove("solve_time_s");
        s.remove("search_time_s");
    }
    v
}

#[test]
fn a_plan_file_smooths_like_its_strategy() {
    // Two routes to one trajectory: plan and smooth in one call, or `ikpath plan --json` to a file
    // and `ikpath smooth --plan FILE` on the same path, limits and candidates.
    for (e, limits) in [("1", "survey"), ("2", "none")] {
        for cands in ["4", "8"] {
            for strategy in ["paper", "exact", "fixed", "nearest"] {
                let common = [
                    "--experiment",
                    e,
                    "--points",
                    "20",
                    "--limits",
                    limits,
                    "--candidates",
                    cands,
                    "--json",
                ];
                let file = tmp(&format!("plan-{e}-{cands}-{strategy}.json"));
                let (code, out, err) = ikpath(&[&["plan", "--strategy", strategy][..], &common[..]].concat());
                assert_eq!(code, 0, "{err}");
                std::fs::write(&file, out).unwrap();
                let direct = json(&[&["smooth", "--strategy", strategy][..], &common[..]].concat());
                let via_file = json(&[&["smooth", "--plan", file.to_str().unwrap()][..], &common[..]].concat());
                assert_eq!(
                    without_timings(direct),
                    without_timings(via_file),
                    "experiment {e} {limits} {cands} {strategy}"
                );
            }
        }
    }
}

#[test]
fn a_bad_plan_file_fails_with_one_line() {
    let file = tmp("plan-e1.json");
    let (code, out, _) = ikpath(&[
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
    ]);
    assert_eq!(code, 0);
    std::fs::write(&file, out).unwrap();
    let f = file.to_str().unwrap();
    fails_cleanly(
        &[
            "smooth",
            "--plan",
            f,
            "--experiment",
            "1",
            "--points",
            "30",
            "--limits",
            "survey",
        ],
        "field points = 20",
    );
    fails_cleanly(
        &[
            "smooth",
            "--plan",
            f,
            "--experiment",
            "1",
            "--points",
            "20",
            "--limits",
            "table1",
        ],
        "is not available",
    );
    let bad = tmp("bad.json");
    std::fs::write(&bad, "{\"points\": 20}").unwrap();
    fails_cleanly(
        &[
            "smooth",
            "--plan",
            bad.to_str().unwrap(),
            "--experiment",
            "1",
            "--points",
            "20",
        ],
        "line 1",
    );
    fails_cleanly(
        &[
            "smooth",
            "--plan",
            "/nonexistent/plan.json",
            "--experiment",
            "1",
            "--points",
            "20",
        ],
        "/nonexistent/plan.json",
    );
}

#[test]
fn an_unsolved_window_is_a_status_with_exit_0() {
    // Seed 8 of the random paths passes near a wrist singularity where the plan's own motion at the
    // nominal timing leaves some window infeasible (see tests/smooth_experiments.rs::random_paths).
    use ikpath::path::random::{random_path, RandomPathSettings};
    let robot = ikpath::robot::Robot::akb_irv1();
    let path = random_path(
        &robot,
        &RandomPathSettings {
            seed: 8,
            points: 80,
            ..Default::default()
        },
    )
    .unwrap();
    let file = tmp("random-8.csv");
    ikpath::path::io::write(&path, &file).unwrap();
    let mut seen = false;
    for strategy in ["paper", "exact", "fixed", "nearest"] {
        let (code, out, err) = ikpath(&[
            "smooth",
            "--path",
            file.to_str().unwrap(),
            "--limits",
            "survey",
            "--strategy",
            strategy,
            "--json",
        ]);
        assert_eq!(code, 0, "{strategy}: {err}");
        let v: Value = serde_json::from_str(&out).unwrap();
        let statuses: Vec<&str> = v["switches"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["status"].as_str().unwrap())
            .collect();
        let unsolved = statuses.iter().any(|s| *s != "solved" && *s != "almost_solved");
        assert_eq!(v["all_solved"], !unsolved, "{strategy}: {statuses:?}");
        seen |= unsolved;
    }
    assert!(seen, "no strategy's plan had an unsolved window on this path");
}
