//! Parsing of value lists used on the command line and in sweeps.
//!
//! A *SPEC* is one of
//! * `A:B:N` — `N` values evenly spaced from `A` to `B`, both ends included (`N ≥ 1`; `N = 1`
//!   requires `A = B`);
//! * a comma-separated list `v1,v2,…` of numbers, in the order given;
//! * `inf` (also accepted as a list entry) → [`f64::INFINITY`], used for the infinite-frequency
//!   added mass of a section;
//! * lists may mix the forms: `inf,0.5:3:6` is ∞ followed by six values.
//!
//! Values carry no unit here; the caller decides (rad/s for frequencies, – for λ/L). Only finite
//! numbers and `inf` are accepted: `nan`, `-inf` and empty entries are errors, so no NaN can enter
//! a computation through a SPEC.

use thiserror::Error;

/// Why a SPEC could not be parsed. Every variant carries the whole SPEC and the offending part.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpecError {
    /// The SPEC is empty or blank.
    #[error("empty value SPEC (expected `A:B:N`, a comma-separated list, or `inf`)")]
    Empty,
    /// An entry is not a number.
    #[error("value SPEC `{spec}`: `{token}` is not a number")]
    NotANumber {
        /// The whole SPEC.
        spec: String,
        /// The offending entry.
        token: String,
    },
    /// An entry is a number but not finite (NaN or −∞), or a range end is infinite.
    #[error("value SPEC `{spec}`: `{token}` is not a finite number")]
    NotFinite {
        /// The whole SPEC.
        spec: String,
        /// The offending entry.
        token: String,
    },
    /// A list has an empty entry (`1,,2` or a trailing comma).
    #[error("value SPEC `{spec}`: empty entry at position {position}")]
    EmptyEntry {
        /// The whole SPEC.
        spec: String,
        /// 1-based position of the empty entry.
        position: usize,
    },
    /// The `N` of `A:B:N` is not a positive integer, or is 1 while `A ≠ B`.
    #[error("value SPEC `{spec}`: count `{token}` must be an integer ≥ 1 (≥ 2 when A ≠ B)")]
    BadCount {
        /// The whole SPEC.
        spec: String,
        /// The offending count.
        token: String,
    },
    /// A range does not have exactly three `:`-separated parts.
    #[error("value SPEC `{spec}`: a range must be `A:B:N` (three parts), found {parts} part(s)")]
    BadRange {
        /// The whole SPEC.
        spec: String,
        /// Number of parts found.
        parts: usize,
    },
    /// The count of a range is unreasonably large (more than [`MAX_VALUES`]).
    #[error("value SPEC `{spec}`: {count} values requested, at most {MAX_VALUES} allowed")]
    TooMany {
        /// The whole SPEC.
        spec: String,
        /// The requested count.
        count: u64,
    },
}

/// The largest number of values a range SPEC may expand to (guards against typos like `0:1:1e9`).
pub const MAX_VALUES: u64 = 1_000_000;

/// Parses a SPEC (`A:B:N`, a comma-separated list, or `inf`) into its values.
///
/// `A:B:N` gives `A + i (B − A)/(N − 1)` for `i = 0..N`, with the last value exactly `B`.
/// Whitespace around entries is ignored. See the module docs for the accepted forms.
pub fn parse_values(s: &str) -> Result<Vec<f64>, SpecError> {
    let spec = s.trim();
    if spec.is_empty() {
        return Err(SpecError::Empty);
    }
    let mut values = Vec::new();
    for (i, token) in spec.split(',').enumerate() {
        let token = token.trim();
        if token.is_empty() {
            return Err(SpecError::EmptyEntry {
                spec: spec.to_string(),
                position: i + 1,
            });
        }
        if token.contains(':') {
            values.extend(parse_range(spec, token)?);
        } else {
            values.push(parse_entry(spec, token, true)?);
        }
        if values.len() as u64 > MAX_VALUES {
            return Err(SpecError::TooMany {
                spec: spec.to_string(),
                count: values.len() as u64,
            });
        }
    }
    Ok(values)
}

/// Parses one number; `inf`/`infinity` allowed only when `allow_inf`.
fn parse_entry(spec: &str, token: &str, allow_inf: bool) -> Result<f64, SpecError> {
    let lower = token.to_ascii_lowercase();
    if allow_inf && (lower == "inf" || lower == "+inf" || lower == "infinity") {
        return Ok(f64::INFINITY);
    }
    let value: f64 = token.parse().map_err(|_| SpecError::NotANumber {
        spec: spec.to_string(),
        token: token.to_string(),
    })?;
    if !value.is_finite() {
        return Err(SpecError::NotFinite {
            spec: spec.to_string(),
            token: token.to_string(),
        });
    }
    Ok(value)
}

/// Expands one `A:B:N` entry `range` of `spec`.
fn parse_range(spec: &str, range: &str) -> Result<Vec<f64>, SpecError> {
    let parts: Vec<&str> = range.split(':').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(SpecError::BadRange {
            spec: spec.to_string(),
            parts: parts.len(),
        });
    }
    let a = parse_entry(spec, parts[0], false)?;
    let b = parse_entry(spec, parts[1], false)?;
    let bad_count = || SpecError::BadCount {
        spec: spec.to_string(),
        token: parts[2].to_string(),
    };
    let n: u64 = parts[2].parse().map_err(|_| bad_count())?;
    if n == 0 || (n == 1 && a != b) {
        return Err(bad_count());
    }
    if n > MAX_VALUES {
        return Err(SpecError::TooMany {
            spec: spec.to_string(),
            count: n,
        });
    }
    if n == 1 {
        return Ok(vec![a]);
    }
    let last = (n - 1) as f64;
    Ok((0..n)
        .map(|i| {
            if i == n - 1 {
                b
            } else {
                // Weighted form: exact at both ends and for most decimal grids (0.6:2.4:7 → 0.9).
                (a * (last - i as f64) + b * i as f64) / last
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_includes_both_ends() {
        let v = parse_values("0.5:3.0:6").unwrap();
        // Exact decimal reference 0.5, 1.0, ..., 3.0; tolerance = a few ulps of the arithmetic.
        let expected = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0];
        assert_eq!(v.len(), expected.len());
        for (got, want) in v.iter().zip(expected) {
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
        assert_eq!(*v.last().unwrap(), 3.0);
        assert_eq!(parse_values("0.6:2.4:7").unwrap()[1], 0.9);
    }

    #[test]
    fn descending_and_single_ranges() {
        assert_eq!(parse_values("2:1:3").unwrap(), vec![2.0, 1.5, 1.0]);
        assert_eq!(parse_values("1.5:1.5:1").unwrap(), vec![1.5]);
    }

    #[test]
    fn lists_and_inf() {
        assert_eq!(parse_values("1, 2.5,3").unwrap(), vec![1.0, 2.5, 3.0]);
        assert_eq!(parse_values("inf").unwrap(), vec![f64::INFINITY]);
        assert_eq!(parse_values("0.5,inf").unwrap(), vec![0.5, f64::INFINITY]);
        assert_eq!(parse_values("2.4").unwrap(), vec![2.4]);
        assert_eq!(
            parse_values("inf,1:2:3,5").unwrap(),
            vec![f64::INFINITY, 1.0, 1.5, 2.0, 5.0]
        );
    }

    #[test]
    fn errors_are_typed_and_name_the_part() {
        assert_eq!(parse_values("  "), Err(SpecError::Empty));
        assert!(matches!(
            parse_values("1,x"),
            Err(SpecError::NotANumber { token, .. }) if token == "x"
        ));
        type Check = fn(&SpecError) -> bool;
        let cases: [(&str, Check); 9] = [
            ("nan", |e| matches!(e, SpecError::NotFinite { .. })),
            ("-inf", |e| matches!(e, SpecError::NotFinite { .. })),
            ("0:1:0", |e| matches!(e, SpecError::BadCount { .. })),
            ("0:1:1", |e| matches!(e, SpecError::BadCount { .. })),
            ("0:1:2.5", |e| matches!(e, SpecError::BadCount { .. })),
            ("0:1", |e| matches!(e, SpecError::BadRange { parts: 2, .. })),
            ("0:inf:3", |e| matches!(e, SpecError::NotFinite { .. })),
            ("0:1:100000000", |e| matches!(e, SpecError::TooMany { .. })),
            ("1,,2", |e| {
                matches!(e, SpecError::EmptyEntry { position: 2, .. })
            }),
        ];
        for (text, check) in cases {
            let e = parse_values(text).unwrap_err();
            assert!(check(&e), "`{text}`: {e:?}");
        }
        let msg = parse_values("1,abc").unwrap_err().to_string();
        assert!(msg.contains("abc") && msg.contains("1,abc"), "{msg}");
    }
}
