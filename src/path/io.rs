//! Reading and writing paths: CSV (`x,y,z,roll,pitch,yaw` per row, metres and radians, one header
//! line) and JSON ([`super::PathRecord`]).
//!
//! Bad input is an [`Error::PathFile`] naming the file, the 1-based line and the 1-based column (for
//! CSV the column is the field number, 1 = `x` .. 6 = `yaw`); nothing is silently skipped. The one
//! exception is a single trailing newline at the end of the file.

use std::path::Path as FsPath;

use crate::error::{Error, Result};
use crate::path::{PathRecord, ToolPath};
use crate::pose::Pose;
use crate::tol::MAX_POINTS;

/// The CSV header line, exactly.
pub const CSV_HEADER: &str = "x,y,z,roll,pitch,yaw";

const COLUMNS: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];

fn file_error(origin: &str, line: usize, column: usize, message: impl Into<String>) -> Error {
    Error::PathFile {
        path: origin.to_string(),
        line,
        column,
        message: message.into(),
    }
}

fn name_of(origin: &str) -> String {
    FsPath::new(origin)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| origin.to_string())
}

/// Parses CSV text (see the module docs); `origin` names the file in errors and the path.
///
/// # Errors
/// [`Error::PathFile`] for a missing or repeated header, a wrong column count, a field that is not a
/// number or not finite, an empty line, fewer than 2 points or more than
/// [`crate::tol::MAX_POINTS`]. A leading byte-order mark is ignored.
///
/// # Example
/// ```
/// use ikpath::path::io::parse_csv;
/// let p = parse_csv("x,y,z,roll,pitch,yaw\n0.5,0,0.6,0,0,0\n0.5,0.1,0.6,0,0,0.1\n", "mem.csv").unwrap();
/// assert_eq!(p.len(), 2);
/// let e = parse_csv("x,y,z,roll,pitch,yaw\n0.5,0,0.6,0,0,0\n0.5,0.1,oops,0,0,0\n", "mem.csv").unwrap_err();
/// assert_eq!(e.to_string(), "mem.csv:3:3: z = 'oops' is not a number");
/// ```
pub fn parse_csv(text: &str, origin: &str) -> Result<ToolPath> {
    let text = crate::fsio::strip_bom(text);
    let body = text.strip_suffix('\n').unwrap_or(text);
    // More lines than points a path may have: refused before any is parsed.
    let lines = body.bytes().filter(|&b| b == b'\n').count() + 1;
    if lines > MAX_POINTS + 1 {
        return Err(file_error(
            origin,
            MAX_POINTS + 2,
            1,
            format!("{} lines: more than {MAX_POINTS} points (tol::MAX_POINTS)", lines),
        ));
    }
    let mut poses = Vec::new();
    let mut last_line = 0;
    for (k, raw) in body.split('\n').enumerate() {
        let line = k + 1;
        last_line = line;
        let row = raw.strip_suffix('\r').unwrap_or(raw);
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        let is_header = fields
            .iter()
            .map(|f| f.to_ascii_lowercase())
            .eq(COLUMNS.iter().map(|c| c.to_string()));
        if line == 1 {
            if !is_header {
                return Err(file_error(
                    origin,
                    1,
                    1,
                    format!("expected the header line '{CSV_HEADER}'"),
                ));
            }
            continue;
        }
        if is_header {
            return Err(file_error(origin, line, 1, "duplicate header line"));
        }
        if row.trim().is_empty() {
            return Err(file_error(origin, line, 1, "empty line"));
        }
        if poses.len() == MAX_POINTS {
            return Err(file_error(
                origin,
                line,
                1,
                format!("more than {MAX_POINTS} points (tol::MAX_POINTS)"),
            ));
        }
        if fields.len() != 6 {
            return Err(file_error(
                origin,
                line,
                fields.len().min(6) + 1,
                format!("expected 6 columns ({CSV_HEADER}), found {}", fields.len()),
            ));
        }
        let mut v = [0.0; 6];
        for (c, f) in fields.iter().enumerate() {
            let x: f64 = f
                .parse()
                .map_err(|_| file_error(origin, line, c + 1, format!("{} = '{f}' is not a number", COLUMNS[c])))?;
            if !x.is_finite() {
                return Err(file_error(
                    origin,
                    line,
                    c + 1,
                    format!("{} = '{f}' is not finite", COLUMNS[c]),
                ));
            }
            v[c] = x;
        }
        poses.push(Pose::from_xyz_rpy([v[0], v[1], v[2]], [v[3], v[4], v[5]])?);
    }
    if poses.len() < 2 {
        return Err(file_error(
            origin,
            last_line,
            1,
            format!("a path needs at least 2 points, found {}", poses.len()),
        ));
    }
    ToolPath::new(&name_of(origin), poses)
}

/// The CSV text of a path: the header, then one row per point, each number in Rust's shortest
/// round-trip form. The numbers read back exactly; the pose rebuilt from roll, pitch, yaw matches the
/// original rotation to a few ulps (the rotation matrix is what a [`ToolPath`] stores).
///
/// # Example
/// ```
/// use ikpath::path::{experiments::experiment, io::{parse_csv, to_csv}};
/// let p = experiment(1, 20).unwrap();
/// let q = parse_csv(&to_csv(&p), "x.csv").unwrap();
/// for (a, b) in p.poses().iter().zip(q.poses()) {
///     let (dp, dr) = a.distance(b);
///     assert!(dp == 0.0 && dr < 1e-12);
/// }
/// ```
pub fn to_csv(path: &ToolPath) -> String {
    let mut s = String::with_capacity(64 * (path.len() + 1));
    s.push_str(CSV_HEADER);
    s.push('\n');
    for r in path.records() {
        let v = [
            r.position[0],
            r.position[1],
            r.position[2],
            r.rpy[0],
            r.rpy[1],
            r.rpy[2],
        ];
        s.push_str(&v.map(|x| format!("{x:?}")).join(","));
        s.push('\n');
    }
    s
}

/// Parses JSON text in the [`PathRecord`] form; `origin` names the file in errors.
///
/// # Errors
/// [`Error::PathFile`] with serde's line and column for malformed JSON, unknown or repeated fields,
/// out-of-range numbers or more than [`crate::tol::MAX_POINTS`] points (refused as they are read,
/// before more are allocated); with the line 0 / column 0 convention ("not tied to a line") when the
/// document is well-formed but has fewer than 2 points.
///
/// # Example
/// ```
/// use ikpath::path::io::parse_json;
/// let t = r#"{"points": [{"position": [0.5, 0, 0.6], "rpy": [0, 0, 0]}, {"position": [0.5, 0.1, 0.6], "rpy": [0, 0, 0]}]}"#;
/// assert_eq!(parse_json(t, "p.json").unwrap().len(), 2);
/// assert!(parse_json(r#"{"points": [1]}"#, "p.json").unwrap_err().to_string().starts_with("p.json:1:"));
/// ```
pub fn parse_json(text: &str, origin: &str) -> Result<ToolPath> {
    let text = crate::fsio::strip_bom(text);
    let rec: PathRecord =
        serde_json::from_str(text).map_err(|e| file_error(origin, e.line(), e.column(), e.to_string()))?;
    if rec.points.len() < 2 {
        return Err(file_error(
            origin,
            0,
            0,
            format!("points: a path needs at least 2 points, found {}", rec.points.len()),
        ));
    }
    let mut poses = Vec::with_capacity(rec.points.len());
    for (i, p) in rec.points.iter().enumerate() {
        let pose =
            Pose::from_xyz_rpy(p.position, p.rpy).map_err(|e| file_error(origin, 0, 0, format!("points[{i}]: {e}")))?;
        poses.push(pose);
    }
    let name = if rec.name.is_empty() { name_of(origin) } else { rec.name };
    ToolPath::new(&name, poses)?
        .with_tool_axis(rec.tool_axis_free)
        .map_err(|e| file_error(origin, 0, 0, e.to_string()))
}

/// The JSON text of a path ([`PathRecord`], pretty-printed).
///
/// # Example
/// ```
/// use ikpath::path::{experiments::experiment, io::{parse_json, to_json}};
/// let p = experiment(2, 20).unwrap();
/// let q = parse_json(&to_json(&p), "x.json").unwrap();
/// assert!(p.poses().iter().zip(q.poses()).all(|(a, b)| a.distance(b).1 < 1e-12));
/// ```
pub fn to_json(path: &ToolPath) -> String {
    let rec = PathRecord {
        name: path.name().to_string(),
        tool_axis_free: path.tool_axis(),
        points: path.records(),
    };
    serde_json::to_string_pretty(&rec).expect("a path record is always serialisable")
}

/// Reads a path file: JSON when the name ends in `.json`, CSV otherwise.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; the parse errors of [`parse_csv`] / [`parse_json`].
///
/// # Example
/// ```
/// let dir = std::env::temp_dir().join("ikpath-doc-read-path.csv");
/// let p = ikpath::path::experiments::experiment(3, 20).unwrap();
/// ikpath::path::io::write(&p, &dir).unwrap();
/// assert_eq!(ikpath::path::io::read(&dir).unwrap().len(), p.len());
/// ```
pub fn read(file: impl AsRef<FsPath>) -> Result<ToolPath> {
    let file = file.as_ref();
    let origin = file.display().to_string();
    let text = crate::fsio::read_text(file)?;
    if is_json(file) {
        parse_json(&text, &origin)
    } else {
        parse_csv(&text, &origin)
    }
}

/// Writes a path file: JSON when the name ends in `.json`, CSV otherwise; atomically
/// ([`crate::fsio::write_file`]: a failure leaves an existing file as it was).
///
/// # Errors
/// [`Error::Io`] when the file cannot be written.
pub fn write(path: &ToolPath, file: impl AsRef<FsPath>) -> Result<()> {
    let file = file.as_ref();
    let text = if is_json(file) { to_json(path) } else { to_csv(path) };
    crate::fsio::write_file(file, text.as_bytes())
}

fn is_json(file: &FsPath) -> bool {
    file.extension().is_some_and(|e| e.eq_ignore_ascii_case("json"))
}
