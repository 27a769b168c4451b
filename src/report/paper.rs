//! The paper's side of the report: what its numbers are, measured (section 2), the surveys beside its
//! Tables 3 and 4 (section 3), its Table 5 and selected sequences beside ours (section 4), and the
//! robot with the conventions (section 5).

use std::fmt::Write as _;

use super::folder::Writer;
use super::run::{Outcome, ScenarioResult, SingleResult};
use super::table::{int, num, opt_int, opt_num, text, Cell, Table};
use super::text::{sequence_text, switches_text};
use crate::candidates::runs_text;
use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::plan::registry::StrategyKind;
use crate::plan::Plan;
use crate::robot::{LimitSet, Robot};
use crate::survey::{paper_comparison, SurveyResult};

/// Section 5: the robot, its DH table, limits and assumed rates, and the conventions in brief.
pub(super) fn robot_section(md: &mut String, robot: &Robot) {
    let _ = writeln!(md, "## 5. Robot and conventions\n");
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
        ]);
    }
    let _ = writeln!(md, "{}", t.markdown());
    let _ = writeln!(
        md,
        "\\* Rates are **assumptions** (the paper gives none), of the order of a 15 kg-class six-axis arm; they \
         set the continuity bound of the reconfiguration criterion and the smoothing limits. The three limit \
         sets: `table1` (Table 1, the literal robot), `survey` (Section 3.2.1: −π < q1, q4, q6 < π, \
         |q2|, |q3|, |q5| ≤ 5π/6) and `none`.\n"
    );
}

/// Section 3: the workspace surveys beside the paper's Tables 3 and 4, with the projections.
pub(super) fn survey_section(
    w: &mut Writer,
    md: &mut String,
    robot: &Robot,
    position: &SurveyResult,
    full: &SurveyResult,
) -> Result<()> {
    let _ = writeln!(md, "## 3. Workspace surveys: the paper's Tables 3 and 4 beside ours\n");
    let g = &position.settings;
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
        full.settings.roll.samples,
        full.settings.pitch.samples,
        full.settings.yaw.samples
    );
    for (k, (result, name)) in [(position, "position"), (full, "full")].iter().enumerate() {
        let cmp = paper_comparison(robot, result)?;
        let _ = writeln!(md, "### 3.{} {} ({} survey)\n", k + 1, cmp.table, name);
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
        let dir = w.root().join("figures").join("survey");
        let files = crate::survey::write_svgs(result, &dir)?;
        w.extend(files);
        let _ = writeln!(
            md,
            "Projections (xy, xz, yz) of every branch under every limit set are in `figures/survey/` \
             (`{name}-<limits>-<label>.svg`); those of the paper's 4 configurations under the survey limits:\n"
        );
        for b in Branch::PAPER {
            w.embed(
                md,
                &format!("figures/survey/{name}-survey-{}.svg", b.label()),
                &format!("{name} survey, configuration {}, survey limits", b.label()),
                &format!(
                    "{} survey, configuration {} ({}), survey limits: the grid points where it is available, \
                     projected on three planes; darker = available at more points along the projection axis \
                     (colour bar under the panels).",
                    if *name == "position" { "Position" } else { "Full" },
                    b.label(),
                    b.describe()
                ),
            );
        }
    }
    Ok(())
}

pub(super) fn find<'a>(results: &'a [ScenarioResult], name: &str) -> Option<&'a SingleResult> {
    results
        .iter()
        .find(|r| r.scenario.name == name)
        .and_then(|r| match &r.outcome {
            Outcome::Single(s) => Some(s.as_ref()),
            Outcome::Suite(_) => None,
        })
}

pub(super) fn plan_of(s: &SingleResult, kind: StrategyKind) -> Option<&Plan> {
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

/// Section 2: what the paper's numbers are, measured: its contradictions, computed from this run.
pub(super) fn measured_section(md: &mut String, robot: &Robot, results: &[ScenarioResult]) {
    let _ = writeln!(md, "## 2. What the paper's numbers are, measured\n");
    // the bent elbow's theta3 = atan2(d4, a3) in DH terms: psi3 + pi/2 in OPW terms
    let phi = (robot.opw().a2.atan2(robot.opw().c3) + std::f64::consts::FRAC_PI_2).to_degrees();
    let lim3 = robot.limits()[2].max.to_degrees();
    let _ = writeln!(
        md,
        "- **Configurations 2 and 3 can never satisfy Table 1.** With `β = θ3 − atan2(d4, a3)` the elbow bend, \
         configurations 2 (front-below) and 3 (rear-above) have `β ≥ 0` (Table 2: `θ3 = DBC + (π − ABC)`), so \
         `θ3 ∈ [{phi:.1}°, {:.1}°]` (mod 360°), while Table 1 allows `q3 ≤ {lim3:.0}°` (and ≥ −90°). No pose \
         can put them inside Table 1's limits; the surveys (section 3) and every Table 1 scenario count 0 for \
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
    if let Some(s) = find(results, "table5") {
        if let Some(plan) = plan_of(s, StrategyKind::Paper) {
            let exact = plan_of(s, StrategyKind::Exact).map(|e| e.metrics.label_switches);
            let _ = writeln!(
                md,
                "- **The selection step does reproduce from the paper's own data.** On the paper's published \
                 Table 5 segments (scenario `table5`), the pair-priority rule gives {} with {} label switches{} \
                 (section 4).",
                sequence_text(plan),
                plan.metrics.label_switches,
                exact.map_or(String::new(), |e| format!("; the exact planner proves {e} the minimum"))
            );
        }
    }
    let _ = writeln!(md);
}

/// Section 4: the paper's Table 5 beside our availability, and its selected sequences beside ours.
pub(super) fn table5_section(w: &mut Writer, md: &mut String, results: &[ScenarioResult]) -> Result<()> {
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
            Some(p) if b.is_paper() => text(runs_text(&p.availability.runs()[&b], "—")),
            _ => text("—"),
        });
        for (name, _) in cols {
            row.push(match find(results, name) {
                Some(s) => s
                    .availability
                    .runs()
                    .get(&b)
                    .map_or(Cell::Missing, |r| text(runs_text(r, "—"))),
                None => Cell::Missing,
            });
        }
        t.push(row);
    }
    let mut row = vec![
        text("uncovered"),
        text(paper5.map_or("—".into(), |p| runs_text(&p.availability.uncovered(), "—"))),
    ];
    for (name, _) in cols {
        row.push(find(results, name).map_or(Cell::Missing, |s| text(runs_text(&s.availability.uncovered(), "—"))));
    }
    t.push(row);
    let _ = writeln!(md, "{}", t.markdown());
    w.table("data/table5-comparison", &t)?;
    let _ = writeln!(
        md,
        "Our runs differ from the paper's because no reading of the paper's model we know reproduces its \
         Table 5 (docs/conventions.md section 6): under Table 1 the path is uncoverable (section 2), and under the \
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
