//! Survey results: per-point availability bits, the counts derived from them, merge of shards, CSV.

use std::collections::BTreeMap;
use std::io::{Read, Write};

use serde::{Deserialize, Serialize};

use super::bits::{bit, set_slot};
use super::settings::{Shard, SurveyKind, SurveySettings};
use crate::error::{Error, Result};
use crate::kinematics::Branch;
use crate::robot::LimitSet;

/// One grid point with at least one bit set: its index (x fastest, 0-based, see [`super`]) and its
/// availability mask, bit `8 * slot + branch.index()` with slot 0, 1, 2 for the limit sets `none`,
/// `survey`, `table1` (read it with [`PointBits::has`]). Serialised as `[index, bits]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(from = "(u64, u32)", into = "(u64, u32)")]
pub struct PointBits {
    /// Grid point index, 0-based.
    pub index: u64,
    /// Availability mask.
    pub bits: u32,
}

impl PointBits {
    /// Whether `branch` is available at this point under `set`.
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::Branch, robot::LimitSet, survey::PointBits};
    /// let p = PointBits { index: 0, bits: 1 << 8 }; // branch 1 under the survey limits
    /// assert!(p.has(LimitSet::Survey, Branch::ALL[0]));
    /// assert!(!p.has(LimitSet::None, Branch::ALL[0]));
    /// ```
    pub fn has(&self, set: LimitSet, branch: Branch) -> bool {
        self.bits & bit(set, branch) != 0
    }
}

impl From<(u64, u32)> for PointBits {
    fn from((index, bits): (u64, u32)) -> Self {
        PointBits { index, bits }
    }
}

impl From<PointBits> for (u64, u32) {
    fn from(p: PointBits) -> Self {
        (p.index, p.bits)
    }
}

/// A count per branch label, serialised as a JSON object from label to count in branch order.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct LabelCounts(pub Vec<(Branch, u64)>);

impl LabelCounts {
    /// The count of `branch`, if it is listed.
    pub fn get(&self, branch: Branch) -> Option<u64> {
        self.0.iter().find(|(b, _)| *b == branch).map(|(_, n)| *n)
    }

    /// The count of a label (`"1"`, `"2f"`, ...), if listed.
    pub fn label(&self, label: &str) -> Option<u64> {
        Branch::from_label(label).and_then(|b| self.get(b))
    }

    /// Sum over the listed labels.
    pub fn total(&self) -> u64 {
        self.0.iter().map(|(_, n)| n).sum()
    }
}

impl Serialize for LabelCounts {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (b, n) in &self.0 {
            m.serialize_entry(b.label(), n)?;
        }
        m.end()
    }
}

impl<'de> Deserialize<'de> for LabelCounts {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let m: BTreeMap<Branch, u64> = crate::strict::unique_map(d)?;
        Ok(LabelCounts(m.into_iter().collect()))
    }
}

/// The counts of one limit set.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetCounts {
    /// The limit set.
    pub set: LimitSet,
    /// Grid points where each of the 8 branches is available (the paper's Tables 3 / 4 for `1`..`4`).
    pub branches: LabelCounts,
    /// Grid points where at least one of the paper's 4 configurations is available.
    pub any_paper4: u64,
    /// Grid points where at least one of the 8 branches is available.
    pub any_all8: u64,
    /// Per configuration `1`..`4`: grid points where it is the *only* one of the 4 available (the
    /// regions that force it when planning with the paper's 4).
    pub only_paper4: LabelCounts,
    /// Per branch: grid points where it is the only one of the 8 available.
    pub only_all8: LabelCounts,
}

impl SetCounts {
    /// Points where exactly one of the paper's 4 is available.
    pub fn exactly_one_paper4(&self) -> u64 {
        self.only_paper4.total()
    }

    /// Points where exactly one of the 8 is available.
    pub fn exactly_one_all8(&self) -> u64 {
        self.only_all8.total()
    }
}

/// All counts of a result, one entry per limit set asked for, in the order `none, survey, table1`.
pub type SurveyCounts = Vec<SetCounts>;

/// What a survey computed over its shard.
///
/// Equality is exact: two results are equal when they have the same settings, robot and bits, which
/// is how `tests/survey.rs` proves `merge(shards) == whole`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurveyResult {
    /// Which survey.
    pub kind: SurveyKind,
    /// The robot's name.
    pub robot: String,
    /// The settings, with the shard that was computed.
    pub settings: SurveySettings,
    /// Grid points in the shard (all of them evaluated, culled ones included).
    pub computed: u64,
    /// Grid points of the shard culled by the reach bound (out of reach of every branch).
    pub culled: u64,
    /// The grid points with at least one bit set, in increasing index. Absent points have no branch
    /// available in any limit set.
    pub points: Vec<PointBits>,
    /// Counts derived from `points`.
    pub counts: SurveyCounts,
}

impl SurveyResult {
    /// A result from its points; computes the counts. `points` must be sorted by index.
    pub fn new(
        kind: SurveyKind,
        robot: &str,
        settings: SurveySettings,
        computed: u64,
        culled: u64,
        points: Vec<PointBits>,
    ) -> SurveyResult {
        let counts = count(&settings, &points);
        SurveyResult {
            kind,
            robot: robot.to_string(),
            settings,
            computed,
            culled,
            points,
            counts,
        }
    }

    /// The counts of one limit set, if it was computed.
    pub fn set_counts(&self, set: LimitSet) -> Option<&SetCounts> {
        self.counts.iter().find(|c| c.set == set)
    }

    /// Whether `branch` is available at grid point `index` under `set`.
    pub fn available(&self, index: u64, set: LimitSet, branch: Branch) -> bool {
        self.points
            .binary_search_by_key(&index, |p| p.index)
            .is_ok_and(|i| self.points[i].bits & bit(set, branch) != 0)
    }

    /// Parses a result written by `serde_json` (for example `ikpath survey ... --out FILE`), checking
    /// everything that can be recomputed: the settings, that the points are sorted, inside the grid
    /// and inside the shard, that `computed` is the number of grid points of the shard, that
    /// `culled` and the stored points fit in it, and that the stored counts agree with the points.
    /// A leading byte-order mark is ignored.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming `origin` and the field for malformed JSON (an unknown field, a
    /// field or label given twice), invalid settings, or any of the checks above.
    ///
    /// # Example
    /// ```
    /// use ikpath::survey::{survey_position, Axis, SurveyResult, SurveySettings};
    /// let mut s = SurveySettings::default();
    /// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
    /// let r = survey_position(&ikpath::robot::Robot::akb_irv1(), &s).unwrap();
    /// let text = serde_json::to_string(&r).unwrap();
    /// assert_eq!(SurveyResult::from_json_str(&text, "s.json").unwrap(), r);
    /// let tampered = text.replace("\"computed\":36", "\"computed\":35");
    /// assert!(SurveyResult::from_json_str(&tampered, "s.json").unwrap_err().to_string().contains("computed"));
    /// ```
    pub fn from_json_str(text: &str, origin: &str) -> Result<SurveyResult> {
        let text = crate::fsio::strip_bom(text);
        let err = |message: String| Error::InputFile {
            path: origin.to_string(),
            message,
        };
        let r: SurveyResult =
            serde_json::from_str(text).map_err(|e| err(format!("line {}, column {}: {e}", e.line(), e.column())))?;
        r.settings.validate().map_err(|e| err(e.to_string()))?;
        if r.points.windows(2).any(|w| w[0].index >= w[1].index) {
            return Err(err("points are not in increasing index order".into()));
        }
        if let Some(p) = r.points.iter().find(|p| p.index >= r.settings.grid_points()) {
            return Err(err(format!("points: index {} is outside the grid", p.index)));
        }
        let shard = r.settings.shard;
        if let Some(p) = r.points.iter().find(|p| !shard.contains(p.index)) {
            return Err(err(format!("points: index {} is not in shard {shard}", p.index)));
        }
        let in_shard = r.settings.shard_points();
        if r.computed != in_shard {
            return Err(err(format!(
                "computed = {}, but shard {shard} of this grid has {in_shard} points",
                r.computed
            )));
        }
        if r.culled > r.computed {
            return Err(err(format!("culled = {} exceeds computed = {}", r.culled, r.computed)));
        }
        if r.points.len() as u64 > r.computed - r.culled {
            return Err(err(format!(
                "points: {} stored, but only computed - culled = {} points were evaluated",
                r.points.len(),
                r.computed - r.culled
            )));
        }
        let mask = r
            .settings
            .sets_in_order()
            .iter()
            .fold(0u32, |m, s| m | (0xff << (8 * set_slot(*s))));
        if let Some(p) = r.points.iter().find(|p| p.bits == 0 || p.bits & !mask != 0) {
            return Err(err(format!(
                "points: index {} has bits {:#x}, not a non-empty set of the surveyed limit sets' bits",
                p.index, p.bits
            )));
        }
        if count(&r.settings, &r.points) != r.counts {
            return Err(err("counts do not match the points".into()));
        }
        Ok(r)
    }

    /// Writes the CSV of the points: a header `index,ix,iy,iz,x,y,z` and one 0/1 column per (limit
    /// set, branch) asked for, named `<set>_<label>` (`none_1`, ..., `table1_4f`); one row per point
    /// with at least one bit set, in index order. Positions in metres, shortest round-trip decimals.
    ///
    /// # Errors
    /// [`Error::Io`] (path `csv`) if writing fails.
    pub fn write_csv<W: Write>(&self, out: W) -> Result<()> {
        let io = |e: std::io::Error| Error::Io {
            path: "csv".into(),
            cause: e,
        };
        let mut w = csv::Writer::from_writer(out);
        let sets = self.settings.sets_in_order();
        let mut header: Vec<String> = ["index", "ix", "iy", "iz", "x", "y", "z"].map(String::from).to_vec();
        for s in &sets {
            for b in Branch::ALL {
                header.push(format!("{}_{}", s.name(), b.label()));
            }
        }
        w.write_record(&header).map_err(|e| io(e.into()))?;
        for p in &self.points {
            let g = self.settings.grid_index(p.index);
            let x = self.settings.position(p.index);
            let mut row: Vec<String> = vec![p.index.to_string()];
            row.extend(g.iter().map(|v| v.to_string()));
            row.extend(x.iter().map(|v| v.to_string()));
            for s in &sets {
                for b in Branch::ALL {
                    row.push(if p.bits & bit(*s, b) != 0 { "1" } else { "0" }.into());
                }
            }
            w.write_record(&row).map_err(|e| io(e.into()))?;
        }
        w.flush().map_err(io)
    }
}

/// The header fields of the CSV before the bit columns.
pub const CSV_HEADER: [&str; 7] = ["index", "ix", "iy", "iz", "x", "y", "z"];

/// Reads the points back from a CSV written by [`SurveyResult::write_csv`].
///
/// # Errors
/// [`Error::InputFile`] naming `origin` and the line for a malformed header, index or bit.
///
/// # Example
/// ```
/// use ikpath::survey::{read_csv, survey_position, Axis, SurveySettings};
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
/// let r = survey_position(&ikpath::robot::Robot::akb_irv1(), &s).unwrap();
/// let mut buf = Vec::new();
/// r.write_csv(&mut buf).unwrap();
/// assert_eq!(read_csv(buf.as_slice(), "mem").unwrap(), r.points);
/// ```
pub fn read_csv<R: Read>(input: R, origin: &str) -> Result<Vec<PointBits>> {
    let err = |line: u64, message: String| Error::InputFile {
        path: origin.to_string(),
        message: format!("line {line}: {message}"),
    };
    let mut r = csv::Reader::from_reader(input);
    let header = r.headers().map_err(|e| err(1, e.to_string()))?.clone();
    if header.len() < CSV_HEADER.len() || header.iter().zip(CSV_HEADER).any(|(a, b)| a != b) {
        return Err(err(1, format!("header must start with {}", CSV_HEADER.join(","))));
    }
    let mut bits_of_column = Vec::new();
    for name in header.iter().skip(CSV_HEADER.len()) {
        let (set, label) = name
            .split_once('_')
            .ok_or_else(|| err(1, format!("column '{name}' is not <set>_<label>")))?;
        let set: LimitSet = set.parse().map_err(|e: Error| err(1, e.to_string()))?;
        let b = Branch::from_label(label).ok_or_else(|| err(1, format!("unknown label in column '{name}'")))?;
        bits_of_column.push(bit(set, b));
    }
    let mut out = Vec::new();
    for (i, rec) in r.records().enumerate() {
        let line = i as u64 + 2;
        let rec = rec.map_err(|e| err(line, e.to_string()))?;
        let index: u64 = rec[0]
            .parse()
            .map_err(|_| err(line, format!("bad index '{}'", &rec[0])))?;
        let mut bits = 0;
        for (field, b) in rec.iter().skip(CSV_HEADER.len()).zip(&bits_of_column) {
            match field {
                "1" => bits |= b,
                "0" => {}
                other => return Err(err(line, format!("bit '{other}' is not 0 or 1"))),
            }
        }
        out.push(PointBits { index, bits });
    }
    Ok(out)
}

fn count(settings: &SurveySettings, points: &[PointBits]) -> SurveyCounts {
    settings
        .sets_in_order()
        .into_iter()
        .map(|set| {
            let shift = 8 * set_slot(set);
            let mut branches = [0u64; 8];
            let mut only4 = [0u64; 4];
            let mut only8 = [0u64; 8];
            let (mut any4, mut any8) = (0, 0);
            for p in points {
                let m = (p.bits >> shift) & 0xff;
                for (b, n) in branches.iter_mut().enumerate() {
                    *n += u64::from(m >> b & 1);
                }
                let m4 = m & 0x0f;
                any4 += u64::from(m4 != 0);
                any8 += u64::from(m != 0);
                if m4.count_ones() == 1 {
                    only4[m4.trailing_zeros() as usize] += 1;
                }
                if m.count_ones() == 1 {
                    only8[m.trailing_zeros() as usize] += 1;
                }
            }
            SetCounts {
                set,
                branches: LabelCounts(Branch::ALL.iter().map(|b| (*b, branches[b.index()])).collect()),
                any_paper4: any4,
                any_all8: any8,
                only_paper4: LabelCounts(Branch::PAPER.iter().map(|b| (*b, only4[b.index()])).collect()),
                only_all8: LabelCounts(Branch::ALL.iter().map(|b| (*b, only8[b.index()])).collect()),
            }
        })
        .collect()
}

/// Combines the shard results `1/N .. N/N` of one survey into the result of the whole grid, equal to
/// the unsharded run's result. Errors name the part (`part 2`); [`merge_files`] names files.
///
/// # Errors
/// As [`merge_files`].
///
/// # Complexity
/// `O(P log P)` for `P` stored points.
///
/// # Example
/// ```
/// use ikpath::survey::{merge, survey_position, Axis, Shard, SurveySettings};
/// let robot = ikpath::robot::Robot::akb_irv1();
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
/// let whole = survey_position(&robot, &s).unwrap();
/// let parts: Vec<_> = (1..=3)
///     .map(|k| survey_position(&robot, &s.with_shard(Shard { index: k, count: 3 })).unwrap())
///     .collect();
/// assert_eq!(merge(&parts).unwrap(), whole);
/// ```
pub fn merge(parts: &[SurveyResult]) -> Result<SurveyResult> {
    let named: Vec<(String, &SurveyResult)> = parts
        .iter()
        .enumerate()
        .map(|(i, p)| (format!("part {}", i + 1), p))
        .collect();
    merge_impl(&named)
}

/// [`merge`] of shard results read from files, each given with its file name: every error names the
/// file and the field at fault.
///
/// # Errors
/// [`Error::InputFile`] naming the part's file: nothing to merge; a field that differs from the first
/// part's (`kind`, `robot`, `settings.x`, ..., `settings.shard` count; the message quotes both
/// values and the first file); a shard given twice or missing; `computed` not the shard's number of
/// grid points; a point outside its shard.
///
/// # Complexity
/// `O(P log P)` for `P` stored points; nothing is allocated per shard of `N` beyond the parts given.
///
/// # Example
/// ```
/// use ikpath::survey::{merge_files, survey_position, Axis, Shard, SurveySettings};
/// let robot = ikpath::robot::Robot::akb_irv1();
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
/// let a = survey_position(&robot, &s.with_shard(Shard { index: 1, count: 2 })).unwrap();
/// let mut b = survey_position(&robot, &s.with_shard(Shard { index: 2, count: 2 })).unwrap();
/// b.settings.z.samples = 4;
/// let e = merge_files(&[("a.json".into(), a), ("b.json".into(), b)]).unwrap_err().to_string();
/// assert!(e.starts_with("b.json: ") && e.contains("settings.z"), "{e}");
/// ```
pub fn merge_files(parts: &[(String, SurveyResult)]) -> Result<SurveyResult> {
    let named: Vec<(String, &SurveyResult)> = parts.iter().map(|(n, p)| (n.clone(), p)).collect();
    merge_impl(&named)
}

/// The first field in which two parts' surveys differ (the shard's index aside): its name and both
/// values, as JSON.
fn first_difference(a: &SurveyResult, b: &SurveyResult) -> Option<(String, String, String)> {
    let show = |v: &serde_json::Value| v.to_string();
    if a.kind != b.kind {
        return Some(("kind".into(), a.kind.name().into(), b.kind.name().into()));
    }
    if a.robot != b.robot {
        return Some(("robot".into(), a.robot.clone(), b.robot.clone()));
    }
    let (va, vb) = (
        serde_json::to_value(&a.settings).ok()?,
        serde_json::to_value(&b.settings).ok()?,
    );
    let (oa, ob) = (va.as_object()?, vb.as_object()?);
    for (k, x) in oa {
        let y = ob.get(k)?;
        if k == "shard" {
            if a.settings.shard.count != b.settings.shard.count {
                return Some((
                    "settings.shard".into(),
                    a.settings.shard.to_string(),
                    b.settings.shard.to_string(),
                ));
            }
        } else if x != y {
            return Some((format!("settings.{k}"), show(x), show(y)));
        }
    }
    None
}

fn merge_impl(parts: &[(String, &SurveyResult)]) -> Result<SurveyResult> {
    let bad = |name: &str, message: String| Error::InputFile {
        path: name.to_string(),
        message,
    };
    let Some((first_name, first)) = parts.first() else {
        return Err(Error::invalid_setting("shard", "[]", "nothing to merge"));
    };
    let n = first.settings.shard.count;
    let whole = first.settings.with_shard(Shard::WHOLE);
    let mut seen: BTreeMap<u64, &str> = BTreeMap::new();
    for (name, p) in parts {
        let s = p.settings.shard;
        if let Some((field, want, got)) = first_difference(first, p) {
            return Err(bad(
                name,
                format!("{field} = {got} differs from {first_name}'s {want}: the parts come from different surveys"),
            ));
        }
        if let Some(other) = seen.insert(s.index, name) {
            return Err(bad(
                name,
                format!("settings.shard = {s} is given twice (also by {other})"),
            ));
        }
        let in_shard = p.settings.shard_points();
        if p.computed != in_shard {
            return Err(bad(
                name,
                format!(
                    "computed = {}, but shard {s} of this grid has {in_shard} points",
                    p.computed
                ),
            ));
        }
        if p.culled > p.computed {
            return Err(bad(
                name,
                format!("culled = {} exceeds computed = {}", p.culled, p.computed),
            ));
        }
        if let Some(q) = p.points.iter().find(|q| !s.contains(q.index)) {
            return Err(bad(name, format!("points: index {} is not in shard {s}", q.index)));
        }
    }
    if seen.len() as u64 != n {
        // `seen` is sorted by index: the first gap is the first missing shard.
        let missing = (1..=n)
            .zip(seen.keys())
            .find(|(k, i)| k != *i)
            .map_or(seen.len() as u64 + 1, |(k, _)| k);
        return Err(bad(
            first_name,
            format!(
                "settings.shard: shard {missing}/{n} is missing ({} of {n} given)",
                seen.len()
            ),
        ));
    }
    let mut points: Vec<PointBits> = parts.iter().flat_map(|(_, p)| p.points.iter().copied()).collect();
    points.sort_unstable();
    Ok(SurveyResult::new(
        first.kind,
        &first.robot,
        whole,
        parts.iter().map(|(_, p)| p.computed).sum(),
        parts.iter().map(|(_, p)| p.culled).sum(),
        points,
    ))
}
