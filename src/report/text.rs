//! The report's text helpers, shared by its sections: pretty JSON, a plan's sequence and switches
//! in the notation of the paper's tables, counts with their noun.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::plan::Plan;

/// Pretty JSON with a final newline.
pub(crate) fn json<T: Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::invalid_setting("report", "", format!("serialising failed: {e}")))
}

/// `3 [5-245] → 1 [246-475]`, or an em dash for an empty plan.
pub(crate) fn sequence_text(plan: &Plan) -> String {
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

/// `3→1 @246, 1f→3f @753`, or an em dash for none.
pub(crate) fn switches_text(plan: &Plan) -> String {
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

/// `5 reconfigurations` / `1 reconfiguration`.
pub(super) fn count_text(n: usize, what: &str) -> String {
    if n == 1 {
        format!("{n} {what}")
    } else {
        format!("{n} {what}s")
    }
}
