//! The FFI boundary: every exported function runs inside [`guard`], so that an `ikpath::Error`
//! becomes a `ValueError` carrying the library's one-line message (the message the command line
//! prints) and a Rust panic becomes a `RuntimeError` instead of unwinding into the interpreter.

use std::panic::{catch_unwind, AssertUnwindSafe};

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::PyErr;
use pyo3::PyResult;

/// An `ikpath::Error` as a Python `ValueError` with the error's one-line `Display`.
pub fn value_error(e: ikpath::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A `ValueError` naming the input and what is wrong with it, for the checks only the boundary
/// can make (array shapes, dtypes, integer ranges): `"{what}: {message}"`.
pub fn input_error(what: &str, message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{what}: {message}"))
}

/// Runs `f`, turning a panic into a `RuntimeError` (`"ikpath: internal error: ..."`). A panic is a
/// bug of ikpath, never the caller's fault: bad input is a `ValueError` from `f` itself.
pub fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".to_string());
            Err(PyRuntimeError::new_err(format!(
                "ikpath: internal error (a bug, please report it): {}",
                ikpath::tol::clip(&message, ikpath::tol::MAX_MESSAGE_CHARS)
            )))
        }
    }
}
