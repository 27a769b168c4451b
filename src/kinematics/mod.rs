//! Kinematics of the supported 6R class: branch identities, forward kinematics and the Jacobian,
//! analytic inverse kinematics over all eight branches, and the solution nearest a joint vector.

mod branch;
mod fk;
mod ik;
mod nearest;

pub use crate::pose::{Pose, PoseRecord};
pub use branch::{Branch, Elbow, Shoulder, Wrist};
pub use fk::{fk, fk_frames, fk_matrix, jacobian};
#[allow(unused_imports)]
pub(crate) use ik::ik_unchecked;
pub use ik::{expand_copies, ik, IkSolution, IkSolutions, Singularity};
