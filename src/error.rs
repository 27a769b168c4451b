//! The one error type of ikpath.
//!
//! `Err` means "the call was malformed": a non-finite number, a bad file, an impossible setting. A
//! mathematical outcome (no IK solution, an uncovered path point, an infeasible QP) is never an error;
//! it is a status in the result.

use thiserror::Error;

/// Everything that can go wrong when calling ikpath. Fields carry the numbers and names needed to
/// find the problem; `Display` is a one-line message suitable for a command line.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    /// An input number is NaN or infinite.
    #[error("{}[{index}] is not finite ({value})", clip(what, 60))]
    NonFinite {
        /// What the number is (for example `"pose.position"`, `"joints"`).
        what: String,
        /// Its index inside that input (0-based).
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// A robot description lies outside the class the analytic solver supports.
    #[error(
        "joint {joint}: DH {field} = {value} is not supported (the analytic solver needs {})",
        clip(expected, 150)
    )]
    UnsupportedStructure {
        /// 1-based joint (DH row) number.
        joint: usize,
        /// The DH entry: `"a"`, `"alpha"`, `"d"`.
        field: &'static str,
        /// Its value (metres or radians).
        value: f64,
        /// What the solver requires there, in words.
        expected: String,
    },
    /// A joint's limits are inverted or not numbers.
    #[error("joint {joint}: limits min = {min} > max = {max}")]
    InvalidLimits {
        /// 1-based joint number.
        joint: usize,
        /// Lower limit (radians).
        min: f64,
        /// Upper limit (radians).
        max: f64,
    },
    /// A robot name is neither a preset nor a readable file.
    #[error(
        "unknown robot preset '{}' (presets: {}); a robot file is .toml, .yaml or .urdf",
        clip(name, 60),
        clip(known, 100)
    )]
    UnknownPreset {
        /// The name given.
        name: String,
        /// The preset names.
        known: String,
    },
    /// A robot file could not be parsed or validated.
    #[error("{}: {}", clip(path, 100), clip(message, 190))]
    RobotFile {
        /// The file.
        path: String,
        /// What is wrong, with the line or field where known.
        message: String,
    },
    /// A path file (CSV or JSON) is malformed.
    #[error("{}:{line}:{column}: {}", clip(path, 100), clip(message, 170))]
    PathFile {
        /// The file.
        path: String,
        /// 1-based line (0 when the error is not tied to a line).
        line: usize,
        /// 1-based column (0 when the error is not tied to a column).
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// Any other input file (availability JSON, scenario TOML, plan file, shard file) is malformed.
    #[error("{}: {}", clip(path, 100), clip(message, 190))]
    InputFile {
        /// The file.
        path: String,
        /// What is wrong, naming the line or field.
        message: String,
    },
    /// A setting is out of its domain.
    #[error("invalid setting {} = {}: {}", clip(field, 50), clip(value, 60), clip(reason, 160))]
    InvalidSetting {
        /// The field name, as written in settings and on the command line.
        field: String,
        /// The value given, formatted.
        value: String,
        /// Why it is invalid.
        reason: String,
    },
    /// The robot lacks a rate limit that timing a trajectory needs (velocity and acceleration
    /// limits per joint; jerk limits are optional).
    #[error(
        "robot {}: no {field} in its description: a trajectory cannot be timed without velocity and acceleration limits (give {field} for every joint, or a MoveIt joint_limits.yaml: --joint-limits FILE)",
        one_line(robot)
    )]
    MissingRates {
        /// The robot's name.
        robot: String,
        /// The missing field, as written in robot files (`max_velocity`, `max_acceleration`).
        field: &'static str,
    },
    /// The motion generator (Ruckig) refused a motion between two valid joint states. Reported
    /// with its result code, never a panic; with validated limits and finite joint values this
    /// does not happen.
    #[error("ruckig failed (result {code}) on the motion {what}")]
    MotionGenerator {
        /// Ruckig's result code (negative: an error).
        code: i32,
        /// Which motion, with its end points.
        what: String,
    },
    /// A mesh a robot file refers to is not found: the reference and every place it was looked for
    /// (they do not fit the 190 characters of a [`Error::RobotFile`] message).
    #[error(
        "{}: {}: mesh '{}' not found; looked in {}",
        clip(file, 50),
        clip(element, 40),
        clip(uri, 80),
        clip(searched, 100)
    )]
    MeshNotFound {
        /// The robot file (URDF).
        file: String,
        /// The element that refers to it (`link 'link_1' collision 1`).
        element: String,
        /// The reference as written (`package://...`, `file://...`, a name).
        uri: String,
        /// The places searched, in order.
        searched: String,
    },
    /// A file could not be read or written.
    #[error("{}: {}", clip(path, 100), clip(&cause.to_string(), 190))]
    Io {
        /// The file.
        path: String,
        /// The underlying I/O error.
        cause: std::io::Error,
    },
}

impl Error {
    /// The error of a setting outside its domain: [`Error::InvalidSetting`] naming the field, the
    /// value as given and why it is refused. Every settings type's `validate()` builds its errors
    /// with this one constructor.
    ///
    /// # Example
    /// ```
    /// let e = ikpath::Error::invalid_setting("speed", -1.0, "must be positive");
    /// assert_eq!(e.to_string(), "invalid setting speed = -1: must be positive");
    /// ```
    pub fn invalid_setting(
        field: impl Into<String>,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Error {
        Error::InvalidSetting {
            field: field.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

/// Shorthand for `Result<T, ikpath::Error>`.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that every value is finite; names the first offender.
///
/// # Errors
/// [`Error::NonFinite`] naming `what` and the index of the first NaN or infinite value.
pub fn check_finite(what: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(index) => Err(Error::NonFinite {
            what: what.to_string(),
            index,
            value: values[index],
        }),
    }
}

/// `s` with every control character (newline, carriage return, tab, ...) written as its Rust escape
/// (`\n`, `\r`, `\t`, `\u{..}`), so that an error's `Display` stays one line whatever the input
/// file held: messages quote names, labels and values taken from the file (a JSON key or a TOML
/// string may contain an escaped newline; found by the availability_json fuzz target).
pub fn one_line(s: &str) -> std::borrow::Cow<'_, str> {
    if s.chars().any(char::is_control) {
        s.chars()
            .map(|c| {
                if c.is_control() {
                    c.escape_default().to_string()
                } else {
                    c.to_string()
                }
            })
            .collect::<String>()
            .into()
    } else {
        s.into()
    }
}

/// `s` on one line ([`one_line`]) and at most `max` characters: a longer text keeps its first two
/// thirds and its end, joined by `...`, so that a message quoting an 18 MB value or a line of
/// zeros still fits a terminal line and still starts with the file, line and field it names
/// ([`crate::tol::MAX_MESSAGE_CHARS`] bounds a whole message).
///
/// # Example
/// ```
/// use ikpath::tol::clip;
/// assert_eq!(clip("short", 10), "short");
/// let long = "0".repeat(1000);
/// let c = clip(&long, 40);
/// assert_eq!(c.chars().count(), 40);
/// assert!(c.contains("..."));
/// assert_eq!(clip("a\nb", 10), "a\\nb");
/// ```
pub fn clip(s: &str, max: usize) -> std::borrow::Cow<'_, str> {
    let s = one_line(s);
    let n = s.chars().count();
    if n <= max {
        return s;
    }
    const DOTS: &str = "...";
    let keep = max.saturating_sub(DOTS.len());
    let head = keep * 2 / 3;
    let tail = keep - head;
    let mut out: String = s.chars().take(head).collect();
    out.push_str(DOTS);
    out.extend(s.chars().skip(n - tail));
    out.into()
}

#[cfg(test)]
mod doc_examples {
    #[test]
    fn check_finite_182() {
        assert!(super::check_finite("joints", &[0.0, 1.0]).is_ok());
        assert!(super::check_finite("joints", &[0.0, f64::NAN]).is_err());
    }
    #[test]
    fn one_line_203() {
        assert_eq!(super::one_line("a\nb"), "a\\nb");
        assert_eq!(super::one_line("plain"), "plain");
    }
}
