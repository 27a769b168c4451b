//! A robot without meshes drawn from its OPW parameters: capsules along the chain of
//! [`crate::robot::OpwParameters`], with the link frames of ikpath's own forward kinematics.

use nalgebra::{UnitQuaternion, Vector3};

use super::data::{Geometry, JointInfo, LinkJoint, Transform, ViewerLink, ViewerRobot, Visual};
use crate::robot::Robot;

const ORANGE: [f64; 4] = [0.93, 0.46, 0.12, 1.0];
const GREY: [f64; 4] = [0.36, 0.39, 0.43, 1.0];
const DARK: [f64; 4] = [0.2, 0.22, 0.25, 1.0];

impl ViewerRobot {
    /// The robot drawn as capsules from its OPW parameters ([`Robot::opw`]), with its base and tool
    /// frames: links `base` (the model base frame in the robot base frame), `link_1` .. `link_6`
    /// (turning with `m_i = s_i q_i - o_i` about `z, y, y, z, y, z` as in
    /// [`crate::robot::OpwParameters`]), `flange` (`c4` beyond the wrist centre) and `tool` (the
    /// robot's tool frame, ikpath's FK pose: [`ViewerRobot::tool_link`]). The shapes' thickness is a
    /// fixed fraction of the arm's length.
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::fk, robot::Robot, viewer::ViewerRobot};
    /// let robot = Robot::preset("abb-irb2400-10").unwrap();
    /// let v = ViewerRobot::from_robot(&robot);
    /// assert_eq!(v.links[v.tool_link].name, "tool");
    /// let q = [0.1, 0.2, -0.3, 0.4, 0.5, 0.6];
    /// let f = v.link_frames(&q).unwrap();
    /// let p = fk(&robot, &q).unwrap().position;
    /// assert!((f[v.tool_link][(0, 3)] - p.x).abs() < 1e-12);
    /// ```
    pub fn from_robot(robot: &Robot) -> ViewerRobot {
        let p = robot.opw();
        let reach = p.a1.abs() + p.b.abs() + p.c2 + p.a2.hypot(p.c3) + p.c4;
        let r = 0.045 * reach;
        let joint = |index: usize, axis: [f64; 3]| {
            Some(LinkJoint {
                index,
                axis,
                sign: f64::from(p.sign_corrections[index]),
                offset: -p.offsets[index],
            })
        };
        let (z, y) = ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]);
        let link =
            |name: &str, parent: Option<usize>, origin: Transform, joint: Option<LinkJoint>, visuals: Vec<Visual>| {
                ViewerLink {
                    name: name.to_string(),
                    parent,
                    origin,
                    joint,
                    visuals,
                }
            };
        let pedestal = 0.55 * p.c1;
        let links = vec![
            link(
                "base",
                None,
                robot.base_frame().map_or(Transform::IDENTITY, Transform::from_pose),
                None,
                vec![
                    cylinder_z(1.9 * r, pedestal, [0.0, 0.0, pedestal / 2.0], DARK),
                    cylinder_z(2.4 * r, 0.08 * pedestal, [0.0, 0.0, 0.04 * pedestal], GREY),
                ],
            ),
            link(
                "link_1",
                Some(0),
                Transform::IDENTITY,
                joint(0, z),
                [
                    capsule([0.0, 0.0, pedestal], [0.0, 0.0, p.c1], 1.35 * r, ORANGE),
                    capsule([0.0, 0.0, p.c1], [p.a1, p.b, p.c1], 1.2 * r, ORANGE),
                ]
                .into_iter()
                .flatten()
                .collect(),
            ),
            link(
                "link_2",
                Some(1),
                Transform::translation([p.a1, p.b, p.c1]),
                joint(1, y),
                [
                    Some(cylinder_y(1.3 * r, 2.6 * r, [0.0; 3], GREY)),
                    capsule([0.0; 3], [0.0, 0.0, p.c2], r, ORANGE),
                ]
                .into_iter()
                .flatten()
                .collect(),
            ),
            link(
                "link_3",
                Some(2),
                Transform::translation([0.0, 0.0, p.c2]),
                joint(2, y),
                [
                    Some(cylinder_y(1.15 * r, 2.3 * r, [0.0; 3], GREY)),
                    capsule([0.0; 3], [p.a2, 0.0, 0.0], 0.95 * r, ORANGE),
                    capsule([p.a2, 0.0, 0.0], [p.a2, 0.0, 0.55 * p.c3], 0.85 * r, ORANGE),
                ]
                .into_iter()
                .flatten()
                .collect(),
            ),
            link(
                "link_4",
                Some(3),
                Transform::translation([p.a2, 0.0, p.c3]),
                joint(3, z),
                capsule([0.0, 0.0, -0.45 * p.c3], [0.0; 3], 0.7 * r, ORANGE)
                    .into_iter()
                    .collect(),
            ),
            link(
                "link_5",
                Some(4),
                Transform::IDENTITY,
                joint(4, y),
                vec![cylinder_y(0.75 * r, 1.8 * r, [0.0; 3], GREY)],
            ),
            link(
                "link_6",
                Some(5),
                Transform::IDENTITY,
                joint(5, z),
                capsule([0.0; 3], [0.0, 0.0, p.c4 - 0.5 * r], 0.5 * r, ORANGE)
                    .into_iter()
                    .collect(),
            ),
            link(
                "flange",
                Some(6),
                Transform::translation([0.0, 0.0, p.c4]),
                None,
                vec![
                    cylinder_z(0.65 * r, 0.16 * r, [0.0, 0.0, -0.08 * r], DARK),
                    // a tab on the flange's +x side, so that joint 6 is seen to turn
                    Visual {
                        geometry: Geometry::Box {
                            size: [0.35 * r, 0.2 * r, 0.16 * r],
                        },
                        origin: Transform::translation([0.75 * r, 0.0, -0.08 * r]),
                        colour: Some(GREY),
                    },
                ],
            ),
            link(
                "tool",
                Some(7),
                robot.tool_frame().map_or(Transform::IDENTITY, Transform::from_pose),
                None,
                Vec::new(),
            ),
        ];
        let limits = robot.limits();
        ViewerRobot {
            name: robot.name().to_string(),
            joints: std::array::from_fn(|i| JointInfo {
                name: format!("q{}", i + 1),
                limits: (limits[i].min.is_finite() && limits[i].max.is_finite())
                    .then_some([limits[i].min, limits[i].max]),
            }),
            links,
            tool_link: 8,
        }
    }
}

/// A capsule from `a` to `b` (link frame, metres), or `None` when they coincide.
fn capsule(a: [f64; 3], b: [f64; 3], radius: f64, colour: [f64; 4]) -> Option<Visual> {
    let (a, b) = (Vector3::from(a), Vector3::from(b));
    let d = b - a;
    let length = d.norm();
    if length < 1e-9 * radius.max(1.0) {
        return None;
    }
    let rotation = UnitQuaternion::rotation_between(&Vector3::z(), &d)
        .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI));
    let mid = (a + b) / 2.0;
    Some(Visual {
        geometry: Geometry::Capsule { radius, length },
        origin: Transform::from_parts(mid.into(), rotation),
        colour: Some(colour),
    })
}

fn cylinder_z(radius: f64, length: f64, centre: [f64; 3], colour: [f64; 4]) -> Visual {
    Visual {
        geometry: Geometry::Cylinder { radius, length },
        origin: Transform::translation(centre),
        colour: Some(colour),
    }
}

fn cylinder_y(radius: f64, length: f64, centre: [f64; 3], colour: [f64; 4]) -> Visual {
    Visual {
        geometry: Geometry::Cylinder { radius, length },
        origin: Transform::from_xyz_rpy(centre, [std::f64::consts::FRAC_PI_2, 0.0, 0.0]),
        colour: Some(colour),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{fk, fk_frames, Pose};
    use crate::robot::PRESETS;
    use nalgebra::Matrix4;

    fn pose_matrix(p: &Pose) -> Matrix4<f64> {
        p.matrix()
    }

    /// Two routes to the same frames: the adapter's chain against ikpath's FK (tool frame) and
    /// its joint-axis frames, on every preset, with base and tool frames, at spread joint vectors.
    #[test]
    fn link_frames_equal_ikpath_fk_on_every_preset() {
        let base = Pose::from_xyz_rpy([0.3, -0.2, 0.5], [0.1, -0.4, 0.7]).unwrap();
        let tool = Pose::from_xyz_rpy([0.01, 0.02, 0.15], [0.0, 0.5, -0.3]).unwrap();
        let mut robots: Vec<Robot> = PRESETS.iter().map(|name| Robot::preset(name).unwrap()).collect();
        robots.push(Robot::akb_irv1().with_frames(Some(base), Some(tool)).unwrap());
        robots.push(
            Robot::preset("abb-irb2400-10")
                .unwrap()
                .with_frames(None, Some(tool))
                .unwrap(),
        );
        let mut rng = crate::path::random::SplitMix64::new(7);
        for robot in &robots {
            let v = ViewerRobot::from_robot(robot);
            for _ in 0..20 {
                let q: [f64; 6] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
                let f = v.link_frames(&q).unwrap();
                let want = pose_matrix(&fk(robot, &q).unwrap());
                assert!((f[v.tool_link] - want).abs().max() < 1e-12, "{}: tool", robot.name());
                let frames = fk_frames(robot, &q).unwrap();
                // link_k+1's origin is on joint k+1's axis: frames[k]'s position; link_k's rotation
                // is frames[k]'s (k = 1..5): ikpath's frames sit at a joint's point after it turned
                let pos = |m: &Matrix4<f64>| m.fixed_view::<3, 1>(0, 3).into_owned();
                let rot = |m: &Matrix4<f64>| m.fixed_view::<3, 3>(0, 0).into_owned();
                for k in 1..=5 {
                    let link_k = &f[k];
                    assert!(
                        (rot(link_k) - frames[k].rotation.matrix()).abs().max() < 1e-12,
                        "{} link_{k}",
                        robot.name()
                    );
                    let next = &f[k + 1];
                    assert!(
                        (pos(next) - frames[k].position).norm() < 1e-12,
                        "{} link_{}",
                        robot.name(),
                        k + 1
                    );
                }
                assert!((pos(&f[0]) - frames[0].position).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn every_preset_gives_a_valid_page_robot() {
        for name in PRESETS {
            let v = ViewerRobot::from_robot(&Robot::preset(name).unwrap());
            v.validate(0).unwrap();
            assert!(v.links.iter().filter(|l| !l.visuals.is_empty()).count() >= 7, "{name}");
        }
    }
}
