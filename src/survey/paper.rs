//! The paper's Tables 3 and 4 ([`PAPER_TABLES_JSON`], `baselines/data/paper_tables_3_4.json`) beside
//! ikpath's counts, with a note per difference derived from the counts themselves.
//!
//! Column mapping: the paper's "No joint limitation" column is compared with ikpath's `none` set and
//! its "Joint limitation" column with the `survey` set (the limits Section 3.2.1 states for the
//! survey); ikpath's `table1` count is shown beside them. The comparison is meaningful only at the
//! paper's settings ([`super::SurveySettings::default`]); [`PaperComparison::paper_settings`] says
//! whether they were used.

use serde::{Deserialize, Serialize};

use super::result::SurveyResult;
use super::settings::{SurveyKind, SurveySettings};
use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::robot::{LimitSet, Robot};

/// The paper's Tables 3 and 4 as published (JSON text of `baselines/data/paper_tables_3_4.json`).
pub const PAPER_TABLES_JSON: &str = include_str!("../../baselines/data/paper_tables_3_4.json");

/// One row of a published table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperTableRow {
    /// Configuration 1..4.
    pub config: u8,
    /// Name (configuration 4 corrected to rear-below).
    pub name: String,
    /// "No joint limitation (points)".
    pub no_limits: u64,
    /// "Joint limitation (points)".
    pub with_limits: u64,
}

/// The published tables.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperTables {
    /// Citation of the tables.
    pub source: String,
    /// What the two columns mean.
    pub column_meaning: String,
    /// The grid the paper states.
    pub grid: String,
    /// Table 3 (position survey).
    pub table3: Vec<PaperTableRow>,
    /// Table 4 (full survey).
    pub table4: Vec<PaperTableRow>,
}

impl PaperTables {
    /// Parses [`PAPER_TABLES_JSON`].
    ///
    /// # Errors
    /// [`Error::InputFile`] if the shipped data file is malformed (a build defect).
    ///
    /// # Example
    /// ```
    /// let t = ikpath::survey::PaperTables::load().unwrap();
    /// assert_eq!(t.table3[0].no_limits, 6348);
    /// ```
    pub fn load() -> Result<PaperTables> {
        serde_json::from_str(PAPER_TABLES_JSON).map_err(|e| Error::InputFile {
            path: "baselines/data/paper_tables_3_4.json".into(),
            message: e.to_string(),
        })
    }
}

/// One configuration: the paper's two numbers, ours, and what the difference says.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperRow {
    /// Configuration 1..4 (label `"1"`..`"4"`).
    pub config: u8,
    /// The paper's "No joint limitation" count.
    pub paper_no_limits: u64,
    /// The paper's "Joint limitation" count.
    pub paper_with_limits: u64,
    /// Our count with no limits (compared with `paper_no_limits`), if computed.
    pub ours_none: Option<u64>,
    /// Our count with the survey limits (compared with `paper_with_limits`), if computed.
    pub ours_survey: Option<u64>,
    /// Our count with Table 1's limits, if computed.
    pub ours_table1: Option<u64>,
    /// One note per difference, derived from the numbers.
    pub notes: Vec<String>,
}

/// The comparison of one result with the paper's table for its kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperComparison {
    /// `"Table 3"` or `"Table 4"`.
    pub table: String,
    /// Citation.
    pub source: String,
    /// Which of our limit sets each paper column is compared with.
    pub columns: String,
    /// Whether the result used the paper's grid, orientation(s) and the whole grid.
    pub paper_settings: bool,
    /// Rows for configurations 1..4.
    pub rows: Vec<PaperRow>,
    /// Notes about the table as a whole.
    pub notes: Vec<String>,
}

/// Compares a (whole-grid) result with the paper's Table 3 (position) or Table 4 (full).
///
/// The notes are derived from the counts: a paper count above our geometric (no-limit) count, a
/// limited count above the unlimited one, a configuration that can never be inside Table 1's limits
/// (`theta3 >= atan2(d4, a3)` for configurations 2 and 3, checked against the robot), and the size
/// and sign of each difference.
///
/// # Errors
/// As [`PaperTables::load`].
///
/// # Example
/// ```
/// use ikpath::survey::{paper_comparison, survey_position, Axis, SurveySettings};
/// let robot = ikpath::robot::Robot::akb_irv1();
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
/// let c = paper_comparison(&robot, &survey_position(&robot, &s).unwrap()).unwrap();
/// assert_eq!(c.table, "Table 3");
/// assert!(!c.paper_settings);
/// ```
pub fn paper_comparison(robot: &Robot, result: &SurveyResult) -> Result<PaperComparison> {
    let tables = PaperTables::load()?;
    let (table, rows) = match result.kind {
        SurveyKind::Position => ("Table 3", &tables.table3),
        SurveyKind::Full => ("Table 4", &tables.table4),
    };
    let paper = SurveySettings::default();
    let s = &result.settings;
    let paper_settings = s.x == paper.x
        && s.y == paper.y
        && s.z == paper.z
        && s.shard == paper.shard
        && match result.kind {
            SurveyKind::Position => s.orientation == paper.orientation,
            SurveyKind::Full => s.roll == paper.roll && s.pitch == paper.pitch && s.yaw == paper.yaw,
        };
    let ours = |set: LimitSet, config: u8| {
        result
            .set_counts(set)
            .and_then(|c| c.branches.get(Branch::PAPER[(config - 1) as usize]))
    };
    // Configurations 2 and 3 have the elbow bend beta in [0, pi] (Table 2: theta3 = beta + atan2(d4,
    // a3)); in OPW model angles m3 = -beta - psi3 with psi3 = atan2(a2, c3), and q3 = s3 (m3 + o3)
    // sweeps an arc of length pi starting at `q3_arc`; it can never be inside Table 1's q3 range if
    // that arc misses the range modulo 2pi.
    let p = robot.opw();
    let psi3 = p.a2.atan2(p.c3);
    let q3_arc = if p.sign_corrections[2] > 0 {
        p.offsets[2] - std::f64::consts::PI - psi3
    } else {
        psi3 - p.offsets[2]
    };
    let q3 = robot.limits()[2];
    let bent_never_in_table1 = (-2..=2).all(|k| {
        let lo = q3_arc + k as f64 * 2.0 * std::f64::consts::PI;
        lo > q3.max || lo + std::f64::consts::PI < q3.min
    });
    let mut table_notes = Vec::new();
    if !paper_settings {
        table_notes.push(
            "these settings are not the paper's (grid, orientation or shard differ): the numbers are not comparable"
                .to_string(),
        );
    }
    let grid = s.grid_points();
    let any_none = result.set_counts(LimitSet::None).map(|c| c.any_paper4);
    let none_of = |config: u8| ours(LimitSet::None, config);
    if let (Some(n1), Some(n2), Some(n3), Some(n4)) = (none_of(1), none_of(2), none_of(3), none_of(4)) {
        let p = |c: usize| rows[c - 1].no_limits;
        if n1 == n2 && n3 == n4 && (p(1) != p(2) || p(3) != p(4)) {
            table_notes.push(format!(
                "with no limits ours has 1 = 2 ({n1}) and 3 = 4 ({n3}): the law of cosines gives both elbows wherever a shoulder's arm reaches the wrist centre, so no-limit counts cannot differ within a shoulder; the paper's do (1: {}, 2: {}; 3: {}, 4: {}), so its 'no joint limitation' column is not pure reachability under Table 2's IK",
                p(1), p(2), p(3), p(4)
            ));
        }
    }
    let out_rows = rows
        .iter()
        .map(|row| {
            let (none, survey, table1) = (
                ours(LimitSet::None, row.config),
                ours(LimitSet::Survey, row.config),
                ours(LimitSet::Table1, row.config),
            );
            let mut notes = Vec::new();
            let relative = |a: u64, b: u64| -> String {
                if b == 0 {
                    "the paper has none".into()
                } else if a < b {
                    format!("{:.1}% fewer than the paper", 100.0 * (b - a) as f64 / b as f64)
                } else {
                    format!("{:.1}% more than the paper", 100.0 * (a - b) as f64 / b as f64)
                }
            };
            if let Some(n) = none {
                if n != row.no_limits {
                    notes.push(format!(
                        "no limits: ours {n} vs paper {} ({})",
                        row.no_limits,
                        relative(n, row.no_limits)
                    ));
                }
                if row.with_limits > n {
                    notes.push(format!(
                        "the paper's limited count {} exceeds our unlimited (purely geometric) count {n}: limits can only remove points, so no limit set reproduces it on this grid",
                        row.with_limits
                    ));
                }
            }
            if let Some(v) = survey {
                if v != row.with_limits {
                    notes.push(format!(
                        "survey limits: ours {v} vs paper {} ({})",
                        row.with_limits,
                        relative(v, row.with_limits)
                    ));
                }
                if none == Some(v) {
                    notes.push("the survey limits remove no point of this configuration on this grid".into());
                }
                if v == 0 && row.with_limits > 0 {
                    notes.push("with the survey limits no grid point of ours has this configuration available (for every orientation of the grid, in the full survey)".into());
                }
            }
            if row.no_limits < row.with_limits {
                notes.push("the paper's limited count exceeds its own unlimited count".into());
            }
            if let Some(t) = table1 {
                let bends_up = matches!(row.config, 2 | 3);
                if bends_up && bent_never_in_table1 {
                    notes.push(format!(
                        "Table 1 limits: ours {t}; by Table 2 this configuration has theta3 = beta + atan2(d4, a3) with beta in [0, 180] deg, so q3 lies in [{:.1}, {:.1}] deg (mod 360), which misses Table 1's q3 range [{:.1}, {:.1}] deg: it is never inside Table 1's limits",
                        q3_arc.to_degrees(),
                        (q3_arc + std::f64::consts::PI).to_degrees(),
                        q3.min.to_degrees(),
                        q3.max.to_degrees()
                    ));
                } else if t != row.with_limits {
                    notes.push(format!("Table 1 limits: ours {t} (the paper's limited column uses the survey limits)"));
                }
            }
            if let Some(any) = any_none {
                if row.no_limits > any {
                    notes.push(format!(
                        "the paper's count {} exceeds the {any} grid points that any configuration reaches at all here (ours, no limits): no limit set or branch labelling can reach it on this grid",
                        row.no_limits
                    ));
                }
            }
            if row.no_limits > grid {
                notes.push(format!("the paper's count exceeds the {grid} grid points"));
            }
            PaperRow {
                config: row.config,
                paper_no_limits: row.no_limits,
                paper_with_limits: row.with_limits,
                ours_none: none,
                ours_survey: survey,
                ours_table1: table1,
                notes,
            }
        })
        .collect();
    Ok(PaperComparison {
        table: table.into(),
        source: tables.source,
        columns: "paper 'No joint limitation' vs ours 'none'; paper 'Joint limitation' vs ours 'survey' (Section 3.2.1's limits); ours 'table1' shown beside".into(),
        paper_settings,
        rows: out_rows,
        notes: table_notes,
    })
}
