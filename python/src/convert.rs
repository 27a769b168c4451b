//! numpy in, numpy out: input arrays as float64 views (zero-copy when the caller already holds
//! float64, in any memory layout), poses and joint vectors read from their rows, and the library's
//! serde types as Python dicts and lists.

use nalgebra::{Matrix3, Vector3};
use numpy::ndarray::{ArrayView2, ArrayView3, Axis};
use numpy::prelude::*;
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArray};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use ikpath::kinematics::Pose;
use ikpath::robot::Joints;

use crate::boundary::{input_error, value_error};

/// `obj` as a float64 array: a float64 ndarray as it is (a view of its memory, whatever its
/// strides); an ndarray of another real dtype (float16/32, longdouble, signed or unsigned
/// integers) and anything `numpy.asarray` makes an array of (lists, tuples) converted to float64.
/// Booleans, complex numbers, strings, objects and dates are refused, naming `what`.
pub fn float64_array<'py>(what: &str, obj: &Bound<'py, PyAny>) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let py = obj.py();
    let array: Bound<'py, PyUntypedArray> = match obj.cast::<PyUntypedArray>() {
        Ok(a) => a.clone(),
        Err(_) => {
            let np = py.import("numpy")?;
            let a = np
                .call_method1("asarray", (obj,))
                .map_err(|e| input_error(what, format!("not an array of numbers ({e})")))?;
            a.cast_into::<PyUntypedArray>()
                .map_err(|_| input_error(what, "numpy.asarray did not return an ndarray"))?
        }
    };
    if let Ok(a) = array.cast::<PyArrayDyn<f64>>() {
        return Ok(a.readonly());
    }
    let dtype = array.dtype();
    match dtype.kind() {
        b'f' | b'i' | b'u' => {
            let converted = array.call_method1("astype", ("float64",))?;
            Ok(converted
                .cast_into::<PyArrayDyn<f64>>()
                .map_err(|_| input_error(what, "astype(float64) did not give a float64 array"))?
                .readonly())
        }
        _ => Err(input_error(
            what,
            format!(
                "dtype {} is not a real number type (give float64; float32 and integer arrays are converted)",
                dtype.str()?
            ),
        )),
    }
}

/// `shape` as numpy prints it: `(5,)`, `(5, 7)`.
fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// A pose array, `(N, 6)` `[x, y, z, roll, pitch, yaw]` rows (metres, radians,
/// `R = Rz(yaw) Ry(pitch) Rx(roll)`) or `(N, 4, 4)` homogeneous matrices `base_T_tool`, as a view
/// of the caller's memory. Plain Rust: read without the interpreter lock.
pub enum PoseView<'a> {
    /// `(N, 6)` rows.
    XyzRpy(ArrayView2<'a, f64>),
    /// `(N, 4, 4)` matrices.
    Matrix(ArrayView3<'a, f64>),
}

impl<'a> PoseView<'a> {
    /// The poses of `array`, whose shape must be `(N, 6)` or `(N, 4, 4)` (an error naming `what`
    /// otherwise).
    pub fn new(what: &str, array: &'a PyReadonlyArrayDyn<'_, f64>) -> PyResult<PoseView<'a>> {
        let view = array.as_array();
        let shape = view.shape().to_vec();
        let wrong = || {
            input_error(
                what,
                format!(
                    "expected shape (N, 6) [x, y, z, roll, pitch, yaw] or (N, 4, 4), got {} (one pose: add an axis, poses[None])",
                    shape_text(&shape)
                ),
            )
        };
        match shape.as_slice() {
            [_, 6] => Ok(PoseView::XyzRpy(view.into_dimensionality().map_err(|_| wrong())?)),
            [_, 4, 4] => Ok(PoseView::Matrix(view.into_dimensionality().map_err(|_| wrong())?)),
            _ => Err(wrong()),
        }
    }

    /// Number of poses.
    pub fn len(&self) -> usize {
        match self {
            PoseView::XyzRpy(v) => v.nrows(),
            PoseView::Matrix(v) => v.len_of(Axis(0)),
        }
    }

    /// Pose `i`.
    ///
    /// # Errors
    /// The library's error for a non-finite number ([`ikpath::Error::NonFinite`]), and for a
    /// matrix whose last row is not `[0, 0, 0, 1]` an `InvalidSetting` naming `pose.matrix`. Whether
    /// the 3x3 block is a rotation is checked by the library where it matters (IK).
    pub fn pose(&self, i: usize) -> ikpath::Result<Pose> {
        match self {
            PoseView::XyzRpy(v) => {
                let r = v.row(i);
                Pose::from_xyz_rpy([r[0], r[1], r[2]], [r[3], r[4], r[5]])
            }
            PoseView::Matrix(v) => {
                let m = v.index_axis(Axis(0), i);
                let bottom = [m[[3, 0]], m[[3, 1]], m[[3, 2]], m[[3, 3]]];
                if bottom != [0.0, 0.0, 0.0, 1.0] {
                    return Err(ikpath::Error::invalid_setting(
                        "pose.matrix",
                        format!("last row {bottom:?}"),
                        "a homogeneous pose has last row [0, 0, 0, 1]",
                    ));
                }
                let rotation = Matrix3::from_fn(|r, c| m[[r, c]]);
                Pose::from_parts(Vector3::new(m[[0, 3]], m[[1, 3]], m[[2, 3]]), rotation)
            }
        }
    }

    /// Every pose, in order.
    ///
    /// # Errors
    /// As [`PoseView::pose`], the message prefixed with `what[i]`.
    pub fn poses(&self, what: &str) -> PyResult<Vec<Pose>> {
        (0..self.len())
            .map(|i| self.pose(i).map_err(|e| row_error(what, i, e)))
            .collect()
    }
}

/// A joint array `(N, 6)` (radians) as a view of the caller's memory (an error naming `what` for
/// another shape).
pub fn joint_view<'a>(what: &str, array: &'a PyReadonlyArrayDyn<'_, f64>) -> PyResult<ArrayView2<'a, f64>> {
    let view = array.as_array();
    let shape = view.shape().to_vec();
    let wrong = || {
        input_error(
            what,
            format!(
                "expected shape (N, 6) [q1..q6], got {} (one joint vector: add an axis, q[None])",
                shape_text(&shape)
            ),
        )
    };
    match shape.as_slice() {
        [_, 6] => view.into_dimensionality().map_err(|_| wrong()),
        _ => Err(wrong()),
    }
}

/// Joint vector `i` of an `(N, 6)` view (radians).
pub fn joints_at(view: &ArrayView2<'_, f64>, i: usize) -> Joints {
    let r = view.row(i);
    [r[0], r[1], r[2], r[3], r[4], r[5]]
}

/// A library error about row `i` of the input `what`, as a `ValueError` `"what[i]: message"`.
pub fn row_error(what: &str, i: usize, e: ikpath::Error) -> PyErr {
    input_error(&format!("{what}[{i}]"), e)
}

/// A value the library serialises (metrics, certificates, summaries) as plain Python data:
/// objects as dicts, arrays as lists, integers as int, null as None.
pub fn to_python<'py>(py: Python<'py>, value: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let v = serde_json::to_value(value).map_err(|e| {
        value_error(ikpath::Error::invalid_setting(
            "output",
            "a library value",
            format!("not serialisable: {e}"),
        ))
    })?;
    json_to_python(py, &v)
}

/// A JSON value as plain Python data.
pub fn json_to_python<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) => u.into_pyobject(py)?.into_any(),
            (None, Some(i)) => i.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json_to_python(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, item) in map {
                dict.set_item(k, json_to_python(py, item)?)?;
            }
            dict.into_any()
        }
    })
}
