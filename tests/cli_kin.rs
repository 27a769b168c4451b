//! `ikpath fk` and `ikpath ik` as a user runs them: the binary, its `--json` fields (docs/conventions.md section 7),
//! and its behaviour on bad input (non-zero exit, one-line message naming the field, no panic).

use std::process::{Command, Output};

use ikpath::kinematics::{fk, Branch, Pose};
use ikpath::robot::{LimitSet, Robot};
use ikpath::tol;
use serde_json::Value;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ikpath"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn json(args: &[&str]) -> Value {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document on stdout")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn args_of(v: &[f64]) -> Vec<String> {
    v.iter().map(|x| format!("{x:?}")).collect()
}

const PAPER_POSE: [f64; 6] = [
    0.12,
    -0.24,
    0.82,
    std::f64::consts::FRAC_PI_3,
    std::f64::consts::PI / 5.0,
    std::f64::consts::FRAC_PI_4,
];

fn ik_json(pose: &[f64; 6], extra: &[&str]) -> Value {
    let p = args_of(pose);
    let mut a = vec!["ik", "--json", "--pose"];
    a.extend(p.iter().map(String::as_str));
    a.extend_from_slice(extra);
    json(&a)
}

/// `ik --json`: eight entries in the fixed branch order with the fields of docs/conventions.md
/// section 7, labels and parts consistent with `Branch`, `q` null exactly where the library has no solution, and
/// `within_limits` equal to the library's verdict.
#[test]
fn ik_json_fields_and_order() {
    let robot = Robot::akb_irv1();
    for (pose, limits) in [
        (PAPER_POSE, "table1"),
        (PAPER_POSE, "none"),
        ([0.45, 0.1, 0.5, 0.0, 3.0, 0.2], "survey"),
        ([2.0, 0.0, 0.5, 0.0, 0.0, 0.0], "table1"),
    ] {
        let v = ik_json(&pose, &["--limits", limits]);
        let sols = v["solutions"].as_array().expect("solutions array");
        assert_eq!(sols.len(), 8);
        let target = Pose::from_xyz_rpy([pose[0], pose[1], pose[2]], [pose[3], pose[4], pose[5]]).unwrap();
        let lib = ikpath::kinematics::ik(&robot, &target).unwrap();
        let set: LimitSet = limits.parse().unwrap();
        let inside = lib.within_limits(&robot, set);
        for (e, b) in sols.iter().zip(Branch::ALL) {
            for key in ["label", "config", "flip", "shoulder", "elbow", "q", "within_limits"] {
                assert!(e.get(key).is_some(), "missing {key} in {e}");
            }
            assert_eq!(e["label"], b.label());
            assert_eq!(e["config"].as_u64().unwrap(), u64::from(b.config()));
            assert_eq!(e["flip"].as_bool().unwrap(), b.is_flip());
            assert_eq!(e["shoulder"], serde_json::to_value(b.shoulder()).unwrap());
            assert_eq!(e["elbow"], serde_json::to_value(b.elbow()).unwrap());
            assert_eq!(e["within_limits"].as_bool().unwrap(), inside[b.index()]);
            match lib.get(b) {
                None => assert!(e["q"].is_null(), "{e}"),
                Some(s) => {
                    let q = floats(&e["q"]);
                    assert_eq!(q.len(), 6);
                    // JSON floats round-trip exactly (serde_json prints shortest round-trip form)
                    assert_eq!(q, s.q.to_vec());
                    // and the printed q reproduces the pose
                    let (dp, dr) = fk(&robot, &q.try_into().unwrap()).unwrap().distance(&target);
                    assert!(dp <= tol::FK_POSITION && dr <= tol::FK_ROTATION);
                }
            }
        }
        if pose[0] == 2.0 {
            assert!(sols.iter().all(|e| e["q"].is_null() && e["within_limits"] == false));
        }
    }
}

/// `fk --json`: position, rpy and a 4x4 row-major matrix that agree with each other; and the FK of
/// every `ik` answer, run through the binary again, reproduces the requested pose.
#[test]
fn fk_of_ik_reproduces_the_pose() {
    let v = ik_json(&PAPER_POSE, &[]);
    let target = Pose::from_xyz_rpy(
        [PAPER_POSE[0], PAPER_POSE[1], PAPER_POSE[2]],
        [PAPER_POSE[3], PAPER_POSE[4], PAPER_POSE[5]],
    )
    .unwrap();
    let mut checked = 0;
    for e in v["solutions"].as_array().unwrap() {
        if e["q"].is_null() {
            continue;
        }
        let q = args_of(&floats(&e["q"]));
        let mut a = vec!["fk", "--json", "--joints"];
        a.extend(q.iter().map(String::as_str));
        let f = json(&a);
        let pos = floats(&f["position"]);
        let rpy = floats(&f["rpy"]);
        let m: Vec<Vec<f64>> = f["matrix"].as_array().unwrap().iter().map(floats).collect();
        assert_eq!(m.len(), 4);
        assert!(m.iter().all(|r| r.len() == 4));
        assert_eq!(m[3], vec![0.0, 0.0, 0.0, 1.0]);
        for i in 0..3 {
            assert_eq!(m[i][3], pos[i], "translation column is the position (row-major)");
        }
        let got = Pose::from_xyz_rpy([pos[0], pos[1], pos[2]], [rpy[0], rpy[1], rpy[2]]).unwrap();
        // rpy and matrix describe the same rotation
        let rm = got.rotation.matrix();
        for r in 0..3 {
            for c in 0..3 {
                assert!((rm[(r, c)] - m[r][c]).abs() < 1e-12);
            }
        }
        let (dp, dr) = got.distance(&target);
        assert!(dp <= tol::FK_POSITION && dr <= 1e-9, "{}: {dp:e} {dr:e}", e["label"]);
        checked += 1;
    }
    assert_eq!(checked, 8, "the paper's point C is reachable on all eight branches");
}

fn assert_clean_failure(args: &[&str], needle: &str) {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
    assert!(stderr.contains(needle), "{args:?}: stderr {stderr:?} lacks {needle:?}");
    if !needle.starts_with("error: ") {
        // our own errors: exactly one line
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    }
}

/// Bad input exits non-zero with a one-line message naming the field, never a panic.
#[test]
fn bad_input_fails_cleanly() {
    assert_clean_failure(
        &["fk", "--joints", "0", "0", "NaN", "0", "0", "0"],
        "joints[2] is not finite",
    );
    assert_clean_failure(
        &["fk", "--joints", "0", "0", "0", "0", "0", "inf", "--json"],
        "joints[5] is not finite",
    );
    assert_clean_failure(
        &["ik", "--pose", "0", "nan", "0", "0", "0", "0"],
        "pose.position[1] is not finite",
    );
    assert_clean_failure(
        &["ik", "--pose", "0.5", "0", "0.5", "0", "0", "-1e400", "--json"],
        "pose.rpy[2] is not finite (-inf)",
    );
    assert_clean_failure(
        &["ik", "--pose", "0.5", "0", "0.5", "0", "0", "0", "--robot", "puma"],
        "unknown robot preset 'puma'",
    );
    assert_clean_failure(
        &[
            "fk",
            "--joints",
            "0",
            "0",
            "0",
            "0",
            "0",
            "0",
            "--robot",
            "no/such.toml",
        ],
        "no/such.toml: ",
    );
    // clap's own usage errors (wrong count, not a number, bad enum) also exit non-zero without panicking
    assert_clean_failure(&["fk", "--joints", "0", "0", "0", "0", "0"], "error: ");
    assert_clean_failure(&["fk", "--joints", "0", "0", "x", "0", "0", "0"], "error: ");
    assert_clean_failure(
        &["ik", "--pose", "0", "0", "0", "0", "0", "0", "--limits", "tight"],
        "error: ",
    );
}

/// Every bad robot file of `tests/data/bad_robots` makes both commands fail with the file's own
/// expected message (see `tests/robot_files.rs`), on one line.
#[test]
fn bad_robot_files_fail_cleanly() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad_robots");
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let text = std::fs::read_to_string(&p).unwrap();
        let expect = text.lines().next().unwrap().strip_prefix("# expect: ").unwrap();
        let ps = p.to_str().unwrap();
        let expect = expect.replace("{path}", ps);
        assert_clean_failure(
            &["fk", "--json", "--joints", "0", "0", "0", "0", "0", "0", "--robot", ps],
            &expect,
        );
        assert_clean_failure(
            &["ik", "--pose", "0.5", "0", "0.5", "0", "0", "0", "--robot", ps],
            &expect,
        );
        n += 1;
    }
    assert!(n >= 15);
}

/// A good robot file is accepted by path and gives the preset's answers.
#[test]
fn robot_file_equals_preset() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/akb-irv1.toml");
    let a = ik_json(&PAPER_POSE, &["--robot", file]);
    let b = ik_json(&PAPER_POSE, &[]);
    for (x, y) in a["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .zip(b["solutions"].as_array().unwrap())
    {
        let (qx, qy) = (floats(&x["q"]), floats(&y["q"]));
        assert!(qx.iter().zip(&qy).all(|(u, v)| (u - v).abs() < 1e-12));
    }
}
