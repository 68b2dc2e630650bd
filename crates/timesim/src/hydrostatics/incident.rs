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

use super::sea::SeaGrid;
use super::single::SinglePieces;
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

/// Accuracy of the Hermite tables: per station, the interpolation error bound of `E_k` is at most
/// this fraction of the station's full area up to the deck (cells sized from the Hermite
/// remainder `h⁴ max|E''''| / 384`, docs/theory.md §7.4).
pub const HERMITE_TOLERANCE: f64 = 1e-12;
/// Node budget of the Hermite tables (16 bytes a node: 512 KiB, about one core's L2 cache); a
/// wave whose grid would exceed it keeps the closed form.
const HERMITE_NODE_BUDGET: usize = 1 << 15;

/// The Hermite cells of one segment of one station for one wavenumber: `count` uniform cells of
/// height `1/inv_h` from `z0`, nodes `first ..= first + count` of the tables' node list.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cells {
    z0: f64,
    inv_h: f64,
    first: u32,
    count: u32,
}

/// Number of cells for segment `seg` (foot value `e0 = E_k(z0)`) so that cubic Hermite
/// interpolation of `E_k` errs by at most `tol` \[m²\], and the bound reached. In the segment
/// `B = 2(y0 + s(z − z0))` is linear, so `E' = B − kE`, `E'' = B' − kE'`, `E''' = −kE''`: hence
/// `E''(z) = E''(z0) e^{−k(z − z0)}` and `|E''''| ≤ k² |E''(z0)|`; the Hermite remainder is at
/// most `h⁴ max|E''''| / 384`.
pub(super) fn hermite_cells(seg: &Segment, k: f64, e0: f64, tol: f64) -> (usize, f64) {
    let d = seg.z1 - seg.z0;
    let e2 = 2.0 * seg.slope - k * (2.0 * seg.y0 - k * e0);
    let m4 = k * k * e2.abs();
    let h_max = (384.0 * tol / m4).powf(0.25);
    let count = if h_max.is_finite() && h_max > 0.0 {
        (d / h_max).ceil().clamp(1.0, 1e7) as usize
    } else {
        1
    };
    let h = d / count as f64;
    (count, h.powi(4) * m4 / 384.0)
}

/// Variant F's tables for one set of wave components (docs/theory.md §7.4), per wavenumber,
/// station and offset segment:
/// * the scaled cumulative integrals `Ŝ = e^{−k z0} ∫_keel^{z0} e^{kz} B dz` at the segment feet
///   (from which the closed form completes a partial segment);
/// * nodes `(E_k, h·dE_k/dz)` on a uniform grid of each segment, sized from an error bound, so
///   that a lookup is one cubic Hermite interpolation, without `exp` or series. Interpolation
///   within one segment is accurate because `E_k` is analytic there (the kinks of the offsets lie
///   on cell boundaries); the error bound per station is [`HERMITE_TOLERANCE`] of its full area.
///
/// The Hermite cells are built for a single component (a regular wave) whose grid fits a budget
/// of 2¹⁵ nodes. Several components (a sea state) share per-station grids instead (module `sea`:
/// `E_n` at the cell feet, completed by its exact Taylor series, the same design bound), within
/// 16 MiB; beyond that the closed form serves. Built once per run
/// ([`WettedSurface::incident_pressure_tables`]); a force evaluation looks them up by index
/// without allocating.
#[derive(Debug, Clone, PartialEq)]
pub struct IncidentPressureTables {
    wavenumbers: Vec<f64>,
    /// First segment of each station in a component's block.
    offsets: Vec<usize>,
    /// Segments per component block.
    stride: usize,
    scaled: Vec<f64>,
    /// Whether the (single) component has Hermite cells.
    hermite: bool,
    /// Per component, station and segment (indexed as `scaled`).
    cells: Vec<Cells>,
    /// `[E_k, h·E_k']` at the nodes.
    nodes: Vec<[f64; 2]>,
    /// Largest interpolation error bound over all cells \[m²\].
    bound: f64,
    /// The step loop's pieces when there is one Hermite-tabulated component (module `single`).
    pub(super) single: Option<SinglePieces>,
    /// The shared Hermite grids of several components (module `sea`).
    pub(super) sea: Option<SeaGrid>,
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

    /// The largest interpolation error bound of the Hermite tables, `h⁴ max|E''''| / 384` over all
    /// cells \[m²\] (0 without Hermite components).
    pub fn error_bound(&self) -> f64 {
        self.sea.as_ref().map_or(self.bound, |sea| sea.bound)
    }

    /// Bytes held by the Hermite node tables (memory diagnostics).
    pub fn hermite_bytes(&self) -> usize {
        let sea = self.sea.as_ref().map_or(0, SeaGrid::doubles);
        8 * sea + 16 * self.nodes.len()
    }

    /// How many components are looked up by Hermite interpolation (the others by the closed
    /// form): all of them when their grid fits the node budget (one component: 2¹⁵ nodes of its
    /// own cells; several: 16 MiB of shared grids), else 0.
    pub fn hermite_components(&self) -> usize {
        if self.sea.is_some() {
            self.wavenumbers.len()
        } else {
            usize::from(self.hermite)
        }
    }

    /// `E_k = e^{−k z*} T_k(z_c)` of component `n` at station slot `slot`, segment `j` of
    /// `section` holding `z_c = min(z*, z_deck)` (`place = (slot, j)`).
    #[inline(always)]
    pub(super) fn decay(
        &self,
        n: usize,
        place: (usize, usize),
        section: &SectionTable,
        z_c: f64,
        z_star: f64,
    ) -> f64 {
        let (slot, j) = place;
        let index = n * self.stride + self.offsets[slot] + j;
        let k = self.wavenumbers[n];
        if let Some(sea) = &self.sea {
            return sea.decay(n, place, z_c, z_star);
        }
        if !self.hermite {
            return decay_integral(section, j, z_c, z_star, k, self.scaled[index]);
        }
        let c = self.cells[index];
        let u = ((z_c - c.z0) * c.inv_h).max(0.0);
        let i = (u as usize).min(c.count as usize - 1);
        let t = u - i as f64;
        let first = c.first as usize + i;
        let ([e0, d0], [e1, d1]) = (self.nodes[first], self.nodes[first + 1]);
        let s = 1.0 - t;
        // The cubic Hermite basis on [0, 1] (slopes stored times h).
        let e = (1.0 + 2.0 * t) * s * s * e0 + t * s * s * d0 + t * t * (3.0 - 2.0 * t) * e1
            - t * t * s * d1;
        if z_star > z_c {
            e * (k * (z_c - z_star)).exp()
        } else {
            e
        }
    }
}

impl WettedSurface {
    /// Variant F's per-station tables for the wave components of wavenumbers `wavenumbers`
    /// \[rad/m\] (docs/theory.md §7.4), in the order of the wave field's components. Build them once per
    /// run and pass them to [`WettedSurface::restoring_force_at`].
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
        // Hermite cells for a single component (a regular wave) within the node budget. A sea of
        // many components uses the shared grids of module `sea` instead (per-component cells
        // would not stay in the cache: measured with 200 JONSWAP components 1.45× slower than the
        // closed form, 13 MB more).
        let plan: Vec<(usize, f64)> = if wavenumbers.len() == 1 {
            (0..stride)
                .map(|index| {
                    let s = offsets.partition_point(|&o| o <= index) - 1;
                    let section = &self.sections[s];
                    let last = &section.segments[section.segments.len() - 1];
                    let full = last.below.0 + last.partial(last.z1).0;
                    let tol = HERMITE_TOLERANCE * full.max(f64::MIN_POSITIVE);
                    let seg = &section.segments[index - offsets[s]];
                    // E_k(z0) of a segment foot is its scaled integral Ŝ.
                    hermite_cells(seg, wavenumbers[0], scaled[index], tol)
                })
                .collect()
        } else {
            Vec::new()
        };
        let count: usize = plan.iter().map(|&(c, _)| c + 1).sum();
        let within = !plan.is_empty() && count <= HERMITE_NODE_BUDGET;
        let hermite = within;
        let plan = if within { plan } else { Vec::new() };
        let empty = Cells {
            z0: 0.0,
            inv_h: 0.0,
            first: 0,
            count: 0,
        };
        let mut cells = vec![empty; plan.len()];
        let mut nodes = Vec::with_capacity(if within { count } else { 0 });
        let mut bound: f64 = 0.0;
        for (index, &(count, err)) in plan.iter().enumerate() {
            let (n, rest) = (index / stride, index % stride);
            let s = offsets.partition_point(|&o| o <= rest) - 1;
            let (section, j) = (&self.sections[s], rest - offsets[s]);
            let seg = &section.segments[j];
            let h = (seg.z1 - seg.z0) / count as f64;
            bound = bound.max(err);
            cells[index] = Cells {
                z0: seg.z0,
                inv_h: 1.0 / h,
                first: nodes.len() as u32,
                count: count as u32,
            };
            let k = wavenumbers[n];
            for i in 0..=count {
                let z = if i == count {
                    seg.z1
                } else {
                    seg.z0 + i as f64 * h
                };
                let e = decay_integral(section, j, z, z, k, scaled[index]);
                // E' = B − kE with this segment's B at z.
                nodes.push([e, h * (2.0 * seg.half_breadth(z) - k * e)]);
            }
        }
        let single = hermite.then(|| {
            SinglePieces::new(self, wavenumbers[0], |slot, j| {
                let c = cells[offsets[slot] + j];
                &nodes[c.first as usize..=(c.first + c.count) as usize]
            })
        });
        let sea = if wavenumbers.len() > 1 {
            SeaGrid::new(
                self,
                wavenumbers,
                &offsets,
                stride,
                &scaled,
                HERMITE_TOLERANCE,
            )
        } else {
            None
        };
        Ok(IncidentPressureTables {
            sea,
            wavenumbers: wavenumbers.to_vec(),
            offsets,
            stride,
            scaled,
            hermite,
            cells,
            nodes,
            bound,
            single,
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

    /// As [`WettedSurface::decay_integral`] for component `n` of `tables` (built on this surface),
    /// looked up as the force evaluation does: Hermite interpolation (one component), the shared
    /// grids (several, module `sea`), or the closed form for tables outside the budget. `None` for an unknown station or component.
    pub fn tabulated_decay_integral(
        &self,
        tables: &IncidentPressureTables,
        n: usize,
        station: usize,
        z_star: f64,
    ) -> Option<f64> {
        let slot = self.sections.iter().position(|s| s.index == station)?;
        if n >= tables.wavenumbers.len() || tables.offsets.len() != self.sections.len() {
            return None;
        }
        let s = &self.sections[slot];
        if z_star.is_nan() || z_star <= s.z_keel {
            return Some(0.0);
        }
        let z_c = z_star.min(s.z_deck);
        Some(tables.decay(n, (slot, s.segment_at(z_c)), s, z_c, z_star))
    }
}
