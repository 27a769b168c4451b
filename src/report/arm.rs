//! The arm drawn as a stick figure before and after each reconfiguration, in three orthographic
//! views (the paper's Fig. 11 shows its configurations this way), so that a reader sees what a
//! reconfiguration does: which joints swing, whether the elbow or the shoulder changes side, how far
//! the tool leaves the path.
//!
//! The skeleton is the chain of the OPW model's points (base, column, joint 2 and 3 axes, the
//! elbow's corner, the wrist centre, the tool point), from forward kinematics
//! ([`crate::kinematics::fk_frames`]). Views: top (x right, y up), front (x right, z up), side (y
//! right, z up), base frame, axes in metres at one scale for the three views of a row (a metre is as
//! long in each view). Drawn with plotters' SVG backend (deterministic bytes).

use plotters::prelude::*;

use super::svg::{draw_err, PALETTE};
use super::table::fixed;
use crate::error::Result;
use crate::kinematics::fk_frames;
use crate::robot::{Joints, Robot};

/// One reconfiguration to draw: the joint vectors on both sides and what to call them.
#[derive(Debug, Clone)]
pub(crate) struct ArmRow {
    /// The row's heading (for example `point 501: 1 → 3f (label switch)`).
    pub title: String,
    /// Joint vector before (at point `at - 1`), radians.
    pub before: Joints,
    /// Joint vector after (at point `at`), radians.
    pub after: Joints,
    /// Legend text of the pose before.
    pub before_label: String,
    /// Legend text of the pose after.
    pub after_label: String,
}

/// Width of one view, pixels.
const PANEL_W: u32 = 320;
/// Height of one view, pixels.
const PANEL_H: u32 = 320;
/// Height of a row's heading (title and legend), pixels.
const ROW_HEAD: u32 = 46;
/// Height of the figure's title, pixels.
const TITLE: u32 = 36;
/// Space for the axis labels and descriptions of a view, pixels (bottom, left).
const X_LABELS: u32 = 34;
const Y_LABELS: u32 = 46;
/// Margin around a view, pixels.
const MARGIN: u32 = 8;
/// Height of a view's caption, pixels.
const CAPTION: u32 = 18;
const PATH: RGBColor = RGBColor(170, 170, 170);

/// The three views: name, the two base-frame axes drawn (horizontal, vertical) and their names.
const VIEWS: [(&str, usize, usize); 3] = [
    ("top view (x, y)", 0, 1),
    ("front view (x, z)", 0, 2),
    ("side view (y, z)", 1, 2),
];
const AXIS: [&str; 3] = ["x (m)", "y (m)", "z (m)"];

/// At most this many points of the tool path are drawn per view (a grey reference line: every
/// k-th point, the last one included).
const MAX_PATH_POINTS: usize = 250;

/// Every k-th point of `path` and its last, at most `cap` points (all of them when fewer).
pub(crate) fn thin(path: &[[f64; 3]], cap: usize) -> Vec<[f64; 3]> {
    if path.len() <= cap || cap < 2 {
        return path.to_vec();
    }
    let step = path.len().div_ceil(cap - 1);
    let mut out: Vec<[f64; 3]> = path.iter().step_by(step).copied().collect();
    if let Some(last) = path.last() {
        if out.last() != Some(last) {
            out.push(*last);
        }
    }
    out
}

/// The skeleton points of the arm at `q`, base frame, metres: the base origin, the top of the
/// column (`c1` up the base's z axis), joint 2's axis point `A`, joint 3's `B`, the elbow's corner
/// (`a2` along the forearm frame's x from `B`), the wrist centre `C`, the tool point; a point equal
/// to the one before it is left out.
pub(crate) fn skeleton(robot: &Robot, q: &Joints) -> Result<Vec<[f64; 3]>> {
    let f = fk_frames(robot, q)?;
    let p = robot.opw();
    let z = nalgebra::Vector3::z();
    let column = f[0].position + f[0].rotation * (p.c1 * z);
    let corner = f[3].position - f[3].rotation * (p.c3 * z);
    let mut pts: Vec<[f64; 3]> = Vec::new();
    for v in [
        f[0].position,
        column,
        f[1].position,
        f[2].position,
        corner,
        f[3].position,
        f[6].position,
    ] {
        let v = [v.x, v.y, v.z];
        let same = pts
            .last()
            .is_some_and(|l| (0..3).all(|k| (l[k] - v[k]).abs() <= crate::tol::STRUCTURE));
        if !same {
            pts.push(v);
        }
    }
    Ok(pts)
}

/// The axis ranges of one row's three views, metres: every point inside, the data centred, and one
/// scale (pixels per metre) for all three plotting areas of `w` x `h` pixels.
pub(crate) fn ranges(clouds: &[&[[f64; 3]]], w: f64, h: f64) -> [(std::ops::Range<f64>, std::ops::Range<f64>); 3] {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in clouds.iter().flat_map(|c| c.iter()) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // 8 % room on each side, at least 5 cm of span
    let span = |k: usize| (hi[k] - lo[k]).max(0.05) * 1.16;
    let scale = VIEWS
        .iter()
        .map(|(_, a, b)| (w / span(*a)).min(h / span(*b)))
        .fold(f64::INFINITY, f64::min);
    let centred = |k: usize, pixels: f64| {
        let mid = 0.5 * (lo[k] + hi[k]);
        let half = 0.5 * pixels / scale;
        (mid - half)..(mid + half)
    };
    VIEWS.map(|(_, a, b)| (centred(a, w), centred(b, h)))
}

/// The figure: a title, then one row per reconfiguration with the three views (axes in metres), the
/// tool path in grey, the arm before in blue and after in red (joints as dots, the tool point as a
/// ring), and the row's legend.
///
/// # Errors
/// [`crate::Error::NonFinite`] if a joint vector holds a non-finite value;
/// [`crate::Error::InvalidSetting`] if drawing fails.
pub(crate) fn arm_figure(robot: &Robot, path: &[[f64; 3]], rows: &[ArmRow], title: &str) -> Result<String> {
    let (before_c, after_c) = (PALETTE[0], PALETTE[1]);
    let width = 3 * PANEL_W;
    let height = TITLE + rows.len() as u32 * (ROW_HEAD + PANEL_H);
    let skeletons = rows
        .iter()
        .map(|r| Ok((skeleton(robot, &r.before)?, skeleton(robot, &r.after)?)))
        .collect::<Result<Vec<_>>>()?;
    let path = &thin(path, MAX_PATH_POINTS)[..];
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, body) = root.split_vertically(TITLE);
        top.titled(title, ("sans-serif", 18)).map_err(draw_err)?;
        let plot_w = f64::from(PANEL_W - 2 * MARGIN - Y_LABELS);
        let plot_h = f64::from(PANEL_H - 2 * MARGIN - X_LABELS - CAPTION);
        for ((row, (before, after)), area) in rows.iter().zip(&skeletons).zip(body.split_evenly((rows.len(), 1))) {
            let (head, views) = area.split_vertically(ROW_HEAD);
            head.draw(&Text::new(
                row.title.clone(),
                (8, 6),
                ("sans-serif", 14).into_font().style(FontStyle::Bold),
            ))
            .map_err(draw_err)?;
            let mut x = 8;
            for (text, colour, width) in [
                (&row.before_label, before_c, 3),
                (&row.after_label, after_c, 3),
                (&"tool path".to_string(), PATH, 1),
            ] {
                head.draw(&PathElement::new(
                    vec![(x, 32), (x + 22, 32)],
                    colour.stroke_width(width),
                ))
                .map_err(draw_err)?;
                head.draw(&Text::new(text.clone(), (x + 28, 25), ("sans-serif", 12).into_font()))
                    .map_err(draw_err)?;
                x += 50 + 7 * text.chars().count() as i32;
            }
            let axes = ranges(&[before, after, path], plot_w, plot_h);
            for (v, panel) in views.split_evenly((1, 3)).iter().enumerate() {
                let (name, a, b) = VIEWS[v];
                let mut chart = ChartBuilder::on(panel)
                    .caption(name, ("sans-serif", 12))
                    .margin(MARGIN)
                    .x_label_area_size(X_LABELS)
                    .y_label_area_size(Y_LABELS)
                    .build_cartesian_2d(axes[v].0.clone(), axes[v].1.clone())
                    .map_err(draw_err)?;
                chart
                    .configure_mesh()
                    .x_desc(AXIS[a])
                    .y_desc(AXIS[b])
                    .x_labels(5)
                    .y_labels(5)
                    .x_label_formatter(&|x| fixed(*x, 1))
                    .y_label_formatter(&|y| fixed(*y, 1))
                    .label_style(("sans-serif", 10))
                    .light_line_style(WHITE)
                    .draw()
                    .map_err(draw_err)?;
                let project = |p: &[f64; 3]| (p[a], p[b]);
                if path.len() >= 2 {
                    chart
                        .draw_series(LineSeries::new(path.iter().map(project), PATH.stroke_width(1)))
                        .map_err(draw_err)?;
                }
                for (pts, colour) in [(before, before_c), (after, after_c)] {
                    chart
                        .draw_series(LineSeries::new(
                            pts.iter().map(project),
                            colour.mix(0.85).stroke_width(3),
                        ))
                        .map_err(draw_err)?;
                    chart
                        .draw_series(
                            pts[..pts.len() - 1]
                                .iter()
                                .map(|p| Circle::new(project(p), 3, colour.filled())),
                        )
                        .map_err(draw_err)?;
                    if let Some(tool) = pts.last() {
                        chart
                            .draw_series(std::iter::once(Circle::new(project(tool), 5, colour.stroke_width(2))))
                            .map_err(draw_err)?;
                    }
                }
            }
        }
        root.present().map_err(draw_err)?;
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::super::svg::{polylines, texts};
    use super::*;
    use crate::kinematics::fk;

    #[test]
    fn skeleton_ends_at_the_tool_point() {
        let r = Robot::akb_irv1();
        let q = [0.3, 0.9, -0.4, 0.5, 0.7, -0.2];
        let pts = skeleton(&r, &q).unwrap();
        let tool = fk(&r, &q).unwrap().position;
        let end = pts.last().unwrap();
        assert!((end[0] - tool.x).abs() < 1e-12 && (end[1] - tool.y).abs() < 1e-12 && (end[2] - tool.z).abs() < 1e-12);
        assert_eq!(pts[0], [0.0; 3]);
        // base, up the column, out to joint 2, up the arm to joint 3, the elbow offset, the forearm, the tool
        assert_eq!(pts.len(), 7);
        assert!((pts[1][2] - 0.370).abs() < 1e-12);
    }

    #[test]
    fn thinning_keeps_the_ends_and_the_cap() {
        let path: Vec<[f64; 3]> = (0..1000).map(|k| [k as f64, 0.0, 0.0]).collect();
        let t = thin(&path, 250);
        assert!(t.len() <= 250, "{}", t.len());
        assert_eq!((t[0], *t.last().unwrap()), (path[0], path[999]));
        assert!(t.windows(2).all(|w| w[1][0] - w[0][0] <= 5.0), "even steps");
        assert_eq!(thin(&path[..10], 250), path[..10].to_vec());
    }

    #[test]
    fn ranges_hold_every_point_at_one_scale() {
        let a: Vec<[f64; 3]> = vec![[0.0, 0.0, 0.0], [0.5, -0.2, 1.1], [0.9, 0.3, 0.4]];
        let r = ranges(&[&a], 250.0, 200.0);
        let mut scales = Vec::new();
        for (v, (h, vr)) in r.iter().enumerate() {
            let (_, i, j) = VIEWS[v];
            for p in &a {
                assert!(h.contains(&p[i]) && vr.contains(&p[j]), "view {v}: {p:?}");
            }
            scales.push(250.0 / (h.end - h.start));
            scales.push(200.0 / (vr.end - vr.start));
        }
        assert!(scales.windows(2).all(|w| (w[0] - w[1]).abs() < 1e-9), "{scales:?}");
    }

    /// Per view, in drawing order: the tool path, then per pose its skeleton.
    #[test]
    fn figure_contains_both_poses_in_every_view_at_one_scale() {
        let r = Robot::akb_irv1();
        let before = [0.3, 0.9, -0.4, 0.5, 0.7, -0.2];
        let after = [0.3 - std::f64::consts::PI, 2.1, 2.3, -0.5, 0.4, 1.0];
        let path: Vec<[f64; 3]> = (0..10).map(|k| [0.4, -0.2 + 0.04 * k as f64, 0.5]).collect();
        let row = ArmRow {
            title: "point 501: 1 → 3 (label switch)".into(),
            before,
            after,
            before_label: "before: label 1 at point 500".into(),
            after_label: "after: label 3 at point 501".into(),
        };
        let svg = arm_figure(&r, &path, &[row.clone(), row], "reconfigurations of a demo plan").unwrap();
        let t = texts(&svg);
        for want in [
            "reconfigurations of a demo plan",
            "point 501: 1 → 3 (label switch)",
            "before: label 1 at point 500",
            "after: label 3 at point 501",
            "tool path",
            "top view (x, y)",
            "front view (x, z)",
            "side view (y, z)",
            "x (m)",
            "y (m)",
            "z (m)",
        ] {
            assert!(t.iter().any(|x| x == want), "{want} missing from {t:?}");
        }
        assert_eq!(
            t.iter().filter(|x| *x == "point 501: 1 → 3 (label switch)").count(),
            2,
            "one heading per row"
        );
        let (sb, sa) = (skeleton(&r, &before).unwrap(), skeleton(&r, &after).unwrap());
        // two rows x three views x (path, before, after), plus the legend's three swatches per row
        let lines: Vec<Vec<(f64, f64)>> = polylines(&svg).into_iter().filter(|l| l.len() >= 3).collect();
        assert_eq!(lines.len(), 2 * 3 * 3, "{lines:?}");
        for row in lines.chunks(9) {
            for view in row.chunks(3) {
                assert_eq!(
                    (view[0].len(), view[1].len(), view[2].len()),
                    (path.len(), sb.len(), sa.len())
                );
            }
            // one scale: the x extent of the before pose is as wide in the top view as in the front
            // view (both draw x across), its z extent as tall in the front view as in the side view
            let extent = |l: &Vec<(f64, f64)>, horizontal: bool| {
                let vals = l.iter().map(|p| if horizontal { p.0 } else { p.1 });
                let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
                hi - lo
            };
            assert!((extent(&row[1], true) - extent(&row[4], true)).abs() <= 2.0);
            assert!((extent(&row[4], false) - extent(&row[7], false)).abs() <= 2.0);
            // and the pixels are the metres: x extent over z extent in the front view
            let xs = sb.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max)
                - sb.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
            let zs = sb.iter().map(|p| p[2]).fold(f64::NEG_INFINITY, f64::max)
                - sb.iter().map(|p| p[2]).fold(f64::INFINITY, f64::min);
            let ratio = extent(&row[4], true) / extent(&row[4], false);
            assert!((ratio - xs / zs).abs() < 0.05 * xs / zs, "{ratio} vs {}", xs / zs);
        }
        // joints as dots and the tool as a ring, per pose and view: 2 rows x 3 views x 2 poses
        let rings = svg.matches("r=\"5\"").count();
        assert_eq!(rings, 2 * 3 * 2, "tool rings");
        let dots = svg.matches("r=\"3\"").count();
        assert_eq!(dots, 2 * 3 * (sb.len() - 1 + sa.len() - 1), "joint dots");
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    }
}
