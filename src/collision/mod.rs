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
//! One forward kinematics per joint vector places every part (its world pose and AABB). A query
//! asks of each pair whether its distance is above a threshold (the clearance for a pose check,
//! the clearance plus the motion bound for a certificate step, the best margin so far for the
//! exact minimum), and the broad phase answers with proofs only: the world AABBs' gap, then
//! parry3d's GJK on the convex hulls of meshes (the convex shapes themselves otherwise) stopped at
//! the first support direction that separates them by more than the threshold. A mesh's hull
//! ([`hull`](self)) climbs its edges for the support point instead of scanning every vertex. Only
//! pairs these bounds cannot clear reach the narrow phase: for meshes parry3d's `closest_points`
//! with the threshold as its search margin, or where the margin is wide and for exact distances a
//! traversal of the meshes' own box trees, tight in a common frame ([`mesh_pair`](self)); GJK on
//! convex shapes; the closed form for two capsules or spheres. A pose check stops at the first
//! violating pair in pair order; the exact minimum takes pairs by their boxes' gap and stops when
//! no pair left can beat the best margin. [`Checker::pair_distances`] is the exhaustive reference
//! (every part pair's narrow phase, no broad phase) the tests hold the fast queries to.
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
