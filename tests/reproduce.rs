//! `ikpath reproduce --quick`: deterministic bytes, the library's numbers, valid figures; bad
//! scenario files fail with a message that names the file and the key.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::path::experiments::experiment;
use ikpath::plan::registry::{StrategyKind, StrategyOptions};
use ikpath::plan::{plan, Criterion, PlanSettings, Problem};
use ikpath::robot::{LimitSet, Robot};
use ikpath::timing::Timing;

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_ikpath"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

fn files(root: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(dir: &Path, root: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, root, out);
            } else {
                out.insert(p.strip_prefix(root).unwrap().to_path_buf(), std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(root, root, &mut out);
    out
}

fn quick_report(dir: &Path) {
    let _ = std::fs::remove_dir_all(dir);
    let out = bin().args(["reproduce", "--quick", "--out"]).arg(dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// Minimal well-formedness: every opened tag is closed in order (self-closing tags and the XML
/// declaration aside), and the document is one `<svg>` element.
fn well_formed(svg: &str) -> Result<(), String> {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = svg;
    let mut roots = 0;
    while let Some(i) = rest.find('<') {
        rest = &rest[i + 1..];
        let j = rest.find('>').ok_or("unclosed '<'")?;
        let tag = &rest[..j];
        rest = &rest[j + 1..];
        if tag.starts_with('?') || tag.starts_with('!') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            let open = stack.pop().ok_or(format!("</{name}> without an opening tag"))?;
            if open != name.trim() {
                return Err(format!("<{open}> closed by </{name}>"));
            }
        } else if !tag.ends_with('/') {
            let name = tag.split_whitespace().next().ok_or("empty tag")?.to_string();
            if stack.is_empty() {
                roots += 1;
                if name != "svg" {
                    return Err(format!("root element <{name}>"));
                }
            }
            stack.push(name);
        }
    }
    if !stack.is_empty() {
        return Err(format!("unclosed {stack:?}"));
    }
    if roots != 1 {
        return Err(format!("{roots} root elements"));
    }
    Ok(())
}

#[test]
fn quick_report_is_deterministic_valid_and_the_librarys() {
    let tmp = std::env::temp_dir().join(format!("ikpath-reproduce-{}", std::process::id()));
    let (a, b) = (tmp.join("a"), tmp.join("b"));
    quick_report(&a);
    quick_report(&b);
    let (fa, fb) = (files(&a), files(&b));
    assert_eq!(fa.keys().collect::<Vec<_>>(), fb.keys().collect::<Vec<_>>());
    let timing_files = [PathBuf::from("timings.json"), PathBuf::from("timings.md")];
    for (name, bytes) in &fa {
        if timing_files.contains(name) {
            continue;
        }
        assert!(bytes == &fb[name], "{} differs between two runs", name.display());
    }
    for t in &timing_files {
        assert!(fa.contains_key(t), "{} missing", t.display());
    }
    assert!(fa.contains_key(Path::new("REPORT.md")));
    // the industrial scenario is part of the quick report: its section, covered by the exact plan
    let report = std::str::from_utf8(&fa[Path::new("REPORT.md")]).unwrap();
    let weld = report
        .split("\n### ")
        .find(|s| s.starts_with("weld-box-kr10-c8-reconfiguration\n"))
        .expect("the weld scenario's section");
    assert!(weld.contains("KUKA KR 10 R1420"), "{weld}");
    assert!(weld.lines().any(|l| l.starts_with("| exact | yes | 0 |")), "{weld}");

    // every figure is a well-formed SVG document
    let svgs: Vec<_> = fa
        .iter()
        .filter(|(n, _)| n.extension().is_some_and(|x| x == "svg"))
        .collect();
    assert!(svgs.len() > 10, "only {} figures", svgs.len());
    for (name, bytes) in svgs {
        let text = std::str::from_utf8(bytes).unwrap();
        well_formed(text).unwrap_or_else(|e| panic!("{}: {e}", name.display()));
    }

    // the report's numbers are the library's: recompute one scenario's metrics table
    let robot = Robot::akb_irv1();
    let path = experiment(1, 20).unwrap();
    let av = Availability::compute(&robot, &path, LimitSet::Survey, CandidateSet::All8).unwrap();
    let dt = Timing::default().time_step(&path).unwrap();
    let settings = PlanSettings::for_robot(&robot, LimitSet::Survey, Criterion::Label, Some(dt)).unwrap();
    let table: serde_json::Value =
        serde_json::from_slice(&fa[Path::new("data/exp1-n20-survey-c8/metrics.json")]).unwrap();
    let rows = table.as_array().unwrap();
    assert_eq!(rows.len(), StrategyKind::ALL.len());
    for (row, kind) in rows.iter().zip(StrategyKind::ALL) {
        let p = plan(&*kind.build(&StrategyOptions::default()), &Problem::new(&av, &settings)).unwrap();
        assert_eq!(row["strategy"], kind.name());
        assert_eq!(row["label switches"], p.metrics.label_switches as u64);
        assert_eq!(row["reconfigurations"], p.metrics.reconfigurations.unwrap() as u64);
        let travel = row["joint travel (rad)"].as_f64().unwrap();
        assert!(
            (travel - p.metrics.joint_travel.unwrap()).abs() <= 5e-4,
            "{kind:?}: {travel}"
        );
        assert_eq!(row["feasible"], if p.metrics.feasible { "yes" } else { "no" });
    }
    // and the availability file is the library's availability
    let written = std::str::from_utf8(&fa[Path::new("data/exp1-n20-survey-c8/availability.json")]).unwrap();
    assert_eq!(written, av.to_json());
    let _ = std::fs::remove_dir_all(&tmp);
}

fn run_fails_naming(scenario: &str, needles: &[&str]) {
    let dir = std::env::temp_dir().join(format!("ikpath-bad-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.toml");
    std::fs::write(&file, scenario).unwrap();
    let out = bin()
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "accepted: {scenario}");
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("bad.toml"), "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
}

#[test]
fn bad_scenarios_name_the_file_and_key() {
    run_fails_naming("name = \"x\"\ncolour = 1\n[path]\nexperiment = 1\n", &["colour"]);
    run_fails_naming(
        "name = \"x\"\nrobot = \"nowhere.toml\"\n[path]\nexperiment = 1\n",
        &["nowhere.toml"],
    );
    run_fails_naming("name = \"x\"\n[path]\nexperiment = 5\n", &["path.experiment", "5"]);
    run_fails_naming("name = \"x\"\n[path]\nexperiment = 1\npoints = 1\n", &["path.points"]);
    run_fails_naming(
        "name = \"x\"\n[path]\nrandom = { seed = 1, count = 0, points = 10 }\n",
        &["random.count"],
    );
    run_fails_naming(
        "name = \"x\"\n[path]\nexperiment = 1\navailability = \"t.json\"\n",
        &["exactly one"],
    );
    run_fails_naming("name = \"x\"\nlimits = \"loose\"\n[path]\nexperiment = 1\n", &["loose"]);
}

#[test]
fn every_shipped_scenario_loads() {
    let all =
        ikpath::report::scenario::Scenario::load_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/experiments")).unwrap();
    // Experiments 1-4 x n in {20, 1000} x {table1, survey} x {4, 8}, Table 5, >= 100-path suites.
    for e in 1..=4 {
        for n in [20, 1000] {
            for lim in ["table1", "survey"] {
                for c in [4, 8] {
                    let name = format!("exp{e}-n{n}-{lim}-c{c}");
                    assert!(all.iter().any(|s| s.name == name), "{name} missing");
                }
            }
        }
    }
    assert!(all.iter().any(|s| s.name == "table5"));
    let suites = all
        .iter()
        .filter(|s| matches!(s.source, ikpath::report::scenario::PathSource::Random { count, .. } if count >= 100))
        .count();
    assert!(suites >= 1);
}
