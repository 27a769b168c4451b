//! `ikpath = { default-features = false }` is the kinematics and planning library alone: its
//! dependency tree holds none of the binary's crates (clap, indicatif, anyhow) nor the SVG writer
//! (plotters), and the default build does hold them (so the check can fail).

use std::process::Command;

fn normal_tree(args: &[&str]) -> String {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "tree",
            "--offline",
            "-e",
            "normal",
            "--prefix",
            "none",
            "--format",
            "{p}",
        ])
        .args(args)
        .output()
        .expect("cargo runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn crates(tree: &str) -> Vec<String> {
    tree.lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(str::to_string)
        .collect()
}

const BINARY_ONLY: [&str; 4] = ["clap", "indicatif", "anyhow", "plotters"];

#[test]
fn library_alone_has_no_cli_or_plotting_dependency() {
    let lib = crates(&normal_tree(&["--no-default-features"]));
    assert!(lib.iter().any(|c| c == "nalgebra"), "the tree was read: {lib:?}");
    for c in BINARY_ONLY {
        assert!(!lib.iter().any(|x| x == c), "{c} is in the no-default-features tree");
    }
    let full = crates(&normal_tree(&[]));
    for c in BINARY_ONLY {
        assert!(full.iter().any(|x| x == c), "{c} is missing from the default tree");
    }
}

/// The `report` feature alone is the report writer without the command line: plotters, but neither
/// clap, indicatif nor anyhow (the progress bar and the argument parser belong to `cli`).
#[test]
fn report_feature_alone_has_plotters_but_no_cli_dependency() {
    let tree = crates(&normal_tree(&["--no-default-features", "--features", "report"]));
    assert!(tree.iter().any(|c| c == "plotters"), "{tree:?}");
    for c in ["clap", "indicatif", "anyhow"] {
        assert!(!tree.iter().any(|x| x == c), "{c} is in the report-only tree");
    }
}
