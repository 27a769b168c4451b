//! SVG pictures of a survey result (in the spirit of the paper's Figures 6 and 7): per limit set and
//! branch, the grid points where the branch is available, projected on the xy, xz and yz planes.
//!
//! A projected cell is drawn when at least one point along the projection axis is available; its
//! shade is the fraction of those points (darker = more). The bytes depend only on the result.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::bit;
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
/// let r = survey_position(&ikpath::Robot::akb_irv1(), &s).unwrap();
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
        let root = SVGBackend::with_string(&mut svg, (3 * PANEL, PANEL + 30)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let _ = root.draw(&Text::new(title.to_string(), (10, 8), ("sans-serif", 16).into_font()));
        let body = root.margin(30, 0, 0, 0);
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
                let shade = 0.25 + 0.75 * (*c as f64 / depth_n);
                let level = (255.0 * (1.0 - shade)).round() as u8;
                Rectangle::new(
                    [(x - dh, y - dv), (x + dh, y + dv)],
                    RGBColor(level, level, 255).filled(),
                )
            });
            let _ = chart.draw_series(cells);
        }
        let _ = root.present();
    }
    svg
}
