//! The collision checker (Pinocchio's `GeometryData` beside the [`crate::geometry`] model): built
//! once from a robot's geometry and a scene, then asked about joint vectors (candidates), straight
//! joint motions (the planner's edges) and trajectories (samples and the motion between them).
//! One checker, three callers.
//!
//! # What is checked
//! Pairs of bodies, each with its required clearance `c`:
//! - every robot link with collision shapes and the scene's tool, against every scene object:
//!   `c = scene.clearance`;
//! - the link pairs of [`crate::geometry::RobotGeometry::self_pairs`] (not adjacent, not disabled
//!   by the SRDF), and the tool against every link except those on the last two bodies (the wrist
//!   and the flange it is mounted on): `c = scene.self_clearance`;
//! - minus every pair the scene's `allow` names (names of objects, links, the tool).
//!
//! A pair at distance `d` (metres, parry3d's exact distance between the shapes; `0` when they
//! touch or overlap) **violates** its clearance when `d < c`, or when `d = 0` (touching is never
//! clear, so at `c = 0` only separated shapes pass). At `d = c > 0` exactly the pair is clear. Its
//! **margin** is `d - c`. A joint vector is clear when no pair violates.
//!
//! # The algorithm
//! Broad phase first: each shape's world AABB (from its local AABB and pose) gives a lower bound
//! on every pair's distance (the distance between the boxes); a mesh's convex hull (GJK, a few
//! microseconds at most) gives a better one. Only pairs that these bounds cannot clear reach the
//! narrow phase: parry3d's exact `distance` (best-first over the meshes' BVHs, GJK on convex
//! shapes), or the closed form for two capsules or spheres.
//! Shapes are parry3d's f64 build (the STL's 32-bit vertices widened exactly).
//!
//! # Motions: conservative advancement
//! See [`motion`](self::Checker::certify) for the certificate and its bound.
//!
//! Meshes are surfaces: two meshes one inside the other without touching have a positive
//! distance. A motion certified clear from a clear start cannot get there (it would cross the
//! surface), but a single joint vector can; collision meshes of links are closed hulls a few
//! centimetres apart, and scene objects given as primitives are solid.

mod checker;
mod hull;
mod mesh_pair;
mod motion;

pub use checker::{BodyKind, Checker, PairDistance, PoseClearance};
pub use motion::{JointMotion, MotionCertificate, MotionStatus, NotCertified, Straight};
