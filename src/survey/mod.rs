//! Workspace surveys (the paper's Section 3, Tables 3 and 4): over a grid of tool positions, which IK
//! branches can work there, under each limit set.
//!
//! Two surveys share one engine:
//! - **position** (Table 3): a branch counts at a grid point if IK of the pose (point, fixed
//!   orientation) has that branch inside the limits;
//! - **full** (Table 4): a branch counts at a grid point only if it is available for *every*
//!   orientation of an orientation grid ("fully available").
//!
//! Availability is as in docs/conventions.md section 4: the branch has an IK solution and its joint
//! vector (or one of its `2pi` copies, [`crate::kinematics::expand_copies`]) is inside the limits.
//! The result stores, for every grid point of its shard, one bit per (limit set, branch), so the
//! counts, the "reachable by any" and "reachable by exactly one" counts, the CSV and the pictures are
//! all derived from one source.
//!
//! Grid points are numbered `index = ix + nx * (iy + ny * iz)` (x fastest), 0-based, and a sample
//! `i` of an axis is `min + i * (max - min) / (samples - 1)` (both ends included). Orientations are
//! `(roll, pitch, yaw)` with `R = Rz(yaw) Ry(pitch) Rx(roll)` ([`crate::kinematics::Pose::from_xyz_rpy`]).
//!
//! Speed without changing any answer: rayon over points; IK is solved once per (position,
//! orientation) and all 8 branches x 3 limit sets are tested from that one answer; a point whose tool
//! point is out of the arm's reach for every orientation is culled (see [`ReachBound`]); the full survey
//! keeps an "alive" bit mask per point and stops its orientation loop when the mask is empty; the
//! orientation that ended the previous point's loop is tried first (the answer is a conjunction over
//! orientations, so the order cannot change it). `tests/survey.rs` checks the result against a
//! direct per-point, per-orientation IK loop.

mod bits;
mod compute;
mod paper;
mod reach;
mod result;
mod settings;
#[cfg(feature = "report")]
mod svg;

pub use compute::{survey, survey_full, survey_position, survey_with_progress};
pub use paper::{paper_comparison, PaperComparison, PaperRow, PaperTableRow, PaperTables, PAPER_TABLES_JSON};
pub use result::{
    merge, merge_files, read_csv, LabelCounts, PointBits, SetCounts, SurveyCounts, SurveyResult, CSV_HEADER,
};
pub use settings::{Axis, Shard, SurveyKind, SurveySettings};
#[cfg(feature = "report")]
pub use svg::write_svgs;
