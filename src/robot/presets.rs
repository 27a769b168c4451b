//! The built-in robots: the paper's AKB-IRV1 (built in code, [`Robot::akb_irv1`], and with the
//! paper's survey limits, [`Robot::akb_irv1_survey`]) and every arm
//! parameter set rs-opw-kinematics 3.0.0 ships, as OPW-form robot TOML compiled into the binary
//! (`robots/presets/*.toml`, each naming the source of every group of numbers).
//!
//! Names follow rs-opw-kinematics' constructors in lower case with hyphens and the maker in front
//! where it is missing (`irb2400_10` -> `abb-irb2400-10`, `kuka_kr6_r700_sixx` -> `kuka-kr6-r700-sixx`).

use serde::Serialize;

use super::{DhRow, JointLimit, Provenance, Rates, Robot, SURVEY_LIMITS};
use crate::error::{Error, Result};

impl Robot {
    /// The AKB-IRV1 exactly as in the paper's Table 1 (docs/conventions.md section 2): all offsets 0, Table 1
    /// limits, and assumed rates (not in the paper; see `robots/akb-irv1.toml`).
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::akb_irv1();
    /// assert_eq!(r.dh().unwrap()[0].d, 0.370);
    /// assert_eq!(r.limits()[2].max, 60f64.to_radians());
    /// ```
    pub fn akb_irv1() -> Robot {
        let lim = |min: f64, max: f64| JointLimit {
            min: min.to_radians(),
            max: max.to_radians(),
        };
        let table1 = [
            lim(-132.0, 132.0),
            lim(-90.0, 90.0),
            lim(-90.0, 60.0),
            lim(-130.0, 130.0),
            lim(-100.0, 100.0),
            lim(-180.0, 180.0),
        ];
        akb("akb-irv1", table1, "the paper's Table 1")
    }

    /// The AKB-IRV1 with the paper's Section 3.2.1 survey limits as its own limits.
    ///
    /// # Example
    /// ```
    /// let r = ikpath::robot::Robot::akb_irv1_survey();
    /// assert_eq!(r.limits()[1].max, 5.0 * std::f64::consts::PI / 6.0);
    /// ```
    pub fn akb_irv1_survey() -> Robot {
        akb(
            "akb-irv1-survey",
            SURVEY_LIMITS,
            "the paper's Section 3.2.1 (survey limits)",
        )
    }

    /// A preset by name: `akb-irv1`, `akb-irv1-survey`, or one of the industrial arms of
    /// [`PRESETS`] (compiled into the binary from `robots/presets/*.toml`).
    ///
    /// # Errors
    /// [`Error::UnknownPreset`] for any other name.
    ///
    /// # Example
    /// ```
    /// assert!(ikpath::robot::Robot::preset("akb-irv1").is_ok());
    /// assert_eq!(ikpath::robot::Robot::preset("staubli-tx40").unwrap().opw().b, 0.035);
    /// assert!(ikpath::robot::Robot::preset("puma").is_err());
    /// ```
    pub fn preset(name: &str) -> Result<Robot> {
        match name {
            "akb-irv1" => Ok(Robot::akb_irv1()),
            "akb-irv1-survey" => Ok(Robot::akb_irv1_survey()),
            _ => load(name),
        }
    }
}

const AKB_SOURCE: &str = "Table 1 of 'Automated inverse kinematics configuration selection for path planning of a 6-DOF robot' (AKB-IRV1); rates are assumptions, see robots/akb-irv1.toml";

/// Assumed AKB-IRV1 velocity limits, deg/s (not in the paper; see `robots/akb-irv1.toml`).
const AKB_VELOCITY_DEG: [f64; 6] = [156.0, 156.0, 156.0, 330.0, 330.0, 615.0];
/// Assumed AKB-IRV1 acceleration limits, deg/s^2 (not in the paper; see `robots/akb-irv1.toml`).
const AKB_ACCELERATION_DEG: [f64; 6] = [500.0, 500.0, 500.0, 1000.0, 1000.0, 1500.0];
/// Assumed AKB-IRV1 jerk limits, deg/s^3 (not in the paper; see `robots/akb-irv1.toml`).
const AKB_JERK_DEG: [f64; 6] = [5000.0, 5000.0, 5000.0, 10000.0, 10000.0, 15000.0];

/// The paper's Table 1 arm (DH rows, all offsets 0) with the assumed rates, under `name` with
/// `limits` whose source `limits_source` names.
fn akb(name: &str, limits: [JointLimit; 6], limits_source: &str) -> Robot {
    let deg = |v: f64| v.to_radians();
    let row = |a: f64, alpha: f64, d: f64| DhRow {
        a,
        alpha,
        d,
        offset: 0.0,
    };
    let dh = [
        row(0.100, std::f64::consts::PI / 2.0, 0.370),
        row(0.300, 0.0, 0.0),
        row(0.11136, std::f64::consts::PI / 2.0, 0.0),
        row(0.0, -std::f64::consts::PI / 2.0, 0.300),
        row(0.0, std::f64::consts::PI / 2.0, 0.0),
        row(0.0, 0.0, 0.105),
    ];
    let rates = Rates {
        velocity: Some(AKB_VELOCITY_DEG.map(deg)),
        acceleration: Some(AKB_ACCELERATION_DEG.map(deg)),
        jerk: Some(AKB_JERK_DEG.map(deg)),
    };
    let assumed = "assumed: see robots/akb-irv1.toml (of the order of 15 kg-class arms)";
    let provenance = Provenance {
        maker: None,
        model: Some("AKB-IRV1".into()),
        geometry: Some("the paper's Table 1 (standard DH)".into()),
        limits: Some(limits_source.into()),
        velocity: Some(assumed.into()),
        acceleration: Some(assumed.into()),
        jerk: Some(assumed.into()),
    };
    Robot::new(name, AKB_SOURCE, dh, limits, rates)
        .expect("the paper's Table 1 is of the supported class, with its own and the survey limits")
        .with_provenance(name, provenance)
}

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
fn load(name: &str) -> Result<Robot> {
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

    /// The AKB-IRV1 built in code equals the repository's robot files.
    #[test]
    fn shipped_files_equal_presets() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/");
        for name in ["akb-irv1", "akb-irv1-survey"] {
            let file = Robot::from_file(format!("{dir}{name}.toml")).unwrap();
            let preset = Robot::preset(name).unwrap();
            assert_eq!(file.name(), preset.name());
            for i in 0..6 {
                let (f, p) = (file.dh().unwrap()[i], preset.dh().unwrap()[i]);
                assert!((f.a - p.a).abs() < 1e-15 && (f.d - p.d).abs() < 1e-15);
                assert!((f.alpha - p.alpha).abs() < 1e-15 && (f.offset - p.offset).abs() < 1e-15);
                assert!((file.limits()[i].min - preset.limits()[i].min).abs() < 1e-15);
                assert!((file.limits()[i].max - preset.limits()[i].max).abs() < 1e-15);
                let (fv, pv) = (file.max_velocity().unwrap(), preset.max_velocity().unwrap());
                assert!((fv[i] - pv[i]).abs() < 1e-12);
                let (fa, pa) = (file.max_acceleration().unwrap(), preset.max_acceleration().unwrap());
                assert!((fa[i] - pa[i]).abs() < 1e-12);
                let (fj, pj) = (file.max_jerk().unwrap(), preset.max_jerk().unwrap());
                assert!((fj[i] - pj[i]).abs() < 1e-9);
            }
        }
    }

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
