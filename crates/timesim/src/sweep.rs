//! Parallel sweeps over λ/L producing pseudo-transfer functions (THEORY §10), sharding and the merge
//! of shard results. OWNER: simulation helper.
//!
//! * Each case is independent and deterministic (no shared state, fixed seeds), and results are
//!   collected in case order, so the output does not depend on the number of threads.
//! * `--shard K/N` (zero-based K, 0 ≤ K < N) runs every N-th case starting at case K;
//!   [`merge`] / [`merge_csv`] put shard results back into one table identical to an unsharded run.
//! * CSV columns exactly `lambda_over_l,heave_pos,heave_neg,pitch_pos,pitch_neg,heave_rao,pitch_rao`:
//!   heave ± peaks over ζa [m/m], pitch ± peaks over kζa [–], peaks as positive magnitudes, beside
//!   the linear strip-theory RAOs. Numbers are written in Rust's shortest round-trip form, so a
//!   parse and re-print reproduces them byte for byte.

use std::str::FromStr;

use rayon::prelude::*;
use thiserror::Error;

use crate::error::SimError;
use crate::ship::ShipModel;
use crate::simulation::{Simulation, WaveSpec};
use crate::wave::WaveAmplitude;

/// CSV header of a sweep.
pub const CSV_HEADER: &str =
    "lambda_over_l,heave_pos,heave_neg,pitch_pos,pitch_neg,heave_rao,pitch_rao";

/// Errors of sweeps, shards and merges.
#[derive(Debug, Error)]
pub enum SweepError {
    /// A case failed.
    #[error("case {index} (λ/L = {lambda_over_l}): {source}")]
    Case {
        /// Case index in the unsharded list.
        index: usize,
        /// λ/L of the case.
        lambda_over_l: f64,
        /// Cause.
        #[source]
        source: SimError,
    },
    /// A shard specification is malformed.
    #[error("invalid shard `{spec}`: {reason} (expected K/N with 0 ≤ K < N)")]
    Shard {
        /// The text given.
        spec: String,
        /// Why.
        reason: &'static str,
    },
    /// The thread pool could not be built.
    #[error("thread pool with {jobs} threads: {message}")]
    ThreadPool {
        /// Requested threads.
        jobs: usize,
        /// Cause.
        message: String,
    },
    /// A CSV file is malformed.
    #[error("{file}:{line}: {reason}")]
    Csv {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong (names the field/value).
        reason: String,
    },
    /// Shards overlap (the same case twice).
    #[error("case λ/L = {lambda_over_l} appears in more than one shard ({first} and {second})")]
    Duplicate {
        /// λ/L.
        lambda_over_l: f64,
        /// First file/part.
        first: String,
        /// Second file/part.
        second: String,
    },
}

/// A shard: every `count`-th case starting at `index` (zero-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K, 0 ≤ K < N.
    pub index: usize,
    /// N ≥ 1.
    pub count: usize,
}

impl Shard {
    /// Whether case `i` belongs to this shard.
    pub fn selects(&self, i: usize) -> bool {
        i % self.count == self.index
    }
}

impl FromStr for Shard {
    type Err = SweepError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = |reason| SweepError::Shard {
            spec: s.to_string(),
            reason,
        };
        let (k, n) = s.split_once('/').ok_or_else(|| err("missing `/`"))?;
        let k: usize = k
            .trim()
            .parse()
            .map_err(|_| err("K is not a non-negative integer"))?;
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| err("N is not a positive integer"))?;
        if n == 0 {
            return Err(err("N must be ≥ 1"));
        }
        if k >= n {
            return Err(err("K must be < N"));
        }
        Ok(Shard { index: k, count: n })
    }
}

/// One row of a sweep: pseudo-transfer functions beside the linear RAO.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepPoint {
    /// λ/L [–].
    pub lambda_over_l: f64,
    /// Positive heave peak / ζa [–].
    pub heave_pos: f64,
    /// Negative heave peak (magnitude) / ζa [–].
    pub heave_neg: f64,
    /// Positive pitch peak / (kζa) [–].
    pub pitch_pos: f64,
    /// Negative pitch peak (magnitude) / (kζa) [–].
    pub pitch_neg: f64,
    /// Linear heave RAO |ξ3|/ζa [–].
    pub heave_rao: f64,
    /// Linear pitch RAO |ξ5|/(kζa) [–].
    pub pitch_rao: f64,
}

impl SweepPoint {
    /// The CSV row (no newline).
    pub fn csv_row(&self) -> String {
        format!(
            "{},{},{},{},{},{},{}",
            self.lambda_over_l,
            self.heave_pos,
            self.heave_neg,
            self.pitch_pos,
            self.pitch_neg,
            self.heave_rao,
            self.pitch_rao
        )
    }
}

/// Indices of the cases a shard runs (all cases without a shard).
pub fn shard_indices(n_cases: usize, shard: Option<Shard>) -> Vec<usize> {
    (0..n_cases)
        .filter(|&i| shard.is_none_or(|s| s.selects(i)))
        .collect()
}

/// Run `case(index, λ/L)` for every selected case of `values` on `jobs` threads (all cores if
/// `None`) and return the points in case order. `progress` is called after each finished case.
pub fn run_cases<F>(
    values: &[f64],
    shard: Option<Shard>,
    jobs: Option<usize>,
    case: F,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>, SweepError>
where
    F: Fn(usize, f64) -> Result<SweepPoint, SimError> + Sync,
{
    let indices = shard_indices(values.len(), shard);
    let work = || -> Vec<Result<SweepPoint, SweepError>> {
        indices
            .par_iter()
            .map(|&i| {
                let r = case(i, values[i]).map_err(|source| SweepError::Case {
                    index: i,
                    lambda_over_l: values[i],
                    source,
                });
                progress();
                r
            })
            .collect()
    };
    let results = match jobs {
        Some(j) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(j.max(1))
                .build()
                .map_err(|e| SweepError::ThreadPool {
                    jobs: j,
                    message: e.to_string(),
                })?;
            pool.install(work)
        }
        None => work(),
    };
    results.into_iter().collect()
}

/// Sweep `ship` over `lambdas` (λ/L) with the settings of `template` (speed, amplitude or
/// steepness, hydrostatics, variant, dt, duration, memory), on `jobs` threads, optionally one
/// shard. Each case replaces the template's wave by a regular wave at its λ/L (keeping the
/// template's amplitude specification). Peaks are divided by ζa (heave) and kζa (pitch); the RAOs
/// are the strip-theory ones.
pub fn sweep_ship(
    ship: &ShipModel,
    template: &Simulation,
    lambdas: &[f64],
    shard: Option<Shard>,
    jobs: Option<usize>,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>, SweepError> {
    let amplitude = match template.wave {
        WaveSpec::Regular { amplitude, .. } | WaveSpec::RegularFrequency { amplitude, .. } => {
            amplitude
        }
        WaveSpec::Irregular { .. } => WaveAmplitude::default(),
    };
    let case = |_i: usize, lambda_over_l: f64| -> Result<SweepPoint, SimError> {
        let mut sim = template.clone();
        sim.wave = WaveSpec::Regular {
            lambda_over_l,
            amplitude,
        };
        let s = sim.run(ship, &mut [])?;
        let za = s.wave_amplitude;
        if za <= 0.0 {
            return Err(SimError::InvalidOption {
                field: "amplitude",
                value: za,
                reason: "a sweep divides by the wave amplitude: it must be > 0",
            });
        }
        let kza = za * s.wavenumber;
        Ok(SweepPoint {
            lambda_over_l,
            heave_pos: s.heave.positive_peak / za,
            heave_neg: s.heave.negative_peak / za,
            pitch_pos: s.pitch.positive_peak / kza,
            pitch_neg: s.pitch.negative_peak / kza,
            heave_rao: s.heave_fd / za,
            pitch_rao: s.pitch_fd / kza,
        })
    };
    run_cases(lambdas, shard, jobs, case, progress)
}

/// CSV text of `points` (header + rows, newline-terminated).
pub fn to_csv(points: &[SweepPoint]) -> String {
    let mut s = String::with_capacity(64 * (points.len() + 1));
    s.push_str(CSV_HEADER);
    s.push('\n');
    for p in points {
        s.push_str(&p.csv_row());
        s.push('\n');
    }
    s
}

/// Parse a sweep CSV (`file` names it in errors).
pub fn parse_csv(text: &str, file: &str) -> Result<Vec<SweepPoint>, SweepError> {
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, l)| l.trim()).unwrap_or("");
    if header != CSV_HEADER {
        return Err(SweepError::Csv {
            file: file.into(),
            line: 1,
            reason: format!("header `{header}` is not `{CSV_HEADER}`"),
        });
    }
    let names: Vec<&str> = CSV_HEADER.split(',').collect();
    let mut out = Vec::new();
    for (i, line) in lines {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != 7 {
            return Err(SweepError::Csv {
                file: file.into(),
                line: i + 1,
                reason: format!("{} fields, expected 7", fields.len()),
            });
        }
        let mut v = [0.0; 7];
        for (k, f) in fields.iter().enumerate() {
            v[k] = f.trim().parse::<f64>().map_err(|_| SweepError::Csv {
                file: file.into(),
                line: i + 1,
                reason: format!("field `{}` = `{f}` is not a number", names[k]),
            })?;
        }
        out.push(SweepPoint {
            lambda_over_l: v[0],
            heave_pos: v[1],
            heave_neg: v[2],
            pitch_pos: v[3],
            pitch_neg: v[4],
            heave_rao: v[5],
            pitch_rao: v[6],
        });
    }
    Ok(out)
}

/// Merge shard results (`(name, points)`) into one table ordered by ascending λ/L (the order of an
/// unsharded run over an ascending λ/L list); a λ/L in two parts is an error.
pub fn merge(parts: &[(String, Vec<SweepPoint>)]) -> Result<Vec<SweepPoint>, SweepError> {
    let mut all: Vec<(f64, usize, SweepPoint)> = Vec::new();
    for (pi, (_, pts)) in parts.iter().enumerate() {
        all.extend(pts.iter().map(|p| (p.lambda_over_l, pi, *p)));
    }
    all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    for w in all.windows(2) {
        if w[0].0 == w[1].0 && w[0].1 != w[1].1 {
            return Err(SweepError::Duplicate {
                lambda_over_l: w[0].0,
                first: parts[w[0].1].0.clone(),
                second: parts[w[1].1].0.clone(),
            });
        }
    }
    Ok(all.into_iter().map(|(_, _, p)| p).collect())
}

/// Merge shard CSV texts (`(file name, text)`) into the CSV of one unsharded run.
pub fn merge_csv(files: &[(String, String)]) -> Result<String, SweepError> {
    let mut parts = Vec::with_capacity(files.len());
    for (name, text) in files {
        parts.push((name.clone(), parse_csv(text, name)?));
    }
    Ok(to_csv(&merge(&parts)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_parsing() {
        assert_eq!(
            "1/3".parse::<Shard>().unwrap(),
            Shard { index: 1, count: 3 }
        );
        for bad in ["3/3", "1", "a/2", "0/0", "-1/2"] {
            let e = bad.parse::<Shard>().unwrap_err();
            println!("{bad}: {e}");
        }
        assert_eq!(
            shard_indices(7, Some(Shard { index: 1, count: 3 })),
            vec![1, 4]
        );
    }

    #[test]
    fn csv_round_trip_and_merge() {
        let pts: Vec<SweepPoint> = (0..5)
            .map(|i| {
                let l = 0.5 + 0.1 * i as f64;
                SweepPoint {
                    lambda_over_l: l,
                    heave_pos: l / 3.0,
                    heave_neg: 1.0 / l,
                    pitch_pos: l.sqrt(),
                    pitch_neg: 0.1,
                    heave_rao: 1e-17,
                    pitch_rao: 12345.678,
                }
            })
            .collect();
        let csv = to_csv(&pts);
        assert_eq!(parse_csv(&csv, "a").unwrap(), pts);
        let shards: Vec<(String, String)> = (0..2)
            .map(|k| {
                let s = Shard { index: k, count: 2 };
                let sel: Vec<SweepPoint> =
                    shard_indices(5, Some(s)).iter().map(|&i| pts[i]).collect();
                (format!("s{k}"), to_csv(&sel))
            })
            .collect();
        assert_eq!(merge_csv(&shards).unwrap(), csv);
        let dup = vec![shards[0].clone(), shards[0].clone()];
        assert!(matches!(merge_csv(&dup), Err(SweepError::Duplicate { .. })));
        assert!(parse_csv("x,y\n", "f").is_err());
    }
}
