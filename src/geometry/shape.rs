//! Shapes of robot links, tools and scene objects, each placed at an origin in its frame.
//!
//! Primitives follow the URDF: a box by its full extents, centred on its origin; a cylinder and a
//! capsule along their local `z`, centred (a capsule's `length` is its cylindrical part, the two
//! half-spheres add `radius` at each end); a sphere about its origin. Metres throughout. A mesh is
//! shared ([`std::sync::Arc`]) between every element that uses the same file at the same scale.

use std::sync::Arc;

use nalgebra::{Isometry3, Point3, Vector3};

use super::mesh::Mesh;
use crate::error::Result;

/// One shape in its own frame.
///
/// # Example
/// ```
/// use ikpath::geometry::Shape;
/// let s = Shape::Cylinder { radius: 0.02, length: 0.09 };
/// assert!(s.validate("tool").is_ok());
/// assert!(Shape::Sphere { radius: 0.0 }.validate("ball").is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A box of full extents `size` (metres), centred.
    Box {
        /// Full extents along local x, y, z, metres.
        size: [f64; 3],
    },
    /// A cylinder along local `z`, centred.
    Cylinder {
        /// Metres.
        radius: f64,
        /// Full length along `z`, metres.
        length: f64,
    },
    /// A sphere about the origin.
    Sphere {
        /// Metres.
        radius: f64,
    },
    /// A capsule along local `z`, centred: the points within `radius` of the segment from
    /// `(0, 0, -length/2)` to `(0, 0, length/2)`.
    Capsule {
        /// Metres.
        radius: f64,
        /// Length of the segment (the cylindrical part), metres; 0 is a sphere.
        length: f64,
    },
    /// A triangle mesh in the shape's frame.
    Mesh(Arc<Mesh>),
}

impl Shape {
    /// Checks the sizes: finite, positive (a capsule's `length` may be 0); `what` names the
    /// element in the message (for example `object 'table'`).
    ///
    /// # Errors
    /// [`crate::Error::InvalidSetting`] naming `what` and the size.
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::Shape;
    /// let e = Shape::Box { size: [1.0, f64::NAN, 1.0] }.validate("object 'table'").unwrap_err();
    /// assert!(e.to_string().contains("object 'table'.box[1]"));
    /// ```
    pub fn validate(&self, what: &str) -> Result<()> {
        let positive = |field: String, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(crate::error::Error::invalid_setting(
                    field,
                    v,
                    "a size is finite and positive (metres)",
                ))
            }
        };
        match self {
            Shape::Box { size } => {
                for (i, v) in size.iter().enumerate() {
                    positive(format!("{what}.box[{i}]"), *v)?;
                }
                Ok(())
            }
            Shape::Cylinder { radius, length } => {
                positive(format!("{what}.cylinder.radius"), *radius)?;
                positive(format!("{what}.cylinder.length"), *length)
            }
            Shape::Sphere { radius } => positive(format!("{what}.sphere.radius"), *radius),
            Shape::Capsule { radius, length } => {
                positive(format!("{what}.capsule.radius"), *radius)?;
                if length.is_finite() && *length >= 0.0 {
                    Ok(())
                } else {
                    Err(crate::error::Error::invalid_setting(
                        format!("{what}.capsule.length"),
                        length,
                        "a capsule's length is finite and not negative (metres)",
                    ))
                }
            }
            Shape::Mesh(_) => Ok(()),
        }
    }

    /// An upper bound on `f` over the shape, for a function `f` of points that is convex and
    /// 1-Lipschitz (a distance to a point or to a line): exact on boxes and meshes (the largest
    /// value of a convex function over a polytope is at a vertex), and `f(centre) + radius`-style
    /// bounds on the round shapes. Points in the shape's frame, metres.
    ///
    /// # Complexity
    /// Constant for primitives, `O(vertices)` for a mesh.
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::Shape;
    /// let b = Shape::Box { size: [2.0, 2.0, 2.0] };
    /// let r = b.max_of(|p| p.coords.norm());
    /// assert!((r - 3f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn max_of(&self, f: impl Fn(&Point3<f64>) -> f64) -> f64 {
        match self {
            Shape::Box { size } => {
                let h = Vector3::from(*size) / 2.0;
                let mut best = f64::NEG_INFINITY;
                for i in 0..8 {
                    let p = Point3::new(
                        if i & 1 == 0 { -h.x } else { h.x },
                        if i & 2 == 0 { -h.y } else { h.y },
                        if i & 4 == 0 { -h.z } else { h.z },
                    );
                    best = best.max(f(&p));
                }
                best
            }
            Shape::Cylinder { radius, length } | Shape::Capsule { radius, length } => {
                let (a, b) = (
                    Point3::new(0.0, 0.0, -length / 2.0),
                    Point3::new(0.0, 0.0, length / 2.0),
                );
                f(&a).max(f(&b)) + radius
            }
            Shape::Sphere { radius } => f(&Point3::origin()) + radius,
            Shape::Mesh(m) => m
                .vertices()
                .iter()
                .map(|v| f(&Point3::from(*v)))
                .fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// The shape's triangles, if it is a mesh.
    pub fn mesh(&self) -> Option<&Mesh> {
        match self {
            Shape::Mesh(m) => Some(m),
            _ => None,
        }
    }
}

/// A shape at an origin (its pose) in a frame: a link's frame, the tool frame, the base frame.
///
/// # Example
/// ```
/// use ikpath::geometry::{Placed, Shape};
/// let p = Placed::new(Shape::Sphere { radius: 0.1 }, nalgebra::Isometry3::translation(0.0, 0.0, 1.0));
/// assert_eq!(p.origin.translation.z, 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    /// The shape.
    pub shape: Shape,
    /// The shape's frame in the frame it is placed in.
    pub origin: Isometry3<f64>,
}

impl Placed {
    /// A shape at `origin`.
    pub fn new(shape: Shape, origin: Isometry3<f64>) -> Placed {
        Placed { shape, origin }
    }

    /// An upper bound on `f` over the placed shape (`f` convex and 1-Lipschitz, in the outer
    /// frame); see [`Shape::max_of`].
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::{Placed, Shape};
    /// let p = Placed::new(Shape::Sphere { radius: 0.1 }, nalgebra::Isometry3::translation(0.0, 0.0, 1.0));
    /// assert!((p.max_of(|x| x.coords.norm()) - 1.1).abs() < 1e-15);
    /// ```
    pub fn max_of(&self, f: impl Fn(&Point3<f64>) -> f64) -> f64 {
        self.shape.max_of(|p| f(&(self.origin * p)))
    }
}

/// A visual element of a link, for a viewer: a mesh file (COLLADA, STL, OBJ: not read by ikpath)
/// or a primitive, at its origin in the link frame, with its scale and material colour.
///
/// # Example
/// ```
/// use ikpath::geometry::{Visual, VisualGeometry};
/// let v = Visual { geometry: VisualGeometry::Primitive(ikpath::geometry::Shape::Sphere { radius: 0.1 }),
///     origin: nalgebra::Isometry3::identity(), color: Some([1.0, 0.5, 0.0, 1.0]) };
/// assert!(matches!(v.geometry, VisualGeometry::Primitive(_)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Visual {
    /// What to draw.
    pub geometry: VisualGeometry,
    /// Its frame in the link frame.
    pub origin: Isometry3<f64>,
    /// RGBA in `[0, 1]`, from the element's `<material>` or the robot's material of that name.
    pub color: Option<[f64; 4]>,
}

/// What a [`Visual`] draws.
#[derive(Debug, Clone, PartialEq)]
pub enum VisualGeometry {
    /// A mesh file, resolved, with the per-axis scale the URDF gives it.
    File {
        /// The reference as written and the file it resolved to.
        source: super::mesh::MeshSource,
        /// Per-axis scale.
        scale: [f64; 3],
    },
    /// A primitive shape.
    Primitive(Shape),
}
