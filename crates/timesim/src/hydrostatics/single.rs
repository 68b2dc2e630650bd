//! The step loop's fast path for Variant F in a single regular wave (docs/theory.md §7.4): per
//! station one list of pieces (the Hermite cells of the decay integral, which subdivide the
//! offset segments), each with `a_s`, `q_s` and `E_k` as polynomials of the local coordinate, so
//! that a station costs a short search from the piece of its last evaluation and three short
//! Horner evaluations.
//!
//! Inside a piece `a_s` is quadratic and `q_s` cubic in `z` (straight offsets), so their power
//! series about the piece foot are the exact polynomials of [`super::tables`] re-expanded (equal to
//! rounding); `E_k` is the cubic Hermite interpolant of [`IncidentPressureTables`] in power form.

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
    /// `a_s` \[m²\] (quadratic, last coefficient 0), `q_s` \[m³\] and `E_k` \[m²\]: the
    /// coefficients of `1, t, t², t³`.
    poly: [[f64; 4]; 3],
}

/// A station of the fast path (copied from its [`SectionTable`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Station {
    x: f64,
    weight: f64,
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
    wavenumber: f64,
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
            wavenumber: self.wavenumber,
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
                        poly: [
                            [a0, 2.0 * y * h, sl * h * h, 0.0],
                            [
                                q0,
                                2.0 * y * z0 * h,
                                (y + sl * z0) * h * h,
                                (2.0 / 3.0) * sl * h * h * h,
                            ],
                            [
                                e0,
                                d0,
                                3.0 * (e1 - e0) - 2.0 * d0 - d1,
                                2.0 * (e0 - e1) + d0 + d1,
                            ],
                        ],
                    });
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
            wavenumber,
        }
    }

    /// Variant F's force for the heave `heave` \[m\] and pitch `pitch` \[rad\] in the single
    /// component with station phases `q` (`a e^{i(k x_s + ε)}`, one per station slot), rotor
    /// `rotor` (`e^{iω_e t}`) and ramp factor `factor`; as the general evaluation in `forces`.
    #[inline]
    pub(super) fn force(
        &self,
        surface: &WettedSurface,
        (heave, pitch): (f64, f64),
        q: impl Fn(usize) -> C64,
        rotor: C64,
        factor: f64,
    ) -> HydrostaticForce {
        let k = self.wavenumber;
        let mut sums = [0.0f64; 4];
        let mut clipping = Clipping::default();
        for (slot, s) in self.stations.iter().enumerate() {
            let qs = q(slot);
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
            let [[a0, a1, a2, _], [q0, q1, q2, q3], [e0, e1, e2, e3]] = piece.poly;
            let a = a0 + t * (a1 + t * a2);
            let m = q0 + t * (q1 + t * (q2 + t * q3));
            let mut e = e0 + t * (e1 + t * (e2 + t * e3));
            if above {
                e *= (k * (z - z_star)).exp();
            }
            let f = a - k * zeta * e;
            sums[0] += s.weight * f;
            sums[1] += s.weight * s.x * f;
            sums[2] += s.weight * m;
            sums[3] += s.weight * a;
        }
        surface.total(pitch, sums, clipping.0)
    }
}

fn station(s: &SectionTable, first_piece: usize, last_piece: usize) -> Station {
    Station {
        x: s.x,
        weight: s.weight,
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
