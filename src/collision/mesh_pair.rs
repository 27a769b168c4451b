//! The narrow phase of two triangle meshes: one traversal of both BVHs at once.
//!
//! parry3d's `closest_points` on two meshes walks the first mesh's BVH against the second mesh's
//! whole bounding box and runs a query into the second BVH for every triangle it reaches: where
//! two meshes come close, most triangles of the first reach the second. Here both trees descend
//! together, a pair of nodes is kept while their boxes (the second's moved into the first's
//! frame and boxed again, a larger box, so a lower bound still) come within the best distance
//! found so far, and each pair of triangles is parry3d's support-map query, as parry3d runs it
//! for two triangles; an intersecting pair ends the search. The answer is the smallest distance
//! of a triangle pair within the margin, which is what parry3d's query returns.

use std::cell::Cell;

use parry3d_f64::math::{Matrix, Pose, Vector};
use parry3d_f64::partitioning::BvhNode;
use parry3d_f64::query::details::closest_points_support_map_support_map;
use parry3d_f64::query::ClosestPoints;
use parry3d_f64::shape::TriMesh;

/// The smallest distance between the triangles of `a` (at `pa`) and `b` (at `pb`) if it is below
/// `margin` (metres, positive), `Some(0.0)` when two triangles intersect; `None` when every
/// triangle pair is at least `margin` apart.
pub(super) fn within(pa: &Pose, a: &TriMesh, pb: &Pose, b: &TriMesh, margin: f64) -> Option<f64> {
    let pos12 = pa.inv_mul(pb);
    let pos21 = pos12.inverse();
    let rot = Matrix::from_quat(pos12.rotation);
    let abs_rot = Matrix::from_cols(rot.x_axis.abs(), rot.y_axis.abs(), rot.z_axis.abs());
    let best = Cell::new(margin);
    let gap = |n1: &BvhNode, n2: &BvhNode| {
        let (c1, h1) = ((n1.mins() + n1.maxs()) * 0.5, (n1.maxs() - n1.mins()) * 0.5);
        let (c2, h2) = ((n2.mins() + n2.maxs()) * 0.5, (n2.maxs() - n2.mins()) * 0.5);
        let c2 = pos12.transform_point(c2);
        let h2 = abs_rot * h2;
        ((c1 - c2).abs() - h1 - h2).max(Vector::ZERO).length()
    };
    for (i, j) in a.bvh().leaf_pairs(b.bvh(), |n1, n2| gap(n1, n2) < best.get()) {
        let (t1, t2) = (a.triangle(i), b.triangle(j));
        // as parry3d's composite query runs it: the second shape's triangle first, in its frame
        match closest_points_support_map_support_map(&pos21, &t2, &t1, margin) {
            ClosestPoints::Intersecting => return Some(0.0),
            ClosestPoints::WithinMargin(p2, p1) => {
                let d = (p1 - pos12.transform_point(p2)).length();
                if d < best.get() {
                    best.set(d);
                }
            }
            ClosestPoints::Disjoint => {}
        }
    }
    let d = best.get();
    (d < margin).then_some(d)
}
