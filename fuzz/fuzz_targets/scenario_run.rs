//! Scenario file to run, with the caps in place. Properties: loading never allocates what the file
//! merely claims (the caps refuse it first: libFuzzer's -rss_limit_mb catches a breach); an error is
//! one line of at most `tol::MAX_MESSAGE_CHARS` characters naming the file; a small accepted
//! scenario runs without panic, every strategy of the file gets a result, and where both the exact
//! planner and a baseline planned the same availability, the exact primary count is never larger.
#![no_main]

use ikpath::tol::MAX_MESSAGE_CHARS;
use ikpath::plan::StrategyKind;
use ikpath::report::{Outcome, primary_count, run_scenario, RunSettings};
use ikpath::report::{PathSource, Scenario};
use libfuzzer_sys::fuzz_target;

fn one_line(msg: &str) {
    assert!(msg.starts_with("no-such-dir/fuzz.toml: "), "{msg}");
    assert!(!msg.contains('\n') && msg.chars().count() <= MAX_MESSAGE_CHARS, "{msg}");
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let s = match Scenario::from_toml_str(&text, "no-such-dir/fuzz.toml".as_ref()) {
        Ok(s) => s,
        Err(e) => return one_line(&e.to_string()),
    };
    // Run only what is small (a fuzz input must take milliseconds); the rest was loaded under the caps.
    let small = match s.source {
        PathSource::Experiment { points, .. } => points <= 60,
        PathSource::Random { quick_count, points, .. } | PathSource::RandomAvailability { quick_count, points, .. } => {
            quick_count <= 3 && points <= 60
        }
        PathSource::File(_) | PathSource::Availability(_) => false,
    };
    if !small {
        return;
    }
    let settings = RunSettings {
        quick: true,
        ..RunSettings::default()
    };
    let r = match run_scenario(&s, &settings) {
        Ok(r) => r,
        Err(e) => return one_line(&e.to_string()),
    };
    match r.outcome {
        Outcome::Single(single) => {
            assert_eq!(single.strategies.len(), s.strategies.len());
            let exact = single
                .strategies
                .iter()
                .find(|x| x.strategy == StrategyKind::Exact)
                .and_then(|x| x.plan.as_ref().ok());
            if let Some(e) = exact {
                for other in &single.strategies {
                    if let Ok(p) = &other.plan {
                        if p.metrics.uncovered == e.metrics.uncovered {
                            assert!(
                                primary_count(&e.metrics, s.criterion) <= primary_count(&p.metrics, s.criterion),
                                "exact worse than {}",
                                other.strategy
                            );
                        }
                    }
                }
            }
        }
        Outcome::Suite(suite) => {
            for entry in &suite.entries {
                assert_eq!(entry.metrics.len(), s.strategies.len());
            }
        }
    }
});
