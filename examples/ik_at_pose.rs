//! IK at one pose: all eight labelled branches, each checked by FK.
//!
//! `cargo run --example ik_at_pose`. Builds a pose (base frame, metres; roll, pitch, yaw in radians,
//! `R = Rz(yaw) Ry(pitch) Rx(roll)`), solves IK for the AKB-IRV1 preset and prints, per branch, its
//! label, whether it is inside Table 1's limits, and the FK residual of its joint vector (the
//! correctness witness: FK of each solution must reproduce the pose).

use ikpath::kinematics::{fk, ik, Branch, Pose};
use ikpath::robot::{LimitSet, Robot};

fn main() -> Result<(), ikpath::Error> {
    let robot = Robot::akb_irv1();
    // A pose in front of the robot: 0.45 m out, 0.1 m to the side, 0.5 m up, tool tilted.
    let pose = Pose::from_xyz_rpy([0.45, 0.1, 0.5], [0.0, 1.2, 0.3])?;
    let sols = ik(&robot, &pose)?;
    println!("IK of {} at position {:?} (m)", robot.name(), pose.position.as_slice());
    let mut worst = (0.0f64, 0.0f64);
    for b in Branch::ALL {
        match sols.get(b) {
            // Branches keep their identity: a missing solution is `None`, not a dropped entry.
            None => println!("  {:<3} {:<18} no solution", b.label(), b.describe()),
            Some(s) => {
                let (dp, dr) = fk(&robot, &s.q)?.distance(&pose);
                worst = (worst.0.max(dp), worst.1.max(dr));
                let deg = s.q.map(|v| format!("{:7.2}", v.to_degrees())).join(" ");
                let inside = robot.within_limits(&s.q, LimitSet::Table1);
                println!(
                    "  {:<3} {:<18} q (deg) {deg}  table1 {inside:<5}  FK residual {dp:.1e} m {dr:.1e} rad",
                    b.label(),
                    b.describe()
                );
            }
        }
    }
    println!("worst FK residual: {:.1e} m, {:.1e} rad", worst.0, worst.1);
    assert!(worst.0 < ikpath::tol::FK_POSITION && worst.1 < ikpath::tol::FK_ROTATION);
    Ok(())
}
