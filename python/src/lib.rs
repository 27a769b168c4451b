//! Python bindings of ikpath: the extension module `ikpath._ikpath`, re-exported by the Python
//! package `ikpath` (`python/ikpath/__init__.py`, documented in `__init__.pyi`).
//!
//! A thin skin over the library: arguments are converted (numpy arrays read in place, names as
//! on the command line), the library computes without the interpreter lock, and its errors come
//! back as `ValueError` with the library's one-line message. No planning, kinematics or timing
//! logic lives here.

mod boundary;
mod convert;
mod defaults;
mod kin;
mod names;
mod options;
mod paths;
mod pickle;
mod plan;
mod robot;
mod ros;
mod smooth;
mod state;
mod suite;
mod viewer;

use pyo3::prelude::*;

use ikpath::kinematics::Branch;

/// Raises the panic `message` inside the boundary guard: lets the tests check that a panic comes
/// back as `RuntimeError`, not as an unwinding across the FFI boundary.
#[pyfunction]
fn _panic_for_tests(message: &str) -> PyResult<()> {
    boundary::guard(|| panic!("{message}"))
}

#[pymodule]
fn _ikpath(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("BRANCHES", Branch::ALL.iter().map(|b| b.label()).collect::<Vec<_>>())?;
    m.add("PRESETS", ikpath::robot::PRESETS.to_vec())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("DEFAULTS", defaults::dict(m.py())?)?;
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<plan::PyPlan>()?;
    m.add_class::<smooth::PyTrajectory>()?;
    m.add_function(wrap_pyfunction!(kin::ik, m)?)?;
    m.add_function(wrap_pyfunction!(kin::fk, m)?)?;
    m.add_function(wrap_pyfunction!(paths::experiment, m)?)?;
    m.add_function(wrap_pyfunction!(paths::read_path, m)?)?;
    m.add_function(wrap_pyfunction!(plan::plan, m)?)?;
    m.add_function(wrap_pyfunction!(plan::compare, m)?)?;
    m.add_function(wrap_pyfunction!(smooth::smooth, m)?)?;
    m.add_function(wrap_pyfunction!(ros::to_ros, m)?)?;
    m.add_function(wrap_pyfunction!(pickle::_robot_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(pickle::_plan_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(pickle::_trajectory_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(suite::_scenario_text, m)?)?;
    m.add_function(wrap_pyfunction!(suite::_suite_info, m)?)?;
    m.add_function(wrap_pyfunction!(suite::_suite_part, m)?)?;
    m.add_function(wrap_pyfunction!(suite::_suite_merge, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_tests, m)?)?;
    Ok(())
}
