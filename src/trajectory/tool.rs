//! The tool's pose and the tool point's speed at a joint state, in one pass over the FK frames:
//! what the verification and the blend check on every sample.

use crate::error::Result;
use crate::kinematics::{fk_frames, Pose};
use crate::robot::{Joints, Robot};

/// Which axis of [`fk_frames`]' frame `i` is joint `i + 1`'s (`z`, `y`, `y`, `z`, `y`, `z`), as in
/// [`crate::kinematics::jacobian`].
pub(crate) const JOINT_AXIS: [usize; 6] = [2, 1, 1, 2, 1, 2];

/// The tool pose by FK at `q` and the tool point's speed `|J_p(q) qd|` (m/s), from one pass over
/// the frames (the linear rows of the geometric Jacobian: `s_i a_i x (p_tool - p_i)` per joint, with
/// `a_i` joint `i`'s axis and `s_i` its sign correction).
///
/// # Errors
/// [`crate::Error::NonFinite`] for a NaN joint value.
pub(crate) fn tool_pose_and_speed(robot: &Robot, q: &Joints, qd: &Joints) -> Result<(Pose, f64)> {
    let frames = fk_frames(robot, q)?;
    let tool = frames[6];
    let sign = robot.opw().sign_corrections;
    let mut v = nalgebra::Vector3::zeros();
    for (i, f) in frames.iter().take(6).enumerate() {
        let axis = f.rotation.matrix().column(JOINT_AXIS[i]) * f64::from(sign[i]);
        v += axis.cross(&(tool.position - f.position)) * qd[i];
    }
    Ok((tool, v.norm()))
}
