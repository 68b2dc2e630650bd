//! Shared helpers of the strip-theory / RAO validation tests (tests/strip_*.rs, tests/rao_*.rs).
#![allow(dead_code)]

use hydro_coeffs::hull::Hull;
use std::path::{Path, PathBuf};

/// Repository root (the root package's manifest directory).
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Load `hulls/<name>.toml`.
pub fn load_hull(name: &str) -> Hull {
    let path = repo_root().join("hulls").join(format!("{name}.toml"));
    Hull::from_toml_file(&path).unwrap_or_else(|e| panic!("loading {}: {e}", path.display()))
}

/// The repository's validation data directory (`validation/`, sources in its README.md).
pub fn validation_dir() -> PathBuf {
    repo_root().join("validation")
}

/// Read a CSV file as (header, rows of string fields).
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header = lines
        .next()
        .unwrap_or_else(|| panic!("{}: empty file", path.display()))
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    // Fields never contain commas inside quotes in the numeric columns used here; a quoted
    // note column may, so only the leading columns are relied upon.
    let rows = lines
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect();
    (header, rows)
}

/// Column index by name.
pub fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("column `{name}` missing in {header:?}"))
}

/// Parse a numeric field.
pub fn num(s: &str) -> f64 {
    s.parse()
        .unwrap_or_else(|e| panic!("not a number `{s}`: {e}"))
}

/// Wave frequency [rad/s] of deep-water waves of length `lambda_over_l · L`.
pub fn omega0_for(lambda_over_l: f64, lpp: f64, g: f64) -> f64 {
    (2.0 * std::f64::consts::PI * g / (lambda_over_l * lpp)).sqrt()
}

/// The ship model of `hulls/<name>.toml` with the default strip options. With
/// `SHIPSIM_MOMENTS_CACHE=DIR` the radiation moments are read from `DIR/<name>.json` when present
/// and written there otherwise (a developer's shortcut between runs; CI leaves it unset).
pub fn ship_model(name: &str) -> timesim::ShipModel {
    use hydro_coeffs::strip::StripOptions;
    use timesim::ShipModel;
    let hull = load_hull(name);
    let cache = std::env::var("SHIPSIM_MOMENTS_CACHE")
        .ok()
        .map(|d| format!("{d}/{name}.json"));
    match cache.as_ref().and_then(|c| std::fs::read_to_string(c).ok()) {
        Some(text) => ShipModel::with_moments(
            &hull,
            &StripOptions::default(),
            serde_json::from_str(&text).unwrap(),
        )
        .unwrap(),
        None => {
            let s = ShipModel::new(&hull, &StripOptions::default()).unwrap();
            if let Some(c) = &cache {
                std::fs::write(c, serde_json::to_string(s.moments()).unwrap()).unwrap();
            }
            s
        }
    }
}
