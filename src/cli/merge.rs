//! `ikpath merge`: the shard folders of one suite into the report of the whole suite.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;

use crate::report::ReproduceSettings;

/// Arguments of `ikpath merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The folders of ikpath run SCENARIO --shard K/N, every shard of one suite once, in any order.
    #[arg(required = true, value_name = "DIR")]
    dirs: Vec<PathBuf>,
    /// The report folder of the whole suite: the report one run of it writes, byte for byte apart
    /// from timings.json, timings.md and the manifest.
    #[arg(long)]
    out: PathBuf,
    /// Append the merged suite's rows to this SQLite results database (created when absent).
    #[arg(long, value_name = "FILE.sqlite")]
    db: Option<PathBuf>,
    /// No closing line on stderr.
    #[arg(long)]
    quiet: bool,
}

/// `ikpath merge DIR... --out DIR`.
pub fn merge(a: MergeArgs) -> Result<ExitCode> {
    let settings = ReproduceSettings {
        out: a.out.clone(),
        survey: false,
        commit: super::report::commit(),
        db: a.db,
        ..ReproduceSettings::default()
    };
    let files = crate::report::shard::merge_dirs(&a.dirs, &settings)?;
    if !a.quiet {
        eprintln!(
            "ikpath: merged {} shards; wrote {} files; the report is {}",
            a.dirs.len(),
            files.len(),
            a.out.join("REPORT.md").display()
        );
    }
    Ok(ExitCode::SUCCESS)
}
