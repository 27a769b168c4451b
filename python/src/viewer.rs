//! `Trajectory.to_html`: the trajectory as a 3D viewer page, built by the library's one page
//! builder ([`ikpath::viewer::ViewerData::build`]) as `ikpath smooth --view` builds it.

use std::path::PathBuf;

use pyo3::prelude::*;

use ikpath::collision::Checker;
use ikpath::geometry::RobotGeometry;
use ikpath::scene::Scene;
use ikpath::trajectory::Trajectory;
use ikpath::viewer::{write_html, ViewerData, ViewerInput};
use ikpath::Error;

use crate::boundary::value_error;

/// The parts of a page a caller chooses: the file, the URDF whose meshes draw the robot, the scene
/// file, the caption.
pub struct PageFiles {
    /// The page to write.
    pub path: PathBuf,
    /// The URDF of the trajectory's robot, for its meshes; `None`: capsules.
    pub urdf: Option<PathBuf>,
    /// A scene file (TOML): its objects, its tool, the clearance per sample.
    pub scene: Option<PathBuf>,
    /// The caption; `None`: the strategy, the points and the duration.
    pub title: Option<String>,
}

/// Writes the viewer page of `trajectory` (the plan of `strategy`): the robot from the URDF's
/// meshes (the trajectory's robot's URDF) or as capsules, the path the trajectory follows, the
/// scene file's objects and tool with the clearance of every sample the page keeps.
pub fn to_html(py: Python<'_>, trajectory: &Trajectory, strategy: &str, files: PageFiles) -> PyResult<()> {
    let PageFiles {
        path,
        urdf,
        scene,
        title,
    } = files;
    let robot = trajectory.robot();
    let strategy = strategy.to_string();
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
