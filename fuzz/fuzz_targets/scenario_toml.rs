//! Scenario TOML parsing on arbitrary bytes. Properties: no panic; an error is one line starting with
//! the file name; an accepted scenario has a non-empty file-safe name, at least one strategy and a
//! path source with at least 2 points.
#![no_main]

use ikpath::report::{PathSource, Scenario};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    // A folder that does not exist: relative robot, path and availability files never resolve.
    match Scenario::from_toml_str(&text, "no-such-dir/fuzz.toml".as_ref()) {
        Ok(s) => {
            assert!(!s.name.is_empty());
            assert!(s
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_'));
            assert!(!s.strategies.is_empty());
            match s.source {
                PathSource::Experiment { number, points } => assert!((1..=4).contains(&number) && points >= 2),
                PathSource::Random {
                    count,
                    quick_count,
                    points,
                    ..
                }
                | PathSource::RandomAvailability {
                    count,
                    quick_count,
                    points,
                    ..
                } => {
                    assert!(1 <= quick_count && quick_count <= count && points >= 2)
                }
                PathSource::File(_) | PathSource::Availability(_) => {}
            }
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("no-such-dir/fuzz.toml: "), "{msg}");
            assert!(!msg.contains('\n'), "{msg}");
        }
    }
});
