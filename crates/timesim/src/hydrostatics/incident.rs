//! Variant F's incident-pressure integrals over the polygonal offsets (docs/theory.md §7.4).
//!
//! With the Wheeler-stretched linear incident pressure `p = ρg[Σ_n ζ_n e^{k_n(z_e − ζ)} − z_e]`,
//! which vanishes on the wave profile, Gauss on the immersed part of a section gives the upward
//! force per unit length
//! `f = ρg a_s(z_c) − ρg Σ_n k_n ζ_n E_n`, `E_n = e^{−k_n z*} T_{k_n}(z_c)`,
//! `T_k(z) = ∫_keel^z e^{k z'} B(z') dz'`, with `z*` the (unclamped) immersion and `z_c = min(z*, z_deck)`.
//! On a straight offset segment `B = 2(y0 + s(z − z0))`, so `T_k` is exact in closed form:
//! `∫_{z0}^{z0+d} e^{k(z − z0)} B dz = 2 y0 d φ1(kd) + 2 s d² ψ(kd)` with `φ1(x) = (eˣ − 1)/x` and
//! `ψ(x) = ∫_0^1 u e^{xu} du`. The tables store, per wave component, station and segment foot `z0`,
//! the scaled cumulative integral `Ŝ = e^{−k z0} T_k(z0)` (well conditioned: no overflow, no
//! cancellation); the partial segment up to `z_c` is added in closed form at run time, never
//! interpolated (docs/theory.md §7.4: interpolating `T_k` errs by `(kΔz)²/8`, amplified for short waves).

use super::tables::{SectionTable, Segment};
use super::{HydrostaticsError, WettedSurface};
use crate::wave::WaveComponent;

/// `φ1(x) = (eˣ − 1)/x` for `x ≥ 0` (1 at 0), without cancellation.
#[inline]
fn phi1(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        x.exp_m1() / x
    }
}

/// `ψ(x) = ∫_0^1 u e^{xu} du = (eˣ(x − 1) + 1)/x²` for `x ≥ 0` (½ at 0); the Taylor series
/// `Σ xⁿ/(n!(n + 2))` below 0.5, where the closed form would cancel.
#[inline]
fn psi(x: f64) -> f64 {
    if x < 0.5 {
        let (mut term, mut sum) = (1.0, 0.5);
        for n in 1..24 {
            term *= x / n as f64;
            let add = term / (n + 2) as f64;
            sum += add;
            if add < 1e-17 * sum {
                break;
            }
        }
        sum
    } else {
        (x.exp() * (x - 1.0) + 1.0) / (x * x)
    }
}

/// `∫_{z0}^{z0+d} e^{k(z − z0)} B(z) dz` over segment `seg` (exact, `0 ≤ d ≤ z1 − z0`).
#[inline]
fn segment_integral(seg: &Segment, k: f64, d: f64) -> f64 {
    let x = k * d;
    2.0 * d * (seg.y0 * phi1(x) + seg.slope * d * psi(x))
}

/// `Ŝ_j = e^{−k z0_j} T_k(z0_j)` for every segment foot of `section`, by the exact recurrence
/// `Ŝ_{j+1} = e^{−k d_j} (Ŝ_j + ∫_{seg j})`; calls `out(j, Ŝ_j)` in order.
fn scaled_feet(section: &SectionTable, k: f64, mut out: impl FnMut(usize, f64)) {
    let mut s_hat = 0.0;
    for (j, seg) in section.segments.iter().enumerate() {
        out(j, s_hat);
        let d = seg.z1 - seg.z0;
        s_hat = (-k * d).exp() * (s_hat + segment_integral(seg, k, d));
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

/// `E_k = e^{−k z*} T_k(z_c)` from the foot value `s_hat` of segment `j` that holds `z_c`.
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
    (k * (seg.z0 - z_star)).exp() * (s_hat + segment_integral(seg, k, d))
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
