//! Validation of raw arguments into ready values: every check that can fail on user input lives
//! here and yields a bad-input error (exit code 2) naming the flag and the value.

use crate::spec;

use crate::error::{CliError, CliResult};

/// Knots to metres per second (1 kn = 1852 m / 3600 s).
pub const KNOT: f64 = 1852.0 / 3600.0;

/// Parses a SPEC given to `flag`, requiring every value to be finite and > 0 unless `allow_inf`
/// (then `inf` is accepted too).
pub fn positive_values(flag: &str, text: &str, allow_inf: bool) -> CliResult<Vec<f64>> {
    let values = spec::parse_values(text).map_err(|e| CliError::input(format!("--{flag}: {e}")))?;
    for v in &values {
        if *v == f64::INFINITY && !allow_inf {
            return Err(CliError::input(format!(
                "--{flag}: `inf` is not allowed here (in `{text}`)"
            )));
        }
        if *v <= 0.0 {
            return Err(CliError::input(format!(
                "--{flag}: value {v} in `{text}` must be > 0"
            )));
        }
    }
    Ok(values)
}

/// A finite number > 0 given to `flag`.
pub fn positive(flag: &str, v: f64) -> CliResult<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CliError::input(format!(
            "--{flag}: {v} must be a finite number > 0"
        )))
    }
}

/// A finite number ≥ 0 given to `flag`.
pub fn non_negative(flag: &str, v: f64) -> CliResult<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(CliError::input(format!(
            "--{flag}: {v} must be a finite number ≥ 0"
        )))
    }
}

/// Largest forward speed accepted \[knots\] (also the limit of a hull file's `speed_knots`).
pub const MAX_SPEED_KNOTS: f64 = 100.0;

/// Forward speed [m/s] from `--speed-knots` (finite, 0 to [`MAX_SPEED_KNOTS`]) or the hull's
/// default speed [m/s].
pub fn speed(speed_knots: Option<f64>, hull_default: f64) -> CliResult<f64> {
    match speed_knots {
        Some(kn) if kn > MAX_SPEED_KNOTS => Err(CliError::input(format!(
            "--speed-knots: {} exceeds the limit of {MAX_SPEED_KNOTS} kn",
            crate::limits::num(kn)
        ))),
        Some(kn) => Ok(non_negative("speed-knots", kn)? * KNOT),
        None => Ok(hull_default),
    }
}

/// Largest accepted wave steepness H/λ: the Stokes breaking limit is about 1/7.
pub const MAX_STEEPNESS: f64 = 1.0 / 7.0;

/// Wave steepness H/λ from `1/40` or `0.025`; must lie in (0, 1/7].
pub fn steepness(text: &str) -> CliResult<f64> {
    let bad = |why: &str| CliError::input(format!("--steepness: `{text}` {why}"));
    let t = text.trim();
    let value = if let Some((num, den)) = t.split_once('/') {
        let part = |p: &str| p.trim().parse::<f64>();
        let (Ok(num), Ok(den)) = (part(num), part(den)) else {
            return Err(bad("is not a fraction like 1/40"));
        };
        if den == 0.0 {
            return Err(bad("divides by zero"));
        }
        num / den
    } else {
        t.parse()
            .map_err(|_| bad("is not a number or a fraction like 1/40"))?
    };
    if !(value.is_finite() && value > 0.0 && value <= MAX_STEEPNESS) {
        return Err(bad("must lie in (0, 1/7] (waves break beyond H/λ ≈ 1/7)"));
    }
    Ok(value)
}

/// Wave amplitude selection after validation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WaveHeight {
    /// Steepness H/λ; ζa = H/2 = steepness·λ/2.
    Steepness(f64),
    /// Amplitude ζa \[m\] (0 allowed: still water).
    Amplitude(f64),
}

impl WaveHeight {
    /// From `--steepness` / `--amplitude` (mutually exclusive; default steepness 1/40).
    pub fn from_args(steepness_text: Option<&str>, amplitude: Option<f64>) -> CliResult<Self> {
        match (steepness_text, amplitude) {
            (Some(_), Some(_)) => Err(CliError::input(
                "--steepness and --amplitude are mutually exclusive",
            )),
            (Some(s), None) => Ok(WaveHeight::Steepness(steepness(s)?)),
            (None, Some(a)) => Ok(WaveHeight::Amplitude(non_negative("amplitude", a)?)),
            (None, None) => Ok(WaveHeight::Steepness(1.0 / 40.0)),
        }
    }

    /// Amplitude ζa \[m\] for a wave of length `wavelength` \[m\].
    pub fn amplitude(self, wavelength: f64) -> f64 {
        match self {
            WaveHeight::Steepness(s) => 0.5 * s * wavelength,
            WaveHeight::Amplitude(a) => a,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steepness_forms() {
        assert_eq!(steepness("1/40").unwrap(), 0.025);
        assert_eq!(steepness("0.02").unwrap(), 0.02);
        for bad in ["1/0", "x", "0", "-1/40", "1/2", "nan", "1/x"] {
            assert!(steepness(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn spec_values_checked() {
        assert!(positive_values("omega", "0:1:3", false).is_err());
        assert!(positive_values("omega", "inf", false).is_err());
        assert_eq!(
            positive_values("omega", "inf", true).unwrap(),
            vec![f64::INFINITY]
        );
        let e = positive_values("lambda", "1,abc", false).unwrap_err();
        assert_eq!(e.kind, crate::error::ErrorKind::Input);
        assert!(e.error.to_string().contains("--lambda"));
    }
}
