//! Output helpers shared by the subcommands: JSON to stdout, fixed float formatting for tables.
//!
//! Everything the subcommands print on stdout goes through [`write_out`] (directly or through the
//! `outln!` / `out!` macros, the `println!` / `print!` of this CLI): it writes to the locked stdout
//! and returns the I/O error instead of panicking the way `println!` does when stdout is a closed
//! pipe (`ikpath ik --json | head -1`). `main` turns a broken pipe into a clean, silent exit
//! ([`is_broken_pipe`]).

use std::io::Write;

use anyhow::Result;
use serde::Serialize;

/// Writes formatted text to the locked stdout; an I/O error (a closed pipe) is returned, not a panic.
pub fn write_out(args: std::fmt::Arguments<'_>) -> std::io::Result<()> {
    std::io::stdout().lock().write_fmt(args)
}

/// `println!` for the CLI: writes a line to stdout through [`write_out`] and propagates its error
/// with `?` (so it is usable in functions returning `anyhow::Result`).
macro_rules! outln {
    () => {
        $crate::cli::output::write_out(format_args!("\n"))?
    };
    ($($arg:tt)*) => {
        $crate::cli::output::write_out(format_args!("{}\n", format_args!($($arg)*)))?
    };
}

/// `print!` for the CLI, as [`outln!`] without the newline.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::output::write_out(format_args!($($arg)*))?
    };
}

pub(crate) use {out, outln};

/// Prints one pretty JSON document on stdout.
pub fn print_json<T: Serialize>(value: &T) -> Result<()> {
    let text = serde_json::to_string_pretty(value)?;
    let mut stdout = std::io::stdout().lock();
    stdout.write_all(text.as_bytes())?;
    stdout.write_all(b"\n")?;
    stdout.flush()?;
    Ok(())
}

/// Whether an error is (caused by) a write to a closed pipe: the reader went away, which is not a
/// failure of ikpath (`ikpath ... | head`).
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// Formats a number with fixed decimals (for human tables).
pub fn fixed(v: f64, decimals: usize) -> String {
    format!("{v:.decimals$}")
}
