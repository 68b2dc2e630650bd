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

/// One evaluation of the fast path: the surface, the pose `(heave [m], pitch [rad])` and the
/// single component at that time: the station phases `q` (`a e^{i(k x_s + ε)}`, one per station
/// slot), the rotor `e^{iω_e t}` and the ramp factor.
#[derive(Clone, Copy)]
pub(super) struct SingleEval<'a> {
    pub(super) surface: &'a WettedSurface,
    pub(super) pose: (f64, f64),
    pub(super) q: &'a [C64],
    pub(super) rotor: C64,
    pub(super) factor: f64,
}

/// Four consecutive stations as lanes, for the AVX2 build's front part (elevation, immersion
/// and clipping of four stations in one register each).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(align(32))]
struct Quad {
    x: [f64; 4],
    z_keel: [f64; 4],
    z_deck: [f64; 4],
    /// Bit `l`: station `l` is wet at rest / has any area.
    wet_at_rest: u32,
    has_area: u32,
}

/// Per-station pieces for one wave component (see the module docs).
#[derive(Debug)]
pub(super) struct SinglePieces {
    stations: Vec<Station>,
    pieces: Vec<Piece>,
    /// The polynomials of `pieces`, one to one.
    polynomials: Vec<Polynomials>,
    wavenumber: f64,
    /// The stations by fours (the last `len % 4` are not in a quad).
    quads: Vec<Quad>,
    /// Whether the CPU runs the AVX2 build of the force (same arithmetic, four stations at a
    /// time in the front part and the polynomials' lanes in one register).
    avx2: bool,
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
            quads: self.quads.clone(),
            avx2: self.avx2,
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
        let quads = stations
            .chunks_exact(4)
            .map(|c| Quad {
                x: std::array::from_fn(|l| c[l].x),
                z_keel: std::array::from_fn(|l| c[l].z_keel),
                z_deck: std::array::from_fn(|l| c[l].z_deck),
                wet_at_rest: (0..4).map(|l| u32::from(c[l].wet_at_rest) << l).sum(),
                has_area: (0..4).map(|l| u32::from(c[l].has_area) << l).sum(),
            })
            .collect();
        SinglePieces {
            quads,
            hints: stations
                .iter()
                .map(|s| AtomicU32::new(s.first_piece as u32))
                .collect(),
            stations,
            pieces,
            polynomials,
            wavenumber,
            #[cfg(target_arch = "x86_64")]
            avx2: std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(not(target_arch = "x86_64"))]
            avx2: false,
        }
    }

    /// Variant F's force for the heave `heave` \[m\] and pitch `pitch` \[rad\] in the single
    /// component `wave` (its station phases, rotor and ramp factor); as the general evaluation
    /// in `forces`.
    #[inline]
    pub(super) fn force(&self, at: SingleEval<'_>) -> HydrostaticForce {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: `avx2` is set only where the CPU reports AVX2 (`SinglePieces::new`).
            return unsafe { self.force_avx2(at) };
        }
        self.force_portable(at)
    }

    /// The force station by station, any instruction set.
    pub(super) fn force_portable(&self, at: SingleEval<'_>) -> HydrostaticForce {
        let mut sums = [0.0f64; 4];
        let mut clipping = Clipping::default();
        let rotated = (at.rotor, at.factor);
        for (slot, qs) in at.q.iter().enumerate().take(self.stations.len()) {
            self.add_station(slot, *qs, at.pose, rotated, &mut sums, &mut clipping);
        }
        at.surface.total(at.pose.1, sums, clipping.0)
    }

    /// Station slot `slot`'s terms `[w f, w x f, w q_s, w a_s]` into `sums` and its clipping
    /// into `clipping`, for the station phase `qs` (see [`SinglePieces::force`]).
    #[inline(always)]
    fn add_station(
        &self,
        slot: usize,
        qs: C64,
        (heave, pitch): (f64, f64),
        (rotor, factor): (C64, f64),
        sums: &mut [f64; 4],
        clipping: &mut Clipping,
    ) {
        let k = self.wavenumber;
        let s = &self.stations[slot];
        let zeta = factor * (qs.re * rotor.re - qs.im * rotor.im);
        let z_star = zeta - (heave - s.x * pitch);
        let limits = (s.z_keel, s.z_deck);
        let Some((z, above)) = clipping.clip(z_star, limits, (s.wet_at_rest, s.has_area)) else {
            return;
        };
        let p = self.piece_at(slot, z);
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
        *sums = std::array::from_fn(|l| sums[l] + s.weights[l] * terms[l]);
    }

    /// The piece `z0 < z ≤ z1` of station slot `slot` (they partition the station from keel to
    /// deck), searched from the piece of the station's last evaluation.
    #[inline(always)]
    fn piece_at(&self, slot: usize, z: f64) -> usize {
        let s = &self.stations[slot];
        let hint = &self.hints[slot];
        let mut p = hint.load(Ordering::Relaxed) as usize;
        while p < s.last_piece && self.pieces[p].z1 < z {
            p += 1;
        }
        while p > s.first_piece && self.pieces[p].z0 >= z {
            p -= 1;
        }
        hint.store(p as u32, Ordering::Relaxed);
        p
    }

    /// [`SinglePieces::force_portable`] with AVX2 intrinsics: the elevation, immersion and
    /// clipping of four stations a register, then per station the Horner steps on
    /// `[a_s, q_s, E_k, 0]` and the sums `[w, w x, w, w] · [f, f, q_s, a_s]` one register each.
    /// The same multiplications, additions and comparisons in the same order, station after
    /// station (no fused multiply-add), so both give the same bits.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn force_avx2(&self, at: SingleEval<'_>) -> HydrostaticForce {
        let SingleEval {
            surface,
            pose: (heave, pitch),
            q,
            rotor,
            factor,
        } = at;
        use std::arch::x86_64::{
            _mm256_add_pd, _mm256_and_pd, _mm256_blendv_pd, _mm256_castpd128_pd256,
            _mm256_castpd256_pd128, _mm256_castsi256_pd, _mm256_cmp_pd, _mm256_extractf128_pd,
            _mm256_insertf128_pd, _mm256_loadu_pd, _mm256_movemask_pd, _mm256_mul_pd,
            _mm256_permute4x64_pd, _mm256_set1_epi64x, _mm256_set1_pd, _mm256_setzero_pd,
            _mm256_storeu_pd, _mm256_sub_pd, _mm256_unpackhi_pd, _mm256_unpacklo_pd, _mm_cvtsd_f64,
            _mm_set1_pd, _mm_shuffle_pd, _CMP_GT_OQ, _CMP_LE_OQ, _CMP_LT_OQ,
        };
        let k = self.wavenumber;
        let n = self.stations.len().min(q.len());
        let groups = (n / 4).min(self.quads.len());
        let mut clipping = Clipping::default();
        let (rr, ri) = (_mm256_set1_pd(rotor.re), _mm256_set1_pd(rotor.im));
        let (fac, hv, pv, kv) = (
            _mm256_set1_pd(factor),
            _mm256_set1_pd(heave),
            _mm256_set1_pd(pitch),
            _mm256_set1_pd(k),
        );
        let magnitude = _mm256_castsi256_pd(_mm256_set1_epi64x(i64::MAX));
        let infinity = _mm256_set1_pd(f64::INFINITY);
        let mut sums = _mm256_setzero_pd();
        for (g, quad) in self.quads[..groups].iter().enumerate() {
            let pair = &q[4 * g..4 * g + 4];
            // SAFETY: `pair` holds 8 doubles (C64 is two f64, `repr(C)`); the quad's arrays 4.
            let (lo, hi, x, z_keel, z_deck) = unsafe {
                let p = pair.as_ptr().cast::<f64>();
                (
                    _mm256_loadu_pd(p),
                    _mm256_loadu_pd(p.add(4)),
                    _mm256_loadu_pd(quad.x.as_ptr()),
                    _mm256_loadu_pd(quad.z_keel.as_ptr()),
                    _mm256_loadu_pd(quad.z_deck.as_ptr()),
                )
            };
            // [re0, re2, re1, re3] → [re0, re1, re2, re3] (and the same for im).
            const ORDER: i32 = 0b11_01_10_00;
            let re = _mm256_permute4x64_pd::<ORDER>(_mm256_unpacklo_pd(lo, hi));
            let im = _mm256_permute4x64_pd::<ORDER>(_mm256_unpackhi_pd(lo, hi));
            let zeta = _mm256_mul_pd(
                fac,
                _mm256_sub_pd(_mm256_mul_pd(re, rr), _mm256_mul_pd(im, ri)),
            );
            let z_star = _mm256_sub_pd(zeta, _mm256_sub_pd(hv, _mm256_mul_pd(x, pv)));
            // The clipping of `Clipping::clip`, as lane masks.
            let finite = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(
                _mm256_and_pd(z_star, magnitude),
                infinity,
            )) as u32;
            let dry = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LE_OQ>(z_star, z_keel)) as u32;
            let above_mask = _mm256_cmp_pd::<_CMP_GT_OQ>(z_star, z_deck);
            let above = _mm256_movemask_pd(above_mask) as u32;
            let wet = finite & !dry;
            clipping.0[2] += (!finite & 0xf).count_ones();
            clipping.0[0] += (finite & dry & quad.wet_at_rest).count_ones();
            clipping.0[1] += (wet & above & quad.has_area).count_ones();
            let mut z = [0.0f64; 4];
            let mut zs = [0.0f64; 4];
            let mut kz = [0.0f64; 4];
            // SAFETY: each array holds 4 doubles.
            unsafe {
                _mm256_storeu_pd(z.as_mut_ptr(), _mm256_blendv_pd(z_star, z_deck, above_mask));
                _mm256_storeu_pd(zs.as_mut_ptr(), z_star);
                _mm256_storeu_pd(kz.as_mut_ptr(), _mm256_mul_pd(kv, zeta));
            }
            for l in 0..4 {
                if wet >> l & 1 == 0 {
                    continue;
                }
                let slot = 4 * g + l;
                let p = self.piece_at(slot, z[l]);
                let piece = &self.pieces[p];
                let t = ((z[l] - piece.z0) * piece.inv_h).max(0.0);
                let tv = _mm256_set1_pd(t);
                let c = &self.polynomials[p].0;
                // SAFETY: each row holds 4 doubles, and so do the weights.
                let (c0, c1, c2, c3, weights) = unsafe {
                    (
                        _mm256_loadu_pd(c[0].as_ptr()),
                        _mm256_loadu_pd(c[1].as_ptr()),
                        _mm256_loadu_pd(c[2].as_ptr()),
                        _mm256_loadu_pd(c[3].as_ptr()),
                        _mm256_loadu_pd(self.stations[slot].weights.as_ptr()),
                    )
                };
                let mut v = _mm256_add_pd(_mm256_mul_pd(c3, tv), c2);
                v = _mm256_add_pd(_mm256_mul_pd(v, tv), c1);
                v = _mm256_add_pd(_mm256_mul_pd(v, tv), c0);
                let am = _mm256_castpd256_pd128(v);
                let a = _mm_cvtsd_f64(am);
                let mut e = _mm_cvtsd_f64(_mm256_extractf128_pd::<1>(v));
                if above >> l & 1 != 0 {
                    e *= (k * (z[l] - zs[l])).exp();
                }
                let f = a - kz[l] * e;
                // [f, f, q_s, a_s]
                let terms = _mm256_insertf128_pd::<1>(
                    _mm256_castpd128_pd256(_mm_set1_pd(f)),
                    _mm_shuffle_pd::<0b01>(am, am),
                );
                sums = _mm256_add_pd(sums, _mm256_mul_pd(weights, terms));
            }
        }
        let mut total = [0.0f64; 4];
        // SAFETY: `total` holds 4 doubles.
        unsafe { _mm256_storeu_pd(total.as_mut_ptr(), sums) };
        for (slot, qs) in q.iter().enumerate().take(n).skip(4 * groups) {
            self.add_station(
                slot,
                *qs,
                (heave, pitch),
                (rotor, factor),
                &mut total,
                &mut clipping,
            );
        }
        surface.total(pitch, total, clipping.0)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wave::WaveComponent;
    use hydro_coeffs::hull::Hull;

    #[test]
    fn avx2_and_portable_forces_give_the_same_bits() {
        // The tanker in a regular wave of λ = 2.4 L, at poses that also emerge the ends and
        // immerse the deck (the clipping and the exp of the dynamic decay above the deck).
        let path =
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../hulls/tanker.toml");
        let hull = Hull::from_toml_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let ws = WettedSurface::new(&hull, 0.0).unwrap();
        let k = 2.0 * std::f64::consts::PI / (2.4 * hull.lpp);
        let component = WaveComponent {
            amplitude: 6.0,
            omega0: (9.81 * k).sqrt(),
            wavenumber: k,
            omega_e: 0.5,
            phase: 0.3,
        };
        let tables = ws.incident_pressure_tables(&[k]).unwrap();
        let single = tables.single().expect("one Hermite-tabulated component");
        let phases = ws.station_phases(&[component]);
        let (mut emerged, mut deck, mut non_finite) = (0, 0, 0);
        for i in 0..2000 {
            let t = i as f64 * 0.23;
            let rotor = C64::from_polar(1.0, 0.5 * t);
            let mut pose = (9.0 * (0.3 * t).sin(), 0.08 * (0.21 * t).cos());
            if i == 5 {
                // A non-finite immersion at every station: counted, never summed.
                pose.0 = f64::NAN;
            }
            let factor = if i % 7 == 0 { 0.5 } else { 1.0 };
            let at = SingleEval {
                surface: &ws,
                pose,
                q: phases.all(),
                rotor,
                factor,
            };
            let portable = single.force_portable(at);
            let dispatched = single.force(at);
            let bits = |f: &HydrostaticForce| [f.heave, f.pitch, f.wetted_volume].map(f64::to_bits);
            assert_eq!(bits(&portable), bits(&dispatched), "pose {i}");
            assert_eq!(portable.emerged_sections, dispatched.emerged_sections);
            assert_eq!(
                portable.deck_immersed_sections,
                dispatched.deck_immersed_sections
            );
            assert_eq!(portable.non_finite_sections, dispatched.non_finite_sections);
            non_finite += portable.non_finite_sections;
            emerged += portable.emerged_sections;
            deck += portable.deck_immersed_sections;
        }
        assert!(
            emerged > 0 && deck > 0,
            "the poses must reach the keel and the deck"
        );
        assert_eq!(non_finite as usize, ws.station_count());
        #[cfg(target_arch = "x86_64")]
        if !std::arch::is_x86_feature_detected!("avx2") {
            println!("no AVX2 on this CPU: both calls ran the portable build");
        }
    }
}
