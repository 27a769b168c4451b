//! `ikpath smooth` through the binary: the JSON summary's fields (those of docs/conventions.md
//! section 9, first and in order), the CSV (header, units, sample times, segments, rest at both
//! ends, its finite differences within the JSON's limits), the exit codes (0 verified, 3 written but
//! failing a check, 2 bad input), plan and smooth agreeing on the reconfiguration count for the same
//! flags, and plan files.

use serde_json::Value;

#[path = "common/cli.rs"]
mod cli;
use cli::{ikpath, json, tmp};

/// Exit 2, nothing on stdout, one line on stderr containing `needle`.
fn bad_input(args: &[&str], needle: &str) {
    let (code, out, err) = ikpath(args);
    assert_eq!(code, 2, "{args:?} should be bad input: {err}");
    assert!(out.is_empty(), "{args:?}: nothing on stdout, got {out}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: one line: {err}");
    assert!(err.contains(needle), "{args:?}: expected '{needle}' in: {err}");
}

/// The top-level keys of a pretty-printed JSON object, in the order written.
fn top_level_keys(text: &str) -> Vec<String> {
    text.lines()
        .filter(|l| l.starts_with("  \"") && !l.starts_with("   "))
        .map(|l| l.trim_start()[1..].split('"').next().unwrap().to_string())
        .collect()
}

#[test]
fn experiment_1_json_and_csv_agree() {
    let csv = tmp("e1.csv");
    let args = [
        "smooth",
        "--experiment",
        "1",
        "--points",
        "200",
        "--limits",
        "survey",
        "--candidates",
        "8",
        "--json",
        "--out",
        csv.to_str().unwrap(),
    ];
    let (code, text, err) = ikpath(&args);
    assert_eq!(code, 0, "{err}");
    let keys = top_level_keys(&text);
    assert_eq!(
        &keys[..5],
        ["duration", "speed", "limits", "verified", "reconfigurations"],
        "{keys:?}"
    );
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["speed"], 0.1);
    for f in ["velocity", "acceleration", "jerk"] {
        assert_eq!(v["limits"][f].as_array().unwrap().len(), 6, "limits.{f}");
    }
    let ver = &v["verified"];
    assert_eq!(ver["ok"], true);
    for f in ["max_velocity_ratio", "max_acceleration_ratio", "max_jerk_ratio"] {
        let r = ver[f].as_array().unwrap();
        assert_eq!(r.len(), 6, "{f}");
        assert!(r.iter().all(|x| x.as_f64().unwrap() <= 1.0 + 1e-6), "{f}: {r:?}");
    }
    assert!(ver["max_tool_speed"].as_f64().unwrap() <= 0.1 * (1.0 + 1e-6));
    assert!(ver["max_tool_position_deviation_m"].as_f64().unwrap() <= 1e-3);
    assert!(ver["max_tool_orientation_deviation_rad"].as_f64().unwrap() <= 5e-3);
    let reconfs = v["reconfigurations"].as_array().unwrap();
    assert!(
        !reconfs.is_empty(),
        "Experiment 1 has a reconfiguration (a 2pi unwinding of joint 6)"
    );
    for r in reconfs {
        for f in ["at", "from", "to", "start", "end", "method"] {
            assert!(!r[f].is_null(), "reconfiguration field {f}: {r}");
        }
        assert!(["direct", "blend"].contains(&r["method"].as_str().unwrap()), "{r}");
        assert!(r["start"].as_f64().unwrap() < r["end"].as_f64().unwrap());
    }
    // The CSV: header, one row per sample at k / 250 s, the last at the duration, at rest at both ends.
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("time,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6,segment")
    );
    let rows: Vec<(Vec<f64>, String)> = lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            assert_eq!(cells.len(), 20, "{l}");
            (
                cells[..19].iter().map(|x| x.parse().unwrap()).collect(),
                cells[19].to_string(),
            )
        })
        .collect();
    assert_eq!(rows.len() as u64, v["samples"].as_u64().unwrap());
    let duration = v["duration"].as_f64().unwrap();
    for (k, (r, _)) in rows.iter().enumerate().take(rows.len() - 1) {
        assert_eq!(r[0], k as f64 / 250.0);
    }
    assert_eq!(rows.last().unwrap().0[0], duration);
    for (r, _) in [&rows[0], rows.last().unwrap()] {
        assert!(r[7..19].iter().all(|x| x.abs() <= 1e-9), "not at rest: {r:?}");
    }
    // Segments: track1, reconf1, track2, ... in order, each reconfiguration's samples inside its
    // [start, end].
    let names: Vec<&str> = rows.iter().map(|(_, s)| s.as_str()).collect();
    let mut expected = vec!["track1".to_string()];
    for k in 1..=reconfs.len() {
        expected.push(format!("reconf{k}"));
        expected.push(format!("track{}", k + 1));
    }
    let mut seen: Vec<String> = Vec::new();
    for n in &names {
        if seen.last().map(String::as_str) != Some(n) {
            seen.push(n.to_string());
        }
    }
    assert_eq!(seen, expected);
    for (k, r) in reconfs.iter().enumerate() {
        let (a, b) = (r["start"].as_f64().unwrap(), r["end"].as_f64().unwrap());
        let name = format!("reconf{}", k + 1);
        assert!(rows
            .iter()
            .filter(|(_, s)| *s == name)
            .all(|(x, _)| x[0] >= a && x[0] <= b));
    }
    // Velocities by differences of the CSV's q are within the JSON's limits, and no larger than the
    // ratios it reports.
    let vlim: Vec<f64> = v["limits"]["velocity"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for w in rows.windows(2) {
        let dt = w[1].0[0] - w[0].0[0];
        for i in 0..6 {
            let r = ((w[1].0[1 + i] - w[0].0[1 + i]) / dt).abs() / vlim[i];
            assert!(
                r <= ver["max_velocity_ratio"][i].as_f64().unwrap() + 1e-9,
                "joint {}: {r}",
                i + 1
            );
        }
    }
    // The table prints too.
    let (code, out, err) = ikpath(&["smooth", "--experiment", "1", "--points", "200", "--limits", "survey"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("verified yes"), "{out}");
}

#[test]
fn plan_and_smooth_count_the_same_reconfigurations() {
    let mut compared = 0;
    for e in ["1", "2", "3", "4"] {
        for limits in ["survey", "none"] {
            for cands in ["4", "8"] {
                for criterion in ["label", "reconfiguration"] {
                    let common = [
                        "--experiment",
                        e,
                        "--limits",
                        limits,
                        "--candidates",
                        cands,
                        "--criterion",
                        criterion,
                        "--json",
                    ];
                    let p = json(&[&["plan", "--strategy", "exact"][..], &common[..]].concat());
                    let (code, out, err) = ikpath(&[&["smooth", "--no-blend"][..], &common[..]].concat());
                    // an infeasible plan executes its covered stretches, joined by transits
                    assert_eq!(code, 0, "experiment {e} {limits} {cands} {criterion}: {err}");
                    let s: Value = serde_json::from_str(&out).unwrap();
                    if p["feasible"] == false {
                        assert_eq!(
                            s["uncovered"], p["uncovered"],
                            "experiment {e} {limits} {cands} {criterion}"
                        );
                    }
                    assert_eq!(
                        p["reconfigurations"].as_u64().unwrap(),
                        s["reconfigurations"].as_array().unwrap().len() as u64,
                        "experiment {e} {limits} {cands} {criterion}"
                    );
                    compared += 1;
                }
            }
        }
    }
    assert!(compared >= 16, "{compared}");
}

#[test]
fn speed_is_a_cap_and_rate_sets_the_samples() {
    let base = [
        "smooth",
        "--experiment",
        "1",
        "--points",
        "200",
        "--limits",
        "survey",
        "--json",
    ];
    let slow = json(&[&base[..], &["--speed", "0.05", "--rate", "100"]].concat());
    let fast = json(&[&base[..], &["--speed", "0.2"]].concat());
    assert_eq!(slow["speed"], 0.05);
    assert!(slow["verified"]["max_tool_speed"].as_f64().unwrap() <= 0.05 * (1.0 + 1e-6));
    assert!(fast["verified"]["max_tool_speed"].as_f64().unwrap() <= 0.2 * (1.0 + 1e-6));
    // a higher cap never makes the trajectory slower; the continuity bound (and so the count) is
    // the plan's, whatever the cap
    assert!(fast["duration"].as_f64().unwrap() <= slow["duration"].as_f64().unwrap());
    assert_eq!(
        fast["reconfigurations"].as_array().unwrap().len(),
        slow["reconfigurations"].as_array().unwrap().len()
    );
    let d = slow["duration"].as_f64().unwrap();
    let n = slow["samples"].as_u64().unwrap() as f64;
    assert!(
        (n - ((d * 100.0).ceil() + 1.0)).abs() <= 1.0,
        "{n} samples for {d} s at 100 Hz"
    );
}

#[test]
fn bad_input_is_exit_2_naming_the_flag_or_field() {
    let e1 = ["smooth", "--experiment", "1", "--points", "20", "--limits", "survey"];
    for (flag, value) in [
        ("--speed", "0"),
        ("--speed", "-1"),
        ("--speed", "NaN"),
        ("--speed", "inf"),
        ("--rate", "0"),
        ("--rate", "-250"),
        ("--rate", "nan"),
    ] {
        bad_input(&[&e1[..], &[flag, value]].concat(), flag);
    }
    // Robot files: a zero jerk limit, and no rates at all.
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/akb-irv1.toml")).unwrap();
    let zero_jerk = tmp("zero-jerk.toml");
    std::fs::write(&zero_jerk, text.replacen("max_jerk = 5000", "max_jerk = 0", 1)).unwrap();
    bad_input(
        &[&e1[..], &["--robot", zero_jerk.to_str().unwrap()]].concat(),
        "max_jerk",
    );
    let no_rates = tmp("no-rates.toml");
    let stripped: String = text
        .lines()
        .filter(|l| !l.starts_with("max_"))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(&no_rates, stripped).unwrap();
    bad_input(
        &[&e1[..], &["--robot", no_rates.to_str().unwrap()]].concat(),
        "max_velocity",
    );
    // Experiment 2 under the survey limits has uncovered points: the covered stretches are
    // executed (joined by transits across uncovered points between them), and stderr names them
    // (docs/conventions.md section 12).
    let (code, out, err) = ikpath(&[
        "smooth",
        "--experiment",
        "2",
        "--points",
        "20",
        "--limits",
        "survey",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["uncovered"],
        serde_json::json!([[1, 5]]),
        "points 1-5 are out of the survey limits"
    );
    assert!(err.contains("not tracked"), "{err}");
    // No two consecutive covered points: nothing to execute.
    let far = tmp("far.csv");
    std::fs::write(
        &far,
        "x,y,z,roll,pitch,yaw\n5,0,0,0,0,0\n5,0.1,0,0,0,0\n5,0.2,0,0,0,0\n",
    )
    .unwrap();
    bad_input(&["smooth", "--path", far.to_str().unwrap()], "nothing to smooth");
    bad_input(&["smooth", "--path", "/nonexistent/path.csv"], "/nonexistent/path.csv");
    bad_input(
        &[&e1[..], &["--out", "/nonexistent/dir/t.csv"]].concat(),
        "/nonexistent/dir/t.csv",
    );
}

/// A two-point path whose straight line between the points needs a joint beyond its limit (found
/// by IK at the midpoint, on the branch of both end points): the trajectory follows the line, so
/// it leaves the limits between two samples inside them.
fn coarse_path_beyond_a_limit() -> (std::path::PathBuf, String) {
    use ikpath::kinematics::{fk, ik};
    use ikpath::path::random::SplitMix64;
    use ikpath::robot::{LimitSet, Robot};
    use ikpath::trajectory::interpolate_pose;
    let robot = Robot::akb_irv1();
    let lim = robot.limits_for(LimitSet::Table1);
    let mut rng = SplitMix64::new(7);
    for _ in 0..20_000 {
        let qa: [f64; 6] = std::array::from_fn(|i| rng.uniform(lim[i].min * 0.95, lim[i].max * 0.95));
        let mut qb = qa;
        qb[0] += rng.uniform(-1.5, 1.5);
        qb[1] += rng.uniform(-0.5, 0.5);
        if !robot.within_limits(&qb, LimitSet::Table1) {
            continue;
        }
        let (pa, pb) = (fk(&robot, &qa).unwrap(), fk(&robot, &qb).unwrap());
        let branch = |q: &[f64; 6], p| {
            ik(&robot, p)
                .unwrap()
                .solutions
                .iter()
                .flatten()
                .find(|s| s.q.iter().zip(q).all(|(a, b)| ikpath::robot::wrap(a - b).abs() < 1e-7))
                .map(|s| s.branch)
        };
        let (Some(ba), Some(bb)) = (branch(&qa, &pa), branch(&qb, &pb)) else {
            continue;
        };
        if ba != bb || !ba.is_paper() {
            continue;
        }
        let mid = interpolate_pose(&pa, &pb, 0.5);
        let sols = ik(&robot, &mid).unwrap();
        let Some(m) = sols.get(ba) else { continue };
        if robot.within_limits(&m.q, LimitSet::Table1) {
            continue;
        }
        let path = ikpath::path::ToolPath::new("coarse", vec![pa, pb]).unwrap();
        let file = tmp("coarse.csv");
        ikpath::path::io::write(&path, &file).unwrap();
        return (file, ba.label().to_string());
    }
    panic!("no coarse path found");
}

#[test]
fn a_trajectory_that_fails_a_check_is_written_and_exits_3() {
    let (file, label) = coarse_path_beyond_a_limit();
    let out = tmp("coarse-out.csv");
    let (code, stdout, err) = ikpath(&[
        "smooth",
        "--path",
        file.to_str().unwrap(),
        "--limits",
        "table1",
        "--strategy",
        "fixed",
        "--fixed",
        &label,
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("check failed: position_limits"), "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["verified"]["ok"], false);
    let failures = v["verified"]["failures"].as_array().unwrap();
    assert!(failures.iter().any(|f| f["check"] == "position_limits"), "{failures:?}");
    // every failed check is named on stderr
    for f in failures {
        assert!(
            err.contains(&format!("check failed: {}", f["check"].as_str().unwrap())),
            "{err}"
        );
    }
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count() as u64, v["samples"].as_u64().unwrap() + 1);
}

#[test]
fn a_plan_file_smooths_like_its_strategy() {
    // Two routes to one trajectory: plan and smooth in one call, or `ikpath plan --json` to a file
    // and `ikpath smooth --plan FILE` on the same path, limits, candidates and criterion (every
    // field `plan --json` prints is accepted in the file).
    for (e, limits) in [("1", "survey"), ("2", "none")] {
        for cands in ["4", "8"] {
            let runs = [
                ("paper", "label"),
                ("exact", "label"),
                ("exact", "reconfiguration"),
                ("exact", "time"),
                ("fixed", "label"),
                ("nearest", "label"),
            ];
            for (strategy, criterion) in runs {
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
                let file = tmp(&format!("plan-{e}-{cands}-{strategy}-{criterion}.json"));
                let planned = ["--strategy", strategy, "--criterion", criterion];
                let (code, out, err) = ikpath(&[&["plan"][..], &planned, &common[..]].concat());
                assert_eq!(code, 0, "{err}");
                std::fs::write(&file, out).unwrap();
                let mut direct = json(&[&["smooth"][..], &planned, &common[..]].concat());
                let via_file = json(&[&["smooth", "--plan", file.to_str().unwrap()][..], &common[..]].concat());
                // The time criterion's selection is reported by the call that ran it; a plan file
                // holds its outcome, the plan.
                let selection = direct.as_object_mut().unwrap().remove("time_selection");
                assert_eq!(
                    selection.is_some(),
                    criterion == "time",
                    "{e} {cands} {strategy} {criterion}"
                );
                assert!(via_file.get("time_selection").is_none());
                assert_eq!(
                    direct, via_file,
                    "experiment {e} {limits} {cands} {strategy} {criterion}"
                );
                if let Some(sel) = selection {
                    // The chosen contenders won the path's one stretch, and the trajectory smooth
                    // wrote is theirs: its duration is theirs.
                    let contenders = sel["contenders"].as_array().unwrap();
                    let chosen = sel["chosen"].as_array().unwrap();
                    assert_eq!(chosen.len(), 1, "{sel}");
                    let winner = contenders.iter().find(|c| c["name"] == chosen[0]).unwrap();
                    let d = winner["executed_duration"].as_f64().unwrap();
                    assert!((d - direct["duration"].as_f64().unwrap()).abs() <= 1e-9, "{sel}");
                    // and no verified contender covering the path executes faster
                    for c in contenders.iter().filter(|c| c["verified"] == true) {
                        if let Some(other) = c["executed_duration"].as_f64() {
                            assert!(d <= other + 1e-9, "{} {other} s, chosen {d} s", c["name"]);
                        }
                    }
                }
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
    let e1 = |points: &'static str, limits: &'static str| {
        vec![
            "smooth",
            "--plan",
            f,
            "--experiment",
            "1",
            "--points",
            points,
            "--limits",
            limits,
        ]
    };
    bad_input(&e1("30", "survey"), "field points = 20");
    bad_input(&e1("20", "table1"), "is not available");
    let bad = tmp("bad.json");
    std::fs::write(&bad, "{\"points\": 20}").unwrap();
    bad_input(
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
    bad_input(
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
fn degrees_change_the_printed_limits_not_the_trajectory() {
    let base = [
        "smooth",
        "--experiment",
        "1",
        "--points",
        "20",
        "--limits",
        "survey",
        "--json",
    ];
    let rad = json(&base);
    let deg = json(&[&base[..], &["--degrees"]].concat());
    assert_eq!(
        (rad["angle_unit"].as_str(), deg["angle_unit"].as_str()),
        (Some("radians"), Some("degrees"))
    );
    let (vr, vd) = (
        rad["limits"]["velocity"][0].as_f64().unwrap(),
        deg["limits"]["velocity"][0].as_f64().unwrap(),
    );
    assert!((vr.to_degrees() - vd).abs() < 1e-9, "{vr} rad/s vs {vd} deg/s");
    assert_eq!(rad["duration"], deg["duration"]);
    assert_eq!(rad["verified"], deg["verified"]);
}
