//! MoveIt's files as MoveIt writes them: the IRB 2400's SRDF and joint_limits.yaml as shipped, their
//! use on the robot (named states by joint name, rates onto the robot's), and malformed variants
//! refused with one-line messages naming the element or key.

// 6.2832 is the file's velocity limit as written, not a rounded 2 pi
#![allow(clippy::approx_constant)]

use std::path::{Path, PathBuf};

use ikpath::geometry::RobotGeometry;
use ikpath::moveit::{JointLimitsFile, Srdf};
use ikpath::robot::Robot;

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

const CONFIG: &str = "robots/abb_irb2400/abb_irb2400_moveit_config/config";

fn irb2400() -> (Robot, RobotGeometry) {
    let urdf = repo("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf");
    let robot = Robot::from_file(&urdf).unwrap();
    let g = RobotGeometry::from_urdf_file(&robot, &urdf, &[]).unwrap();
    (robot, g)
}

#[test]
fn irb2400_srdf() {
    let s = Srdf::from_file(repo(&format!("{CONFIG}/abb_irb2400.srdf"))).unwrap();
    assert_eq!(s.robot, "abb_irb2400");
    assert_eq!(s.disabled.len(), 15);
    assert_eq!(s.disabled[0].link1, "base_link");
    assert_eq!(s.disabled[0].reason.as_deref(), Some("Adjacent"));
    assert_eq!(
        s.disabled
            .iter()
            .filter(|d| d.reason.as_deref() == Some("Never"))
            .count(),
        8
    );
    let (_, g) = irb2400();
    let names = g.chain().joint_names();
    assert_eq!(s.joints_of("all-zeros", names).unwrap(), [0.0; 6]);
    let e = s.joints_of("home", names).unwrap_err().to_string();
    assert_eq!(
        e,
        "invalid setting group_state = home: the SRDF names no such state (states: all-zeros)"
    );
}

#[test]
fn irb2400_joint_limits_onto_the_robot() {
    let f = JointLimitsFile::from_file(repo(&format!("{CONFIG}/joint_limits.yaml"))).unwrap();
    let (robot, g) = irb2400();
    let o = f.rates_for(g.chain().joint_names()).unwrap();
    assert_eq!(o.velocity, [2.618, 2.618, 2.618, 6.2832, 6.2832, 7.854].map(Some));
    assert_eq!(o.acceleration, [Some(1.0); 6]);
    assert_eq!(o.jerk, [None; 6]);
    // the URDF has velocities and no accelerations: the file supplies them
    assert!(robot.max_acceleration().is_none());
    let rates = o.apply(robot.rates()).unwrap();
    assert_eq!(rates.acceleration, Some([1.0; 6]));
    assert_eq!(rates.velocity, Some([2.618, 2.618, 2.618, 6.2832, 6.2832, 7.854]));
    assert!(rates.jerk.is_none());
    // a joint the robot does not have
    let bad = JointLimitsFile::from_str(
        "joint_limits:\n  joint_7: {has_velocity_limits: true, max_velocity: 1}\n",
        "jl.yaml",
    )
    .unwrap();
    assert_eq!(
        bad.rates_for(g.chain().joint_names()).unwrap_err().to_string(),
        "jl.yaml: joint 'joint_7' is not one of the robot's joints (joint_1, joint_2, joint_3, joint_4, joint_5, joint_6)"
    );
}

#[test]
fn bad_joint_limits() {
    let cases = [
        ("joint_limits:\n  j: {has_velocity_limits: true, max_velocity: .nan}\n", "jl.yaml: j.max_velocity = NaN: a rate limit is finite and positive"),
        ("joint_limits:\n  j: {has_acceleration_limits: true, max_acceleration: 0}\n", "jl.yaml: j.max_acceleration = 0: a rate limit is finite and positive"),
        ("joint_limits:\n  j: {has_jerk_limits: true}\n", "jl.yaml: j: has_jerk_limits is true but max_jerk is missing"),
        ("joint_limits:\n  j: {max_velocity: 1}\n", "jl.yaml: j.max_velocity is given without has_velocity_limits: true (MoveIt would ignore it)"),
        ("joint_limits:\n  j: {has_velocity_limits: true, max_velocty: 1}\n", ""),
        ("joint_limits:\n  j: {has_velocity_limits: true, max_velocity: 1}\n  j: {has_velocity_limits: true, max_velocity: 2}\n", ""),
        ("joint_limit:\n  j: {}\n", ""),
        ("default_velocity_scaling_factor: 1.5\njoint_limits: {}\n", "jl.yaml: default_velocity_scaling_factor = 1.5: a scaling factor lies in (0, 1]"),
    ];
    for (text, want) in cases {
        let e = JointLimitsFile::from_str(text, "jl.yaml").unwrap_err().to_string();
        assert!(!e.contains('\n'), "{e}");
        assert!(e.starts_with("jl.yaml: "), "{e}");
        if !want.is_empty() {
            assert_eq!(e, want);
        }
    }
    // the setup assistant's "no limit": a false flag with a placeholder value
    let f = JointLimitsFile::from_str("joint_limits:\n  j: {has_acceleration_limits: false, max_acceleration: 0, has_velocity_limits: true, max_velocity: 3}\n", "jl.yaml").unwrap();
    assert_eq!(f.joints["j"].acceleration, None);
    assert_eq!(f.joints["j"].velocity, Some(3.0));
}

#[test]
fn bad_srdf() {
    let cases = [
        ("<robot name=\"r\"><disable_collisions link1=\"a\"/></robot>", "r.srdf: <disable_collisions> without its 'link2' attribute"),
        ("<robot name=\"r\"><group_state group=\"g\"/></robot>", "r.srdf: <group_state> without its 'name' attribute"),
        ("<robot name=\"r\"><group_state name=\"s\" group=\"g\"><joint name=\"j\" value=\"x\"/></group_state></robot>", "r.srdf: group_state 's': joint 'j' value 'x' is not one finite number (radians)"),
        ("<robot name=\"r\"><group_state name=\"s\" group=\"g\"><joint name=\"j\" value=\"1\"/><joint name=\"j\" value=\"2\"/></group_state></robot>", "r.srdf: group_state 's': joint 'j' is given twice"),
        ("<robot name=\"r\"><group_state name=\"s\" group=\"g\"/><group_state name=\"s\" group=\"g\"/></robot>", "r.srdf: group_state 's' of group 'g' is given twice"),
        ("<robt/>", "r.srdf: <robt>: an SRDF is one <robot> element"),
        ("", "r.srdf: no <robot> element"),
        ("<robot name=\"r\"><disable_collisions link1=\"a\" link2=\"b\"></robot>", ""),
    ];
    for (text, want) in cases {
        let e = Srdf::from_str(text, "r.srdf").unwrap_err().to_string();
        assert!(!e.contains('\n') && e.starts_with("r.srdf: "), "{e}");
        if !want.is_empty() {
            assert_eq!(e, want);
        }
    }
    // unknown links are named when the pairs meet a robot
    let (_, g) = irb2400();
    let s = Srdf::from_str(
        "<robot name=\"r\"><disable_collisions link1=\"link_1\" link2=\"link_9\"/></robot>",
        "r.srdf",
    )
    .unwrap();
    let e = g.with_disabled_pairs(&s.disabled_pairs()).unwrap_err().to_string();
    assert!(
        e.starts_with("invalid setting disable_collisions = link_1 link_9: robot abb_irb2400 has no link 'link_9'"),
        "{e}"
    );
}
