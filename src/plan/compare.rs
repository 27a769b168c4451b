//! Comparing plans: one row of metrics per plan and, per metric, which plans are best.

use std::fmt;

use serde::Serialize;

use super::result::Plan;

/// A metric of [`compare`], lower is better for each.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Points left uncovered.
    UncoveredPoints,
    /// Label switches.
    LabelSwitches,
    /// Reconfigurations (label switches or jumps).
    Reconfigurations,
    /// Weighted joint travel, radians.
    JointTravel,
}

impl Metric {
    /// Every metric, in table order.
    pub const ALL: [Metric; 4] = [
        Metric::UncoveredPoints,
        Metric::LabelSwitches,
        Metric::Reconfigurations,
        Metric::JointTravel,
    ];

    /// The column name (`uncovered`, `label switches`, `reconfigurations`, `joint travel`).
    pub fn name(self) -> &'static str {
        match self {
            Metric::UncoveredPoints => "uncovered",
            Metric::LabelSwitches => "label switches",
            Metric::Reconfigurations => "reconfigurations",
            Metric::JointTravel => "joint travel",
        }
    }
}

/// One plan's row of a [`Comparison`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// The strategy's name.
    pub strategy: String,
    /// Every point covered.
    pub feasible: bool,
    /// Points left uncovered.
    pub uncovered_points: usize,
    /// Label switches.
    pub label_switches: usize,
    /// Reconfigurations; `None` without joint values.
    pub reconfigurations: Option<usize>,
    /// Weighted joint travel, radians; `None` without joint values.
    pub joint_travel: Option<f64>,
}

impl ComparisonRow {
    fn value(&self, m: Metric) -> Option<f64> {
        match m {
            Metric::UncoveredPoints => Some(self.uncovered_points as f64),
            Metric::LabelSwitches => Some(self.label_switches as f64),
            Metric::Reconfigurations => self.reconfigurations.map(|v| v as f64),
            Metric::JointTravel => self.joint_travel,
        }
    }
}

/// Per metric, the plans (row indices) that are best.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Best {
    /// The metric.
    pub metric: Metric,
    /// Indices into [`Comparison::rows`] of the best plans (all of them on a tie); empty when no
    /// plan has the metric.
    pub plans: Vec<usize>,
}

/// A comparison table of plans: per plan its counts, travel and feasibility, and per metric which
/// plans are best. Its [`fmt::Display`] is a text table with the best entries starred.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// One row per plan, in the order given.
    pub rows: Vec<ComparisonRow>,
    /// One entry per metric of [`Metric::ALL`].
    pub best: Vec<Best>,
}

impl Comparison {
    /// The best plans (row indices) for one metric.
    pub fn best_for(&self, metric: Metric) -> &[usize] {
        self.best
            .iter()
            .find(|b| b.metric == metric)
            .map_or(&[], |b| b.plans.as_slice())
    }
}

/// Compares plans of one path.
///
/// Best per metric: the plans with the lowest value. Uncovered points are compared over all plans;
/// every other metric only among the plans that leave the fewest points uncovered (a plan that skips
/// points is not better for switching less) and have the metric (reconfigurations and joint travel
/// need joint values). Counts compare exactly; joint travel ties within
/// [`crate::tol::COMPARE_TRAVEL`] relative (two plans of the same joints summed in different orders).
///
/// # Complexity
/// `O(plans x metrics)`.
///
/// # Example
/// ```
/// use ikpath::{execute::plan_path, plan::{compare, Metric, PlanOptions, StrategyKind}, robot::{LimitSet, Robot}};
/// let (robot, path) = (Robot::akb_irv1(), ikpath::path::experiments::experiment(4, 60).unwrap());
/// let plans: Vec<_> = [StrategyKind::Exact, StrategyKind::Paper, StrategyKind::Nearest]
///     .into_iter()
///     .map(|strategy| plan_path(&robot, &path, &PlanOptions { strategy, limits: LimitSet::Survey, ..PlanOptions::default() }).unwrap())
///     .collect();
/// let table = compare(&plans);
/// assert!(table.best_for(Metric::Reconfigurations).contains(&0)); // exact minimises them
/// println!("{table}");
/// ```
pub fn compare(plans: &[Plan]) -> Comparison {
    let rows: Vec<ComparisonRow> = plans
        .iter()
        .map(|p| ComparisonRow {
            strategy: p.strategy.clone(),
            feasible: p.metrics.feasible,
            uncovered_points: p.metrics.uncovered_points(),
            label_switches: p.metrics.label_switches,
            reconfigurations: p.metrics.reconfigurations,
            joint_travel: p.metrics.joint_travel,
        })
        .collect();
    let fewest_uncovered = rows.iter().map(|r| r.uncovered_points).min();
    let best = Metric::ALL
        .iter()
        .map(|&metric| {
            let eligible: Vec<(usize, f64)> = rows
                .iter()
                .enumerate()
                .filter(|(_, r)| metric == Metric::UncoveredPoints || Some(r.uncovered_points) == fewest_uncovered)
                .filter_map(|(i, r)| r.value(metric).map(|v| (i, v)))
                .collect();
            let low = eligible.iter().map(|(_, v)| *v).fold(f64::INFINITY, f64::min);
            let tie = |v: f64| match metric {
                Metric::JointTravel => v - low <= crate::tol::COMPARE_TRAVEL * low.abs().max(1.0),
                _ => v == low,
            };
            Best {
                metric,
                plans: eligible.iter().filter(|(_, v)| tie(*v)).map(|(i, _)| *i).collect(),
            }
        })
        .collect();
    Comparison { rows, best }
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let star = |m: Metric, i: usize| if self.best_for(m).contains(&i) { "*" } else { " " };
        let width = self.rows.iter().map(|r| r.strategy.len()).max().unwrap_or(0).max(8);
        writeln!(
            f,
            "{:<width$}  feasible  {:>10}  {:>15}  {:>17}  {:>15}",
            "strategy",
            Metric::UncoveredPoints.name(),
            Metric::LabelSwitches.name(),
            Metric::Reconfigurations.name(),
            "joint travel rad"
        )?;
        for (i, r) in self.rows.iter().enumerate() {
            let opt = |v: Option<usize>| v.map_or("-".to_string(), |v| v.to_string());
            let travel = r.joint_travel.map_or("-".to_string(), |t| format!("{t:.4}"));
            writeln!(
                f,
                "{:<width$}  {:<8}  {:>9}{}  {:>14}{}  {:>16}{}  {:>14}{}",
                r.strategy,
                if r.feasible { "yes" } else { "no" },
                r.uncovered_points,
                star(Metric::UncoveredPoints, i),
                r.label_switches,
                star(Metric::LabelSwitches, i),
                opt(r.reconfigurations),
                star(Metric::Reconfigurations, i),
                travel,
                star(Metric::JointTravel, i),
            )?;
        }
        write!(f, "* best for that metric (among the plans covering the most points)")
    }
}
