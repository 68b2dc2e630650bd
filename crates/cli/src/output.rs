//! Tabular output: one table type written as CSV (header + rows, shortest round-trip decimal
//! numbers) or as JSON (an array of objects keyed by column name). Non-finite values are refused
//! except `+∞` where a column allows it (the `inf` frequency of `shipsim section`), which is
//! written `inf` in CSV and as the string `"inf"` in JSON.

use std::fmt::Write as _;

use crate::error::{CliError, CliResult};

/// Output format of tabular commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated values with a header line.
    Csv,
    /// A JSON array of objects, one per row.
    Json,
}

/// A table of numbers with named columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Column names, in output order.
    pub columns: Vec<&'static str>,
    /// Rows; each has one value per column.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// An empty table with the given columns.
    pub fn new(columns: &[&'static str]) -> Self {
        Table {
            columns: columns.to_vec(),
            rows: Vec::new(),
        }
    }

    /// Appends a row, refusing NaN and −∞ (runtime error naming column and row); `+∞` is allowed.
    pub fn push(&mut self, row: Vec<f64>) -> CliResult<()> {
        debug_assert_eq!(row.len(), self.columns.len());
        if let Some((i, v)) = row
            .iter()
            .enumerate()
            .find(|(_, v)| v.is_nan() || **v == f64::NEG_INFINITY)
        {
            return Err(CliError::runtime(format!(
                "internal: computed value {v} in column `{}` of row {} is not a number",
                self.columns[i],
                self.rows.len() + 1
            )));
        }
        self.rows.push(row);
        Ok(())
    }

    /// The table as CSV text (header line, then one line per row, `\n` line ends).
    pub fn to_csv(&self) -> String {
        let mut out = self.columns.join(",");
        out.push('\n');
        for row in &self.rows {
            for (i, v) in row.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                push_number(&mut out, *v);
            }
            out.push('\n');
        }
        out
    }

    /// The table as a JSON array of objects.
    pub fn to_json_value(&self) -> serde_json::Value {
        serde_json::Value::Array(
            self.rows
                .iter()
                .map(|row| {
                    let map = self
                        .columns
                        .iter()
                        .zip(row)
                        .map(|(c, v)| (c.to_string(), number_value(*v)))
                        .collect();
                    serde_json::Value::Object(map)
                })
                .collect(),
        )
    }

    /// The table rendered in `format`.
    pub fn render(&self, format: Format) -> String {
        match format {
            Format::Csv => self.to_csv(),
            Format::Json => json_text(&self.to_json_value()),
        }
    }
}

/// Appends a number in CSV form (`inf` for +∞).
pub fn push_number(out: &mut String, v: f64) {
    if v == f64::INFINITY {
        out.push_str("inf");
    } else {
        let _ = write!(out, "{v}");
    }
}

/// A JSON value of a finite number (or the string `"inf"` for +∞).
pub fn number_value(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v)
        .map(serde_json::Value::Number)
        .unwrap_or_else(|| serde_json::Value::String("inf".to_string()))
}

/// Pretty JSON text with a trailing newline.
pub fn json_text(value: &serde_json::Value) -> String {
    let mut s = serde_json::to_string_pretty(value).unwrap_or_else(|_| "null".to_string());
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_and_json_forms() {
        let mut t = Table::new(&["a", "b"]);
        t.push(vec![1.0, 0.25]).unwrap();
        t.push(vec![f64::INFINITY, -3.5]).unwrap();
        assert_eq!(t.to_csv(), "a,b\n1,0.25\ninf,-3.5\n");
        let j = t.to_json_value();
        assert_eq!(j[0]["b"], 0.25);
        assert_eq!(j[1]["a"], "inf");
        assert!(t.push(vec![f64::NAN, 0.0]).is_err());
    }
}
