//! Output a controller can take: the trajectory sampled uniformly, and its CSV form.
//!
//! **Sampling.** At `rate` Hz: sample `k` at `t_k = k / rate` seconds for every `t_k` before the end
//! (by more than [`tol::SAMPLE_MIN_LAST_STEP`] of a step), then one last sample exactly at the end,
//! `t = duration`. The last step is therefore at most one period long (shorter when the duration
//! is not a multiple of the period); every other step is exactly `1 / rate`. The trajectory is at
//! rest at both samples `t = 0` and `t = duration`.
//!
//! **CSV.** Header `time,q1,q2,q3,q4,q5,q6,qd1,...,qd6,qdd1,...,qdd6,segment`: time in seconds,
//! joint positions in radians, velocities in rad/s, accelerations in rad/s^2 (SI, the same joint
//! convention as the rest of ikpath: `q_i = theta_i - offset_i`). Joints without position limits
//! are continuous (unwrapped): their values follow the motion and may leave `(-pi, pi]`, so that
//! the columns can be differentiated. `segment` names the piece the sample belongs to:
//! `track1`, `track2`, ... for the tracking segments in path order (the tool follows the path) and
//! `reconf1`, `reconf2`, ... for the reconfigurations (`reconfK` lies between `trackK` and
//! `trackK+1`; the tool leaves the path). A sample on the boundary of two pieces belongs to the
//! later one. Floats are written with Rust's shortest round-trip formatting, so the bytes are
//! deterministic and parse back to the same values.

use std::io::Write;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::robot::Joints;
use crate::tol;

use super::joint_trajectory::Trajectory;
use super::summary::SegmentId;

/// One output sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time from the start, seconds.
    pub time: f64,
    /// Joint positions, radians.
    pub q: Joints,
    /// Joint velocities, rad/s.
    pub qd: Joints,
    /// Joint accelerations, rad/s^2.
    pub qdd: Joints,
    /// The piece it belongs to.
    pub segment: SegmentId,
}

/// The sample times of a trajectory of `duration` seconds at `rate` Hz (see the module docs).
///
/// # Errors
/// [`Error::InvalidSetting`] (field `rate`) for a rate that is not a positive finite number, or one
/// that would give more than [`tol::MAX_TRAJECTORY_SAMPLES`] samples.
pub fn times(duration: f64, rate: f64) -> Result<Vec<f64>> {
    if !(rate.is_finite() && rate > 0.0) {
        return Err(Error::invalid_setting(
            "rate",
            rate,
            "the sample rate must be a positive number of Hz",
        ));
    }
    let duration = duration.max(0.0);
    let steps = check_count(duration, rate)?;
    let last = duration - tol::SAMPLE_MIN_LAST_STEP / rate;
    let mut out: Vec<f64> = (0..=steps as usize)
        .map(|k| k as f64 / rate)
        .take_while(|&t| t < last)
        .collect();
    if out.is_empty() || duration > 0.0 {
        out.push(duration);
    }
    Ok(out)
}

/// The number of whole sample periods in `duration` seconds at `rate` Hz, checked against the
/// output cap.
///
/// # Errors
/// [`Error::InvalidSetting`] (field `rate`) when that is more than [`tol::MAX_TRAJECTORY_SAMPLES`]
/// samples (or not a number).
pub(crate) fn check_count(duration: f64, rate: f64) -> Result<f64> {
    let duration = duration.max(0.0);
    let steps = (duration * rate).floor();
    if steps.is_nan() || steps >= tol::MAX_TRAJECTORY_SAMPLES as f64 {
        return Err(Error::invalid_setting(
            "rate",
            format!("{rate:?}"),
            format!(
                "a trajectory of {duration:?} s at this rate is more than {} samples (the output cap)",
                tol::MAX_TRAJECTORY_SAMPLES
            ),
        ));
    }
    Ok(steps)
}

/// The trajectory sampled at `rate` Hz (see the module docs).
///
/// # Errors
/// As [`times`].
///
/// # Complexity
/// `O(samples log pieces)` plus each piece's own evaluation.
///
/// # Example
/// See [`super::build`].
pub fn uniform(trajectory: &Trajectory, rate: f64) -> Result<Vec<Sample>> {
    Ok(times(trajectory.duration(), rate)?
        .into_iter()
        .map(|t| {
            let (q, qd, qdd) = trajectory.sample(t);
            Sample {
                time: t,
                q,
                qd,
                qdd,
                segment: trajectory.segment_at(t),
            }
        })
        .collect())
}

impl Trajectory {
    /// The output samples at the summary's rate ([`uniform`]).
    ///
    /// # Errors
    /// As [`times`] (not for a trajectory [`super::build`] returned).
    ///
    /// # Complexity
    /// As [`uniform`].
    ///
    /// # Example
    /// See [`Trajectory`].
    pub fn samples(&self) -> Result<Vec<Sample>> {
        uniform(self, self.summary.rate)
    }
}

/// The CSV header (see the module docs).
pub const CSV_HEADER: &str = "time,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6,segment";

/// Writes samples as CSV (see the module docs for the columns and units).
///
/// # Errors
/// [`Error::Io`] (path `"<trajectory csv>"`) when the writer fails.
pub fn write_csv(samples: &[Sample], mut out: impl Write) -> Result<()> {
    let io = |cause| Error::Io {
        path: "<trajectory csv>".into(),
        cause,
    };
    writeln!(out, "{CSV_HEADER}").map_err(io)?;
    let mut line = String::with_capacity(400);
    for s in samples {
        use std::fmt::Write as _;
        line.clear();
        let _ = write!(line, "{}", s.time);
        for v in s.q.iter().chain(&s.qd).chain(&s.qdd) {
            let _ = write!(line, ",{v}");
        }
        let _ = writeln!(line, ",{}", s.segment);
        out.write_all(line.as_bytes()).map_err(io)?;
    }
    out.flush().map_err(io)
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn times_53() {
        let t = super::times(0.01, 250.0).unwrap();
        assert_eq!(t, vec![0.0, 0.004, 0.008, 0.01]);
        assert_eq!(super::times(0.0, 250.0).unwrap(), vec![0.0]);
    }
    #[test]
    fn write_csv_152() {
        use crate::trajectory::{Sample, SegmentId};
        let s = Sample {
            time: 0.0,
            q: [0.5; 6],
            qd: [0.0; 6],
            qdd: [0.0; 6],
            segment: SegmentId::Track(1),
        };
        let mut out = Vec::new();
        write_csv(&[s], &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.starts_with("time,q1,"));
        assert!(text.ends_with("\n0,0.5,0.5,0.5,0.5,0.5,0.5,0,0,0,0,0,0,0,0,0,0,0,0,track1\n"));
    }
}
