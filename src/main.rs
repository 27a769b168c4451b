//! The `ikpath` command line: parse, call the library, print. All logic lives in the library.

use std::process::ExitCode;

mod cli;

fn main() -> ExitCode {
    match cli::run() {
        Ok(code) => code,
        // The reader of stdout went away (`ikpath ... | head`): not a failure, nothing to report.
        Err(e) if cli::output::is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            // One line, at most limits::MAX_MESSAGE_CHARS characters, whatever the input held.
            let message = format!("{e:#}");
            eprintln!(
                "ikpath: error: {}",
                ikpath::error::clip(&message, ikpath::limits::MAX_MESSAGE_CHARS - "ikpath: error: ".len())
            );
            ExitCode::from(2)
        }
    }
}
