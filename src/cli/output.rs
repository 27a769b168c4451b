//! Output helpers shared by the subcommands: JSON to stdout, fixed float formatting for tables.

use anyhow::Result;
use serde::Serialize;

/// Prints one pretty JSON document on stdout.
pub fn print_json<T: Serialize>(value: &T) -> Result<()> {
    println!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}

/// Formats a number with fixed decimals (for human tables).
pub fn fixed(v: f64, decimals: usize) -> String {
    format!("{v:.decimals$}")
}
