//! `ikpath.Robot`: an immutable robot (DH rows, limits, rates) from a preset name or a robot file,
//! as the command line's `--robot` takes it.

use std::path::{Path, PathBuf};

use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use ikpath::cell::{Cell, CellFiles};
use ikpath::robot::JointLimit;
use ikpath::robot::Robot;

use crate::boundary::{guard, input_error, value_error};
use crate::names::limit_set;

/// Loads a robot the way `--robot` does ([`Robot::load`]).
pub fn load(name_or_file: &Path) -> PyResult<Robot> {
    Robot::load(utf8(name_or_file)?).map_err(value_error)
}

fn utf8(name_or_file: &Path) -> PyResult<&str> {
    name_or_file
        .to_str()
        .ok_or_else(|| input_error("robot", format!("{} is not valid UTF-8", name_or_file.display())))
}

/// The cell of a robot loaded with its files (`--robot` with `--package-path`, `--srdf`,
/// `--joint-limits`) and `scene` ([`Cell::load`]).
pub fn load_cell(name_or_file: &Path, files: &CellFiles, scene: Option<&Path>) -> PyResult<Cell> {
    let files = CellFiles {
        scene: scene.map(Path::to_path_buf),
        ..files.clone()
    };
    Cell::load(utf8(name_or_file)?, &files).map_err(value_error)
}

fn limits_array<'py>(py: Python<'py>, limits: &[JointLimit; 6]) -> Bound<'py, PyArray2<f64>> {
    let a = Array2::from_shape_fn((6, 2), |(i, k)| if k == 0 { limits[i].min } else { limits[i].max });
    PyArray2::from_owned_array(py, a)
}

fn rates_array<'py>(py: Python<'py>, rates: Option<&[f64; 6]>) -> Option<Bound<'py, PyArray1<f64>>> {
    rates.map(|r| PyArray1::from_slice(py, r))
}

/// A 6-axis robot of the supported class: immutable, validated, cheap to pass around.
/// With `package_path`, `srdf` and `joint_limits` (MoveIt's and ROS's files about it, as the
/// command line's `--package-path`, `--srdf`, `--joint-limits`): the rates of the
/// `joint_limits.yaml` over the robot's own, and the files `scene=` of `plan` and `smooth` loads
/// the robot's geometry with.
#[pyclass(frozen, module = "ikpath", name = "Robot")]
pub struct PyRobot {
    pub robot: Robot,
    /// The name or file it was loaded from.
    pub origin: PathBuf,
    /// Its other files.
    pub files: CellFiles,
}

#[pymethods]
impl PyRobot {
    #[new]
    #[pyo3(signature = (name_or_file, package_path = None, srdf = None, joint_limits = None))]
    fn new(
        name_or_file: PathBuf,
        package_path: Option<Vec<PathBuf>>,
        srdf: Option<PathBuf>,
        joint_limits: Option<PathBuf>,
    ) -> PyResult<Self> {
        guard(|| {
            let files = CellFiles {
                package_paths: package_path.unwrap_or_default(),
                srdf,
                joint_limits,
                scene: None,
            };
            Ok(PyRobot {
                robot: load_cell(&name_or_file, &files, None)?.into_parts().0,
                origin: name_or_file,
                files,
            })
        })
    }

    /// The joint vector (radians, shape (6,)) of a named state of the robot's SRDF
    /// (`<group_state>`, as `smooth(start=NAME, home=NAME)` takes it).
    fn group_state<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
        guard(|| {
            let cell = load_cell(&self.origin, &self.files, None)?;
            let q = cell
                .configuration("group_state", &[name], |v| v)
                .map_err(crate::boundary::value_error)?;
            Ok(numpy::PyArray1::from_vec(py, q.to_vec()))
        })
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> &str {
        self.robot.name()
    }

    /// Where its numbers come from.
    #[getter]
    fn source(&self) -> &str {
        self.robot.source()
    }

    /// The DH rows, shape (6, 4): columns a (m), alpha (rad), d (m), offset (rad); None for a
    /// robot given by its OPW parameters (a preset of an industrial arm, a YAML or URDF file).
    #[getter]
    fn dh<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        let dh = self.robot.dh()?;
        let a = Array2::from_shape_fn((6, 4), |(i, k)| [dh[i].a, dh[i].alpha, dh[i].d, dh[i].offset][k]);
        Some(PyArray2::from_owned_array(py, a))
    }

    /// The robot's own joint limits (the limit set "table1"), shape (6, 2): min, max, radians.
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        limits_array(py, self.robot.limits())
    }

    /// The limits a limit set selects, shape (6, 2), radians (+-inf where unbounded).
    fn limits_for<'py>(&self, py: Python<'py>, limits: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        guard(|| Ok(limits_array(py, &self.robot.limits_for(limit_set(limits)?))))
    }

    /// Joint velocity limits, rad/s, shape (6,); None where the robot gives none.
    #[getter]
    fn max_velocity<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        rates_array(py, self.robot.max_velocity())
    }

    /// Joint acceleration limits, rad/s^2, shape (6,); None where the robot gives none.
    #[getter]
    fn max_acceleration<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        rates_array(py, self.robot.max_acceleration())
    }

    /// Joint jerk limits, rad/s^3, shape (6,); None where the robot gives none.
    #[getter]
    fn max_jerk<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        rates_array(py, self.robot.max_jerk())
    }

    /// Pickling: every field of the robot as serde bytes ([`ikpath::robot::RobotRecord`]), rebuilt
    /// and validated on unpickling, equal to this one.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, pyo3::types::PyBytes>,))> {
        crate::state::reduce(py, "_robot_from_state", &self.robot.to_record())
    }

    fn __repr__(&self) -> String {
        format!("ikpath.Robot('{}')", self.robot.name())
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<PyRobot>().is_ok_and(|o| o.get().robot == self.robot)
    }
}
