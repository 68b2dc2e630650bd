//! Parallel sweeps over λ/L producing pseudo-transfer functions (docs/theory.md §10), sharding and the merge
//! of shard results.
//!
//! * Each case is independent and deterministic (no shared state, fixed seeds), and results are
//!   collected in case order, so the output does not depend on the number of threads.
//! * `--shard K/N` (zero-based K, 0 ≤ K < N) runs every N-th case starting at case K;
//!   [`merge`] puts the records of shards back into one table identical to an unsharded run.
//! * The results are plain [`SweepPoint`] records (the CLI writes them as CSV); [`merge`] joins
//!   the records of shards into those of one unsharded run.

use std::str::FromStr;

use rayon::prelude::*;
use thiserror::Error;

use crate::error::SimError;
use crate::observe::Summary;
use crate::ship::ShipModel;
use crate::simulation::{Simulation, WaveSpec};
use crate::wave::{WaveAmplitude, WaveFrequency};

/// Errors of sweeps, shards and merges.
#[derive(Debug, Error)]
#[non_exhaustive]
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
    /// Mean heave over the analysed periods / ζa [–] (signed, + up).
    pub heave_mean: f64,
    /// Mean pitch over the analysed periods / (kζa) [–] (signed, + bow down).
    pub pitch_mean: f64,
    /// Keel emergence events of the run (0: no section left the water).
    pub emergence_events: usize,
    /// Deck immersion events of the run (0: no deck went under).
    pub deck_immersion_events: usize,
}

impl SweepPoint {
    /// Whether the run clipped its restoring (a section emerged or a deck went under).
    pub fn clipped(&self) -> bool {
        self.emergence_events > 0 || self.deck_immersion_events > 0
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

impl SweepPoint {
    /// The row of a regular-wave run at `lambda_over_l` (λ/L) from its summary: peaks and means
    /// divided by ζa (heave) and kζa (pitch), beside the strip-theory RAOs.
    pub fn from_summary(lambda_over_l: f64, s: &Summary) -> SweepPoint {
        let za = s.wave_amplitude;
        let kza = za * s.wavenumber;
        SweepPoint {
            lambda_over_l,
            heave_pos: s.heave.positive_peak / za,
            heave_neg: s.heave.negative_peak / za,
            pitch_pos: s.pitch.positive_peak / kza,
            pitch_neg: s.pitch.negative_peak / kza,
            heave_rao: s.heave_fd / za,
            pitch_rao: s.pitch_fd / kza,
            heave_mean: s.heave.mean / za,
            pitch_mean: s.pitch.mean / kza,
            emergence_events: s.emergence_events,
            deck_immersion_events: s.deck_immersion_events,
        }
    }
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
        WaveSpec::Regular { amplitude, .. } => amplitude,
        WaveSpec::Irregular { .. } => WaveAmplitude::default(),
    };
    let case = |_i: usize, lambda_over_l: f64| -> Result<SweepPoint, SimError> {
        let mut sim = template.clone();
        sim.wave = WaveSpec::Regular {
            frequency: WaveFrequency::LengthRatio(lambda_over_l),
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
        Ok(SweepPoint::from_summary(lambda_over_l, &s))
    };
    run_cases(lambdas, shard, jobs, case, progress)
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
}
