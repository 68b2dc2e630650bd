//! The step loop's path for Variant F in a sea of many wave components (docs/theory.md §7.4): per
//! station one grid of cells shared by a band of components, so that, once the immersion `z*` is
//! known, the cell is found once per station and band and a straight loop over the band's
//! components evaluates every `E_n` from its value at the cell foot by an exact Taylor form (a
//! few multiply-adds and one short polynomial, no `exp` below the deck).
//!
//! # Layout and accuracy
//! On one straight offset segment `B` is linear, so `E_n' = B − k_n E_n` and
//! `E_n^{(m)} = (−k_n)^{m−2} E_n''` for `m ≥ 2` (module `incident`): from a cell foot `z_f` the
//! Taylor series is exact and universal,
//! `E_n(z_f + d) = E_n + E_n' d + E_n'' d² ψ(k_n d)`, `ψ(x) = (e^{−x} − 1 + x)/x² = Σ_j (−x)^j/(j + 2)!`,
//! with `E_n, E_n', E_n''` at `z_f` (only `E_n` is stored, see below); `ψ` is summed over its
//! first [`TERMS`] terms (the same coefficients for every component, no `exp`). The series
//! alternates with decreasing terms for `x < 3`, so the truncation errs by at most
//! `x^p/(p + 2)!` (`p` = [`TERMS`]); `|E_n''|` only decays upwards in the segment
//! (`E'' ∝ e^{−k z}`), so with cells of height `h` component `n` errs by at most
//! `|E_n''(z0)| h² (k_n h)^p / (p + 2)!`, `z0` the segment foot. Each segment is cut into the
//! fewest equal cells that keep this below [`super::HERMITE_TOLERANCE`] of the station's full area
//! for every component of a band (the kinks of the offsets stay on cell boundaries) and
//! `k_n h ≤ 1`.
//!
//! The components are split into a few contiguous bands (the components of an irregular sea are
//! ascending in frequency, so a band holds similar wavenumbers and the long waves get long
//! cells). Per cell foot a band stores only the row of `E_n` over its components (struct of
//! arrays): the derivatives follow from the ODE, `E_n' = B_f − k_n E_n` and
//! `E_n'' = B' − k_n E_n'` with the breadth `B_f` at the foot and the segment's `B'` common to all
//! components. Once the immersion is known the cell is found once per station and band, and a
//! straight loop over the band's components evaluates every `E_n`.
//!
//! # Determinism
//! The sums over components run in four explicit lanes combined in a fixed order; the AVX build
//! (selected at run time, as the convolution's) performs exactly the same operations without
//! fused multiply-adds, so both builds give the same bits.

use num_complex::Complex64 as C64;

use super::incident::decay_integral;
use super::tables::{SectionTable, Segment};
use super::{Clipping, HydrostaticForce, WettedSurface};

/// Lanes of the sums over components (fixed: the results do not depend on the SIMD width).
const LANES: usize = 4;
/// At most this many bands of components.
const MAX_BANDS: usize = 4;
/// Terms of the series `ψ(x) = Σ_j (−x)^j/(j + 2)!` (module docs; [`psi_series`] is written
/// for 8).
const TERMS: usize = 8;
/// `(p + 2)!` for `p` = [`TERMS`]: the truncation bound's denominator.
const TRUNCATION_FACTORIAL: f64 = 3_628_800.0;
/// The coefficients `(−1)^j/(j + 2)!` of `ψ`, j < [`TERMS`] (compile time).
const PSI: [f64; TERMS] = psi();

const fn psi() -> [f64; TERMS] {
    let mut c = [0.0; TERMS];
    let mut fact = 2.0; // (j + 2)!
    let mut j = 0;
    while j < TERMS {
        if j > 0 {
            fact *= (j + 2) as f64;
        }
        c[j] = if j % 2 == 0 { 1.0 } else { -1.0 } / fact;
        j += 1;
    }
    c
}

/// `ψ(x)` over [`TERMS`] = 8 terms by Estrin's scheme (pairs, then `x²`, then `x⁴`: a short
/// dependency chain for the vector loop; the AVX build performs the same operations).
#[inline(always)]
fn psi_series(x: f64) -> f64 {
    let c = PSI;
    let x2 = x * x;
    let x4 = x2 * x2;
    let q0 = (c[0] + c[1] * x) + x2 * (c[2] + c[3] * x);
    let q1 = (c[4] + c[5] * x) + x2 * (c[6] + c[7] * x);
    q0 + x4 * q1
}

/// `E''(z0)` of segment `seg` for wavenumber `k` and foot value `e0`: `B' − k(B − kE)`.
#[inline]
fn second_derivative(seg: &Segment, k: f64, z: f64, e: f64) -> f64 {
    2.0 * seg.slope - k * (2.0 * seg.half_breadth(z) - k * e)
}

/// Cells for segment `seg` so that the truncated series errs by at most `tol` \[m²\] for
/// wavenumber `k` and foot value `e0` (module docs), and `k h ≤ 1`.
fn cells_needed(seg: &Segment, k: f64, e0: f64, tol: f64) -> usize {
    let d = seg.z1 - seg.z0;
    let e2 = second_derivative(seg, k, seg.z0, e0).abs();
    // h^{p+2} k^p |E''| / (p + 2)! ≤ tol.
    let h_max = (tol * TRUNCATION_FACTORIAL / (e2 * k.powi(TERMS as i32)))
        .powf(1.0 / (TERMS + 2) as f64)
        .min(1.0 / k);
    if h_max.is_finite() && h_max > 0.0 {
        (d / h_max).ceil().clamp(1.0, 1e6) as usize
    } else {
        1
    }
}
/// Budget of the sea tables in doubles (16 MiB): a sea whose grid would exceed it keeps the
/// closed form.
pub(super) const SEA_DOUBLE_BUDGET: usize = 1 << 21;

/// The cells of one segment of one station in one band: `count` uniform cells of height
/// `h` from `z0`; cell `i` of the segment is cell `first + i` of the band.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SegmentCells {
    z0: f64,
    h: f64,
    inv_h: f64,
    /// `B = 2y` at the segment foot and `B' = 2·slope` \[m, –\].
    breadth: f64,
    breadth_slope: f64,
    first: u32,
    count: u32,
}

/// Where a lookup falls: the offset of its cell's row, the height `d` above the cell foot, `d²`,
/// the breadth `B_f` at the foot and `B'`.
#[derive(Debug, Clone, Copy)]
struct At {
    row: usize,
    d: f64,
    d2: f64,
    breadth: f64,
    breadth_slope: f64,
}

/// One band of components `start..end` (see the module docs).
#[derive(Debug, Clone, PartialEq)]
struct Band {
    start: usize,
    end: usize,
    /// Per station and segment (indexed as the tables' foot values: `offsets[slot] + j`).
    cells: Vec<SegmentCells>,
    /// Cell `m`: `E` of the components at its foot, `rows[m·len ..][..len]` (storage order).
    rows: Vec<f64>,
}

impl Band {
    fn len(&self) -> usize {
        self.end - self.start
    }
}

/// One force evaluation of [`SeaGrid::force`].
pub(super) struct Eval<'a, Q> {
    /// The hull tables the grid was built on.
    pub(super) surface: &'a WettedSurface,
    /// Heave \[m\] and pitch \[rad\].
    pub(super) pose: (f64, f64),
    /// Station slot → the spatial phases `a_n e^{i(k_n x_s + ε_n)}` of the components.
    pub(super) q: Q,
    /// `e^{iω_{e,n} t}` of the components.
    pub(super) rotors: &'a [C64],
    /// The ramp factor [–].
    pub(super) factor: f64,
}

/// Variant F's tables for many components on shared grids (module docs).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct SeaGrid {
    bands: Vec<Band>,
    /// The wavenumbers in component order and in storage order (module docs, "Determinism").
    wavenumbers: Vec<f64>,
    stored: Vec<f64>,
    /// Per station, the first segment in the per-segment lists.
    offsets: Vec<usize>,
    /// Largest interpolation error bound of all components and cells \[m²\].
    pub(super) bound: f64,
}

/// `E = e0 + d e1 + d² e2 ψ(k d)` with `e1 = B_f − k e0`, `e2 = B' − k e1` (module docs).
#[inline(always)]
fn series(e0: f64, k: f64, at: &At) -> f64 {
    let e1 = at.breadth - k * e0;
    let e2 = at.breadth_slope - k * e1;
    (e0 + at.d * e1) + (at.d2 * e2) * psi_series(k * at.d)
}

impl SeaGrid {
    /// The grid of `surface` for `wavenumbers`, with the foot values `scaled` of the tables
    /// (`scaled[n·stride + offsets[slot] + j]`); `None` when it would exceed
    /// [`SEA_DOUBLE_BUDGET`].
    pub(super) fn new(
        surface: &WettedSurface,
        wavenumbers: &[f64],
        offsets: &[usize],
        stride: usize,
        scaled: &[f64],
        tolerance: f64,
    ) -> Option<Self> {
        let n = wavenumbers.len();
        // Per segment (all stations) and component: the cells needed alone, and their bound.
        let tol: Vec<f64> = surface
            .sections
            .iter()
            .flat_map(|s| {
                let last = &s.segments[s.segments.len() - 1];
                let full = last.below.0 + last.partial(last.z1).0;
                let tol = tolerance * full.max(f64::MIN_POSITIVE);
                std::iter::repeat_n(tol, s.segments.len())
            })
            .collect();
        let segments: Vec<(&SectionTable, usize)> = surface
            .sections
            .iter()
            .flat_map(|s| (0..s.segments.len()).map(move |j| (s, j)))
            .collect();
        let need: Vec<Vec<usize>> = (0..n)
            .map(|c| {
                segments
                    .iter()
                    .enumerate()
                    .map(|(index, &(s, j))| {
                        let e0 = scaled[c * stride + index];
                        cells_needed(&s.segments[j], wavenumbers[c], e0, tol[index])
                    })
                    .collect()
            })
            .collect();
        let cost = band_costs(&need, stride);
        let bands = split(n, |a, b| cost[a / LANES][b.div_ceil(LANES)]);
        let total: usize = bands
            .windows(2)
            .map(|w| cost[w[0] / LANES][w[1].div_ceil(LANES)])
            .sum();
        if total > SEA_DOUBLE_BUDGET {
            return None;
        }
        let mut bound: f64 = 0.0;
        let bands = bands
            .windows(2)
            .map(|w| {
                let (start, end) = (w[0], w[1]);
                let len = end - start;
                let mut cells = Vec::with_capacity(stride);
                let mut rows = Vec::new();
                for (index, &(s, j)) in segments.iter().enumerate() {
                    let seg = &s.segments[j];
                    let count = (start..end).map(|c| need[c][index]).max().unwrap_or(1);
                    let h = (seg.z1 - seg.z0) / count as f64;
                    cells.push(SegmentCells {
                        z0: seg.z0,
                        h,
                        inv_h: 1.0 / h,
                        breadth: 2.0 * seg.y0,
                        breadth_slope: 2.0 * seg.slope,
                        first: (rows.len() / len) as u32,
                        count: count as u32,
                    });
                    for c in start..end {
                        let (k, e0) = (wavenumbers[c], scaled[c * stride + index]);
                        // Component c's truncation bound at the common height h (module docs).
                        let e2 = second_derivative(seg, k, seg.z0, e0).abs();
                        let x = k * h;
                        bound = bound.max(e2 * h * h * x.powi(TERMS as i32) / TRUNCATION_FACTORIAL);
                    }
                    for i in 0..count {
                        let z = seg.z0 + i as f64 * h;
                        let row = rows.len();
                        rows.resize(row + len, 0.0);
                        for c in start..end {
                            let k = wavenumbers[c];
                            let e = decay_integral(s, j, z, z, k, scaled[c * stride + index]);
                            rows[row + position(c - start, len)] = e;
                        }
                    }
                }
                Band {
                    start,
                    end,
                    cells,
                    rows,
                }
            })
            .collect();
        // The wavenumbers in storage order (bands start at multiples of LANES).
        let stored = (0..n).map(|i| wavenumbers[position(i, n)]).collect();
        Some(SeaGrid {
            bands,
            stored,
            wavenumbers: wavenumbers.to_vec(),
            offsets: offsets.to_vec(),
            bound,
        })
    }

    /// Doubles held by the node rows (memory diagnostics: 8 bytes each).
    pub(super) fn doubles(&self) -> usize {
        self.bands.iter().map(|b| b.rows.len()).sum()
    }

    /// The cell of band `band` holding `z_c` in segment `index` (over all stations).
    #[inline(always)]
    fn cell(band: &Band, index: usize, z_c: f64) -> At {
        let c = band.cells[index];
        let u = ((z_c - c.z0) * c.inv_h).max(0.0);
        let i = (u as usize).min(c.count as usize - 1);
        let foot = i as f64 * c.h;
        let d = (z_c - (c.z0 + foot)).max(0.0);
        At {
            row: (c.first as usize + i) * band.len(),
            d,
            d2: d * d,
            breadth: c.breadth + c.breadth_slope * foot,
            breadth_slope: c.breadth_slope,
        }
    }

    /// `E_n` of component `n` at station slot `slot`, segment `j` holding `z_c = min(z*, z_deck)`.
    pub(super) fn decay(&self, n: usize, (slot, j): (usize, usize), z_c: f64, z_star: f64) -> f64 {
        let band = self
            .bands
            .iter()
            .find(|b| (b.start..b.end).contains(&n))
            .expect("the bands cover all components");
        let at = Self::cell(band, self.offsets[slot] + j, z_c);
        let e0 = band.rows[at.row + position(n - band.start, band.len())];
        let e = series(e0, self.wavenumbers[n], &at);
        if z_star > z_c {
            e * (self.wavenumbers[n] * (z_c - z_star)).exp()
        } else {
            e
        }
    }

    /// Variant F's force for `eval` (pose, station phases, rotors, ramp factor); as the general
    /// evaluation in `forces` (to the tables' bound).
    #[inline]
    pub(super) fn force<'q, Q: Fn(usize) -> &'q [C64]>(
        &self,
        eval: Eval<'_, Q>,
    ) -> HydrostaticForce {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU reports AVX.
            return unsafe { self.force_avx(eval) };
        }
        self.force_lanes::<false, Q>(eval)
    }

    /// [`SeaGrid::force_lanes`] compiled for AVX, with the AVX lane sums inlined.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    fn force_avx<'q, Q: Fn(usize) -> &'q [C64]>(&self, eval: Eval<'_, Q>) -> HydrostaticForce {
        self.force_lanes::<true, Q>(eval)
    }

    /// The force, with the AVX lane sums (`AVX`, only where the CPU has AVX) or the portable ones
    /// (the same bits).
    #[inline(always)]
    fn force_lanes<'q, const AVX: bool, Q: Fn(usize) -> &'q [C64]>(
        &self,
        eval: Eval<'_, Q>,
    ) -> HydrostaticForce {
        let Eval {
            surface,
            pose: (heave, pitch),
            q,
            rotors,
            factor,
        } = eval;
        let mut sums = [0.0f64; 4];
        let mut clipping = Clipping::default();
        let n = self.wavenumbers.len();
        let rs = &rotors[..n];
        for (slot, s) in surface.sections.iter().enumerate() {
            let qs = &q(slot)[..n];
            let zeta = factor * elevation_lanes::<AVX>(qs, rs);
            let z_star = zeta - (heave - s.x * pitch);
            let flags = (s.still.0 > 0.0, s.has_area);
            let Some((z, above)) = clipping.clip(z_star, (s.z_keel, s.z_deck), flags) else {
                continue;
            };
            let j = s.segment_at(z);
            let (a, m, _) = s.evaluate_in(j, z);
            let index = self.offsets[slot] + j;
            let mut dynamic = 0.0;
            for band in &self.bands {
                let at = Self::cell(band, index, z);
                let len = band.len();
                let row = &band.rows[at.row..at.row + len];
                let range = band.start..band.end;
                let (qb, rb, kb) = (&qs[range.clone()], &rs[range.clone()], &self.stored[range]);
                dynamic += if above {
                    // Deck immersed (rare): each E_n times e^{−k_n (z* − z_deck)}.
                    let mut sum = 0.0;
                    for i in 0..len {
                        let c = position(i, len); // PERM is self-inverse: the component at position i
                        let e = series(row[i], kb[i], &at);
                        let zn = qb[c].re * rb[c].re - qb[c].im * rb[c].im;
                        sum += kb[i] * zn * e * (kb[i] * (z - z_star)).exp();
                    }
                    sum
                } else {
                    dynamic_lanes::<AVX>(&at, row, qb, rb, kb)
                };
            }
            let f = a - factor * dynamic;
            sums[0] += s.weight * f;
            sums[1] += s.weight * s.x * f;
            sums[2] += s.weight * m;
            sums[3] += s.weight * a;
        }
        surface.total(pitch, sums, clipping.0)
    }
}

/// Storage order inside each full group of [`LANES`] components: lane `l` holds component
/// `PERM[l]` of the group, the order in which AVX's unpack instructions deliver the real and
/// imaginary parts of four interleaved complex numbers. Self-inverse.
const PERM: [usize; LANES] = [0, 2, 1, 3];

/// The storage position of component `c` of a band of `len` (a partial last group keeps its order).
#[inline(always)]
fn position(c: usize, len: usize) -> usize {
    if c < len - len % LANES {
        c - c % LANES + PERM[c % LANES]
    } else {
        c
    }
}

/// Real and imaginary parts of the group of four complex numbers at `v[c..c + 4]`, lane `l`
/// holding `v[c + PERM[l]]`.
#[inline(always)]
fn unpack(v: &[C64], c: usize) -> ([f64; LANES], [f64; LANES]) {
    (PERM.map(|p| v[c + p].re), PERM.map(|p| v[c + p].im))
}

/// `Re Σ_n q_n r_n` in [`LANES`] lanes combined in a fixed order.
/// `AVX`: the AVX build (only set where the CPU has AVX, [`SeaGrid::force`]).
#[inline(always)]
fn elevation_lanes<const AVX: bool>(q: &[C64], r: &[C64]) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if AVX {
        // SAFETY: `AVX` is set only where the CPU reports AVX.
        return unsafe { avx::elevation(q, r) };
    }
    let len = q.len();
    let full = len - len % LANES;
    let mut acc = [0.0f64; LANES];
    for c in (0..full).step_by(LANES) {
        let ((qr, qi), (rr, ri)) = (unpack(q, c), unpack(r, c));
        for l in 0..LANES {
            acc[l] += qr[l] * rr[l] - qi[l] * ri[l];
        }
    }
    combine(acc) + tail_elevation(&q[full..], &r[full..])
}

/// The lanes summed in the fixed order `(a0 + a1) + (a2 + a3)`.
#[inline(always)]
fn combine(acc: [f64; LANES]) -> f64 {
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

#[inline(always)]
fn tail_elevation(q: &[C64], r: &[C64]) -> f64 {
    q.iter()
        .zip(r)
        .fold(0.0, |sum, (q, r)| sum + (q.re * r.re - q.im * r.im))
}

/// `Σ_n k_n Re(q_n r_n) E_n` with `E_n` the series (module docs) from the cell row `row`
/// (storage order) at `at`, `k` in storage order, in [`LANES`] lanes combined in a fixed order.
/// `AVX` as for [`elevation_lanes`].
#[inline(always)]
fn dynamic_lanes<const AVX: bool>(at: &At, row: &[f64], q: &[C64], r: &[C64], k: &[f64]) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if AVX {
        // SAFETY: `AVX` is set only where the CPU reports AVX.
        return unsafe { avx::dynamic(at, row, q, r, k) };
    }
    let len = k.len();
    let full = len - len % LANES;
    let row = &row[..len];
    let mut acc = [0.0f64; LANES];
    for c in (0..full).step_by(LANES) {
        let ((qr, qi), (rr, ri)) = (unpack(q, c), unpack(r, c));
        for l in 0..LANES {
            let i = c + l;
            let e = series(row[i], k[i], at);
            let zn = qr[l] * rr[l] - qi[l] * ri[l];
            acc[l] += k[i] * zn * e;
        }
    }
    combine(acc) + tail_dynamic(at, row, q, r, k, full)
}

/// The partial last group of [`dynamic_lanes`] (components `full..`, unpermuted).
#[inline(always)]
fn tail_dynamic(at: &At, row: &[f64], q: &[C64], r: &[C64], k: &[f64], full: usize) -> f64 {
    let mut tail = 0.0;
    for i in full..k.len() {
        let e = series(row[i], k[i], at);
        tail += k[i] * (q[i].re * r[i].re - q[i].im * r[i].im) * e;
    }
    tail
}

/// The AVX builds of the lane sums: the same operations in the same order as the portable ones
/// (no fused multiply-add), so the same bits.
#[cfg(target_arch = "x86_64")]
mod avx {
    use std::arch::x86_64::*;

    use num_complex::Complex64 as C64;

    use super::{combine, tail_dynamic, tail_elevation, At, LANES, PSI};

    /// Real and imaginary parts of `v[c..c + 4]` in the lane order `PERM`.
    #[inline]
    #[target_feature(enable = "avx")]
    fn unpack(v: &[C64], c: usize) -> (__m256d, __m256d) {
        let p = v[c..c + LANES].as_ptr() as *const f64;
        // SAFETY: `v[c..c + 4]` is 4 complex numbers = 8 contiguous f64 (Complex64 is repr(C)).
        let (lo, hi) = unsafe { (_mm256_loadu_pd(p), _mm256_loadu_pd(p.add(4))) };
        // [re0, re2, re1, re3] and [im0, im2, im1, im3].
        (_mm256_unpacklo_pd(lo, hi), _mm256_unpackhi_pd(lo, hi))
    }

    #[inline]
    #[target_feature(enable = "avx")]
    fn load(v: &[f64], c: usize) -> __m256d {
        let p = v[c..c + LANES].as_ptr();
        // SAFETY: `v[c..c + 4]` is in bounds (checked by the slice).
        unsafe { _mm256_loadu_pd(p) }
    }

    #[inline]
    #[target_feature(enable = "avx")]
    fn lanes(v: __m256d) -> [f64; LANES] {
        let mut out = [0.0; LANES];
        // SAFETY: `out` holds 4 f64.
        unsafe { _mm256_storeu_pd(out.as_mut_ptr(), v) };
        out
    }

    #[inline]
    #[target_feature(enable = "avx")]
    pub(super) fn elevation(q: &[C64], r: &[C64]) -> f64 {
        let len = q.len().min(r.len());
        let full = len - len % LANES;
        let mut acc = _mm256_setzero_pd();
        for c in (0..full).step_by(LANES) {
            let ((qr, qi), (rr, ri)) = (unpack(q, c), unpack(r, c));
            let zn = _mm256_sub_pd(_mm256_mul_pd(qr, rr), _mm256_mul_pd(qi, ri));
            acc = _mm256_add_pd(acc, zn);
        }
        combine(lanes(acc)) + tail_elevation(&q[full..len], &r[full..len])
    }

    #[inline]
    #[target_feature(enable = "avx")]
    pub(super) fn dynamic(at: &At, row: &[f64], q: &[C64], r: &[C64], k: &[f64]) -> f64 {
        let len = k.len();
        let full = len - len % LANES;
        let (vd, vd2) = (_mm256_set1_pd(at.d), _mm256_set1_pd(at.d2));
        let (vb, vb1) = (_mm256_set1_pd(at.breadth), _mm256_set1_pd(at.breadth_slope));
        let mut acc = _mm256_setzero_pd();
        for c in (0..full).step_by(LANES) {
            let kk = load(k, c);
            let x = _mm256_mul_pd(kk, vd);
            // `psi_series`'s Estrin scheme, same operations.
            let coef = |j: usize| _mm256_set1_pd(PSI[j]);
            let pair = |j: usize| _mm256_add_pd(coef(j), _mm256_mul_pd(coef(j + 1), x));
            let x2 = _mm256_mul_pd(x, x);
            let x4 = _mm256_mul_pd(x2, x2);
            let q0 = _mm256_add_pd(pair(0), _mm256_mul_pd(x2, pair(2)));
            let q1 = _mm256_add_pd(pair(4), _mm256_mul_pd(x2, pair(6)));
            let psi = _mm256_add_pd(q0, _mm256_mul_pd(x4, q1));
            let e0 = load(row, c);
            // The operations of `series`, in its order.
            let e1 = _mm256_sub_pd(vb, _mm256_mul_pd(kk, e0));
            let e2 = _mm256_sub_pd(vb1, _mm256_mul_pd(kk, e1));
            let e = _mm256_add_pd(
                _mm256_add_pd(e0, _mm256_mul_pd(vd, e1)),
                _mm256_mul_pd(_mm256_mul_pd(vd2, e2), psi),
            );
            let ((qr, qi), (rr, ri)) = (unpack(q, c), unpack(r, c));
            let zn = _mm256_sub_pd(_mm256_mul_pd(qr, rr), _mm256_mul_pd(qi, ri));
            acc = _mm256_add_pd(acc, _mm256_mul_pd(_mm256_mul_pd(kk, zn), e));
        }
        combine(lanes(acc)) + tail_dynamic(at, row, q, r, k, full)
    }
}

/// `cost[a][b]`: doubles of the band of components `LANES·a .. min(LANES·b, n)`, one per
/// component and cell, a segment taking the most cells any of the band's components `need`s.
fn band_costs(need: &[Vec<usize>], stride: usize) -> Vec<Vec<usize>> {
    let n = need.len();
    let groups = n.div_ceil(LANES);
    let mut cost = vec![vec![0usize; groups + 1]; groups + 1];
    for (a, row) in cost.iter_mut().enumerate() {
        let mut most = vec![1usize; stride];
        for b in a + 1..=groups {
            for comp in &need[LANES * (b - 1)..(LANES * b).min(n)] {
                for (m, &c) in most.iter_mut().zip(comp) {
                    *m = (*m).max(c);
                }
            }
            let cells: usize = most.iter().sum();
            row[b] = ((LANES * b).min(n) - LANES * a) * cells;
        }
    }
    cost
}

/// Band boundaries `0 = b_0 < … < b_B = n` (B ≤ [`MAX_BANDS`], interior boundaries multiples of
/// [`LANES`]) minimising the total `Σ cost(b_i, b_{i+1})`, by dynamic programming.
fn split(n: usize, cost: impl Fn(usize, usize) -> usize) -> Vec<usize> {
    // Candidate boundaries: multiples of LANES, and n.
    let mut cand: Vec<usize> = (0..n).step_by(LANES).collect();
    cand.push(n);
    let m = cand.len();
    let c = |i: usize, j: usize| cost(cand[i], cand[j]);
    // best[b][j]: least cost of cand[0]..cand[j] in b + 1 bands, and the previous boundary.
    let mut best = vec![vec![(usize::MAX, 0usize); m]; MAX_BANDS];
    for (j, first) in best[0].iter_mut().enumerate().skip(1) {
        *first = (c(0, j), 0);
    }
    for b in 1..MAX_BANDS {
        for j in 1..m {
            for i in 1..j {
                let prev = best[b - 1][i].0;
                if prev == usize::MAX {
                    continue;
                }
                let total = prev + c(i, j);
                if total < best[b][j].0 {
                    best[b][j] = (total, i);
                }
            }
        }
    }
    let (mut b, _) = (0..MAX_BANDS)
        .map(|b| (b, best[b][m - 1].0))
        .min_by_key(|&(_, v)| v)
        .expect("MAX_BANDS > 0");
    let mut bounds = vec![n];
    let mut j = m - 1;
    while b > 0 {
        j = best[b][j].1;
        bounds.push(cand[j]);
        b -= 1;
    }
    bounds.push(0);
    bounds.reverse();
    bounds
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wave::{IrregularOptions, IrregularWave, Spectrum};

    #[test]
    fn portable_and_avx_sums_give_the_same_bits() {
        // The module's determinism claim: the portable lane sums and the AVX build agree to the
        // last bit (same operations, same order), at poses that also immerse the deck and emerge
        // the ends.
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/tanker.toml");
        let hull = hydro_coeffs::hull::Hull::from_toml_file(&path).unwrap();
        let ws = WettedSurface::new(&hull, 0.0).unwrap();
        let sea = IrregularWave::new(
            Spectrum::jonswap(5.0, 12.0, 3.3),
            3.0,
            9.81,
            IrregularOptions {
                components: 203, // a partial last group of lanes
                ..IrregularOptions::default()
            },
        )
        .unwrap();
        let ks: Vec<f64> = sea.components.iter().map(|c| c.wavenumber).collect();
        let tables = ws.incident_pressure_tables(&ks).unwrap();
        let grid = tables.sea.as_ref().expect("within budget");
        let phases = ws.station_phases(&sea.components);
        let q = |slot: usize| phases.station(slot);
        let mut checked = 0;
        for i in 0..50 {
            let t = i as f64 * 1.7;
            let rotors: Vec<C64> = sea
                .components
                .iter()
                .map(|c| C64::from_polar(1.0, c.omega_e * t))
                .collect();
            let pose = (8.0 * (0.3 * t).sin(), 0.08 * (0.2 * t).cos());
            let eval = || Eval {
                surface: &ws,
                pose,
                q,
                rotors: &rotors,
                factor: 1.0,
            };
            let portable = grid.force_lanes::<false, _>(eval());
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx") {
                // SAFETY: the CPU reports AVX.
                let avx = unsafe { grid.force_avx(eval()) };
                assert_eq!(portable.heave.to_bits(), avx.heave.to_bits(), "t = {t}");
                assert_eq!(portable.pitch.to_bits(), avx.pitch.to_bits(), "t = {t}");
                checked += 1;
            }
            assert!(portable.heave.is_finite());
        }
        println!("portable vs AVX: {checked} poses bit-identical");
    }
}
