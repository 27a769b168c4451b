//! Path CSV parsing on arbitrary bytes. Properties: no panic; an error is one line starting with the
//! file name; an accepted path has at least 2 finite poses and survives `to_csv` -> `parse_csv` with
//! the same point count and bit-identical positions.
#![no_main]

use ikpath::path::io::{parse_csv, to_csv};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match parse_csv(&text, "fuzz.csv") {
        Ok(p) => {
            assert!(p.len() >= 2);
            for pose in p.poses() {
                assert!(pose.position.iter().all(|v| v.is_finite()));
                assert!(pose.rotation.matrix().iter().all(|v| v.is_finite()));
            }
            let back = parse_csv(&to_csv(&p), "back.csv").expect("to_csv output parses");
            assert_eq!(back.len(), p.len());
            for (a, b) in p.poses().iter().zip(back.poses()) {
                assert_eq!(a.position, b.position);
            }
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.csv:"), "{msg}");
            assert!(!msg.contains('\n'), "{msg}");
        }
    }
});
