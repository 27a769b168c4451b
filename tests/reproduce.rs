//! `ikpath reproduce --quick`: deterministic bytes, the library's numbers, valid figures; bad
//! scenario files fail with a message that names the file and the key.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::execute::strategy;
use ikpath::path::experiments::experiment;
use ikpath::plan::Timing;
use ikpath::plan::{plan, Criterion, PlanSettings, Problem};
use ikpath::plan::{StrategyKind, StrategyOptions};
use ikpath::robot::{LimitSet, Robot};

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
    // the suite that executes its plans has its executed-seconds table, with the time plan in it
    let executed: serde_json::Value =
        serde_json::from_slice(&fa[Path::new("data/random-survey-c8/executed.json")]).unwrap();
    let plans: Vec<&str> = executed
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["plan"].as_str().unwrap())
        .collect();
    assert!(plans.contains(&"paper") && plans.contains(&"exact (time)"), "{plans:?}");
    // the industrial scenario is part of the quick report: its section, covered by the exact plan
    let report = std::str::from_utf8(&fa[Path::new("REPORT.md")]).unwrap();
    // its own section (the strategies differ on it)
    let weld = report
        .split("\n#### ")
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
        let p = plan(
            &*strategy(kind, &StrategyOptions::default()),
            &Problem::new(&av, &settings),
        )
        .unwrap();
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
    let all = ikpath::report::Scenario::load_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/experiments")).unwrap();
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
        .filter(|s| matches!(s.source, ikpath::report::PathSource::Random { count, .. } if count >= 100))
        .count();
    assert!(suites >= 1);
}

/// The report opens with its summary, embeds its figures with a numbered caption under each, and
/// every figure or file it names exists.
#[test]
fn report_opens_with_a_summary_and_captions_every_figure() {
    let dir = std::env::temp_dir().join(format!("ikpath-reproduce-layout-{}", std::process::id()));
    quick_report(&dir);
    let md = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
    let sections: Vec<&str> = md.lines().filter(|l| l.starts_with("## ")).collect();
    assert_eq!(sections.first(), Some(&"## 1. Summary"), "{sections:?}");
    let summary = &md[md.find("## 1. Summary").unwrap()..md.find("## 2.").unwrap()];
    assert!(summary.contains("exact"), "{summary}");
    let lines: Vec<&str> = md.lines().collect();
    let mut embedded = 0;
    for (k, l) in lines.iter().enumerate() {
        if let Some(rest) = l.strip_prefix("![") {
            let target = &rest[rest.find("](").unwrap() + 2..rest.rfind(')').unwrap()];
            assert!(dir.join(target).is_file(), "embedded figure {target} missing");
            embedded += 1;
            assert!(
                lines[k + 1].starts_with(&format!("*Figure {embedded}. ")),
                "no caption under {target}: {}",
                lines[k + 1]
            );
        }
    }
    assert!(embedded >= 5, "{embedded} embedded figures");
    // every link to a file of the report resolves
    for part in md.split("](").skip(1) {
        let target = &part[..part.find(')').unwrap()];
        if !target.starts_with("http") {
            assert!(dir.join(target).exists(), "link to {target} does not resolve");
        }
    }
    // the summary's figure is the first one
    assert!(summary.contains("](figures/summary.svg)"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The summary table's numbers obey what the planners promise: the exact plan minimising
/// reconfigurations has no more of them than any other strategy covering as many points, and the
/// verdict column says what the numbers say.
#[test]
fn summary_table_is_consistent_with_optimality() {
    let dir = std::env::temp_dir().join(format!("ikpath-reproduce-summary-{}", std::process::id()));
    quick_report(&dir);
    let rows: Vec<serde_json::Value> =
        serde_json::from_slice(&std::fs::read(dir.join("data/summary-experiments.json")).unwrap()).unwrap();
    assert!(!rows.is_empty());
    let mut groups: Vec<Vec<&serde_json::Value>> = Vec::new();
    for r in &rows {
        if r["experiment"] != "" {
            groups.push(Vec::new());
        }
        groups.last_mut().unwrap().push(r);
    }
    let n = |r: &serde_json::Value, k: &str| r[k].as_u64().unwrap();
    for g in &groups {
        let paper = g.iter().find(|r| r["strategy"] == "paper").unwrap();
        for r in g {
            let expected = match (n(r, "uncovered points"), n(r, "reconfigurations"))
                .cmp(&(n(paper, "uncovered points"), n(paper, "reconfigurations")))
            {
                std::cmp::Ordering::Less => "win",
                std::cmp::Ordering::Equal => "tie",
                std::cmp::Ordering::Greater => "loss",
            };
            if r["strategy"] != "paper" {
                assert_eq!(r["against the paper"], expected, "{r}");
            }
        }
        // the seconds saved are the paper's executed seconds minus the plan's
        let secs = |r: &serde_json::Value| r["executed (s)"].as_f64();
        for r in g {
            if let (Some(x), Some(p), Some(d)) = (secs(r), secs(paper), r["seconds saved vs paper"].as_f64()) {
                assert!((p - x - d).abs() <= 0.011, "{r}");
            }
        }
        if let Some(best) = g.iter().find(|r| r["strategy"] == "exact (reconfiguration)") {
            for r in g {
                if n(r, "uncovered points") == n(best, "uncovered points") {
                    assert!(n(best, "reconfigurations") <= n(r, "reconfigurations"), "{best} vs {r}");
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every suite's totals obey the exact planner's optimality: it leaves no more points uncovered than
/// any strategy and, where a strategy leaves as many uncovered in all (so as many on every path), it
/// has no more of its criterion's count; and the totals are the sums of the per-path file.
#[test]
fn suite_totals_are_sums_and_exact_is_never_behind() {
    let dir = std::env::temp_dir().join(format!("ikpath-reproduce-totals-{}", std::process::id()));
    quick_report(&dir);
    let summary: Vec<serde_json::Value> =
        serde_json::from_slice(&std::fs::read(dir.join("data/summary-suites.json")).unwrap()).unwrap();
    let mut checked = 0;
    for entry in std::fs::read_dir(dir.join("data")).unwrap() {
        let d = entry.unwrap().path();
        let Ok(bytes) = std::fs::read(d.join("totals.json")) else {
            continue;
        };
        let name = d.file_name().unwrap().to_str().unwrap().to_string();
        let rows: Vec<serde_json::Value> = serde_json::from_slice(&bytes).unwrap();
        let paths: Vec<serde_json::Value> =
            serde_json::from_slice(&std::fs::read(d.join("paths.json")).unwrap()).unwrap();
        let criterion = &summary
            .iter()
            .find(|r| r["suite"] == name.as_str())
            .expect("suite in the summary")["criterion"];
        let primary = if criterion == "label" {
            "label switches"
        } else {
            "reconfigurations"
        };
        let n = |r: &serde_json::Value, k: &str| r[k].as_u64();
        let exact = rows.iter().find(|r| r["strategy"] == "exact").expect("exact row");
        for r in &rows {
            let s = r["strategy"].as_str().unwrap();
            // the per-path file's columns: `<strategy> switches` is the primary count
            let planned: Vec<&serde_json::Value> =
                paths.iter().filter(|p| !p[format!("{s} switches")].is_null()).collect();
            assert_eq!(n(r, "paths planned"), Some(planned.len() as u64), "{name} {s}");
            let sum = |k: &str| {
                planned
                    .iter()
                    .map(|p| p[format!("{s} {k}")].as_u64().unwrap())
                    .sum::<u64>()
            };
            assert_eq!(n(r, "uncovered points"), Some(sum("uncovered")), "{name} {s}");
            assert_eq!(n(r, primary), Some(sum("switches")), "{name} {s}: {primary}");
            if n(r, "paths planned") != n(exact, "paths planned") {
                continue;
            }
            assert!(
                n(exact, "uncovered points") <= n(r, "uncovered points"),
                "{name}: exact vs {s}"
            );
            if n(exact, "uncovered points") == n(r, "uncovered points") {
                assert!(n(exact, primary) <= n(r, primary), "{name}: exact vs {s} on {primary}");
            }
        }
        checked += 1;
    }
    assert!(checked >= 1, "no suite totals written");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The progress bar is drawn on a terminal only: with stderr a pipe, `reproduce` writes its one
/// closing line; with `--quiet`, nothing; on a pseudo-terminal (util-linux `script`, where present)
/// the bar with its step count, and with `--quiet` nothing there either.
#[test]
fn progress_bar_only_on_a_terminal_and_never_with_quiet() {
    let dir = std::env::temp_dir().join(format!("ikpath-reproduce-progress-{}", std::process::id()));
    let out_dir = dir.join("r");
    let run = |quiet: bool| {
        let mut c = bin();
        c.args(["reproduce", "--quick", "--no-survey", "--out"]).arg(&out_dir);
        if quiet {
            c.arg("--quiet");
        }
        let o = c.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        (
            String::from_utf8(o.stdout).unwrap(),
            String::from_utf8(o.stderr).unwrap(),
        )
    };
    let (stdout, stderr) = run(false);
    assert_eq!(stdout, "");
    assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    assert!(
        stderr.starts_with("ikpath: wrote ") && !stderr.contains("steps"),
        "{stderr:?}"
    );
    assert_eq!(run(true), (String::new(), String::new()));

    let script = Path::new("/usr/bin/script");
    if !script.is_file() {
        eprintln!("skipped the terminal half: no /usr/bin/script");
        let _ = std::fs::remove_dir_all(&dir);
        return;
    }
    let on_terminal = |quiet: &str| {
        let cmd = format!(
            "{} reproduce --quick --no-survey {quiet} --out {}",
            env!("CARGO_BIN_EXE_ikpath"),
            out_dir.display()
        );
        let o = Command::new(script)
            .args(["-qec", &cmd, "/dev/null"])
            .env("COLUMNS", "100")
            .output()
            .unwrap();
        assert!(o.status.success(), "{o:?}");
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let shown = on_terminal("");
    assert!(shown.contains("reproduce [") && shown.contains("steps"), "{shown:?}");
    let quick_steps = shown.matches(" steps ").count();
    assert!(quick_steps >= 2, "the bar advanced: {shown:?}");
    assert!(shown.contains("ikpath: wrote "), "{shown:?}");
    let quiet = on_terminal("--quiet");
    assert!(!quiet.contains("steps") && !quiet.contains("ikpath:"), "{quiet:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
