//! The encounter-frequency band of a band-limited [`FrequencyTable`](super::FrequencyTable)
//! (docs/theory.md §2.8, "Band-limited tables").

use super::SectionError;
use serde::{Deserialize, Serialize};

/// Steps of the grid [`FrequencyBand::covering`] rounds a band outwards to: `2^{1/4}` in `ω`
/// (19 %), so that runs whose frequencies differ slightly build (and cache) the same tables.
const SNAP_PER_OCTAVE: f64 = 4.0;

/// A closed band of encounter frequencies `[lo, hi]` [rad/s], `0 < lo ≤ hi ≤ ∞`: the only
/// frequencies a band-limited [`FrequencyTable`](super::FrequencyTable) answers for (a
/// frequency-domain run that knows its frequencies in advance). `hi = ∞` asks for the table's
/// high-frequency end, up to `ω = ∞`, as in the full-range table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrequencyBand {
    lo: f64,
    hi: f64,
}

impl FrequencyBand {
    /// The band `[lo, hi]` [rad/s].
    ///
    /// # Errors
    /// [`SectionError::InvalidOption`] unless `lo` is finite and > 0 and `hi ≥ lo` (`hi` may be
    /// `f64::INFINITY`, not NaN).
    pub fn new(lo: f64, hi: f64) -> Result<FrequencyBand, SectionError> {
        if !(lo.is_finite() && lo > 0.0) {
            return Err(SectionError::InvalidOption {
                field: "band.lo",
                value: lo,
                reason: "must be finite and > 0",
            });
        }
        if hi.is_nan() || hi < lo {
            return Err(SectionError::InvalidOption {
                field: "band.hi",
                value: hi,
                reason: "must be >= band.lo",
            });
        }
        Ok(FrequencyBand { lo, hi })
    }

    /// The smallest band on the grid `2^{j/4}` rad/s (j an integer) that contains every
    /// frequency of `omegas` [rad/s]: its lower end rounded down and its upper end rounded up
    /// to the grid (an infinite frequency gives `hi = ∞`). Rounding makes nearby runs share
    /// their tables (and cache entries) at the cost of a band at most 19 % wider at each end.
    ///
    /// # Errors
    /// [`SectionError::InvalidOption`] for an empty list or a frequency that is NaN or ≤ 0.
    pub fn covering(omegas: &[f64]) -> Result<FrequencyBand, SectionError> {
        let mut lo = f64::INFINITY;
        let mut hi = 0.0f64;
        for &w in omegas {
            if w.is_nan() || w <= 0.0 {
                return Err(SectionError::InvalidOption {
                    field: "band frequency",
                    value: w,
                    reason: "must be > 0",
                });
            }
            lo = lo.min(w);
            hi = hi.max(w);
        }
        if omegas.is_empty() {
            return Err(SectionError::InvalidOption {
                field: "band frequency",
                value: f64::NAN,
                reason: "no frequency given",
            });
        }
        let grid = |j: f64| (j / SNAP_PER_OCTAVE).exp2();
        let mut j = (lo.log2() * SNAP_PER_OCTAVE).floor();
        while grid(j) > lo {
            j -= 1.0;
        }
        let snapped_lo = grid(j);
        let snapped_hi = if hi.is_finite() {
            let mut j = (hi.log2() * SNAP_PER_OCTAVE).ceil();
            while grid(j) < hi {
                j += 1.0;
            }
            grid(j)
        } else {
            f64::INFINITY
        };
        FrequencyBand::new(snapped_lo, snapped_hi)
    }

    /// Lower end [rad/s].
    pub fn lo(&self) -> f64 {
        self.lo
    }

    /// Upper end [rad/s] (may be `f64::INFINITY`).
    pub fn hi(&self) -> f64 {
        self.hi
    }

    /// Whether a band-limited table of this band for a section of waterline half-beam
    /// `half_beam` \[m\] (gravity `g` \[m/s²\]) reaches the high-frequency asymptotic branch: its
    /// top, or a lattice spacing (at most a factor 1.5 in `ξ`) above it, would pass
    /// `ξ = MAX_XI`, so the table ends at `ω = ∞` on the full table's lattice and saves only the
    /// solves below the band. On a hull's widest section this says that band-limiting saves
    /// little (see `StripOptions::band_for`).
    pub fn reaches_asymptotic_branch(&self, half_beam: f64, g: f64) -> bool {
        super::table::band_reaches_infinity(self, half_beam, g)
    }

    /// Whether `omega` [rad/s] lies in the band (ends included).
    pub fn contains(&self, omega: f64) -> bool {
        omega >= self.lo && omega <= self.hi
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn covering_rounds_outwards_to_the_grid() {
        let b = FrequencyBand::covering(&[0.355, 2.315, 1.0]).unwrap();
        // 2^{-6/4} = 0.3536 ≤ 0.355 < 2^{-5/4}; 2^{4/4} = 2 < 2.315 ≤ 2^{5/4} = 2.378.
        assert_eq!(b.lo(), (-1.5f64).exp2());
        assert_eq!(b.hi(), 1.25f64.exp2());
        // A grid point stays itself.
        let g = FrequencyBand::covering(&[0.5, 2.0]).unwrap();
        assert_eq!((g.lo(), g.hi()), (0.5, 2.0));
        assert!(b.contains(0.355) && b.contains(2.315) && !b.contains(2.4));
        assert_eq!(
            FrequencyBand::covering(&[1.0, f64::INFINITY]).unwrap().hi(),
            f64::INFINITY
        );
        assert!(FrequencyBand::covering(&[]).is_err());
        assert!(FrequencyBand::covering(&[1.0, 0.0]).is_err());
        assert!(FrequencyBand::new(2.0, 1.0).is_err());
        assert!(FrequencyBand::new(f64::INFINITY, f64::INFINITY).is_err());
    }
}
