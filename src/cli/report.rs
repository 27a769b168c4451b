//! `ikpath reproduce` and `ikpath run`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;

use ikpath::report::reproduce::{reproduce as run_reproduce, run_file, ReproduceSettings};

/// Arguments of `ikpath reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Reduced run for CI: scenarios marked `quick = true`, small random suites, a small survey grid.
    #[arg(long)]
    quick: bool,
    /// The report folder.
    #[arg(long, default_value = "report")]
    out: PathBuf,
    /// The folder of scenario files.
    #[arg(long, default_value = "experiments")]
    experiments: PathBuf,
    /// Skip the workspace surveys (Tables 3 and 4).
    #[arg(long)]
    no_survey: bool,
}

/// Arguments of `ikpath run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// A scenario file (TOML, see `experiments/`).
    file: PathBuf,
    /// The report folder (default `runs/<file name without .toml>`; never `reproduce`'s `report/`).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Cut random suites to their `quick_count`.
    #[arg(long)]
    quick: bool,
}

fn commit() -> Option<String> {
    let out = std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// `ikpath reproduce`.
pub fn reproduce(a: ReproduceArgs) -> Result<ExitCode> {
    let settings = ReproduceSettings {
        experiments: a.experiments,
        out: a.out.clone(),
        quick: a.quick,
        survey: !a.no_survey,
        commit: commit(),
    };
    let files = run_reproduce(&settings)?;
    eprintln!(
        "ikpath: wrote {} files; the report is {}",
        files.len(),
        a.out.join("REPORT.md").display()
    );
    Ok(ExitCode::SUCCESS)
}

/// `ikpath run FILE`.
pub fn run(a: RunArgs) -> Result<ExitCode> {
    let out = a.out.unwrap_or_else(|| {
        let stem = a.file.file_stem().map_or_else(|| "run".into(), |s| s.to_os_string());
        PathBuf::from("runs").join(stem)
    });
    let settings = ReproduceSettings {
        out: out.clone(),
        quick: a.quick,
        survey: false,
        commit: commit(),
        ..ReproduceSettings::default()
    };
    let files = run_file(&a.file, &settings)?;
    eprintln!(
        "ikpath: wrote {} files; the report is {}",
        files.len(),
        out.join("REPORT.md").display()
    );
    Ok(ExitCode::SUCCESS)
}
