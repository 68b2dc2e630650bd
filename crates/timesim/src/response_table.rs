//! Strip-theory responses of a ship at one speed on a uniform grid of wave frequencies, and
//! their interpolation at the frequencies of an irregular sea's components (docs/theory.md §9).
//!
//! An irregular sea has a few hundred components at random frequencies, and every seed has other
//! frequencies; solving the sections at each of them would dominate a run's set-up. The
//! responses vary smoothly with frequency (no irregular frequencies remain in the band of a
//! sea state), so they are solved once on `points` uniform frequencies over the band and
//! interpolated linearly — complex excitation, motions and the coefficients alike; the encounter
//! frequency and wavenumber are recomputed exactly. The interpolation error is about
//! `Δω²/8·|f''|`; with the default 128 points over `[0.5, 3]·ωp` of a Tp = 12 s sea
//! (Δω = 0.0103 rad/s) it is below 1e-3 of the peak (measured in the tests).

use std::sync::Arc;

use hydro_coeffs::response::FrequencyResponse;

use crate::error::SimError;
use crate::ship::ShipModel;
use crate::wave::{deep_water_wavenumber, encounter_frequency};

/// Default number of grid frequencies.
pub const DEFAULT_POINTS: usize = 128;

/// Responses on a uniform grid of wave frequencies at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseTable {
    /// Forward speed U \[m/s\].
    pub speed: f64,
    /// g \[m/s²\].
    pub g: f64,
    /// Ends `(lo, hi)` of the uniform grid of wave frequencies ω0 \[rad/s\], lo < hi.
    pub band: (f64, f64),
    /// Responses per unit amplitude at the grid frequencies (ascending; each carries its ω0).
    pub responses: Vec<FrequencyResponse>,
}

impl ResponseTable {
    /// Solve `ship` at `speed` \[m/s\] on `points` (≥ 2) uniform wave frequencies over
    /// `[omega_lo, omega_hi]` \[rad/s\].
    pub fn new(
        ship: &ShipModel,
        speed: f64,
        omega_lo: f64,
        omega_hi: f64,
        points: usize,
    ) -> Result<Arc<Self>, SimError> {
        if !(omega_lo > 0.0 && omega_hi > omega_lo && omega_hi.is_finite()) || points < 2 {
            return Err(SimError::InvalidOption {
                field: "response table band",
                value: omega_lo,
                reason: "needs 0 < omega_lo < omega_hi (finite) and at least 2 points",
            });
        }
        let omega0: Vec<f64> = (0..points)
            .map(|i| omega_lo + (omega_hi - omega_lo) * i as f64 / (points - 1) as f64)
            .collect();
        let responses = ship.strip().frequency_response(&omega0, speed)?;
        Ok(Arc::new(ResponseTable {
            speed,
            g: ship.hull().g,
            band: (omega0[0], omega0[points - 1]),
            responses,
        }))
    }

    /// `true` if the table is for `speed` and covers `[lo, hi]`.
    pub fn covers(&self, speed: f64, lo: f64, hi: f64) -> bool {
        let (a, b) = self.band;
        self.speed == speed && a <= lo * (1.0 + 1e-12) && hi <= b * (1.0 + 1e-12)
    }

    /// The response at `omega0` \[rad/s\] by linear interpolation (clamped to the grid's ends).
    pub fn at(&self, omega0: f64) -> FrequencyResponse {
        let n = self.responses.len();
        let (a, b) = self.band;
        let u = ((omega0 - a) / (b - a) * (n - 1) as f64).clamp(0.0, (n - 1) as f64);
        let i = (u.floor() as usize).min(n - 2);
        let f = u - i as f64;
        let (p, q) = (&self.responses[i], &self.responses[i + 1]);
        let lerp = |x: f64, y: f64| x + f * (y - x);
        let c = |x: num_complex::Complex64, y: num_complex::Complex64| x + (y - x) * f;
        FrequencyResponse {
            omega0,
            omega_e: encounter_frequency(omega0, self.speed, self.g),
            wavenumber: deep_water_wavenumber(omega0, self.g),
            added_mass: p.added_mass.zip_map(&q.added_mass, lerp),
            damping: p.damping.zip_map(&q.damping, lerp),
            excitation: [
                c(p.excitation[0], q.excitation[0]),
                c(p.excitation[1], q.excitation[1]),
            ],
            froude_krylov: [
                c(p.froude_krylov[0], q.froude_krylov[0]),
                c(p.froude_krylov[1], q.froude_krylov[1]),
            ],
            motion: [c(p.motion[0], q.motion[0]), c(p.motion[1], q.motion[1])],
        }
    }
}
