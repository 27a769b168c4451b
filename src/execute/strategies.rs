//! The strategies by name, built: [`StrategyKind`] names them in plan's layer, this builds the
//! strategy itself (the baselines live above plan, the exact planner in it).

use crate::baselines::{Fixed, Nearest, Paper};
use crate::plan::exact::Exact;
use crate::plan::registry::{StrategyKind, StrategyOptions};
use crate::plan::strategy::Strategy;

/// The strategy `kind` names, with its options.
///
/// # Complexity
/// `O(1)`.
///
/// # Example
/// ```
/// use ikpath::{execute::strategy, plan::{StrategyKind, StrategyOptions}};
/// for k in StrategyKind::ALL {
///     assert_eq!(strategy(k, &StrategyOptions::default()).name(), k.name());
/// }
/// ```
pub fn strategy(kind: StrategyKind, options: &StrategyOptions) -> Box<dyn Strategy> {
    match kind {
        StrategyKind::Paper => Box::new(Paper::default()),
        StrategyKind::Exact => Box::new(Exact::default()),
        StrategyKind::Fixed => Box::new(Fixed { label: options.fixed }),
        StrategyKind::Nearest => Box::new(Nearest { home: options.home }),
    }
}
