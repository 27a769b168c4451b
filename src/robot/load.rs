//! Robots by name or file: a preset name, or a robot file whose extension chooses the format
//! (ikpath's TOML, ROS-Industrial YAML, URDF).

use std::path::Path;

use super::description::Robot;
use crate::error::Result;

impl Robot {
    /// A preset name or a robot file: a name ending in `.toml`, `.yaml`, `.yml` or `.urdf`, or
    /// naming an existing file, is read as a file ([`Robot::from_file`]); anything else is a preset.
    ///
    /// # Errors
    /// As [`Robot::preset`] and [`Robot::from_file`].
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::load("akb-irv1").unwrap();
    /// assert_eq!(r.name(), "akb-irv1");
    /// ```
    pub fn load(name_or_path: &str) -> Result<Robot> {
        let p = Path::new(name_or_path);
        let file_like = [".toml", ".yaml", ".yml", ".urdf"]
            .iter()
            .any(|e| name_or_path.to_ascii_lowercase().ends_with(e));
        if file_like || p.is_file() {
            Robot::from_file(p)
        } else {
            Robot::preset(name_or_path)
        }
    }

    /// Reads a robot file, by extension: `.yaml` / `.yml` is ROS-Industrial opw_kinematics
    /// parameters ([`Robot::from_yaml_str`]), `.urdf` a URDF ([`Robot::from_urdf_str`]), anything
    /// else ikpath's robot TOML ([`Robot::from_toml_str`]; format: `robots/akb-irv1.toml` for DH
    /// rows, `robots/presets/*.toml` for OPW parameters).
    ///
    /// # Errors
    /// The errors of [`crate::fsio::read_text`] (unreadable, too large, not UTF-8 text); otherwise
    /// the errors of the format's parser, as [`Error::RobotFile`] naming the file.
    ///
    /// # Example
    /// ```
    /// let f = std::env::temp_dir().join("ikpath-doc-akb-irv1.toml");
    /// std::fs::write(&f, &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/akb-irv1.toml")).unwrap()).unwrap(); // the repository's robots/akb-irv1.toml
    /// let r = ikpath::robot::Robot::from_file(&f).unwrap();
    /// assert_eq!(r.dh(), ikpath::robot::Robot::akb_irv1().dh());
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<Robot> {
        let path = path.as_ref();
        Robot::from_file_text(&crate::fsio::read_text(path)?, path)
    }

    /// Parses the text of a robot file named `path` (its extension chooses the format, as in
    /// [`Robot::from_file`]; the path names it in errors). For text that is not read from disk: a
    /// compiled-in file ([`crate::builtin`]), a download.
    ///
    /// # Errors
    /// The errors of the format's parser, as [`Error::RobotFile`] naming `path`.
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::from_file_text(&std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/akb-irv1.toml")).unwrap(), "akb-irv1.toml".as_ref()).unwrap();
    /// assert_eq!(r.name(), "akb-irv1");
    /// ```
    pub fn from_file_text(text: &str, path: &Path) -> Result<Robot> {
        let origin = path.display().to_string();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .unwrap_or_default();
        match ext.as_str() {
            "yaml" | "yml" => Robot::from_yaml_str(text, &origin),
            "urdf" => Robot::from_urdf_str(text, &origin),
            _ => Robot::from_toml_str(text, &origin),
        }
    }
}
