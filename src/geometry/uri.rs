//! Where a robot file's mesh references point: `package://PKG/REL`, `file://PATH` and plain names.
//!
//! `package://PKG/REL` is looked for, in this order, as `DIR/PKG/REL` for every explicit package
//! path `DIR` (the command line's `--package-path`, repeatable), then for every directory of
//! `ROS_PACKAGE_PATH` (colon-separated), then for the URDF's folder and each of its ancestors; in
//! each of those places a directory that is itself named `PKG` also holds the package (`DIR/REL`),
//! so a package path may name the package or its parent. The first file found wins, so a support
//! package as shipped (`PKG/urdf/robot.urdf` beside `PKG/meshes/...`) resolves by itself.
//! `file://PATH` and a plain name are the path itself when absolute, else relative to the URDF's
//! folder.

use std::path::{Path, PathBuf};

/// How to resolve mesh references of one robot file.
///
/// # Example
/// ```
/// use ikpath::geometry::PackageResolver;
/// let r = PackageResolver::new("/robots/urdf".as_ref(), &[]).with_ros_package_path(None);
/// assert_eq!(r.candidates("meshes/a.stl").unwrap(), vec![std::path::PathBuf::from("/robots/urdf/meshes/a.stl")]);
/// ```
#[derive(Debug, Clone)]
pub struct PackageResolver {
    base: PathBuf,
    explicit: Vec<PathBuf>,
    ros: Option<String>,
    embedded: Option<Embedded>,
}

/// Files compiled into a program, by path: the bytes a path names, if it names one
/// ([`PackageResolver::with_embedded`]).
pub type Embedded = fn(&Path) -> Option<&'static [u8]>;

impl PackageResolver {
    /// A resolver for a file in folder `base` (the URDF's folder), with explicit package paths
    /// searched first and `ROS_PACKAGE_PATH` read from the environment now.
    pub fn new(base: &Path, package_paths: &[PathBuf]) -> PackageResolver {
        PackageResolver {
            base: base.to_path_buf(),
            explicit: package_paths.to_vec(),
            ros: std::env::var("ROS_PACKAGE_PATH").ok(),
            embedded: None,
        }
    }

    /// The same resolver that also finds files compiled into the program: a candidate path that
    /// `lookup` knows resolves before any file on disk is looked for, and its mesh is read from
    /// those bytes. (A robot file read from compiled-in files: its visual meshes that are not
    /// compiled in are left out, see [`super::RobotGeometry::from_urdf_str`].)
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::PackageResolver;
    /// fn lookup(p: &std::path::Path) -> Option<&'static [u8]> { (p == std::path::Path::new("/in/p/m.stl")).then_some(b"") }
    /// let r = PackageResolver::new("/in/p/urdf".as_ref(), &[]).with_ros_package_path(None).with_embedded(lookup);
    /// assert_eq!(r.resolve("package://p/m.stl").unwrap(), std::path::PathBuf::from("/in/p/m.stl"));
    /// ```
    pub fn with_embedded(mut self, lookup: Embedded) -> PackageResolver {
        self.embedded = Some(lookup);
        self
    }

    /// The compiled-in bytes of `file`, where the resolver has compiled-in files and `file` is one.
    pub fn embedded_bytes(&self, file: &Path) -> Option<&'static [u8]> {
        self.embedded.and_then(|f| f(file))
    }

    /// Whether the resolver reads compiled-in files.
    pub fn is_embedded(&self) -> bool {
        self.embedded.is_some()
    }

    /// The same resolver with another `ROS_PACKAGE_PATH` value (`None`: unset).
    pub fn with_ros_package_path(mut self, value: Option<&str>) -> PackageResolver {
        self.ros = value.map(str::to_string);
        self
    }

    /// The files a reference may name, in search order.
    ///
    /// # Errors
    /// A message for a `package://` reference without a package name or path inside it, or a URI
    /// scheme other than `package` and `file`.
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::PackageResolver;
    /// let r = PackageResolver::new("/w/pkg/urdf".as_ref(), &["/opt".into()]).with_ros_package_path(Some("/ros"));
    /// let c = r.candidates("package://pkg/m.stl").unwrap();
    /// assert_eq!(c[0], std::path::PathBuf::from("/opt/pkg/m.stl"));
    /// assert!(c.contains(&"/w/pkg/m.stl".into()));
    /// ```
    pub fn candidates(&self, uri: &str) -> std::result::Result<Vec<PathBuf>, String> {
        if let Some(rest) = uri.strip_prefix("package://") {
            let (pkg, rel) = rest
                .split_once('/')
                .filter(|(p, r)| !p.is_empty() && !r.is_empty())
                .ok_or_else(|| format!("'{uri}' is not package://PACKAGE/PATH"))?;
            let mut out = Vec::new();
            let mut look = |dir: &Path| {
                out.push(dir.join(pkg).join(rel));
                if dir.file_name().is_some_and(|n| n == pkg) {
                    out.push(dir.join(rel));
                }
            };
            for d in &self.explicit {
                look(d);
            }
            for d in self.ros_dirs() {
                look(&d);
            }
            for d in self.base.ancestors() {
                look(if d.as_os_str().is_empty() { Path::new(".") } else { d });
            }
            Ok(out)
        } else if let Some(rest) = uri.strip_prefix("file://") {
            Ok(vec![self.relative(rest)])
        } else if let Some((scheme, _)) = uri.split_once("://") {
            Err(format!(
                "'{uri}': the URI scheme '{scheme}' is not package:// or file://"
            ))
        } else {
            Ok(vec![self.relative(uri)])
        }
    }

    /// The first existing file a reference names.
    ///
    /// # Errors
    /// A one-line message naming the reference and the places searched when no candidate is a
    /// file, or the errors of [`PackageResolver::candidates`].
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::PackageResolver;
    /// let r = PackageResolver::new("/nowhere/urdf".as_ref(), &[]).with_ros_package_path(None);
    /// let e = r.resolve("package://p/m.stl").unwrap_err();
    /// assert!(e.contains("package://p/m.stl") && e.contains("/nowhere/urdf"));
    /// ```
    pub fn resolve(&self, uri: &str) -> std::result::Result<PathBuf, String> {
        let candidates = self.candidates(uri)?;
        if let Some(found) = candidates
            .iter()
            .find(|p| self.embedded_bytes(p).is_some() || p.is_file())
        {
            return Ok(found.clone());
        }
        Err(format!("mesh '{uri}' not found; looked in {}", self.searched(uri)))
    }

    /// The places a reference is looked for, in one line: the package paths, `ROS_PACKAGE_PATH`
    /// and the URDF's folder with its ancestors for `package://`, the file itself otherwise.
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::PackageResolver;
    /// let r = PackageResolver::new("/w/urdf".as_ref(), &[]).with_ros_package_path(None);
    /// assert_eq!(r.searched("package://p/m.stl"), "--package-path (none), ROS_PACKAGE_PATH (unset), /w/urdf and its ancestors");
    /// ```
    pub fn searched(&self, uri: &str) -> String {
        let list = |v: &[PathBuf]| {
            if v.is_empty() {
                "none".to_string()
            } else {
                v.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
            }
        };
        if uri.starts_with("package://") {
            let ros = match &self.ros {
                None => "unset".to_string(),
                Some(_) => list(&self.ros_dirs()),
            };
            format!(
                "--package-path ({}), ROS_PACKAGE_PATH ({ros}), {} and its ancestors",
                list(&self.explicit),
                self.base.display()
            )
        } else {
            self.relative(uri.strip_prefix("file://").unwrap_or(uri))
                .display()
                .to_string()
        }
    }

    fn ros_dirs(&self) -> Vec<PathBuf> {
        self.ros
            .as_deref()
            .map(|v| v.split(':').filter(|s| !s.is_empty()).map(PathBuf::from).collect())
            .unwrap_or_default()
    }

    fn relative(&self, p: &str) -> PathBuf {
        let p = Path::new(p);
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.base.join(p)
        }
    }
}
