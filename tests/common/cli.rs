//! Running the `ikpath` binary from a test: exit code, stdout and stderr.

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
