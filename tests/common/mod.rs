//! Shared by the property tests: a seeded proptest runner whose case count and seed come from the
//! environment, so CI runs the defaults and a soak run sets `IKPATH_CASES=1000000` (ruckig-style
//! seeded stress tests). `IKPATH_SEED` replays a run.

use proptest::test_runner::{Config, RngSeed, TestRunner};

/// The default seed of every property test (override with `IKPATH_SEED`).
pub const DEFAULT_SEED: u64 = 0x1c9a_7e55;

/// A runner with `IKPATH_CASES` cases (default `default_cases`) and seed `IKPATH_SEED` (default
/// [`DEFAULT_SEED`]).
#[allow(dead_code)] // each test binary compiles its own copy of this module
pub fn runner(default_cases: u32) -> TestRunner {
    runner_seeded(default_cases, DEFAULT_SEED)
}

/// As [`runner`] with another default seed.
pub fn runner_seeded(default_cases: u32, default_seed: u64) -> TestRunner {
    let cases = std::env::var("IKPATH_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default_cases);
    let seed = std::env::var("IKPATH_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default_seed);
    TestRunner::new(Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    })
}

/// The certificate of an exact plan (a test failure when there is none).
#[allow(dead_code)] // each test binary compiles its own copy of this module
pub fn cert(p: &ikpath::plan::Plan) -> &ikpath::plan::Certificate {
    p.certificate.as_ref().expect("an exact plan carries its certificate")
}
