//! Running the `ikpath` binary from a test: exit code, stdout and stderr; its JSON; scratch files.

use std::process::Command;

/// Runs `ikpath ARGS` and returns (exit code, or -1 when killed by a signal; stdout; stderr).
pub fn ikpath(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath")).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Runs `ikpath ARGS`, which must exit 0, and parses the one JSON document it prints.
#[allow(dead_code)] // each test binary compiles its own copy of this module
pub fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = ikpath(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

/// `name` in a scratch directory of this test binary and process (created if missing).
#[allow(dead_code)]
pub fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-{}-{}", env!("CARGO_CRATE_NAME"), std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}
