//! The scene: what the robot must keep clear of, as an immutable value read from a TOML file.
//!
//! ```toml
//! clearance = 0.01                     # m, robot and tool to every object; default 0
//! self_clearance = 0.0                 # m, between checked robot links (and the tool); default 0
//! allow = [["torch", "seam_plate"]]    # name pairs never checked (objects, links, the tool)
//! [[object]]                           # any number
//! name = "table"                       # unique
//! box = [0.8, 1.6, 0.05]               # full extents; or cylinder = {radius, length} (along local z),
//!                                      # sphere = {radius}, mesh = "part.stl" (+ scale)
//! pose = [1.0, 0.0, 0.25, 0, 0, 0]     # x y z roll pitch yaw of the shape's centre, robot base frame
//! [tool]                               # optional, rigidly attached to the tool frame
//! name = "torch"
//! cylinder = { radius = 0.02, length = 0.09 }
//! pose = [0, 0, 0.045, 0, 0, 0]        # in the tool frame
//! ```
//!
//! Strict: an unknown field, a duplicate name, a number that is not finite, a size that is not
//! positive, a clearance that is negative, an object with no shape or two, a mesh that is missing,
//! malformed or over the caps ([`crate::tol::MAX_MESH_BYTES`],
//! [`crate::tol::MAX_MESH_TRIANGLES`], [`crate::tol::MAX_MODEL_TRIANGLES`] over the scene)
//! are errors naming the file and the field. Mesh paths are relative to the scene file (a mesh's
//! own coordinates are its frame, placed by `pose`; `scale` is one factor or three). Names in
//! `allow` are checked against a robot when a [`crate::collision::Checker`] is built. The tool is
//! never checked against the robot's last two bodies (the wrist and the flange it is mounted on).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use serde::Deserialize;

use crate::error::{Error, Result};
use crate::geometry::{Mesh, Placed, Shape};
use crate::limits::{MAX_MODEL_TRIANGLES, MAX_SCENE_OBJECTS};

/// One object of the scene (or the tool): a named shape at a pose.
///
/// # Example
/// ```
/// let s = ikpath::scene::Scene::from_toml_str("[[object]]\nname = \"ball\"\nsphere = { radius = 0.1 }\npose = [1, 0, 0, 0, 0, 0]\n",
///     "cell.toml".as_ref()).unwrap();
/// assert_eq!(s.objects[0].placed.origin.translation.x, 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SceneObject {
    /// The object's unique name.
    pub name: String,
    /// Its shape at its pose (in the base frame; for the tool, in the tool frame).
    pub placed: Placed,
    /// The mesh file, for a mesh object.
    pub file: Option<PathBuf>,
}

/// A scene: clearances, allowed pairs, objects and an optional tool.
///
/// # Example
/// ```
/// let s = ikpath::scene::Scene::empty();
/// assert!(s.objects.is_empty() && s.tool.is_none() && s.clearance == 0.0);
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scene {
    /// Where it was read from (empty for [`Scene::empty`]).
    pub source: String,
    /// Metres, robot and tool to every object.
    pub clearance: f64,
    /// Metres, between checked robot links and between the tool and the links.
    pub self_clearance: f64,
    /// Name pairs never checked.
    pub allow: Vec<(String, String)>,
    /// The objects, in file order.
    pub objects: Vec<SceneObject>,
    /// The tool, attached to the tool frame.
    pub tool: Option<SceneObject>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneForm {
    #[serde(default)]
    clearance: f64,
    #[serde(default)]
    self_clearance: f64,
    #[serde(default)]
    allow: Vec<Vec<String>>,
    #[serde(default)]
    object: Vec<ObjectForm>,
    tool: Option<ObjectForm>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectForm {
    name: String,
    #[serde(rename = "box")]
    box_: Option<[f64; 3]>,
    cylinder: Option<CylinderForm>,
    sphere: Option<SphereForm>,
    mesh: Option<String>,
    scale: Option<ScaleForm>,
    pose: [f64; 6],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CylinderForm {
    radius: f64,
    length: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SphereForm {
    radius: f64,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum ScaleForm {
    One(f64),
    Three([f64; 3]),
}

impl Scene {
    /// No objects, no tool, clearances 0.
    pub fn empty() -> Scene {
        Scene::default()
    }

    /// Reads a scene file.
    ///
    /// # Errors
    /// The errors of [`crate::fsio::read_text`]; then those of [`Scene::from_toml_str`].
    ///
    /// # Example
    /// ```no_run
    /// let s = ikpath::scene::Scene::from_file("cell.toml").unwrap();
    /// println!("{} objects", s.objects.len());
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<Scene> {
        let path = path.as_ref();
        Scene::from_toml_str(&crate::fsio::read_text(path)?, path)
    }

    /// Parses scene TOML; `file` names it in errors and anchors relative mesh paths.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming `file` and the field: see the module docs.
    ///
    /// # Complexity
    /// Linear in the text and the meshes it names.
    ///
    /// # Example
    /// ```
    /// use ikpath::scene::Scene;
    /// let e = Scene::from_toml_str("[[object]]\nname = \"t\"\nbox = [1, 0, 1]\npose = [0, 0, 0, 0, 0, 0]\n", "cell.toml".as_ref()).unwrap_err();
    /// assert_eq!(e.to_string(), "cell.toml: object 't': box[1] = 0: a size is finite and positive (metres)");
    /// ```
    pub fn from_toml_str(text: &str, file: &Path) -> Result<Scene> {
        let text = crate::fsio::strip_bom(text);
        let origin = file.display().to_string();
        let fail = |message: String| Error::InputFile {
            path: origin.clone(),
            message,
        };
        let form: SceneForm = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            match line {
                Some(l) => fail(format!("line {l}: {}", e.message().trim())),
                None => fail(e.message().trim().to_string()),
            }
        })?;
        for (key, v) in [("clearance", form.clearance), ("self_clearance", form.self_clearance)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(fail(format!(
                    "{key} = {v}: a clearance is finite and not negative (metres)"
                )));
            }
        }
        if form.object.len() > MAX_SCENE_OBJECTS {
            return Err(fail(format!(
                "{} objects: more than the {MAX_SCENE_OBJECTS} a scene may have (tol::MAX_SCENE_OBJECTS)",
                form.object.len()
            )));
        }
        let dir = file.parent().unwrap_or(Path::new("."));
        let mut triangles = 0usize;
        let mut objects = Vec::with_capacity(form.object.len());
        let mut names: Vec<String> = Vec::new();
        let mut read = |o: &ObjectForm, what: &str| -> Result<SceneObject> {
            let obj = object(o, what, dir).map_err(&fail)?;
            if names.contains(&o.name) {
                return Err(fail(format!("{what}: the name is already used by another object")));
            }
            names.push(o.name.clone());
            if let Shape::Mesh(m) = &obj.placed.shape {
                triangles += m.triangles().len();
                if triangles > MAX_MODEL_TRIANGLES {
                    return Err(fail(format!(
                        "{what}: the scene's meshes hold more than the {MAX_MODEL_TRIANGLES} triangles a scene may have (tol::MAX_MODEL_TRIANGLES)"
                    )));
                }
            }
            Ok(obj)
        };
        for o in &form.object {
            objects.push(read(o, &format!("object '{}'", o.name))?);
        }
        let tool = match &form.tool {
            Some(t) => Some(read(t, &format!("tool '{}'", t.name))?),
            None => None,
        };
        let mut allow = Vec::with_capacity(form.allow.len());
        for (i, pair) in form.allow.iter().enumerate() {
            match pair.as_slice() {
                [a, b] if a != b => allow.push((a.clone(), b.clone())),
                [a, _] => {
                    return Err(fail(format!(
                        "allow[{i}] = ['{a}', '{a}']: a pair names two different things"
                    )))
                }
                _ => {
                    return Err(fail(format!(
                        "allow[{i}] has {} names: each entry is a pair [a, b]",
                        pair.len()
                    )))
                }
            }
        }
        Ok(Scene {
            source: origin.clone(),
            clearance: form.clearance,
            self_clearance: form.self_clearance,
            allow,
            objects,
            tool,
        })
    }

    /// The scene's object and tool names, objects first.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.objects.iter().chain(self.tool.iter()).map(|o| o.name.as_str())
    }
}

/// One object's shape and pose; messages start with `what` (for example `object 'table'`).
fn object(o: &ObjectForm, what: &str, dir: &Path) -> std::result::Result<SceneObject, String> {
    if o.name.trim().is_empty() {
        return Err(format!("{what}: a name is not empty"));
    }
    if let Some(i) = o.pose.iter().position(|v| !v.is_finite()) {
        return Err(format!("{what}: pose[{i}] = {} is not finite", o.pose[i]));
    }
    let given: Vec<&str> = [
        ("box", o.box_.is_some()),
        ("cylinder", o.cylinder.is_some()),
        ("sphere", o.sphere.is_some()),
        ("mesh", o.mesh.is_some()),
    ]
    .iter()
    .filter(|(_, g)| *g)
    .map(|(k, _)| *k)
    .collect();
    if given.len() != 1 {
        return Err(format!(
            "{what}: give exactly one shape (box, cylinder, sphere or mesh), not {}",
            if given.is_empty() {
                "none".to_string()
            } else {
                given.join(" and ")
            }
        ));
    }
    if o.scale.is_some() && o.mesh.is_none() {
        return Err(format!("{what}: scale applies to a mesh only"));
    }
    let positive = |field: String, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(format!("{what}: {field} = {v}: a size is finite and positive (metres)"))
        }
    };
    let mut file = None;
    let shape = if let Some(b) = o.box_ {
        for (i, v) in b.iter().enumerate() {
            positive(format!("box[{i}]"), *v)?;
        }
        Shape::Box { size: b }
    } else if let Some(c) = &o.cylinder {
        positive("cylinder.radius".into(), c.radius)?;
        positive("cylinder.length".into(), c.length)?;
        Shape::Cylinder {
            radius: c.radius,
            length: c.length,
        }
    } else if let Some(s) = &o.sphere {
        positive("sphere.radius".into(), s.radius)?;
        Shape::Sphere { radius: s.radius }
    } else {
        let name = o.mesh.as_deref().unwrap_or_default();
        let scale = match o.scale {
            None => [1.0; 3],
            Some(ScaleForm::One(s)) => [s; 3],
            Some(ScaleForm::Three(s)) => s,
        };
        for (i, v) in scale.iter().enumerate() {
            if !(v.is_finite() && *v > 0.0) {
                return Err(format!(
                    "{what}: scale[{i}] = {v}: a scale factor is finite and positive"
                ));
            }
        }
        let p = Path::new(name);
        let path = if p.is_absolute() { p.to_path_buf() } else { dir.join(p) };
        if !path.is_file() {
            return Err(format!("{what}: mesh '{name}': no file {}", path.display()));
        }
        let mesh = Mesh::load(&path, scale).map_err(|e| match e {
            crate::error::Error::InputFile { message, .. } => format!("{what}: mesh '{name}': {message}"),
            crate::error::Error::Io { cause, .. } => format!("{what}: mesh '{name}': {cause}"),
            other => format!("{what}: mesh '{name}': {other}"),
        })?;
        file = Some(path);
        Shape::Mesh(Arc::new(mesh))
    };
    let [x, y, z, roll, pitch, yaw] = o.pose;
    Ok(SceneObject {
        name: o.name.clone(),
        placed: Placed::new(
            shape,
            Isometry3::from_parts(
                Translation3::new(x, y, z),
                UnitQuaternion::from_euler_angles(roll, pitch, yaw),
            ),
        ),
        file,
    })
}
