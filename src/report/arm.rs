//! The arm drawn as a stick figure before and after each reconfiguration, in three orthographic
//! views (the paper's Fig. 11 shows its configurations this way), so that a reader sees what a
//! reconfiguration does: which joints swing, whether the elbow or the shoulder changes side, how far
//! the tool leaves the path.
//!
//! The skeleton is the chain of DH frame origins with each `d_i` offset drawn as its own segment
//! (frame `i-1` origin, then `d_i` along `z_{i-1}`, then `a_i` along `x_i`), from forward kinematics
//! ([`crate::kinematics::fk_frames`]). Views: top (x right, y up), front (x right, z up), side (y
//! right, z up), base frame, one scale for the three views of a row. Written by hand (no plotting
//! crate): plain SVG with coordinates at 0.1 px, so the bytes depend only on the input.

use std::fmt::Write as _;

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

const PANEL: f64 = 300.0;
const PAD: f64 = 18.0;
const ROW_HEAD: f64 = 44.0;
const TITLE: f64 = 36.0;
const BEFORE: &str = "#1f77b4";
const AFTER: &str = "#d62728";
const PATH: &str = "#aaaaaa";

/// The three views: name and the two base-frame axes drawn (horizontal, vertical).
const VIEWS: [(&str, usize, usize); 3] = [
    ("top view (x, y)", 0, 1),
    ("front view (x, z)", 0, 2),
    ("side view (y, z)", 1, 2),
];

/// The skeleton points of the arm at `q`, base frame, metres: the base origin, then per joint the
/// `d_i` offset point (where `d_i != 0`) and the next frame origin.
pub(crate) fn skeleton(robot: &Robot, q: &Joints) -> Result<Vec<[f64; 3]>> {
    let frames = fk_frames(robot, q)?;
    let mut pts = vec![[0.0; 3]];
    for i in 1..=6 {
        let prev = &frames[i - 1];
        let d = robot.dh()[i - 1].d;
        if d != 0.0 {
            let z = prev.rotation * nalgebra::Vector3::z();
            let p = prev.position + d * z;
            pts.push([p.x, p.y, p.z]);
        }
        let p = frames[i].position;
        let p = [p.x, p.y, p.z];
        if pts.last() != Some(&p) {
            pts.push(p);
        }
    }
    Ok(pts)
}

/// Pixel mapping of one row: per view the data origin, and one scale for all three views.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Mapping {
    /// Pixels per metre.
    pub scale: f64,
    /// Per view: (min of the horizontal axis, max of the vertical axis), metres, after centring.
    pub origin: [(f64, f64); 3],
    /// Top edge of the row's panels, pixels.
    pub top: f64,
}

impl Mapping {
    /// Fits every point of `clouds` into the three panels of a row whose panels start at `top`.
    pub(crate) fn fit(clouds: &[&[[f64; 3]]], top: f64) -> Mapping {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in clouds.iter().flat_map(|c| c.iter()) {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let span = |k: usize| (hi[k] - lo[k]).max(0.05);
        let usable = PANEL - 2.0 * PAD;
        let scale = VIEWS
            .iter()
            .map(|(_, h, v)| usable / span(*h).max(span(*v)))
            .fold(f64::INFINITY, f64::min);
        let origin = VIEWS.map(|(_, h, v)| {
            // centre the data in the panel
            let extra_h = usable / scale - span(h);
            let extra_v = usable / scale - span(v);
            (lo[h] - 0.5 * extra_h, hi[v].max(lo[v] + span(v)) + 0.5 * extra_v)
        });
        Mapping { scale, origin, top }
    }

    /// The pixel of base-frame point `p` in view `view` (0 top, 1 front, 2 side).
    pub(crate) fn project(&self, view: usize, p: &[f64; 3]) -> (f64, f64) {
        let (_, h, v) = VIEWS[view];
        let (h0, v0) = self.origin[view];
        (
            view as f64 * PANEL + PAD + (p[h] - h0) * self.scale,
            self.top + PAD + (v0 - p[v]) * self.scale,
        )
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn points_attr(m: &Mapping, view: usize, pts: &[[f64; 3]]) -> String {
    pts.iter()
        .map(|p| {
            let (x, y) = m.project(view, p);
            format!("{x:.1},{y:.1}")
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The figure: a title, then one row per reconfiguration with the three views, the tool path in grey,
/// the arm before in blue and after in red (joints as dots, the tool point as a ring), and the row's
/// legend.
///
/// # Errors
/// [`crate::Error::NonFinite`] if a joint vector holds a non-finite value.
pub(crate) fn arm_figure(robot: &Robot, path: &[[f64; 3]], rows: &[ArmRow], title: &str) -> Result<String> {
    let width = 3.0 * PANEL;
    let height = TITLE + rows.len() as f64 * (ROW_HEAD + PANEL);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\">"
    );
    let _ = writeln!(
        s,
        "<rect x=\"0\" y=\"0\" width=\"{width:.0}\" height=\"{height:.0}\" fill=\"#ffffff\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"24\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\">{}</text>",
        width / 2.0,
        esc(title)
    );
    for (r, row) in rows.iter().enumerate() {
        let head = TITLE + r as f64 * (ROW_HEAD + PANEL);
        let before = skeleton(robot, &row.before)?;
        let after = skeleton(robot, &row.after)?;
        let m = Mapping::fit(&[&before, &after, path], head + ROW_HEAD);
        let _ = writeln!(
            s,
            "<text x=\"8\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"14\" font-weight=\"bold\">{}</text>",
            head + 16.0,
            esc(&row.title)
        );
        let _ = writeln!(
            s,
            "<text x=\"8\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"12\"><tspan fill=\"{BEFORE}\">■ {}</tspan>   <tspan fill=\"{AFTER}\">■ {}</tspan>   <tspan fill=\"{PATH}\">— tool path</tspan></text>",
            head + 34.0,
            esc(&row.before_label),
            esc(&row.after_label)
        );
        for (v, (name, _, _)) in VIEWS.iter().enumerate() {
            let x0 = v as f64 * PANEL;
            let y0 = head + ROW_HEAD;
            let _ = writeln!(
                s,
                "<rect x=\"{:.1}\" y=\"{y0:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#cccccc\"/>",
                x0 + 2.0,
                PANEL - 4.0,
                PANEL - 4.0
            );
            let _ = writeln!(
                s,
                "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#555555\">{name}</text>",
                x0 + 8.0,
                y0 + 13.0
            );
            if path.len() >= 2 {
                let _ = writeln!(
                    s,
                    "<polyline points=\"{}\" fill=\"none\" stroke=\"{PATH}\" stroke-width=\"1\"/>",
                    points_attr(&m, v, path)
                );
            }
            for (pts, colour) in [(&before, BEFORE), (&after, AFTER)] {
                let _ = writeln!(
                    s,
                    "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"3\" stroke-linejoin=\"round\" opacity=\"0.85\"/>",
                    points_attr(&m, v, pts)
                );
                for p in pts.iter().take(pts.len() - 1) {
                    let (x, y) = m.project(v, p);
                    let _ = writeln!(s, "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3\" fill=\"{colour}\"/>");
                }
                if let Some(tool) = pts.last() {
                    let (x, y) = m.project(v, tool);
                    let _ = writeln!(
                        s,
                        "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"5\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\"/>"
                    );
                }
            }
        }
    }
    s.push_str("</svg>\n");
    Ok(s)
}

#[cfg(test)]
mod tests {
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
        // base, d1 up the column, a1 out, a2, a3, d4 to the wrist centre, d6 to the tool
        assert_eq!(pts.len(), 7);
        assert!((pts[1][2] - 0.370).abs() < 1e-12);
    }

    #[test]
    fn figure_contains_both_poses_in_every_view() {
        let r = Robot::akb_irv1();
        let before = [0.3, 0.9, -0.4, 0.5, 0.7, -0.2];
        let after = [0.3 - std::f64::consts::PI, 2.1, 2.3, -0.5, 0.4, 1.0];
        let path: Vec<[f64; 3]> = (0..10).map(|k| [0.4, -0.2 + 0.04 * k as f64, 0.5]).collect();
        let rows = [ArmRow {
            title: "point 501: 1 → 3 (label switch)".into(),
            before,
            after,
            before_label: "before: label 1 at point 500".into(),
            after_label: "after: label 3 at point 501".into(),
        }];
        let svg = arm_figure(&r, &path, &rows, "reconfigurations of a demo plan").unwrap();
        for want in [
            "reconfigurations of a demo plan",
            "point 501: 1 → 3 (label switch)",
            "before: label 1 at point 500",
            "after: label 3 at point 501",
            "top view (x, y)",
            "front view (x, z)",
            "side view (y, z)",
        ] {
            assert!(svg.contains(&esc(want)), "{want}");
        }
        let (sb, sa) = (skeleton(&r, &before).unwrap(), skeleton(&r, &after).unwrap());
        let m = Mapping::fit(&[&sb, &sa, &path], TITLE + ROW_HEAD);
        for v in 0..3 {
            for pts in [&sb, &sa, &path] {
                let attr = format!("points=\"{}\"", points_attr(&m, v, pts));
                assert!(svg.contains(&attr), "view {v}: {attr}");
            }
            // the tool point of each pose, where FK puts it
            for q in [before, after] {
                let t = fk(&r, &q).unwrap().position;
                let (x, y) = m.project(v, &[t.x, t.y, t.z]);
                assert!(
                    svg.contains(&format!("cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"5\"")),
                    "tool ring, view {v}"
                );
            }
        }
        // every drawn point lies inside its panel
        for v in 0..3 {
            for p in sb.iter().chain(&sa).chain(&path) {
                let (x, y) = m.project(v, p);
                let x0 = v as f64 * PANEL;
                assert!((x0..=x0 + PANEL).contains(&x), "x {x} outside view {v}");
                let top = TITLE + ROW_HEAD;
                assert!((top..=top + PANEL).contains(&y), "y {y} outside view {v}");
            }
        }
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    }
}
