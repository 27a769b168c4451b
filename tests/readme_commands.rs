//! Every command line of the README works as written, from the repository root and from an empty
//! temporary directory (the scenarios and the paper's data are compiled in), with the exit code the
//! README promises: 0 unless its trailing comment says `exits N`. What the commands write goes to a
//! temporary directory, never into the checkout. The README's `ik` pose is inside the default limits
//! on at least one branch.
//!
//! The lines are read from the README's `sh` blocks, so the README and this test cannot drift: a line
//! that is neither `ikpath ...` nor one of the `cargo` lines below fails the test until it is added
//! here. The examples the README's table names are run by `tests/examples_run.rs`; this test checks
//! that each one exists and is run there.
//!
//! Lines not run here, each with its reason: the test suite itself (`cargo test --release`, `.ci/test`)
//! and the Python install (`.ci/test` does it).

use std::path::{Path, PathBuf};
use std::process::Command;

/// One command line of the README.
#[derive(Debug, Clone)]
struct Line {
    /// 1-based line number in README.md.
    number: usize,
    /// The command as written, trailing comment removed.
    text: String,
    /// The exit code the README promises (`# exits N` in the trailing comment, else 0).
    exit: i32,
}

fn readme() -> String {
    std::fs::read_to_string(root().join("README.md")).unwrap()
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The command lines of the README's `sh` blocks.
fn readme_lines() -> Vec<Line> {
    parse(&readme())
}

/// The command lines of the `sh` blocks of a Markdown text.
fn parse(markdown: &str) -> Vec<Line> {
    let mut out = Vec::new();
    let mut in_sh = false;
    for (k, line) in markdown.lines().enumerate() {
        if line.starts_with("```") {
            in_sh = line.trim() == "```sh";
            continue;
        }
        if !in_sh || line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        let (cmd, comment) = match line.find(" #") {
            Some(i) => (&line[..i], &line[i + 2..]),
            None => (line, ""),
        };
        let exit = comment
            .split_once("exits ")
            .map(|(_, rest)| {
                let n: String = rest.chars().take_while(char::is_ascii_digit).collect();
                n.parse()
                    .unwrap_or_else(|_| panic!("README.md:{}: `exits` without a code", k + 1))
            })
            .unwrap_or(0);
        out.push(Line {
            number: k + 1,
            text: cmd.trim().to_string(),
            exit,
        });
    }
    out
}

/// How this test runs a README line.
#[derive(Debug, PartialEq)]
enum Action {
    /// `ikpath ARGS`, or `cargo run --release -- ARGS`: the binary with these arguments.
    Binary(Vec<String>),
    /// A line this test does not run, with the reason.
    Not(&'static str),
}

fn action(line: &Line) -> Action {
    let words: Vec<String> = line.text.split_whitespace().map(str::to_string).collect();
    if words.first().is_some_and(|w| w == "ikpath") {
        return Action::Binary(words[1..].to_vec());
    }
    if let Some(args) = line.text.strip_prefix("cargo run --release -- ") {
        return Action::Binary(args.split_whitespace().map(str::to_string).collect());
    }
    if line.text == "cargo test --release" || line.text == ".ci/test" {
        return Action::Not("the test suite this test is part of");
    }
    if line.text == "python3 -m venv .venv && .venv/bin/pip install ./python" {
        return Action::Not("installs the Python bindings; .ci/test installs and tests them the same way");
    }
    panic!(
        "README.md:{}: `{}` is neither an `ikpath` line nor a cargo line tests/readme_commands.rs knows: add it there",
        line.number, line.text
    );
}

/// The arguments with every output flag's value moved under `out_dir` (relative values only), and
/// `merge`'s folders (what earlier lines wrote) with them.
fn outputs_under(args: &[String], out_dir: &Path) -> Vec<String> {
    let merge = args.first().is_some_and(|a| a == "merge");
    let mut out = Vec::new();
    let mut next_is_output = false;
    for (i, a) in args.iter().enumerate() {
        let merged_folder = merge && i > 0 && !a.starts_with("--");
        if (next_is_output || merged_folder) && Path::new(a).is_relative() {
            out.push(out_dir.join(a).to_string_lossy().into_owned());
        } else {
            out.push(a.clone());
        }
        next_is_output = matches!(a.as_str(), "--out" | "--svg" | "--view" | "--db");
    }
    out
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-readme-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the README's binary lines from `cwd`, their outputs under `out_dir`; `full` also runs the
/// whole `reproduce` (`cargo run --release -- reproduce`, half a minute), which writes `report/` in
/// its working directory.
fn run_all(cwd: &Path, out_dir: &Path, full: bool) -> usize {
    let mut ran = 0;
    for line in readme_lines() {
        let args = match action(&line) {
            Action::Binary(args) => args,
            Action::Not(why) => {
                eprintln!("README.md:{}: not run here ({why}): {}", line.number, line.text);
                continue;
            }
        };
        let writes_report_here = args.first().is_some_and(|a| a == "reproduce") && !args.iter().any(|a| a == "--out");
        if writes_report_here && !full {
            continue;
        }
        let mut c = Command::new(env!("CARGO_BIN_EXE_ikpath"));
        if writes_report_here {
            // `report/` lands in the working directory: run it where that is the scratch directory
            c.current_dir(out_dir);
        } else {
            c.current_dir(cwd);
        }
        let out = c.args(outputs_under(&args, out_dir)).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(line.exit),
            "README.md:{}: `{}` from {} exited {:?}, the README says {}: {err}",
            line.number,
            line.text,
            cwd.display(),
            out.status.code(),
            line.exit
        );
        assert!(!err.contains("panicked"), "README.md:{}: {err}", line.number);
        if line.exit == 0 && args.iter().any(|a| a == "--json") {
            serde_json::from_slice::<serde_json::Value>(&out.stdout)
                .unwrap_or_else(|e| panic!("README.md:{}: stdout is not one JSON document: {e}", line.number));
        }
        ran += 1;
    }
    ran
}

#[test]
fn readme_commands_work_from_an_empty_directory() {
    let away = scratch("away");
    let ran = run_all(&away, &away, true);
    assert!(ran >= 10, "ran {ran} README commands");
    assert!(
        away.join("report/REPORT.md").is_file(),
        "the whole reproduce wrote no report"
    );
    let _ = std::fs::remove_dir_all(&away);
}

#[test]
fn readme_commands_work_from_the_repository_root_writing_elsewhere() {
    // the paths the README's commands write when run as written from the root
    let mut written: Vec<PathBuf> = vec![root().join("report")];
    for l in readme_lines() {
        if let Action::Binary(args) = action(&l) {
            for w in args
                .windows(2)
                .filter(|w| ["--out", "--svg", "--view"].contains(&w[0].as_str()))
            {
                written.push(root().join(&w[1]));
            }
        }
    }
    let absent: Vec<&PathBuf> = written.iter().filter(|p| !p.exists()).collect();
    let out = scratch("root-out");
    let ran = run_all(root(), &out, false);
    assert!(ran >= 9, "ran {ran} README commands");
    for p in absent {
        assert!(!p.exists(), "a README command wrote {} into the checkout", p.display());
    }
    // what they write when run as written is what .gitignore lists
    let ignore = std::fs::read_to_string(root().join(".gitignore")).unwrap();
    for w in ["/out/", "/plan.csv", "/traj.csv", "/traj.yaml", "/report/"] {
        assert!(ignore.lines().any(|l| l == w), ".gitignore lacks {w}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn output_flags_move_under_the_scratch_directory() {
    let args: Vec<String> = ["plan", "--out", "plan.csv", "--json", "--svg", "/abs/x"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let moved = outputs_under(&args, Path::new("/tmp/s"));
    assert_eq!(moved[2], Path::new("/tmp/s").join("plan.csv").to_string_lossy());
    assert_eq!(moved[5], "/abs/x", "absolute outputs are the README's own choice");
    assert_eq!(moved[3], "--json");
}

#[test]
fn sh_blocks_parse_with_exit_markers_and_unknown_lines_refused() {
    let md = "text\n```sh\n# a comment\nikpath fk --joints 0 0 0 0 0 0   # prints the pose\n\n\
              ikpath plan --experiment 9 --json    # exits 2: no such experiment\n```\n```text\nikpath no\n```\n";
    let lines = parse(md);
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert_eq!((lines[0].number, lines[0].exit), (4, 0));
    assert_eq!(lines[0].text, "ikpath fk --joints 0 0 0 0 0 0");
    assert_eq!((lines[1].number, lines[1].exit), (6, 2));
    assert_eq!(
        action(&lines[1]),
        Action::Binary(["plan", "--experiment", "9", "--json"].map(String::from).to_vec())
    );
    let unknown = Line {
        number: 1,
        text: "make all".into(),
        exit: 0,
    };
    assert!(std::panic::catch_unwind(|| action(&unknown)).is_err());
    // and every line of the real README is understood
    let real = readme_lines();
    assert!(real.iter().any(|l| l.text == "cargo run --release -- reproduce"));
    for l in &real {
        let _ = action(l);
    }
}

#[test]
fn readme_examples_exist_and_are_run() {
    let text = readme();
    let runner = std::fs::read_to_string(root().join("tests/examples_run.rs")).unwrap();
    let mut named = 0;
    // the README's table of examples: rows `| `cargo run [--release] --example NAME ...` | ... |`
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("| `cargo run")).collect();
    for part in rows.iter().filter_map(|r| r.split_once("--example ").map(|x| x.1)) {
        let name: String = part
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        assert!(
            root().join("examples").join(format!("{name}.rs")).is_file(),
            "the README names example {name}, which does not exist"
        );
        assert!(
            runner.contains(&format!("run(\"{name}\")")),
            "tests/examples_run.rs does not run example {name}"
        );
        named += 1;
    }
    assert!(named >= 1);
}

#[test]
fn readme_ik_pose_is_inside_the_default_limits_somewhere() {
    let ik = readme_lines()
        .into_iter()
        .find_map(|l| match action(&l) {
            Action::Binary(a) if a.first().map(String::as_str) == Some("ik") => Some(a),
            _ => None,
        })
        .expect("the README has an ik example");
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath")).args(&ik).output().unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let inside = v["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["within_limits"] == true)
        .count();
    assert!(
        inside >= 1,
        "the README's ik pose is outside the default limits on every branch"
    );
}

#[test]
fn readme_first_plan_is_feasible_and_its_first_smooth_verifies() {
    // a new user's first commands must show the method working, not an empty plan
    let first = |command: &str| {
        readme_lines()
            .into_iter()
            .find_map(|l| match action(&l) {
                Action::Binary(a) if a.first().map(String::as_str) == Some(command) => Some((l.number, a)),
                _ => None,
            })
            .unwrap_or_else(|| panic!("the README has no {command} line"))
    };
    let scratch_dir = scratch("first");
    for command in ["plan", "smooth"] {
        let (number, args) = first(command);
        assert!(
            args.iter().any(|a| a == "--json"),
            "README.md:{number}: the first {command} prints JSON"
        );
        let out = Command::new(env!("CARGO_BIN_EXE_ikpath"))
            .args(outputs_under(&args, &scratch_dir))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "README.md:{number}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        match command {
            "plan" => assert_eq!(v["feasible"], true, "README.md:{number}: the first plan is infeasible"),
            _ => assert_eq!(
                v["verified"]["ok"], true,
                "README.md:{number}: the first trajectory fails a check"
            ),
        }
    }
    let _ = std::fs::remove_dir_all(&scratch_dir);
}
