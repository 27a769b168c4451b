//! Baseline selection strategies, each implementing [`crate::plan::Strategy`] so that every report
//! compares them with the exact planner by the same metrics ([`crate::plan::evaluate`]):
//!
//! - [`paper::Paper`]: the paper's pair-priority rule, Steps 1-4 (Section 4; docs/conventions.md section 5);
//! - [`fixed::Fixed`]: one configuration for the whole path (what an expert-trained cell does);
//! - [`nearest::Nearest`]: at each point the candidate nearest in joint space to the previous one
//!   (what a seeded-IK controller such as MoveIt's Cartesian planner does).
//!
//! The folder sits at the top level of the repository (the layout is fixed by the project), and is
//! compiled as the module `ikpath::baselines` of the library. `baselines/data/` holds the paper's
//! published data: its Table 5 availability runs (`table5.json`, readable with
//! [`crate::candidates::Availability::read_json`]) and its reported selected sequences (`paper_sequences.json`).
//!
//! Within one label, when several candidates are available at a point (`2pi` copies, and with a
//! free tool axis the sampled tool angles), every baseline picks deterministically: the one with
//! least weighted joint travel ([`crate::plan::PlanSettings::travel`]) from the previous point's
//! choice, the nearest continuation; where there is no previous choice (the first point of a
//! stretch) or no joint values, the one closest to the path's own orientation (least `|tool angle|`);
//! ties go to the first in order (`pick.rs`).

pub(crate) mod fixed;
pub(crate) mod nearest;
pub(crate) mod paper;
mod pick;

pub use fixed::Fixed;
pub use nearest::Nearest;
pub use paper::{Pair, Paper};
