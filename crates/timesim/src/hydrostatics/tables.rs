//! Per-station tables of the wetted-surface hydrostatics: exact area, moment and breadth of the
//! polygonal offsets, built once, looked up without allocation (docs/theory.md §7.1).

use hydro_coeffs::hull::Hull;
use nalgebra::Matrix2;

use super::{quadrature_weights, HydrostaticsError, LongitudinalRule};

/// Options of [`WettedSurface::with_options`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WettedSurfaceOptions {
    /// Number of uniform table cells per station from keel to deck (default 256). Only affects
    /// speed (the evaluation is exact for polygonal offsets at any cell count).
    pub cells_per_station: usize,
    /// Longitudinal quadrature rule (default Simpson on uneven spacing).
    pub rule: LongitudinalRule,
}

impl Default for WettedSurfaceOptions {
    fn default() -> Self {
        WettedSurfaceOptions {
            cells_per_station: 256,
            rule: LongitudinalRule::default(),
        }
    }
}

/// One straight piece of the half contour, `y(z) = y0 + slope·(z − z0)` on `z0 < z ≤ z1`
/// (body coordinates, z from the still waterline).
#[derive(Debug, Clone, Copy)]
pub(super) struct Segment {
    pub(super) z0: f64,
    pub(super) z1: f64,
    pub(super) y0: f64,
    pub(super) slope: f64,
    /// Exact full-section area \[m²\] and first moment about the still waterline \[m³\] below
    /// z0, as [`Segment::partial`] gives them.
    pub(super) below: (f64, f64),
}

impl Segment {
    #[inline]
    pub(super) fn half_breadth(&self, z: f64) -> f64 {
        self.y0 + self.slope * (z - self.z0)
    }

    /// Full-section area and moment from z0 up to z (z0 ≤ z ≤ z1), exact.
    #[inline]
    pub(super) fn partial(&self, z: f64) -> (f64, f64) {
        let d = z - self.z0;
        // ∫ 2 y dz with y = y0 + s (ζ − z0)
        let area = 2.0 * self.y0 * d + self.slope * d * d;
        // ∫ 2 y ζ dz = ∫ 2 (y0 + s u)(z0 + u) du, u ∈ [0, d]
        let moment = 2.0 * self.y0 * self.z0 * d
            + (self.y0 + self.slope * self.z0) * d * d
            + (2.0 / 3.0) * self.slope * d * d * d;
        (area, moment)
    }
}

/// Tables of one station.
#[derive(Debug, Clone)]
pub(super) struct SectionTable {
    /// x relative to O \[m\].
    pub(super) x: f64,
    /// Longitudinal quadrature weight \[m\].
    pub(super) weight: f64,
    /// Keel and deck heights above the still waterline \[m\].
    pub(super) z_keel: f64,
    pub(super) z_deck: f64,
    /// Table cell height and its inverse.
    pub(super) dz: f64,
    pub(super) inv_dz: f64,
    /// Segment index containing each node (node j at z_keel + j·dz).
    pub(super) node_segment: Vec<u32>,
    pub(super) segments: Vec<Segment>,
    /// Still-water area \[m²\], moment \[m³\] and waterline breadth \[m\], as
    /// [`SectionTable::evaluate`] gives them (zero for a section above the still waterline).
    pub(super) still: (f64, f64, f64),
    /// Whether the section has any area up to the deck (a stem/stern line of zero breadth has none).
    pub(super) has_area: bool,
    /// Index (in the hull's station list).
    pub(super) index: usize,
}

impl SectionTable {
    /// Index of the offset segment that holds height `z` (`z_keel ≤ z ≤ z_deck`; the lower one
    /// at a node). Index arithmetic on the uniform cell grid, then usually no step at all.
    #[inline]
    pub(super) fn segment_at(&self, z: f64) -> usize {
        let cells = self.node_segment.len() - 1;
        let mut cell = ((z - self.z_keel) * self.inv_dz) as usize;
        if cell >= cells {
            cell = cells - 1;
        }
        let mut k = self.node_segment[cell] as usize;
        let last = self.segments.len() - 1;
        while k < last && self.segments[k].z1 < z {
            k += 1;
        }
        k
    }

    /// Full-section area `a_s`, first moment `q_s` and waterline breadth `b_w` at immersion `z`
    /// with `z_keel ≤ z ≤ z_deck`. Exact for the polygonal offsets; allocation-free.
    #[inline]
    pub(super) fn evaluate(&self, z: f64) -> (f64, f64, f64) {
        self.evaluate_in(self.segment_at(z), z)
    }

    /// As [`SectionTable::evaluate`] with the segment `k` from [`SectionTable::segment_at`].
    #[inline]
    pub(super) fn evaluate_in(&self, k: usize, z: f64) -> (f64, f64, f64) {
        let last = self.segments.len() - 1;
        let seg = &self.segments[k];
        let zc = z.clamp(seg.z0, seg.z1);
        let (da, dq) = seg.partial(zc);
        let mut y = seg.half_breadth(zc);
        // Outermost crossing where a horizontal step sits exactly at this height.
        if zc == seg.z1 && k < last && self.segments[k + 1].z0 == zc {
            y = y.max(self.segments[k + 1].y0);
        }
        (seg.below.0 + da, seg.below.1 + dq, 2.0 * y)
    }
}

/// Hull hydrostatics over the instantaneous wetted surface: per-station tables built once, force
/// evaluation allocation-free (docs/theory.md §7).
#[derive(Debug, Clone)]
pub struct WettedSurface {
    pub(super) sections: Vec<SectionTable>,
    pub(super) rho: f64,
    pub(super) g: f64,
    pub(super) mass: f64,
    /// Centre of gravity G: (LCG relative to O, VCG above the still waterline) \[m\].
    pub(super) gravity_centre: (f64, f64),
    pub(super) origin_x: f64,
    pub(super) rule: LongitudinalRule,
}

impl WettedSurface {
    /// Builds the tables for `hull` with stations referred to the origin O at `origin_x`
    /// (metres from midship, positive forward; normally `hull.mass.lcg`). Default options.
    ///
    /// # Errors
    /// [`HydrostaticsError::InvalidParameter`] when `origin_x` is not finite (the hull itself is
    /// valid by construction, see [`Hull`]).
    pub fn new(hull: &Hull, origin_x: f64) -> Result<WettedSurface, HydrostaticsError> {
        Self::with_options(hull, origin_x, &WettedSurfaceOptions::default())
    }

    /// As [`WettedSurface::new`] with explicit table options.
    ///
    /// # Errors
    /// As [`WettedSurface::new`], plus [`HydrostaticsError::InvalidOption`] for zero cells.
    pub fn with_options(
        hull: &Hull,
        origin_x: f64,
        options: &WettedSurfaceOptions,
    ) -> Result<WettedSurface, HydrostaticsError> {
        if options.cells_per_station == 0 || options.cells_per_station > u32::MAX as usize / 2 {
            return Err(HydrostaticsError::InvalidOption {
                field: "cells_per_station",
                value: options.cells_per_station as f64,
                reason: "must be between 1 and 2^31",
            });
        }
        // The hull's scalars and geometry were checked by `Hull::new` (finite, ascending
        // stations; offsets finite, y ≥ 0, z non-decreasing); only the origin is new here.
        if !origin_x.is_finite() {
            return Err(HydrostaticsError::InvalidParameter {
                hull: hull.name.clone(),
                field: "origin_x",
                value: origin_x,
                reason: "must be finite",
            });
        }
        let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
        let weights = quadrature_weights(&xs, options.rule);

        let draft = hull.draft;
        let mut sections = Vec::with_capacity(hull.stations.len());
        for (i, st) in hull.stations.iter().enumerate() {
            let mut segments: Vec<Segment> = Vec::with_capacity(st.points.len());
            for w in st.points.windows(2) {
                let (q, p) = (w[0], w[1]);
                let (z0, z1) = (q[1] - draft, p[1] - draft);
                if z1 > z0 {
                    segments.push(Segment {
                        z0,
                        z1,
                        y0: q[0],
                        slope: (p[0] - q[0]) / (z1 - z0),
                        below: (0.0, 0.0),
                    });
                }
            }
            // Cumulative exact area and moment at each segment's foot.
            let (mut area, mut moment) = (0.0, 0.0);
            for seg in segments.iter_mut() {
                seg.below = (area, moment);
                let (da, dq) = seg.partial(seg.z1);
                area += da;
                moment += dq;
            }
            if segments.is_empty() {
                // No vertical extent: a line or a point; it never carries area.
                continue;
            }
            let z_keel = segments[0].z0;
            let z_deck = segments[segments.len() - 1].z1;
            let cells = options.cells_per_station;
            let dz = (z_deck - z_keel) / cells as f64;
            let mut node_segment = Vec::with_capacity(cells + 1);
            let mut k = 0usize;
            for n in 0..=cells {
                let z = z_keel + n as f64 * dz;
                while k + 1 < segments.len() && segments[k].z1 <= z {
                    k += 1;
                }
                node_segment.push(k as u32);
            }
            let mut table = SectionTable {
                x: st.x - origin_x,
                weight: weights[i],
                z_keel,
                z_deck,
                dz,
                inv_dz: 1.0 / dz,
                node_segment,
                segments,
                still: (0.0, 0.0, 0.0),
                has_area: area > 0.0,
                index: i,
            };
            if z_keel < 0.0 {
                let (a, q, b) = table.evaluate(0.0f64.min(z_deck));
                table.still = (a, q, if z_deck >= 0.0 { b } else { 0.0 });
            }
            sections.push(table);
        }
        Ok(WettedSurface {
            sections,
            rho: hull.rho,
            g: hull.g,
            mass: hull.mass.mass,
            gravity_centre: (hull.mass.lcg - origin_x, hull.mass.vcg - hull.draft),
            origin_x,
            rule: options.rule,
        })
    }

    /// Force and moment at rest in still water (`x = 0`, `ζ = 0`), weight included:
    /// `[ρg∇ − m g, −ρg∫x a_s dx + m g x_G]` \[N, N·m\]. Zero when `ρ∇ = m` and LCB = LCG (docs/theory.md V15).
    pub fn static_force(&self) -> [f64; 2] {
        let rg = self.rho * self.g;
        let mg = self.mass * self.g;
        let (mut v, mut xv) = (0.0, 0.0);
        for s in &self.sections {
            v += s.weight * s.still.0;
            xv += s.weight * s.x * s.still.0;
        }
        [rg * v - mg, -rg * xv + mg * self.gravity_centre.0]
    }

    /// The linear restoring matrix `C` about O that [`WettedSurface::restoring_force`] linearises to at
    /// `x = 0`, `ζ = 0` (docs/theory.md §3, §7.2), same tables and quadrature weights:
    /// `C33 = ρg A_wp`, `C35 = C53 = −ρg M_wp`, `C55 = ρg I_wp + ρg ∫q_s dx − m g z_G`
    /// (`∫ q_s dx = ∇ z_B`, so with `m = ρ∇` this is `ρg I_wp + ρg∇(z_B − z_G)`).
    /// Units: N/m, N, N·m/rad. Force is `−C x` with `x = (x3, x5)`.
    pub fn linear_restoring(&self) -> Matrix2<f64> {
        let rg = self.rho * self.g;
        let (mut awp, mut mwp, mut iwp, mut q) = (0.0, 0.0, 0.0, 0.0);
        for s in &self.sections {
            let wb = s.weight * s.still.2;
            awp += wb;
            mwp += wb * s.x;
            iwp += wb * s.x * s.x;
            q += s.weight * s.still.1;
        }
        let c33 = rg * awp;
        let c35 = -rg * mwp;
        let c55 = rg * iwp + rg * q - self.mass * self.g * self.gravity_centre.1;
        Matrix2::new(c33, c35, c35, c55)
    }

    /// Linear restoring force `−C x` \[N, N·m\] for heave `heave` \[m\] and pitch `pitch` \[rad\]
    /// (excluding the static imbalance [`WettedSurface::static_force`], zero for a balanced hull).
    pub fn linear_force(&self, heave: f64, pitch: f64) -> [f64; 2] {
        let c = self.linear_restoring();
        [
            -(c[(0, 0)] * heave + c[(0, 1)] * pitch),
            -(c[(1, 0)] * heave + c[(1, 1)] * pitch),
        ]
    }

    /// Linearised immersed volume in still water `∇ − A_wp x3 + M_wp x5` \[m³\] (for the linear mode's
    /// wetted-volume output).
    pub fn linear_wetted_volume(&self, heave: f64, pitch: f64) -> f64 {
        let (mut v, mut awp, mut mwp) = (0.0, 0.0, 0.0);
        for s in &self.sections {
            v += s.weight * s.still.0;
            awp += s.weight * s.still.2;
            mwp += s.weight * s.still.2 * s.x;
        }
        v - awp * heave + mwp * pitch
    }

    /// Immersed area `a_s` \[m²\], first moment about the still waterline `q_s` \[m³\] and waterline
    /// breadth `b_w` \[m\] of station `station` (index into the hull's station list) at immersion `z`
    /// \[m above the still waterline\], with the clipping rules of the module docs (below the keel all
    /// zero, above the deck clamped). `None` for an unknown index or a station without vertical extent.
    pub fn section_properties(&self, station: usize, z: f64) -> Option<(f64, f64, f64)> {
        let s = self.sections.iter().find(|s| s.index == station)?;
        if z.is_nan() || z <= s.z_keel {
            return Some((0.0, 0.0, 0.0));
        }
        Some(s.evaluate(z.min(s.z_deck)))
    }

    /// Still-water displaced volume `∫ a_s(0) dx` \[m³\].
    pub fn displaced_volume(&self) -> f64 {
        self.sections.iter().map(|s| s.weight * s.still.0).sum()
    }

    /// Still-water waterplane area `∫ b dx` \[m²\].
    pub fn waterplane_area(&self) -> f64 {
        self.sections.iter().map(|s| s.weight * s.still.2).sum()
    }

    /// Number of stations that carry geometry (used in the force sums).
    pub fn station_count(&self) -> usize {
        self.sections.len()
    }

    /// Station positions relative to O \[m\] and their quadrature weights \[m\].
    pub fn stations(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.sections.iter().map(|s| (s.x, s.weight))
    }

    /// x of O from midship \[m\].
    pub fn origin_x(&self) -> f64 {
        self.origin_x
    }

    /// Ship mass \[kg\].
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// LCG relative to O \[m\] and VCG above the still waterline \[m\].
    pub fn centre_of_gravity(&self) -> (f64, f64) {
        self.gravity_centre
    }

    /// Water density \[kg/m³\] and gravity \[m/s²\].
    pub fn rho_g(&self) -> (f64, f64) {
        (self.rho, self.g)
    }

    /// The longitudinal quadrature rule in use.
    pub fn rule(&self) -> LongitudinalRule {
        self.rule
    }

    /// Table cell height of each station \[m\] (diagnostics).
    pub fn cell_heights(&self) -> impl Iterator<Item = f64> + '_ {
        self.sections.iter().map(|s| s.dz)
    }
}
