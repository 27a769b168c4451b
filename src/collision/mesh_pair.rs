//! The narrow phase of a triangle mesh against another mesh or a convex shape: one traversal of
//! bounding-box trees that are tight in a common frame.
//!
//! parry3d's `closest_points` and `distance` on two meshes walk the first mesh's tree against the
//! second mesh's whole bounding box and run a query into the second tree for every triangle they
//! reach: where two meshes come close, most triangles of the first reach the second. A mesh
//! against a large rotated box fares no better (the box's bounding box in the mesh's frame bounds
//! nothing). Here each mesh has its own tree of axis-aligned boxes over its triangles
//! ([`TriTree`], built once). A query moves one mesh into the frame of the other (of two meshes,
//! the one with fewer vertices; a mesh against a convex shape, into the shape's frame): its
//! vertices are transformed and its tree's boxes refitted to them, so that both sides' boxes are
//! exact in one frame and their gap bounds the distance of everything inside from below. The
//! search goes depth first, the nearer of two child pairs first (as parry3d's own tree search
//! does), skips a pair whose bound reaches the best distance found, and ends at the first
//! intersecting pair of triangles. Each pair of triangles (or a triangle and the shape) is
//! parry3d's own query, so the answer is the smallest such distance, which is what parry3d's
//! query returns (to its rounding: the vertices are moved here, not the query's frame).

use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::details::closest_points_support_map_support_map;
use parry3d_f64::query::{ClosestPoints, DefaultQueryDispatcher, QueryDispatcher};
use parry3d_f64::shape::{Shape, Triangle};

/// Triangles per leaf at most.
const LEAF: usize = 2;

/// A node of a [`TriTree`]: its box, and its children or triangles.
#[derive(Debug, Clone, Copy)]
struct Node {
    mins: Vector,
    maxs: Vector,
    /// Leaf: the first of `count` triangles in [`TriTree::triangles`]; inner: the left child's
    /// index (the right child follows it; children come after their parent).
    first: u32,
    /// Triangles of a leaf; 0 for an inner node.
    count: u32,
}

/// A tree of axis-aligned boxes over a mesh's triangles, in the mesh's frame (median splits on
/// the longest axis of the triangles' centres).
#[derive(Debug, Clone)]
pub(super) struct TriTree {
    nodes: Vec<Node>,
    vertices: Vec<Vector>,
    /// Vertex indices, in leaf order.
    triangles: Vec<[u32; 3]>,
}

impl TriTree {
    /// The tree of a mesh (vertices in metres, triangles as vertex indices); `None` for a mesh
    /// without triangles.
    pub(super) fn new(vertices: &[Vector], indices: &[[u32; 3]]) -> Option<TriTree> {
        if indices.is_empty() {
            return None;
        }
        let mut tree = TriTree {
            nodes: Vec::with_capacity(2 * indices.len() / LEAF + 1),
            vertices: vertices.to_vec(),
            triangles: indices.to_vec(),
        };
        tree.nodes.push(blank());
        let mut triangles = std::mem::take(&mut tree.triangles);
        tree.build(0, &mut triangles, 0);
        tree.triangles = triangles;
        Some(tree)
    }

    /// Bytes held: nodes, vertices and triangles.
    pub(super) fn bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>()
            + self.vertices.len() * std::mem::size_of::<Vector>()
            + self.triangles.len() * 12
    }

    /// Fills node `at` with the box of `tris` (which start at `offset` in the tree's list),
    /// splitting it when it holds more than [`LEAF`] triangles.
    fn build(&mut self, at: usize, tris: &mut [[u32; 3]], offset: usize) {
        let v = &self.vertices;
        let centre = |t: &[u32; 3]| (v[t[0] as usize] + v[t[1] as usize] + v[t[2] as usize]) / 3.0;
        let (mut mins, mut maxs) = (Vector::splat(f64::INFINITY), Vector::splat(f64::NEG_INFINITY));
        let (mut cmin, mut cmax) = (mins, maxs);
        for t in tris.iter() {
            for &i in t {
                mins = mins.min(v[i as usize]);
                maxs = maxs.max(v[i as usize]);
            }
            let c = centre(t);
            cmin = cmin.min(c);
            cmax = cmax.max(c);
        }
        self.nodes[at].mins = mins;
        self.nodes[at].maxs = maxs;
        if tris.len() <= LEAF {
            self.nodes[at].first = offset as u32;
            self.nodes[at].count = tris.len() as u32;
            return;
        }
        let e = cmax - cmin;
        let axis = if e.x >= e.y && e.x >= e.z {
            0
        } else if e.y >= e.z {
            1
        } else {
            2
        };
        let mid = tris.len() / 2;
        tris.select_nth_unstable_by(mid, |x, y| centre(x)[axis].total_cmp(&centre(y)[axis]));
        let left = self.nodes.len();
        self.nodes.push(blank());
        self.nodes.push(blank());
        self.nodes[at].first = left as u32;
        self.nodes[at].count = 0;
        let (lo, hi) = tris.split_at_mut(mid);
        self.build(left, lo, offset);
        self.build(left + 1, hi, offset + mid);
    }

    /// The tree moved by `pose`: its vertices transformed, every box refitted to them (children
    /// come after their parents, so one pass from the last node up).
    fn moved(&self, pose: &Pose) -> Moved {
        let vertices: Vec<Vector> = self.vertices.iter().map(|v| pose.transform_point(*v)).collect();
        let mut boxes = vec![(Vector::ZERO, Vector::ZERO); self.nodes.len()];
        for k in (0..self.nodes.len()).rev() {
            let n = &self.nodes[k];
            boxes[k] = if n.count > 0 {
                let (mut lo, mut hi) = (Vector::splat(f64::INFINITY), Vector::splat(f64::NEG_INFINITY));
                for t in &self.triangles[n.first as usize..(n.first + n.count) as usize] {
                    for &i in t {
                        lo = lo.min(vertices[i as usize]);
                        hi = hi.max(vertices[i as usize]);
                    }
                }
                (lo, hi)
            } else {
                let (l, r) = (boxes[n.first as usize], boxes[n.first as usize + 1]);
                (l.0.min(r.0), l.1.max(r.1))
            };
        }
        Moved { vertices, boxes }
    }

    fn triangle(&self, t: usize) -> Triangle {
        self.triangle_of(&self.vertices, t)
    }

    fn triangle_of(&self, vertices: &[Vector], t: usize) -> Triangle {
        let [a, b, c] = self.triangles[t];
        Triangle::new(vertices[a as usize], vertices[b as usize], vertices[c as usize])
    }
}

fn blank() -> Node {
    Node {
        mins: Vector::ZERO,
        maxs: Vector::ZERO,
        first: 0,
        count: 0,
    }
}

/// A tree's vertices and boxes in another frame.
struct Moved {
    vertices: Vec<Vector>,
    boxes: Vec<(Vector, Vector)>,
}

/// The gap between two boxes (0 when they overlap), metres.
fn gap((amin, amax): (Vector, Vector), (bmin, bmax): (Vector, Vector)) -> f64 {
    (amin - bmax).max(bmin - amax).max(Vector::ZERO).length()
}

/// The smallest distance between the triangles of `a` (at `pa`) and `b` (at `pb`), metres, if it
/// is below `margin` (positive, or infinite for the exact distance), `Some(0.0)` when two
/// triangles intersect; `None` when every triangle pair is at least `margin` apart.
pub(super) fn within(pa: &Pose, a: &TriTree, pb: &Pose, b: &TriTree, margin: f64) -> Option<f64> {
    // the mesh with fewer vertices moves into the other's frame
    let (fixed, pf, moving, pm) = if b.vertices.len() <= a.vertices.len() {
        (a, pa, b, pb)
    } else {
        (b, pb, a, pa)
    };
    let m = moving.moved(&pf.inv_mul(pm));
    let fixed_box = |k: u32| {
        let n = &fixed.nodes[k as usize];
        (n.mins, n.maxs)
    };
    let bound = |i: u32, j: u32| gap(fixed_box(i), m.boxes[j as usize]);
    let mut best = margin;
    // depth first, the nearer child pair first (pushed last), pairs skipped once their bound
    // reaches the best distance found
    let mut stack: Vec<(f64, u32, u32)> = Vec::with_capacity(64);
    let first = bound(0, 0);
    if first < best {
        stack.push((first, 0, 0));
    }
    while let Some((low, i, j)) = stack.pop() {
        if low >= best {
            continue;
        }
        let (nf, nm) = (&fixed.nodes[i as usize], &moving.nodes[j as usize]);
        match (nf.count > 0, nm.count > 0) {
            (true, true) => {
                for tf in nf.first..nf.first + nf.count {
                    let t1 = fixed.triangle(tf as usize);
                    for tm in nm.first..nm.first + nm.count {
                        let t2 = moving.triangle_of(&m.vertices, tm as usize);
                        match closest_points_support_map_support_map(&Pose::IDENTITY, &t1, &t2, best) {
                            ClosestPoints::Intersecting => return Some(0.0),
                            ClosestPoints::WithinMargin(p1, p2) => best = best.min((p1 - p2).length()),
                            ClosestPoints::Disjoint => {}
                        }
                    }
                }
            }
            (leaf_f, leaf_m) => {
                // split the inner node, the larger one when both are
                let size = |(lo, hi): (Vector, Vector)| (hi - lo).length_squared();
                let split_fixed = !leaf_f && (leaf_m || size(fixed_box(i)) >= size(m.boxes[j as usize]));
                let children = if split_fixed {
                    [nf.first, nf.first + 1].map(|c| (bound(c, j), c, j))
                } else {
                    [nm.first, nm.first + 1].map(|c| (bound(i, c), i, c))
                };
                push_nearer_last(&mut stack, children, best);
            }
        }
    }
    (best < margin).then_some(best)
}

/// The smallest distance between the triangles of mesh `a` (at `pa`) and the convex shape `b`
/// (at `pb`), as [`within`]: the mesh moved into the shape's frame, its boxes against the
/// shape's own box there; each triangle against the shape by parry3d's query.
pub(super) fn within_shape(pa: &Pose, a: &TriTree, pb: &Pose, b: &dyn Shape, margin: f64) -> Option<f64> {
    let m = a.moved(&pb.inv_mul(pa));
    let own = b.compute_local_aabb();
    let shape_box = (own.mins, own.maxs);
    let dispatcher = DefaultQueryDispatcher;
    let mut best = margin;
    let mut stack: Vec<(f64, u32)> = Vec::with_capacity(32);
    let first = gap(m.boxes[0], shape_box);
    if first < best {
        stack.push((first, 0));
    }
    while let Some((low, i)) = stack.pop() {
        if low >= best {
            continue;
        }
        let n = &a.nodes[i as usize];
        if n.count > 0 {
            for t in n.first..n.first + n.count {
                let tri = a.triangle_of(&m.vertices, t as usize);
                match dispatcher.closest_points(&Pose::IDENTITY, &tri, b, best) {
                    Ok(ClosestPoints::Intersecting) | Err(_) => return Some(0.0),
                    Ok(ClosestPoints::WithinMargin(p1, p2)) => best = best.min((p1 - p2).length()),
                    Ok(ClosestPoints::Disjoint) => {}
                }
            }
        } else {
            let [x, y] = [n.first, n.first + 1].map(|c| (gap(m.boxes[c as usize], shape_box), c));
            let (near, far) = if x.0 <= y.0 { (x, y) } else { (y, x) };
            for e in [far, near] {
                if e.0 < best {
                    stack.push(e);
                }
            }
        }
    }
    (best < margin).then_some(best)
}

/// Pushes the two child pairs whose bound is below `best`, the nearer last (popped first).
fn push_nearer_last(stack: &mut Vec<(f64, u32, u32)>, [x, y]: [(f64, u32, u32); 2], best: f64) {
    let (near, far) = if x.0 <= y.0 { (x, y) } else { (y, x) };
    for e in [far, near] {
        if e.0 < best {
            stack.push(e);
        }
    }
}
