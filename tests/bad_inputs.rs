//! The bad-input corpus: every malformed file kind the parsers accept, each with the exact one-line
//! error it must produce, through the library and through the command line.
//!
//! - `tests/data/bad_paths/*.{csv,json}` (path files) and `tests/data/bad_availability/*.json`
//!   (availability files): CSV and JSON have no comments, so each file `F` has a sidecar `F.expected`
//!   whose first line is the expected message.
//! - `tests/data/bad_scenarios/*.toml`: the first line is `# expect: <message>`, as in
//!   `tests/data/bad_robots/`.
//!
//! In both, `{path}` stands for the file's path as given to the parser and `{dir}` for its folder. The CLI test runs
//! `ikpath plan --path F --strategy exact` (paths) and `ikpath plan --availability F --strategy paper`
//! (availability) and asserts a non-zero exit, exactly `ikpath: error: <message>` on stderr, nothing
//! on stdout and no panic. The binary has no subcommand that reads scenario files yet, so scenarios
//! are checked through the library only.

use std::path::{Path, PathBuf};
use std::process::Command;

use ikpath::candidates::Availability;
use ikpath::report::Scenario;
use ikpath::Error;

fn data(dir: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(dir)
}

/// (file, expected message) for every file of `dir` with one of `exts`, sorted.
fn cases(dir: &str, exts: &[&str]) -> Vec<(PathBuf, String)> {
    let mut out: Vec<(PathBuf, String)> = std::fs::read_dir(data(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| exts.iter().any(|e| x == *e)))
        .map(|p| {
            let expect = if p.extension().is_some_and(|x| x == "toml") {
                let text = std::fs::read_to_string(&p).unwrap();
                let first = text.lines().next().unwrap_or_default().to_string();
                first
                    .strip_prefix("# expect: ")
                    .unwrap_or_else(|| panic!("{}: no '# expect:' line", p.display()))
                    .to_string()
            } else {
                let side = PathBuf::from(format!("{}.expected", p.display()));
                let text = std::fs::read_to_string(&side)
                    .unwrap_or_else(|e| panic!("{}: no sidecar {} ({e})", p.display(), side.display()));
                text.lines().next().unwrap_or_default().to_string()
            };
            let expect = expect
                .replace("{path}", &p.display().to_string())
                .replace("{dir}", &p.parent().unwrap().display().to_string());
            (p, expect)
        })
        .collect();
    out.sort();
    out
}

/// Runs `parse` on every case; collects every mismatch, so one run lists them all.
fn check_all(cases: &[(PathBuf, String)], parse: impl Fn(&Path) -> Result<(), Error>) {
    let mut wrong = Vec::new();
    for (path, expect) in cases {
        match parse(path) {
            Ok(()) => wrong.push(format!("{}: accepted, expected error {expect}", path.display())),
            Err(e) => {
                let msg = e.to_string();
                if std::env::var_os("IKPATH_PRINT_ERRORS").is_some() {
                    eprintln!("{}\t{msg}", path.display());
                }
                if msg != *expect {
                    wrong.push(format!("{}:\n  got      {msg}\n  expected {expect}", path.display()));
                }
                assert!(!msg.contains('\n'), "multi-line message: {msg}");
            }
        }
    }
    assert!(wrong.is_empty(), "\n{}", wrong.join("\n"));
}

fn path_cases() -> Vec<(PathBuf, String)> {
    cases("bad_paths", &["csv", "json"])
}

fn availability_cases() -> Vec<(PathBuf, String)> {
    cases("bad_availability", &["json"])
}

fn scenario_cases() -> Vec<(PathBuf, String)> {
    cases("bad_scenarios", &["toml"])
}

#[test]
fn every_bad_path_file_gives_its_exact_error() {
    let c = path_cases();
    assert!(c.len() >= 24, "only {} cases", c.len());
    check_all(&c, |p| ikpath::path::io::read(p).map(|_| ()));
    for (p, _) in &c {
        assert!(
            matches!(ikpath::path::io::read(p), Err(Error::PathFile { .. })),
            "{}",
            p.display()
        );
    }
}

#[test]
fn every_bad_availability_file_gives_its_exact_error() {
    let c = availability_cases();
    assert!(c.len() >= 20, "only {} cases", c.len());
    check_all(&c, |p| Availability::read_json(p).map(|_| ()));
    for (p, _) in &c {
        assert!(
            matches!(Availability::read_json(p), Err(Error::InputFile { .. })),
            "{}",
            p.display()
        );
    }
}

#[test]
fn every_bad_scenario_file_gives_its_exact_error() {
    let c = scenario_cases();
    assert!(c.len() >= 25, "only {} cases", c.len());
    check_all(&c, |p| Scenario::from_file(p).map(|_| ()));
    for (p, _) in &c {
        assert!(
            matches!(Scenario::from_file(p), Err(Error::InputFile { .. })),
            "{}",
            p.display()
        );
    }
}

/// Runs the binary; returns (exit code, stdout, stderr).
fn ikpath(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath")).args(args).output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn check_cli(cases: &[(PathBuf, String)], args: impl Fn(&str) -> Vec<String>) {
    let mut wrong = Vec::new();
    for (path, expect) in cases {
        let p = path.display().to_string();
        let a = args(&p);
        let (code, stdout, stderr) = ikpath(&a.iter().map(String::as_str).collect::<Vec<_>>());
        let want = format!("ikpath: error: {expect}\n");
        if code.unwrap_or(0) == 0 || !stdout.is_empty() || stderr != want || stderr.contains("panicked") {
            wrong.push(format!(
                "ikpath {}: exit {code:?}\n  stdout {stdout:?}\n  stderr {stderr:?}\n  want   {want:?}",
                a.join(" ")
            ));
        }
        assert!(stderr.contains(&p), "{stderr}");
    }
    assert!(wrong.is_empty(), "\n{}", wrong.join("\n"));
}

#[test]
fn cli_rejects_every_bad_path_file_with_its_message() {
    check_cli(&path_cases(), |p| {
        ["plan", "--path", p, "--strategy", "exact"].map(String::from).to_vec()
    });
}

#[test]
fn cli_rejects_every_bad_availability_file_with_its_message() {
    check_cli(&availability_cases(), |p| {
        ["plan", "--availability", p, "--strategy", "paper"]
            .map(String::from)
            .to_vec()
    });
}

/// A file that does not exist: an I/O error naming it, from both the library and the CLI.
#[test]
fn missing_files_are_named() {
    let p = data("bad_paths").join("no-such-file.csv");
    let e = ikpath::path::io::read(&p).unwrap_err();
    assert!(matches!(e, Error::Io { .. }));
    assert!(e.to_string().starts_with(&format!("{}: ", p.display())), "{e}");
    let (code, stdout, stderr) = ikpath(&["plan", "--path", p.to_str().unwrap(), "--strategy", "exact"]);
    assert_eq!(code, Some(2));
    assert!(stdout.is_empty());
    assert!(
        stderr.starts_with(&format!("ikpath: error: {}: ", p.display())),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
}

/// Point counts far beyond any real path are refused with the field named before anything is
/// allocated (a `points` of 10^18 in an availability file used to abort on a capacity overflow).
#[test]
fn huge_point_counts_are_refused_not_allocated() {
    let e = ikpath::path::experiments::experiment(1, 1 << 40).unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "invalid setting points = {}: at most 10000000 points (tol::MAX_POINTS)",
            1u64 << 40
        )
    );
    assert_eq!(ikpath::tol::MAX_POINTS, 10_000_000);
    let (code, stdout, stderr) = ikpath(&["availability", "--experiment", "1", "--points", "1000000000000"]);
    assert_eq!(code, Some(2));
    assert!(stdout.is_empty());
    assert_eq!(
        stderr,
        "ikpath: error: invalid setting points = 1000000000000: at most 10000000 points (tol::MAX_POINTS)\n"
    );
    let runs = std::collections::BTreeMap::new();
    assert!(Availability::from_runs(ikpath::candidates::CandidateSet::Paper4, usize::MAX, &runs).is_err());
    assert!(Availability::random(1, usize::MAX, ikpath::candidates::CandidateSet::Paper4, 3).is_err());
}
