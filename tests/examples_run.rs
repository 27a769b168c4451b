//! Runs every program of `examples/` and checks the correctness witness it prints, so the examples
//! the README points to keep working. `cargo test` builds the examples next to the binary
//! (`target/<profile>/examples/`) before it runs any test; a run of this file alone
//! (`cargo test --test examples_run`) does not build them, and then each check says it skipped,
//! except under CI (`CI` set), where a missing example is a failure.

use std::path::PathBuf;
use std::process::Command;

/// The built example `name`, if cargo built it in this profile.
fn example(name: &str) -> Option<PathBuf> {
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_ikpath"));
    let p = bin
        .parent()?
        .join("examples")
        .join(format!("{name}{}", std::env::consts::EXE_SUFFIX));
    p.is_file().then_some(p)
}

/// Runs example `name` and returns its stdout, or `None` (skipped) when it was not built.
fn run(name: &str) -> Option<String> {
    let Some(p) = example(name) else {
        assert!(
            std::env::var_os("CI").is_none(),
            "example {name} was not built (cargo test builds examples)"
        );
        eprintln!("skipped: example {name} not built; run `cargo test` (all targets) or `cargo build --examples`");
        return None;
    };
    let out = Command::new(&p).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "{}: {:?}\n{stdout}\n{stderr}",
        p.display(),
        out.status
    );
    Some(stdout)
}

#[test]
fn ik_at_pose_prints_all_branches_with_fk_residuals() {
    let Some(out) = run("ik_at_pose") else { return };
    for label in ["1 ", "2 ", "3 ", "4 ", "1f", "2f", "3f", "4f"] {
        assert!(out.lines().any(|l| l.trim_start().starts_with(label)), "{label}: {out}");
    }
    assert!(out.contains("worst FK residual"), "{out}");
}

#[test]
fn plan_csv_path_plans_with_exact_and_paper() {
    let Some(out) = run("plan_csv_path") else { return };
    assert!(out.contains("read 50 points"), "{out}");
    assert!(
        out.lines().any(|l| l.starts_with("exact ")) && out.lines().any(|l| l.starts_with("paper ")),
        "{out}"
    );
    assert!(out.contains("exact status Optimal"), "{out}");
}

#[test]
fn smooth_plan_verifies_its_trajectory() {
    let Some(out) = run("smooth_plan") else { return };
    assert!(out.contains("verified: ok true"), "{out}");
    assert!(!out.contains("failed:"), "{out}");
}

#[test]
fn compare_suite_exact_never_loses() {
    let Some(out) = run("compare_suite") else { return };
    let rows: Vec<&str> = out.lines().filter(|l| l.starts_with("exact vs ")).collect();
    assert_eq!(rows.len(), 2, "{out}");
    assert!(rows.iter().all(|r| r.contains("loss   0")), "{out}");
}
