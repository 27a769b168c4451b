//! The viewer pages ikpath's outputs write, in headless Chromium: `ikpath smooth --view`, and the
//! `viewer/` folder of `ikpath reproduce` (with `ikpath run --view`, which writes the same page).
//!
//! Each page is loaded at `?t=SECONDS` (SPEC 8.4) and its state compared with what ikpath wrote
//! beside it, not with the page's own data: the trajectory CSV of `smooth --out` and of the
//! report's `data/<scenario>/trajectories/`, the durations of the JSON summaries, and
//! `ikpath::kinematics::fk` of those joint vectors for the tool position (within 1e-6 m). The refusals of
//! `--view` (a name that is not HTML, an input, the file of `--out`, a page inside the report
//! folder, a suite) are checked on the command line.

#[path = "common/cli.rs"]
mod cli;
#[path = "viewer_support/mod.rs"]
mod viewer_support;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use ikpath::robot::Joints;
use ikpath::{kinematics::fk, robot::Robot};
use serde_json::Value;
use viewer_support::Browser;

/// The page's tool position agrees with ikpath's FK to this, metres.
const AGREE: f64 = 1e-6;

fn browser() -> &'static Browser {
    static B: OnceLock<Browser> = OnceLock::new();
    B.get_or_init(Browser::find)
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer_outputs").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A trajectory CSV (`time,q1..q6,qd1..qd6,qdd1..qdd6,segment`): times, joint vectors, segments.
struct Csv {
    time: Vec<f64>,
    q: Vec<Joints>,
    segment: Vec<String>,
}

fn read_csv(file: &Path) -> Csv {
    let text = std::fs::read_to_string(file).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("time,q1,q2,q3,q4,q5,q6,"));
    let mut out = Csv {
        time: Vec::new(),
        q: Vec::new(),
        segment: Vec::new(),
    };
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        out.time.push(f[0].parse().unwrap());
        out.q.push(std::array::from_fn(|k| f[1 + k].parse().unwrap()));
        out.segment.push(f.last().unwrap().to_string());
    }
    out
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Loads every query in parallel: the states in query order.
fn states(page: &Path, queries: &[String]) -> Vec<Value> {
    std::thread::scope(|sc| {
        let handles: Vec<_> = queries
            .iter()
            .map(|q| sc.spawn(move || browser().state(page, q)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    })
}

/// The state posed at `t` shows joints `q` (within `joint_tol` rad), and its tool where ikpath's
/// FK of the joints it shows puts it.
fn check(state: &Value, robot: &Robot, strategy: &str, duration: f64, t: f64, q: &Joints, joint_tol: f64) {
    assert_eq!(state["ready"], Value::Bool(true), "{state}");
    assert_eq!(state["strategy"].as_str(), Some(strategy));
    assert!(
        (state["time"].as_f64().unwrap() - t).abs() < 1e-12,
        "time {}",
        state["time"]
    );
    assert!(
        (state["duration"].as_f64().unwrap() - duration).abs() < 1e-9,
        "duration {} vs the summary's {duration}",
        state["duration"]
    );
    let shown = numbers(&state["joints"]);
    for k in 0..6 {
        assert!(
            (shown[k] - q[k]).abs() <= joint_tol,
            "{strategy} joint {} at t = {t}: page {} vs ikpath {}",
            k + 1,
            shown[k],
            q[k]
        );
    }
    let shown: Joints = std::array::from_fn(|k| shown[k]);
    let want = fk(robot, &shown).unwrap().position;
    let p = numbers(&state["tool_position"]);
    let err = ((p[0] - want.x).powi(2) + (p[1] - want.y).powi(2) + (p[2] - want.z).powi(2)).sqrt();
    assert!(
        err <= AGREE,
        "{strategy} tool at t = {t}: page {p:?} vs FK {want:?} ({err:e} m)"
    );
}

/// `ikpath smooth --view` writes the page of the trajectory it executes: at the sample times of
/// `--out` (at `--rate 50`, the display rate, every sample is the page's) and between two of them
/// (the page interpolates linearly), its joints are the CSV's and its tool is ikpath's FK of them;
/// the same command writes the same bytes.
#[test]
fn smooth_view_poses_the_arm_of_its_csv() {
    let dir = scratch("smooth");
    let (csv, page) = (dir.join("traj.csv"), dir.join("page.html"));
    let args = [
        "smooth",
        "--robot",
        "abb-irb2400-10",
        "--experiment",
        "3",
        "--points",
        "60",
        "--rate",
        "50",
        "--out",
        s(&csv),
        "--view",
        s(&page),
        "--json",
    ];
    let summary = cli::json(&args);
    let first = std::fs::read(&page).unwrap();
    cli::json(&args);
    assert_eq!(std::fs::read(&page).unwrap(), first, "the same command, the same page");
    let html = String::from_utf8(first).unwrap();
    assert!(html.len() < 2_000_000, "{} bytes", html.len());
    let duration = summary["duration"].as_f64().unwrap();
    let c = read_csv(&csv);
    let n = c.time.len();
    let robot = Robot::preset("abb-irb2400-10").unwrap();
    // (t, q at t)
    let mut cases: Vec<(f64, Joints)> = [n / 2, 4 * n / 5, n - 1].iter().map(|&k| (c.time[k], c.q[k])).collect();
    let k = n / 3;
    let t = 0.5 * (c.time[k] + c.time[k + 1]);
    cases.push((t, std::array::from_fn(|j| 0.5 * (c.q[k][j] + c.q[k + 1][j]))));
    let queries: Vec<String> = cases.iter().map(|(t, _)| format!("t={t:?}")).collect();
    let loaded = states(&page, &queries);
    for (state, (t, q)) in loaded.iter().zip(&cases) {
        check(state, &robot, "exact", duration, *t, q, 1e-12);
    }
    // the segment shown is the CSV's
    assert_eq!(loaded[0]["segment"].as_str(), Some(c.segment[n / 2].as_str()));
}

/// What `--view` refuses, before anything is computed, with a one-line message naming the flag.
#[test]
fn view_refuses_names_that_would_lose_a_file() {
    let dir = scratch("refuse");
    let path = dir.join("path.csv");
    std::fs::write(
        &path,
        "x,y,z,roll,pitch,yaw\n0.5,0,0.5,0,3.14,0\n0.5,0.01,0.5,0,3.14,0\n",
    )
    .unwrap();
    let smooth = |extra: &[&str]| {
        let mut args = vec!["smooth", "--path", s(&path), "--limits", "none"];
        args.extend_from_slice(extra);
        cli::ikpath(&args)
    };
    let html = dir.join("a.html");
    for (extra, says) in [
        (vec!["--view", s(&dir.join("a.csv"))], "name the file .html"),
        (vec!["--view", s(&path)], "name the file .html"),
        (vec!["--view", s(&html), "--out", s(&html)], "name the same file"),
    ] {
        let (code, _, err) = smooth(&extra);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains("--view") && err.contains(says), "{extra:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
    // an input file named .html is refused too
    let input = dir.join("path.html");
    std::fs::copy(&path, &input).unwrap();
    let (code, _, err) = cli::ikpath(&["smooth", "--path", s(&input), "--limits", "none", "--view", s(&input)]);
    assert_eq!(code, 2);
    assert!(err.contains("--view") && err.contains("input"), "{err}");
    assert!(!html.exists());
    // run: a page inside the report folder, a suite
    let out = dir.join("run");
    let (code, _, err) = cli::ikpath(&[
        "run",
        "exp1-n20-survey-c8",
        "--out",
        s(&out),
        "--view",
        s(&out.join("page.html")),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--view") && err.contains("report folder"), "{err}");
    let (code, _, err) = cli::ikpath(&["run", "random-survey-c8", "--out", s(&out), "--view", s(&html)]);
    assert_eq!(code, 2);
    assert!(err.contains("--view") && err.contains("suite"), "{err}");
    assert!(!out.exists() && !html.exists());
}

/// A scenario where the strategies differ, for the report's viewer folder.
const DIFFER: &str = r#"name = "view-exp1-n200"
description = "Experiment 1, n = 200, no joint limits, 8 candidates"
limits = "none"
candidates = "8"
criterion = "reconfiguration"
strategies = ["paper", "exact", "nearest"]
quick = true

[path]
experiment = 1
points = 200
"#;

/// A scenario where every strategy makes the same plan: no page.
const SAME: &str = r#"name = "view-exp2-n20"
description = "Experiment 2, n = 20, survey limits, 4 candidates"
limits = "survey"
candidates = "4"
strategies = ["exact", "fixed"]
quick = true

[path]
experiment = 2
points = 20
"#;

/// `reproduce` writes `viewer/<scenario>.html` for the scenario whose strategies differ, links it
/// from REPORT.md, writes the same bytes on a second run, and `ikpath run --view` writes the same
/// page; in Chromium each strategy's joints at the report's sample times are its trajectory CSV's
/// and its duration its summary's.
#[test]
fn reproduce_writes_a_page_per_scenario_whose_strategies_differ() {
    let dir = scratch("reproduce");
    let experiments = dir.join("experiments");
    std::fs::create_dir_all(&experiments).unwrap();
    std::fs::write(experiments.join("differ.toml"), DIFFER).unwrap();
    std::fs::write(experiments.join("same.toml"), SAME).unwrap();
    let report = |out: &Path| {
        let (code, _, err) = cli::ikpath(&[
            "reproduce",
            "--quick",
            "--no-survey",
            "--quiet",
            "--experiments",
            s(&experiments),
            "--out",
            s(out),
        ]);
        assert_eq!(code, 0, "{err}");
    };
    let (a, b) = (dir.join("a"), dir.join("b"));
    report(&a);
    report(&b);
    let pages: Vec<String> = std::fs::read_dir(a.join("viewer"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(
        pages,
        ["view-exp1-n200.html"],
        "a page only where the strategies differ"
    );
    let md = std::fs::read_to_string(a.join("REPORT.md")).unwrap();
    assert!(md.contains("(viewer/view-exp1-n200.html)"), "REPORT.md links the page");
    assert!(!md.contains("viewer/view-exp2-n20"));
    let page = a.join("viewer/view-exp1-n200.html");
    let bytes = std::fs::read(&page).unwrap();
    assert_eq!(
        bytes,
        std::fs::read(b.join("viewer/view-exp1-n200.html")).unwrap(),
        "deterministic"
    );
    println!("report viewer page: {} bytes", bytes.len());
    // `run --view` writes the same page through the same function
    let run_page = dir.join("run.html");
    let (code, _, err) = cli::ikpath(&[
        "run",
        s(&experiments.join("differ.toml")),
        "--out",
        s(&dir.join("run")),
        "--view",
        s(&run_page),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        std::fs::read(&run_page).unwrap(),
        bytes,
        "run --view writes the report's page"
    );

    let robot = Robot::akb_irv1();
    let data = a.join("data/view-exp1-n200");
    let mut queries = Vec::new();
    let mut cases = Vec::new();
    for (k, name) in ["paper", "exact", "nearest"].into_iter().enumerate() {
        let c = read_csv(&data.join(format!("trajectories/{name}.csv")));
        let summary: Value =
            serde_json::from_str(&std::fs::read_to_string(data.join(format!("smoothing/{name}.json"))).unwrap())
                .unwrap();
        let duration = summary["duration"].as_f64().unwrap();
        // the report samples at 50 Hz from 0; the page keeps the 50 Hz samples of the first
        // segment exactly (later ones from the segment's own start), and both ends
        let first_change = (1..c.time.len())
            .find(|&i| c.segment[i] != c.segment[i - 1])
            .unwrap_or(c.time.len());
        let n = c.time.len();
        // one strategy at its end, the others inside the first segment
        let at = if k == 1 { n - 1 } else { first_change / 2 };
        queries.push(format!("t={:?}&strategy={name}", c.time[at]));
        cases.push((name, duration, c.time[at], c.q[at], 1e-12));
        // anywhere else the page interpolates its own samples: close to the trajectory
        let later = (first_change + n) / 2;
        if k != 1 && later < n {
            queries.push(format!("t={:?}&strategy={name}", c.time[later]));
            cases.push((name, duration, c.time[later], c.q[later], 2e-3));
        }
    }
    for (state, (name, duration, t, q, tol)) in states(&page, &queries).iter().zip(&cases) {
        check(state, &robot, name, *duration, *t, q, *tol);
    }
}

/// The report's page of the paper's Experiment 4 (1000 points, five strategies executed in one
/// piece, capsules) stays under 5 MB, the bound of the viewer's caps.
#[test]
fn the_experiment_4_page_stays_under_5_mb() {
    let dir = scratch("exp4");
    let page = dir.join("exp4.html");
    let (code, _, err) = cli::ikpath(&[
        "run",
        "exp4-n1000-survey-c8",
        "--out",
        s(&dir.join("run")),
        "--view",
        s(&page),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(&page).unwrap();
    for name in ["\"paper\"", "\"exact\"", "\"nearest\""] {
        assert!(html.contains(&format!("\"name\":{name}")), "the page has {name}");
    }
    println!("Experiment 4 page: {} bytes", html.len());
    assert!(html.len() < 5_000_000, "{} bytes", html.len());
    // the same bytes as the report folder's copy
    assert_eq!(
        std::fs::read(dir.join("run/viewer/exp4-n1000-survey-c8.html")).unwrap(),
        html.as_bytes()
    );
}
