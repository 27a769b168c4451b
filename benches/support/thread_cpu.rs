//! The CPU time of the calling thread (Linux `CLOCK_THREAD_CPUTIME_ID`), the figure the benchmarks
//! report beside criterion's wall clock: on a shared machine it does not count the time the thread
//! waited for a core. Shared by `benches/ik.rs` and `benches/plan.rs` (included with `#[path]`).

#[repr(C)]
struct Timespec {
    sec: i64,
    nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}

/// CPU time consumed by the calling thread, nanoseconds.
pub fn thread_cpu_ns() -> i64 {
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut ts = Timespec { sec: 0, nsec: 0 };
    // SAFETY: clock_gettime writes one timespec into the valid pointer we pass.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0);
    ts.sec * 1_000_000_000 + ts.nsec
}

/// CPU time consumed by the calling thread, seconds.
#[allow(dead_code)] // each bench includes this file and uses one of the two units
pub fn thread_cpu() -> f64 {
    thread_cpu_ns() as f64 * 1e-9
}
