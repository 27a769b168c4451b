//! Writing the report folder: `REPORT.md`, `figures/*.svg`, `data/` (every table as CSV and JSON,
//! every plan and trajectory), and the run-dependent `timings.json` / `timings.md`.
//!
//! Everything but the two timing files is a pure function of the inputs: fixed ordering (scenario
//! files sorted by name, strategies in scenario order, labels in branch order), fixed float
//! formatting (a missing value as an em dash), no timestamps.

use std::fmt::Write as _;
use std::path::{Path as FsPath, PathBuf};

use serde::Serialize;

use super::run::{compare_suite, primary_count, Comparison, Outcome, ScenarioResult, SingleResult};
use super::svg;
use super::table::{int, num, opt_int, opt_num, text, Cell, Table};
use crate::candidates::Run;
use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::plan::registry::StrategyKind;
use crate::plan::{Criterion, Plan};
use crate::robot::{LimitSet, Robot};
use crate::survey::{paper_comparison, SurveyResult};

/// The survey part of a report: the position (Table 3) and full (Table 4) surveys.
#[derive(Debug, Clone)]
pub struct SurveyBundle {
    /// The position survey.
    pub position: SurveyResult,
    /// The full survey.
    pub full: SurveyResult,
    /// Wall times, seconds (timings only): position, full.
    pub times_s: (f64, f64),
}

/// The environment and timings of a run: written to `timings.json` and `timings.md` only.
#[derive(Debug, Clone, Serialize)]
pub struct Environment {
    /// ikpath's version.
    pub version: String,
    /// The git commit, where known.
    pub commit: Option<String>,
    /// Logical CPUs.
    pub cpus: usize,
    /// Operating system and architecture.
    pub os: String,
    /// Total wall time of the run, seconds.
    pub total_s: f64,
}

struct Writer {
    root: PathBuf,
    files: Vec<PathBuf>,
}

impl Writer {
    fn put(&mut self, rel: &str, content: &str) -> Result<()> {
        let p = self.root.join(rel);
        if let Some(dir) = p.parent() {
            std::fs::create_dir_all(dir).map_err(|cause| Error::Io {
                path: dir.display().to_string(),
                cause,
            })?;
        }
        // Each file atomically; no fsync each: `reproduce` and `run` build the folder beside the
        // target and swap it in whole (`fsio::replace_dir`).
        crate::fsio::write_file_unsynced(&p, content.as_bytes())?;
        self.files.push(p);
        Ok(())
    }

    fn table(&mut self, rel_stem: &str, t: &Table) -> Result<()> {
        self.put(&format!("{rel_stem}.csv"), &t.csv())?;
        self.put(&format!("{rel_stem}.json"), &json(&t.json())?)
    }
}

fn json<T: Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::InvalidSetting {
            field: "report".into(),
            value: String::new(),
            reason: format!("serialising failed: {e}"),
        })
}

fn runs_text(runs: &[Run]) -> String {
    if runs.is_empty() {
        return "—".into();
    }
    runs.iter()
        .map(|r| format!("{}-{}", r.first, r.last))
        .collect::<Vec<_>>()
        .join(", ")
}

fn sequence_text(plan: &Plan) -> String {
    if plan.metrics.blocks.is_empty() {
        return "—".into();
    }
    plan.metrics
        .blocks
        .iter()
        .map(|b| format!("{} [{}-{}]", b.label, b.first, b.last))
        .collect::<Vec<_>>()
        .join(" → ")
}

fn switches_text(plan: &Plan) -> String {
    if plan.metrics.switches.is_empty() {
        return "—".into();
    }
    plan.metrics
        .switches
        .iter()
        .map(|s| format!("{}→{} @{}", s.from, s.to, s.at))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Writes the whole report into `out` and returns the files written, in order. Each file is
/// written atomically, but the folder is filled file by file: [`super::reproduce::reproduce`] and
/// [`super::reproduce::run_file`] call this on a fresh folder that they then swap in whole
/// ([`crate::fsio::replace_dir`]).
///
/// # Errors
/// [`Error::Io`] when a file cannot be written; [`Error::InvalidSetting`] if a figure cannot be drawn.
///
/// # Complexity
/// Linear in the size of the results.
pub fn write_report(
    out: &FsPath,
    robot: &Robot,
    survey: Option<&SurveyBundle>,
    results: &[ScenarioResult],
    env: &Environment,
    quick: bool,
) -> Result<Vec<PathBuf>> {
    let mut w = Writer {
        root: out.to_path_buf(),
        files: Vec::new(),
    };
    let mut md = String::new();
    let _ = writeln!(md, "# ikpath comparison report\n");
    let _ = writeln!(
        md,
        "Written by `ikpath reproduce{}` (ikpath {}). Every file in this folder except `timings.json` and \
         `timings.md` is a pure function of the inputs (the scenario files in `experiments/`, the robot \
         files, the paper's data in `baselines/data/`): running the command again gives the same bytes. \
         Compute times vary from run to run, so they live only in `timings.md` / `timings.json`.\n",
        if quick { " --quick" } else { "" },
        env.version
    );
    if quick {
        let _ = writeln!(
            md,
            "**Quick run**: a reduced survey grid and a reduced scenario set (the ones marked `quick = true`, \
             random suites cut to their `quick_count`). Run `ikpath reproduce` for the full report.\n"
        );
    }
    robot_section(&mut md, robot);
    if let Some(s) = survey {
        survey_section(&mut w, &mut md, robot, s)?;
    }
    paper_section(&mut w, &mut md, robot, results)?;
    let _ = writeln!(md, "## 5. Scenarios\n");
    let _ = writeln!(
        md,
        "Per scenario: availability along the path (runs per label, 1-based inclusive), and every strategy's \
         plan with the same metrics (`ikpath::plan::evaluate`). *Label switches* count consecutive points with \
         different branch labels (the paper's transitions); *reconfigurations* count label switches or joint \
         steps beyond what the velocity limits allow in one nominal time step (the robot must leave the path); \
         *joint travel* is the sum of |Δq| over the path (rad). *Executed* is the duration of the plan's \
         trajectory (`ikpath::trajectory`: every tracking segment timed as fast as the joint velocity, \
         acceleration and jerk limits and the 0.1 m/s tool-speed cap allow, rest to rest, and every \
         reconfiguration a rest-to-rest jerk-limited joint motion or a verified faster blend), *reconfiguration \
         time* the part of it the tool spends off the path, *peak jerk* the largest |jerk| over joints of its \
         samples (finite differences at 250 Hz). The exact row carries its dynamic programme's certified optimum (primary, travel) as a \
         witness; every row with joint values carries the worst FK residual of its joint values against the \
         path poses.\n"
    );
    let mut suites = Vec::new();
    for r in results {
        match &r.outcome {
            Outcome::Single(s) => scenario_section(&mut w, &mut md, r, s)?,
            Outcome::Suite(_) => suites.push(r),
        }
    }
    if !suites.is_empty() {
        suite_section(&mut w, &mut md, &suites)?;
    }
    let _ = writeln!(md, "## 7. Timings\n");
    let _ = writeln!(
        md,
        "Compute times (survey, availability, each strategy, trajectory) vary from run to run and machine to \
         machine: they are in [`timings.md`](timings.md) and `timings.json`, next to the environment they were \
         measured in.\n"
    );
    w.put("REPORT.md", &md)?;
    timings(&mut w, survey, results, env)?;
    Ok(w.files)
}

fn robot_section(md: &mut String, robot: &Robot) {
    let _ = writeln!(md, "## 1. Robot and conventions\n");
    if robot.dh().is_none() {
        let p = robot.opw();
        let _ = writeln!(
            md,
            "Robot `{}` ({}). OPW parameters (Brandstötter et al. 2014; metres): a1 = {}, a2 = {}, b = {}, \
             c1 = {}, c2 = {}, c3 = {}, c4 = {}; model angle `m_i = s_i q_i − o_i` with offsets o (rad) {:?} and \
             sign corrections s {:?}{}. SI units; orientation (roll, pitch, yaw) with `R = Rz(yaw) Ry(pitch) \
             Rx(roll)`. Eight IK branches with stable labels, defined geometrically: `1`..`4` front-above, \
             front-below, rear-above, rear-below, `1f`..`4f` their wrist flips.\n",
            robot.name(),
            robot.source(),
            p.a1,
            p.a2,
            p.b,
            p.c1,
            p.c2,
            p.c3,
            p.c4,
            p.offsets,
            p.sign_corrections,
            if robot.tool_frame().is_some() || robot.base_frame().is_some() {
                "; the reported pose is the robot file's tool frame"
            } else {
                ""
            }
        );
        return;
    }
    let _ = writeln!(
        md,
        "Robot `{}` ({}). Standard (Spong) DH, `A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i)`, joint value \
         `q_i = θ_i − offset_i`; SI units (metres, radians; degrees in this table only). Tool pose = DH frame \
         6, orientation (roll, pitch, yaw) with `R = Rz(yaw) Ry(pitch) Rx(roll)` (the paper's Eq. 8). Eight IK \
         branches with stable labels: `1`..`4` = the paper's configurations front-above, front-below, \
         rear-above, rear-below (its Table 2; its tables call the 4th \"rear-above\" by mistake), `1f`..`4f` \
         their wrist flips `(θ4 + π, −θ5, θ6 + π)`.\n",
        robot.name(),
        robot.source()
    );
    let mut t = Table::new(&[
        "joint",
        "a (m)",
        "α (deg)",
        "d (m)",
        "offset (deg)",
        "Table 1 min..max (deg)",
        "survey min..max (deg)",
        "v max (deg/s)*",
        "a max (deg/s²)*",
        "j max (deg/s³)*",
    ]);
    let survey = robot.limits_for(LimitSet::Survey);
    let Some(dh) = robot.dh() else {
        return;
    };
    for i in 0..6 {
        let r = dh[i];
        let l = robot.limits()[i];
        t.push(vec![
            int(i + 1),
            num(r.a, 5),
            num(r.alpha.to_degrees(), 1),
            num(r.d, 3),
            num(r.offset.to_degrees(), 1),
            text(format!("{:.0}..{:.0}", l.min.to_degrees(), l.max.to_degrees())),
            text(format!(
                "{:.0}..{:.0}",
                survey[i].min.to_degrees(),
                survey[i].max.to_degrees()
            )),
            opt_num(robot.max_velocity().map(|v| v[i].to_degrees()), 0),
            opt_num(robot.max_acceleration().map(|v| v[i].to_degrees()), 0),
            opt_num(robot.max_jerk().map(|v| v[i].to_degrees()), 0),
        ]);
    }
    let _ = writeln!(md, "{}", t.markdown());
    let _ = writeln!(
        md,
        "\\* Rates are **assumptions** (the paper gives none), of the order of a 15 kg-class six-axis arm; they \
         set the continuity bound of the reconfiguration criterion and the trajectories' limits. The three limit \
         sets: `table1` (Table 1, the literal robot), `survey` (Section 3.2.1: −π < q1, q4, q6 < π, \
         |q2|, |q3|, |q5| ≤ 5π/6) and `none`.\n"
    );
}

fn survey_section(w: &mut Writer, md: &mut String, robot: &Robot, s: &SurveyBundle) -> Result<()> {
    let _ = writeln!(md, "## 2. Workspace surveys: the paper's Tables 3 and 4 beside ours\n");
    let g = &s.position.settings;
    let _ = writeln!(
        md,
        "Grid: x {:.2}..{:.2} m ({} samples), y {:.2}..{:.2} m ({}), z {:.2}..{:.2} m ({}), both ends included; \
         position survey at the fixed orientation (roll, pitch, yaw) = ({:.4}, {:.4}, {:.4}) rad; full survey \
         over roll × pitch × yaw with {} × {} × {} samples in −π/2..π/2 (a point counts for a branch only if \
         every orientation is reachable in it within the limits).\n",
        g.x.min,
        g.x.max,
        g.x.samples,
        g.y.min,
        g.y.max,
        g.y.samples,
        g.z.min,
        g.z.max,
        g.z.samples,
        g.orientation[0],
        g.orientation[1],
        g.orientation[2],
        s.full.settings.roll.samples,
        s.full.settings.pitch.samples,
        s.full.settings.yaw.samples
    );
    for (k, (result, name)) in [(&s.position, "position"), (&s.full, "full")].iter().enumerate() {
        let cmp = paper_comparison(robot, result)?;
        let _ = writeln!(md, "### 2.{} {} ({} survey)\n", k + 1, cmp.table, name);
        let mut t = Table::new(&[
            "config",
            "paper: no limits",
            "ours: none",
            "paper: with limits",
            "ours: survey limits",
            "ours: Table 1 limits",
        ]);
        for row in &cmp.rows {
            t.push(vec![
                text(format!(
                    "{} ({})",
                    row.config,
                    Branch::PAPER[row.config as usize - 1].describe()
                )),
                int(row.paper_no_limits),
                opt_int(row.ours_none.map(|v| v as usize)),
                int(row.paper_with_limits),
                opt_int(row.ours_survey.map(|v| v as usize)),
                opt_int(row.ours_table1.map(|v| v as usize)),
            ]);
        }
        let _ = writeln!(md, "{}", t.markdown());
        w.table(&format!("data/survey-{name}-paper"), &t)?;
        let _ = writeln!(md, "Compared columns: {}\n", cmp.columns);
        if !cmp.paper_settings {
            let _ = writeln!(
                md,
                "*This run did not use the paper's grid, so the counts are not comparable with the paper's.*\n"
            );
        }
        for row in &cmp.rows {
            for n in &row.notes {
                let _ = writeln!(md, "- configuration {}: {n}", row.config);
            }
        }
        for n in &cmp.notes {
            let _ = writeln!(md, "- {n}");
        }
        let _ = writeln!(md);
        // all 8 branches, the three limit sets, and what the paper does not give
        let mut t = Table::new(&[
            "limit set",
            "1",
            "2",
            "3",
            "4",
            "1f",
            "2f",
            "3f",
            "4f",
            "any of 4",
            "any of 8",
            "only one of 4",
            "only one of 8",
        ]);
        for c in &result.counts {
            let mut row = vec![text(c.set.name())];
            for b in Branch::ALL {
                row.push(opt_int(c.branches.get(b).map(|v| v as usize)));
            }
            row.extend([
                int(c.any_paper4),
                int(c.any_all8),
                int(c.exactly_one_paper4()),
                int(c.exactly_one_all8()),
            ]);
            t.push(row);
        }
        let _ = writeln!(md, "All eight branches, and the points reachable by any and by exactly one (where a configuration is forced):\n");
        let _ = writeln!(md, "{}", t.markdown());
        w.table(&format!("data/survey-{name}-counts"), &t)?;
        let mut csv = Vec::new();
        result.write_csv(&mut csv)?;
        w.put(
            &format!("data/survey-{name}-points.csv"),
            &String::from_utf8_lossy(&csv),
        )?;
        let dir = w.root.join("figures").join("survey");
        let files = crate::survey::write_svgs(result, &dir)?;
        let names: Vec<String> = files
            .iter()
            .filter_map(|f| f.file_name().map(|n| n.to_string_lossy().into_owned()))
            .filter(|n| n.contains("-survey-") && !n.ends_with("f.svg"))
            .collect();
        w.files.extend(files);
        let _ = writeln!(
            md,
            "Projections (xy, xz, yz) per branch and limit set in `figures/survey/`; the survey-limit ones for the paper's 4: {}\n",
            names
                .iter()
                .map(|n| format!("[{n}](figures/survey/{n})"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}

fn find<'a>(results: &'a [ScenarioResult], name: &str) -> Option<&'a SingleResult> {
    results
        .iter()
        .find(|r| r.scenario.name == name)
        .and_then(|r| match &r.outcome {
            Outcome::Single(s) => Some(s.as_ref()),
            Outcome::Suite(_) => None,
        })
}

fn plan_of(s: &SingleResult, kind: StrategyKind) -> Option<&Plan> {
    s.strategies
        .iter()
        .find(|r| r.strategy == kind)
        .and_then(|r| r.plan.as_ref().ok())
}

#[derive(serde::Deserialize)]
struct PaperSequences {
    experiments: Vec<PaperSequence>,
}

#[derive(serde::Deserialize)]
struct PaperSequence {
    experiment: u8,
    sequence: Vec<String>,
    transition_points: Vec<usize>,
    transitions: usize,
}

fn paper_section(w: &mut Writer, md: &mut String, robot: &Robot, results: &[ScenarioResult]) -> Result<()> {
    let _ = writeln!(md, "## 3. What the paper's numbers are, measured\n");
    // the bent elbow's theta3 = atan2(d4, a3) in DH terms: psi3 + pi/2 in OPW terms
    let phi = (robot.opw().a2.atan2(robot.opw().c3) + std::f64::consts::FRAC_PI_2).to_degrees();
    let lim3 = robot.limits()[2].max.to_degrees();
    let _ = writeln!(
        md,
        "- **Configurations 2 and 3 can never satisfy Table 1.** With `β = θ3 − atan2(d4, a3)` the elbow bend, \
         configurations 2 (front-below) and 3 (rear-above) have `β ≥ 0` (Table 2: `θ3 = DBC + (π − ABC)`), so \
         `θ3 ∈ [{phi:.1}°, {:.1}°]` (mod 360°), while Table 1 allows `q3 ≤ {lim3:.0}°` (and ≥ −90°). No pose \
         can put them inside Table 1's limits; the surveys above and every Table 1 scenario below count 0 for \
         them, yet the paper's Tables 3-5 list points for them.",
        phi + 180.0
    );
    let table1_empty: Vec<String> = (1..=4)
        .filter_map(|e| {
            find(results, &format!("exp{e}-n1000-table1-c4")).map(|s| {
                let covered = s.availability.points().iter().filter(|p| !p.is_empty()).count();
                format!("Experiment {e}: {covered} of {} points", s.availability.len())
            })
        })
        .collect();
    if !table1_empty.is_empty() {
        let _ = writeln!(
            md,
            "- **The literal robot cannot follow any of the four paths.** With Table 1's limits and no offsets \
             (docs/conventions.md section 2), the points where at least one of the paper's 4 configurations is \
             available: {}. \
             The method is reproduced exactly; run on the literal robot it has nothing to select from. The \
             scenarios with the survey limits of Section 3.2.1 are where the strategies can be compared on the \
             paper's paths.",
            table1_empty.join("; ")
        );
    }
    let _ = writeln!(
        md,
        "- **The selection step does reproduce from the paper's own data.** On the paper's published Table 5 \
         segments (scenario `table5`), the pair-priority rule gives the paper's sequence 2 → 3 → 1 with 2 \
         transitions (section 4).\n"
    );
    // Table 5
    let _ = writeln!(md, "## 4. Table 5 and the selected sequences\n");
    let _ = writeln!(
        md,
        "### 4.1 Availability on Experiment 1 (n = 1000): the paper's Table 5 beside ours\n"
    );
    let cols = [
        ("exp1-n1000-table1-c4", "ours: Table 1"),
        ("exp1-n1000-survey-c4", "ours: survey limits"),
        ("exp1-n1000-survey-c8", "ours: survey limits, 8 branches"),
    ];
    let paper5 = find(results, "table5");
    let mut header = vec!["config", "paper (Table 5)"];
    header.extend(cols.iter().map(|c| c.1));
    let mut t = Table::new(&header);
    for b in Branch::ALL {
        let mut row = vec![text(b.label())];
        row.push(match paper5 {
            Some(p) if b.is_paper() => text(runs_text(&p.availability.runs()[&b])),
            _ => text("—"),
        });
        for (name, _) in cols {
            row.push(match find(results, name) {
                Some(s) => s
                    .availability
                    .runs()
                    .get(&b)
                    .map_or(Cell::Missing, |r| text(runs_text(r))),
                None => Cell::Missing,
            });
        }
        t.push(row);
    }
    let mut row = vec![
        text("uncovered"),
        text(paper5.map_or("—".into(), |p| runs_text(&p.availability.uncovered()))),
    ];
    for (name, _) in cols {
        row.push(find(results, name).map_or(Cell::Missing, |s| text(runs_text(&s.availability.uncovered()))));
    }
    t.push(row);
    let _ = writeln!(md, "{}", t.markdown());
    w.table("data/table5-comparison", &t)?;
    let _ = writeln!(
        md,
        "Our runs differ from the paper's because no reading of the paper's model we know reproduces its \
         Table 5 (docs/conventions.md section 6): under Table 1 the path is uncoverable (section 3), and under the \
         survey limits configuration 1 covers most of the path by itself. We show the paper's runs as published and \
         plan on them as they are (scenario `table5`).\n"
    );
    // sequences
    let file = crate::builtin::data("paper_sequences.json").ok_or_else(|| Error::InputFile {
        path: "baselines/data/paper_sequences.json".into(),
        message: "not compiled in".into(),
    })?;
    let seqs: PaperSequences = serde_json::from_str(file.text).map_err(|e| Error::InputFile {
        path: file.path.into(),
        message: e.to_string(),
    })?;
    let _ = writeln!(md, "### 4.2 The paper's selected sequences beside ours\n");
    let mut t = Table::new(&[
        "experiment",
        "source",
        "sequence (blocks)",
        "switches",
        "label switches",
    ]);
    for p in &seqs.experiments {
        let paper_seq = p
            .sequence
            .iter()
            .zip(std::iter::once(1).chain(p.transition_points.iter().copied()))
            .map(|(l, at)| format!("{l} @{at}"))
            .collect::<Vec<_>>()
            .join(" → ");
        t.push(vec![
            int(p.experiment),
            text("paper (as published)"),
            text(paper_seq),
            text(
                p.transition_points
                    .iter()
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            int(p.transitions),
        ]);
        let mut sources: Vec<(String, &SingleResult, StrategyKind)> = Vec::new();
        if p.experiment == 1 {
            if let Some(s) = paper5 {
                sources.push(("paper rule on the paper's Table 5".into(), s, StrategyKind::Paper));
                sources.push(("exact on the paper's Table 5".into(), s, StrategyKind::Exact));
            }
        }
        for (scn, label) in [
            (format!("exp{}-n1000-survey-c4", p.experiment), "survey limits, 4"),
            (format!("exp{}-n1000-survey-c8", p.experiment), "survey limits, 8"),
        ] {
            if let Some(s) = find(results, &scn) {
                sources.push((format!("paper rule, ours ({label})"), s, StrategyKind::Paper));
                sources.push((format!("exact, ours ({label})"), s, StrategyKind::Exact));
            }
        }
        for (label, s, kind) in sources {
            if let Some(plan) = plan_of(s, kind) {
                t.push(vec![
                    int(p.experiment),
                    text(label),
                    text(sequence_text(plan)),
                    text(switches_text(plan)),
                    int(plan.metrics.label_switches),
                ]);
            }
        }
    }
    let _ = writeln!(md, "{}", t.markdown());
    w.table("data/sequences-comparison", &t)?;
    let _ = writeln!(
        md,
        "ikpath reports a switch at the first point of the new block; the paper names, for Experiment 1, the \
         last point of configuration 2's segment (457) and the first of configuration 1's (532): the same \
         boundaries as our 458 and 532. Uncovered points end a block (a gap in the sequence).\n"
    );
    Ok(())
}

fn scenario_section(w: &mut Writer, md: &mut String, r: &ScenarioResult, s: &SingleResult) -> Result<()> {
    let sc = &r.scenario;
    let stem = format!("data/{}", sc.name);
    let _ = writeln!(md, "### {}\n", sc.name);
    let _ = writeln!(
        md,
        "{}. Robot `{}`, limits `{}`, {} candidates, criterion `{}`{}.\n",
        sc.description,
        sc.robot.name(),
        sc.limits,
        sc.candidates.size(),
        match sc.criterion {
            Criterion::Label => "label",
            Criterion::Reconfiguration => "reconfiguration",
            Criterion::Time => "time",
        },
        s.time_step
            .map_or(String::new(), |dt| format!(", nominal time step {dt:.4} s"))
    );
    // availability
    let runs = s.availability.runs();
    let mut av = String::new();
    for (b, rs) in &runs {
        let _ = write!(av, "`{}`: {}; ", b, runs_text(rs));
    }
    let _ = writeln!(
        md,
        "Availability: {}uncovered: {}.\n",
        av,
        runs_text(&s.availability.uncovered())
    );
    w.put(&format!("{stem}/availability.json"), &s.availability.to_json())?;
    // metrics
    let mut t = Table::new(&[
        "strategy",
        "feasible",
        "uncovered points",
        "label switches",
        "reconfigurations",
        "joint travel (rad)",
        "executed (s)",
        "reconfiguration time (s)",
        "peak jerk (rad/s³)",
        "trajectory",
        "witness",
    ]);
    for sr in &s.strategies {
        let name = sr.strategy.name();
        match &sr.plan {
            Err(e) => {
                t.push(vec![text(name), text(format!("not run: {e}"))]);
            }
            Ok(p) => {
                let m = &p.metrics;
                let (executed, added, jerk, status) = match &sr.smoothing {
                    None => (
                        Cell::Missing,
                        Cell::Missing,
                        Cell::Missing,
                        text(if sc.smoothing.enabled { "not applicable" } else { "off" }),
                    ),
                    Some(Err(e)) => (Cell::Missing, Cell::Missing, Cell::Missing, text(format!("error: {e}"))),
                    Some(Ok(pieces)) if pieces.is_empty() => (
                        Cell::Missing,
                        Cell::Missing,
                        Cell::Missing,
                        text("no covered stretch of 2 or more points"),
                    ),
                    Some(Ok(pieces)) => {
                        let summaries: Vec<_> = pieces.iter().map(|o| o.trajectory.summary()).collect();
                        let reconfs: Vec<_> = summaries.iter().flat_map(|x| &x.reconfigurations).collect();
                        let executed: f64 = summaries.iter().map(|x| x.duration).sum();
                        let added: f64 = reconfs.iter().map(|x| x.end - x.start).sum();
                        let blends = reconfs
                            .iter()
                            .filter(|x| x.method == crate::trajectory::Method::Blend)
                            .count();
                        let peak = summaries
                            .iter()
                            .flat_map(|x| x.verified.max_abs_jerk)
                            .fold(0.0, f64::max);
                        let ok = summaries.iter().all(|x| x.verified.ok);
                        let scope = if pieces.len() == 1 && pieces[0].stretch.len() == s.availability.len() {
                            String::new()
                        } else {
                            let runs: Vec<String> = pieces
                                .iter()
                                .map(|o| format!("{}-{}", o.stretch.first, o.stretch.last))
                                .collect();
                            format!(" (covered stretches {})", runs.join(", "))
                        };
                        (
                            num(executed, 3),
                            num(added, 3),
                            num(peak, 1),
                            text(format!(
                                "{}; {} stop, {blends} blend{scope}",
                                if ok { "verified" } else { "VIOLATES A LIMIT" },
                                reconfs.len() - blends
                            )),
                        )
                    }
                };
                let mut witness = Vec::new();
                if let Some(c) = sr.witness {
                    witness.push(format!("DP optimum ({}, {:.3})", c.primary, c.secondary));
                }
                if let Some((dp, dr)) = sr.fk_residual {
                    witness.push(format!("FK residual {dp:.1e} m, {dr:.1e} rad"));
                }
                t.push(vec![
                    text(name),
                    text(if m.feasible { "yes" } else { "no" }),
                    int(m.uncovered.iter().map(|r| r.len()).sum::<usize>()),
                    int(m.label_switches),
                    opt_int(m.reconfigurations),
                    opt_num(m.joint_travel, 3),
                    executed,
                    added,
                    jerk,
                    status,
                    text(if witness.is_empty() {
                        "—".into()
                    } else {
                        witness.join("; ")
                    }),
                ]);
                w.put(&format!("{stem}/plans/{name}.json"), &json(&PlanRecord::new(p))?)?;
                if let Some(Ok(pieces)) = &sr.smoothing {
                    for o in pieces {
                        let file = if pieces.len() == 1 && o.stretch.len() == s.availability.len() {
                            name.to_string()
                        } else {
                            format!("{name}-{}-{}", o.stretch.first, o.stretch.last)
                        };
                        let mut csv = Vec::new();
                        let samples = report_samples(&o.trajectory)?;
                        crate::trajectory::sample::write_csv(&samples, &mut csv)?;
                        w.put(
                            &format!("{stem}/trajectories/{file}.csv"),
                            &String::from_utf8_lossy(&csv),
                        )?;
                        w.put(
                            &format!("{stem}/trajectories/{file}.json"),
                            &json(o.trajectory.summary())?,
                        )?;
                    }
                }
            }
        }
    }
    let _ = writeln!(md, "{}", t.markdown());
    w.table(&format!("{stem}/metrics"), &t)?;
    // figures
    let plans: Vec<Plan> = s
        .strategies
        .iter()
        .filter_map(|x| x.plan.as_ref().ok().cloned())
        .collect();
    let fig = format!("figures/{}-availability.svg", sc.name);
    w.put(
        &fig,
        &svg::availability_plot(&s.availability, &plans, &format!("{}: availability and plans", sc.name))?,
    )?;
    let mut figs = vec![format!("[availability and plans]({fig})")];
    for sr in &s.strategies {
        if !matches!(sr.strategy, StrategyKind::Exact | StrategyKind::Paper) {
            continue;
        }
        let whole = match &sr.smoothing {
            Some(Ok(pieces)) if pieces.len() == 1 && pieces[0].stretch.len() == s.availability.len() => {
                Some(&pieces[0])
            }
            _ => None,
        };
        if let (Ok(p), Some(o)) = (&sr.plan, whole) {
            let point_times = o.trajectory.point_times();
            let before: Vec<(f64, [f64; 6])> = p
                .joint_vectors()
                .iter()
                .zip(&point_times)
                .filter_map(|(q, &t)| q.map(|q| (t, q)))
                .collect();
            let after: Vec<(f64, [f64; 6])> = report_samples(&o.trajectory)?.iter().map(|x| (x.time, x.q)).collect();
            let times: Vec<f64> = o
                .trajectory
                .summary()
                .reconfigurations
                .iter()
                .map(|x| (x.start + x.end) / 2.0)
                .collect();
            let f = format!("figures/{}-joints-{}.svg", sc.name, sr.strategy.name());
            w.put(
                &f,
                &svg::joint_plot(
                    &before,
                    &after,
                    &times,
                    &format!(
                        "{}: {} plan (dots, at the times the trajectory passes them) and executed trajectory (line)",
                        sc.name,
                        sr.strategy.name()
                    ),
                )?,
            )?;
            figs.push(format!("[joints, {}]({f})", sr.strategy.name()));
        }
    }
    let _ = writeln!(md, "Figures: {}.\n", figs.join(", "));
    Ok(())
}

/// Sample rate of the trajectories the report writes and plots, Hz (`ikpath smooth --rate` gives
/// any other; the trajectories are verified at their own 250 Hz), lowered for a long trajectory so
/// that none has more than [`REPORT_SAMPLES`] samples.
const REPORT_RATE: f64 = 50.0;

/// The most samples of one trajectory the report writes or plots.
const REPORT_SAMPLES: f64 = 5000.0;

/// The report's samples of a trajectory (see [`REPORT_RATE`]).
fn report_samples(t: &crate::trajectory::Trajectory) -> Result<Vec<crate::trajectory::Sample>> {
    let rate = REPORT_RATE.min(REPORT_SAMPLES / t.duration().max(1e-9));
    crate::trajectory::sample::uniform(t, rate)
}

/// The JSON of one plan (the `plan` fields of docs/conventions.md section 7).
#[derive(Serialize)]
struct PlanRecord<'a> {
    strategy: &'a str,
    feasible: bool,
    uncovered: &'a [Run],
    label_switches: usize,
    reconfigurations: Option<usize>,
    joint_travel: Option<f64>,
    blocks: &'a [crate::plan::Block],
    switches: &'a [crate::plan::Switch],
    choice: Vec<Option<usize>>,
}

impl<'a> PlanRecord<'a> {
    fn new(p: &'a Plan) -> PlanRecord<'a> {
        PlanRecord {
            strategy: &p.strategy,
            feasible: p.metrics.feasible,
            uncovered: &p.metrics.uncovered,
            label_switches: p.metrics.label_switches,
            reconfigurations: p.metrics.reconfigurations,
            joint_travel: p.metrics.joint_travel,
            blocks: &p.metrics.blocks,
            switches: &p.metrics.switches,
            choice: p.choice(),
        }
    }
}

fn suite_section(w: &mut Writer, md: &mut String, suites: &[&ScenarioResult]) -> Result<()> {
    let _ = writeln!(md, "## 6. Benchmark suites: the exact planner against each baseline\n");
    let _ = writeln!(
        md,
        "Per path: *win* = the exact plan leaves fewer points uncovered or, as many, has fewer primary switches \
         (label switches, or reconfigurations under that criterion); *tie* = equal; *loss* = worse (the exact \
         planner is optimal over the same candidates, so a loss would be a bug and would show here). *Savings* = \
         the baseline's primary count minus the exact one, over paths where both cover the same points. *Extra \
         uncovered* = points the baseline leaves uncovered although a candidate exists.\n"
    );
    for r in suites {
        let Outcome::Suite(s) = &r.outcome else { continue };
        let sc = &r.scenario;
        let _ = writeln!(md, "### {}\n", sc.name);
        let feasible = s.entries.iter().filter(|e| e.uncoverable == 0).count();
        let _ = writeln!(
            md,
            "{}: {} instances ({} fully coverable), limits `{}`, {} candidates.\n",
            sc.description,
            s.entries.len(),
            feasible,
            sc.limits,
            sc.candidates.size()
        );
        let cmp: Vec<Comparison> = compare_suite(&s.entries, sc.criterion);
        let mut t = Table::new(&[
            "baseline",
            "wins",
            "ties",
            "losses",
            "not run",
            "mean savings",
            "max savings",
            "total savings",
            "extra uncovered",
        ]);
        for c in &cmp {
            let total: i64 = c.savings.iter().sum();
            let mean = if c.savings.is_empty() {
                None
            } else {
                Some(total as f64 / c.savings.len() as f64)
            };
            t.push(vec![
                text(&c.baseline),
                int(c.wins),
                int(c.ties),
                int(c.losses),
                int(c.not_run),
                opt_num(mean, 2),
                opt_int(c.savings.iter().copied().max().map(|v| v.max(0) as usize)),
                int(total),
                int(c.extra_uncovered),
            ]);
            let f = format!("figures/{}-savings-{}.svg", sc.name, c.baseline);
            w.put(
                &f,
                &svg::histogram(
                    &c.savings,
                    &format!("switches saved by exact vs {}", c.baseline),
                    "paths",
                )?,
            )?;
        }
        let _ = writeln!(md, "{}", t.markdown());
        w.table(&format!("data/{}/comparison", sc.name), &t)?;
        suite_executed(md, s, sc.strategies.len());
        let _ = writeln!(
            md,
            "Histograms: {}.\n",
            cmp.iter()
                .map(|c| format!("[{}](figures/{}-savings-{}.svg)", c.baseline, sc.name, c.baseline))
                .collect::<Vec<_>>()
                .join(", ")
        );
        // per path
        let mut header = vec!["seed".to_string(), "uncoverable points".to_string()];
        let kinds: Vec<StrategyKind> = s
            .entries
            .first()
            .map_or(Vec::new(), |e| e.metrics.iter().map(|(k, _)| *k).collect());
        for k in &kinds {
            header.push(format!("{} switches", k.name()));
            header.push(format!("{} uncovered", k.name()));
            header.push(format!("{} travel", k.name()));
            header.push(format!("{} executed (s)", k.name()));
        }
        let hdr: Vec<&str> = header.iter().map(|h| h.as_str()).collect();
        let mut t = Table::new(&hdr);
        for e in &s.entries {
            let mut row = vec![int(e.seed as i64), int(e.uncoverable)];
            for (k, (_, m)) in e.metrics.iter().enumerate() {
                match m {
                    Ok(m) => {
                        row.push(int(primary_count(m, sc.criterion)));
                        row.push(int(m.uncovered.iter().map(|r| r.len()).sum::<usize>()));
                        row.push(opt_num(m.joint_travel, 3));
                    }
                    Err(_) => row.extend([Cell::Missing, Cell::Missing, Cell::Missing]),
                }
                row.push(opt_num(e.executed.get(k).copied().flatten().map(|x| x.duration), 3));
            }
            t.push(row);
        }
        w.table(&format!("data/{}/paths", sc.name), &t)?;
    }
    let (free_md, free_tables) = super::freedom::section(suites);
    md.push_str(&free_md);
    for (stem, t) in &free_tables {
        w.table(stem, t)?;
    }
    let seconds = super::time::section(suites)?;
    md.push_str(&seconds.markdown);
    for (stem, t) in &seconds.tables {
        w.table(stem, t)?;
    }
    for (rel, svg) in &seconds.figures {
        w.put(rel, svg)?;
    }
    Ok(())
}

/// The suite's executed durations: per strategy the mean over the paths where every strategy's
/// plan was executed and covers every point (so that the means compare the same paths), and how
/// many of its trajectories failed a check. Nothing when the suite ran without smoothing.
fn suite_executed(md: &mut String, s: &super::run::SuiteResult, strategies: usize) {
    let complete: Vec<&super::run::SuiteEntry> = s
        .entries
        .iter()
        .filter(|e| {
            e.executed.len() == strategies
                && e.executed.iter().all(Option::is_some)
                && e.metrics.iter().all(|(_, m)| m.as_ref().is_ok_and(|m| m.feasible))
        })
        .collect();
    if complete.is_empty() {
        return;
    }
    let mut t = Table::new(&["strategy", "mean executed (s)", "total executed (s)", "failing a check"]);
    for k in 0..strategies {
        let d: Vec<super::run::Executed> = complete.iter().filter_map(|e| e.executed[k]).collect();
        let total: f64 = d.iter().map(|x| x.duration).sum();
        t.push(vec![
            text(complete[0].metrics[k].0.name()),
            num(total / d.len() as f64, 3),
            num(total, 3),
            int(d.iter().filter(|x| !x.verified).count()),
        ]);
    }
    let _ = writeln!(
        md,
        "Executed durations (the plans' time-optimal trajectories, stopping or blending at each \
         reconfiguration), over the {} paths every strategy covers:\n\n{}",
        complete.len(),
        t.markdown()
    );
}

fn timings(w: &mut Writer, survey: Option<&SurveyBundle>, results: &[ScenarioResult], env: &Environment) -> Result<()> {
    #[derive(Serialize)]
    struct StrategyTime {
        strategy: &'static str,
        plan_s: f64,
        smooth_s: f64,
    }
    #[derive(Serialize)]
    struct ScenarioTime {
        scenario: String,
        total_s: f64,
        availability_s: Option<f64>,
        strategies: Vec<StrategyTime>,
    }
    #[derive(Serialize)]
    struct Timings<'a> {
        environment: &'a Environment,
        survey_position_s: Option<f64>,
        survey_full_s: Option<f64>,
        scenarios: Vec<ScenarioTime>,
    }
    let scenarios: Vec<ScenarioTime> = results
        .iter()
        .map(|r| match &r.outcome {
            Outcome::Single(s) => ScenarioTime {
                scenario: r.scenario.name.clone(),
                total_s: r.time_s,
                availability_s: Some(s.availability_time_s),
                strategies: s
                    .strategies
                    .iter()
                    .map(|x| StrategyTime {
                        strategy: x.strategy.name(),
                        plan_s: x.plan_time_s,
                        smooth_s: x.smooth_time_s,
                    })
                    .collect(),
            },
            Outcome::Suite(s) => ScenarioTime {
                scenario: r.scenario.name.clone(),
                total_s: s.time_s,
                availability_s: None,
                strategies: Vec::new(),
            },
        })
        .collect();
    let t = Timings {
        environment: env,
        survey_position_s: survey.map(|s| s.times_s.0),
        survey_full_s: survey.map(|s| s.times_s.1),
        scenarios,
    };
    w.put("timings.json", &json(&t)?)?;
    let mut md = String::new();
    let _ = writeln!(md, "# Timings (vary from run to run)\n");
    let _ = writeln!(
        md,
        "ikpath {} (commit {}), {} CPUs, {}; whole run {:.2} s wall.\n",
        env.version,
        env.commit.as_deref().unwrap_or("unknown"),
        env.cpus,
        env.os,
        env.total_s
    );
    if let Some(s) = survey {
        let _ = writeln!(
            md,
            "Surveys: position {:.3} s, full {:.3} s (all three limit sets).\n",
            s.times_s.0, s.times_s.1
        );
    }
    let mut tab = Table::new(&[
        "scenario",
        "total (s)",
        "availability (s)",
        "strategy",
        "plan (ms)",
        "trajectory (s)",
    ]);
    for sc in &t.scenarios {
        if sc.strategies.is_empty() {
            tab.push(vec![
                text(&sc.scenario),
                num(sc.total_s, 3),
                opt_num(sc.availability_s, 3),
            ]);
        }
        for st in &sc.strategies {
            tab.push(vec![
                text(&sc.scenario),
                num(sc.total_s, 3),
                opt_num(sc.availability_s, 3),
                text(st.strategy),
                num(st.plan_s * 1e3, 3),
                num(st.smooth_s, 3),
            ]);
        }
    }
    let _ = writeln!(md, "{}", tab.markdown());
    w.put("timings.md", &md)
}
