//! The TOML hull file (format: `docs/hull-format.md`): parse, validate, write back.

use std::path::Path;

use serde::Deserialize;

use super::*;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct HullFile {
    name: Option<String>,
    lpp: Option<f64>,
    draft: Option<f64>,
    rho: Option<f64>,
    g: Option<f64>,
    speed_knots: Option<f64>,
    mass: Option<MassFile>,
    station: Option<Vec<StationFile>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MassFile {
    mass: Option<f64>,
    displacement: Option<f64>,
    lcg: Option<f64>,
    vcg: Option<f64>,
    kyy: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StationFile {
    x: Option<f64>,
    offsets: Option<Vec<[f64; 2]>>,
}

/// 1-based (line, column) of byte offset `pos` in `text`.
pub(crate) fn line_col(text: &str, pos: usize) -> (usize, usize) {
    let pos = pos.min(text.len());
    let before = &text.as_bytes()[..pos];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let col = pos
        - before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1)
        + 1;
    (line, col)
}

/// The text of `path` and its display name (for error messages); I/O failures name the file.
pub(super) fn read_text(path: &Path) -> Result<(String, String), HullError> {
    let file = path.display().to_string();
    match std::fs::read_to_string(path) {
        Ok(text) => Ok((text, file)),
        Err(source) => Err(HullError::Io { file, source }),
    }
}

/// Deserialises a parameter file (TOML) into `T`; syntax, type and unknown-field errors become
/// [`HullError::Toml`] with the line and column of the offending span.
pub(super) fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
) -> Result<T, HullError> {
    toml::from_str(text).map_err(|e| {
        let (line, column) = e.span().map_or((0, 0), |s| line_col(text, s.start));
        HullError::Toml {
            file: file.to_string(),
            line,
            column,
            message: e.message().trim().to_string(),
        }
    })
}

fn require<T>(v: Option<T>, file: &str, field: &str) -> Result<T, HullError> {
    v.ok_or_else(|| HullError::MissingField {
        file: file.to_string(),
        field: field.to_string(),
    })
}

fn check_positive(value: f64, file: &str, field: &str) -> Result<f64, HullError> {
    if !value.is_finite() || value <= 0.0 {
        return Err(HullError::InvalidValue {
            file: file.to_string(),
            field: field.to_string(),
            value,
            reason: "must be a finite number > 0".into(),
        });
    }
    Ok(value)
}

fn check_finite(value: f64, file: &str, field: &str) -> Result<f64, HullError> {
    if !value.is_finite() {
        return Err(HullError::InvalidValue {
            file: file.to_string(),
            field: field.to_string(),
            value,
            reason: "must be a finite number".into(),
        });
    }
    Ok(value)
}

/// Shortest round-tripping float literal valid in TOML (always with `.` or exponent).
fn fmt_f64(v: f64) -> String {
    format!("{v:?}")
}

fn toml_string_literal(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                out.push_str(&format!("\\u{:04X}", c as u32))
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

impl Hull {
    /// Load and validate a hull TOML file (format: `docs/hull-format.md`).
    pub fn from_toml_file(path: &Path) -> Result<Hull, HullError> {
        let (text, file) = read_text(path)?;
        Hull::from_toml_str(&text, &file)
    }

    /// Parse and validate hull TOML text; `file` names the source in errors.
    ///
    /// If `[mass]` gives neither `mass` (kg) nor `displacement` (t), the mass is ρ∇ at the design
    /// draft; if it gives no `lcg`, the LCG is the LCB at the design draft (so the hull floats at
    /// its design draft on even keel).
    pub fn from_toml_str(text: &str, file: &str) -> Result<Hull, HullError> {
        let raw: HullFile = parse_toml(text, file)?;
        let name = require(raw.name, file, "name")?;
        let lpp = check_positive(require(raw.lpp, file, "lpp")?, file, "lpp")?;
        let draft = check_positive(require(raw.draft, file, "draft")?, file, "draft")?;
        let rho = check_positive(raw.rho.unwrap_or(DEFAULT_RHO), file, "rho")?;
        let g = check_positive(raw.g.unwrap_or(DEFAULT_G), file, "g")?;
        let speed_knots = check_finite(raw.speed_knots.unwrap_or(0.0), file, "speed_knots")?;
        if speed_knots < 0.0 {
            return Err(HullError::InvalidValue {
                file: file.to_string(),
                field: "speed_knots".into(),
                value: speed_knots,
                reason: "must be >= 0 (forward speed in head waves)".into(),
            });
        }
        let m = require(raw.mass, file, "mass")?;
        let vcg = check_finite(require(m.vcg, file, "mass.vcg")?, file, "mass.vcg")?;
        let kyy = check_positive(require(m.kyy, file, "mass.kyy")?, file, "mass.kyy")?;
        let mass_given = match (m.mass, m.displacement) {
            (Some(_), Some(_)) => {
                return Err(HullError::ConflictingFields {
                    file: file.to_string(),
                    first: "mass.mass".into(),
                    second: "mass.displacement".into(),
                })
            }
            (Some(v), None) => Some(check_positive(v, file, "mass.mass")?),
            (None, Some(t)) => Some(1000.0 * check_positive(t, file, "mass.displacement")?),
            (None, None) => None,
        };
        let lcg_given = match m.lcg {
            Some(v) => Some(check_finite(v, file, "mass.lcg")?),
            None => None,
        };
        let raw_stations = require(raw.station, file, "station")?;
        let mut stations = Vec::with_capacity(raw_stations.len());
        for (i, s) in raw_stations.into_iter().enumerate() {
            let x = require(s.x, file, &format!("station[{i}].x"))?;
            let points = require(s.offsets, file, &format!("station[{i}].offsets"))?;
            stations.push(Station { x, points });
        }
        let hull = Hull::new(
            HullParts {
                name,
                lpp,
                draft,
                rho,
                g,
                mass: MassProperties {
                    mass: mass_given.unwrap_or(1.0),
                    lcg: lcg_given.unwrap_or(0.0),
                    vcg,
                    kyy,
                },
                speed: speed_knots * KNOT,
                stations,
            },
            file,
        )?;
        if mass_given.is_some() && lcg_given.is_some() {
            return Ok(hull);
        }
        let h = hull.hydrostatics();
        if h.volume <= 0.0 {
            return Err(HullError::NoDisplacement {
                file: file.to_string(),
                draft,
            });
        }
        let mut parts = hull.into_parts();
        parts.mass.mass = mass_given.unwrap_or(h.displacement);
        parts.mass.lcg = lcg_given.unwrap_or(h.lcb);
        Hull::new(parts, file)
    }
}

impl HullParts {
    /// The one hull validator (see [`Hull`] and `docs/hull-format.md`); `file` names the source in
    /// the error.
    pub(super) fn check(&self, file: &str) -> Result<(), HullError> {
        check_positive(self.lpp, file, "lpp")?;
        check_positive(self.draft, file, "draft")?;
        check_positive(self.rho, file, "rho")?;
        check_positive(self.g, file, "g")?;
        check_finite(self.speed, file, "speed_knots")?;
        check_positive(self.mass.mass, file, "mass.mass")?;
        check_finite(self.mass.lcg, file, "mass.lcg")?;
        check_finite(self.mass.vcg, file, "mass.vcg")?;
        check_positive(self.mass.kyy, file, "mass.kyy")?;
        if self.stations.len() < 3 {
            return Err(HullError::TooFewStations {
                file: file.to_string(),
                count: self.stations.len(),
            });
        }
        let mut prev = None;
        for (i, s) in self.stations.iter().enumerate() {
            s.check(prev).map_err(|problem| HullError::Station {
                file: file.to_string(),
                station: i,
                x: s.x,
                problem,
            })?;
            prev = Some(s.x);
        }
        Ok(())
    }
}

impl Hull {
    /// Serialise to the TOML hull format (mass written explicitly in kg, speed in knots); the text
    /// loads back to an equal hull (floats are written in shortest round-trip form).
    pub fn to_toml_string(&self) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        let _ = writeln!(s, "name = {}", toml_string_literal(&self.name));
        let _ = writeln!(s, "lpp = {}", fmt_f64(self.lpp));
        let _ = writeln!(s, "draft = {}", fmt_f64(self.draft));
        let _ = writeln!(s, "rho = {}", fmt_f64(self.rho));
        let _ = writeln!(s, "g = {}", fmt_f64(self.g));
        let _ = writeln!(s, "speed_knots = {}", fmt_f64(self.speed / KNOT));
        let _ = writeln!(s, "\n[mass]");
        let _ = writeln!(s, "mass = {}", fmt_f64(self.mass.mass));
        let _ = writeln!(s, "lcg = {}", fmt_f64(self.mass.lcg));
        let _ = writeln!(s, "vcg = {}", fmt_f64(self.mass.vcg));
        let _ = writeln!(s, "kyy = {}", fmt_f64(self.mass.kyy));
        for st in &self.stations {
            let _ = writeln!(s, "\n[[station]]\nx = {}\noffsets = [", fmt_f64(st.x));
            for p in &st.points {
                let _ = writeln!(s, "  [{}, {}],", fmt_f64(p[0]), fmt_f64(p[1]));
            }
            let _ = writeln!(s, "]");
        }
        s
    }

    /// Forward speed \[knots\] (the file's `speed_knots`).
    pub fn speed_knots(&self) -> f64 {
        self.speed / KNOT
    }

    /// x of the reference origin O (above the LCG) from midship \[m\]; station x relative to O is
    /// `station.x - hull.origin_x()`.
    pub fn origin_x(&self) -> f64 {
        self.mass.lcg
    }
}
