//! The robot's other files (`--package-path`, `--srdf`, `--joint-limits`) beside every `--robot`,
//! and the cell they load with `--scene` ([`crate::cell::Cell`]).

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use clap::Args;

use crate::cell::{is_urdf, Cell, CellFiles};

/// MoveIt's and ROS's files about the robot of `--robot`.
#[derive(Debug, Clone, Args)]
pub struct RobotFileArgs {
    /// Where a URDF robot's package://PKG/... meshes are found: as DIR/PKG/... (repeatable, in
    /// order; then ROS_PACKAGE_PATH, then the URDF's folder and its ancestors).
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_path: Vec<PathBuf>,
    /// A MoveIt SRDF of the robot: its disable_collisions link pairs are never checked.
    #[arg(long, value_name = "FILE")]
    pub srdf: Option<PathBuf>,
    /// A MoveIt joint_limits.yaml: the velocity, acceleration and jerk limits it gives replace the
    /// robot's (a URDF has no acceleration limits; this file gives them).
    #[arg(long, value_name = "FILE")]
    pub joint_limits: Option<PathBuf>,
}

impl RobotFileArgs {
    /// The cell of `robot` with these files and `scene` (checked with the flags' names first).
    pub fn load(&self, robot: &str, scene: Option<&Path>) -> Result<Cell> {
        for d in &self.package_path {
            if !d.is_dir() {
                bail!(
                    "--package-path {}: not an existing folder (package://PKG/... resolves as DIR/PKG/...)",
                    d.display()
                );
            }
        }
        if !self.package_path.is_empty() && !is_urdf(Path::new(robot)) {
            bail!("--package-path resolves the meshes of a URDF robot; --robot {robot} is not a .urdf file");
        }
        for (flag, f) in [
            ("--srdf", &self.srdf),
            ("--joint-limits", &self.joint_limits),
            ("--scene", &scene.map(Path::to_path_buf)),
        ] {
            if let Some(f) = f {
                if !f.is_file() {
                    bail!("{flag} {}: no such file", f.display());
                }
            }
        }
        let files = CellFiles {
            package_paths: self.package_path.clone(),
            srdf: self.srdf.clone(),
            joint_limits: self.joint_limits.clone(),
            scene: scene.map(Path::to_path_buf),
        };
        Ok(Cell::load(robot, &files)?)
    }

    /// The robot of `robot` with these files (no scene).
    pub fn load_robot(&self, robot: &str) -> Result<crate::robot::Robot> {
        Ok(self.load(robot, None)?.into_parts().0)
    }
}
