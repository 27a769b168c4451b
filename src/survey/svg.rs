//! SVG pictures of a survey result (in the spirit of the paper's Figures 6 and 7): per limit set and
//! branch, the grid points where the branch is available, projected on the xy, xz and yz planes.
//!
//! A projected cell is drawn when at least one point along the projection axis is available; its
//! shade is the fraction of those points (darker = more), and a colour bar under the panels gives the
//! scale. The bytes depend only on the result.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::bits::bit;
use super::result::SurveyResult;
use crate::error::{Error, Result};
use crate::kinematics::Branch;

/// Writes one SVG per (limit set, branch) into `dir` (created if missing), each atomically
/// ([`crate::fsio::write_file`]), named
/// `<kind>-<set>-<label>.svg` (for example `full-survey-1.svg`), and returns their paths in the order
/// written (sets `none, survey, table1`, then branches `1..4, 1f..4f`).
///
/// # Errors
/// [`Error::Io`] naming the directory or file if it cannot be created or written.
///
/// # Example
/// ```
/// use ikpath::survey::{survey_position, write_svgs, Axis, SurveySettings};
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
/// s.limit_sets = vec![ikpath::robot::LimitSet::None];
/// let r = survey_position(&ikpath::robot::Robot::akb_irv1(), &s).unwrap();
/// let dir = std::env::temp_dir().join("ikpath-doc-svg");
/// let files = write_svgs(&r, &dir).unwrap();
/// assert_eq!(files.len(), 8);
/// ```
pub fn write_svgs(result: &SurveyResult, dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|cause| Error::Io {
        path: dir.display().to_string(),
        cause,
    })?;
    let mut out = Vec::new();
    for set in result.settings.sets_in_order() {
        for b in Branch::ALL {
            let path = dir.join(format!("{}-{}-{}.svg", result.kind.name(), set.name(), b.label()));
            let text = render(
                result,
                bit(set, b),
                &format!(
                    "{} survey, branch {} ({}), limits {}: {} points",
                    result.kind.name(),
                    b.label(),
                    b.describe(),
                    set.name(),
                    result.set_counts(set).and_then(|c| c.branches.get(b)).unwrap_or(0)
                ),
            );
            crate::fsio::write_file(&path, text.as_bytes())?;
            out.push(path);
        }
    }
    Ok(out)
}

const PANEL: u32 = 340;
/// Height of the colour bar strip under the panels, pixels.
const BAR: u32 = 44;

/// The cell colour of a fraction `f` in `(0, 1]` of the points along the projection axis.
fn shade(f: f64) -> RGBColor {
    let shade = 0.25 + 0.75 * f;
    let level = (255.0 * (1.0 - shade)).round() as u8;
    RGBColor(level, level, 255)
}

/// The fractions the colour bar shows.
const BAR_STEPS: [f64; 5] = [0.2, 0.4, 0.6, 0.8, 1.0];

fn render(result: &SurveyResult, mask: u32, title: &str) -> String {
    let s = &result.settings;
    let n = [s.x.samples, s.y.samples, s.z.samples];
    let axes = [s.x, s.y, s.z];
    // Projections: (horizontal axis, vertical axis, summed axis).
    let planes = [(0usize, 1usize, 2usize, "xy"), (0, 2, 1, "xz"), (1, 2, 0, "yz")];
    let mut grids: Vec<Vec<u32>> = planes.iter().map(|(h, v, _, _)| vec![0; n[*h] * n[*v]]).collect();
    for p in &result.points {
        if p.bits & mask == 0 {
            continue;
        }
        let g = s.grid_index(p.index);
        for (k, (h, v, _, _)) in planes.iter().enumerate() {
            grids[k][g[*h] + n[*h] * g[*v]] += 1;
        }
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (3 * PANEL, PANEL + 30 + BAR)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let _ = root.draw(&Text::new(title.to_string(), (10, 8), ("sans-serif", 16).into_font()));
        let bar_top = (PANEL + 30) as i32 + 6;
        let _ = root.draw(&Text::new(
            "colour: share of the grid points along the projection axis where the branch is available (white: none)"
                .to_string(),
            (10, bar_top),
            ("sans-serif", 12).into_font(),
        ));
        for (k, f) in BAR_STEPS.iter().enumerate() {
            let x = 10 + 70 * k as i32;
            let _ = root.draw(&Rectangle::new(
                [(x, bar_top + 18), (x + 22, bar_top + 34)],
                shade(*f).filled(),
            ));
            let _ = root.draw(&Rectangle::new(
                [(x, bar_top + 18), (x + 22, bar_top + 34)],
                BLACK.stroke_width(1),
            ));
            let _ = root.draw(&Text::new(
                format!("{:.0}%", 100.0 * f),
                (x + 27, bar_top + 20),
                ("sans-serif", 12).into_font(),
            ));
        }
        let body = root.margin(30, BAR, 0, 0);
        let panels = body.split_evenly((1, 3));
        for (k, ((h, v, depth, name), area)) in planes.iter().zip(panels.iter()).enumerate() {
            let (ah, av) = (axes[*h], axes[*v]);
            let half = |a: super::Axis| {
                if a.samples > 1 {
                    0.5 * (a.max - a.min) / (a.samples - 1) as f64
                } else {
                    0.05
                }
            };
            let (dh, dv) = (half(ah), half(av));
            let names = ["x (m)", "y (m)", "z (m)"];
            let chart = ChartBuilder::on(area)
                .caption(format!("{name} projection"), ("sans-serif", 14))
                .margin(6)
                .x_label_area_size(28)
                .y_label_area_size(36)
                .build_cartesian_2d((ah.min - dh)..(ah.max + dh), (av.min - dv)..(av.max + dv));
            let Ok(mut chart) = chart else { continue };
            let _ = chart
                .configure_mesh()
                .disable_mesh()
                .x_desc(names[*h])
                .y_desc(names[*v])
                .x_labels(5)
                .y_labels(5)
                .x_label_formatter(&|v| format!("{v:.1}"))
                .y_label_formatter(&|v| format!("{v:.1}"))
                .draw();
            let depth_n = n[*depth] as f64;
            let cells = grids[k].iter().enumerate().filter(|(_, c)| **c > 0).map(|(i, c)| {
                let (ih, iv) = (i % n[*h], i / n[*h]);
                let (x, y) = (ah.value(ih), av.value(iv));
                Rectangle::new(
                    [(x - dh, y - dv), (x + dh, y + dv)],
                    shade(*c as f64 / depth_n).filled(),
                )
            });
            let _ = chart.draw_series(cells);
        }
        let _ = root.present();
    }
    svg
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::LimitSet;
    use crate::survey::{survey_position, Axis, SurveySettings};

    #[test]
    fn projections_draw_every_available_column_and_a_colour_bar() {
        let mut s = SurveySettings::default();
        (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
        s.limit_sets = vec![LimitSet::None];
        let r = survey_position(&crate::robot::Robot::akb_irv1(), &s).unwrap();
        let b = Branch::ALL[0];
        let svg = render(&r, bit(LimitSet::None, b), "demo survey");
        assert!(svg.contains("demo survey"));
        assert!(svg.contains("colour: share of the grid points"));
        for f in BAR_STEPS {
            assert!(svg.contains(&format!("{:.0}%", 100.0 * f)));
        }
        // one cell per (projection, column with an available point), plus the five swatches
        let mut cells = 0;
        for (h, v) in [(0, 1), (0, 2), (1, 2)] {
            let mut seen = std::collections::BTreeSet::new();
            for p in r.points.iter().filter(|p| p.has(LimitSet::None, b)) {
                let g = s.grid_index(p.index);
                seen.insert((g[h], g[v]));
            }
            assert!(!seen.is_empty());
            cells += seen.len();
        }
        let filled = svg.matches("<rect").count();
        // the background, the swatches (filled and outlined) and the cells
        assert_eq!(filled, 1 + 2 * BAR_STEPS.len() + cells, "{svg}");
    }
}
