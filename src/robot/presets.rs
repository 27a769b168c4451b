//! The built-in robots: the paper's AKB-IRV1 (built in code, [`Robot::akb_irv1`]) and every arm
//! parameter set rs-opw-kinematics 3.0.0 ships, as OPW-form robot TOML compiled into the binary
//! (`robots/presets/*.toml`, each naming the source of every group of numbers).
//!
//! Names follow rs-opw-kinematics' constructors in lower case with hyphens and the maker in front
//! where it is missing (`irb2400_10` -> `abb-irb2400-10`, `kuka_kr6_r700_sixx` -> `kuka-kr6-r700-sixx`).

use serde::Serialize;

use super::Robot;
use crate::error::{Error, Result};

/// The industrial presets' files, by name (sorted).
const FILES: [(&str, &str); 26] = [
    ("abb-1600", include_str!("../../robots/presets/abb-1600.toml")),
    (
        "abb-irb120-3-58",
        include_str!("../../robots/presets/abb-irb120-3-58.toml"),
    ),
    (
        "abb-irb1200-5-90",
        include_str!("../../robots/presets/abb-irb1200-5-90.toml"),
    ),
    (
        "abb-irb1200-7-70",
        include_str!("../../robots/presets/abb-irb1200-7-70.toml"),
    ),
    (
        "abb-irb1600-6-120",
        include_str!("../../robots/presets/abb-irb1600-6-120.toml"),
    ),
    (
        "abb-irb2400-10",
        include_str!("../../robots/presets/abb-irb2400-10.toml"),
    ),
    (
        "abb-irb2600-12-165",
        include_str!("../../robots/presets/abb-irb2600-12-165.toml"),
    ),
    (
        "abb-irb4600-40-255",
        include_str!("../../robots/presets/abb-irb4600-40-255.toml"),
    ),
    (
        "abb-irb4600-60-205",
        include_str!("../../robots/presets/abb-irb4600-60-205.toml"),
    ),
    (
        "fanuc-lrmate200ib",
        include_str!("../../robots/presets/fanuc-lrmate200ib.toml"),
    ),
    ("fanuc-m10ia", include_str!("../../robots/presets/fanuc-m10ia.toml")),
    ("fanuc-m16ib20", include_str!("../../robots/presets/fanuc-m16ib20.toml")),
    ("fanuc-m20ia", include_str!("../../robots/presets/fanuc-m20ia.toml")),
    ("fanuc-m20ib25", include_str!("../../robots/presets/fanuc-m20ib25.toml")),
    ("fanuc-m6ib", include_str!("../../robots/presets/fanuc-m6ib.toml")),
    (
        "fanuc-r2000ib-200r",
        include_str!("../../robots/presets/fanuc-r2000ib-200r.toml"),
    ),
    ("igus-rebel", include_str!("../../robots/presets/igus-rebel.toml")),
    (
        "kuka-kr10-r1420",
        include_str!("../../robots/presets/kuka-kr10-r1420.toml"),
    ),
    (
        "kuka-kr150-r3100-2",
        include_str!("../../robots/presets/kuka-kr150-r3100-2.toml"),
    ),
    (
        "kuka-kr6-r700-sixx",
        include_str!("../../robots/presets/kuka-kr6-r700-sixx.toml"),
    ),
    (
        "kuka-kr6-r900-2",
        include_str!("../../robots/presets/kuka-kr6-r900-2.toml"),
    ),
    ("staubli-rx160", include_str!("../../robots/presets/staubli-rx160.toml")),
    (
        "staubli-tx2-140",
        include_str!("../../robots/presets/staubli-tx2-140.toml"),
    ),
    (
        "staubli-tx2-160",
        include_str!("../../robots/presets/staubli-tx2-160.toml"),
    ),
    (
        "staubli-tx2-160l",
        include_str!("../../robots/presets/staubli-tx2-160l.toml"),
    ),
    ("staubli-tx40", include_str!("../../robots/presets/staubli-tx40.toml")),
];

/// The names of all built-in presets: the paper's two, then the industrial arms (sorted).
pub const PRESETS: [&str; 28] = [
    "akb-irv1",
    "akb-irv1-survey",
    "abb-1600",
    "abb-irb120-3-58",
    "abb-irb1200-5-90",
    "abb-irb1200-7-70",
    "abb-irb1600-6-120",
    "abb-irb2400-10",
    "abb-irb2600-12-165",
    "abb-irb4600-40-255",
    "abb-irb4600-60-205",
    "fanuc-lrmate200ib",
    "fanuc-m10ia",
    "fanuc-m16ib20",
    "fanuc-m20ia",
    "fanuc-m20ib25",
    "fanuc-m6ib",
    "fanuc-r2000ib-200r",
    "igus-rebel",
    "kuka-kr10-r1420",
    "kuka-kr150-r3100-2",
    "kuka-kr6-r700-sixx",
    "kuka-kr6-r900-2",
    "staubli-rx160",
    "staubli-tx2-140",
    "staubli-tx2-160",
    "staubli-tx2-160l",
    "staubli-tx40",
];

/// What `ikpath robots` lists about a preset.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PresetInfo {
    /// The preset name (`--robot NAME`).
    pub name: String,
    /// The manufacturer, where there is one.
    pub maker: Option<String>,
    /// The manufacturer's model name.
    pub model: Option<String>,
    /// Source of the kinematic parameters.
    pub source: String,
    /// Whether the joint limits are assumed rather than taken from a public source.
    pub limits_assumed: bool,
    /// Whether the velocity limits are assumed.
    pub velocity_assumed: bool,
    /// Whether the acceleration limits are assumed.
    pub acceleration_assumed: bool,
    /// Whether the jerk limits are assumed.
    pub jerk_assumed: bool,
    /// The OPW lateral offset `b`, metres (non-zero: the arm plane is off the base axis).
    pub b: f64,
}

/// The listing of every preset, in [`PRESETS`] order.
///
/// # Example
/// ```
/// let all = ikpath::robot::preset_info();
/// assert_eq!(all.len(), ikpath::robot::PRESETS.len());
/// assert!(all.iter().any(|p| p.name == "staubli-tx40" && p.b != 0.0));
/// ```
pub fn preset_info() -> Vec<PresetInfo> {
    PRESETS
        .iter()
        .map(|name| {
            let r = Robot::preset(name).expect("every shipped preset loads (tested)");
            let p = r.provenance();
            PresetInfo {
                name: name.to_string(),
                maker: p.maker.clone(),
                model: p.model.clone(),
                source: p.geometry.clone().unwrap_or_else(|| r.source().to_string()),
                limits_assumed: p.limits_assumed(),
                velocity_assumed: p.velocity_assumed(),
                acceleration_assumed: p.acceleration_assumed(),
                jerk_assumed: p.jerk_assumed(),
                b: r.opw().b,
            }
        })
        .collect()
}

/// The presets to name in an error about `name`: those whose name contains it (or the first ones),
/// as many as fit in 74 characters (the message quotes at most 100 of the list), then where to find
/// them all.
fn known_like(name: &str) -> String {
    let lower = name.to_lowercase();
    let like: Vec<&str> = PRESETS
        .iter()
        .copied()
        .filter(|p| !lower.is_empty() && p.contains(lower.as_str()))
        .collect();
    let pool = if like.is_empty() { PRESETS.to_vec() } else { like };
    let mut shown = String::new();
    let mut count = 0;
    for p in &pool {
        if shown.len() + p.len() + 2 > 74 {
            break;
        }
        if !shown.is_empty() {
            shown += ", ";
        }
        shown += p;
        count += 1;
    }
    let more = if count < pool.len() { ", ..." } else { "" };
    format!("{shown}{more}; see `ikpath robots`")
}

/// An industrial preset by name.
pub(super) fn load(name: &str) -> Result<Robot> {
    match FILES.iter().find(|(n, _)| *n == name) {
        Some((n, text)) => Robot::from_toml_str(text, &format!("robots/presets/{n}.toml")),
        None => Err(Error::UnknownPreset {
            name: name.into(),
            known: known_like(name),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every preset loads, is named as its file, and states every source.
    #[test]
    fn every_preset_loads_and_names_its_sources() {
        for (name, _) in FILES {
            let r = Robot::preset(name).unwrap();
            assert_eq!(r.name(), name);
            let p = r.provenance();
            for (what, s) in [
                ("maker", &p.maker),
                ("model", &p.model),
                ("geometry", &p.geometry),
                ("limits", &p.limits),
                ("velocity", &p.velocity),
                ("acceleration", &p.acceleration),
                ("jerk", &p.jerk),
            ] {
                assert!(s.as_deref().is_some_and(|s| !s.is_empty()), "{name}: no {what} source");
            }
            assert!(r.max_velocity().is_some() && r.max_acceleration().is_some() && r.max_jerk().is_some());
            assert!(r.limits().iter().all(|l| !l.is_unbounded()), "{name}");
        }
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/presets");
        let on_disk = std::fs::read_dir(dir).unwrap().count();
        assert_eq!(on_disk, FILES.len(), "a file in robots/presets/ is not compiled in");
    }
}
