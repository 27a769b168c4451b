//! A strategy's trajectory as the page plays it: the samples thinned to a display rate, the
//! segment spans and their kinds, the ghost configurations around each reconfiguration.

use super::data::{Ghost, GhostWhen, SegmentKind, SegmentSpan, StrategyData};
use crate::error::{Error, Result};
use crate::limits;
use crate::robot::Joints;
use crate::trajectory::Sample;

impl StrategyData {
    /// The page's form of a sampled trajectory ([`crate::trajectory::sample::uniform`] or
    /// [`crate::trajectory::Trajectory::samples`]), thinned to [`limits::VIEWER_SAMPLE_RATE`]
    /// ([`StrategyData::from_columns`]); `clearance` is the clearance per sample (metres), when
    /// the trajectory was checked against a scene.
    ///
    /// # Errors
    /// As [`StrategyData::from_columns`].
    ///
    /// # Example
    /// ```
    /// use ikpath::trajectory::{SegmentId, Sample};
    /// use ikpath::viewer::StrategyData;
    /// let samples: Vec<Sample> = (0..=500)
    ///     .map(|k| Sample { time: k as f64 / 250.0, q: [k as f64 * 1e-3; 6], qd: [0.0; 6], qdd: [0.0; 6],
    ///         segment: if k < 300 { SegmentId::Track(1) } else { SegmentId::Reconf(1) } })
    ///     .collect();
    /// let s = StrategyData::from_samples("exact", &samples, None).unwrap();
    /// assert!(s.times.len() < 120); // 2 s at 50 Hz, plus the samples around the boundary
    /// assert_eq!(s.segments[1].name, "reconf1");
    /// assert_eq!(s.ghosts.len(), 2);
    /// ```
    pub fn from_samples(name: &str, samples: &[Sample], clearance: Option<&[f64]>) -> Result<StrategyData> {
        let times: Vec<f64> = samples.iter().map(|s| s.time).collect();
        let joints: Vec<Joints> = samples.iter().map(|s| s.q).collect();
        let names: Vec<String> = samples.iter().map(|s| s.segment.to_string()).collect();
        StrategyData::from_columns(name, &times, &joints, &names, clearance, limits::VIEWER_SAMPLE_RATE)
    }

    /// The page's form of a trajectory given column by column: sample times (seconds,
    /// non-decreasing, from 0), joint vectors (radians) and segment names (the CSV's `segment`
    /// column), optional clearance (metres), thinned to at most `rate` Hz and at most
    /// [`limits::VIEWER_MAX_STRATEGY_SAMPLES`] samples: a sample is kept when it lies at least one
    /// display period after the last one kept, and always at both ends and on both sides of every
    /// change of segment, so the spans and the ghosts are those of the full samples. The duration
    /// is the last sample's time; each span runs from its first sample to the next span's first
    /// (the last to the end); a reconfiguration's ghosts are the arm at its span's two ends.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `viewer.strategy`) for columns of different lengths, no
    /// samples, a rate that is not a positive number, or a time that is not finite or goes back.
    ///
    /// # Complexity
    /// Linear in the samples.
    ///
    /// # Example
    /// ```
    /// use ikpath::viewer::StrategyData;
    /// let times: Vec<f64> = (0..=1000).map(|k| k as f64 / 250.0).collect();
    /// let joints = vec![[0.0; 6]; 1001];
    /// let segments = vec!["track1"; 1001];
    /// let s = StrategyData::from_columns("paper", &times, &joints, &segments, None, 50.0).unwrap();
    /// assert_eq!(s.times.len(), 201); // every fifth sample of 4 s at 250 Hz
    /// assert_eq!((s.duration, s.segments.len()), (4.0, 1));
    /// ```
    pub fn from_columns<S: AsRef<str>>(
        name: &str,
        times: &[f64],
        joints: &[Joints],
        segments: &[S],
        clearance: Option<&[f64]>,
        rate: f64,
    ) -> Result<StrategyData> {
        let n = times.len();
        let bad =
            |value: String, reason: &str| Error::invalid_setting("viewer.strategy", value, format!("{name}: {reason}"));
        if n == 0 {
            return Err(bad("0 samples".into(), "a trajectory has at least one sample"));
        }
        if joints.len() != n || segments.len() != n || clearance.is_some_and(|c| c.len() != n) {
            return Err(bad(
                format!(
                    "{n} times, {} joint vectors, {} segment names",
                    joints.len(),
                    segments.len()
                ),
                "one of each per sample",
            ));
        }
        if !(rate.is_finite() && rate > 0.0) {
            return Err(bad(
                format!("rate {rate}"),
                "the display rate is a positive number of Hz",
            ));
        }
        if let Some(i) = (0..n).find(|&i| !times[i].is_finite() || times[i] < if i == 0 { 0.0 } else { times[i - 1] }) {
            return Err(bad(
                format!("time {} at sample {}", times[i], i + 1),
                "times are finite, from 0 and non-decreasing",
            ));
        }
        let duration = times[n - 1];
        let period = (1.0 / rate).max(duration / limits::VIEWER_MAX_STRATEGY_SAMPLES as f64);
        let seg = |i: usize| segments[i].as_ref();

        // which samples to keep
        let mut keep = vec![false; n];
        keep[0] = true;
        keep[n - 1] = true;
        let mut last = times[0];
        for i in 1..n {
            if seg(i) != seg(i - 1) {
                keep[i - 1] = true;
                keep[i] = true;
            }
            // the factor absorbs the rounding of k / rate in the sample times
            if keep[i] || times[i] - last >= period * (1.0 - 1e-9) {
                keep[i] = true;
                last = times[i];
            }
        }
        let kept: Vec<usize> = (0..n).filter(|&i| keep[i]).collect();

        // spans over the full samples
        let mut starts: Vec<usize> = vec![0];
        starts.extend((1..n).filter(|&i| seg(i) != seg(i - 1)));
        let mut spans = Vec::with_capacity(starts.len());
        let mut ghosts = Vec::new();
        for (k, &s) in starts.iter().enumerate() {
            let next = starts.get(k + 1).copied();
            let end_index = next.unwrap_or(n - 1);
            let span = SegmentSpan {
                name: seg(s).to_string(),
                kind: SegmentKind::of_name(seg(s)),
                start: times[s],
                end: if next.is_some() { times[end_index] } else { duration },
            };
            if span.kind == SegmentKind::Reconf {
                for (when, i) in [(GhostWhen::Before, s), (GhostWhen::After, end_index)] {
                    ghosts.push(Ghost {
                        segment: span.name.clone(),
                        when,
                        time: times[i],
                        joints: joints[i],
                    });
                }
            }
            spans.push(span);
        }

        Ok(StrategyData {
            name: name.to_string(),
            duration,
            times: kept.iter().map(|&i| times[i]).collect(),
            joints: kept.iter().map(|&i| joints[i]).collect(),
            segments: spans,
            clearance: clearance.map(|c| kept.iter().map(|&i| c[i]).collect()),
            ghosts,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn columns(n: usize, rate: f64, change_at: &[(usize, &'static str)]) -> (Vec<f64>, Vec<Joints>, Vec<&'static str>) {
        let times: Vec<f64> = (0..n).map(|k| k as f64 / rate).collect();
        let joints: Vec<Joints> = (0..n).map(|k| [k as f64; 6]).collect();
        let mut names = Vec::with_capacity(n);
        let mut current = "track1";
        for k in 0..n {
            if let Some((_, name)) = change_at.iter().find(|(at, _)| *at == k) {
                current = name;
            }
            names.push(current);
        }
        (times, joints, names)
    }

    /// Every kept sample is one of the input samples, unchanged; the spacing never exceeds one
    /// display period (except where the input's own spacing is larger); every boundary sample is kept.
    #[test]
    fn thinning_keeps_input_samples_boundaries_and_the_rate() {
        let (times, joints, names) = columns(
            2001,
            250.0,
            &[(613, "reconf1"), (700, "track2"), (1500, "reconf2"), (1503, "track3")],
        );
        let s = StrategyData::from_columns("x", &times, &joints, &names, None, 50.0).unwrap();
        for (t, q) in s.times.iter().zip(&s.joints) {
            let k = q[0] as usize;
            assert_eq!(times[k], *t);
        }
        for w in s.times.windows(2) {
            assert!(w[1] - w[0] <= 1.0 / 50.0 + 1e-12, "{w:?}");
        }
        for k in [0, 612, 613, 699, 700, 1499, 1500, 1502, 1503, 2000] {
            assert!(s.times.contains(&times[k]), "sample {k} kept");
        }
        let names: Vec<&str> = s.segments.iter().map(|x| x.name.as_str()).collect();
        assert_eq!(names, ["track1", "reconf1", "track2", "reconf2", "track3"]);
        assert_eq!((s.segments[1].start, s.segments[1].end), (times[613], times[700]));
        assert_eq!(s.segments[4].end, 8.0);
        assert_eq!(s.ghosts.len(), 4);
        assert_eq!((s.ghosts[0].joints[0], s.ghosts[1].joints[0]), (613.0, 700.0));
        assert!(s.times.len() < 2001 / 5 + 12);
    }

    #[test]
    fn long_trajectories_are_capped() {
        let n = 3 * limits::VIEWER_MAX_STRATEGY_SAMPLES;
        let (times, joints, names) = columns(n, 1000.0, &[]);
        let s = StrategyData::from_columns("x", &times, &joints, &names, None, 1000.0).unwrap();
        assert!(
            s.times.len() <= limits::VIEWER_MAX_STRATEGY_SAMPLES + 2,
            "{}",
            s.times.len()
        );
    }

    #[test]
    fn malformed_columns_are_refused() {
        let (times, joints, names) = columns(10, 250.0, &[]);
        assert!(StrategyData::from_columns("x", &times, &joints[..9], &names, None, 50.0).is_err());
        assert!(StrategyData::from_columns("x", &times, &joints, &names, None, 0.0).is_err());
        let mut back = times.clone();
        back[5] = 0.0;
        let e = StrategyData::from_columns("x", &back, &joints, &names, None, 50.0).unwrap_err();
        assert!(e.to_string().contains("sample 6"), "{e}");
        let none: [f64; 0] = [];
        assert!(StrategyData::from_columns::<&str>("x", &none, &[], &[], None, 50.0).is_err());
    }
}
