//! On-disk cache of the expensive part of a ship model: the sections' frequency tables
//! ([`hydro_coeffs::section::FrequencyTable`], every close-fit solve the model needs).
//!
//! * Key: a 64-bit FNV-1a hash of the program version (crate version, git revision, and the
//!   executable's size and modification time), the hull file's exact bytes, the parsed hull and
//!   every option that changes the model (the strip options, the table's tolerance, range and
//!   node-placement rules version `TABLE_RULES`, and the encounter-frequency band of a band-limited model, `StripOptions::band`, which the
//!   frequency-domain commands `rao` and `coeffs` set). Editing one byte of the hull, or changing
//!   an option or the band, gives another key, hence a rebuild; a band-limited entry is never
//!   read for a full-range model (the time-domain commands) nor a full-range one for a
//!   band-limited model.
//! * Location: `--cache-dir`, else `$SHIPSIM_CACHE_DIR`, else `$XDG_CACHE_HOME/shipsim`, else
//!   `$HOME/.cache/shipsim`; `--no-cache` (or `SHIPSIM_NO_CACHE=1`) bypasses it.
//! * Entry `model-<key>.bin`: a first line `shipsim-model-cache 2 <key> <checksum>` and a binary
//!   payload (the key, then each station's table in [`FrequencyTable::encode`]'s form, bit-exact
//!   `f64`s, tagged full-range or band-limited); the checksum (a word-wise FNV-1a of the payload), the key and the structure of every
//!   table are verified on reading, and the tables must fit the hull's stations. A stale, truncated or corrupt entry is never trusted:
//!   it is rebuilt and replaced.
//! * Writing: to a unique temporary file in the same directory, then an atomic rename, so
//!   concurrent runs (a parallel CI batch) each see either no entry or a complete one; two runs
//!   that build the same entry at once write identical content.
//!
//! A cache failure (unwritable directory, full disk) never fails the run: the model is built and
//! a warning printed unless `--quiet`.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use hydro_coeffs::hull::Hull;
use hydro_coeffs::section::{
    FrequencyBand, FrequencyTable, DEFAULT_TOLERANCE, MAX_XI, MIN_XI, NEGLIGIBLE_DAMPING,
    TABLE_RULES,
};
use hydro_coeffs::strip::{StripModel, StripOptions};

const MAGIC: &str = "shipsim-model-cache 2";

/// Where (and whether) to cache.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CachePolicy {
    /// Use the cache in this directory.
    Dir(PathBuf),
    /// No cache.
    Off,
}

impl CachePolicy {
    /// From the command-line flags and the environment (see the module docs).
    pub fn resolve(cache_dir: Option<&Path>, no_cache: bool) -> CachePolicy {
        let env_off = std::env::var("SHIPSIM_NO_CACHE").is_ok_and(|v| !v.is_empty() && v != "0");
        if no_cache || env_off {
            return CachePolicy::Off;
        }
        if let Some(d) = cache_dir {
            return CachePolicy::Dir(d.to_path_buf());
        }
        let env_dir = |name: &str| {
            std::env::var_os(name)
                .filter(|v| !v.is_empty())
                .map(PathBuf::from)
        };
        if let Some(d) = env_dir("SHIPSIM_CACHE_DIR") {
            return CachePolicy::Dir(d);
        }
        if let Some(d) = env_dir("XDG_CACHE_HOME") {
            return CachePolicy::Dir(d.join("shipsim"));
        }
        match env_dir("HOME") {
            Some(h) => CachePolicy::Dir(h.join(".cache").join("shipsim")),
            None => CachePolicy::Off,
        }
    }
}

/// What happened to the cache on one model build (reported in `--json` outputs and tests).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CacheOutcome {
    /// Read from a valid entry.
    Hit,
    /// No entry: built and stored.
    Built,
    /// An entry was there but stale or corrupt: rebuilt and replaced.
    Rebuilt,
    /// Cache off (or unusable): built without storing.
    Bypassed,
}

impl CacheOutcome {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            CacheOutcome::Hit => "hit",
            CacheOutcome::Built => "built",
            CacheOutcome::Rebuilt => "rebuilt",
            CacheOutcome::Bypassed => "bypassed",
        }
    }
}

/// The executable's size and modification time: a rebuilt program never reads the entries of
/// another build, even at the same version and revision (a development tree).
fn build_stamp() -> String {
    std::env::current_exe()
        .and_then(fs::metadata)
        .map(|m| {
            let t = m
                .modified()
                .ok()
                .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
                .map_or(0, |d| d.as_nanos());
            format!("{} {t}", m.len())
        })
        .unwrap_or_default()
}

fn fnv1a(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for p in parts {
        for &b in *p {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        // separator, so that ("ab", "c") and ("a", "bc") differ
        h ^= 0xff;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The cache key of a hull file's bytes, the hull as parsed (so that data the file refers to,
/// such as an offsets table, counts too) and the model options.
pub fn key(hull_bytes: &[u8], hull: &Hull, options: &StripOptions) -> u64 {
    let model = format!(
        "{hull:?} {options:?} tol={DEFAULT_TOLERANCE:e} min_xi={MIN_XI:e} max_xi={MAX_XI:e} \
         negligible_damping={NEGLIGIBLE_DAMPING:e} table_rules={TABLE_RULES}"
    );
    fnv1a(&[
        env!("CARGO_PKG_VERSION").as_bytes(),
        env!("SHIPSIM_GIT_REVISION").as_bytes(),
        build_stamp().as_bytes(),
        hull_bytes,
        model.as_bytes(),
    ])
}

/// Checksum of a payload: FNV-1a over 64-bit little-endian words (the tail zero-padded) and the
/// length; 8× fewer multiplications than the byte-wise form, for entries of a few MB.
fn checksum(payload: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut mix = |w: u64| {
        h ^= w;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        h ^= h >> 29;
    };
    let mut chunks = payload.chunks_exact(8);
    for c in &mut chunks {
        mix(u64::from_le_bytes(c.try_into().unwrap_or([0; 8])));
    }
    let mut last = [0u8; 8];
    last[..chunks.remainder().len()].copy_from_slice(chunks.remainder());
    mix(u64::from_le_bytes(last));
    mix(payload.len() as u64);
    h
}

fn entry_path(dir: &Path, key: u64) -> PathBuf {
    dir.join(format!("model-{key:016x}.bin"))
}

/// The payload: the key, the number of stations, then per station a tag byte (0: no table,
/// 1: a full-range table, 2: a band-limited table) and the table in [`FrequencyTable::encode`]'s
/// binary form.
fn encode_payload(key: u64, tables: &[Option<FrequencyTable>]) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(&key.to_le_bytes());
    out.extend_from_slice(&(tables.len() as u64).to_le_bytes());
    for t in tables {
        match t {
            None => out.push(0),
            Some(t) => {
                out.push(if t.band().is_some() { 2 } else { 1 });
                t.encode(&mut out);
            }
        }
    }
    out
}

fn decode_payload(key: u64, mut b: &[u8]) -> Result<Vec<Option<FrequencyTable>>, String> {
    let mut word = || -> Result<u64, String> {
        let (head, rest) = b.split_first_chunk::<8>().ok_or("payload ends early")?;
        b = rest;
        Ok(u64::from_le_bytes(*head))
    };
    if word()? != key {
        return Err("key mismatch".to_string());
    }
    let n = word()?;
    let mut tables = Vec::new();
    for i in 0..n {
        let (tag, rest) = b.split_first().ok_or("payload ends early")?;
        b = rest;
        tables.push(match tag {
            0 => None,
            1 => Some(FrequencyTable::decode(&mut b).ok_or(format!("table {i} is damaged"))?),
            2 => Some(
                FrequencyTable::decode_band_limited(&mut b)
                    .ok_or(format!("table {i} is damaged"))?,
            ),
            _ => return Err(format!("table {i}: bad tag {tag}")),
        });
    }
    if !b.is_empty() {
        return Err(format!("{} bytes after the last table", b.len()));
    }
    Ok(tables)
}

/// Read and verify an entry; `None` if absent, `Some(Err)` if present but not usable.
fn read_entry(path: &Path, key: u64) -> Option<Result<Vec<Option<FrequencyTable>>, String>> {
    let text = match fs::read(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
        Err(e) => return Some(Err(e.to_string())),
    };
    Some((|| {
        let nl = text
            .iter()
            .position(|&b| b == b'\n')
            .ok_or("no header line")?;
        let header = std::str::from_utf8(&text[..nl]).map_err(|_| "header not UTF-8")?;
        let payload = &text[nl + 1..];
        let expected = format!("{MAGIC} {key:016x} {:016x}", checksum(payload));
        if header != expected {
            return Err(format!("header `{header}` does not match `{expected}`"));
        }
        decode_payload(key, payload)
    })())
}

fn write_entry(dir: &Path, key: u64, tables: &[Option<FrequencyTable>]) -> std::io::Result<()> {
    fs::create_dir_all(dir)?;
    let payload = encode_payload(key, tables);
    let header = format!("{MAGIC} {key:016x} {:016x}\n", checksum(&payload));
    let mut tmp = tempfile::Builder::new()
        .prefix(&format!(".model-{key:016x}-"))
        .suffix(".tmp")
        .tempfile_in(dir)?;
    tmp.write_all(header.as_bytes())?;
    tmp.write_all(&payload)?;
    tmp.as_file().sync_all()?;
    tmp.persist(entry_path(dir, key)).map_err(|e| e.error)?;
    Ok(())
}

/// The strip model of `hull` (read from the file whose exact bytes are `hull_bytes`) with its
/// frequency tables from the cache, or built (and stored) when there is no valid entry.
/// Returns the model, what the cache did, and a warning when the cache could not be used.
pub fn strip_model(
    hull: &Hull,
    hull_bytes: &[u8],
    options: &StripOptions,
    policy: &CachePolicy,
) -> Result<(StripModel, CacheOutcome, Option<String>), hydro_coeffs::strip::StripError> {
    let dir = match policy {
        CachePolicy::Off => {
            let m = StripModel::new(hull, options)?;
            m.frequency_tables()?;
            return Ok((m, CacheOutcome::Bypassed, None));
        }
        CachePolicy::Dir(d) => d,
    };
    let key = key(hull_bytes, hull, options);
    let path = entry_path(dir, key);
    let mut outcome = CacheOutcome::Built;
    match read_entry(&path, key) {
        Some(Ok(tables)) => match StripModel::with_frequency_tables(hull, options, tables) {
            Ok(m) => return Ok((m, CacheOutcome::Hit, None)),
            Err(_) => outcome = CacheOutcome::Rebuilt,
        },
        Some(Err(_)) => outcome = CacheOutcome::Rebuilt,
        None => {}
    }
    let m = StripModel::new(hull, options)?;
    let tables = m.frequency_tables()?;
    let warning = write_entry(dir, key, tables)
        .err()
        .map(|e| format!("model cache {}: not stored ({e})", dir.display()));
    if warning.is_some() {
        outcome = CacheOutcome::Bypassed;
    }
    Ok((m, outcome, warning))
}

/// [`strip_model`] for a command's hull arguments (`--cache-dir`, `--no-cache`), with a warning
/// on standard error (unless `--quiet`) when the cache could not be used. `band`: the
/// encounter-frequency band of a frequency-domain command (band-limited tables,
/// `StripOptions::band`), `None` for the full-range model the time domain needs.
pub fn cached_strip_model(
    hull: &Hull,
    source: &crate::input::HullSource,
    args: &crate::cli::ShipArgs,
    band: Option<FrequencyBand>,
) -> Result<StripModel, hydro_coeffs::strip::StripError> {
    let policy = CachePolicy::resolve(args.cache_dir.as_deref(), args.no_cache);
    let options = StripOptions {
        band,
        ..StripOptions::default()
    };
    let (model, _, warning) = strip_model(hull, source.text.as_bytes(), &options, &policy)?;
    if let Some(w) = warning {
        crate::ui::warn(&w);
    }
    Ok(model)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_changes_with_every_model_option_and_byte() {
        let hull_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/s175.toml");
        let bytes = fs::read(&hull_path).unwrap();
        let hull = Hull::from_toml_file(&hull_path).unwrap();
        let base = key(&bytes, &hull, &StripOptions::default());
        let mut other = bytes.clone();
        other[0] ^= 1;
        assert_ne!(key(&other, &hull, &StripOptions::default()), base);
        let end = StripOptions {
            end_terms: true,
            ..StripOptions::default()
        };
        assert_ne!(key(&bytes, &hull, &end), base);
        let mut segs = StripOptions::default();
        segs.solver.segments = 24;
        assert_ne!(key(&bytes, &hull, &segs), base);
        let mut heavier = hull.clone().into_parts();
        heavier.mass.mass *= 1.0 + 1e-12;
        let heavier = Hull::new(heavier, "heavier").unwrap();
        assert_ne!(key(&bytes, &heavier, &StripOptions::default()), base);
        assert_eq!(key(&bytes, &hull, &StripOptions::default()), base);
        // The band of a band-limited model (rao, coeffs), and each of its ends.
        let banded = |lo: f64, hi: f64| StripOptions {
            band: Some(FrequencyBand::new(lo, hi).unwrap()),
            ..StripOptions::default()
        };
        let band_key = key(&bytes, &hull, &banded(0.5, 2.0));
        assert_ne!(band_key, base);
        assert_ne!(key(&bytes, &hull, &banded(0.5, 2.5)), band_key);
        assert_ne!(key(&bytes, &hull, &banded(0.4, 2.0)), band_key);
        assert_eq!(key(&bytes, &hull, &banded(0.5, 2.0)), band_key);
    }

    #[test]
    fn band_limited_entry_never_serves_a_full_range_model() {
        // Even stored under the full-range model's key (a collision, or a tampered entry), the
        // band-limited tables are refused (they do not fit the model's band) and rebuilt; the
        // band entry itself is a hit for the band model only.
        let dir = tempfile::tempdir().unwrap();
        let hull_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/s175.toml");
        let bytes = fs::read(&hull_path).unwrap();
        let hull = Hull::from_toml_file(&hull_path).unwrap();
        let banded = StripOptions {
            band: Some(FrequencyBand::new(0.8, 1.2).unwrap()),
            ..StripOptions::default()
        };
        let policy = CachePolicy::Dir(dir.path().to_path_buf());
        let (m, outcome, _) = strip_model(&hull, &bytes, &banded, &policy).unwrap();
        assert_eq!(outcome, CacheOutcome::Built);
        let band_tables = m.frequency_tables().unwrap().to_vec();
        let (_, outcome, _) = strip_model(&hull, &bytes, &banded, &policy).unwrap();
        assert_eq!(outcome, CacheOutcome::Hit);
        let full = StripOptions::default();
        write_entry(dir.path(), key(&bytes, &hull, &full), &band_tables).unwrap();
        let (m, outcome, _) = strip_model(&hull, &bytes, &full, &policy).unwrap();
        assert_eq!(outcome, CacheOutcome::Rebuilt);
        assert!(m
            .frequency_tables()
            .unwrap()
            .iter()
            .flatten()
            .all(|t| t.band().is_none()));
        let (_, outcome, _) = strip_model(&hull, &bytes, &full, &policy).unwrap();
        assert_eq!(outcome, CacheOutcome::Hit);
    }
}
