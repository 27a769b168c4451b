//! Robot file to availability, with wide limits and extreme scales. The input's bytes choose, per
//! joint, a length exponent (1e-12 .. 1e12 m), an offset (up to +-4 turns), limits (up to +-2000
//! degrees, sometimes one-sided or none) and a joint value; the robot is written as a robot file and
//! loaded. Properties: no panic and no unbounded work; a refused robot gets one line of at most
//! `tol::MAX_MESSAGE_CHARS` characters naming the file and a joint; an accepted robot keeps every
//! point within `tol::MAX_CANDIDATES_PER_POINT` candidates, every candidate inside the limits and
//! reproducing its pose under FK, and a pose made by FK from joint values inside the limits is
//! available (a reachable pose is never reported unreachable) when every joint is at least 1e-6 rad
//! inside its limits (IK's rounding on a robot whose lengths span the accepted ratio of 10^6 is
//! about 1e-11 rad, above `tol::LIMIT_SLACK`: a joint exactly at its limit may come back just outside)
//! and the pose is not wrist- or shoulder-singular (there IK returns one member of a family of
//! solutions, `theta4 = 0` or `q1 = atan2(Cy, Cx)`, which need not be the one inside the limits).
#![no_main]

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::kinematics::fk;
use ikpath::tol::{MAX_CANDIDATES_PER_POINT, MAX_MESSAGE_CHARS};
use ikpath::path::ToolPath;
use ikpath::robot::{LimitSet, Robot};
use libfuzzer_sys::fuzz_target;

fn byte(data: &[u8], i: usize) -> u8 {
    data.get(i).copied().unwrap_or(0)
}

fuzz_target!(|data: &[u8]| {
    // The AKB-IRV1's structure; lengths scaled per joint.
    let base = [(0.100, 90.0, 0.370), (0.300, 0.0, 0.0), (0.11136, 90.0, 0.0), (0.0, -90.0, 0.300), (0.0, 90.0, 0.0), (0.0, 0.0, 0.105)];
    let mut text = String::from("name = \"fuzz\"\nangle_unit = \"degrees\"\n");
    let mut q = [0.0f64; 6];
    for (j, (a, alpha, d)) in base.iter().enumerate() {
        let b = |k: usize| byte(data, 6 * j + k);
        let scale = 10f64.powi(i32::from(b(0) % 25) - 12);
        let offset = (f64::from(b(1)) - 128.0) * 11.25; // up to +-4 turns
        let width = f64::from(b(2)) / 255.0 * 2000.0;
        let centre = (f64::from(b(3)) - 128.0) * 4.0;
        text.push_str(&format!(
            "[[joints]]\na = {:e}\nalpha = {alpha}\nd = {:e}\noffset = {offset}\n",
            a * scale,
            d * scale
        ));
        match b(4) % 8 {
            0 => {}                                               // endless
            1 => text.push_str(&format!("max = {}\n", centre)), // one-sided
            _ => text.push_str(&format!("min = {}\nmax = {}\n", centre - width / 2.0, centre + width / 2.0)),
        }
        q[j] = (centre + (f64::from(b(5)) / 255.0 - 0.5) * width).to_radians();
    }
    let robot = match Robot::from_toml_str(&text, "fuzz.toml") {
        Ok(r) => r,
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.toml: "), "{msg}");
            assert!(!msg.contains('\n') && msg.chars().count() <= MAX_MESSAGE_CHARS, "{msg}");
            return;
        }
    };
    let Ok(pose) = fk(&robot, &q) else { return };
    let Ok(other) = fk(&robot, &[0.1, 0.2, -0.3, 0.4, 0.5, -0.6]) else { return };
    let path = ToolPath::new("fuzz", vec![pose, other]).expect("two poses");
    let av = match Availability::compute(&robot, &path, LimitSet::Table1, CandidateSet::All8) {
        Ok(av) => av,
        Err(e) => panic!("availability of FK poses failed: {e}"),
    };
    let scale = robot.dh().iter().map(|r| r.a.abs().max(r.d.abs())).fold(0.0, f64::max);
    for (i, cands) in av.points().iter().enumerate() {
        assert!(cands.len() as u64 <= MAX_CANDIDATES_PER_POINT, "{} candidates", cands.len());
        for c in cands {
            let cq = c.q.expect("computed availability has joint values");
            assert!(robot.within_limits(&cq, LimitSet::Table1), "{cq:?} outside the limits");
            let (dp, dr) = fk(&robot, &cq).expect("finite").distance(&path.poses()[i]);
            assert!(dp <= 1e-6 * scale.max(1.0) && dr <= 1e-6, "candidate misses its pose: {dp:e} m, {dr:e} rad");
        }
    }
    let inside = robot.limits().iter().zip(q).all(|(l, v)| v >= l.min + 1e-6 && v <= l.max - 1e-6);
    let singular = ikpath::kinematics::ik(&robot, &pose)
        .expect("an FK pose is valid")
        .solutions
        .iter()
        .flatten()
        .any(|s| s.singularity.wrist || s.singularity.shoulder);
    if inside && !singular {
        assert!(!av.points()[0].is_empty(), "a pose FK made from in-limit joints {q:?} is unavailable");
    }
});
