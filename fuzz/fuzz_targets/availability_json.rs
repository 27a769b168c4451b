//! Availability JSON parsing on arbitrary bytes. Properties: no panic (no overflow, no huge
//! allocation); an error is one line starting with the file name; accepted availability has at least
//! 2 points, its runs lie inside them, and `to_json` -> `parse_json` gives it back unchanged.
#![no_main]

use ikpath::candidates::Availability;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match Availability::parse_json(&text, "fuzz.json") {
        Ok(a) => {
            assert!(a.len() >= 2);
            for runs in a.runs().values() {
                for r in runs {
                    assert!(1 <= r.first && r.first <= r.last && r.last <= a.len());
                }
            }
            let back = Availability::parse_json(&a.to_json(), "back.json").expect("to_json output parses");
            assert_eq!(back, a);
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.json: "), "{msg}");
            assert!(!msg.contains('\n'), "{msg}");
        }
    }
});
