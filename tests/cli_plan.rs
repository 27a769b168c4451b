//! The `availability` and `plan` subcommands: the JSON fields of docs/conventions.md section 7,
//! published availability through the same planners, and one-line errors with a non-zero exit for
//! bad input.

#[path = "common/cli.rs"]
mod cli;
use cli::{ikpath, json, tmp};

const TABLE5: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/baselines/data/table5.json");

#[test]
fn plan_table5_with_the_paper_rule() {
    let v = json(&["plan", "--availability", TABLE5, "--strategy", "paper", "--json"]);
    assert_eq!(v["strategy"], "paper");
    assert_eq!(v["feasible"], true);
    assert_eq!(v["uncovered"], serde_json::json!([]));
    assert_eq!(v["label_switches"], 2);
    assert!(
        v["reconfigurations"].is_null(),
        "no joint values in published availability"
    );
    assert_eq!(
        v["blocks"],
        serde_json::json!([{"label": "2", "first": 1, "last": 457}, {"label": "3", "first": 458, "last": 531}, {"label": "1", "first": 532, "last": 1000}])
    );
    assert_eq!(
        v["switches"],
        serde_json::json!([{"at": 458, "from": "2", "to": "3"}, {"at": 532, "from": "3", "to": "1"}])
    );
    // Every strategy but nearest runs on it; exact needs no more switches.
    let e = json(&["plan", "--availability", TABLE5, "--strategy", "exact", "--json"]);
    assert!(e["label_switches"].as_u64() <= v["label_switches"].as_u64());
    let f = json(&["plan", "--availability", TABLE5, "--strategy", "fixed", "--json"]);
    assert_eq!(f["feasible"], false);
    assert_eq!(f["uncovered"], serde_json::json!([[1, 531]]));
    let (code, out, err) = ikpath(&["plan", "--availability", TABLE5, "--strategy", "nearest", "--json"]);
    assert_ne!(code, 0);
    assert!(out.is_empty());
    assert!(err.contains("joint values") && err.trim().lines().count() == 1, "{err}");
}

/// `availability --json` output reads back through `plan --availability` and gives the same plan as
/// planning from the path itself (labels-only strategies).
#[test]
fn availability_round_trip_through_plan() {
    let av = json(&[
        "availability",
        "--experiment",
        "3",
        "--points",
        "200",
        "--limits",
        "survey",
        "--candidates",
        "4",
        "--json",
    ]);
    assert_eq!(av["points"], 200);
    assert!(av["runs"].as_object().unwrap().keys().eq(["1", "2", "3", "4"].iter()));
    let total: u64 = av["uncovered"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r[1].as_u64().unwrap() - r[0].as_u64().unwrap() + 1)
        .sum();
    assert!(total > 0, "experiment 3 has uncovered points under survey limits");
    let f = tmp("exp3.json");
    std::fs::write(&f, serde_json::to_string(&av).unwrap()).unwrap();
    let fs = f.to_str().unwrap();
    for s in ["paper", "exact", "fixed"] {
        let a = json(&[
            "plan",
            "--availability",
            fs,
            "--strategy",
            s,
            "--criterion",
            "label",
            "--json",
        ]);
        let b = json(&[
            "plan",
            "--experiment",
            "3",
            "--points",
            "200",
            "--limits",
            "survey",
            "--candidates",
            "4",
            "--criterion",
            "label",
            "--strategy",
            s,
            "--json",
        ]);
        // The exact planner breaks ties by joint travel where joint values are known, so only its
        // counts must agree; the label-only baselines give the same blocks.
        let keys: &[&str] = if s == "exact" {
            &["feasible", "uncovered", "label_switches"]
        } else {
            &["feasible", "uncovered", "label_switches", "blocks", "switches"]
        };
        for k in keys {
            assert_eq!(a[*k], b[*k], "{s} {k}");
        }
        assert!(a["reconfigurations"].is_null());
        assert!(b["reconfigurations"].is_u64());
    }
    let n = json(&[
        "plan",
        "--experiment",
        "3",
        "--points",
        "200",
        "--limits",
        "survey",
        "--strategy",
        "nearest",
        "--criterion",
        "reconfiguration",
        "--json",
    ]);
    assert_eq!(n["strategy"], "nearest");
    assert_eq!(n["uncovered"], av["uncovered"]);
}

#[test]
fn availability_eight_candidates_and_path_file() {
    let f = tmp("p.csv");
    std::fs::write(
        &f,
        "x,y,z,roll,pitch,yaw\n0.45,0,0.5,0,3.0,0\n0.45,0.05,0.5,0,3.0,0\n0.45,0.1,0.5,0,3.0,0\n",
    )
    .unwrap();
    let v = json(&[
        "availability",
        "--path",
        f.to_str().unwrap(),
        "--candidates",
        "8",
        "--limits",
        "none",
        "--json",
    ]);
    assert_eq!(v["points"], 3);
    assert_eq!(v["runs"].as_object().unwrap().len(), 8);
    // Human table exits 0 too.
    let (code, out, _) = ikpath(&["availability", "--path", f.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(out.contains("uncovered"));
}

#[test]
fn bad_inputs_fail_with_one_line() {
    let bad_csv = tmp("bad.csv");
    std::fs::write(&bad_csv, "x,y,z,roll,pitch,yaw\n0.5,0,0.6,0,0,0\n0.5,0,nan,0,0,0\n").unwrap();
    let bad_av = tmp("bad-av.json");
    std::fs::write(&bad_av, r#"{"points": 10, "runs": {"1": [[1, 11]]}}"#).unwrap();
    let bad_json = tmp("bad-av2.json");
    std::fs::write(&bad_json, "{\"points\": 10,\n \"runs\": {\"1\": [[1, 2]],}}").unwrap();
    let bs = bad_csv.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["availability", "--path", bs], "bad.csv:3:3"),
        (vec!["plan", "--path", bs, "--strategy", "paper"], "bad.csv:3:3"),
        (
            vec![
                "plan",
                "--availability",
                bad_av.to_str().unwrap(),
                "--strategy",
                "paper",
            ],
            "runs.1",
        ),
        (
            vec![
                "plan",
                "--availability",
                bad_json.to_str().unwrap(),
                "--strategy",
                "paper",
            ],
            "line 2 column",
        ),
        (
            vec!["plan", "--availability", "/nonexistent/x.json", "--strategy", "paper"],
            "/nonexistent/x.json",
        ),
        (vec!["availability"], "--experiment"),
        (
            vec![
                "plan",
                "--experiment",
                "1",
                "--candidates",
                "4",
                "--strategy",
                "fixed",
                "--fixed",
                "2f",
            ],
            "candidate set",
        ),
    ];
    for (args, want) in cases {
        let (code, out, err) = ikpath(&args);
        assert_ne!(code, 0, "{args:?}");
        assert!(out.is_empty(), "{args:?}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(!err.contains("panicked"));
    }
    // clap rejects a source conflict and an unknown strategy (its own multi-line usage message).
    assert_ne!(
        ikpath(&[
            "plan",
            "--experiment",
            "1",
            "--availability",
            TABLE5,
            "--strategy",
            "paper"
        ])
        .0,
        0
    );
    assert_ne!(ikpath(&["plan", "--experiment", "1", "--strategy", "bogus"]).0, 0);
    assert_ne!(ikpath(&["availability", "--experiment", "5"]).0, 0);
}
