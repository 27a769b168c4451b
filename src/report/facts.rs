//! What the report says about one strategy's result, computed once from the run: the figures of its
//! row (uncovered points, switches, reconfigurations, seconds, joint travel, peak jerk), its
//! reconfigurations with the joint vectors on both sides, and the comparisons between rows.
//!
//! The time column is [`Facts::seconds`]: the plan's executed duration ([`TimeKind::Executed`],
//! its trajectories from [`crate::trajectory`] summed over its covered stretches); [`time_of`] is
//! the one place that chooses the figure, and every table takes its column header from
//! [`TimeKind::header`]. Everything the report reads
//! from a plan's trajectories goes through this module ([`time_of`], [`trajectory_status`],
//! [`trajectory_files`], [`trajectory_of`] and the peak jerk of [`Facts`]).

use std::cmp::Ordering;

use super::run::{SingleResult, SmoothOutcome, StrategyResult};
use super::text::json;
use crate::error::Result;
use crate::kinematics::Branch;
use crate::plan::registry::StrategyKind;
use crate::plan::{Plan, PlanSettings};
use crate::robot::Joints;

/// Which duration the time column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TimeKind {
    /// The executed duration of the plan's trajectory.
    Executed,
}

impl TimeKind {
    /// The column header.
    pub(crate) fn header(self) -> &'static str {
        match self {
            TimeKind::Executed => "executed (s)",
        }
    }

    /// What the figure is, for the report's explanations.
    pub(crate) fn meaning(self) -> &'static str {
        match self {
            TimeKind::Executed => {
                "the executed duration of the plan's trajectory (every tracking segment timed as fast as the joint \
                 velocity, acceleration and jerk limits and the tool-speed cap allow, from rest to rest; every \
                 reconfiguration a rest-to-rest jerk-limited joint motion, or a verified faster blend)"
            }
        }
    }
}

/// The duration the report's time columns show (see the module docs).
pub(crate) const TIME: TimeKind = TimeKind::Executed;

/// A plan's duration figure and what it means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Seconds {
    /// Seconds.
    pub value: f64,
    /// Which duration.
    pub kind: TimeKind,
}

/// The duration figure of a strategy's result, where its trajectory ran on every covered stretch.
pub(crate) fn time_of(sr: &StrategyResult) -> Option<Seconds> {
    let pieces = sr.smoothing.as_ref()?.as_ref().ok()?;
    if pieces.is_empty() {
        return None;
    }
    let value = pieces.iter().map(|o| o.trajectory.duration()).sum();
    Some(Seconds { value, kind: TIME })
}

/// The peak |jerk| (rad/s^3) and the status text of a strategy's executed stretches, for its row
/// in the scenario table.
pub(crate) fn trajectory_status(pieces: &[SmoothOutcome]) -> (Option<f64>, String) {
    let reconfs: Vec<_> = pieces
        .iter()
        .flat_map(|o| &o.trajectory.summary().reconfigurations)
        .collect();
    let blends = reconfs
        .iter()
        .filter(|x| x.method == crate::trajectory::Method::Blend)
        .count();
    let peak = pieces
        .iter()
        .flat_map(|o| o.trajectory.summary().verified.max_abs_jerk)
        .reduce(f64::max);
    let ok = pieces.iter().all(|o| o.trajectory.summary().verified.ok);
    let status = format!(
        "{}; {} stop, {blends} blend",
        if ok { "verified" } else { "VIOLATES A LIMIT" },
        reconfs.len() - blends
    );
    (peak, status)
}

/// Report trajectories are written at this rate, Hz (at most [`REPORT_SAMPLES`] samples each).
const REPORT_RATE: f64 = 50.0;

/// The most samples of one report trajectory file.
const REPORT_SAMPLES: f64 = 5000.0;

/// A report trajectory's samples: [`REPORT_RATE`], fewer for a long trajectory.
fn report_samples(t: &crate::trajectory::Trajectory) -> Result<Vec<crate::trajectory::Sample>> {
    let rate = REPORT_RATE.min(REPORT_SAMPLES / t.duration().max(1e-9));
    crate::trajectory::sample::uniform(t, rate)
}

/// The files of one smoothed stretch: its samples as CSV and its summary as JSON.
///
/// # Errors
/// Serialisation failures (none expected for finite data).
pub(crate) fn trajectory_files(o: &SmoothOutcome) -> Result<(String, String)> {
    let mut csv = Vec::new();
    crate::trajectory::sample::write_csv(&report_samples(&o.trajectory)?, &mut csv)?;
    // the report's data is the same from run to run: the detour searches' wall times are left out
    let mut summary = serde_json::to_value(o.trajectory.summary())
        .map_err(|e| crate::error::Error::invalid_setting("report", "", format!("serialising failed: {e}")))?;
    strip_wall_times(&mut summary);
    Ok((String::from_utf8_lossy(&csv).into_owned(), json(&summary)?))
}

/// `v` without its `planning_seconds` fields (a detour search's wall time, the one field of a
/// trajectory's summary that is not a function of its inputs).
fn strip_wall_times(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            m.remove("planning_seconds");
            m.values_mut().for_each(strip_wall_times);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_wall_times),
        _ => {}
    }
}

/// The largest |jerk| over joints and samples of the smoothed trajectory, rad/s^3, with the joint
/// (1-based) and the reconfiguration (its `at`) whose window holds it, where one does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PeakJerk {
    /// rad/s^3.
    pub value: f64,
    /// 1-based joint.
    pub joint: usize,
    /// The reconfiguration whose verified window reaches this peak (its 1-based `at`), if any.
    pub at: Option<usize>,
}

fn peak_jerk(sr: &StrategyResult) -> Option<PeakJerk> {
    let pieces = sr.smoothing.as_ref()?.as_ref().ok()?;
    let mut best: Option<PeakJerk> = None;
    for o in pieces {
        for (j, &v) in o.trajectory.summary().verified.max_abs_jerk.iter().enumerate() {
            if best.map_or(true, |b| v > b.value) {
                best = Some(PeakJerk {
                    value: v,
                    joint: j + 1,
                    at: None,
                });
            }
        }
    }
    // the verification gives each joint's peak over the whole trajectory, not where it is: no `at`
    best
}

/// One reconfiguration of a plan: a label switch or a jump between points `at - 1` and `at`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Reconfiguration {
    /// 1-based point where the new block (or the jumped-to joint vector) starts.
    pub at: usize,
    /// Label before.
    pub from: Branch,
    /// Label from `at` on.
    pub to: Branch,
    /// Joint vector at point `at - 1`, where known.
    pub before: Option<Joints>,
    /// Joint vector at point `at`, where known.
    pub after: Option<Joints>,
    /// The joint with the largest step (1-based) and the step, radians (signed), where known.
    pub largest_step: Option<(usize, f64)>,
}

impl Reconfiguration {
    /// Whether the label stays the same (a jump within one branch: a joint unwinds or a `2pi` copy
    /// changes).
    pub(crate) fn is_jump_only(&self) -> bool {
        self.from == self.to
    }

    /// `3→1 @246` or `1 jump @748`.
    pub(crate) fn short(&self) -> String {
        if self.is_jump_only() {
            format!("{} jump @{}", self.from, self.at)
        } else {
            format!("{}→{} @{}", self.from, self.to, self.at)
        }
    }
}

/// Every reconfiguration of a plan, in path order: consecutive covered points with different labels
/// or a joint step beyond the continuity bound (docs/conventions.md section 5). Without joint values
/// only label switches are known.
pub(crate) fn reconfigurations(plan: &Plan, settings: &PlanSettings) -> Vec<Reconfiguration> {
    let mut out = Vec::new();
    for i in 1..plan.len() {
        let (Some(a), Some(b)) = (plan.point(i - 1), plan.point(i)) else {
            continue;
        };
        let jump = match (a.joints, b.joints) {
            (Some(qa), Some(qb)) => settings.is_jump(&qa, &qb),
            _ => false,
        };
        if a.label == b.label && !jump {
            continue;
        }
        let largest_step = match (a.joints, b.joints) {
            (Some(qa), Some(qb)) => (0..6)
                .map(|j| (j + 1, qb[j] - qa[j]))
                .max_by(|x, y| x.1.abs().partial_cmp(&y.1.abs()).unwrap_or(Ordering::Equal)),
            _ => None,
        };
        out.push(Reconfiguration {
            at: i + 1,
            from: a.label,
            to: b.label,
            before: a.joints,
            after: b.joints,
            largest_step,
        });
    }
    out
}

/// The figures of one strategy's row.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Facts {
    /// The strategy.
    pub strategy: StrategyKind,
    /// Points left uncovered.
    pub uncovered: usize,
    /// Label switches.
    pub label_switches: usize,
    /// Reconfigurations, where joint values are known.
    pub reconfigurations: Option<usize>,
    /// Weighted joint travel, radians, where joint values are known.
    pub joint_travel: Option<f64>,
    /// The duration figure, where the smoothing ran.
    pub seconds: Option<Seconds>,
    /// The peak jerk, where the smoothing ran.
    pub peak_jerk: Option<PeakJerk>,
    /// The reconfigurations, in path order.
    pub list: Vec<Reconfiguration>,
}

impl Facts {
    /// The row of `sr` in `s`, if its strategy planned.
    pub(crate) fn of(s: &SingleResult, sr: &StrategyResult) -> Option<Facts> {
        let p = sr.plan.as_ref().ok()?;
        let m = &p.metrics;
        Some(Facts {
            strategy: sr.strategy,
            uncovered: m.uncovered.iter().map(|r| r.len()).sum(),
            label_switches: m.label_switches,
            reconfigurations: m.reconfigurations,
            joint_travel: m.joint_travel,
            seconds: time_of(sr),
            peak_jerk: peak_jerk(sr),
            list: reconfigurations(p, &s.settings),
        })
    }

    /// The count a user pays for: reconfigurations where known, else label switches.
    pub(crate) fn count(&self) -> usize {
        self.reconfigurations.unwrap_or(self.label_switches)
    }

    /// Win / tie / loss of `self` against `other`: fewer uncovered points first, then fewer
    /// reconfigurations (label switches without joint values).
    pub(crate) fn verdict(&self, other: &Facts) -> Verdict {
        match (self.uncovered, self.count()).cmp(&(other.uncovered, other.count())) {
            Ordering::Less => Verdict::Win,
            Ordering::Equal => Verdict::Tie,
            Ordering::Greater => Verdict::Loss,
        }
    }
}

/// The outcome of one comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Verdict {
    /// Strictly better.
    Win,
    /// Equal.
    Tie,
    /// Strictly worse.
    Loss,
}

impl Verdict {
    /// `win`, `tie`, `loss`.
    pub(crate) fn word(self) -> &'static str {
        match self {
            Verdict::Win => "win",
            Verdict::Tie => "tie",
            Verdict::Loss => "loss",
        }
    }
}

/// A strategy's smoothed trajectory for a figure: one list of (time, joints) samples per covered
/// stretch, time running on across the uncovered points between stretches, and per reconfiguration
/// the middle of its samples in time with its 1-based point `at` on the whole path.
#[derive(Debug, Clone, Default)]
pub(crate) struct Smoothed {
    /// Per covered stretch, its samples: seconds, radians.
    pub segments: Vec<Vec<(f64, Joints)>>,
    /// (seconds, 1-based point) per reconfiguration.
    pub marks: Vec<(f64, usize)>,
}

/// See [`Smoothed`]; `None` where the smoothing did not run.
pub(crate) fn trajectory_of(sr: &StrategyResult) -> Option<Smoothed> {
    let pieces = sr.smoothing.as_ref()?.as_ref().ok()?;
    if pieces.is_empty() {
        return None;
    }
    let mut out = Smoothed::default();
    let mut offset = 0.0;
    for o in pieces {
        let shift = o.stretch.first - 1;
        let samples = report_samples(&o.trajectory).ok()?;
        out.segments
            .push(samples.iter().map(|x| (offset + x.time, x.q)).collect());
        for r in &o.trajectory.summary().reconfigurations {
            out.marks.push((offset + 0.5 * (r.start + r.end), r.at + shift));
        }
        offset += o.trajectory.duration();
    }
    Some(out)
}
