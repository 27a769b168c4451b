//! `--view FILE.html` of `smooth` and `run`: the 3D viewer page ([`crate::viewer`]) of what the
//! command executed, one self-contained HTML file per call.

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use clap::Args;

use crate::geometry::RobotGeometry;
use crate::robot::Robot;

/// The `--view` flag.
#[derive(Debug, Clone, Args)]
pub struct ViewArgs {
    /// Also write a 3D viewer of what was executed (smooth: the trajectory; run: every strategy of
    /// the scenario, switchable): one self-contained HTML page that opens offline in any browser
    /// (the robot from its URDF's meshes, else capsules; the path; play, scrub, orbit). Written
    /// atomically; the name must end in .html or .htm.
    #[arg(long, value_name = "FILE.html")]
    pub view: Option<PathBuf>,
}

impl ViewArgs {
    /// Refuses, before anything runs, a page name that is not `.html` / `.htm`, that is one of
    /// `inputs`, or that is the file another output flag writes (`others`: flag and file).
    pub fn check(&self, inputs: &[&Path], others: &[(&str, Option<&Path>)]) -> Result<()> {
        let Some(view) = &self.view else { return Ok(()) };
        let html = view
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"));
        if !html {
            bail!(
                "--view {}: the viewer is an HTML page; name the file .html or .htm",
                view.display()
            );
        }
        crate::fsio::check_not_input("--view", view, inputs)?;
        let absolute = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
        for (flag, other) in others {
            let Some(other) = other else { continue };
            let same_file = crate::fsio::check_not_input("--view", view, &[other]).is_err();
            if same_file || absolute(view) == absolute(other) {
                bail!(
                    "--view {} and {flag} {} name the same file; give each its own",
                    view.display(),
                    other.display()
                );
            }
        }
        Ok(())
    }
}

/// The geometry model the page draws `robot` by: a URDF robot file's (`--robot FILE.urdf`, its
/// meshes found as `package://` resolution does: the directories of `ROS_PACKAGE_PATH`, then the
/// ancestors of the URDF's folder); `None` for a preset or another robot file, drawn as capsules.
pub fn geometry_of(robot_arg: &str, robot: &Robot) -> Result<Option<RobotGeometry>> {
    let file = Path::new(robot_arg);
    let urdf = file.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf"));
    if !urdf || !file.is_file() {
        return Ok(None);
    }
    Ok(Some(RobotGeometry::from_urdf_file(robot, file, &[])?))
}
