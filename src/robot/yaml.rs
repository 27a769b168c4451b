//! ROS-Industrial opw_kinematics parameter YAML (the format of the `config/opw_parameters_*.yaml`
//! files of ROS-Industrial's support packages, read by moveit_opw_kinematics_plugin and
//! rs-opw-kinematics):
//!
//! ```yaml
//! opw_kinematics_geometric_parameters:
//!   a1: 0.025
//!   a2: -0.035
//!   b: 0.0
//!   c1: 0.400
//!   c2: 0.315
//!   c3: 0.365
//!   c4: 0.080
//! opw_kinematics_joint_offsets: [0.0, deg(-90.0), 0.0, 0.0, 0.0, 0.0]
//! opw_kinematics_joint_sign_corrections: [-1, 1, 1, -1, 1, -1]
//! ```
//!
//! Lengths in metres; offsets in radians, or as rosparam's `deg(x)` / `rad(x)` (with `x` a number
//! or an expression of numbers and `pi` in `+ - * /` and parentheses). Offsets default to 0 and
//! signs to 1. rs-opw-kinematics' additions are read too: `dof` (top level or among the geometric
//! parameters; only 6) and `constraints: {from: [...], to: [...]}` (joint limits, same angle
//! forms). Every other key is an error.

use std::path::Path;

use serde::Deserialize;
use serde_norway::Value;

use super::{JointLimit, OpwParameters, Provenance, Rates, Robot};
use crate::error::{Error, Result};

impl Robot {
    /// Parses a ROS-Industrial opw_kinematics parameter YAML (`opw_kinematics_geometric_parameters`
    /// with `a1, a2, b, c1, c2, c3, c4`; optional `opw_kinematics_joint_offsets` and
    /// `opw_kinematics_joint_sign_corrections`, six each; numbers or rosparam's `deg(x)` / `rad(x)`);
    /// `origin` names it in errors and, by its file stem, names the robot. The optional `dof: 6` and
    /// rs-opw-kinematics' `constraints: {from: [...], to: [...]}` (joint limits) are read too.
    ///
    /// # Errors
    /// [`Error::RobotFile`] naming the key for a missing parameter, an unknown key, a wrong count, a
    /// value that is not a number, a YAML syntax error (with its line); then the errors of
    /// [`Robot::from_opw`].
    ///
    /// # Example
    /// ```
    /// let yaml = "opw_kinematics_geometric_parameters: {a1: 0.1, a2: -0.135, b: 0, c1: 0.615, c2: 0.705, c3: 0.755, c4: 0.085}\n\
    ///             opw_kinematics_joint_offsets: [0, 0, deg(-90), 0, 0, 0]\n";
    /// let r = ikpath::robot::Robot::from_yaml_str(yaml, "irb2400.yaml").unwrap();
    /// assert_eq!(r.name(), "irb2400");
    /// assert!((r.opw().offsets[2] + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Robot> {
        parse(text, origin)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Root {
    opw_kinematics_geometric_parameters: Geometric,
    opw_kinematics_joint_offsets: Option<Vec<Value>>,
    opw_kinematics_joint_sign_corrections: Option<Vec<Value>>,
    dof: Option<Value>,
    constraints: Option<Constraints>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Geometric {
    a1: f64,
    a2: f64,
    b: f64,
    c1: f64,
    c2: f64,
    c3: f64,
    c4: f64,
    dof: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Constraints {
    from: Vec<Value>,
    to: Vec<Value>,
}

/// See [`Robot::from_yaml_str`].
fn parse(text: &str, origin: &str) -> Result<Robot> {
    let text = crate::fsio::strip_bom(text);
    let err = |message: String| Error::RobotFile {
        path: origin.to_string(),
        message,
    };
    let root: Root = serde_norway::from_str(text).map_err(|e| err(e.to_string()))?;
    for (key, dof) in [
        ("dof", &root.dof),
        (
            "opw_kinematics_geometric_parameters.dof",
            &root.opw_kinematics_geometric_parameters.dof,
        ),
    ] {
        if let Some(v) = dof {
            if v.as_i64() != Some(6) {
                return Err(err(format!(
                    "{key} = {}: ikpath solves six-axis arms (dof: 6)",
                    show(v)
                )));
            }
        }
    }
    let six_angles = |key: &str, values: &Option<Vec<Value>>, default: f64| -> Result<[f64; 6]> {
        let Some(values) = values else {
            return Ok([default; 6]);
        };
        if values.len() != 6 {
            return Err(err(format!("{key}: expected 6 values, found {}", values.len())));
        }
        let mut out = [0.0; 6];
        for (i, v) in values.iter().enumerate() {
            out[i] = angle(v).map_err(|m| err(format!("{key}[{i}] = {}: {m}", show(v))))?;
        }
        Ok(out)
    };
    let offsets = six_angles("opw_kinematics_joint_offsets", &root.opw_kinematics_joint_offsets, 0.0)?;
    let mut sign_corrections = [1i8; 6];
    if let Some(values) = &root.opw_kinematics_joint_sign_corrections {
        let key = "opw_kinematics_joint_sign_corrections";
        if values.len() != 6 {
            return Err(err(format!("{key}: expected 6 values, found {}", values.len())));
        }
        for (i, v) in values.iter().enumerate() {
            sign_corrections[i] = match v.as_i64() {
                Some(1) => 1,
                Some(-1) => -1,
                _ => return Err(err(format!("{key}[{i}] = {}: a sign correction is 1 or -1", show(v)))),
            };
        }
    }
    let limits = match &root.constraints {
        None => [JointLimit::NONE; 6],
        Some(c) => {
            let from = six_angles("constraints.from", &Some(c.from.clone()), 0.0)?;
            let to = six_angles("constraints.to", &Some(c.to.clone()), 0.0)?;
            std::array::from_fn(|i| JointLimit {
                min: from[i],
                max: to[i],
            })
        }
    };
    let g = &root.opw_kinematics_geometric_parameters;
    let opw = OpwParameters {
        a1: g.a1,
        a2: g.a2,
        b: g.b,
        c1: g.c1,
        c2: g.c2,
        c3: g.c3,
        c4: g.c4,
        offsets,
        sign_corrections,
    };
    let name = Path::new(origin)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or(origin)
        .to_string();
    let source = format!("{origin} (ROS-Industrial opw_kinematics parameters)");
    let robot = Robot::from_opw(&name, &source, opw, limits, Rates::default()).map_err(|e| err(e.to_string()))?;
    let provenance = Provenance {
        geometry: Some(source),
        limits: root.constraints.as_ref().map(|_| format!("{origin}: constraints")),
        ..Default::default()
    };
    Ok(robot.with_provenance(&name, provenance))
}

/// A YAML value in an error message.
fn show(v: &Value) -> String {
    match v {
        Value::String(s) => format!("'{s}'"),
        Value::Number(n) => n.to_string(),
        Value::Bool(b) => b.to_string(),
        Value::Null => "null".into(),
        _ => "a collection".into(),
    }
}

/// An angle, radians: a number, or `deg(expr)` / `rad(expr)`.
fn angle(v: &Value) -> std::result::Result<f64, String> {
    match v {
        Value::Number(n) => n.as_f64().ok_or_else(|| "not a number".to_string()),
        Value::String(s) => {
            let t = s.trim();
            let (scale, inner) = if let Some(x) = t.strip_prefix("deg(").and_then(|x| x.strip_suffix(')')) {
                (std::f64::consts::PI / 180.0, x)
            } else if let Some(x) = t.strip_prefix("rad(").and_then(|x| x.strip_suffix(')')) {
                (1.0, x)
            } else {
                return Err("expected a number, deg(x) or rad(x)".into());
            };
            let x = Expr::new(inner).parse()?;
            if !x.is_finite() {
                return Err("not a finite number".into());
            }
            Ok(x * scale)
        }
        _ => Err("expected a number, deg(x) or rad(x)".into()),
    }
}

/// The arithmetic rosparam evaluates inside `deg()` / `rad()`: numbers, `pi`, `+ - * /`, unary
/// minus and parentheses (a recursive-descent parser over the bytes; nesting is capped).
struct Expr<'a> {
    s: &'a [u8],
    at: usize,
    depth: usize,
}

impl<'a> Expr<'a> {
    /// The deepest nesting of parentheses and unary signs accepted.
    const MAX_DEPTH: usize = 32;

    fn new(s: &'a str) -> Expr<'a> {
        Expr {
            s: s.as_bytes(),
            at: 0,
            depth: 0,
        }
    }

    fn parse(mut self) -> std::result::Result<f64, String> {
        let v = self.sum()?;
        self.skip();
        if self.at != self.s.len() {
            return Err(format!("unexpected '{}' in the expression", self.s[self.at] as char));
        }
        Ok(v)
    }

    fn skip(&mut self) {
        while self.at < self.s.len() && self.s[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip();
        self.s.get(self.at).copied()
    }

    fn sum(&mut self) -> std::result::Result<f64, String> {
        let mut v = self.product()?;
        while let Some(op @ (b'+' | b'-')) = self.peek() {
            self.at += 1;
            let r = self.product()?;
            v = if op == b'+' { v + r } else { v - r };
        }
        Ok(v)
    }

    fn product(&mut self) -> std::result::Result<f64, String> {
        let mut v = self.unary()?;
        while let Some(op @ (b'*' | b'/')) = self.peek() {
            self.at += 1;
            let r = self.unary()?;
            v = if op == b'*' { v * r } else { v / r };
        }
        Ok(v)
    }

    fn unary(&mut self) -> std::result::Result<f64, String> {
        self.depth += 1;
        if self.depth > Self::MAX_DEPTH {
            return Err("expression nested too deeply".into());
        }
        let v = match self.peek() {
            Some(b'-') => {
                self.at += 1;
                -self.unary()?
            }
            Some(b'+') => {
                self.at += 1;
                self.unary()?
            }
            Some(b'(') => {
                self.at += 1;
                let v = self.sum()?;
                if self.peek() != Some(b')') {
                    return Err("missing ')' in the expression".into());
                }
                self.at += 1;
                v
            }
            Some(_) => self.atom()?,
            None => return Err("empty expression".into()),
        };
        self.depth -= 1;
        Ok(v)
    }

    fn atom(&mut self) -> std::result::Result<f64, String> {
        let start = self.at;
        if self.s[self.at..].starts_with(b"pi") {
            self.at += 2;
            return Ok(std::f64::consts::PI);
        }
        while self.at < self.s.len() {
            let c = self.s[self.at];
            let exponent_sign =
                (c == b'-' || c == b'+') && self.at > start && matches!(self.s[self.at - 1], b'e' | b'E');
            if c.is_ascii_digit() || c == b'.' || c == b'e' || c == b'E' || exponent_sign {
                self.at += 1;
            } else {
                break;
            }
        }
        let text = std::str::from_utf8(&self.s[start..self.at]).unwrap_or("");
        text.parse::<f64>()
            .map_err(|_| format!("'{}' is not a number", String::from_utf8_lossy(&self.s[start..])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_in_rosparam_forms() {
        let s = |x: &str| Value::String(x.into());
        let d = std::f64::consts::PI / 180.0;
        assert_eq!(angle(&s("deg(-90.0)")).unwrap(), -90.0 * d);
        assert_eq!(angle(&s("deg(180)")).unwrap(), 180.0 * d);
        assert_eq!(angle(&s("rad(pi/2)")).unwrap(), std::f64::consts::FRAC_PI_2);
        assert_eq!(angle(&s(" rad( -pi / 2 ) ")).unwrap(), -std::f64::consts::FRAC_PI_2);
        assert_eq!(
            angle(&s("rad(2*(pi - 1))")).unwrap(),
            2.0 * (std::f64::consts::PI - 1.0)
        );
        assert_eq!(angle(&s("deg(1e1)")).unwrap(), 10.0 * d);
        assert_eq!(angle(&s("deg(1.5e-1)")).unwrap(), 0.15 * d);
        assert_eq!(angle(&Value::Number(1.into())).unwrap(), 1.0);
        for bad in [
            "deg()",
            "deg(90",
            "90",
            "deg(x)",
            "rad(pi pi)",
            "deg(1/0)",
            "grad(5)",
            "rad(((((((((((((((((((((((((((((((((1)))))))))))))))))))))))))))))))))",
        ] {
            assert!(angle(&s(bad)).is_err(), "{bad}");
        }
    }
}
