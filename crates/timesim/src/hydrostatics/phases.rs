//! Spatial phases of the incident wave at the stations, tabulated once per run, so that the step
//! loop evaluates the elevation by rotation ([`crate::phasor`]) instead of a `cos` per component
//! and station.

use num_complex::Complex64 as C64;

use super::WettedSurface;
use crate::wave::WaveComponent;

/// `q_{n,s} = a_n e^{i(k_n x_s + ε_n)}` for every station `s` and wave component `n` (station-major):
/// the elevation of component `n` at station `s` is `Re[q_{n,s} e^{iω_{e,n} t}]` \[m\].
#[derive(Debug, Clone, PartialEq)]
pub struct StationPhases {
    components: Vec<WaveComponent>,
    q: Vec<C64>,
}

impl StationPhases {
    /// Whether these phases were built for exactly `components` (count, amplitudes, wavenumbers,
    /// phases and frequencies, in order).
    pub fn matches(&self, components: &[WaveComponent]) -> bool {
        self.components.as_slice() == components
    }

    /// The phases of station slot `slot`, one per component.
    #[inline]
    pub(super) fn station(&self, slot: usize) -> &[C64] {
        let n = self.components.len();
        &self.q[slot * n..(slot + 1) * n]
    }
}

/// `Re[Σ_n q_n r_n]`: the elevation of the components with spatial phases `q` and rotors `r`.
#[inline]
pub(super) fn elevation(q: &[C64], r: &[C64]) -> f64 {
    q.iter()
        .zip(r)
        .map(|(q, r)| q.re * r.re - q.im * r.im)
        .sum()
}

impl WettedSurface {
    /// The stations' spatial phases for the wave components `components` (once per run).
    pub fn station_phases(&self, components: &[WaveComponent]) -> StationPhases {
        let q = self
            .sections
            .iter()
            .flat_map(|s| {
                components
                    .iter()
                    .map(move |c| C64::from_polar(c.amplitude, c.wavenumber * s.x + c.phase))
            })
            .collect();
        StationPhases {
            components: components.to_vec(),
            q,
        }
    }
}
