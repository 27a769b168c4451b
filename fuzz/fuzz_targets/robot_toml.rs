//! Robot TOML parsing on arbitrary bytes. Properties: no panic; an error is one line naming the
//! file; an accepted robot has finite DH rows and ordered limits, and FK/IK on it return no NaN.
#![no_main]

use ikpath::kinematics::{fk, ik};
use ikpath::robot::Robot;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match Robot::from_toml_str(&text, "fuzz.toml") {
        Ok(r) => {
            for row in r.dh().into_iter().flatten() {
                assert!(row.a.is_finite() && row.d.is_finite() && row.alpha.is_finite() && row.offset.is_finite());
            }
            for l in r.limits() {
                assert!(l.min <= l.max);
            }
            for q in [[0.0; 6], [0.3, -0.2, 0.4, 1.0, -0.5, 2.0]] {
                let p = fk(&r, &q).expect("finite joints");
                let sols = ik(&r, &p).expect("a pose from FK is valid");
                for s in sols.solutions.iter().flatten() {
                    assert!(s.q.iter().all(|v| v.is_finite()), "{:?}", s.q);
                }
            }
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.toml: "), "{msg}");
            assert!(!msg.contains('\n'), "{msg}");
        }
    }
});
