//! The defaults of every keyword, taken from the library's `Default`s ([`PlanOptions::default`],
//! [`trajectory::Settings::default`]) so that the module, the command line and the library plan
//! the same way when nothing is given; `ikpath.DEFAULTS` shows them (docs/conventions.md section
//! 7.5).

use pyo3::prelude::*;
use pyo3::types::PyDict;

use ikpath::path::experiments;
use ikpath::plan::PlanOptions;
use ikpath::trajectory;

/// The default strategy's name (`"exact"`).
pub fn strategy() -> &'static str {
    PlanOptions::default().strategy.name()
}

/// The default criterion's name (`"reconfiguration"`).
pub fn criterion() -> &'static str {
    PlanOptions::default().criterion.name()
}

/// The default limit set's name (`"table1"`: the robot's own limits).
pub fn limits() -> &'static str {
    PlanOptions::default().limits.name()
}

/// The default candidate set's size (`8`: every branch).
pub fn candidates() -> i64 {
    PlanOptions::default().candidates.size() as i64
}

/// The default label of the `fixed` strategy (`"1"`).
pub fn fixed() -> &'static str {
    PlanOptions::default().strategy_options.fixed.label()
}

/// The default tool-speed cap of a trajectory, m/s.
pub fn speed() -> f64 {
    trajectory::Settings::default().speed
}

/// The default sample rate of a trajectory, Hz.
pub fn rate() -> f64 {
    trajectory::Settings::default().rate
}

/// Whether trajectories blend through reconfigurations by default.
pub fn blend() -> bool {
    trajectory::Settings::default().blend.enabled
}

/// The default number of points of an experiment path.
pub fn points() -> i64 {
    experiments::DEFAULT_POINTS as i64
}

/// `ikpath.DEFAULTS`: every default by its keyword name.
pub fn dict<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let o = PlanOptions::default();
    let d = PyDict::new(py);
    d.set_item("strategy", strategy())?;
    d.set_item("criterion", criterion())?;
    d.set_item("limits", limits())?;
    d.set_item("candidates", candidates())?;
    d.set_item("fixed", fixed())?;
    d.set_item("home", o.strategy_options.home.to_vec())?;
    d.set_item("weights", o.weights.to_vec())?;
    d.set_item("tool_speed", o.timing.tool_speed)?;
    d.set_item("speed", speed())?;
    d.set_item("rate", rate())?;
    d.set_item("blend", blend())?;
    d.set_item("points", points())?;
    Ok(d)
}
