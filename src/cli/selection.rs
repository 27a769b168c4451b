//! The time criterion's executed selection as `plan` and `smooth` print it.

use serde::Serialize;

use ikpath::candidates::Run;
use ikpath::plan::fastest::{Selection, Skipped, MODEL_OPTIMUM};
use ikpath::trajectory::Settings;

/// The executed selection as `plan --json` and `smooth --json` print it: every contender with its model and executed
/// seconds and the stretches it won, the chosen contenders, or why the selection was skipped.
#[derive(Serialize)]
pub(super) struct TimeSelectionOut {
    /// The contenders that won a stretch, in contender order.
    chosen: Vec<String>,
    /// The trajectory settings the plans were executed with: tool-speed cap (m/s), rate (Hz), blend.
    speed: f64,
    rate: f64,
    blend: bool,
    contenders: Vec<ContenderOut>,
    /// Set when the path is longer than the selection runs on: the plan is the model optimum.
    #[serde(skip_serializing_if = "Option::is_none")]
    skipped: Option<Skipped>,
}

#[derive(Serialize)]
struct ContenderOut {
    name: String,
    model_duration: Option<f64>,
    executed_duration: Option<f64>,
    verified: bool,
    chosen: Vec<Run>,
}

impl TimeSelectionOut {
    pub(super) fn new(sel: &Selection, ts: &Settings) -> TimeSelectionOut {
        TimeSelectionOut {
            chosen: sel.chosen().into_iter().map(String::from).collect(),
            speed: ts.speed,
            rate: ts.rate,
            blend: ts.blend.enabled,
            contenders: sel
                .contenders
                .iter()
                .map(|c| ContenderOut {
                    name: c.name.clone(),
                    model_duration: c.model_duration,
                    executed_duration: c.executed_duration,
                    verified: c.verified,
                    chosen: c.chosen.clone(),
                })
                .collect(),
            skipped: sel.skipped,
        }
    }

    /// One line: which plan was chosen and why (`executed`: the chosen plan's executed seconds).
    pub(super) fn line(&self, executed: Option<f64>) -> String {
        if let Some(s) = &self.skipped {
            return format!(
                "executed selection skipped: {} points, above {}: the model optimum, not executed",
                s.points, s.max_points
            );
        }
        let secs = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4} s"));
        let model = self.contenders.first().and_then(|m| m.executed_duration);
        match self.chosen.as_slice() {
            [only] if only == MODEL_OPTIMUM => format!(
                "chosen: the model optimum, the fastest executed of {} contenders ({})",
                self.contenders.len(),
                secs(executed)
            ),
            chosen => format!(
                "chosen: {}, faster executed than the model optimum ({} against {}, {} contenders)",
                chosen.join(" + "),
                secs(executed),
                secs(model),
                self.contenders.len()
            ),
        }
    }
}
