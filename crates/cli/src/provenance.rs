//! Provenance of a sweep CSV, and the checks of `shipsim merge`.
//!
//! A sweep CSV starts with `#` comment lines, one `# key = value` each, before the column header:
//!
//! ```text
//! # format = shipsim-sweep 1
//! # program = shipsim 0.1.0 (git 1a2b3c4d5e6f)
//! # hull = Tanker (Fonseca & Guedes Soares 1994, generated form)
//! # hull_file = tanker.toml (built in)
//! # hull_fnv1a64 = 5b0c…        (FNV-1a 64-bit hash of the hull file's bytes, hex)
//! # speed_m_per_s = 7.202…
//! # wave_height = steepness 0.025 | amplitude 2.5
//! # hydrostatics = nonlinear
//! # pressure = paper
//! # dt_s = default | 0.05
//! # duration_s = default | 600
//! # lambda_spec = 0.5:3:26
//! # cases = 26
//! # shard = 1/3
//! # shard_cases = 9
//! lambda_over_l,heave_pos,…
//! ```
//!
//! Spreadsheets show the comment lines as text rows above the table; `pandas.read_csv(f,
//! comment='#')` and most CSV readers skip them. `shipsim merge` refuses shards unless every one
//! carries this provenance, all agree on everything but `shard` and `shard_cases`, the shards are
//! exactly 0/N … N−1/N once each, each holds exactly the λ/L values of its shard of `lambda_spec`
//! (so nothing is missing and nothing repeated), and every value is finite with λ/L > 0 and the
//! peaks and RAOs ≥ 0. The merged file carries the same provenance as an unsharded run
//! (`shard = 0/1`), so merging shards reproduces the unsharded output byte for byte.

use std::collections::BTreeMap;

use timesim::sweep::SweepPoint;
use timesim::Shard;

use crate::csv::{sweep_values, SWEEP_COLUMNS};
use crate::error::{CliError, CliResult};

/// Value of the `format` key.
pub const FORMAT: &str = "shipsim-sweep 1";

/// Keys that may differ between the shards of one sweep.
const SHARD_KEYS: [&str; 2] = ["shard", "shard_cases"];

/// The `# key = value` lines of a sweep CSV, in order.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Provenance {
    /// (key, value) pairs in file order.
    pub entries: Vec<(String, String)>,
}

impl Provenance {
    /// Adds a key (value made one-line).
    pub fn push(&mut self, key: &str, value: impl std::fmt::Display) {
        let v = value.to_string().replace(['\n', '\r'], " ");
        self.entries.push((key.to_string(), v));
    }

    /// The value of `key`.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.entries
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// Replaces the value of `key` (appends it if absent).
    pub fn set(&mut self, key: &str, value: impl std::fmt::Display) {
        match self.entries.iter_mut().find(|(k, _)| k == key) {
            Some(e) => e.1 = value.to_string(),
            None => self.push(key, value),
        }
    }

    /// The comment lines, each `# key = value\n`.
    pub fn to_lines(&self) -> String {
        self.entries
            .iter()
            .map(|(k, v)| format!("# {k} = {v}\n"))
            .collect()
    }
}

/// FNV-1a 64-bit hash of `bytes`, as 16 hex digits (identifies a hull file's exact content).
pub fn fnv1a64(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// A sweep CSV with provenance: the comment lines, then the table.
pub fn sweep_file(provenance: &Provenance, points: &[SweepPoint]) -> String {
    provenance.to_lines() + &crate::csv::sweep_csv(points)
}

/// A parsed sweep file: provenance, points, and the 1-based line of each point.
pub struct SweepFile {
    /// File name for messages.
    pub name: String,
    /// The `#` lines.
    pub provenance: Provenance,
    /// The rows.
    pub points: Vec<SweepPoint>,
    /// Line of each row.
    pub lines: Vec<usize>,
}

/// Splits a CSV with provenance into its `#` lines, the number of those lines and the rest of
/// the text (`name` names the file in errors).
pub fn split<'a>(text: &'a str, name: &str) -> CliResult<(Provenance, usize, &'a str)> {
    let bad = |line: usize, why: String| CliError::input(format!("{name}:{line}: {why}"));
    let mut provenance = Provenance::default();
    let mut body_start = 0;
    let mut offset = 0;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if let Some(rest) = t.strip_prefix('#') {
            match rest.split_once('=') {
                Some((k, v)) => provenance.push(k.trim(), v.trim()),
                None => {
                    return Err(bad(
                        i + 1,
                        format!("comment `{}` is not `# key = value`", crate::input::echo(t)),
                    ))
                }
            }
            offset += line.len() + 1;
            body_start = i + 1;
        } else {
            break;
        }
    }
    Ok((
        provenance,
        body_start,
        text.get(offset.min(text.len())..).unwrap_or(""),
    ))
}

/// Parses a sweep CSV with its provenance lines (`name` names it in errors).
pub fn parse(text: &str, name: &str) -> CliResult<SweepFile> {
    let (provenance, body_start, body) = split(text, name)?;
    let points = crate::csv::parse_sweep_csv(body, name).map_err(|e| {
        // Line numbers of the table part are shifted by the comment lines.
        let msg = match e {
            crate::csv::CsvError::Malformed { line, reason, .. } => {
                format!("{name}:{}: {reason}", line + body_start)
            }
            other => other.to_string(),
        };
        CliError::input(crate::input::echo_message(&msg))
    })?;
    let mut lines = Vec::with_capacity(points.len());
    for (i, l) in body.lines().enumerate().skip(1) {
        if !l.trim().is_empty() {
            lines.push(i + 1 + body_start);
        }
    }
    Ok(SweepFile {
        name: name.to_string(),
        provenance,
        points,
        lines,
    })
}

/// Merges parsed shards after the checks of the module docs; returns the merged file's text.
pub fn merge(files: &[SweepFile]) -> CliResult<String> {
    let first = files
        .first()
        .ok_or_else(|| CliError::input("merge: no files given"))?;
    for f in files {
        if f.provenance.get("format") != Some(FORMAT) {
            return Err(CliError::input(format!(
                "{}: no sweep provenance (`# format = {FORMAT}` and the other `#` lines a \
                 `shipsim sweep` writes); merge cannot check that the shards belong together",
                f.name
            )));
        }
    }
    let named: Vec<(&str, &Provenance)> = files
        .iter()
        .map(|f| (f.name.as_str(), &f.provenance))
        .collect();
    agree(&named)?;
    let spec_text = first.provenance.get("lambda_spec").unwrap_or("");
    let lambdas = crate::spec::parse_values(spec_text)
        .map_err(|e| CliError::input(format!("{}: provenance `lambda_spec`: {e}", first.name)))?;
    for (f, shard) in files.iter().zip(shards(&named)?) {
        check_shard(f, shard, &lambdas)?;
    }
    let parts: Vec<(String, Vec<SweepPoint>)> = files
        .iter()
        .map(|f| (f.name.clone(), f.points.clone()))
        .collect();
    let merged =
        timesim::sweep::merge(&parts).map_err(|e| CliError::input(format!("merge: {e}")))?;
    let mut provenance = first.provenance.clone();
    provenance.set("shard", "0/1");
    provenance.set("shard_cases", merged.len());
    Ok(sweep_file(&provenance, &merged))
}

/// Everything but the shard keys must agree between the `(name, provenance)` of the parts.
pub fn agree(files: &[(&str, &Provenance)]) -> CliResult<()> {
    let Some(&(first_name, first)) = files.first() else {
        return Ok(());
    };
    let map = |p: &Provenance| -> BTreeMap<String, String> { p.entries.iter().cloned().collect() };
    let first_keys = map(first);
    for &(name, p) in &files[1..] {
        let keys = map(p);
        for k in keys.keys().chain(first_keys.keys()) {
            if SHARD_KEYS.contains(&k.as_str()) {
                continue;
            }
            let (a, b) = (first_keys.get(k), keys.get(k));
            if a != b {
                return Err(CliError::input(format!(
                    "{name}: provenance `{k}` = {} differs from {first_name}'s {}: these are not \
                     shards of one sweep",
                    b.map_or("(absent)".to_string(), |v| format!("`{v}`")),
                    a.map_or("(absent)".to_string(), |v| format!("`{v}`")),
                )));
            }
        }
    }
    Ok(())
}

/// The `shard` of each part: all of one N, each K once, none missing.
pub fn shards(files: &[(&str, &Provenance)]) -> CliResult<Vec<Shard>> {
    let mut seen: BTreeMap<usize, &str> = BTreeMap::new();
    let mut count = None;
    let mut out = Vec::with_capacity(files.len());
    for &(name, p) in files {
        let text = p.get("shard").unwrap_or("");
        let shard: Shard = text
            .parse()
            .map_err(|e| CliError::input(format!("{name}: provenance `shard` = `{text}`: {e}")))?;
        match count {
            None => count = Some(shard.count),
            Some(n) if n != shard.count => {
                return Err(CliError::input(format!(
                    "{name}: shard {text} is one of {} shards, {} is one of {n}",
                    shard.count, files[0].0
                )))
            }
            _ => {}
        }
        if let Some(other) = seen.insert(shard.index, name) {
            return Err(CliError::input(format!(
                "{name}: shard {text} is given twice (also {other})"
            )));
        }
        out.push(shard);
    }
    let n = count.unwrap_or(1);
    let missing: Vec<String> = (0..n)
        .filter(|k| !seen.contains_key(k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(CliError::input(format!(
            "merge: shard(s) {} missing: the merged table would lack their cases",
            missing.join(", ")
        )));
    }
    Ok(out)
}

/// A shard holds exactly its λ/L values, each finite and of the right sign.
fn check_shard(f: &SweepFile, shard: Shard, lambdas: &[f64]) -> CliResult<()> {
    for (p, line) in f.points.iter().zip(&f.lines) {
        for (v, name) in sweep_values(p).iter().zip(SWEEP_COLUMNS) {
            let ok = v.is_finite()
                && if name == "lambda_over_l" {
                    *v > 0.0
                } else if name.ends_with("_mean") {
                    true
                } else {
                    *v >= 0.0
                };
            if !ok {
                return Err(CliError::input(format!(
                    "{}:{line}: field `{name}` = {v} is not a valid result (finite, λ/L > 0, \
                     peaks and RAOs ≥ 0)",
                    f.name
                )));
            }
        }
    }
    let mut expected: Vec<f64> = timesim::sweep::shard_indices(lambdas.len(), Some(shard))
        .into_iter()
        .map(|i| lambdas[i])
        .collect();
    expected.sort_by(f64::total_cmp);
    let mut got: Vec<(f64, usize)> = f
        .points
        .iter()
        .zip(&f.lines)
        .map(|(p, l)| (p.lambda_over_l, *l))
        .collect();
    got.sort_by(|a, b| a.0.total_cmp(&b.0));
    let declared = f.provenance.get("shard_cases").unwrap_or("");
    if declared != expected.len().to_string() {
        return Err(CliError::input(format!(
            "{}: provenance `shard_cases` = `{declared}`, but shard {}/{} of `lambda_spec` has {} \
             cases",
            f.name,
            shard.index,
            shard.count,
            expected.len()
        )));
    }
    let (mut i, mut j) = (0, 0);
    while i < expected.len() || j < got.len() {
        match (expected.get(i), got.get(j)) {
            (Some(e), Some((g, _))) if e == g => {
                i += 1;
                j += 1;
            }
            (Some(e), Some((g, line))) if g < e => {
                return Err(unexpected(f, *g, *line, shard));
            }
            (Some(e), _) => {
                return Err(CliError::input(format!(
                    "{}: the case λ/L = {e} of shard {}/{} is missing",
                    f.name, shard.index, shard.count
                )))
            }
            (None, Some((g, line))) => return Err(unexpected(f, *g, *line, shard)),
            (None, None) => break,
        }
    }
    Ok(())
}

fn unexpected(f: &SweepFile, lambda: f64, line: usize, shard: Shard) -> CliError {
    CliError::input(format!(
        "{}:{line}: λ/L = {lambda} is not a case of shard {}/{} of the sweep's `lambda_spec` (or \
         is repeated)",
        f.name, shard.index, shard.count
    ))
}
