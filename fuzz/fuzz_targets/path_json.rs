//! Path JSON parsing on arbitrary bytes. Properties: no panic; an error is one line starting with the
//! file name; an accepted path has at least 2 finite poses and survives `to_json` -> `parse_json`
//! with the same point count and bit-identical positions.
#![no_main]

use ikpath::path::io::{parse_json, to_json};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match parse_json(&text, "fuzz.json") {
        Ok(p) => {
            assert!(p.len() >= 2);
            for pose in p.poses() {
                assert!(pose.position.iter().all(|v| v.is_finite()));
                assert!(pose.rotation.matrix().iter().all(|v| v.is_finite()));
            }
            let back = parse_json(&to_json(&p), "back.json").expect("to_json output parses");
            assert_eq!(back.len(), p.len());
            for (a, b) in p.poses().iter().zip(back.poses()) {
                assert_eq!(a.position, b.position);
            }
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.json:"), "{msg}");
            assert!(!msg.contains('\n'), "{msg}");
        }
    }
});
