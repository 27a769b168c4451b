//! `ikpath plan`: the exact planner by default, its certified optimum in the JSON, and the per-point
//! CSV of `--out` (labels and joint values that FK maps back onto the path).

use std::process::Command;

use ikpath::path::experiments::experiment;
use ikpath::{kinematics::fk, robot::Robot};
use serde_json::Value;

fn plan(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath"))
        .arg("plan")
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-plan-csv-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// Parsed rows: (point, label, joints).
fn rows(file: &std::path::Path) -> Vec<(usize, String, Option<[f64; 6]>)> {
    let text = std::fs::read_to_string(file).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("point,label,q1,q2,q3,q4,q5,q6,tool_angle"));
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 9, "{l}");
            // The fixed orientation: angle 0 wherever a point is covered.
            assert!(
                f[8].is_empty() == f[1].is_empty() && (f[8].is_empty() || f[8] == "0"),
                "{l}"
            );
            let q = if f[2].is_empty() {
                assert!(f[2..8].iter().all(|x| x.is_empty()), "{l}");
                None
            } else {
                Some(std::array::from_fn(|j| f[2 + j].parse::<f64>().unwrap()))
            };
            (f[0].parse().unwrap(), f[1].to_string(), q)
        })
        .collect()
}

fn in_runs(runs: &Value, p: usize) -> bool {
    runs.as_array().unwrap().iter().any(|r| {
        let (a, b) = (r[0].as_u64().unwrap() as usize, r[1].as_u64().unwrap() as usize);
        (a..=b).contains(&p)
    })
}

#[test]
fn default_strategy_is_exact_with_its_certified_optimum() {
    let args = [
        "--experiment",
        "3",
        "--points",
        "200",
        "--limits",
        "survey",
        "--candidates",
        "8",
    ];
    for criterion in ["label", "reconfiguration"] {
        let mut a = args.to_vec();
        a.extend(["--criterion", criterion, "--json"]);
        let v = plan(&a);
        assert_eq!(v["strategy"], "exact");
        let count = if criterion == "label" {
            &v["label_switches"]
        } else {
            &v["reconfigurations"]
        };
        assert_eq!(v["certified_cost"]["primary"].as_f64(), count.as_f64(), "{v}");
        let travel = v["joint_travel"].as_f64().unwrap();
        assert!((v["certified_cost"]["joint_travel"].as_f64().unwrap() - travel).abs() <= 1e-9 * travel);
        // No baseline beats the certificate.
        for s in ["paper", "fixed", "nearest"] {
            let mut b = a.clone();
            b.extend(["--strategy", s]);
            let w = plan(&b);
            assert!(w["certified_cost"].is_null(), "{s} certifies nothing");
            let wc = if criterion == "label" {
                &w["label_switches"]
            } else {
                &w["reconfigurations"]
            };
            let unc = |x: &Value| x["uncovered"].as_array().unwrap().len();
            if unc(&w) == unc(&v) && w["uncovered"] == v["uncovered"] {
                assert!(wc.as_u64() >= count.as_u64(), "{s}: {wc} < {count}");
            }
        }
    }
}

#[test]
fn out_csv_has_every_point_with_its_label_and_joints() {
    let f = tmp("exp3.csv");
    let v = plan(&[
        "--experiment",
        "3",
        "--points",
        "200",
        "--limits",
        "survey",
        "--candidates",
        "8",
        "--out",
        f.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["out"], f.to_str().unwrap());
    let rows = rows(&f);
    assert_eq!(rows.len(), 200);
    let path = experiment(3, 200).unwrap();
    let robot = Robot::akb_irv1();
    let blocks = v["blocks"].as_array().unwrap();
    let mut uncovered = 0;
    for (k, (point, label, q)) in rows.iter().enumerate() {
        assert_eq!(*point, k + 1);
        if in_runs(&v["uncovered"], *point) {
            assert!(label.is_empty() && q.is_none(), "point {point} is uncovered");
            uncovered += 1;
            continue;
        }
        let block = blocks
            .iter()
            .find(|b| (b["first"].as_u64().unwrap()..=b["last"].as_u64().unwrap()).contains(&(*point as u64)))
            .expect("a covered point lies in a block");
        assert_eq!(block["label"], label.as_str());
        let q = q.expect("a covered point has joints");
        assert!(robot.within_limits(&q, ikpath::robot::LimitSet::Survey));
        let (dp, dr) = fk(&robot, &q).unwrap().distance(&path.poses()[k]);
        assert!(
            dp < 1e-9 && dr < 1e-9,
            "point {point}: FK is {dp} m, {dr} rad off the path"
        );
    }
    assert!(
        uncovered > 0,
        "Experiment 3 has uncovered points under the survey limits"
    );
}

#[test]
fn out_csv_of_published_availability_has_labels_only() {
    let f = tmp("table5.csv");
    plan(&[
        "--availability",
        "table5",
        "--strategy",
        "paper",
        "--out",
        f.to_str().unwrap(),
        "--json",
    ]);
    let rows = rows(&f);
    assert_eq!(rows.len(), 1000);
    assert!(rows.iter().all(|r| r.2.is_none()));
    assert_eq!(rows[0].1, "2");
    assert_eq!(rows[457].1, "3");
    assert_eq!(rows[999].1, "1");
}
