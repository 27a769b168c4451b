//! `ikpath.to_ros`: a trajectory as the ROS message `trajectory_msgs/JointTrajectory`, written by
//! the library ([`ikpath::ros`]), the document `ikpath smooth --format ros` writes.

use std::path::PathBuf;

use pyo3::prelude::*;

use ikpath::ros::JointTrajectory;
use ikpath::Error;

use crate::boundary::{guard, value_error};
use crate::convert::to_python;
use crate::options::RobotArg;
use crate::smooth::PyTrajectory;

/// The ROS document of `trajectory` with `robot`'s joint names, as a dict; written to `path` too
/// when given (YAML for `.yaml` / `.yml`, JSON otherwise).
#[pyfunction]
#[pyo3(signature = (robot, trajectory, path = None))]
pub fn to_ros<'py>(
    py: Python<'py>,
    robot: &Bound<'py, PyAny>,
    trajectory: &Bound<'py, PyTrajectory>,
    path: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    guard(|| {
        let robot = RobotArg::from_py(robot)?;
        let robot = robot.get();
        let t = trajectory.get();
        if let Some(name) = t.robot_name().filter(|n| *n != robot.name()) {
            return Err(value_error(Error::invalid_setting(
                "robot",
                robot.name(),
                format!("the trajectory was made for robot {name}"),
            )));
        }
        let doc = py
            .detach(|| JointTrajectory::from_trajectory(robot, t.trajectory()))
            .map_err(value_error)?;
        if let Some(path) = &path {
            doc.write(path).map_err(value_error)?;
        }
        to_python(py, &doc)
    })
}
