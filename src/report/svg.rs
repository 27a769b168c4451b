//! The report's charts, as SVG strings (plotters' SVG backend; deterministic bytes): availability
//! with every plan over it (the paper's Figure 10), joint trajectories of several plans on the same
//! axes with their reconfigurations marked and labelled, histograms, and the summary's grouped bars.
//! Every chart has a title, axis descriptions with units, and a legend naming each series.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::candidates::Availability;
use crate::error::{Error, Result};
use crate::plan::Plan;
use crate::robot::Joints;

/// Series colours (cycled), told apart in print: blue, red, green, purple, orange, cyan.
pub(crate) const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

pub(crate) fn draw_err<E: std::fmt::Debug>(e: E) -> Error {
    Error::invalid_setting("figure", "", format!("drawing failed: {e:?}"))
}

/// The paper's Figure 10 for every strategy: per candidate label a grey band where it is available
/// along the path, and each plan's chosen label drawn over it as a step line (offset a little per
/// strategy so that coinciding plans stay visible), with a legend naming the plans.
pub(crate) fn availability_plot(availability: &Availability, plans: &[Plan], title: &str) -> Result<String> {
    let branches = availability.set().branches();
    let rows = branches.len();
    let n = availability.len();
    let mut s = String::new();
    {
        let height = 140 + 48 * rows as u32;
        let root = SVGBackend::with_string(&mut s, (900, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(34);
        top.titled(title, ("sans-serif", 18)).map_err(draw_err)?;
        // the legend, in a strip above the chart so that it hides no band
        let (legend, body) = rest.split_vertically(22);
        let mut x = 70;
        for (k, p) in plans.iter().enumerate() {
            let colour = PALETTE[k % PALETTE.len()];
            legend
                .draw(&PathElement::new(vec![(x, 10), (x + 24, 10)], colour.stroke_width(2)))
                .map_err(draw_err)?;
            legend
                .draw(&Text::new(
                    p.strategy.clone(),
                    (x + 30, 4),
                    ("sans-serif", 13).into_font(),
                ))
                .map_err(draw_err)?;
            x += 44 + 8 * p.strategy.chars().count() as i32;
        }
        let mut chart = ChartBuilder::on(&body)
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(0.5f64..(n as f64 + 0.5), -0.6f64..(rows as f64 - 0.4))
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_y_mesh()
            .y_labels(rows)
            .y_label_formatter(&|y| {
                let k = y.round();
                if (y - k).abs() < 1e-9 && k >= 0.0 && (k as usize) < rows {
                    format!("label {}", branches[k as usize].label())
                } else {
                    String::new()
                }
            })
            .x_desc("path point (grey: label available)")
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
        }
        root.present().map_err(draw_err)?;
    }
    Ok(s)
}

/// A titled histogram of integer values (for example reconfigurations saved by the exact planner
/// against one baseline, one value per path). `None` when there are no values: an empty histogram
/// is not drawn.
pub(crate) fn histogram(values: &[i64], title: &str, x_desc: &str, y_desc: &str) -> Result<Option<String>> {
    histogram_binned(values, 1.0, title, x_desc, y_desc)
}

/// [`histogram`] of bin indices `values` of bins `width` wide: bin `k` holds the values nearest
/// `k * width`, and the axis is labelled in the values' unit (`k * width`), with as many decimals
/// as `width` needs.
pub(crate) fn histogram_binned(
    values: &[i64],
    width: f64,
    title: &str,
    x_desc: &str,
    y_desc: &str,
) -> Result<Option<String>> {
    if values.is_empty() {
        return Ok(None);
    }
    let lo = values.iter().copied().min().unwrap_or(0).min(0);
    let hi = values.iter().copied().max().unwrap_or(0).max(1);
    let mut counts = vec![0u32; (hi - lo + 1) as usize];
    for v in values {
        counts[(v - lo) as usize] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1).max(1);
    let decimals = (-width.log10()).ceil().max(0.0) as usize;
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (760, 380)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d((lo as f64 - 0.5)..(hi as f64 + 0.5), 0u32..(top + top / 10 + 1))
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(((hi - lo + 1) as usize).min(12))
            .x_label_formatter(&|x| super::table::fixed(x * width, decimals))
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
        for (k, c) in counts.iter().enumerate().filter(|(_, c)| **c > 0) {
            let x = (lo + k as i64) as f64;
            chart
                .draw_series(std::iter::once(Text::new(
                    c.to_string(),
                    (x, *c),
                    TextStyle::from(("sans-serif", 12).into_font()).pos(Pos::new(HPos::Center, VPos::Bottom)),
                )))
                .map_err(draw_err)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(Some(s))
}

/// One plan's smoothed joint trajectory for [`joint_comparison`].
#[derive(Debug, Clone)]
pub(crate) struct JointSeries<'a> {
    /// Legend name (the strategy).
    pub name: String,
    /// Per piece drawn as one line (a covered stretch): (time in seconds, joint vector in radians),
    /// in time order.
    pub segments: &'a [Vec<(f64, Joints)>],
    /// Reconfigurations: (time in seconds, label such as `3→1 @246`).
    pub marks: Vec<(f64, String)>,
    /// Index into [`PALETTE`].
    pub colour: usize,
}

/// Joint trajectories of several plans on the same axes: six stacked panels (q1..q6 in degrees
/// against time in seconds), one line per plan, each plan's reconfigurations as dashed vertical lines
/// in its colour, labelled in the top panel; a legend names the plans.
///
/// # Errors
/// [`Error::InvalidSetting`] if there is no sample to draw.
pub(crate) fn joint_comparison(series: &[JointSeries<'_>], title: &str) -> Result<String> {
    let all = || series.iter().flat_map(|s| s.segments.iter().flatten());
    if all().next().is_none() {
        return Err(Error::invalid_setting("figure", title, "no samples to draw"));
    }
    let t_max = all().map(|s| s.0).fold(0.0f64, f64::max).max(1e-6);
    let marks = label_rows(series, t_max);
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (960, 1030)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(34);
        top.titled(title, ("sans-serif", 18)).map_err(draw_err)?;
        let (legend, body) = rest.split_vertically(26);
        // the legend, above the panels so that it hides no data
        let mut x = 70;
        for s in series {
            let colour = PALETTE[s.colour % PALETTE.len()];
            legend
                .draw(&PathElement::new(vec![(x, 12), (x + 24, 12)], colour.stroke_width(2)))
                .map_err(draw_err)?;
            legend
                .draw(&Text::new(s.name.clone(), (x + 30, 6), ("sans-serif", 13).into_font()))
                .map_err(draw_err)?;
            x += 40 + 9 * s.name.chars().count() as i32;
        }
        let grey = RGBColor(120, 120, 120);
        for k in 0..4 {
            legend
                .draw(&PathElement::new(
                    vec![(x + 7 * k, 12), (x + 7 * k + 4, 12)],
                    grey.stroke_width(1),
                ))
                .map_err(draw_err)?;
        }
        legend
            .draw(&Text::new(
                "reconfiguration (labelled from→to @point in the top panel; grey: the same in every plan)",
                (x + 32, 6),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(draw_err)?;
        let panels = body.split_evenly((6, 1));
        for (j, area) in panels.iter().enumerate() {
            let (mut lo, mut hi) = all()
                .map(|s| s.1[j].to_degrees())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
            if hi - lo < 1.0 {
                lo -= 0.5;
                hi += 0.5;
            }
            let pad = 0.06 * (hi - lo);
            // the top panel keeps room above the data for the reconfiguration labels
            let head = if j == 0 {
                // the label rows take LABEL_TOP + LABEL_ROW per row of the panel's height
                let rows = marks.iter().map(|m| m.row + 1).max().unwrap_or(0) as f64;
                let f = (LABEL_TOP + LABEL_ROW * rows).min(0.6);
                (hi - lo + 2.0 * pad) * f / (1.0 - f)
            } else {
                0.0
            };
            let (y0, y1) = (lo - pad, hi + pad + head);
            let mut chart = ChartBuilder::on(area)
                .margin(4)
                .x_label_area_size(if j == 5 { 32 } else { 14 })
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..t_max, y0..y1)
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .y_desc(format!("q{} (deg)", j + 1))
                .x_desc(if j == 5 { "time (s)" } else { "" })
                .y_labels(4)
                .y_label_formatter(&|v| format!("{v:.0}"))
                .x_label_formatter(&|v| format!("{v:.0}"))
                .draw()
                .map_err(draw_err)?;
            for m in &marks {
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(m.time, y0), (m.time, y1)],
                        4,
                        3,
                        m.colour.mix(0.7).stroke_width(1),
                    ))
                    .map_err(draw_err)?;
            }
            for s in series {
                let colour = PALETTE[s.colour % PALETTE.len()];
                for seg in s.segments {
                    chart
                        .draw_series(LineSeries::new(
                            seg.iter().map(|x| (x.0, x.1[j].to_degrees())),
                            colour.stroke_width(2),
                        ))
                        .map_err(draw_err)?;
                }
            }
            if j == 0 {
                for m in &marks {
                    let y = y1 - (LABEL_TOP + LABEL_ROW * m.row as f64) * (y1 - y0);
                    // labels near the right edge end at their mark instead of running out of the figure
                    let h = if ends_at_mark(m, t_max) {
                        HPos::Right
                    } else {
                        HPos::Left
                    };
                    chart
                        .draw_series(std::iter::once(Text::new(
                            m.label.clone(),
                            (m.time, y),
                            ("sans-serif", 11)
                                .into_font()
                                .color(&m.colour)
                                .pos(Pos::new(h, VPos::Top)),
                        )))
                        .map_err(draw_err)?;
                }
            }
        }
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

/// Room above the first label row of [`joint_comparison`]'s top panel, and the height of a label
/// row, as fractions of the panel's height.
const LABEL_TOP: f64 = 0.03;
const LABEL_ROW: f64 = 0.09;
/// At most this many label rows; more labels than fit share the emptiest row.
const LABEL_ROWS: usize = 5;

/// A reconfiguration mark of [`joint_comparison`]: where, what, in which colour, on which label row.
struct Mark {
    time: f64,
    label: String,
    colour: RGBColor,
    row: usize,
}

/// The marks of every series, those that every series shares (same label, same time within 0.5 % of
/// the time axis) merged into one grey mark, sorted by time, each label on the first of [`LABEL_ROWS`] rows
/// where it does not run into the previous label.
fn label_rows(series: &[JointSeries<'_>], t_max: f64) -> Vec<Mark> {
    let near = |a: f64, b: f64| (a - b).abs() <= 0.005 * t_max;
    let mut marks: Vec<Mark> = Vec::new();
    for (k, s) in series.iter().enumerate() {
        for (t, label) in &s.marks {
            let shared = series.len() > 1
                && series
                    .iter()
                    .all(|o| o.marks.iter().any(|(u, l)| l == label && near(*t, *u)));
            if shared && k > 0 {
                continue;
            }
            marks.push(Mark {
                time: *t,
                label: label.clone(),
                colour: if shared {
                    RGBColor(90, 90, 90)
                } else {
                    PALETTE[s.colour % PALETTE.len()]
                },
                row: 0,
            });
        }
    }
    marks.sort_by(|a, b| a.time.total_cmp(&b.time).then_with(|| a.label.cmp(&b.label)));
    let mut ends = [f64::NEG_INFINITY; LABEL_ROWS];
    for m in &mut marks {
        let (start, end) = label_span(m, t_max);
        let row = (0..LABEL_ROWS).find(|r| ends[*r] < start).unwrap_or_else(|| {
            (0..LABEL_ROWS)
                .min_by(|a, b| ends[*a].total_cmp(&ends[*b]))
                .unwrap_or(0)
        });
        m.row = row;
        ends[row] = end;
    }
    marks
}

/// The length of a mark's label on the time axis (estimated from its length at 11 px in the 960 px
/// wide figure).
fn label_width(m: &Mark, t_max: f64) -> f64 {
    0.0105 * t_max * m.label.chars().count() as f64
}

/// Whether a mark's label ends at the mark (it would run out of the figure if it started there).
fn ends_at_mark(m: &Mark, t_max: f64) -> bool {
    m.time + label_width(m, t_max) > t_max
}

/// The stretch of the time axis a mark's label covers.
fn label_span(m: &Mark, t_max: f64) -> (f64, f64) {
    let w = label_width(m, t_max);
    if ends_at_mark(m, t_max) {
        (m.time - w, m.time)
    } else {
        (m.time, m.time + w)
    }
}

/// One panel of [`grouped_bars`]: per group, per series, a value (or none).
#[derive(Debug, Clone)]
pub(crate) struct BarPanel {
    /// The y axis description, with its unit.
    pub y_desc: String,
    /// `values[group][series]`.
    pub values: Vec<Vec<Option<f64>>>,
    /// Decimals of the value written above each bar.
    pub decimals: usize,
}

/// Grouped bars: one panel per [`BarPanel`] stacked vertically, the groups along x (named below),
/// one bar per series in each group with its value written above it ("n/a" where a series has no
/// value), and a legend naming the series.
pub(crate) fn grouped_bars(title: &str, groups: &[String], series: &[String], panels: &[BarPanel]) -> Result<String> {
    let mut out = String::new();
    {
        let height = 60 + 300 * panels.len() as u32;
        let root = SVGBackend::with_string(&mut out, (960, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, body) = root.split_vertically(34);
        top.titled(title, ("sans-serif", 18)).map_err(draw_err)?;
        let areas = body.split_evenly((panels.len().max(1), 1));
        let width = 0.8 / series.len().max(1) as f64;
        for (p, (panel, area)) in panels.iter().zip(areas.iter()).enumerate() {
            let top_value = panel.values.iter().flatten().flatten().copied().fold(0.0f64, f64::max);
            let y1 = if top_value > 0.0 { top_value * 1.3 } else { 1.0 };
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..groups.len() as f64, 0.0..y1)
                .map_err(draw_err)?;
            let names = groups.to_vec();
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(groups.len() * 2 + 1)
                .x_label_formatter(&move |x| {
                    let k = (x - 0.5).round();
                    if (x - 0.5 - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < names.len() {
                        names[k as usize].clone()
                    } else {
                        String::new()
                    }
                })
                .y_desc(panel.y_desc.clone())
                .y_label_formatter(&|v| super::table::fixed(*v, panel.decimals.min(1)))
                .draw()
                .map_err(draw_err)?;
            for (k, name) in series.iter().enumerate() {
                let colour = PALETTE[k % PALETTE.len()];
                let bars = panel.values.iter().enumerate().filter_map(|(g, row)| {
                    row.get(k).copied().flatten().map(|v| {
                        let x = g as f64 + 0.1 + k as f64 * width;
                        Rectangle::new([(x, 0.0), (x + width * 0.9, v)], colour.filled())
                    })
                });
                let drawn = chart.draw_series(bars).map_err(draw_err)?;
                if p == 0 {
                    drawn
                        .label(name.clone())
                        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled()));
                }
                for (g, row) in panel.values.iter().enumerate() {
                    let x = g as f64 + 0.1 + (k as f64 + 0.45) * width;
                    let (text, y) = match row.get(k).copied().flatten() {
                        Some(v) => (super::table::fixed(v, panel.decimals), v),
                        None => ("n/a".to_string(), 0.0),
                    };
                    chart
                        .draw_series(std::iter::once(Text::new(
                            text,
                            (x, y),
                            TextStyle::from(("sans-serif", 11).into_font()).pos(Pos::new(HPos::Center, VPos::Bottom)),
                        )))
                        .map_err(draw_err)?;
                }
            }
            if p == 0 {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperLeft)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()
                    .map_err(draw_err)?;
            }
        }
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

/// The `points` attribute of every `<polyline>` in an SVG, each as its list of (x, y) pixels.
#[cfg(test)]
pub(crate) fn polylines(svg: &str) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for part in svg.split("<polyline").skip(1) {
        let Some(start) = part.find("points=\"") else { continue };
        let rest = &part[start + 8..];
        let end = rest.find('"').unwrap_or(rest.len());
        let pts = rest[..end]
            .split_whitespace()
            .filter_map(|p| {
                let (x, y) = p.split_once(',')?;
                Some((x.parse().ok()?, y.parse().ok()?))
            })
            .collect();
        out.push(pts);
    }
    out
}

/// The text content of every `<text>` element of an SVG.
#[cfg(test)]
pub(crate) fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::candidates::{Candidate, CandidateSet};
    use crate::kinematics::Branch;
    use crate::plan::PlanSettings;

    #[test]
    fn availability_plot_draws_every_run_and_plan() {
        let c = |k: usize| Candidate {
            branch: Branch::PAPER[k],
            q: None,
            tool_angle: 0.0,
        };
        let points = vec![vec![c(0)], vec![c(0), c(1)], vec![c(1)], vec![], vec![c(1)]];
        let a = Availability::new(CandidateSet::Paper4, points).unwrap();
        let choice = vec![Some(0), Some(1), Some(0), None, Some(0)];
        let plan = Plan::from_choice("demo-plan", &a, &PlanSettings::default(), choice).unwrap();
        let svg = availability_plot(&a, &[plan], "availability demo").unwrap();
        let t = texts(&svg);
        assert!(t.contains(&"availability demo".to_string()));
        assert!(t.contains(&"demo-plan".to_string()), "legend: {t:?}");
        assert!(t.contains(&"label 1".to_string()) && t.contains(&"label 4".to_string()));
        // one grey band per run: label 1 on 1-2, label 2 on 2-3 and 5-5
        assert_eq!(svg.matches("fill=\"#C8C8C8\"").count(), 3, "{svg}");
        // the plan: two covered stretches (points 1-3, switching from label 1 to 2 at point 2; point 5)
        let lines = polylines(&svg);
        let stretches: Vec<&Vec<(f64, f64)>> = lines.iter().filter(|l| l.len() >= 3).collect();
        assert_eq!(stretches.len(), 2, "{lines:?}");
        let levels = |l: &Vec<(f64, f64)>| {
            let mut y: Vec<i64> = l.iter().map(|p| p.1 as i64).collect();
            y.dedup();
            y.len()
        };
        assert_eq!((levels(stretches[0]), levels(stretches[1])), (2, 1));
        assert_eq!(
            stretches[0].last().unwrap().1,
            stretches[1][0].1,
            "both stretches end on label 2"
        );
    }

    #[test]
    fn histogram_is_titled_counts_its_values_and_skips_empty() {
        assert!(histogram(&[], "nothing", "x", "y").unwrap().is_none());
        let svg = histogram(&[0, 2, 2, 2, 5], "saved by exact", "reconfigurations saved", "paths")
            .unwrap()
            .unwrap();
        let t = texts(&svg);
        for want in ["saved by exact", "reconfigurations saved", "paths", "3", "1"] {
            assert!(t.iter().any(|x| x == want), "{want} missing from {t:?}");
        }
        // three bars (values 0, 2, 5): three filled rectangles in the bar colour
        assert_eq!(svg.matches("fill=\"#1F77B4\"").count(), 3);
    }

    #[test]
    fn joint_comparison_draws_each_plan_on_the_same_axes_with_labelled_marks() {
        let a = vec![(0..50)
            .map(|k| (k as f64 * 0.1, [k as f64 * 0.01; 6]))
            .collect::<Vec<(f64, Joints)>>()];
        let b = vec![
            (0..80)
                .map(|k| (k as f64 * 0.1, [0.5 - k as f64 * 0.01; 6]))
                .collect::<Vec<(f64, Joints)>>(),
            (0..30).map(|k| (9.0 + k as f64 * 0.1, [0.1; 6])).collect(),
        ];
        let series = [
            JointSeries {
                name: "paper".into(),
                segments: &a,
                marks: vec![(2.0, "3→1 @60".into()), (4.0, "1→3 @940".into())],
                colour: 0,
            },
            JointSeries {
                name: "exact".into(),
                segments: &b,
                marks: vec![
                    (2.0, "3→1 @60".into()),
                    (3.0, "3→1 @246".into()),
                    (6.5, "1 jump @700".into()),
                ],
                colour: 1,
            },
        ];
        let svg = joint_comparison(&series, "joints demo").unwrap();
        let t = texts(&svg);
        for want in [
            "joints demo",
            "paper",
            "exact",
            "1→3 @940",
            "3→1 @246",
            "1 jump @700",
            "q6 (deg)",
            "time (s)",
        ] {
            assert!(t.iter().any(|x| x == want), "{want} missing from {t:?}");
        }
        // a mark both plans make is labelled once
        assert_eq!(t.iter().filter(|x| *x == "3→1 @60").count(), 1, "{t:?}");
        // each plan drawn in all six panels with all its samples
        let lines = polylines(&svg);
        assert_eq!(lines.iter().filter(|l| l.len() == 50).count(), 6);
        assert_eq!(lines.iter().filter(|l| l.len() == 80).count(), 6);
        assert_eq!(
            lines.iter().filter(|l| l.len() == 30).count(),
            6,
            "a second stretch is its own line"
        );
        // same axes: in every panel both lines start at the same x pixel (t = 0)
        let starts: Vec<f64> = lines
            .iter()
            .filter(|l| l.len() == 50 || l.len() == 80)
            .map(|l| l[0].0)
            .collect();
        assert!(starts.windows(2).all(|w| w[0] == w[1]), "{starts:?}");
        assert!(joint_comparison(&[], "empty").is_err());
    }

    #[test]
    fn mark_labels_stay_apart_and_inside_the_time_axis() {
        let none: Vec<Vec<(f64, Joints)>> = Vec::new();
        let times = [1.0, 3.0, 43.0, 46.0, 47.0, 48.5, 50.0];
        let series = [JointSeries {
            name: "a".into(),
            segments: &none,
            marks: times
                .iter()
                .map(|t| (*t, format!("1 jump @{}", (t * 20.0) as usize)))
                .collect(),
            colour: 0,
        }];
        let marks = label_rows(&series, 50.0);
        assert_eq!(marks.len(), times.len());
        for m in &marks {
            let (a, b) = label_span(m, 50.0);
            assert!(a >= 0.0 && b <= 50.0 + 1e-9, "{} runs out: {a}..{b}", m.label);
        }
        // five labels crowd the last seventh: each on a row of its own, none overlapping within a row
        for (i, m) in marks.iter().enumerate() {
            for n in &marks[i + 1..] {
                if m.row == n.row {
                    let (a, b) = (label_span(m, 50.0), label_span(n, 50.0));
                    assert!(
                        a.1 < b.0 || b.1 < a.0,
                        "{} and {} overlap on row {}",
                        m.label,
                        n.label,
                        m.row
                    );
                }
            }
        }
    }

    #[test]
    fn grouped_bars_write_every_value_and_series() {
        let panels = [
            BarPanel {
                y_desc: "reconfigurations".into(),
                values: vec![vec![Some(7.0), Some(5.0)], vec![Some(1.0), None]],
                decimals: 0,
            },
            BarPanel {
                y_desc: "added time (s)".into(),
                values: vec![vec![Some(10.87), Some(8.52)], vec![Some(0.97), Some(0.97)]],
                decimals: 2,
            },
        ];
        let groups = ["Experiment 4".to_string(), "Experiment 1".to_string()];
        let series = ["paper".to_string(), "exact".to_string()];
        let svg = grouped_bars("headline", &groups, &series, &panels).unwrap();
        let t = texts(&svg);
        for want in [
            "headline",
            "Experiment 4",
            "Experiment 1",
            "paper",
            "exact",
            "7",
            "5",
            "1",
            "n/a",
            "10.87",
            "8.52",
            "0.97",
            "reconfigurations",
            "added time (s)",
        ] {
            assert!(t.iter().any(|x| x == want), "{want} missing from {t:?}");
        }
        // seven bars in all, plus two legend swatches
        let bars = svg.matches("fill=\"#1F77B4\"").count() + svg.matches("fill=\"#D62728\"").count();
        assert_eq!(bars, 7 + 2);
    }
}
