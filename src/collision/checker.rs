//! The checker: bodies and pairs built from a robot's geometry and a scene, and the pose queries
//! (broad phase, then parry3d's exact distances).

use std::collections::HashMap;
use std::sync::Arc;

use nalgebra::{Isometry3, Point3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query;
use parry3d_f64::query::gjk::{self, CsoPoint, VoronoiSimplex};
use parry3d_f64::shape::{SharedShape, SupportMap};
use rayon::prelude::*;

use super::hull::Hull;
use super::mesh_pair::{self, TriTree};
use crate::error::{Error, Result};
use crate::geometry::{Mesh, Placed, RobotGeometry, Shape};
use crate::robot::Joints;
use crate::scene::Scene;

/// What a checked body is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyKind {
    /// A robot link.
    Link,
    /// The scene's tool, on the tool frame.
    Tool,
    /// A scene object, fixed in the base frame.
    Object,
}

/// One convex-or-mesh piece of a body, in the body's frame.
#[derive(Debug, Clone)]
struct Part {
    shape: SharedShape,
    /// The mesh's convex hull (a lower bound on distances), for meshes.
    hull: Option<Arc<Hull>>,
    /// The mesh's tree of triangles, for the narrow phase of two meshes.
    tree: Option<Arc<TriTree>>,
    /// The part in its body's frame.
    local: Pose,
    /// For a capsule or a sphere: (half length along local z, radius), for the closed-form
    /// distance between round shapes (GJK converges slowly on them).
    round: Option<(f64, f64)>,
    /// Upper bounds on the distance of any point of the part from the axis of joint `j` (metres),
    /// for the joints that move it (zero for the others).
    reach: [f64; 6],
}

impl Part {
    /// The convex volume the broad phase bounds the part by (the hull of a mesh, the shape itself
    /// otherwise), with the allowance its support function needs ([`Hull::pad`]).
    fn support(&self) -> Option<(&dyn SupportMap, f64)> {
        match &self.hull {
            Some(h) => Some((&**h as &dyn SupportMap, h.pad())),
            None => self.shape.as_support_map().map(|g| (g, 0.0)),
        }
    }
}

#[derive(Debug, Clone)]
struct Body {
    name: String,
    kind: BodyKind,
    /// The chain body that carries it (0 the base, `i` joint `i`'s), `None` for scene objects.
    carrier: Option<usize>,
    /// The body's frame in its carrier's frame (for objects: in the base frame).
    offset: Pose,
    parts: Vec<Part>,
}

/// One checked pair of parts; a pair of bodies with several parts has one check per part pair.
#[derive(Debug, Clone)]
pub(super) struct Check {
    pub(super) pair: usize,
    /// (body, part) of each side.
    a: (usize, usize),
    b: (usize, usize),
    pub(super) required: f64,
    /// The motion bound of this part pair is `sum_j travel_j * weight_j` (metres).
    pub(super) weight: [f64; 6],
}

/// The smallest margin of one pose check, with the pair that has it.
///
/// # Example
/// ```
/// let d = ikpath::collision::PairDistance { pair: 0, distance: 0.05, required: 0.01 };
/// assert!((d.margin() - 0.04).abs() < 1e-15 && !d.violates());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairDistance {
    /// The pair ([`Checker::pair_names`]).
    pub pair: usize,
    /// Metres (0 when touching or overlapping); for a bound from the broad phase, a lower bound.
    pub distance: f64,
    /// The pair's required clearance, metres.
    pub required: f64,
}

impl PairDistance {
    /// `distance - required`, metres.
    pub fn margin(&self) -> f64 {
        self.distance - self.required
    }

    /// Whether the pair violates its clearance: `distance < required`, or touching.
    pub fn violates(&self) -> bool {
        violates(self.distance, self.required)
    }
}

pub(super) fn violates(distance: f64, required: f64) -> bool {
    distance < required || distance <= 0.0
}

/// The result of [`Checker::clearance`].
///
/// # Example
/// ```
/// let c = ikpath::collision::PoseClearance { clear: true, closest: None };
/// assert!(c.clear);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseClearance {
    /// No pair violates its clearance.
    pub clear: bool,
    /// The pair with the smallest margin, with its exact distance; `None` when nothing is checked.
    pub closest: Option<PairDistance>,
}

/// Search margins (metres) above which a mesh pair's narrow phase walks the meshes' own trees
/// ([`mesh_pair`]) rather than parry3d's search: parry3d's is faster where the margin is small
/// (an intersection test, what pose checks ask at a clearance of a few millimetres), its cost
/// grows with the margin (every triangle within it is queried to the margin), the trees' do not
/// (measured in `benches/collision.rs`).
const WIDE_MARGIN: f64 = 1e-2;

/// The chain in parry's math, for the checker's hot path.
#[derive(Debug, Clone)]
struct FastChain {
    origins: [Pose; 6],
    axes: [Vector; 6],
    sign: [f64; 6],
    offset: [f64; 6],
}

impl FastChain {
    fn frames(&self, q: &Joints) -> [Pose; 7] {
        let mut out = [Pose::IDENTITY; 7];
        for i in 0..6 {
            let angle = self.sign[i] * q[i] - self.offset[i];
            out[i + 1] = out[i] * self.origins[i] * Pose::from_rotation(Rotation::from_axis_angle(self.axes[i], angle));
        }
        out
    }
}

/// Converts a nalgebra isometry to parry's pose.
pub(crate) fn to_pose(i: &Isometry3<f64>) -> Pose {
    let t = i.translation.vector;
    let q = i.rotation.quaternion();
    Pose::from_parts(Vector::new(t.x, t.y, t.z), Rotation::from_xyzw(q.i, q.j, q.k, q.w))
}

/// The collision checker of one robot geometry in one scene: immutable, `Sync`, shared by
/// reference across threads.
///
/// # Example
/// ```
/// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
/// let robot = Robot::akb_irv1();
/// let scene = Scene::from_toml_str("clearance = 0.01\n[[object]]\nname = \"post\"\n\
///     cylinder = { radius = 0.05, length = 1.0 }\npose = [0.45, 0, 0.5, 0, 0, 0]\n", "cell.toml".as_ref()).unwrap();
/// let checker = Checker::new(&RobotGeometry::approximate(&robot), &scene).unwrap();
/// assert!(!checker.is_clear(&[0.0; 6]));            // the arm stretches through the post
/// assert!(checker.is_clear(&[1.5, 0.0, 0.0, 0.0, 0.0, 0.0])); // turned away from it
/// ```
#[derive(Debug, Clone)]
pub struct Checker {
    chain: FastChain,
    bodies: Vec<Body>,
    /// Pair names: (body a, body b).
    pairs: Vec<(usize, usize)>,
    pub(super) checks: Vec<Check>,
    approximate: bool,
    memory: usize,
}

impl Checker {
    /// Builds the checker: the geometry's links with collision shapes, the scene's tool and
    /// objects, and the pairs to check (module docs).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `allow`) for a name in the scene's `allow` that is no
    /// object, tool or link; (field `object`) for a scene name that is also a link's name.
    ///
    /// # Complexity
    /// Builds each mesh's BVH and hull once: `O(t log t)` for `t` triangles.
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// assert!(c.is_approximate());
    /// ```
    pub fn new(geometry: &RobotGeometry, scene: &Scene) -> Result<Checker> {
        let links = geometry.links();
        for name in scene.names() {
            if geometry.link_index(name).is_some() {
                return Err(Error::invalid_setting(
                    "object",
                    name,
                    format!(
                        "robot {} has a link of that name: scene names must differ from link names",
                        geometry.name()
                    ),
                ));
            }
        }
        for (a, b) in &scene.allow {
            for n in [a, b] {
                if geometry.link_index(n).is_none() && !scene.names().any(|s| s == n) {
                    return Err(Error::invalid_setting(
                        "allow",
                        format!("[{a}, {b}]"),
                        format!(
                            "'{n}' is no object, tool or link of robot {} in this scene",
                            geometry.name()
                        ),
                    ));
                }
            }
        }
        let allowed = |x: &str, y: &str| {
            scene
                .allow
                .iter()
                .any(|(a, b)| (a == x && b == y) || (a == y && b == x))
        };
        let chain = geometry.chain();
        let fast = FastChain {
            origins: std::array::from_fn(|i| to_pose(&chain.joints[i].origin)),
            axes: std::array::from_fn(|i| {
                let a = chain.joints[i].axis;
                Vector::new(a.x, a.y, a.z)
            }),
            sign: std::array::from_fn(|i| chain.joints[i].sign),
            offset: std::array::from_fn(|i| chain.joints[i].offset),
        };
        let mut meshes = MeshCache::default();
        let mut bodies = Vec::new();
        let mut link_body = HashMap::new();
        for (i, l) in links.iter().enumerate() {
            if l.collision.is_empty() {
                continue;
            }
            link_body.insert(i, bodies.len());
            bodies.push(Body {
                name: l.name.clone(),
                kind: BodyKind::Link,
                carrier: Some(l.body),
                offset: to_pose(&l.offset),
                parts: l
                    .collision
                    .iter()
                    .map(|p| meshes.part(p, chain, l.body, &l.offset))
                    .collect(),
            });
        }
        let tool_body = scene.tool.as_ref().map(|t| {
            bodies.push(Body {
                name: t.name.clone(),
                kind: BodyKind::Tool,
                carrier: Some(6),
                offset: to_pose(&chain.tool),
                parts: vec![meshes.part(&t.placed, chain, 6, &chain.tool)],
            });
            bodies.len() - 1
        });
        let first_object = bodies.len();
        for o in &scene.objects {
            bodies.push(Body {
                name: o.name.clone(),
                kind: BodyKind::Object,
                carrier: None,
                offset: Pose::IDENTITY,
                parts: vec![meshes.part(&o.placed, chain, 0, &Isometry3::identity())],
            });
        }
        // the pairs
        let mut pairs = Vec::new();
        let robot_side: Vec<usize> = (0..first_object).collect();
        for &a in &robot_side {
            for b in first_object..bodies.len() {
                if !allowed(&bodies[a].name, &bodies[b].name) {
                    pairs.push((a, b, scene.clearance));
                }
            }
        }
        for (i, j) in geometry.self_pairs() {
            let (a, b) = (link_body[&i], link_body[&j]);
            if !allowed(&bodies[a].name, &bodies[b].name) {
                pairs.push((a, b, scene.self_clearance));
            }
        }
        if let Some(t) = tool_body {
            for (&i, &a) in &link_body {
                if links[i].body <= 4 && !allowed(&bodies[a].name, &bodies[t].name) {
                    pairs.push((a, t, scene.self_clearance));
                }
            }
        }
        pairs.sort_by_key(|x| (x.0, x.1));
        let mut checks = Vec::new();
        for (k, &(a, b, required)) in pairs.iter().enumerate() {
            for pa in 0..bodies[a].parts.len() {
                for pb in 0..bodies[b].parts.len() {
                    let weight = weight(&bodies, (a, pa), (b, pb));
                    checks.push(Check {
                        pair: k,
                        a: (a, pa),
                        b: (b, pb),
                        required,
                        weight,
                    });
                }
            }
        }
        Ok(Checker {
            chain: fast,
            bodies,
            pairs: pairs.iter().map(|&(a, b, _)| (a, b)).collect(),
            checks,
            approximate: geometry.is_approximate(),
            memory: meshes.bytes,
        })
    }

    /// Whether the robot's shapes are the approximate capsule model (say so in every report).
    pub fn is_approximate(&self) -> bool {
        self.approximate
    }

    /// The number of checked body pairs.
    pub fn pair_count(&self) -> usize {
        self.pairs.len()
    }

    /// The names of a pair's two bodies (robot side first: a link or the tool).
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let scene = Scene::from_toml_str("[[object]]\nname = \"ball\"\nsphere = { radius = 0.1 }\npose = [2, 0, 0, 0, 0, 0]\n",
    ///     "cell.toml".as_ref()).unwrap();
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &scene).unwrap();
    /// // pairs are ordered by their bodies: robot links first (the base is the first body)
    /// assert_eq!(c.pair_names(0).0, "base_link");
    /// assert!((0..c.pair_count()).any(|k| c.pair_names(k) == ("base_link", "ball")));
    /// ```
    pub fn pair_names(&self, pair: usize) -> (&str, &str) {
        let (a, b) = self.pairs[pair];
        (&self.bodies[a].name, &self.bodies[b].name)
    }

    /// The kinds of a pair's two bodies.
    pub fn pair_kinds(&self, pair: usize) -> (BodyKind, BodyKind) {
        let (a, b) = self.pairs[pair];
        (self.bodies[a].kind, self.bodies[b].kind)
    }

    /// Bytes held by the checker's meshes: vertices, triangles, BVHs and convex hulls.
    pub fn memory_bytes(&self) -> usize {
        self.memory
    }

    /// Every part's world pose and AABB at `q`, in check order of (body, part).
    pub(super) fn place(&self, q: &Joints) -> Placement {
        let frames = self.chain.frames(q);
        let mut poses = Vec::with_capacity(self.bodies.iter().map(|b| b.parts.len()).sum());
        let mut start = Vec::with_capacity(self.bodies.len());
        for b in &self.bodies {
            start.push(poses.len());
            let frame = match b.carrier {
                Some(k) => frames[k] * b.offset,
                None => b.offset,
            };
            for p in &b.parts {
                let pose = frame * p.local;
                let aabb = p.shape.compute_aabb(&pose);
                poses.push((pose, aabb));
            }
        }
        Placement { poses, start }
    }

    /// Whether the broad phase proves one check's distance greater than `t` (metres, `t >= 0`):
    /// the world AABBs' gap, then GJK on the convex hulls (meshes) or the convex shapes, stopped
    /// as soon as a support direction separates them by more than `t`. `false` says nothing.
    pub(super) fn beyond(&self, at: &Placement, c: &Check, t: f64) -> bool {
        let (pa, aa) = at.get(c.a);
        let (pb, ab) = at.get(c.b);
        if aabb_distance(aa, ab) > t {
            return true;
        }
        let (sa, sb) = (self.part(c.a), self.part(c.b));
        if sa.round.is_some() && sb.round.is_some() {
            // the closed form is cheaper than any bound
            return false;
        }
        let (Some((ga, pad_a)), Some((gb, pad_b))) = (sa.support(), sb.support()) else {
            return false;
        };
        separated(pa, ga, pb, gb, t + pad_a + pad_b)
    }

    /// A lower bound on one check's distance from the parts' convex hulls (for meshes; the
    /// shapes themselves otherwise): GJK's distance between them less the climbing hulls'
    /// allowance; `None` for two round parts (their closed form is exact) or a shape without a
    /// support function. Meshes inside each other's hull get 0.
    pub(super) fn hull_distance(&self, at: &Placement, c: &Check) -> Option<f64> {
        let (sa, sb) = (self.part(c.a), self.part(c.b));
        if sa.round.is_some() && sb.round.is_some() {
            return None;
        }
        let ((ga, pad_a), (gb, pad_b)) = (sa.support()?, sb.support()?);
        let (pa, _) = at.get(c.a);
        let (pb, _) = at.get(c.b);
        let d = query::details::distance_support_map_support_map(&pa.inv_mul(pb), ga, gb);
        Some((d - pad_a - pad_b).max(0.0))
    }

    /// The closed-form distance of two round parts (capsules, spheres): their segments' distance
    /// less the radii.
    fn round_distance(&self, at: &Placement, c: &Check) -> Option<f64> {
        let ((ha, ra), (hb, rb)) = (self.part(c.a).round?, self.part(c.b).round?);
        let ends = |pose: &Pose, h: f64| {
            let (a, b) = (
                pose.transform_point(Vector::new(0.0, 0.0, -h)),
                pose.transform_point(Vector::new(0.0, 0.0, h)),
            );
            (Point3::new(a.x, a.y, a.z), Point3::new(b.x, b.y, b.z))
        };
        let (a0, a1) = ends(at.get(c.a).0, ha);
        let (b0, b1) = ends(at.get(c.b).0, hb);
        Some((crate::geometry::segment_distance(a0, a1, b0, b1) - ra - rb).max(0.0))
    }

    /// One check's distance if it is at most `max`, else `None` (farther than `max`): for meshes
    /// parry's `closest_points` with `max` as its search margin (the BVH prunes what is farther);
    /// for convex shapes the closed form (capsules, spheres) or parry's `distance` (GJK): its
    /// `closest_points` on a cylinder and a capsule answered "intersecting" at a margin of metres
    /// and "disjoint" at 1e-9 on one pose. An unsupported shape pair counts as touching.
    pub(super) fn distance_within(&self, at: &Placement, c: &Check, max: f64) -> Option<f64> {
        let (sa, sb) = (&self.part(c.a).shape, &self.part(c.b).shape);
        if sa.as_composite_shape().is_some() || sb.as_composite_shape().is_some() {
            // meshes: the BVH search bounded by the margin prunes what is farther (at a margin of
            // 0 it would prune overlapping nodes too, hence the floor)
            let (pa, _) = at.get(c.a);
            let (pb, _) = at.get(c.b);
            let margin = max.max(crate::tol::QUERY_MARGIN_FLOOR);
            if margin > WIDE_MARGIN {
                if let Some(d) = self.tree_distance(at, c, margin) {
                    return d;
                }
            }
            return match query::closest_points(pa, &**sa, pb, &**sb, margin) {
                Ok(query::ClosestPoints::Disjoint) => None,
                Ok(query::ClosestPoints::WithinMargin(x, y)) => Some((x - y).length()),
                Ok(query::ClosestPoints::Intersecting) | Err(_) => Some(0.0),
            };
        }
        let d = self.distance(at, c);
        (d <= max).then_some(d)
    }

    /// One check's distance within `margin` by the meshes' own trees ([`mesh_pair`]), for a mesh
    /// against a mesh or a convex shape; `None` for other pairs (the outer `Option`).
    fn tree_distance(&self, at: &Placement, c: &Check, margin: f64) -> Option<Option<f64>> {
        let (pa, _) = at.get(c.a);
        let (pb, _) = at.get(c.b);
        let (a, b) = (self.part(c.a), self.part(c.b));
        match (&a.tree, &b.tree) {
            (Some(ta), Some(tb)) => Some(mesh_pair::within(pa, ta, pb, tb, margin)),
            (Some(ta), None) if b.shape.is_convex() => Some(mesh_pair::within_shape(pa, ta, pb, &*b.shape, margin)),
            (None, Some(tb)) if a.shape.is_convex() => Some(mesh_pair::within_shape(pb, tb, pa, &*a.shape, margin)),
            _ => None,
        }
    }

    /// One check's exact distance.
    pub(super) fn distance(&self, at: &Placement, c: &Check) -> f64 {
        if let Some(d) = self.round_distance(at, c) {
            return d;
        }
        let (pa, _) = at.get(c.a);
        let (pb, _) = at.get(c.b);
        if let Some(d) = self.tree_distance(at, c, f64::INFINITY) {
            return d.unwrap_or(f64::INFINITY);
        }
        let (sa, sb) = (&self.part(c.a).shape, &self.part(c.b).shape);
        query::distance(pa, &**sa, pb, &**sb).map_or(0.0, |d| d.distance)
    }

    fn part(&self, (b, p): (usize, usize)) -> &Part {
        &self.bodies[b].parts[p]
    }

    /// The first violation found at `q`, or `None` when `q` is clear (docs of the module: a pair
    /// violates when closer than its clearance, or touching).
    pub(super) fn first_violation(&self, at: &Placement) -> Option<PairDistance> {
        for c in &self.checks {
            if self.beyond(at, c, c.required) {
                continue;
            }
            if let Some(d) = self.distance_within(at, c, c.required) {
                if violates(d, c.required) {
                    return Some(PairDistance {
                        pair: c.pair,
                        distance: d,
                        required: c.required,
                    });
                }
            }
        }
        None
    }

    /// Whether joint vector `q` (radians) is clear: no checked pair closer than its clearance or
    /// touching. Stops at the first violation.
    ///
    /// # Complexity
    /// One FK and one AABB per part; the narrow phase only for pairs whose bounding boxes and
    /// hulls come within the clearance.
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// assert!(c.is_clear(&[0.0; 6]));
    /// ```
    pub fn is_clear(&self, q: &Joints) -> bool {
        self.first_violation(&self.place(q)).is_none()
    }

    /// The violation at `q` that the check met first (a pair closer than its clearance, with the
    /// exact distance when it is within the clearance), or `None` when `q` is clear: why a
    /// candidate is unavailable, as cheaply as [`Checker::is_clear`].
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// assert!(c.violation(&[0.0; 6]).is_none());
    /// ```
    pub fn violation(&self, q: &Joints) -> Option<PairDistance> {
        self.first_violation(&self.place(q))
    }

    /// The smallest margin at `q` over every checked pair, with its pair and exact distance, and
    /// whether `q` is clear.
    ///
    /// # Complexity
    /// Branch and bound: pairs in the order of their broad-phase bounds, exact distances until the
    /// next bound exceeds the best margin found.
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let scene = Scene::from_toml_str("[[object]]\nname = \"wall\"\nbox = [0.1, 2, 2]\npose = [2, 0, 0, 0, 0, 0]\n",
    ///     "cell.toml".as_ref()).unwrap();
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &scene).unwrap();
    /// let p = c.clearance(&[0.0; 6]);
    /// assert!(p.clear && p.closest.unwrap().margin() > 0.0);
    /// ```
    pub fn clearance(&self, q: &Joints) -> PoseClearance {
        let at = self.place(q);
        self.clearance_at(&at)
    }

    fn clearance_at(&self, at: &Placement) -> PoseClearance {
        let mut order: Vec<(f64, f64, usize)> = self
            .checks
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let (_, aa) = at.get(c.a);
                let (_, ab) = at.get(c.b);
                let lb = aabb_distance(aa, ab);
                (lb - c.required, lb, k)
            })
            .collect();
        order.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.2.cmp(&y.2)));
        let mut best: Option<PairDistance> = None;
        let mut clear = true;
        // no margin is below minus the largest clearance (a distance is not negative): once the
        // best reaches it, no later pair can take its place
        let floor = -self.checks.iter().map(|c| c.required).fold(0.0, f64::max);
        for (lb_margin, lb, k) in order {
            let c = &self.checks[k];
            if let Some(b) = best {
                if lb_margin > b.margin() || (lb_margin == b.margin() && lb > 0.0) || b.margin() <= floor {
                    break;
                }
                if self.beyond(at, c, (b.margin() + c.required).max(0.0)) {
                    continue;
                }
            }
            let d = self.distance(at, c);
            if violates(d, c.required) {
                clear = false;
            }
            let cand = PairDistance {
                pair: c.pair,
                distance: d,
                required: c.required,
            };
            if best.map_or(true, |b| cand.margin() < b.margin()) {
                best = Some(cand);
            }
        }
        PoseClearance { clear, closest: best }
    }

    /// Every checked pair's exact distance at `q`, in pair order ([`Checker::pair_names`]): no
    /// broad phase, every part pair's narrow phase (the smallest over a pair's parts). The
    /// exhaustive reference the fast queries ([`Checker::is_clear`], [`Checker::violation`],
    /// [`Checker::clearance`]) agree with, and a full report of a pose.
    ///
    /// # Complexity
    /// One narrow-phase query per part pair.
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// let all = c.pair_distances(&[0.0; 6]);
    /// assert_eq!(all.len(), c.pair_count());
    /// assert_eq!(c.is_clear(&[0.0; 6]), all.iter().all(|d| !d.violates()));
    /// ```
    pub fn pair_distances(&self, q: &Joints) -> Vec<PairDistance> {
        let at = self.place(q);
        let mut out: Vec<PairDistance> = Vec::with_capacity(self.pairs.len());
        for c in &self.checks {
            let d = self.distance(&at, c);
            match out.last_mut() {
                Some(last) if last.pair == c.pair => last.distance = last.distance.min(d),
                _ => out.push(PairDistance {
                    pair: c.pair,
                    distance: d,
                    required: c.required,
                }),
            }
        }
        out
    }

    /// [`Checker::is_clear`] for many joint vectors, in parallel (rayon).
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// assert_eq!(c.are_clear(&[[0.0; 6]; 3]), vec![true; 3]);
    /// ```
    pub fn are_clear(&self, qs: &[Joints]) -> Vec<bool> {
        qs.par_iter().with_min_len(64).map(|q| self.is_clear(q)).collect()
    }

    /// [`Checker::violation`] for many joint vectors, in parallel (rayon).
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// assert!(c.violations(&[[0.0; 6]; 2]).iter().all(Option::is_none));
    /// ```
    pub fn violations(&self, qs: &[Joints]) -> Vec<Option<PairDistance>> {
        qs.par_iter().with_min_len(64).map(|q| self.violation(q)).collect()
    }
}

/// The motion weights of one check: for an object pair, the moving part's reach from every joint
/// that moves it; for two robot parts on bodies `ka < kb`, the reach of the part on `kb` from
/// joints `ka + 1 ..= kb` only (the joints before move both rigidly and do not change their
/// distance).
fn weight(bodies: &[Body], a: (usize, usize), b: (usize, usize)) -> [f64; 6] {
    let ra = bodies[a.0].parts[a.1].reach;
    let rb = bodies[b.0].parts[b.1].reach;
    match (bodies[a.0].carrier, bodies[b.0].carrier) {
        (Some(ka), Some(kb)) => {
            let (lo, hi, r) = if ka <= kb { (ka, kb, rb) } else { (kb, ka, ra) };
            std::array::from_fn(|j| if j >= lo && j < hi { r[j] } else { 0.0 })
        }
        (Some(_), None) => ra,
        (None, Some(_)) => rb,
        (None, None) => [0.0; 6],
    }
}

/// Every part's world pose and AABB at one joint vector.
pub(super) struct Placement {
    poses: Vec<(Pose, Aabb)>,
    start: Vec<usize>,
}

impl Placement {
    fn get(&self, (b, p): (usize, usize)) -> (&Pose, &Aabb) {
        let (pose, aabb) = &self.poses[self.start[b] + p];
        (pose, aabb)
    }
}

/// Whether GJK proves two convex shapes farther apart than `t` (metres): a support direction
/// whose lower bound on the distance exceeds `t` (exact support functions, so the bound is one).
fn separated(pa: &Pose, ga: &dyn SupportMap, pb: &Pose, gb: &dyn SupportMap, t: f64) -> bool {
    let pos12 = pa.inv_mul(pb);
    let dir = (-pos12.translation).try_normalize().unwrap_or(Vector::X);
    let mut simplex = VoronoiSimplex::new();
    simplex.reset(CsoPoint::from_shapes(&pos12, ga, gb, dir));
    matches!(
        gjk::closest_points(&pos12, ga, gb, t, false, &mut simplex),
        gjk::GJKResult::NoIntersection(_)
    )
}

/// The distance between two boxes (0 when they overlap): a lower bound on the distance of any
/// shapes inside them.
fn aabb_distance(a: &Aabb, b: &Aabb) -> f64 {
    let gap = (a.mins - b.maxs).max(b.mins - a.maxs).max(Vector::ZERO);
    gap.length()
}

/// What a mesh is built into: parry's shape, its hull, its tree of triangles.
type Built = (SharedShape, Option<Arc<Hull>>, Option<Arc<TriTree>>);

/// Builds parry shapes once per mesh (by the `Arc`), with BVHs and hulls, and the parts' reach.
#[derive(Default)]
struct MeshCache {
    built: HashMap<*const Mesh, Built>,
    bytes: usize,
}

impl MeshCache {
    /// The part of a shape placed at `placed.origin` in a frame that is itself at `offset` on
    /// chain body `carrier`.
    fn part(
        &mut self,
        placed: &Placed,
        chain: &crate::geometry::Chain,
        carrier: usize,
        offset: &Isometry3<f64>,
    ) -> Part {
        let cylinder_turn = Isometry3::rotation(nalgebra::Vector3::x() * std::f64::consts::FRAC_PI_2);
        let round = match placed.shape {
            Shape::Capsule { radius, length } => Some((length / 2.0, radius)),
            Shape::Sphere { radius } => Some((0.0, radius)),
            _ => None,
        };
        let ((shape, hull, tree), fix) = match &placed.shape {
            Shape::Box { size } => (
                (
                    SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0),
                    None,
                    None,
                ),
                None,
            ),
            // parry's cylinder is along y; ours along z
            Shape::Cylinder { radius, length } => (
                (SharedShape::cylinder(length / 2.0, *radius), None, None),
                Some(cylinder_turn),
            ),
            Shape::Sphere { radius } => ((SharedShape::ball(*radius), None, None), None),
            Shape::Capsule { radius, length } => ((SharedShape::capsule_z(length / 2.0, *radius), None, None), None),
            Shape::Mesh(m) => {
                let key = Arc::as_ptr(m);
                let built = match self.built.get(&key) {
                    Some(x) => x.clone(),
                    None => {
                        let vertices: Vec<Vector> =
                            m.vertices().iter().map(|v| Vector::new(v[0], v[1], v[2])).collect();
                        let trimesh = parry3d_f64::shape::TriMesh::new(vertices.clone(), m.triangles().to_vec());
                        let (s, bvh, tree) = match trimesh {
                            Ok(t) => {
                                let bvh = t.bvh().total_memory_size();
                                let tree = TriTree::new(t.vertices(), t.indices()).map(Arc::new);
                                (SharedShape::new(t), bvh, tree)
                            }
                            // a mesh whose triangles parry refuses: its hull stands in (larger, so
                            // every distance is a lower bound)
                            Err(_) => (
                                SharedShape::convex_hull(&vertices).unwrap_or(SharedShape::ball(0.0)),
                                0,
                                None,
                            ),
                        };
                        let h = Hull::new(&vertices).map(Arc::new);
                        self.bytes += vertices.len() * 24 + m.triangles().len() * 12 + bvh;
                        self.bytes += h.as_ref().map_or(0, |h| h.bytes());
                        self.bytes += tree.as_ref().map_or(0, |t| t.bytes());
                        let built = (s, h, tree);
                        self.built.insert(key, built.clone());
                        built
                    }
                };
                (built, None)
            }
        };
        let local = match fix {
            Some(f) => placed.origin * f,
            None => placed.origin,
        };
        // reach: the part in its carrier body's frame
        let mut reach = [0.0; 6];
        if carrier >= 1 {
            let k = carrier;
            let axis = chain.joints[k - 1].axis;
            // joint k's own axis passes through the body's origin
            reach[k - 1] = placed.max_of(|p| {
                let x = (offset * p).coords;
                (x - axis.into_inner() * x.dot(&axis)).norm()
            });
            let rho = placed.max_of(|p| (offset * p).coords.norm());
            // joints j < k: the distance of joint j + 1's origin from joint j's axis, then the
            // lengths of the chain to body k, then the part's extent about body k's origin
            let mut along = rho;
            for j in (0..k - 1).rev() {
                let t = chain.joints[j + 1].origin.translation.vector;
                let a = chain.joints[j].axis.into_inner();
                let perp = (t - a * t.dot(&a)).norm();
                reach[j] = perp + along;
                along += t.norm();
            }
        }
        Part {
            shape,
            hull,
            tree,
            local: to_pose(&Isometry3::from_parts(local.translation, local.rotation)),
            round,
            reach,
        }
    }
}

/// Every checked body's name and kind, for reports.
impl Checker {
    /// The bodies' names and kinds, robot links first, then the tool, then the scene objects.
    pub fn bodies(&self) -> impl Iterator<Item = (&str, BodyKind)> {
        self.bodies.iter().map(|b| (b.name.as_str(), b.kind))
    }
}
