//! Range limits of the hull file's numbers (docs/cli.md, "Limits"), checked on the raw TOML
//! before the hull is built: a value like `1e308` is finite, but products of such values are
//! not, and the failure would surface far from its cause (as a non-finite `c35`, or as `mass.mass`
//! for a `displacement`). Here it is reported as the field the user wrote, with the range.
//! Offset points must be exactly `[y, z]`; counts of stations and points are bounded.
//!
//! Syntax and type errors are left to the hull parser, which reports them with line and column.

use toml::Value;

use crate::error::{CliError, CliResult};
use crate::limits::num;

/// Most stations in a hull file (the shipped hulls have 21–41).
pub const MAX_STATIONS: usize = 1000;

/// Most offset points in one station.
pub const MAX_POINTS: usize = 1000;

/// Largest length in a hull file \[m\] (`lpp`, station `x`, offsets, `lcg`, `vcg`, `kyy`).
pub const MAX_LENGTH: f64 = 1e4;

/// Smallest non-zero length accepted in offsets and station positions \[m\]: anything smaller is
/// round-off, not geometry (a subnormal `lpp = 5e-324` made the block coefficient NaN).
pub const MIN_LENGTH: f64 = 1e-9;

/// Accepted ranges of the scalar fields: (dotted name, lowest, highest, unit). A lowest value of
/// 0 means the hull parser's own rule (> 0 or ≥ 0) applies.
pub const RANGES: [(&str, f64, f64, &str); 10] = [
    ("lpp", 0.01, MAX_LENGTH, "m"),
    ("draft", 0.001, 1e3, "m"),
    ("rho", 1.0, 1e5, "kg/m³"),
    ("g", 0.01, 1e3, "m/s²"),
    ("speed_knots", 0.0, 100.0, "kn"),
    ("mass.mass", 1e-3, 1e13, "kg"),
    ("mass.displacement", 1e-6, 1e10, "t"),
    ("mass.lcg", -MAX_LENGTH, MAX_LENGTH, "m"),
    ("mass.vcg", -MAX_LENGTH, MAX_LENGTH, "m"),
    ("mass.kyy", 1e-3, MAX_LENGTH, "m"),
];

/// A station coordinate: 0, or MIN_LENGTH ≤ |v| ≤ MAX_LENGTH.
fn length_ok(v: f64) -> bool {
    v == 0.0 || (v.abs() >= MIN_LENGTH && v.abs() <= MAX_LENGTH)
}

fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Float(f) => Some(*f),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn out_of_range(label: &str, field: &str, value: f64, lo: f64, hi: f64, unit: &str) -> CliError {
    CliError::input(format!(
        "{label}: field `{field}` = {} is out of range: the accepted range is {} to {} {unit}",
        num(value),
        num(lo),
        num(hi)
    ))
}

fn length_error(label: &str, field: &str, value: f64) -> CliError {
    CliError::input(format!(
        "{label}: field `{field}` = {} is out of range: lengths are 0 or between {} and {} m in \
         magnitude",
        num(value),
        num(MIN_LENGTH),
        num(MAX_LENGTH)
    ))
}

/// Checks the hull TOML `text` (named `label` in messages) against the ranges above.
pub fn check(text: &str, label: &str) -> CliResult<()> {
    let Ok(table) = text.parse::<toml::Table>() else {
        return Ok(()); // the hull parser reports the syntax error with its position
    };
    for (field, lo, hi, unit) in RANGES {
        let value = match field.split_once('.') {
            Some((t, k)) => table.get(t).and_then(|m| m.get(k)),
            None => table.get(field),
        };
        if let Some(v) = value.and_then(number) {
            // NaN and ±inf are left to the parser's own finite-number checks.
            if v.is_finite() && (v < lo || v > hi) {
                return Err(out_of_range(label, field, v, lo, hi, unit));
            }
        }
    }
    let Some(Value::Array(stations)) = table.get("station") else {
        return Ok(());
    };
    if stations.len() > MAX_STATIONS {
        return Err(CliError::input(format!(
            "{label}: {} stations; the limit is {MAX_STATIONS}",
            stations.len()
        )));
    }
    for (i, st) in stations.iter().enumerate() {
        if let Some(x) = st.get("x").and_then(number) {
            if x.is_finite() && !length_ok(x) {
                let field = format!("station[{i}].x");
                return Err(length_error(label, &field, x));
            }
        }
        let Some(Value::Array(points)) = st.get("offsets") else {
            continue;
        };
        if points.len() > MAX_POINTS {
            return Err(CliError::input(format!(
                "{label}: field `station[{i}].offsets` has {} points; the limit is {MAX_POINTS}",
                points.len()
            )));
        }
        for (j, p) in points.iter().enumerate() {
            let Value::Array(pair) = p else { continue };
            if pair.len() != 2 {
                return Err(CliError::input(format!(
                    "{label}: field `station[{i}].offsets[{j}]` has {} value(s); an offset point \
                     is exactly [y, z]",
                    pair.len()
                )));
            }
            for (v, name) in pair.iter().zip(["y", "z"]) {
                if let Some(v) = number(v) {
                    if v.is_finite() && !length_ok(v) {
                        let field = format!("station[{i}].offsets[{j}].{name}");
                        return Err(length_error(label, &field, v));
                    }
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        check(text, "h.toml").unwrap_err().error.to_string()
    }

    #[test]
    fn ranges_and_arity() {
        assert!(err("lpp = 1e308").contains("field `lpp` = 1.000e308"));
        assert!(err("[mass]\ndisplacement = 1e308").contains("`mass.displacement`"));
        assert!(err("[[station]]\nx = 0\noffsets = [[0, 1, 2]]").contains("offsets[0]` has 3"));
        assert!(err("[[station]]\nx = 0\noffsets = [[0, 1e300]]").contains("offsets[0].z"));
        assert!(check("lpp = 100\n[mass]\nkyy = 25", "h").is_ok());
        assert!(err("lpp = 5e-324").contains("`lpp`"));
        assert!(err("[[station]]\nx = 0\noffsets = [[0, 1e-12]]").contains("offsets[0].z"));
        assert!(check("not toml ==", "h").is_ok());
        for (_, text) in crate::input::SHIPPED.iter().map(|s| (s.0, s.2)) {
            assert!(check(text, "shipped").is_ok());
        }
    }
}
