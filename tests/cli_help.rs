//! Every `--help` and `-h` of the binary is plain text for a terminal: no rustdoc or Markdown
//! syntax (link brackets, backticks, crate paths), which clap would otherwise copy from doc
//! comments. The subcommands are found by walking the help itself, so a new one is checked too.

use std::process::Command;

fn help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath")).args(args).output().unwrap();
    assert!(out.status.success(), "ikpath {args:?} exited {:?}", out.status.code());
    String::from_utf8(out.stdout).unwrap()
}

/// The subcommand names listed under `Commands:` in a help text (without clap's own `help`).
fn subcommands(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.trim_end() == "Commands:" {
            inside = true;
            continue;
        }
        if inside {
            if !line.starts_with("  ") {
                break;
            }
            let name = line.split_whitespace().next().unwrap_or("");
            if !name.is_empty() && name != "help" {
                out.push(name.to_string());
            }
        }
    }
    out
}

/// Every command path below the binary, the binary itself first.
fn command_paths() -> Vec<Vec<String>> {
    let mut todo = vec![Vec::<String>::new()];
    let mut all = Vec::new();
    while let Some(path) = todo.pop() {
        let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
        args.push("--help");
        for sub in subcommands(&help(&args)) {
            let mut p = path.clone();
            p.push(sub);
            todo.push(p);
        }
        all.push(path);
    }
    all
}

#[test]
fn every_help_is_plain_text() {
    let paths = command_paths();
    assert!(paths.len() >= 13, "found only {} commands: {paths:?}", paths.len());
    for path in &paths {
        for flag in ["--help", "-h"] {
            let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
            args.push(flag);
            let text = help(&args);
            for bad in ["[`", "`]", "](", "crate::", "`", "::"] {
                if let Some(line) = text.lines().find(|l| l.contains(bad)) {
                    panic!("ikpath {}: {bad:?} in the help text: {}", args.join(" "), line.trim());
                }
            }
        }
    }
}

#[test]
fn the_walk_finds_nested_subcommands() {
    let paths = command_paths();
    for want in [
        &["plan"][..],
        &["smooth"],
        &["survey", "position"],
        &["survey", "merge"],
        &["robots"],
    ] {
        assert!(paths.iter().any(|p| p == want), "{want:?} not among {paths:?}");
    }
}

#[test]
fn one_line_descriptions_name_what_each_command_does_now() {
    let top = help(&["--help"]);
    let line = |name: &str| {
        top.lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no line for {name} in the top-level help"))
            .to_string()
    };
    // `smooth` makes a whole timed trajectory, verified, in CSV or ROS form
    let smooth = line("smooth");
    assert!(smooth.contains("trajectory") && smooth.contains("ROS"), "{smooth}");
    assert!(!smooth.contains("per-switch"), "{smooth}");
    // each subcommand's own help opens with the same line the overview shows
    for name in [
        "fk",
        "ik",
        "availability",
        "plan",
        "smooth",
        "survey",
        "reproduce",
        "run",
        "robots",
    ] {
        let own = help(&[name, "--help"]);
        let first = own.lines().next().unwrap();
        assert!(
            line(name).ends_with(first),
            "{name}: overview {:?}, own help {first:?}",
            line(name)
        );
    }
}
