//! Deterministic tables: one definition, written as Markdown, CSV and JSON.
//!
//! Every number in a report goes through [`num`] or [`int`], so the same inputs give the same bytes
//! (fixed decimals, no `-0.000`, never `NaN`: a missing value is written as an em dash in Markdown and
//! an empty field in CSV).

use std::fmt::Write as _;

use serde::Serialize;

/// One table cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Cell {
    /// Text.
    Text(String),
    /// An integer.
    Int(i64),
    /// A number with a fixed number of decimals.
    Num {
        /// The value.
        value: f64,
        /// Decimals when written.
        #[serde(skip)]
        decimals: usize,
    },
    /// No value (not applicable or unknown).
    Missing,
}

/// A text cell.
pub fn text(s: impl Into<String>) -> Cell {
    Cell::Text(s.into())
}

/// An integer cell.
pub fn int(v: impl TryInto<i64>) -> Cell {
    v.try_into().map_or(Cell::Missing, Cell::Int)
}

/// A number cell with fixed decimals; non-finite values become [`Cell::Missing`].
pub fn num(v: f64, decimals: usize) -> Cell {
    if v.is_finite() {
        Cell::Num { value: v, decimals }
    } else {
        Cell::Missing
    }
}

/// An optional number.
pub fn opt_num(v: Option<f64>, decimals: usize) -> Cell {
    v.map_or(Cell::Missing, |v| num(v, decimals))
}

/// An optional integer.
pub fn opt_int(v: Option<usize>) -> Cell {
    v.map_or(Cell::Missing, int)
}

/// Formats a float with fixed decimals, writing negative zero as zero.
pub fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

impl Cell {
    fn render(&self, missing: &str) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Int(v) => v.to_string(),
            Cell::Num { value, decimals } => fixed(*value, *decimals),
            Cell::Missing => missing.to_string(),
        }
    }
}

/// A table with a header row.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows, each as long as the header.
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new(header: &[&str]) -> Table {
        Table {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row (padded or cut to the header's width).
    pub fn push(&mut self, mut row: Vec<Cell>) {
        row.resize(self.header.len(), Cell::Missing);
        self.rows.push(row);
    }

    /// GitHub-flavoured Markdown.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let esc = |c: String| c.replace('|', "\\|");
        let _ = writeln!(
            s,
            "| {} |",
            self.header
                .iter()
                .map(|h| esc(h.clone()))
                .collect::<Vec<_>>()
                .join(" | ")
        );
        let _ = writeln!(
            s,
            "|{}|",
            self.header.iter().map(|_| "---").collect::<Vec<_>>().join("|")
        );
        for r in &self.rows {
            let _ = writeln!(
                s,
                "| {} |",
                r.iter().map(|c| esc(c.render("—"))).collect::<Vec<_>>().join(" | ")
            );
        }
        s
    }

    /// CSV with a header line (RFC 4180 quoting where needed).
    pub fn csv(&self) -> String {
        let q = |c: String| {
            if c.contains([',', '"', '\n']) {
                format!("\"{}\"", c.replace('"', "\"\""))
            } else {
                c
            }
        };
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{}",
            self.header.iter().map(|h| q(h.clone())).collect::<Vec<_>>().join(",")
        );
        for r in &self.rows {
            let _ = writeln!(s, "{}", r.iter().map(|c| q(c.render(""))).collect::<Vec<_>>().join(","));
        }
        s
    }

    /// JSON: an array of objects from column name to value (numbers rounded to their decimals,
    /// missing values as `null`).
    pub fn json(&self) -> serde_json::Value {
        let rows = self
            .rows
            .iter()
            .map(|r| {
                let mut m = serde_json::Map::new();
                for (h, c) in self.header.iter().zip(r) {
                    let v = match c {
                        Cell::Text(s) => serde_json::Value::String(s.clone()),
                        Cell::Int(v) => serde_json::Value::from(*v),
                        Cell::Num { value, decimals } => fixed(*value, *decimals)
                            .parse::<f64>()
                            .ok()
                            .and_then(serde_json::Number::from_f64)
                            .map_or(serde_json::Value::Null, serde_json::Value::Number),
                        Cell::Missing => serde_json::Value::Null,
                    };
                    m.insert(h.clone(), v);
                }
                serde_json::Value::Object(m)
            })
            .collect();
        serde_json::Value::Array(rows)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_writes_no_negative_zero() {
        assert_eq!(fixed(-0.0001, 3), "0.000");
        assert_eq!(fixed(2.5, 1), "2.5");
        assert_eq!(fixed(-2.5, 1), "-2.5");
    }

    #[test]
    fn formats_agree_and_escape() {
        let mut t = Table::new(&["a", "b|c", "d"]);
        t.push(vec![text("x,y"), num(-0.0, 2), Cell::Missing]);
        t.push(vec![int(3usize), num(1.23456, 3)]);
        assert_eq!(t.markdown().lines().nth(2).unwrap(), "| x,y | 0.00 | — |");
        assert_eq!(t.csv().lines().nth(1).unwrap(), "\"x,y\",0.00,");
        assert_eq!(t.json()[1]["b|c"], serde_json::json!(1.235));
        assert!(t.json()[1]["d"].is_null());
    }
}
