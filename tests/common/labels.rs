//! The branch label of a joint vector from its geometry alone (FK frames, not the solver's code):
//! shared by `tests/ik_roundtrip.rs` and `tests/presets.rs`. Included with `#[path]`.
//!
//! - shoulder: front when the wrist centre `C` lies ahead of the base axis along the arm plane's
//!   `x1` (the direction of the shoulder offset `a1`, joint 2's frame's `x`), rear otherwise;
//! - elbow: seen with `C`'s horizontal direction to the right and the base `z0` up, the arm turns
//!   clockwise at the elbow going shoulder `A` -> elbow `B` -> `C` (the elbow above the line `AC`):
//!   above; anticlockwise: below;
//! - wrist: noflip when joint 5's bend from the straight wrist (forearm axis to approach axis),
//!   measured about joint 5's axis in the direction its value increases, lies in `[0, pi]`.

use ikpath::kinematics::{fk_frames, Branch, Elbow, Shoulder, Wrist};
use ikpath::robot::Robot;

/// The label of `q` on `robot`, and how far it is from a boundary (the smallest of `|C . x1|`, the
/// elbow's cross product and the wrist's sine, each relative): a margin near 0 means the label is
/// decided by rounding.
pub fn geometric_label(robot: &Robot, q: &[f64; 6]) -> (Branch, f64) {
    let f = fk_frames(robot, q).unwrap();
    let base = f[0].rotation.matrix();
    let z0 = base.column(2).into_owned();
    let o = f[0].position;
    let (a, b, c) = (f[1].position, f[2].position, f[3].position);
    let x1 = f[1].rotation.matrix().column(0).into_owned();
    let ahead = (c - o).dot(&x1);
    let front = ahead >= 0.0;
    let toward = if front { x1 } else { -x1 };
    let uv = |v: nalgebra::Vector3<f64>| (v.dot(&toward), v.dot(&z0));
    let (ab, bc) = (uv(b - a), uv(c - b));
    let cross = ab.0 * bc.1 - ab.1 * bc.0;
    let above = cross <= 0.0;
    let s5 = f64::from(robot.opw().sign_corrections[4]);
    let a5 = f[4].rotation.matrix().column(1) * s5;
    let (zc, ze) = (f[3].rotation.matrix().column(2), f[5].rotation.matrix().column(2));
    let sin5 = zc.cross(&ze).dot(&a5);
    let flip = sin5 < 0.0;
    let scale = (c - o).norm().max(1e-3);
    let margin = (ahead.abs() / scale)
        .min(cross.abs() / ((b - a).norm() * (c - b).norm()).max(1e-12))
        .min(sin5.abs());
    (
        Branch::new(
            if front { Shoulder::Front } else { Shoulder::Rear },
            if above { Elbow::Above } else { Elbow::Below },
            if flip { Wrist::Flip } else { Wrist::NoFlip },
        ),
        margin,
    )
}
