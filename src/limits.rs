//! Every resource cap of ikpath, named and documented in one place (public as [`crate::tol`]).
//!
//! A cap is not a tolerance but a bound on what one input may make ikpath allocate or compute. Each
//! is checked *before* the allocation it bounds, with checked arithmetic, so that a number in a file
//! or on the command line that is far too large is an error naming its field instead of an aborted
//! allocation, a wrapped integer or a run that never ends. The values are far above every real use
//! (the paper's paths have 20 and 1000 points, its surveys 27 000 grid points) and far below what a
//! 2-core, 24 GB machine can hold.

use crate::error::{Error, Result};

/// Messages that quote input are clipped to a cap with this function (the middle elided, so the
/// message still names its file and field).
pub use crate::error::clip;

/// The most path points any input may ask for (path files, availability files, scenario files,
/// `--points`). `10^7` points is about 240 MB of empty availability lists and about a minute of IK,
/// far beyond the paper's `n = 1000`; above it a file's number is almost surely a typo.
pub const MAX_POINTS: usize = 10_000_000;

/// The most IK candidates at one path point, over every source of candidates together: the 8
/// branches times the `2pi` copies the joint limits allow, times any other per-point samples a
/// planner adds. A generator multiplies its factors with checked arithmetic and compares the
/// product with this cap before it generates anything (see [`check_candidates_per_point`]).
///
/// The exact planner's work per path step is the square of the candidates: 1024 candidates are
/// about 10^6 edge costs per step (a millisecond), 128 times the 8 branches, which leaves room
/// for real arms (a joint with `+-360` degrees has 2 or 3 copies) and per-point samples. A robot
/// with `+-1000` degrees on every joint (6^6 copies x 8 branches = 373 248 per point) would make
/// one path point cost minutes; it is refused when it is loaded, naming the joint.
pub const MAX_CANDIDATES_PER_POINT: u64 = 1024;

/// The most candidates one availability table may hold over all its points together: `2^25`
/// candidates are 2 GiB (a candidate with joint values is 64 bytes), a twelfth of this machine
/// class's memory; 10^6 points with all 8 branches hold 8 x 10^6. Checked before the table is
/// allocated for published and random availability (from the runs' lengths and the point count)
/// and point by point while it is computed from IK.
pub const MAX_CANDIDATES: u64 = 1 << 25;

/// The most paths (or availability tables) in one random suite of a scenario file. Each entry of
/// a suite keeps every strategy's metrics for the report; `10^5` entries are a few hundred MB at
/// most, and far more than a comparison needs to be significant.
pub const MAX_SUITE_COUNT: u64 = 100_000;

/// The most points a random suite may compute over all its paths (`count x points`): about `10^8`
/// IK calls and plans, a few minutes on this machine class. A suite of 10^9 tables of 10 points
/// would otherwise allocate one result per table up front.
pub const MAX_SUITE_POINTS: u64 = 100_000_000;

/// The most grid points of a survey (`nx * ny * nz`), and so the most shards (a shard holds at
/// least one grid point, so `N <= grid points` too). Grid indices are `u64`, and the per-point
/// bits of a whole survey are at most 12 bytes a point.
pub const MAX_GRID_POINTS: u64 = u32::MAX as u64;

/// The most orientations of a full survey's orientation grid (`nroll * npitch * nyaw`), so that
/// the product of three sample counts from the command line cannot overflow.
pub const MAX_ORIENTATIONS: u64 = u32::MAX as u64;

/// The largest input file ikpath reads, bytes (path, availability, scenario, robot, plan and shard
/// files). A CSV path of [`MAX_POINTS`] points at about 64 bytes a row is 640 MB; the cap is above
/// it and bounds the memory one read can take. Streams that are not regular files (`/dev/zero`, a
/// pipe) are read with the same cap, and refused at their first NUL byte or invalid UTF-8.
pub const MAX_INPUT_BYTES: u64 = 1 << 30;

/// The longest error message ikpath prints, characters (one line). Values quoted from inputs are
/// shortened in the middle ([`crate::error::clip`]) so that the message still names the file, line
/// and field at its start.
pub const MAX_MESSAGE_CHARS: usize = 300;

// Robot descriptions: the ranges `robot::check_ranges` accepts.

/// The largest length of a robot's arm (the largest `|a_i|`, `|d_i|`) may lie in
/// `[MIN_ARM_SCALE, MAX_ARM_SCALE]` metres. The tolerances of [`crate::tol`] are absolute
/// (`FK_POSITION` = 1e-9 m): for an arm of 1 km the rounding of a position is still ~1e-13 m, for a
/// much larger one IK answers fail their own FK check (a robot with `a2 = 1e100` found reachable
/// poses unreachable); below 1 mm the tolerances are no longer small against the arm.
pub const MAX_ARM_SCALE: f64 = 1e3;
/// See [`MAX_ARM_SCALE`].
pub const MIN_ARM_SCALE: f64 = 1e-3;
/// Every non-zero length of a robot must be at least this fraction of its largest length: a length
/// a million times smaller than the arm is below the arm's rounding scale in the IK's sums (write
/// `0` for a length that is meant to vanish).
pub const MIN_LENGTH_RATIO: f64 = 1e-6;
/// The largest `|offset|` and `|alpha|`, radians: one turn. Angles beyond it are the same angle
/// written with whole turns added, almost surely a unit mistake (degrees given as radians).
pub const MAX_DH_ANGLE: f64 = 2.0 * std::f64::consts::PI;
/// The largest `|min|`, `|max|` of a finite joint limit, radians (32 turns). Beyond it the joint
/// value's `2pi` copies are computed from far-off numbers; an endless joint has no limits at all.
pub const MAX_LIMIT_ANGLE: f64 = 64.0 * std::f64::consts::PI;

/// Checks a per-point candidate count against [`MAX_CANDIDATES_PER_POINT`]. `factors` are the
/// multiplied counts (for example 8 branches, then each joint's `2pi` copies); `what` says where they
/// come from, for the message.
///
/// # Errors
/// [`crate::Error::InvalidSetting`] (field `candidates per point`) when the product, computed with
/// checked arithmetic, exceeds the cap.
///
/// # Example
/// ```
/// use ikpath::tol::check_candidates_per_point;
/// assert_eq!(check_candidates_per_point(&[8, 2, 3], "branches x copies").unwrap(), 48);
/// assert!(check_candidates_per_point(&[8, 6, 6, 6, 6, 6, 6], "branches x copies").is_err());
/// ```
pub fn check_candidates_per_point(factors: &[u64], what: &str) -> Result<u64> {
    let product = factors.iter().try_fold(1u64, |acc, &f| acc.checked_mul(f));
    match product {
        Some(p) if p <= MAX_CANDIDATES_PER_POINT => Ok(p),
        _ => Err(Error::invalid_setting(
            "candidates per point",
            product.map_or_else(|| "more than 2^64".to_string(), |p| p.to_string()),
            format!("{what}: at most {MAX_CANDIDATES_PER_POINT} (limits::MAX_CANDIDATES_PER_POINT)"),
        )),
    }
}

/// The most output samples of one trajectory ([`crate::trajectory::sample::times`]): `10^7`
/// samples are about 1.7 GB of joint states, 11 hours at 250 Hz.
pub const MAX_TRAJECTORY_SAMPLES: usize = 10_000_000;

/// The longest path, in points, on which the time criterion's executed selection
/// ([`crate::plan::fastest`]) runs: above it the exact planner's model optimum is returned as it is,
/// without executed duration, and the selection says it was skipped. The selection builds the
/// trajectory of up to `k + 1` plans (the model optimum and its contenders, each a time
/// parameterisation of every tracking segment and a blend attempt per reconfiguration): measured
/// on the paper's Experiment 4 (1000 points, 8 candidates) about 0.3 s against 7 ms for the plan
/// alone, so a few seconds at this cap.
pub const MAX_SELECTION_POINTS: usize = 10_000;

// Geometry: robot meshes, scene meshes, the collision checker.

/// The largest mesh file ikpath reads (STL, OBJ), bytes: checked on the file's size before a byte
/// is read. A binary STL is 50 bytes a triangle, so the cap holds [`MAX_MESH_TRIANGLES`] triangles
/// with room; collision meshes of industrial arms are a few hundred kB.
pub const MAX_MESH_BYTES: u64 = 256 << 20;

/// The most triangles of one mesh: checked on a binary STL's header count (and its file size)
/// before its triangles are read, on the facet count of an ASCII STL and the face lines of an OBJ
/// before they are parsed. A million triangles is a fine scan of a workpiece; a collision model
/// with more is almost surely a visual mesh given by mistake, and each query would be slow.
pub const MAX_MESH_TRIANGLES: usize = 1_000_000;

/// The most triangles of one robot model or one scene, over all its meshes together (checked as
/// each mesh is added): bounds the memory of the checker's BVHs (about 150 bytes a triangle).
pub const MAX_MODEL_TRIANGLES: usize = 4_000_000;

/// The most objects of one scene.
pub const MAX_SCENE_OBJECTS: usize = 10_000;

/// The most configurations the continuous motion certificate evaluates on one motion
/// ([`crate::collision::Checker::certify`]): conservative advancement on a clear motion takes a
/// few to a few hundred steps (each step as long as the smallest distance allows); a motion that
/// needs more runs along a surface at about its clearance, and is reported not certified.
pub const MAX_MOTION_STEPS: usize = 100_000;

/// The display rate of a viewer page's trajectories, Hz ([`crate::viewer::StrategyData::from_samples`]):
/// the page interpolates linearly between its samples, so 50 Hz is smooth playback and keeps the
/// paper's Experiment 4 (1000 points, about 50 s) at about 2500 samples, some 300 kB of JSON.
pub const VIEWER_SAMPLE_RATE: f64 = 50.0;

/// The most samples the viewer keeps of one trajectory: a longer one is thinned to a lower rate so
/// that it keeps at most this many (about 12 MB of JSON; the page loads 10^5 samples in well under a
/// second).
pub const VIEWER_MAX_STRATEGY_SAMPLES: usize = 100_000;

/// The most samples one viewer page may embed over all its strategies
/// ([`crate::viewer::ViewerData::validate`]): about 120 MB of JSON, beyond which a browser tab
/// struggles.
pub const VIEWER_MAX_SAMPLES: usize = 1_000_000;

/// The most mesh bytes one viewer page may embed (before base64, which adds a third): real robots'
/// visual meshes are a few MB (the ABB IRB 2400's COLLADA files are 1 MB).
pub const VIEWER_MAX_MESH_BYTES: usize = 64 << 20;
