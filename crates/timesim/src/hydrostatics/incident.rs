//! Variant F's incident-pressure integrals over the polygonal offsets (docs/theory.md §7.4).
//!
//! With the Wheeler-stretched linear incident pressure `p = ρg[Σ_n ζ_n e^{k_n(z_e − ζ)} − z_e]`,
//! which vanishes on the wave profile, Gauss on the immersed part of a section gives the upward
//! force per unit length
//! `f = ρg a_s(z_c) − ρg Σ_n k_n ζ_n E_n`, `E_n = e^{−k_n z*} T_{k_n}(z_c)`,
//! `T_k(z) = ∫_keel^z e^{k z'} B(z') dz'`, with `z*` the (unclamped) immersion and `z_c = min(z*, z_deck)`.
//! On a straight offset segment `B = 2(y0 + s(z − z0))`, so `T_k` is exact in closed form:
//! `∫_{z0}^{z0+d} e^{−k(z0 + d − z)} B dz = 2 y_t d φ(kd) − 2 s d² χ(kd)` with `y_t = y0 + s d`,
//! `φ(x) = (1 − e^{−x})/x` and `χ(x) = ∫_0^1 w e^{−xw} dw` (Taylor series below x = 0.5, so a
//! lookup costs at most one `exp` and usually none). The tables store, per wave component, station and segment foot `z0`,
//! the scaled cumulative integral `Ŝ = e^{−k z0} T_k(z0)` (well conditioned: no overflow, no
//! cancellation); the partial segment up to `z_c` is added in closed form at run time, never
//! interpolated (docs/theory.md §7.4: interpolating `T_k` errs by `(kΔz)²/8`, amplified for short waves).

use super::tables::{SectionTable, Segment};
use super::{HydrostaticsError, WettedSurface};
use crate::wave::WaveComponent;

/// Taylor coefficients of `φ(x) = (1 − e^{−x})/x = Σ (−x)ⁿ/(n + 1)!` and
/// `χ(x) = (1 − e^{−x}(1 + x))/x² = Σ (−x)ⁿ/(n!(n + 2))`, n = 0‥15: below [`SERIES_LIMIT`] the
/// last term kept is < 0.5¹⁵/15! ≈ 2e-17 of the sum, so the truncated series is exact to rounding.
const PHI_SERIES: [f64; 16] = series(1);
const CHI_SERIES: [f64; 16] = series(2);
/// Below this `x = k·d` the decay factors use the series (the closed forms would cancel).
const SERIES_LIMIT: f64 = 0.5;
/// Below this `x` the first 8 terms suffice: the first one dropped is < (1/32)⁸/8! ≈ 2e-17.
const SHORT_SERIES_LIMIT: f64 = 1.0 / 32.0;

/// The coefficients `(−1)ⁿ/(n!(n + m))` of `∫_0^1 w^{m−1} e^{−xw} dw`, n = 0‥15 (compile time).
const fn series(m: usize) -> [f64; 16] {
    let mut c = [0.0; 16];
    let mut fact = 1.0; // n!
    let mut n = 0;
    while n < 16 {
        if n > 0 {
            fact *= n as f64;
        }
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        c[n] = sign / (fact * (n + m) as f64);
        n += 1;
    }
    c
}

/// Horner evaluation of the series `c` at `x`.
#[inline]
fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &cn| acc * x + cn)
}

/// `∫_{z0}^{z0+d} e^{−k(z0 + d − z)} B(z) dz` over segment `seg` and `e^{−kd}`, exact
/// (`0 ≤ d ≤ z1 − z0`, `k ≥ 0`): with `v = z0 + d − z`, `B = 2(y_t − s v)`, `y_t = y(z0 + d)`, it is
/// `2 y_t d φ(kd) − 2 s d² χ(kd)` (`φ`, `χ` of [`PHI_SERIES`], [`CHI_SERIES`]). At most one `exp`,
/// none below [`SERIES_LIMIT`] (there `e^{−x} = 1 − xφ(x)`; 8 terms below [`SHORT_SERIES_LIMIT`]).
#[inline]
fn segment_decay(seg: &Segment, k: f64, d: f64) -> (f64, f64) {
    let x = k * d;
    let (u, phi, chi) = if x < SHORT_SERIES_LIMIT {
        let phi = horner(&PHI_SERIES[..8], x);
        (1.0 - x * phi, phi, horner(&CHI_SERIES[..8], x))
    } else if x < SERIES_LIMIT {
        let phi = horner(&PHI_SERIES, x);
        (1.0 - x * phi, phi, horner(&CHI_SERIES, x))
    } else {
        let u = (-x).exp();
        (u, (1.0 - u) / x, (1.0 - u * (1.0 + x)) / (x * x))
    };
    let y_top = seg.y0 + seg.slope * d;
    (2.0 * d * (y_top * phi - seg.slope * d * chi), u)
}

/// `Ŝ_j = e^{−k z0_j} T_k(z0_j)` for every segment foot of `section`, by the exact recurrence
/// `Ŝ_{j+1} = e^{−k d_j} Ŝ_j + ∫_{seg j} e^{−k(z1 − z)} B dz`; calls `out(j, Ŝ_j)` in order.
fn scaled_feet(section: &SectionTable, k: f64, mut out: impl FnMut(usize, f64)) {
    let mut s_hat = 0.0;
    for (j, seg) in section.segments.iter().enumerate() {
        out(j, s_hat);
        let (integral, u) = segment_decay(seg, k, seg.z1 - seg.z0);
        s_hat = u * s_hat + integral;
    }
}

/// `Ŝ_j` of segment `j` computed on the fly (no table; O(j), allocation-free).
fn scaled_foot(section: &SectionTable, k: f64, j: usize) -> f64 {
    let mut value = 0.0;
    scaled_feet(section, k, |i, s| {
        if i == j {
            value = s;
        }
    });
    value
}

/// `E_k = e^{−k z*} T_k(z_c)` from the foot value `s_hat` of segment `j` that holds `z_c`:
/// `e^{k(z_c − z*)} [e^{−kd} Ŝ + ∫_{z0}^{z_c} e^{−k(z_c − z)} B dz]`, `d = z_c − z0`; the first
/// factor is 1 unless the immersion is clamped at the deck (`z* > z_c`).
#[inline]
pub(super) fn decay_integral(
    section: &SectionTable,
    j: usize,
    z_c: f64,
    z_star: f64,
    k: f64,
    s_hat: f64,
) -> f64 {
    let seg = &section.segments[j];
    let d = (z_c - seg.z0).clamp(0.0, seg.z1 - seg.z0);
    let (integral, u) = segment_decay(seg, k, d);
    let above = if z_star > z_c {
        (k * (z_c - z_star)).exp()
    } else {
        1.0
    };
    above * (u * s_hat + integral)
}

/// As [`decay_integral`], with the foot value computed on the fly.
#[inline]
pub(super) fn decay_integral_untabulated(
    section: &SectionTable,
    j: usize,
    z_c: f64,
    z_star: f64,
    k: f64,
) -> f64 {
    decay_integral(section, j, z_c, z_star, k, scaled_foot(section, k, j))
}

/// Variant F's tables for one set of wave components: the scaled cumulative integrals
/// `Ŝ = e^{−k z0} ∫_keel^{z0} e^{kz} B dz` at every offset-segment foot of every station, per
/// wavenumber. Built once per run ([`WettedSurface::incident_pressure_tables`]); a force evaluation
/// looks them up by index without allocating.
#[derive(Debug, Clone, PartialEq)]
pub struct IncidentPressureTables {
    wavenumbers: Vec<f64>,
    /// First segment of each station in a component's block.
    offsets: Vec<usize>,
    /// Segments per component block.
    stride: usize,
    scaled: Vec<f64>,
}

impl IncidentPressureTables {
    /// The wavenumbers \[rad/m\] the tables were built for, in component order.
    pub fn wavenumbers(&self) -> &[f64] {
        &self.wavenumbers
    }

    /// Whether the tables were built for exactly these components (same count, same wavenumbers,
    /// same order). A force evaluation with non-matching tables computes the integrals on the fly.
    pub fn matches(&self, components: &[WaveComponent]) -> bool {
        components.len() == self.wavenumbers.len()
            && components
                .iter()
                .zip(&self.wavenumbers)
                .all(|(c, &k)| c.wavenumber == k)
    }

    /// `Ŝ` of component `n`, station slot `s` (index into the surface's sections), segment `j`.
    #[inline]
    pub(super) fn scaled(&self, n: usize, s: usize, j: usize) -> f64 {
        self.scaled[n * self.stride + self.offsets[s] + j]
    }
}

impl WettedSurface {
    /// Variant F's per-station tables for the wave components of wavenumbers `wavenumbers`
    /// \[rad/m\] (docs/theory.md §7.4), in the order of the wave field's components. Build them once per
    /// run and pass them to [`WettedSurface::restoring_force_tabulated`].
    ///
    /// # Errors
    /// [`HydrostaticsError::InvalidOption`] for a wavenumber that is not finite or negative.
    pub fn incident_pressure_tables(
        &self,
        wavenumbers: &[f64],
    ) -> Result<IncidentPressureTables, HydrostaticsError> {
        if let Some(&k) = wavenumbers.iter().find(|k| !k.is_finite() || **k < 0.0) {
            return Err(HydrostaticsError::InvalidOption {
                field: "wavenumber",
                value: k,
                reason: "must be finite and ≥ 0",
            });
        }
        let mut offsets = Vec::with_capacity(self.sections.len());
        let mut stride = 0;
        for s in &self.sections {
            offsets.push(stride);
            stride += s.segments.len();
        }
        let mut scaled = vec![0.0; stride * wavenumbers.len()];
        for (n, &k) in wavenumbers.iter().enumerate() {
            for (s, section) in self.sections.iter().enumerate() {
                let base = n * stride + offsets[s];
                scaled_feet(section, k, |j, v| scaled[base + j] = v);
            }
        }
        Ok(IncidentPressureTables {
            wavenumbers: wavenumbers.to_vec(),
            offsets,
            stride,
            scaled,
        })
    }

    /// `E_k(z*) = ∫_keel^{min(z*, z_deck)} e^{k(z − z*)} B(z) dz` \[m²\] of station `station` (index
    /// into the hull's station list) at immersion `z_star` \[m above the still waterline\] and
    /// wavenumber `k` \[rad/m\], exact for the polygonal offsets (docs/theory.md §7.4); 0 below the keel.
    /// Variant F's upward force per unit length is `ρg [a_s − Σ_n k_n ζ_n E_{k_n}]`. `None` for an
    /// unknown station.
    pub fn decay_integral(&self, station: usize, z_star: f64, k: f64) -> Option<f64> {
        let s = self.sections.iter().find(|s| s.index == station)?;
        if z_star.is_nan() || z_star <= s.z_keel {
            return Some(0.0);
        }
        let z_c = z_star.min(s.z_deck);
        let j = s.segment_at(z_c);
        Some(decay_integral_untabulated(s, j, z_c, z_star, k))
    }
}
