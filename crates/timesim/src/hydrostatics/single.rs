//! The step loop's fast path for Variant F in a single regular wave (docs/theory.md §7.4): per
//! station one list of pieces (the Hermite cells of the decay integral, which subdivide the
//! offset segments), each with `a_s`, `q_s` and `E_k` as polynomials of the local coordinate, so
//! that a station costs a short search from the piece of its last evaluation and three short
//! Horner evaluations.
//!
//! Inside a piece `a_s` is quadratic and `q_s` cubic in `z` (straight offsets), so their power
//! series about the piece foot are the exact polynomials of [`super::tables`] re-expanded (equal to
//! rounding); `E_k` is the cubic Hermite interpolant of [`IncidentPressureTables`] in power form.
//!
//! The three polynomials are stored as one of 4-vectors `[a_s, q_s, E_k, 0]` per power of `t`, so
//! one Horner recurrence on 4 lanes evaluates them together (one AVX register a step where the CPU
//! has AVX); lane by lane it performs the very operations of three scalar Horner evaluations
//! (`a_s`'s cubic coefficient is 0, and `0·t + a2 = a2`), so the results are the same bits. The
//! four station sums are one 4-vector too: `[w, w x, w, w] · [f, f, q_s, a_s]`.

use std::sync::atomic::{AtomicU32, Ordering};

use num_complex::Complex64 as C64;

use super::tables::SectionTable;
use super::{Clipping, HydrostaticForce, IncidentPressureTables, WettedSurface};

/// One piece `z0 < z ≤ z1` of a station: `p(t) = Σ c_i tⁱ`, `t = (z − z0)/h`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Piece {
    /// Foot and top \[m above the still waterline\].
    z0: f64,
    z1: f64,
    /// `1/h` \[1/m\].
    inv_h: f64,
}

/// The polynomials of a piece: row `i` holds the coefficients of `tⁱ` of `[a_s, q_s, E_k, 0]`
/// (\[m², m³, m², –\]; `a_s` is quadratic, its row 3 entry 0).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(align(32))]
struct Polynomials([[f64; 4]; 4]);

/// A station of the fast path (copied from its [`SectionTable`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Station {
    x: f64,
    /// The sums' weights `[w, w x, w, w]` (`w` the quadrature weight).
    weights: [f64; 4],
    z_keel: f64,
    z_deck: f64,
    first_piece: usize,
    last_piece: usize,
    wet_at_rest: bool,
    has_area: bool,
}

/// Per-station pieces for one wave component (see the module docs).
#[derive(Debug)]
pub(super) struct SinglePieces {
    stations: Vec<Station>,
    pieces: Vec<Piece>,
    /// The polynomials of `pieces`, one to one.
    polynomials: Vec<Polynomials>,
    wavenumber: f64,
    /// Whether the CPU runs the AVX build of the force (same arithmetic, wider registers).
    avx: bool,
    /// Per station the piece of its last evaluation, where the next search starts (the
    /// immersion moves little between RK4 stages). Only a starting point: the piece found is the
    /// unique one holding the immersion, so results never depend on it.
    hints: Vec<AtomicU32>,
}

impl Clone for SinglePieces {
    fn clone(&self) -> Self {
        SinglePieces {
            stations: self.stations.clone(),
            pieces: self.pieces.clone(),
            polynomials: self.polynomials.clone(),
            wavenumber: self.wavenumber,
            avx: self.avx,
            hints: self
                .stations
                .iter()
                .map(|s| AtomicU32::new(s.first_piece as u32))
                .collect(),
        }
    }
}

impl PartialEq for SinglePieces {
    fn eq(&self, other: &Self) -> bool {
        self.stations == other.stations
            && self.pieces == other.pieces
            && self.polynomials == other.polynomials
            && self.wavenumber == other.wavenumber
    }
}

impl SinglePieces {
    /// The pieces of `surface` for the Hermite cells `cells(slot, j)` = `(count, nodes)` of
    /// segment `j` of station slot `slot` (`nodes[i] = [E, h·E']`, `count + 1` of them).
    pub(super) fn new<'n>(
        surface: &WettedSurface,
        wavenumber: f64,
        cells: impl Fn(usize, usize) -> &'n [[f64; 2]],
    ) -> Self {
        let mut stations = Vec::with_capacity(surface.sections.len());
        let mut pieces = Vec::new();
        let mut polynomials = Vec::new();
        for (slot, s) in surface.sections.iter().enumerate() {
            let first = pieces.len();
            for (j, seg) in s.segments.iter().enumerate() {
                let nodes = cells(slot, j);
                let count = nodes.len() - 1;
                let h = (seg.z1 - seg.z0) / count as f64;
                for (i, pair) in nodes.windows(2).enumerate() {
                    let z0 = seg.z0 + i as f64 * h;
                    // Neighbours share their boundary exactly (same formula).
                    let z1 = if i + 1 == count {
                        seg.z1
                    } else {
                        seg.z0 + (i + 1) as f64 * h
                    };
                    let (a0, q0, _) = s.evaluate_in(j, z0);
                    let y = seg.half_breadth(z0);
                    let sl = seg.slope;
                    let ([e0, d0], [e1, d1]) = (pair[0], pair[1]);
                    pieces.push(Piece {
                        z0,
                        z1,
                        inv_h: 1.0 / h,
                    });
                    let a = [a0, 2.0 * y * h, sl * h * h, 0.0];
                    let q = [
                        q0,
                        2.0 * y * z0 * h,
                        (y + sl * z0) * h * h,
                        (2.0 / 3.0) * sl * h * h * h,
                    ];
                    let e = [
                        e0,
                        d0,
                        3.0 * (e1 - e0) - 2.0 * d0 - d1,
                        2.0 * (e0 - e1) + d0 + d1,
                    ];
                    polynomials.push(Polynomials(std::array::from_fn(|i| {
                        [a[i], q[i], e[i], 0.0]
                    })));
                }
            }
            stations.push(station(s, first, pieces.len() - 1));
        }
        SinglePieces {
            hints: stations
                .iter()
                .map(|s| AtomicU32::new(s.first_piece as u32))
                .collect(),
            stations,
            pieces,
            polynomials,
            wavenumber,
            #[cfg(target_arch = "x86_64")]
            avx: std::arch::is_x86_feature_detected!("avx"),
            #[cfg(not(target_arch = "x86_64"))]
            avx: false,
        }
    }

    /// Variant F's force for the heave `heave` \[m\] and pitch `pitch` \[rad\] in the single
    /// component with station phases `q` (`a e^{i(k x_s + ε)}`, one per station slot), rotor
    /// `rotor` (`e^{iω_e t}`) and ramp factor `factor`; as the general evaluation in `forces`.
    #[inline]
    pub(super) fn force(
        &self,
        surface: &WettedSurface,
        pose: (f64, f64),
        q: &[C64],
        rotor: C64,
        factor: f64,
    ) -> HydrostaticForce {
        #[cfg(target_arch = "x86_64")]
        if self.avx {
            // SAFETY: `avx` is set only where the CPU reports AVX (`SinglePieces::new`).
            return unsafe { self.force_avx(surface, pose, q, rotor, factor) };
        }
        self.force_portable(surface, pose, q, rotor, factor)
    }

    /// [`SinglePieces::force_portable`] compiled for AVX (the 4-lane steps in one register).
    ///
    /// # Safety
    /// The CPU must support AVX.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn force_avx(
        &self,
        surface: &WettedSurface,
        pose: (f64, f64),
        q: &[C64],
        rotor: C64,
        factor: f64,
    ) -> HydrostaticForce {
        self.force_portable(surface, pose, q, rotor, factor)
    }

    /// The force's arithmetic, any instruction set (see the module docs).
    #[inline(always)]
    fn force_portable(
        &self,
        surface: &WettedSurface,
        (heave, pitch): (f64, f64),
        q: &[C64],
        rotor: C64,
        factor: f64,
    ) -> HydrostaticForce {
        let k = self.wavenumber;
        let mut sums = [0.0f64; 4];
        let mut clipping = Clipping::default();
        for (slot, (s, qs)) in self.stations.iter().zip(q).enumerate() {
            let zeta = factor * (qs.re * rotor.re - qs.im * rotor.im);
            let z_star = zeta - (heave - s.x * pitch);
            let limits = (s.z_keel, s.z_deck);
            let Some((z, above)) = clipping.clip(z_star, limits, (s.wet_at_rest, s.has_area))
            else {
                continue;
            };
            // The piece z0 < z ≤ z1 (they partition the station from keel to deck).
            let hint = &self.hints[slot];
            let mut p = hint.load(Ordering::Relaxed) as usize;
            while p < s.last_piece && self.pieces[p].z1 < z {
                p += 1;
            }
            while p > s.first_piece && self.pieces[p].z0 >= z {
                p -= 1;
            }
            hint.store(p as u32, Ordering::Relaxed);
            let piece = &self.pieces[p];
            let t = ((z - piece.z0) * piece.inv_h).max(0.0);
            // Horner on [a_s, q_s, E_k, 0]: v ← v t + c_i from the cubic row down.
            let c = &self.polynomials[p].0;
            let mut v = c[3];
            for row in c[..3].iter().rev() {
                v = std::array::from_fn(|l| v[l] * t + row[l]);
            }
            let [a, m, mut e, _] = v;
            if above {
                e *= (k * (z - z_star)).exp();
            }
            let f = a - k * zeta * e;
            let terms = [f, f, m, a];
            sums = std::array::from_fn(|l| sums[l] + s.weights[l] * terms[l]);
        }
        surface.total(pitch, sums, clipping.0)
    }
}

fn station(s: &SectionTable, first_piece: usize, last_piece: usize) -> Station {
    Station {
        x: s.x,
        weights: [s.weight, s.weight * s.x, s.weight, s.weight],
        z_keel: s.z_keel,
        z_deck: s.z_deck,
        first_piece,
        last_piece,
        wet_at_rest: s.still.0 > 0.0,
        has_area: s.has_area,
    }
}

impl IncidentPressureTables {
    /// Whether the single-component fast path applies (one component, Hermite-tabulated).
    pub(super) fn single(&self) -> Option<&SinglePieces> {
        self.single.as_ref()
    }
}
