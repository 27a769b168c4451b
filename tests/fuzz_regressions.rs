//! Every input a fuzz target (`fuzz/`) ever failed on, kept in `tests/data/fuzz_regressions/` as
//! `<target>-<hash>.<ext>` (the raw bytes libFuzzer saved), replayed here under the target's own
//! property so that stable CI guards each fix: no panic, and an error is one line starting with the
//! file name. `fuzz/README.md` lists the findings.

use std::path::{Path, PathBuf};

use ikpath::candidates::Availability;
use ikpath::path::io::{parse_csv, parse_json};
use ikpath::report::scenario::Scenario;

fn files(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz_regressions");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(&format!("{target}-")))
        })
        .collect();
    v.sort();
    v
}

/// The targets' shared property on an error: one line, starting with `origin`.
fn one_line_naming(msg: &str, origin: &str) {
    assert!(msg.starts_with(origin), "{msg}");
    assert!(!msg.contains('\n') && !msg.contains('\r'), "{msg:?}");
}

fn text(p: &Path) -> String {
    String::from_utf8_lossy(&std::fs::read(p).unwrap()).into_owned()
}

#[test]
fn availability_json_findings() {
    let f = files("availability_json");
    assert!(f.len() >= 2);
    for p in f {
        match Availability::parse_json(&text(&p), "fuzz.json") {
            Ok(a) => assert_eq!(Availability::parse_json(&a.to_json(), "back.json").unwrap(), a),
            Err(e) => one_line_naming(&e.to_string(), "fuzz.json: "),
        }
    }
}

#[test]
fn path_findings() {
    for p in files("path_csv") {
        if let Err(e) = parse_csv(&text(&p), "fuzz.csv") {
            one_line_naming(&e.to_string(), "fuzz.csv:");
        }
    }
    for p in files("path_json") {
        if let Err(e) = parse_json(&text(&p), "fuzz.json") {
            one_line_naming(&e.to_string(), "fuzz.json:");
        }
    }
}

#[test]
fn scenario_toml_findings() {
    for p in files("scenario_toml") {
        if let Err(e) = Scenario::from_toml_str(&text(&p), "no-such-dir/fuzz.toml".as_ref()) {
            one_line_naming(&e.to_string(), "no-such-dir/fuzz.toml: ");
        }
    }
}
