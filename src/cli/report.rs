//! `ikpath reproduce` and `ikpath run`.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::Args;

use crate::report::reproduce::run_file;
use crate::report::Scenario;
use crate::report::{reproduce_with_progress, Progress, ReproduceSettings};

use super::output::outln;

/// Arguments of `ikpath reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Reduced run for CI: scenarios marked quick = true, small random suites, a small survey grid.
    #[arg(long)]
    quick: bool,
    /// The report folder.
    #[arg(long, default_value = "report")]
    out: PathBuf,
    /// A folder of scenario files to run instead of the built-in ones (the repository's
    /// experiments/, compiled into the binary).
    #[arg(long, value_name = "DIR")]
    experiments: Option<PathBuf>,
    /// Skip the workspace surveys (Tables 3 and 4).
    #[arg(long)]
    no_survey: bool,
    /// No progress bar and no closing line on stderr. The bar (steps done of all: the surveys, each
    /// scenario, the report) is drawn on stderr only when stderr is a terminal.
    #[arg(long)]
    quiet: bool,
    /// Append every suite's rows to this SQLite results database (created when absent; schema in
    /// docs/conventions.md). Seeds it already holds for a suite are refused.
    #[arg(long, value_name = "FILE.sqlite")]
    db: Option<PathBuf>,
}

/// Arguments of `ikpath run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// A scenario file (TOML, format in docs/conventions.md), or the name of a built-in scenario
    /// (exp3-n1000-survey-c8, or experiments/exp3-n1000-survey-c8.toml where no such file exists:
    /// see --list).
    #[arg(required_unless_present = "list", value_name = "FILE|NAME")]
    file: Option<PathBuf>,
    /// List the built-in scenarios (name and description) and exit.
    #[arg(long, conflicts_with = "file")]
    list: bool,
    /// The report folder (default runs/SCENARIO_NAME; never the report/ of reproduce).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Cut random suites to their quick_count.
    #[arg(long)]
    quick: bool,
    /// No closing line on stderr.
    #[arg(long)]
    quiet: bool,
    /// Run only shard K of N of a suite's seed range (contiguous, 1 <= K <= N); the folder then
    /// also holds suite-part.json, which ikpath merge combines into the whole suite's report.
    #[arg(long, value_name = "K/N")]
    shard: Option<crate::survey::Shard>,
    /// Append the suite's rows to this SQLite results database (created when absent; schema in
    /// docs/conventions.md). Seeds it already holds for the suite are refused.
    #[arg(long, value_name = "FILE.sqlite")]
    db: Option<PathBuf>,
    #[command(flatten)]
    tool_axis: super::plan::ToolAxisArgs,
    /// A scene file (TOML) that replaces the scenario's scene: its plans are made and executed in
    /// that cell.
    #[arg(long, value_name = "FILE")]
    scene: Option<PathBuf>,
    #[command(flatten)]
    view: super::view::ViewArgs,
    #[command(flatten)]
    ends: super::ends::EndsArgs,
}

pub(super) fn commit() -> Option<String> {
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
        tool_axis: None,
        scene: None,
        view: None,
        db: a.db,
        ends: Default::default(),
    };
    let bar = (!a.quiet && std::io::stderr().is_terminal()).then(|| {
        let pb = indicatif::ProgressBar::new(0);
        pb.set_style(
            indicatif::ProgressStyle::with_template("reproduce [{bar:30}] {pos}/{len} steps {elapsed:>4} {wide_msg}")
                .map(|st| st.progress_chars("=> "))
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        pb
    });
    let files = reproduce_with_progress(&settings, &|p| {
        if let Some(pb) = &bar {
            match p {
                Progress::Start(n) => pb.set_length(n),
                Progress::Done(what) => {
                    pb.set_message(format!("done: {what}"));
                    pb.inc(1);
                }
            }
        }
    });
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    let files = files?;
    if !a.quiet {
        eprintln!(
            "ikpath: wrote {} files; the report is {}",
            files.len(),
            a.out.join("REPORT.md").display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// The scenario file `ikpath run` means by `arg`: the file if it exists; else the built-in scenario
/// of that name, given bare (`table5`, `table5.toml`) or as its repository path
/// (`experiments/table5.toml`). Anything else is an error naming the argument.
fn scenario_file(arg: &Path) -> Result<PathBuf> {
    if arg.is_file() {
        return Ok(arg.to_path_buf());
    }
    let text = arg.to_string_lossy();
    let bare = text.strip_prefix("experiments/").unwrap_or(&text);
    let name = bare.strip_suffix(".toml").unwrap_or(bare);
    if !name.contains(['/', '\\']) {
        if let Some(f) = crate::builtin::EXPERIMENTS
            .iter()
            .find(|f| f.file_name().strip_suffix(".toml") == Some(name))
        {
            return Ok(f.virtual_path());
        }
    }
    bail!(
        "{}: no such scenario file, and no built-in scenario of that name (`ikpath run --list` lists them)",
        arg.display()
    )
}

/// `ikpath run FILE`.
pub fn run(a: RunArgs) -> Result<ExitCode> {
    if a.list {
        for s in Scenario::builtin()? {
            outln!("{:<40} {}", s.name, s.description);
        }
        return Ok(ExitCode::SUCCESS);
    }
    let Some(arg) = a.file else {
        bail!("give a scenario file or name (or --list)")
    };
    let file = scenario_file(&arg)?;
    a.view.check(&[file.as_path()], &[])?;
    let out = a.out.unwrap_or_else(|| {
        let stem = file.file_stem().map_or_else(|| "run".into(), |s| s.to_os_string());
        PathBuf::from("runs").join(stem)
    });
    let settings = ReproduceSettings {
        out: out.clone(),
        quick: a.quick,
        survey: false,
        commit: commit(),
        tool_axis: a.tool_axis.tool_axis()?,
        scene: a.scene.clone(),
        view: a.view.view.clone(),
        db: a.db,
        ends: a.ends.overrides(),
        ..ReproduceSettings::default()
    };
    if let Some(s) = &a.scene {
        if !s.is_file() {
            bail!("--scene {}: no such file", s.display());
        }
    }
    if a.shard.is_some() && !settings.ends.is_empty() {
        bail!("--shard: a shard runs the scenario as written; --start, --approach, --retreat, --home and --detour-budget are not taken with it");
    }
    if a.shard.is_some() && (a.scene.is_some() || a.view.view.is_some()) {
        bail!("--shard: a shard runs the scenario as written; --scene and --view are not taken with it");
    }
    let files = match a.shard {
        Some(shard) => crate::report::shard::run_shard(&file, &settings, shard)?,
        None => run_file(&file, &settings)?,
    };
    if !a.quiet {
        eprintln!(
            "ikpath: wrote {} files; the report is {}",
            files.len(),
            out.join("REPORT.md").display()
        );
    }
    Ok(ExitCode::SUCCESS)
}
