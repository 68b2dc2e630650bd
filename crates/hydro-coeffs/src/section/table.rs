//! A section's coefficients tabulated once over all frequencies and interpolated with error
//! control: [`FrequencyTable`].
//!
//! # Abscissa
//! With `ξ = K·b/2 = ω²(b/2)/g` the nodes are placed in
//! `v = ln ξ − ln(1 + ξ/ξ_c)`, `ξ_c` = [`TAIL_XI`]: `v ≈ ln ξ` at low frequency, where `a33`
//! grows like `ln ξ` (so it is linear in `v`), and `v ≈ ln ξ_c − ξ_c/ξ` at high frequency, so
//! that `ω = ∞` is the finite end `v = ln ξ_c` of the table, carrying the exact limits
//! (`a33∞`, `b33 = 0`, `ψ∞` for the diffraction integral; THEORY §2.4, the `ψ = 0` free-surface
//! condition). Coefficients smooth in `ln ξ` at low and in `1/ξ` at high frequency are smooth
//! in `v`.
//!
//! # Error control
//! An initial lattice of spacing ≈ [`LATTICE_STEP`] in `v` from `ξ` = [`MIN_XI`] to `∞` is solved,
//! then every interval is bisected: the solution at the midpoint is compared with the four-point
//! Lagrange interpolant of the current nodes (the interpolant used afterwards). Before solving,
//! cheaper evidence is tried where it is sound: for an interval with two solved nodes on either
//! side, the centred interpolant at the midpoint is compared with the two interpolants shifted
//! by one node (on even spacing each errs by 5/3 of the centred one with the opposite sign, so
//! the difference overestimates the centred error by about 8/3); when both differences are
//! within the tolerance in every measure below, the interval is accepted unsolved. Otherwise
//! the midpoint is solved and kept as a node in any case; the two halves are bisected again
//! while the error exceeds
//! `tolerance` × scale, for `a33` (scale: the largest `|a33|` of the section), `b33` (the
//! larger of the largest `b33` and `ω·max|a33|`, i.e. the error is measured in the sectional
//! impedance `−ω² a33 + iω b33`) and the diffraction integral `D = ∮ψ3 n3 e^{kz} ds` at `k = K`
//! and `k = K/4` (the sectional diffraction force `ρ g √(Kk) D` against the section's long-wave
//! exciting force `ρ g b`, so that the excitation error is relative to the force that sets the
//! long-wave response). Below `k = K/4` the diffraction integral is not controlled (the S-175
//! midship table errs by 4.2e-3 of the long-wave force at `k = K/10`, ξ ≈ 17; docs/theory.md
//! §2.8). The interval reaching `ω = ∞` is bisected whatever its error until its midpoint
//! passes `ξ` = [`MAX_XI`], unless the damping at the newest midpoint has decayed below
//! [`NEGLIGIBLE_DAMPING`] of the section's peak (then the error decides, as everywhere else: a
//! wall-sided section, whose damping falls like `e^{−2KT}`, stops near `ξ ≈ 5–12` instead of 30);
//! midpoints above `MAX_XI` are not solved: the last interval
//! interpolates between the highest solved frequency and the exact `ω = ∞` limit. This bounds the cost and
//! the memory of a table whatever the wavelengths later asked for: nothing above `MAX_XI` is ever
//! solved, so the refined meshes stay at a few levels.
//!
//! In that last interval `b33` follows a power-law decay from the highest solved node instead
//! of the interpolant (see [`FrequencyTable::interpolate`]), so that the damping tail is monotone.
//!
//! Below `MIN_XI` (waves more than ~10 ship lengths long for ship sections) the table is not used;
//! callers solve directly (cheap: coarsest mesh level).
//!
//! # Band-limited tables
//! [`FrequencyTable::build_band_limited`] tabulates only an encounter-frequency band
//! [`FrequencyBand`] `[ω_lo, ω_hi]` [rad/s] (a frequency-domain run that knows its frequencies;
//! docs/theory.md §2.8, "Band-limited tables"), mapped per section to `ξ = ω² (b/2)/g`: a lattice
//! over the band (spacing ≤ [`LATTICE_STEP`], at least two intervals) plus one stencil-margin
//! node a spacing below its lower end, so that the four-point stencils there are centred as
//! inside. Nothing above the band is solved: an upper margin would be the table's costliest
//! solve (refined meshes), and the top interval's error control on its one-sided stencil costs
//! less. Only the intervals inside the band are bisected, with the same tolerance and error
//! measures (the `a33` scale includes `a33` at `MIN_XI`, from a coarse-mesh solve, which is
//! all a scale needs, and `a33∞`, the full lattice's ends); there is no forced bisection towards
//! `ω = ∞` and `b33` is interpolated, never extrapolated. A band whose top, or a node a spacing
//! (at most a factor 1.5 in `ξ`) above it, would pass [`MAX_XI`] ends at `ω = ∞` on the full
//! table's lattice from the lattice node below the band (same nodes and tail rule there, so
//! never costlier); one whose lower end is within half a spacing of `MIN_XI` starts there.
//! Outside the band (ends included in it) the table answers `None`, never an extrapolation: the
//! strip model then solves the section directly.
//!
//! The diffraction integral needs `ψ3` for any wave number `k ≤ K`; each node keeps the terms
//! `(z_i, w_i)` with `∮ψ3 n3 e^{kz} ds = Σ w_i e^{k z_i}` (one term per hull panel of the
//! Richardson pair), nodes on the same mesh sharing their `z_i`.

use super::{FrequencyBand, SectionError, SectionSolver};
use crate::excitation::froude_krylov_section;
use crate::C64;
use serde::{Deserialize, Serialize};

/// `ξ_c` of the abscissa `v = ln ξ − ln(1 + ξ/ξ_c)`, `ξ = K b/2`.
pub const TAIL_XI: f64 = 4.0;
/// Lowest tabulated `ξ = K b/2`.
pub const MIN_XI: f64 = 1e-3;
/// Highest `ξ = K b/2` at which a table solves its section; above it the table's last interval
/// is the high-frequency asymptotic branch (docs/theory.md §2.8): `a33` interpolated towards the
/// exact `a33∞`, `b33` a power-law decay from the highest solved nodes, the diffraction terms
/// towards `ψ∞`. Against direct solves on the S-175 sections at ξ = 45: `a33` within 0.2 % of
/// `a33∞`, `b33` within 0.8 % of the section's peak damping, the diffraction integral within
/// 0.5 % of the long-wave force. (ξ = 8 would make a table 3.4× cheaper, with `a33`, `b33` and
/// the diffraction within 0.5 %, 4 % and 3.5 % at ξ = 10–30, but the b33 tail it extrapolates
/// moves the S-175 retardation kernel K^(0) by 3.3 % between ω_max and 2·ω_max, beyond the
/// kernels' 1 % convergence test.)
pub const MAX_XI: f64 = 30.0;
/// Damping below this fraction of a section's peak `b33` counts as decayed: the interval
/// reaching `ω = ∞` is then no longer bisected regardless of its error (see
/// [`FrequencyTable::build`]). At `10⁻³` of the peak, the whole tail is below the interpolation
/// tolerance of the damping ([`DEFAULT_TOLERANCE`], relative to the same peak).
pub const NEGLIGIBLE_DAMPING: f64 = 1e-3;
/// Target spacing of the initial lattice in `v`.
pub const LATTICE_STEP: f64 = 1.2;
/// Default relative interpolation tolerance of [`FrequencyTable::build`].
pub const DEFAULT_TOLERANCE: f64 = 1e-3;
/// Version of the rules by which [`FrequencyTable::build`] and
/// [`FrequencyTable::build_band_limited`] place their nodes (lattice, margins, acceptance): part
/// of the model cache key, so that tables cached under other rules are rebuilt. 2: the
/// shifted-stencil acceptance before a midpoint solve, no upper stencil margin in band-limited
/// tables, their `a33` scale at `MIN_XI` from a coarse-mesh solve.
pub const TABLE_RULES: u32 = 2;
/// Bisection depth limit per lattice interval (a safeguard; never reached on the shipped hulls).
const MAX_DEPTH: usize = 8;

/// One section's `a33`, `b33` and diffraction terms at a set of frequencies, interpolated in
/// between (see the module docs). Serialisable, so a ship model can be cached with it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrequencyTable {
    /// `b/2` [m] and `g` [m/s²]: `ξ = ω² (b/2)/g`.
    half_beam: f64,
    g: f64,
    /// Node abscissae `v`, strictly ascending; the last is `ln ξ_c` (ω = ∞).
    v: Vec<f64>,
    /// `a33` [kg/m] at the nodes.
    a33: Vec<f64>,
    /// `b33` [kg/(m·s)] at the nodes.
    b33: Vec<f64>,
    /// Index into `depths` of each node's panel depths.
    depth_set: Vec<usize>,
    /// Distinct lists of panel-midpoint depths `z_i` [m].
    depths: Vec<Vec<f64>>,
    /// Per node: real and imaginary parts of the weights `w_i` [m²].
    weight_re: Vec<Vec<f64>>,
    weight_im: Vec<Vec<f64>>,
    /// Largest accepted interpolation error estimate, relative to its scale.
    error_estimate: f64,
    /// Number of section solves spent on the table.
    solves: usize,
    /// `None` for the full-range table; the band and its ends for a band-limited one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    band: Option<BandLimits>,
}

/// What a band-limited table answers for (see [`FrequencyTable::build_band_limited`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct BandLimits {
    /// The requested band: queries outside it are refused.
    band: FrequencyBand,
    /// Whether the last node is `ω = ∞` (the band reaches the asymptotic branch, so the table
    /// ends like the full-range one); otherwise the last node is the band's upper end.
    open_top: bool,
    /// `a33(ω = ∞)` [kg/m] (the last node's when `open_top`).
    a33_inf: f64,
}

/// How the lattice of a table is laid out: the nodes, and which intervals get error control.
struct Lattice {
    /// Initial node abscissae `v`, ascending (the last `ln ξ_c` when `open_top`).
    nodes: Vec<f64>,
    /// Intervals `[v_j, v_{j+1}]` with `refine_from ≤ v_j` and `v_{j+1} ≤ refine_to` are
    /// bisected on their error; the others are stencil margins.
    refine_from: f64,
    refine_to: f64,
    open_top: bool,
}

/// Narrowest band in `v` a band-limited table covers (a single frequency is widened to this,
/// ±5 % in `ξ`), so that its lattice spacing and stencil stay well conditioned.
const MIN_BAND_WIDTH: f64 = 0.1;

/// Largest factor in `ξ` between a band-limited table's upper band end and where an upper
/// stencil margin would be (about the node spacing the error control leaves near `ξ ≈ 5–10` on
/// ship sections): a band whose top is within this factor of `MAX_XI` reaches the asymptotic
/// branch.
const TOP_MARGIN: f64 = 1.5;

impl Lattice {
    /// The full-range lattice: `MIN_XI` to `ω = ∞`, spacing ≈ [`LATTICE_STEP`], every interval
    /// refined.
    fn full() -> Lattice {
        let v_lo = v_of_xi(MIN_XI);
        let v_hi = TAIL_XI.ln();
        let intervals = ((v_hi - v_lo) / LATTICE_STEP).ceil() as usize;
        let h = (v_hi - v_lo) / intervals as f64;
        let nodes = (0..=intervals)
            .map(|j| {
                if j == intervals {
                    v_hi
                } else {
                    v_lo + h * j as f64
                }
            })
            .collect();
        Lattice {
            nodes,
            refine_from: v_lo,
            refine_to: v_hi,
            open_top: true,
        }
    }

    /// The lattice of `band` for a section of half-beam `half_beam` [m]: the band in `v`
    /// (clamped below at `MIN_XI`), spacing ≤ [`LATTICE_STEP`] (at least two intervals, three
    /// without the lower margin), plus one margin node a spacing below the lower end, so that
    /// the four-point stencils there are centred as inside; when the lower band end is within
    /// half a spacing of `MIN_XI`, the lattice starts there. The lattice ends at the band's
    /// upper end: a margin node above it would be the table's costliest solve (the refined
    /// meshes), and the error control of the top interval, on its one-sided stencil, costs
    /// less (measured on the S-175 and tanker runs). When the band's top, or a node a spacing
    /// (at most a factor [`TOP_MARGIN`] in `ξ`) above it, would pass `MAX_XI`, the band reaches
    /// the asymptotic branch: then the lattice is the full one from the full lattice's node
    /// below the band's lower end (the margin) up to `ω = ∞` (`open_top`), so that it costs no
    /// more than the full table there.
    fn band(band: &FrequencyBand, half_beam: f64, g: f64) -> Lattice {
        let v_min = v_of_xi(MIN_XI);
        let v_inf = TAIL_XI.ln();
        let v_of_omega = |w: f64| {
            let xi = w * w * half_beam / g;
            if xi.is_finite() {
                v_of_xi(xi).min(v_inf)
            } else {
                v_inf
            }
        };
        let mut lo = v_of_omega(band.lo()).max(v_min);
        let mut hi = v_of_omega(band.hi()).max(lo);
        if hi - lo < MIN_BAND_WIDTH {
            let c = 0.5 * (lo + hi);
            lo = (c - 0.5 * MIN_BAND_WIDTH).max(v_min);
            hi = (lo + MIN_BAND_WIDTH).min(v_inf);
        }
        let spacing = |lo: f64, hi: f64| {
            let n = ((hi - lo) / LATTICE_STEP).ceil().max(2.0);
            (n as usize, (hi - lo) / n)
        };
        let (_, h) = spacing(lo, hi);
        // Where an upper stencil margin would be: a spacing, but at most a factor TOP_MARGIN in
        // ξ (near ω = ∞ a step in v is a large factor in ξ). Not solved; it only decides whether
        // the band reaches the asymptotic branch.
        let top = (hi + h).min(v_of_xi(TOP_MARGIN * xi_of_v(hi)));
        if hi >= v_inf || top >= v_of_xi(MAX_XI) {
            // The band reaches the asymptotic branch: the full lattice from the node below the
            // band's lower end (its interval a margin), so that the high-frequency end, where
            // the solves are costliest, is solved at the full table's nodes and costs no more.
            let mut full = Lattice::full();
            let first = full.nodes.iter().rposition(|&v| v <= lo).unwrap_or(0);
            full.refine_from = full.nodes[first];
            // Keep the four nodes a stencil needs (a band just below ω = ∞).
            let drop = first.saturating_sub(1).min(full.nodes.len() - 4);
            full.nodes.drain(..drop);
            return full;
        }
        if lo - v_min < 0.5 * h {
            lo = v_min;
        }
        let (mut n, mut h) = spacing(lo, hi);
        if lo <= v_min && n < 3 {
            // No lower margin: three intervals, so that the lattice holds a four-point stencil.
            (n, h) = (3, (hi - lo) / 3.0);
        }
        let mut nodes = Vec::with_capacity(n + 2);
        if lo > v_min {
            nodes.push((lo - h).max(v_min));
        }
        nodes.extend((0..=n).map(|j| if j == n { hi } else { lo + h * j as f64 }));
        Lattice {
            nodes,
            refine_from: lo,
            refine_to: hi,
            open_top: false,
        }
    }
}

/// Whether a table of `band` for a section of half-beam `half_beam` [m] would reach the
/// asymptotic branch, i.e. end at `ω = ∞` on the full lattice (see
/// [`FrequencyBand::reaches_asymptotic_branch`]).
pub(super) fn band_reaches_infinity(band: &FrequencyBand, half_beam: f64, g: f64) -> bool {
    Lattice::band(band, half_beam, g).open_top
}

struct Node {
    v: f64,
    a33: f64,
    b33: f64,
    z: Vec<f64>,
    w: Vec<C64>,
}

fn xi_of_v(v: f64) -> f64 {
    let e = v.exp();
    e / (1.0 - e / TAIL_XI)
}

fn v_of_xi(xi: f64) -> f64 {
    xi.ln() - (xi / TAIL_XI).ln_1p()
}

/// Four-point Lagrange weights at `x` for the stencil around the interval containing `x`;
/// returns the first index of the stencil.
fn stencil(v: &[f64], x: f64) -> (usize, [f64; 4]) {
    let n = v.len();
    debug_assert!(n >= 4);
    // interval i: v[i] ≤ x ≤ v[i+1]
    let i = match v.iter().position(|&vi| vi > x) {
        Some(0) => 0,
        Some(p) => p - 1,
        None => n - 2,
    };
    let s = i.saturating_sub(1).min(n - 4);
    (s, lagrange(v, s, x))
}

/// `b33` at `xi` from nodes `(v, b33)` (the last one ω = ∞): the four-point interpolant of
/// `ln b33` over the solved nodes up to the highest solved one — the ω = ∞ node (b33 = 0, approached as a
/// power law) would bend it down there — and beyond it the power law `b33 = b_1 (ξ/ξ_1)^{−p}`
/// through the two highest solved nodes `ξ_0 < ξ_1`, with `p ≥ 1/2` (`b33 ∝ ω^{−1}` at least): a
/// monotone tail towards `b33(∞) = 0`, as the kernels' high-frequency fit requires. (Ship
/// sections decay slowly there, `p ≈ 0.8` for the S-175 at ξ = 6–60, measured against direct
/// solves; an exponential `e^{−2KT}` model was seen to cut the tail too early.)
fn predict_damping(v: &[f64], b33: &[f64], xi: f64) -> f64 {
    let n = v.len();
    let x1 = xi_of_v(v[n - 2]);
    if xi > x1 {
        let (x0, b0, b1) = (xi_of_v(v[n - 3]), b33[n - 3], b33[n - 2]);
        if !xi.is_finite() || b1 <= 0.0 {
            return 0.0;
        }
        let fitted = if b0 > b1 {
            (b0 / b1).ln() / (x1 / x0).ln()
        } else {
            0.0
        };
        return b1 * (xi / x1).powf(-fitted.max(0.5));
    }
    interpolate_damping(&v[..n - 1], b33, v_of_xi(xi))
}

/// `b33` at abscissa `x` by the four-point interpolant over the nodes `v` (all solved), in
/// `ln b33` where the stencil's damping is positive.
fn interpolate_damping(v: &[f64], b33: &[f64], x: f64) -> f64 {
    let (s, l) = stencil(v, x);
    damping_on_stencil(&l, |q| b33[s + q])
}

/// The four-point interpolant with weights `l` of the stencil's damping `b(q)`, `q = 0..4`: in
/// `ln b33` where all four are positive (exact for the exponential decay `e^{−2KT}` of deep
/// sections, where a linear interpolant would overshoot below zero), else linear, clamped at 0.
fn damping_on_stencil(l: &[f64; 4], b: impl Fn(usize) -> f64) -> f64 {
    if (0..4).all(|q| b(q) > 0.0) {
        (0..4).map(|q| l[q] * b(q).ln()).sum::<f64>().exp()
    } else {
        (0..4).map(|q| l[q] * b(q)).sum::<f64>().max(0.0)
    }
}

/// The wave numbers `k/K` at which the error control measures the diffraction integral.
const DIFFRACTION_K: [f64; 2] = [1.0, 0.25];

/// What the interpolant of a stencil predicts at a bisection midpoint: `a33`, `b33` and the
/// diffraction integral at `k = K` and `K/4` (the error control's quantities).
struct Prediction {
    a33: f64,
    b33: f64,
    diffraction: [C64; DIFFRACTION_K.len()],
}

/// The error control's scales at a midpoint (see the module docs): `a33`, `b33`, and the
/// diffraction integral at `k = K`, `K/4` (each compared against the larger of its scale and
/// the value).
struct ErrorScales {
    a33: f64,
    b33: f64,
    diffraction: [f64; DIFFRACTION_K.len()],
}

impl ErrorScales {
    /// The scales at angular frequency `omega` \[rad/s\] (`kk = K`): `a33` against
    /// `scale_a`, `b33` against `max(scale_b, ω·scale_a)` (the sectional impedance), the
    /// diffraction integral at `k` against `long_wave_force/√(K k)` (the sectional diffraction
    /// force `ρ g √(K k) D` against the long-wave exciting force `ρ g b`).
    fn new(scale_a: f64, scale_b: f64, omega: f64, kk: f64, long_wave_force: f64) -> Self {
        ErrorScales {
            a33: scale_a,
            b33: scale_b.max(omega * scale_a),
            diffraction: DIFFRACTION_K.map(|r| long_wave_force / (kk * (r * kk)).sqrt()),
        }
    }
}

impl Prediction {
    /// The four-point interpolant on `nodes[s..s + 4]` (abscissae `v`) at `x`, wave number `kk`
    /// = K; `b33` as [`interpolate_damping`] does.
    fn at(nodes: &[Node], v: &[f64], s: usize, x: f64, kk: f64) -> Prediction {
        let l = lagrange(v, s, x);
        let st = &nodes[s..s + 4];
        Prediction {
            a33: (0..4).map(|q| l[q] * st[q].a33).sum(),
            b33: damping_on_stencil(&l, |q| st[q].b33),
            diffraction: DIFFRACTION_K.map(|r| {
                (0..4)
                    .map(|q| l[q] * exp_sum(&st[q].z, &st[q].w, r * kk))
                    .sum()
            }),
        }
    }

    /// A solved node's own values of the same quantities (`kk = K`).
    fn of(node: &Node, kk: f64) -> Prediction {
        Prediction {
            a33: node.a33,
            b33: node.b33,
            diffraction: DIFFRACTION_K.map(|r| exp_sum(&node.z, &node.w, r * kk)),
        }
    }

    /// The largest difference from `other` in the error control's measures.
    fn error(&self, other: &Prediction, scales: &ErrorScales) -> f64 {
        let mut e = ((self.a33 - other.a33) / scales.a33)
            .abs()
            .max(((self.b33 - other.b33) / scales.b33).abs());
        for j in 0..DIFFRACTION_K.len() {
            let d = self.diffraction[j];
            e = e.max((d - other.diffraction[j]).norm() / scales.diffraction[j].max(d.norm()));
        }
        e
    }
}

/// Four-point Lagrange weights at `x` on the nodes `v[s..s + 4]`.
fn lagrange(v: &[f64], s: usize, x: f64) -> [f64; 4] {
    let mut l = [1.0; 4];
    for (a, la) in l.iter_mut().enumerate() {
        for b in 0..4 {
            if a != b {
                *la *= (x - v[s + b]) / (v[s + a] - v[s + b]);
            }
        }
    }
    l
}

fn exp_sum(z: &[f64], w: &[C64], k: f64) -> C64 {
    z.iter()
        .zip(w)
        .fold(C64::new(0.0, 0.0), |acc, (&z, &w)| acc + w * (k * z).exp())
}

impl FrequencyTable {
    /// Tabulate `solver` (a wetted section; `contour` its half contour, for the error scale of
    /// the diffraction integral) for water density `rho` [kg/m³] and gravity `g` [m/s²] with
    /// relative interpolation tolerance `tolerance` ([`DEFAULT_TOLERANCE`]). Returns `None` for
    /// a degenerate (zero) section.
    ///
    /// # Errors
    /// A section solve failure ([`SectionError`]), or [`SectionError::InvalidOption`] for a
    /// tolerance that is not finite and > 0.
    pub fn build(
        solver: &SectionSolver,
        contour: &[[f64; 2]],
        rho: f64,
        g: f64,
        tolerance: f64,
    ) -> Result<Option<FrequencyTable>, SectionError> {
        Self::build_with(solver, contour, rho, g, tolerance, None)
    }

    /// [`FrequencyTable::build`] for the encounter frequencies of `band` only (docs/theory.md
    /// §2.8, "Band-limited tables"): the lattice covers the band mapped to this section's `ξ`
    /// plus one lattice spacing of stencil margin below its lower end (none above: nothing above
    /// the band is solved), and only the intervals inside the band are bisected, with the same
    /// tolerance and error measures as the full table. There is no forced bisection towards
    /// `ω = ∞` unless the band itself reaches the asymptotic branch (its top within a spacing or
    /// a factor 1.5 of [`MAX_XI`]: then the table ends at `ω = ∞` as the full one). Below
    /// [`MIN_XI`] the band is clamped as the full table is.
    ///
    /// [`FrequencyTable::interpolate`] and [`FrequencyTable::diffraction_integral`] return
    /// `None` for every frequency outside the band (never an extrapolation); the strip model
    /// then solves that section directly.
    ///
    /// # Errors
    /// Those of [`FrequencyTable::build`].
    pub fn build_band_limited(
        solver: &SectionSolver,
        contour: &[[f64; 2]],
        rho: f64,
        g: f64,
        tolerance: f64,
        band: &FrequencyBand,
    ) -> Result<Option<FrequencyTable>, SectionError> {
        Self::build_with(solver, contour, rho, g, tolerance, Some(band))
    }

    fn build_with(
        solver: &SectionSolver,
        contour: &[[f64; 2]],
        rho: f64,
        g: f64,
        tolerance: f64,
        band: Option<&FrequencyBand>,
    ) -> Result<Option<FrequencyTable>, SectionError> {
        if !(tolerance.is_finite() && tolerance > 0.0) {
            return Err(SectionError::InvalidOption {
                field: "tolerance",
                value: tolerance,
                reason: "must be finite and > 0",
            });
        }
        let half_beam = 0.5 * solver.beam();
        if half_beam.is_nan() || half_beam <= 0.0 || solver.draft() <= 0.0 {
            return Ok(None);
        }
        let lattice = match band {
            None => Lattice::full(),
            Some(b) => Lattice::band(b, half_beam, g),
        };
        let omega_of_v = |v: f64| (xi_of_v(v) * g / half_beam).sqrt();
        let v_hi = TAIL_XI.ln();
        let mut solves = 0usize;
        let mut solve = |v: f64| -> Result<Node, SectionError> {
            let omega = if v >= v_hi {
                f64::INFINITY
            } else {
                omega_of_v(v)
            };
            let s = solver.solve(omega, rho, g)?;
            if omega.is_finite() {
                solves += 1;
            }
            let (z, w) = s.depth_terms();
            Ok(Node {
                v,
                a33: s.added_mass,
                b33: s.damping,
                z,
                w,
            })
        };
        let mut nodes: Vec<Node> = Vec::new();
        for &v in &lattice.nodes {
            nodes.push(solve(v)?);
        }
        let long_wave_force = froude_krylov_section(contour, 0.0).abs();
        let a33_inf = match (band, lattice.open_top) {
            (Some(_), false) => Some(solver.added_mass_inf(rho)),
            _ => None,
        };
        // A band-limited table measures a33 against the same scale as the full table, whose
        // lattice has the ends ξ = MIN_XI (where ship sections have their largest a33, growing
        // like ln ξ as ξ → 0) and ω = ∞: solved here if the lattice lacks them (the first is a
        // coarse-mesh solve, the second known to the solver).
        let mut scale_solves = 0usize;
        let low_end = match nodes.first() {
            Some(n) if band.is_some() && n.v > v_of_xi(MIN_XI) => {
                // A scale only: the coarse mesh alone (~1 % from the pair, a fifth of its cost).
                scale_solves += 1;
                Some(
                    solver
                        .solve_coarse(omega_of_v(v_of_xi(MIN_XI)), rho, g)?
                        .added_mass,
                )
            }
            _ => None,
        };
        let scale_a = nodes
            .iter()
            .map(|n| n.a33.abs())
            .chain(a33_inf.map(f64::abs))
            .chain(low_end.map(f64::abs))
            .fold(0.0, f64::max);
        let mut scale_b = nodes.iter().map(|n| n.b33).fold(0.0, f64::max);
        let mut error_estimate = 0.0f64;
        // Work list of intervals (left v, right v, depth).
        let mut work: Vec<(f64, f64, usize)> = nodes
            .windows(2)
            .filter(|w| w[0].v >= lattice.refine_from && w[1].v <= lattice.refine_to)
            .map(|w| (w[0].v, w[1].v, 0))
            .collect();
        while let Some((a, b, depth)) = work.pop() {
            let m = 0.5 * (a + b);
            if xi_of_v(m) > MAX_XI || depth >= MAX_DEPTH {
                continue;
            }
            let vs: Vec<f64> = nodes.iter().map(|n| n.v).collect();
            let (s, _) = stencil(&vs, m);
            let omega = omega_of_v(m);
            let kk = omega * omega / g;
            {
                // Cheaper evidence first: the centred four-point interpolant at the midpoint
                // against the two stencils shifted by one node. For a smooth function on even
                // spacing either shifted interpolant errs by 5/3 of the centred one and with the
                // opposite sign, so the difference is about 8/3 of the centred interpolant's own
                // error: below the tolerance, the interval is accepted without solving its
                // midpoint. Only where both shifted stencils exist, of solved (finite) nodes, and
                // the centred one is centred on the interval (a one-sided test was seen to accept
                // a 3.7e-3 damping error at the low end of a lattice); otherwise, and whenever the
                // test fails, the midpoint is solved and decides as before.
                let i = nodes.partition_point(|n| n.v < a);
                let finite = nodes.len() - usize::from(lattice.open_top);
                if s + 1 == i && i >= 2 && i + 3 < finite {
                    let scales = ErrorScales::new(scale_a, scale_b, omega, kk, long_wave_force);
                    let centred = Prediction::at(&nodes, &vs, s, m, kk);
                    let e = [s - 1, s + 1]
                        .map(|s0| centred.error(&Prediction::at(&nodes, &vs, s0, m, kk), &scales));
                    let e = e[0].max(e[1]);
                    if e <= tolerance {
                        error_estimate = error_estimate.max(e);
                        continue;
                    }
                }
            }
            let new = solve(m)?;
            let mut predicted = Prediction::at(&nodes, &vs, s, m, kk);
            if lattice.open_top {
                // A full table: above its highest solved node b33 follows the power-law tail.
                let b33s: Vec<f64> = nodes.iter().map(|n| n.b33).collect();
                predicted.b33 = predict_damping(&vs, &b33s, xi_of_v(m));
            }
            scale_b = scale_b.max(new.b33);
            let scales = ErrorScales::new(scale_a, scale_b, omega, kk, long_wave_force);
            let err = Prediction::of(&new, kk).error(&predicted, &scales);
            let new_b33 = new.b33;
            let pos = nodes.partition_point(|n| n.v < m);
            nodes.insert(pos, new);
            // The interval reaching ω = ∞ is bisected up to MAX_XI whatever its error while the
            // damping is still significant: above the highest solved node b33 is extrapolated
            // (see `predict_damping`). Once it has decayed below NEGLIGIBLE_DAMPING of the
            // section's peak (wall-sided sections, b33 ~ e^{−2KT}) the extrapolation cannot
            // matter, and that interval is bisected on its error like any other.
            let damping_significant = new_b33 > NEGLIGIBLE_DAMPING * scale_b;
            if err > tolerance || (lattice.open_top && b >= v_hi && damping_significant) {
                work.push((a, m, depth + 1));
                work.push((m, b, depth + 1));
            } else {
                error_estimate = error_estimate.max(err);
            }
        }
        solver.release_refined_meshes();
        // Share the depth lists of nodes on the same mesh.
        let mut depths: Vec<Vec<f64>> = Vec::new();
        let mut depth_set = Vec::with_capacity(nodes.len());
        let (mut weight_re, mut weight_im) = (Vec::new(), Vec::new());
        for n in &nodes {
            let idx = match depths.iter().position(|d| *d == n.z) {
                Some(i) => i,
                None => {
                    depths.push(n.z.clone());
                    depths.len() - 1
                }
            };
            depth_set.push(idx);
            weight_re.push(n.w.iter().map(|w| w.re).collect());
            weight_im.push(n.w.iter().map(|w| w.im).collect());
        }
        Ok(Some(FrequencyTable {
            half_beam,
            g,
            v: nodes.iter().map(|n| n.v).collect(),
            a33: nodes.iter().map(|n| n.a33).collect(),
            b33: nodes.iter().map(|n| n.b33).collect(),
            depth_set,
            depths,
            weight_re,
            weight_im,
            error_estimate,
            solves: solves + scale_solves,
            band: band.map(|&band| BandLimits {
                band,
                open_top: lattice.open_top,
                a33_inf: a33_inf.unwrap_or_else(|| nodes.last().map_or(0.0, |n| n.a33)),
            }),
        }))
    }

    /// Append the table to `out` in a compact binary form (little-endian `f64`/`u64`; read back
    /// bit for bit by [`FrequencyTable::decode`], or [`FrequencyTable::decode_band_limited`] for
    /// a band-limited table, whose encoding is followed by its band): for the model cache, much
    /// faster to read than a text encoding.
    pub fn encode(&self, out: &mut Vec<u8>) {
        let f = |out: &mut Vec<u8>, x: f64| out.extend_from_slice(&x.to_le_bytes());
        let u = |out: &mut Vec<u8>, x: usize| out.extend_from_slice(&(x as u64).to_le_bytes());
        let fs = |out: &mut Vec<u8>, v: &[f64]| {
            u(out, v.len());
            v.iter().for_each(|&x| f(out, x));
        };
        f(out, self.half_beam);
        f(out, self.g);
        f(out, self.error_estimate);
        u(out, self.solves);
        fs(out, &self.v);
        fs(out, &self.a33);
        fs(out, &self.b33);
        u(out, self.depth_set.len());
        self.depth_set.iter().for_each(|&x| u(out, x));
        for list in [&self.depths, &self.weight_re, &self.weight_im] {
            u(out, list.len());
            list.iter().for_each(|v| fs(out, v));
        }
        if let Some(b) = &self.band {
            f(out, b.band.lo());
            f(out, b.band.hi());
            u(out, usize::from(b.open_top));
            f(out, b.a33_inf);
        }
    }

    /// Read a full-range table written by [`FrequencyTable::encode`] from the front of `bytes`,
    /// advancing it. `None` when the bytes end early or do not describe a consistent table
    /// (node counts, depth-list indices and lengths, ascending nodes): a damaged entry is never
    /// trusted.
    pub fn decode(bytes: &mut &[u8]) -> Option<FrequencyTable> {
        Self::decode_with(bytes, false)
    }

    /// [`FrequencyTable::decode`] for a band-limited table (whose encoding ends with its band;
    /// the caller keeps track of which kind it stored). `None` also for an inconsistent band.
    pub fn decode_band_limited(bytes: &mut &[u8]) -> Option<FrequencyTable> {
        Self::decode_with(bytes, true)
    }

    fn decode_with(bytes: &mut &[u8], band_limited: bool) -> Option<FrequencyTable> {
        fn word(b: &mut &[u8]) -> Option<[u8; 8]> {
            let (head, rest) = b.split_first_chunk::<8>()?;
            *b = rest;
            Some(*head)
        }
        let f = |b: &mut &[u8]| word(b).map(f64::from_le_bytes);
        let u = |b: &mut &[u8]| -> Option<usize> {
            let x = u64::from_le_bytes(word(b)?);
            // A count can never exceed the bytes left (every element takes ≥ 8).
            usize::try_from(x).ok().filter(|&n| n <= b.len() / 8)
        };
        let fs = |b: &mut &[u8]| -> Option<Vec<f64>> { (0..u(b)?).map(|_| f(b)).collect() };
        let lists =
            |b: &mut &[u8]| -> Option<Vec<Vec<f64>>> { (0..u(b)?).map(|_| fs(b)).collect() };
        // Filled in `encode`'s order, then checked as a whole.
        let mut t = FrequencyTable {
            half_beam: f(bytes)?,
            g: f(bytes)?,
            error_estimate: f(bytes)?,
            solves: usize::try_from(u64::from_le_bytes(word(bytes)?)).ok()?,
            v: fs(bytes)?,
            a33: fs(bytes)?,
            b33: fs(bytes)?,
            depth_set: Vec::new(),
            depths: Vec::new(),
            weight_re: Vec::new(),
            weight_im: Vec::new(),
            band: None,
        };
        t.depth_set = (0..u(bytes)?)
            .map(|_| usize::try_from(u64::from_le_bytes(word(bytes)?)).ok())
            .collect::<Option<_>>()?;
        t.depths = lists(bytes)?;
        t.weight_re = lists(bytes)?;
        t.weight_im = lists(bytes)?;
        if band_limited {
            let (lo, hi) = (f(bytes)?, f(bytes)?);
            let open_top = match u64::from_le_bytes(word(bytes)?) {
                0 => false,
                1 => true,
                _ => return None,
            };
            t.band = Some(BandLimits {
                band: FrequencyBand::new(lo, hi).ok()?,
                open_top,
                a33_inf: f(bytes)?,
            });
        }
        let n = t.v.len();
        let consistent = n >= 4
            && [t.a33.len(), t.b33.len(), t.depth_set.len()]
                .into_iter()
                .chain([t.weight_re.len(), t.weight_im.len()])
                .all(|m| m == n)
            && t.v.windows(2).all(|w| w[0] < w[1])
            && (0..n).all(|i| {
                t.depths.get(t.depth_set[i]).is_some_and(|d| {
                    d.len() == t.weight_re[i].len() && d.len() == t.weight_im[i].len()
                })
            })
            && t.half_beam > 0.0
            && t.g > 0.0
            && t.band.is_none_or(|b| b.a33_inf.is_finite());
        consistent.then_some(t)
    }

    /// Lowest frequency [rad/s] the table covers; below it [`FrequencyTable::interpolate`]
    /// returns `None`.
    pub fn min_omega(&self) -> f64 {
        let lowest = (xi_of_v(self.v[0]) * self.g / self.half_beam).sqrt();
        match &self.band {
            Some(b) => lowest.max(b.band.lo()),
            None => lowest,
        }
    }

    /// Highest frequency [rad/s] the table covers: `f64::INFINITY` for the full-range table,
    /// the band's upper end for a band-limited one (above it [`FrequencyTable::interpolate`]
    /// returns `None`).
    pub fn max_omega(&self) -> f64 {
        self.band.map_or(f64::INFINITY, |b| b.band.hi())
    }

    /// The band of a band-limited table ([`FrequencyTable::build_band_limited`]); `None` for
    /// the full-range table.
    pub fn band(&self) -> Option<FrequencyBand> {
        self.band.map(|b| b.band)
    }

    /// Whether the last node is `ω = ∞` (always for the full-range table).
    fn open_top(&self) -> bool {
        self.band.is_none_or(|b| b.open_top)
    }

    /// The section's waterline half-beam `b/2` \[m\] (the table's frequency scale).
    pub fn half_beam(&self) -> f64 {
        self.half_beam
    }

    /// The node frequencies [rad/s], ascending, the last one `f64::INFINITY` (for a
    /// band-limited table whose band stays below the asymptotic branch, all finite: the last is
    /// the band's upper end).
    pub fn frequencies(&self) -> Vec<f64> {
        let hi = *self.v.last().unwrap_or(&0.0);
        let open_top = self.open_top();
        self.v
            .iter()
            .map(|&v| {
                if open_top && v >= hi {
                    f64::INFINITY
                } else {
                    (xi_of_v(v) * self.g / self.half_beam).sqrt()
                }
            })
            .collect()
    }

    /// Number of nodes (the `ω = ∞` node included).
    pub fn len(&self) -> usize {
        self.v.len()
    }

    /// Whether the table has no nodes (never, for a built table).
    pub fn is_empty(&self) -> bool {
        self.v.is_empty()
    }

    /// `a33(ω = ∞)` [kg/m], the table's last node (the `ψ = 0` free-surface limit, as
    /// [`SectionSolver::added_mass_inf`]).
    pub fn added_mass_inf(&self) -> f64 {
        match &self.band {
            Some(b) => b.a33_inf,
            None => self.a33.last().copied().unwrap_or(0.0),
        }
    }

    /// Section solves spent on building the table.
    pub fn solves(&self) -> usize {
        self.solves
    }

    /// Largest relative interpolation error measured at an accepted bisection midpoint (for an
    /// interval accepted without a solve, the shifted-stencil estimate, about 8/3 of its error;
    /// see the module docs).
    pub fn error_estimate(&self) -> f64 {
        self.error_estimate
    }

    /// `(a33 [kg/m], b33 [kg/(m·s)])` at `omega` [rad/s, > 0, may be ∞]; `None` below
    /// [`FrequencyTable::min_omega`], above [`FrequencyTable::max_omega`] (a band-limited
    /// table) and for a non-positive or NaN `omega`. Above the highest solved frequency `b33`
    /// decays as a power law (exponent from the two highest solved nodes, at least `ξ^{−1/2}`, i.e. `ω^{−1}`)
    /// to 0 at ω = ∞.
    pub fn interpolate(&self, omega: f64) -> Option<(f64, f64)> {
        let (s, l) = self.weights(omega)?;
        let a = (0..4).map(|q| l[q] * self.a33[s + q]).sum();
        let xi = omega * omega * self.half_beam / self.g;
        let b = if self.open_top() {
            predict_damping(&self.v, &self.b33, xi)
        } else {
            interpolate_damping(&self.v, &self.b33, v_of_xi(xi))
        };
        Some((a, b))
    }

    /// The diffraction integral `∮ψ3(ω) n3 e^{kz} ds` over the full contour \[m²\] at frequency
    /// `omega` [rad/s] for wave number `k` [rad/m, ≥ 0]; `None` where
    /// [`FrequencyTable::interpolate`] is.
    pub fn diffraction_integral(&self, omega: f64, k: f64) -> Option<C64> {
        let (s, l) = self.weights(omega)?;
        let mut acc = C64::new(0.0, 0.0);
        let mut last_set = usize::MAX;
        let mut e: Vec<f64> = Vec::new();
        for (q, &lq) in l.iter().enumerate() {
            let node = s + q;
            let set = self.depth_set[node];
            if set != last_set {
                e.clear();
                e.extend(self.depths[set].iter().map(|&z| (k * z).exp()));
                last_set = set;
            }
            let (re, im) = (&self.weight_re[node], &self.weight_im[node]);
            let (mut sr, mut si) = (0.0, 0.0);
            for i in 0..e.len() {
                sr += re[i] * e[i];
                si += im[i] * e[i];
            }
            acc += C64::new(sr, si) * lq;
        }
        Some(acc)
    }

    fn weights(&self, omega: f64) -> Option<(usize, [f64; 4])> {
        if omega.is_nan() || omega <= 0.0 {
            return None;
        }
        if self.band.is_some_and(|b| !b.band.contains(omega)) {
            return None;
        }
        let v = if omega.is_infinite() {
            *self.v.last()?
        } else {
            let xi = omega * omega * self.half_beam / self.g;
            if !xi.is_finite() {
                *self.v.last()?
            } else {
                v_of_xi(xi)
            }
        };
        if v < self.v[0] {
            return None;
        }
        Some(stencil(&self.v, v.min(*self.v.last()?)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(v: f64, a33: f64, b33: f64) -> Node {
        Node {
            v,
            a33,
            b33,
            z: Vec::new(),
            w: Vec::new(),
        }
    }

    #[test]
    fn shifted_stencils_overestimate_the_centred_error() {
        // The acceptance before a midpoint solve rests on this: on even spacing, for a smooth
        // function, the difference between the centred four-point interpolant at the midpoint
        // and either one-node-shifted interpolant is about 8/3 of the centred interpolant's own
        // error (the shifted ones err by 5/3 of it, opposite in sign). Checked on e^{v} and
        // sin v for two spacings; `a33` carries the function, `b33` = e^{v} (interpolated in
        // ln b33, where e^{v} is linear: no error).
        for h in [0.4, 0.2] {
            for f in [f64::exp as fn(f64) -> f64, f64::sin] {
                let nodes: Vec<Node> = (0..6)
                    .map(|j| {
                        let v = 0.3 + h * j as f64;
                        node(v, f(v), v.exp())
                    })
                    .collect();
                let v: Vec<f64> = nodes.iter().map(|n| n.v).collect();
                let m = 0.5 * (v[2] + v[3]);
                let centred = Prediction::at(&nodes, &v, 1, m, 1.0);
                let scales = ErrorScales {
                    a33: 1.0,
                    b33: 1.0,
                    diffraction: [1.0, 1.0],
                };
                let error = (centred.a33 - f(m)).abs();
                let ratios = [0, 2].map(|s| {
                    centred.error(&Prediction::at(&nodes, &v, s, m, 1.0), &scales) / error
                });
                // 8/3 = 2.67 for a polynomial of degree 4; where the fourth derivative varies
                // over the stencils (e^{v} at h = 0.4) the two shifts measured 2.2 and 3.3:
                // each overestimates by at least 2, neither by more than 3.5.
                assert!(
                    ratios.iter().all(|r| (2.0..3.5).contains(r)),
                    "h = {h}: {ratios:?}"
                );
            }
        }
    }
}
