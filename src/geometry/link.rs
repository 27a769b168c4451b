//! One link of the geometry model: its body, its frame on that body, its shapes.

use nalgebra::Isometry3;

use super::shape::{Placed, Visual};

/// One link: its body, its frame on that body, its shapes.
///
/// # Example
/// ```
/// let g = ikpath::geometry::RobotGeometry::approximate(&ikpath::robot::Robot::akb_irv1());
/// let l = &g.links()[2];
/// assert_eq!((l.name.as_str(), l.body), ("link_2", 2));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// The link's name (the URDF's).
    pub name: String,
    /// The body that carries it: 0 the base, `i` what joint `i` moves.
    pub body: usize,
    /// The link frame in the body's frame.
    pub offset: Isometry3<f64>,
    /// Collision shapes, in the link frame.
    pub collision: Vec<Placed>,
    /// Visual elements, in the link frame.
    pub visual: Vec<Visual>,
}
