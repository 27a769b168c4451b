//! Smoke test of the trajectory API: a short straight tool path on one branch, timed from rest to
//! rest, every limit held on a dense sampling.

#![allow(clippy::needless_range_loop)] // per-joint checks index several arrays by joint

use ikpath::kinematics::{fk, ik, Branch, Pose};
use ikpath::robot::Robot;
use ikpath::trajectory::{parameterize, ParamSettings, TrackingLimits};
use ikpath::trajectory::{DeviationBound, JointPath};

#[test]
fn straight_line_rest_to_rest_within_limits() {
    let robot = Robot::akb_irv1();
    let q0 = [0.1, 0.2, -0.3, 0.4, 0.8, -0.2];
    let start = fk(&robot, &q0).unwrap();
    let branch = Branch::from_label("1").unwrap();
    let mut poses = Vec::new();
    let mut joints = Vec::new();
    for k in 0..20 {
        let mut p: Pose = start;
        p.position.y += 0.005 * k as f64;
        let q = ik(&robot, &p).unwrap().get(branch).unwrap().q;
        poses.push(p);
        joints.push(q);
    }
    let path = JointPath::through(&robot, &poses, &joints, &DeviationBound::default()).unwrap();
    assert!(path.deviation().within_bound);
    let limits = TrackingLimits::from_robot(&robot, Some(0.1)).unwrap();
    let timed = parameterize(&robot, &path, &limits, &ParamSettings::default()).unwrap();
    let d = timed.duration();
    assert!(d > 0.0 && d.is_finite());
    let (s0, e) = (timed.state(0.0), timed.state(d));
    for j in 0..6 {
        assert!(s0.qd[j] == 0.0 && e.qd[j].abs() < 1e-12 && s0.qdd[j].abs() < 1e-12 && e.qdd[j].abs() < 1e-9);
        assert!((e.q[j] - joints[19][j]).abs() < 1e-9);
    }
    let jl = limits.jerk.unwrap();
    for k in 0..=2000 {
        let t = d * k as f64 / 2000.0;
        let st = timed.state(t);
        let jerk = timed.jerk(t);
        for j in 0..6 {
            assert!(st.qd[j].abs() <= limits.velocity[j] * (1.0 + 1e-9));
            assert!(st.qdd[j].abs() <= limits.acceleration[j] * (1.0 + 1e-9));
            assert!(jerk[j].abs() <= jl[j] * (1.0 + 1e-9));
        }
        assert!(timed.tool_speed(t) <= 0.1 * (1.0 + 1e-9));
    }
    let wt = timed.waypoint_times();
    assert_eq!(wt.len(), 20);
    assert!(wt[0] == 0.0 && (wt[19] - d).abs() < 1e-9 && wt.windows(2).all(|w| w[0] <= w[1]));
}
