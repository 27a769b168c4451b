//! The report's figures, as SVG strings (plotters' SVG backend; deterministic bytes).

use plotters::prelude::*;

use crate::candidates::Availability;
use crate::error::{Error, Result};
use crate::plan::Plan;

/// Colours per strategy line (cycled), chosen to be told apart in print.
const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn draw_err<E: std::fmt::Debug>(e: E) -> Error {
    Error::InvalidSetting {
        field: "figure".into(),
        value: String::new(),
        reason: format!("drawing failed: {e:?}"),
    }
}

/// The paper's Figure 10 for every strategy: per candidate label a grey band where it is
/// available along the path, and each plan's chosen label drawn over it as a step line (offset a
/// little per strategy so that coinciding plans stay visible).
///
/// # Errors
/// [`Error::InvalidSetting`] if drawing fails (it does not for valid inputs).
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// let c = Candidate { branch: Branch::PAPER[0], q: None, tool_angle: 0.0 };
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
/// let svg = ikpath::report::svg::availability_plot(&a, &[], "demo").unwrap();
/// assert!(svg.starts_with("<svg"));
/// ```
pub fn availability_plot(availability: &Availability, plans: &[Plan], title: &str) -> Result<String> {
    let branches = availability.set().branches();
    let rows = branches.len();
    let n = availability.len();
    let mut s = String::new();
    {
        let height = 120 + 48 * rows as u32;
        let root = SVGBackend::with_string(&mut s, (900, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d(0.5f64..(n as f64 + 0.5), -0.6f64..(rows as f64 - 0.4))
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_y_mesh()
            .y_labels(rows)
            .y_label_formatter(&|y| {
                let k = y.round();
                if (y - k).abs() < 1e-9 && k >= 0.0 && (k as usize) < rows {
                    format!("cfg {}", branches[k as usize].label())
                } else {
                    String::new()
                }
            })
            .x_desc("path point")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .draw()
            .map_err(draw_err)?;
        let grey = RGBColor(200, 200, 200);
        for (row, &b) in branches.iter().enumerate() {
            for r in crate::candidates::runs_of(&availability.mask(b)) {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [
                            (r.first as f64 - 0.5, row as f64 - 0.3),
                            (r.last as f64 + 0.5, row as f64 + 0.3),
                        ],
                        grey.filled(),
                    )))
                    .map_err(draw_err)?;
            }
        }
        for (k, p) in plans.iter().enumerate() {
            let colour = PALETTE[k % PALETTE.len()];
            let offset = (k as f64 - (plans.len() as f64 - 1.0) / 2.0) * 0.08;
            let row_of = |i: usize| -> Option<f64> {
                p.label(i)
                    .and_then(|l| branches.iter().position(|b| *b == l))
                    .map(|r| r as f64 + offset)
            };
            // one polyline per covered stretch; vertical segments at switches
            let mut segment: Vec<(f64, f64)> = Vec::new();
            let mut flush = |seg: &mut Vec<(f64, f64)>| -> Result<()> {
                if !seg.is_empty() {
                    chart
                        .draw_series(LineSeries::new(seg.drain(..), colour.stroke_width(2)))
                        .map_err(draw_err)?;
                }
                Ok(())
            };
            for i in 0..n {
                match row_of(i) {
                    Some(y) => {
                        let x0 = i as f64 + 0.5;
                        if let Some(&(_, py)) = segment.last() {
                            if py != y {
                                segment.push((x0, py));
                            }
                        } else {
                            segment.push((x0, y));
                        }
                        segment.push((x0, y));
                        segment.push((x0 + 1.0, y));
                    }
                    None => flush(&mut segment)?,
                }
            }
            flush(&mut segment)?;
            chart
                .draw_series(std::iter::once(PathElement::new(vec![(0.0, 0.0)], colour)))
                .map_err(draw_err)?
                .label(p.strategy.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
        }
        if !plans.is_empty() {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(draw_err)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(s)
}

/// A histogram of integer savings (for example label switches saved by the exact planner against
/// one baseline, one value per path).
///
/// # Errors
/// [`Error::InvalidSetting`] if drawing fails.
///
/// # Example
/// ```
/// let svg = ikpath::report::svg::histogram(&[0, 1, 1, 3], "saved switches", "paths").unwrap();
/// assert!(svg.contains("</svg>"));
/// ```
pub fn histogram(values: &[i64], x_desc: &str, y_desc: &str) -> Result<String> {
    let lo = values.iter().copied().min().unwrap_or(0).min(0);
    let hi = values.iter().copied().max().unwrap_or(0).max(1);
    let mut counts = vec![0u32; (hi - lo + 1) as usize];
    for v in values {
        counts[(v - lo) as usize] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1).max(1);
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (640, 360)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d((lo as f64 - 0.5)..(hi as f64 + 0.5), 0u32..(top + top / 10 + 1))
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(((hi - lo + 1) as usize).min(12))
            .x_label_formatter(&|x| format!("{x:.0}"))
            .x_desc(x_desc)
            .y_desc(y_desc)
            .draw()
            .map_err(draw_err)?;
        chart
            .draw_series(counts.iter().enumerate().filter(|(_, c)| **c > 0).map(|(k, c)| {
                let x = (lo + k as i64) as f64;
                Rectangle::new([(x - 0.4, 0), (x + 0.4, *c)], PALETTE[0].filled())
            }))
            .map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(s)
}

/// Joint trajectories: six stacked panels (q1..q6 in degrees against time in seconds), each with
/// the planned joint values (`before`, drawn as points: the jumps at switches are visible) and the
/// smoothed trajectory (`after`, a line), with the switch times marked.
///
/// # Errors
/// [`Error::InvalidSetting`] if drawing fails or the inputs are empty.
///
/// # Example
/// ```
/// let before = vec![(0.0, [0.0; 6]), (1.0, [0.1; 6])];
/// let svg = ikpath::report::svg::joint_plot(&before, &before, &[0.5], "demo").unwrap();
/// assert!(svg.starts_with("<svg"));
/// ```
pub fn joint_plot(
    before: &[(f64, [f64; 6])],
    after: &[(f64, [f64; 6])],
    switch_times: &[f64],
    title: &str,
) -> Result<String> {
    if before.is_empty() && after.is_empty() {
        return Err(Error::InvalidSetting {
            field: "figure".into(),
            value: title.into(),
            reason: "no samples to draw".into(),
        });
    }
    let t_max = before.iter().chain(after).map(|s| s.0).fold(0.0f64, f64::max).max(1e-6);
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (900, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, body) = root.split_vertically(30);
        top.titled(title, ("sans-serif", 18)).map_err(draw_err)?;
        let panels = body.split_evenly((6, 1));
        for (j, area) in panels.iter().enumerate() {
            let vals = before.iter().chain(after).map(|s| s.1[j].to_degrees());
            let (mut lo, mut hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
            if hi - lo < 1.0 {
                lo -= 0.5;
                hi += 0.5;
            }
            let pad = 0.05 * (hi - lo);
            let mut chart = ChartBuilder::on(area)
                .margin(4)
                .x_label_area_size(if j == 5 { 30 } else { 14 })
                .y_label_area_size(55)
                .build_cartesian_2d(0.0..t_max, (lo - pad)..(hi + pad))
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .y_desc(format!("q{} (deg)", j + 1))
                .x_desc(if j == 5 { "time (s)" } else { "" })
                .y_labels(4)
                .draw()
                .map_err(draw_err)?;
            for &t in switch_times {
                chart
                    .draw_series(LineSeries::new(
                        vec![(t, lo - pad), (t, hi + pad)],
                        RGBColor(150, 150, 150).stroke_width(1),
                    ))
                    .map_err(draw_err)?;
            }
            chart
                .draw_series(
                    after
                        .iter()
                        .map(|s| (s.0, s.1[j].to_degrees()))
                        .collect::<Vec<_>>()
                        .windows(2)
                        .map(|w| PathElement::new(vec![w[0], w[1]], PALETTE[0].stroke_width(2))),
                )
                .map_err(draw_err)?;
            chart
                .draw_series(
                    before
                        .iter()
                        .map(|s| Circle::new((s.0, s.1[j].to_degrees()), 2, PALETTE[1].filled())),
                )
                .map_err(draw_err)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(s)
}
