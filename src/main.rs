//! The `ikpath` command line: parse, call the library, print. All logic lives in the library.

use std::process::ExitCode;

mod cli;

fn main() -> ExitCode {
    match cli::run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("ikpath: error: {e:#}");
            ExitCode::from(2)
        }
    }
}
