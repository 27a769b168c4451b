//! `Trajectory.to_html`: the trajectory as a 3D viewer page, built by the library's one page
//! builder ([`ikpath::viewer::ViewerData::build`]) as `ikpath smooth --view` builds it.

use std::path::PathBuf;

use pyo3::prelude::*;

use ikpath::collision::Checker;
use ikpath::geometry::RobotGeometry;
use ikpath::scene::Scene;
use ikpath::viewer::{write_html, ViewerData, ViewerInput};
use ikpath::Error;

use crate::boundary::value_error;

/// Writes the viewer page of `t` to `path`: the robot from `urdf`'s meshes (the trajectory's robot's
/// URDF) or as capsules, the path the trajectory follows, the scene of the `scene` file with the
/// clearance of every sample the page keeps.
pub fn to_html(
    py: Python<'_>,
    trajectory: &ikpath::trajectory::Trajectory,
    strategy: Option<&str>,
    path: PathBuf,
    urdf: Option<PathBuf>,
    scene: Option<PathBuf>,
    title: Option<String>,
) -> PyResult<()> {
    let robot = trajectory.robot();
    let strategy = strategy.unwrap_or("trajectory").to_string();
    py.detach(|| {
        let geometry = match &urdf {
            Some(f) => Some(RobotGeometry::from_urdf_file(robot, f, &[])?),
            None => None,
        };
        let scene = scene.as_ref().map(Scene::from_file).transpose()?;
        let checker = match &scene {
            Some(s) => {
                let g = geometry.clone().unwrap_or_else(|| RobotGeometry::approximate(robot));
                Some(Checker::new(&g, s)?)
            }
            None => None,
        };
        let title = title.unwrap_or_else(|| {
            format!(
                "{} plan, {} points, {:.3} s",
                strategy,
                trajectory.poses().len(),
                trajectory.duration()
            )
        });
        let mut input = ViewerInput::new(&title, robot);
        input.geometry = geometry.as_ref();
        input.scene = scene.as_ref();
        input.checker = checker.as_ref();
        input.strategies.push((strategy.clone(), trajectory));
        write_html(&path, &ViewerData::build(&input)?)?;
        Ok::<(), Error>(())
    })
    .map_err(value_error)
}
