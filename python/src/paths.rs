//! Tool paths: the paper's experiments and path files as `(N, 6)` arrays, and the path argument of
//! `plan`, `compare` and `smooth` (an array, or a path file read exactly as `--path` reads it).

use std::path::PathBuf;

use numpy::ndarray::Array2;
use numpy::PyArray2;
use pyo3::prelude::*;

use ikpath::path::{experiments, io, ToolPath};
use ikpath::robot::Robot;

use crate::boundary::{guard, value_error};
use crate::convert::{float64_array, row_error, PoseView};
use crate::names::count;

/// The paper's Experiment `number` (1-4) at `points` points: `(points, 6)` rows
/// `[x, y, z, roll, pitch, yaw]`, the numbers the library samples (so that planning these rows
/// plans exactly the path `--experiment` plans).
#[pyfunction]
#[pyo3(signature = (number, points = experiments::DEFAULT_POINTS as i64), text_signature = "(number, points=1000)")]
pub fn experiment<'py>(py: Python<'py>, number: i64, points: i64) -> PyResult<Bound<'py, PyArray2<f64>>> {
    guard(|| {
        let number = u8::try_from(number).map_err(|_| {
            value_error(ikpath::Error::invalid_setting(
                "experiment",
                number,
                "the paper's experiments are numbered 1 to 4",
            ))
        })?;
        let n = count("points", points)?;
        // The library's own checks first (number, point count and its cap), before allocating.
        experiments::sample_point(number, n, 1).map_err(value_error)?;
        let mut rows = Array2::<f64>::zeros((n, 6));
        for (i, mut row) in rows.rows_mut().into_iter().enumerate() {
            let (xyz, rpy) = experiments::sample_point(number, n, i + 1).map_err(value_error)?;
            for (k, v) in xyz.into_iter().chain(rpy).enumerate() {
                row[k] = v;
            }
        }
        Ok(PyArray2::from_owned_array(py, rows))
    })
}

/// A path file (CSV `x,y,z,roll,pitch,yaw` with a header line, or JSON) as `(N, 6)` rows; roll,
/// pitch, yaw are those of the parsed rotation (equal to the file's to rounding).
#[pyfunction]
pub fn read_path<'py>(py: Python<'py>, file: PathBuf) -> PyResult<Bound<'py, PyArray2<f64>>> {
    guard(|| {
        let path = io::read(&file).map_err(value_error)?;
        Ok(rows_of(py, &path))
    })
}

/// A path's poses as `(N, 6)` rows.
pub fn rows_of<'py>(py: Python<'py>, path: &ToolPath) -> Bound<'py, PyArray2<f64>> {
    let records = path.records();
    let rows = Array2::from_shape_fn((records.len(), 6), |(i, k)| {
        let r = &records[i];
        if k < 3 {
            r.position[k]
        } else {
            r.rpy[k - 3]
        }
    });
    PyArray2::from_owned_array(py, rows)
}

/// The path argument: a file name (`str` or `os.PathLike`, read as `--path FILE` reads it, with
/// its name and tool-axis declaration) or a pose array (`(N, 6)` or `(N, 4, 4)`, named `poses`).
/// A matrix whose 3x3 block is not a rotation is refused here, naming its row, by the check IK
/// makes on every pose (planning would meet it without the row).
pub fn tool_path(robot: &Robot, obj: &Bound<'_, PyAny>) -> PyResult<ToolPath> {
    if obj.is_instance_of::<pyo3::types::PyString>() || obj.hasattr("__fspath__")? {
        let file: PathBuf = obj.extract()?;
        return io::read(&file).map_err(value_error);
    }
    let array = float64_array("poses", obj)?;
    let view = PoseView::new("poses", &array)?;
    let poses = view.poses("poses")?;
    if matches!(view, PoseView::Matrix(_)) {
        for (i, pose) in poses.iter().enumerate() {
            ikpath::kinematics::ik(robot, pose).map_err(|e| row_error("poses", i, e))?;
        }
    }
    ToolPath::new("poses", poses).map_err(value_error)
}
