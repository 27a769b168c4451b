//! The one-line summary of the time criterion's executed selection that `plan` and `smooth` print.

use crate::execute::{SelectionReport, MODEL_OPTIMUM};

/// Which plan was chosen and why (`executed`: the chosen plan's executed seconds).
pub(super) fn line(report: &SelectionReport, executed: Option<f64>) -> String {
    if let Some(s) = &report.skipped {
        return format!(
            "executed selection skipped: {} points, above {}: the model optimum, not executed",
            s.points, s.max_points
        );
    }
    let secs = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4} s"));
    let model = report.contenders.first().and_then(|m| m.executed_duration);
    match report.chosen.as_slice() {
        [only] if only == MODEL_OPTIMUM => format!(
            "chosen: the model optimum, the fastest executed of {} contenders ({})",
            report.contenders.len(),
            secs(executed)
        ),
        chosen => format!(
            "chosen: {}, faster executed than the model optimum ({} against {}, {} contenders)",
            chosen.join(" + "),
            secs(executed),
            secs(model),
            report.contenders.len()
        ),
    }
}
