//! The binary works from any directory (the compiled-in files equal the repository's: unit tests
//! of `src/builtin.rs`):
//! `reproduce` with the built-in scenarios writes the same bytes as with `--experiments experiments`,
//! `run NAME` finds a built-in scenario, `plan --availability table5` the paper's Table 5.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh, empty temporary directory for this test process.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-builtin-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn ikpath(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ikpath"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(d: &Path, root: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, root, out);
            } else if !p.file_name().unwrap().to_string_lossy().starts_with("timings") {
                out.insert(p.strip_prefix(root).unwrap().to_path_buf(), std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

#[test]
fn reproduce_from_anywhere_equals_the_scenario_folder() {
    let away = scratch("reproduce");
    let out = ikpath(&away, &["reproduce", "--quick", "--out", "r"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let reference = scratch("reproduce-dir");
    let out = ikpath(
        root(),
        &[
            "reproduce",
            "--quick",
            "--experiments",
            "experiments",
            "--out",
            reference.join("r").to_str().unwrap(),
        ],
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (a, b) = (files(&away.join("r")), files(&reference.join("r")));
    assert!(a.len() > 20 && a.contains_key(Path::new("REPORT.md")), "{:?}", a.keys());
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (k, v) in &a {
        assert!(
            v == &b[k],
            "{} differs between built-in and folder scenarios",
            k.display()
        );
    }
    // A folder that is not there is an error naming it, exit 2.
    let out = ikpath(
        &away,
        &["reproduce", "--quick", "--experiments", "no-such-dir", "--out", "x"],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-dir"));
}

#[test]
fn run_finds_built_in_scenarios_by_name() {
    let away = scratch("run");
    let out = ikpath(&away, &["run", "--list"]);
    assert!(out.status.success());
    let list = String::from_utf8(out.stdout).unwrap();
    let scenarios = std::fs::read_dir(root().join("experiments"))
        .unwrap()
        .filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().ends_with(".toml"))
        .count();
    assert_eq!(list.lines().count(), scenarios);
    assert!(list.lines().any(|l| l.starts_with("table5 ")), "{list}");
    for arg in ["table5", "table5.toml", "experiments/table5.toml"] {
        let out = ikpath(&away, &["run", arg, "--out", "t5"]);
        assert!(out.status.success(), "{arg}: {}", String::from_utf8_lossy(&out.stderr));
        let md = std::fs::read_to_string(away.join("t5/REPORT.md")).unwrap();
        assert!(md.contains("table5"), "{arg}");
    }
    for arg in ["tabel5", "other/table5.toml"] {
        let out = ikpath(&away, &["run", arg, "--out", "t5"]);
        assert_eq!(out.status.code(), Some(2), "{arg}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains(arg) && err.trim().lines().count() == 1, "{err}");
    }
}

#[test]
fn plan_reads_the_papers_table5_from_anywhere() {
    let away = scratch("plan");
    for arg in ["table5", "baselines/data/table5.json"] {
        let out = ikpath(&away, &["plan", "--availability", arg, "--strategy", "paper", "--json"]);
        assert!(out.status.success(), "{arg}: {}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["points"], 1000);
        assert_eq!(v["label_switches"], 2);
    }
    // A file on disk wins over the built-in one of the same name.
    std::fs::create_dir_all(away.join("baselines/data")).unwrap();
    std::fs::write(
        away.join("baselines/data/table5.json"),
        r#"{"points": 3, "runs": {"1": [[1, 3]]}}"#,
    )
    .unwrap();
    let out = ikpath(
        &away,
        &["plan", "--availability", "baselines/data/table5.json", "--json"],
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["points"], 3);
}
