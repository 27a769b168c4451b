//! A robot cell loaded in one call: the robot, MoveIt's files about it, its geometry, the scene it
//! works in, and the collision checker of the two.
//!
//! What the command line's `--robot`, `--package-path`, `--srdf`, `--joint-limits` and `--scene`
//! name, the `robot`, `package_path`, `srdf`, `joint_limits` and `scene` keys of a scenario file,
//! and Python's `Robot(path, package_path=, srdf=, joint_limits=)` with `scene=`:
//!
//! - the [`Robot`] (a preset or a robot file), with the rates of a `joint_limits.yaml` over its own
//!   ([`crate::moveit::RateOverrides::apply`]: a rate the file gives replaces the robot's; a rate the
//!   robot lacks, such as a URDF's acceleration, is taken when the file gives it for all six
//!   joints), so that a URDF robot can be timed;
//! - the [`Srdf`], when given (its `disable_collisions` pairs are never checked);
//! - with a scene only: the robot's [`RobotGeometry`] (a URDF robot's own `<collision>` elements,
//!   meshes found through the package paths; every other robot the approximate capsule model,
//!   flagged [`RobotGeometry::is_approximate`]), the [`Scene`] and the [`Checker`] of both. Without
//!   a scene nothing is checked (the plans of a collision-blind cell, as published); a scene file
//!   with no objects checks the robot against itself.
//!
//! Every error names the file (and the field) it comes from.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::collision::Checker;
use crate::error::{Error, Result};
use crate::geometry::{Embedded, PackageResolver, RobotGeometry};
use crate::moveit::{JointLimitsFile, Srdf};
use crate::robot::{Joints, Provenance, Robot};
use crate::scene::Scene;

/// The files of a cell besides the robot: plain data with `Default` (no files) and
/// [`CellFiles::validate`].
///
/// # Example
/// ```
/// let f = ikpath::cell::CellFiles::default();
/// assert!(f.scene.is_none() && f.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CellFiles {
    /// Where `package://PKG/...` of a URDF robot resolves first, in order
    /// ([`PackageResolver`]).
    pub package_paths: Vec<PathBuf>,
    /// A MoveIt SRDF of the robot.
    pub srdf: Option<PathBuf>,
    /// A MoveIt `joint_limits.yaml` of the robot.
    pub joint_limits: Option<PathBuf>,
    /// A scene file ([`Scene`]); collisions are checked only with one.
    pub scene: Option<PathBuf>,
}

impl CellFiles {
    /// Checks that every package path is a folder.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `package_path`) naming a package path that is not an
    /// existing folder.
    ///
    /// # Example
    /// ```
    /// let f = ikpath::cell::CellFiles { package_paths: vec!["/no/such/folder".into()], ..Default::default() };
    /// assert!(f.validate().unwrap_err().to_string().contains("package_path"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        for d in &self.package_paths {
            if !d.is_dir() {
                return Err(Error::invalid_setting(
                    "package_path",
                    d.display(),
                    "not an existing folder (package://PKG/... resolves as DIR/PKG/...)",
                ));
            }
        }
        Ok(())
    }
}

/// A loaded cell (see the module docs). Immutable once loaded.
///
/// # Example
/// ```
/// use ikpath::cell::{Cell, CellFiles};
/// let cell = Cell::load("akb-irv1", &CellFiles::default()).unwrap();
/// assert!(cell.checker().is_none()); // no scene, nothing checked
/// ```
#[derive(Debug, Clone)]
pub struct Cell {
    robot: Robot,
    srdf: Option<Srdf>,
    geometry: Option<RobotGeometry>,
    scene: Option<Scene>,
    checker: Option<Arc<Checker>>,
}

/// Reads a text file the way the caller wants (from disk, or a compiled-in copy).
pub type ReadText<'a> = &'a dyn Fn(&Path) -> Result<String>;

impl Cell {
    /// Loads a cell: `robot` is a preset name or a robot file ([`Robot::load`]), `files` the rest.
    ///
    /// # Errors
    /// As [`Robot::load`] and [`Cell::with_robot`].
    ///
    /// # Complexity
    /// Linear in the files' sizes; with a scene, the checker's mesh hierarchies
    /// ([`Checker::new`]).
    ///
    /// # Example
    /// ```
    /// use ikpath::cell::{Cell, CellFiles};
    /// let files = CellFiles { joint_limits: Some("robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml".into()),
    ///     ..Default::default() };
    /// let cell = Cell::load("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf", &files).unwrap();
    /// assert_eq!(cell.robot().max_acceleration(), Some(&[1.0; 6])); // the URDF has none, the YAML does
    /// ```
    pub fn load(robot: &str, files: &CellFiles) -> Result<Cell> {
        let r = Robot::load(robot)?;
        let file = Path::new(robot);
        let urdf = is_urdf(file).then_some(file);
        Cell::with_robot(r, urdf, files, &|p| crate::fsio::read_text(p), None)
    }

    /// A cell of an already loaded robot; `urdf` is its URDF file when it is a URDF robot (its
    /// collision elements are the geometry), `read` reads the text files (the URDF, SRDF,
    /// `joint_limits.yaml` and scene), `embedded` finds compiled-in mesh files
    /// ([`PackageResolver::with_embedded`]).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] as [`CellFiles::validate`], and (field `package_path`) for package
    /// paths given to a robot that is not a URDF; [`Error::InputFile`] naming the file for an SRDF,
    /// a `joint_limits.yaml` or a scene that does not parse, a `joint_limits.yaml` joint the robot
    /// does not have or a rate it gives for some joints only where the robot has none, an SRDF pair
    /// naming a link the geometry lacks, a scene name that is a link's or an `allow` name that is
    /// nothing; the errors of [`RobotGeometry::from_urdf_str`] (a mesh that cannot be found names
    /// the URI and the places searched).
    ///
    /// # Complexity
    /// As [`Cell::load`].
    ///
    /// # Example
    /// ```
    /// use ikpath::{cell::{Cell, CellFiles}, robot::Robot};
    /// let read = |p: &std::path::Path| -> ikpath::Result<String> { Ok(std::fs::read_to_string(p).unwrap()) };
    /// let f = std::env::temp_dir().join(format!("ikpath-doc-cell-{}.toml", std::process::id()));
    /// std::fs::write(&f, "[[object]]\nname = \"post\"\ncylinder = { radius = 0.05, length = 1.0 }\npose = [0.45, 0, 0.5, 0, 0, 0]\n").unwrap();
    /// let files = CellFiles { scene: Some(f.clone()), ..Default::default() };
    /// let cell = Cell::with_robot(Robot::akb_irv1(), None, &files, &read, None).unwrap();
    /// assert!(cell.geometry().unwrap().is_approximate());
    /// assert!(!cell.checker().unwrap().is_clear(&[0.0; 6])); // stretched through the post
    /// # std::fs::remove_file(&f).unwrap();
    /// ```
    pub fn with_robot(
        robot: Robot,
        urdf: Option<&Path>,
        files: &CellFiles,
        read: ReadText<'_>,
        embedded: Option<Embedded>,
    ) -> Result<Cell> {
        files.validate()?;
        if urdf.is_none() && !files.package_paths.is_empty() {
            return Err(Error::invalid_setting(
                "package_path",
                files.package_paths[0].display(),
                format!(
                    "robot {} is not a URDF: package paths resolve a URDF's package:// meshes",
                    robot.name()
                ),
            ));
        }
        let robot = match &files.joint_limits {
            Some(f) => with_joint_limits(robot, f, read)?,
            None => robot,
        };
        let srdf = match &files.srdf {
            Some(f) => Some(Srdf::from_str(&read(f)?, &f.display().to_string())?),
            None => None,
        };
        let Some(scene_file) = &files.scene else {
            return Ok(Cell {
                robot,
                srdf,
                geometry: None,
                scene: None,
                checker: None,
            });
        };
        let scene = Scene::from_toml_str(&read(scene_file)?, scene_file)?;
        let geometry = match urdf {
            Some(u) => {
                let base = u.parent().unwrap_or(Path::new("."));
                let resolver = PackageResolver::new(base, &files.package_paths);
                let resolver = match embedded {
                    Some(e) => resolver.with_embedded(e),
                    None => resolver,
                };
                RobotGeometry::from_urdf_str(&robot, &read(u)?, u, &resolver)?
            }
            None => RobotGeometry::approximate(&robot),
        };
        let geometry = match (&srdf, &files.srdf) {
            (Some(s), Some(f)) => geometry
                .with_disabled_pairs(&s.disabled_pairs())
                .map_err(|e| in_file(f, e))?,
            _ => geometry,
        };
        let checker = Checker::new(&geometry, &scene).map_err(|e| in_file(scene_file, e))?;
        Ok(Cell {
            robot,
            srdf,
            geometry: Some(geometry),
            scene: Some(scene),
            checker: Some(Arc::new(checker)),
        })
    }

    /// The robot (with the `joint_limits.yaml` rates where one was given).
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The SRDF, where one was given.
    pub fn srdf(&self) -> Option<&Srdf> {
        self.srdf.as_ref()
    }

    /// The robot's geometry (with a scene only).
    pub fn geometry(&self) -> Option<&RobotGeometry> {
        self.geometry.as_ref()
    }

    /// The scene, where one was given.
    pub fn scene(&self) -> Option<&Scene> {
        self.scene.as_ref()
    }

    /// The collision checker of the geometry in the scene (with a scene only).
    pub fn checker(&self) -> Option<&Checker> {
        self.checker.as_deref()
    }

    /// The checker, shared (what [`crate::trajectory::SharedChecker`] wraps).
    pub fn shared_checker(&self) -> Option<Arc<Checker>> {
        self.checker.clone()
    }

    /// A configuration given as six joint values or as the name of a `group_state` of the SRDF
    /// (what `--start` and `--home` take): `values` are the words typed, `to_radians` converts a
    /// typed angle (degrees with `--degrees`). `what` names the flag or field in errors.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `what` for a word count other than 1 or 6, a value that
    /// is not a finite number, a name without an SRDF or not in it ([`Srdf::joints_of`]).
    ///
    /// # Example
    /// ```
    /// use ikpath::cell::{Cell, CellFiles};
    /// let cell = Cell::load("akb-irv1", &CellFiles::default()).unwrap();
    /// let q = cell.configuration("--start", &["0", "0.5", "0", "0", "0", "0"], |v| v).unwrap();
    /// assert_eq!(q[1], 0.5);
    /// assert!(cell.configuration("--start", &["home"], |v| v).unwrap_err().to_string().contains("--srdf"));
    /// ```
    pub fn configuration(&self, what: &str, values: &[&str], to_radians: impl Fn(f64) -> f64) -> Result<Joints> {
        match values {
            [name] if name.parse::<f64>().is_err() => {
                let Some(srdf) = &self.srdf else {
                    return Err(Error::invalid_setting(
                        what,
                        name,
                        "a named configuration is a group_state of the SRDF: give --srdf (srdf = in a scenario)",
                    ));
                };
                srdf.joints_of(name, self.robot.joint_names())
                    .map_err(|e| Error::invalid_setting(what, name, e.to_string()))
            }
            _ if values.len() == 6 => {
                let mut q = [0.0; 6];
                for (slot, v) in q.iter_mut().zip(values) {
                    match v.parse::<f64>() {
                        Ok(x) if x.is_finite() => *slot = to_radians(x),
                        _ => return Err(Error::invalid_setting(what, v, "a joint value must be a finite number")),
                    }
                }
                Ok(q)
            }
            _ => Err(Error::invalid_setting(
                what,
                values.join(" "),
                "takes six joint values or the name of a group_state of the SRDF",
            )),
        }
    }

    /// The robot and the shared checker: what planning and execution take.
    pub fn into_parts(self) -> (Robot, Option<Arc<Checker>>) {
        (self.robot, self.checker)
    }
}

/// Whether a robot file is a URDF (by its extension, as [`Robot::from_file`] decides).
pub fn is_urdf(file: &Path) -> bool {
    file.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
}

/// An error of reading a file's content, as one line naming the file.
fn in_file(file: &Path, e: Error) -> Error {
    match e {
        e @ (Error::InputFile { .. } | Error::Io { .. } | Error::RobotFile { .. }) => e,
        e => Error::InputFile {
            path: file.display().to_string(),
            message: e.to_string(),
        },
    }
}

/// The robot with a `joint_limits.yaml`'s rates over its own, the file named in its provenance.
fn with_joint_limits(robot: Robot, file: &Path, read: ReadText<'_>) -> Result<Robot> {
    let origin = file.display().to_string();
    let limits = JointLimitsFile::from_str(&read(file)?, &origin)?;
    let overrides = limits.rates_for(robot.joint_names())?;
    let rates = overrides.apply(robot.rates()).map_err(|e| in_file(file, e))?;
    let from_file = |given: &[Option<f64>; 6], own: &Option<String>| {
        if given.iter().any(Option::is_some) {
            Some(format!("{origin} (MoveIt joint_limits.yaml)"))
        } else {
            own.clone()
        }
    };
    let p = robot.provenance();
    let provenance = Provenance {
        velocity: from_file(&overrides.velocity, &p.velocity),
        acceleration: from_file(&overrides.acceleration, &p.acceleration),
        jerk: from_file(&overrides.jerk, &p.jerk),
        ..p.clone()
    };
    let name = robot.name().to_string();
    robot
        .with_rates(rates)
        .map_err(|e| in_file(file, e))
        .map(|r| r.with_provenance(&name, provenance))
}
