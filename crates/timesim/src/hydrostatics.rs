//! Hydrostatic restoring forces, linear and over the instantaneous wetted surface (docs/theory.md §3, §7, §8).
//!
//! # Model
//! Every station of the hull is a vertical cross-section. At time `t` a station at `x` (metres
//! from the reference origin O, positive forward) is displaced vertically by `w = x3 − x·x5`
//! (heave `x3` positive up, pitch `x5` positive **bow down**) and the incident wave stands at
//! `ζ(x, t)`. In body coordinates (z up, `z = 0` on the still waterline) the section is immersed to
//! `z* = ζ − w` (docs/theory.md §7.1). From the station's offsets the immersed area `a_s(z*)`, its first
//! moment about the still waterline `q_s(z*)` (negative below the waterline) and the waterline
//! breadth `b_w(z*)` follow.
//!
//! Forces (docs/theory.md §7.2, §7.3), with `ρ` and `g` of the hull and `m` its mass:
//! * [`PressureVariant::Paper`] (default): hydrostatic pressure `−ρ g z_e` over the wetted hull up
//!   to the wave profile, closed by the lid; per unit length `f = a_s − ζ b_w`.
//! * [`PressureVariant::Buoyancy`]: buoyancy of the volume under the profile, `f = a_s` (no lid
//!   term). The linear Froude–Krylov excitation must then be reduced by
//!   [`WettedSurface::long_wave_froude_krylov`], otherwise the long-wave part is counted twice.
//!
//! `F3 = ρg ∫ f dx − m g`,
//! `F5 = −ρg ∫ x f dx − ρg x5 ∫ q_s dx + m g (x_G + z_G x5)`,
//! with `x_G` the LCG relative to O and `z_G` the VCG above the still waterline. The wetted volume
//! is `∫ a_s dx`.
//!
//! # Tables and exactness
//! The offsets of a station are a polygon `y(z)` (linear between offset points), so `a_s`, `q_s`
//! and `b_w` are piecewise polynomials. [`WettedSurface::new`] builds, once per station, a uniform
//! grid of cells from keel to deck; each grid node stores the exact cumulative area and moment
//! and the index of the offset segment it lies on. At run time the cell follows from index
//! arithmetic, and the remainder inside the cell is integrated exactly over the (usually one)
//! offset segment it overlaps. The results are therefore exact for the polygonal offsets (to
//! round-off), and a call allocates nothing.
//!
//! # Clipping
//! * `z*` at or below the keel (emergence): the section contributes nothing (`a_s = q_s = b_w = 0`);
//!   counted in [`HydrostaticForce::emerged_sections`] if the section is wet at rest.
//! * `z*` above the deck: the immersion is clamped to the deck (no green water); counted in
//!   [`HydrostaticForce::deck_immersed_sections`]. In the Paper variant the lid then lies at the
//!   deck edge (earth height `z_deck + w`), i.e. the pressure acts on the hull only and water over
//!   the deck presses on nothing; in the Buoyancy variant the buoyancy saturates at the deck.
//! * a non-finite immersion (NaN wave elevation or motion) makes the section contribute nothing
//!   and is counted in [`HydrostaticForce::non_finite_sections`]; [`WettedSurface::try_restoring_force`]
//!   turns it into an error. The returned forces are never NaN.
//!
//! # Longitudinal quadrature
//! Integrals along x use fixed weights per station (see [`LongitudinalRule`]); the linearisation
//! [`WettedSurface::linear_restoring`] uses the very same weights and tables, so the nonlinear force
//! linearises to it exactly.

use std::fmt;
use std::str::FromStr;

use hydro_coeffs::hull::Hull;
use hydro_coeffs::C64;
use nalgebra::Matrix2;
use thiserror::Error;

use crate::wave::WaveField;

/// Errors of building or evaluating the wetted-surface hydrostatics. Each variant names the hull,
/// the station (index and x from midship) or field and the offending value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HydrostaticsError {
    /// Fewer than two stations carry geometry: nothing can be integrated along x.
    #[error("hull '{hull}': {count} station(s); the hydrostatics need at least 2")]
    TooFewStations {
        /// Hull name.
        hull: String,
        /// Number of stations found.
        count: usize,
    },
    /// A scalar hull parameter (lpp, draft, rho, g, mass, lcg, vcg, origin_x) is not finite or out of range.
    #[error("hull '{hull}': field '{field}' = {value} is invalid ({reason})")]
    InvalidParameter {
        /// Hull name.
        hull: String,
        /// Field name, e.g. `"rho"` or `"mass.vcg"`.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// Station positions are not strictly ascending or not finite.
    #[error("hull '{hull}': station {station} at x = {x} m is not strictly aft-to-fore after x = {previous_x} m")]
    StationsNotAscending {
        /// Hull name.
        hull: String,
        /// Station index.
        station: usize,
        /// Its x \[m from midship\].
        x: f64,
        /// The previous station's x \[m from midship\].
        previous_x: f64,
    },
    /// An offset point is not finite or has a negative half-breadth.
    #[error("hull '{hull}': station {station} (x = {x} m), point {point}: field '{field}' = {value} is invalid ({reason})")]
    InvalidPoint {
        /// Hull name.
        hull: String,
        /// Station index.
        station: usize,
        /// Station x \[m from midship\].
        x: f64,
        /// Point index within the station.
        point: usize,
        /// `"y"` or `"z"`.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The girth goes back down: z must be non-decreasing from keel to deck.
    #[error("hull '{hull}': station {station} (x = {x} m), point {point}: z = {z} m lies below the previous point's z = {previous_z} m (offsets must run keel → deck)")]
    GirthNotMonotone {
        /// Hull name.
        hull: String,
        /// Station index.
        station: usize,
        /// Station x \[m from midship\].
        x: f64,
        /// Point index.
        point: usize,
        /// Its z \[m above baseline\].
        z: f64,
        /// The previous point's z \[m above baseline\].
        previous_z: f64,
    },
    /// An option is out of range.
    #[error("wetted-surface option '{field}' = {value} is invalid ({reason})")]
    InvalidOption {
        /// Option name.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The motion or the wave elevation handed to the force evaluation was not finite.
    #[error("non-finite immersion at station {station} (x = {x} m from O): heave = {heave}, pitch = {pitch}, wave elevation = {elevation}, t = {time}")]
    NonFiniteInput {
        /// First offending station index.
        station: usize,
        /// Its x \[m from O\].
        x: f64,
        /// Heave \[m\].
        heave: f64,
        /// Pitch \[rad\].
        pitch: f64,
        /// Wave elevation there \[m\].
        elevation: f64,
        /// Time \[s\].
        time: f64,
    },
}

/// Which restoring model the time-domain simulation uses.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum HydrostaticsMode {
    /// Linear restoring `−C x` (docs/theory.md §3).
    Linear,
    /// Hydrostatics over the instantaneous wetted surface (docs/theory.md §7), the paper's model (default).
    #[default]
    Nonlinear,
}

impl fmt::Display for HydrostaticsMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            HydrostaticsMode::Linear => "linear",
            HydrostaticsMode::Nonlinear => "nonlinear",
        })
    }
}

impl FromStr for HydrostaticsMode {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "linear" => Ok(HydrostaticsMode::Linear),
            "nonlinear" => Ok(HydrostaticsMode::Nonlinear),
            other => Err(format!(
                "hydrostatics mode '{other}' is not one of: linear, nonlinear"
            )),
        }
    }
}

/// How the incident-wave pressure is split between hydrostatics and excitation (docs/theory.md §7.3).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum PressureVariant {
    /// Variant P (the paper's eqs. P12–P13, default): hydrostatic pressure `−ρ g z_e` up to the
    /// wave profile with the lid term, `f = a_s − ζ b_w`; carries no first-order wave force, so the
    /// full linear Froude–Krylov + diffraction excitation is kept.
    #[default]
    Paper,
    /// Variant B: buoyancy of the volume under the wave profile, `f = a_s`, no lid term; contains
    /// the long-wave Froude–Krylov part, so the linear excitation must be reduced by
    /// [`WettedSurface::long_wave_froude_krylov`].
    Buoyancy,
}

impl fmt::Display for PressureVariant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PressureVariant::Paper => "paper",
            PressureVariant::Buoyancy => "buoyancy",
        })
    }
}

impl FromStr for PressureVariant {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "paper" | "p" => Ok(PressureVariant::Paper),
            "buoyancy" | "b" => Ok(PressureVariant::Buoyancy),
            other => Err(format!(
                "pressure variant '{other}' is not one of: paper, buoyancy"
            )),
        }
    }
}

/// Quadrature rule along x over the stations (weights computed once).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum LongitudinalRule {
    /// Trapezoidal rule on the (possibly uneven) stations.
    Trapezoid,
    /// Composite Simpson rule on uneven spacing (exact for quadratics); with an odd number of
    /// intervals the last interval gets the three-point correction (exact for quadratics too).
    /// These are the weights of `hydro_coeffs::hull::simpson_uneven`, the rule of
    /// `Hull::hydrostatics` and hence of `StripModel::restoring`.
    #[default]
    Simpson,
}

/// Quadrature weights `w_i` such that `∫ f dx ≈ Σ w_i f(x_i)` over the nodes `xs` (strictly ascending).
///
/// Returns an empty vector for fewer than two nodes. With two nodes both rules reduce to the trapezoid.
pub fn quadrature_weights(xs: &[f64], rule: LongitudinalRule) -> Vec<f64> {
    let n = xs.len();
    if n < 2 {
        return Vec::new();
    }
    match rule {
        LongitudinalRule::Trapezoid => {
            let mut w = vec![0.0; n];
            for i in 0..n - 1 {
                let h = xs[i + 1] - xs[i];
                w[i] += 0.5 * h;
                w[i + 1] += 0.5 * h;
            }
            w
        }
        // The hull module's rule, so that C equals `Hull::hydrostatics` to round-off.
        LongitudinalRule::Simpson => hydro_coeffs::hull::simpson_weights(xs),
    }
}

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
struct Segment {
    z0: f64,
    z1: f64,
    y0: f64,
    slope: f64,
    /// Exact full-section area below z0 \[m²\].
    area_below: f64,
    /// Exact first moment about the still waterline below z0 \[m³\].
    moment_below: f64,
}

impl Segment {
    #[inline]
    fn half_breadth(&self, z: f64) -> f64 {
        self.y0 + self.slope * (z - self.z0)
    }

    /// Full-section area and moment from z0 up to z (z0 ≤ z ≤ z1), exact.
    #[inline]
    fn partial(&self, z: f64) -> (f64, f64) {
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
struct SectionTable {
    /// x relative to O \[m\].
    x: f64,
    /// Longitudinal quadrature weight \[m\].
    weight: f64,
    /// Keel and deck heights above the still waterline \[m\].
    z_keel: f64,
    z_deck: f64,
    /// Table cell height and its inverse.
    dz: f64,
    inv_dz: f64,
    /// Segment index containing each node (node j at z_keel + j·dz).
    node_segment: Vec<u32>,
    segments: Vec<Segment>,
    /// Still-water area, moment and waterline breadth.
    area0: f64,
    moment0: f64,
    breadth0: f64,
    /// Whether the section has any area up to the deck (a stem/stern line of zero breadth has none).
    has_area: bool,
    /// Index (in the hull's station list).
    index: usize,
}

impl SectionTable {
    /// Full-section area `a_s`, first moment `q_s` and waterline breadth `b_w` at immersion `z`
    /// with `z_keel ≤ z ≤ z_deck`. Exact for the polygonal offsets; allocation-free.
    #[inline]
    fn evaluate(&self, z: f64) -> (f64, f64, f64) {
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
        let seg = &self.segments[k];
        let zc = z.clamp(seg.z0, seg.z1);
        let (da, dq) = seg.partial(zc);
        let mut y = seg.half_breadth(zc);
        // Outermost crossing where a horizontal step sits exactly at this height.
        if zc == seg.z1 && k < last && self.segments[k + 1].z0 == zc {
            y = y.max(self.segments[k + 1].y0);
        }
        (seg.area_below + da, seg.moment_below + dq, 2.0 * y)
    }
}

/// Result of one hydrostatic force evaluation. Forces act on the ship, heave positive up, pitch
/// moment positive bow down, about O; they include the weight.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HydrostaticForce {
    /// Heave force \[N\], including the weight `−m g`.
    pub heave: f64,
    /// Pitch moment about O \[N·m\], positive bow down, including the weight moment `m g (x_G + z_G x5)`.
    pub pitch: f64,
    /// Instantaneous immersed volume `∫ a_s dx` \[m³\] (up to the wave profile, clamped at the deck).
    pub wetted_volume: f64,
    /// Stations wet at rest whose keel is out of the water in this evaluation.
    pub emerged_sections: u32,
    /// Stations (with any area) whose local water level is above the deck (immersion clamped at the deck).
    pub deck_immersed_sections: u32,
    /// Stations whose immersion was not finite (NaN/∞ motion or wave elevation); they contributed nothing.
    pub non_finite_sections: u32,
}

/// Hull hydrostatics over the instantaneous wetted surface: per-station tables built once, force
/// evaluation allocation-free (docs/theory.md §7).
#[derive(Debug, Clone)]
pub struct WettedSurface {
    sections: Vec<SectionTable>,
    rho: f64,
    g: f64,
    mass: f64,
    /// LCG relative to O \[m\].
    x_g: f64,
    /// VCG above the still waterline \[m\].
    z_g: f64,
    origin_x: f64,
    rule: LongitudinalRule,
}

impl WettedSurface {
    /// Builds the tables for `hull` with stations referred to the origin O at `origin_x`
    /// (metres from midship, positive forward; normally `hull.mass.lcg`). Default options.
    ///
    /// # Errors
    /// [`HydrostaticsError`] naming the hull, station, point, field and value when the geometry or a
    /// parameter is invalid.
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
        let name = || hull.name.clone();
        if options.cells_per_station == 0 || options.cells_per_station > u32::MAX as usize / 2 {
            return Err(HydrostaticsError::InvalidOption {
                field: "cells_per_station",
                value: options.cells_per_station as f64,
                reason: "must be between 1 and 2^31",
            });
        }
        let check_positive = |field: &'static str, value: f64| {
            if !value.is_finite() || value <= 0.0 {
                Err(HydrostaticsError::InvalidParameter {
                    hull: name(),
                    field,
                    value,
                    reason: "must be finite and positive",
                })
            } else {
                Ok(())
            }
        };
        let check_finite = |field: &'static str, value: f64| {
            if !value.is_finite() {
                Err(HydrostaticsError::InvalidParameter {
                    hull: name(),
                    field,
                    value,
                    reason: "must be finite",
                })
            } else {
                Ok(())
            }
        };
        check_positive("draft", hull.draft)?;
        check_positive("rho", hull.rho)?;
        check_positive("g", hull.g)?;
        check_positive("mass.mass", hull.mass.mass)?;
        check_finite("mass.lcg", hull.mass.lcg)?;
        check_finite("mass.vcg", hull.mass.vcg)?;
        check_finite("origin_x", origin_x)?;

        if hull.stations.len() < 2 {
            return Err(HydrostaticsError::TooFewStations {
                hull: name(),
                count: hull.stations.len(),
            });
        }
        let mut previous_x = f64::NEG_INFINITY;
        for (i, st) in hull.stations.iter().enumerate() {
            if !st.x.is_finite() || st.x <= previous_x {
                return Err(HydrostaticsError::StationsNotAscending {
                    hull: name(),
                    station: i,
                    x: st.x,
                    previous_x,
                });
            }
            previous_x = st.x;
        }
        let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
        let weights = quadrature_weights(&xs, options.rule);

        let draft = hull.draft;
        let mut sections = Vec::with_capacity(hull.stations.len());
        for (i, st) in hull.stations.iter().enumerate() {
            let mut segments: Vec<Segment> = Vec::with_capacity(st.points.len());
            let mut previous_z = f64::NEG_INFINITY;
            for (j, p) in st.points.iter().enumerate() {
                let (y, z) = (p[0], p[1]);
                let bad = |field: &'static str, value: f64, reason: &'static str| {
                    HydrostaticsError::InvalidPoint {
                        hull: name(),
                        station: i,
                        x: st.x,
                        point: j,
                        field,
                        value,
                        reason,
                    }
                };
                if !y.is_finite() {
                    return Err(bad("y", y, "not finite"));
                }
                if y < 0.0 {
                    return Err(bad("y", y, "negative half-breadth"));
                }
                if !z.is_finite() {
                    return Err(bad("z", z, "not finite"));
                }
                if z < previous_z {
                    return Err(HydrostaticsError::GirthNotMonotone {
                        hull: name(),
                        station: i,
                        x: st.x,
                        point: j,
                        z,
                        previous_z,
                    });
                }
                previous_z = z;
                if j > 0 {
                    let q = st.points[j - 1];
                    let (z0, z1) = (q[1] - draft, z - draft);
                    if z1 > z0 {
                        segments.push(Segment {
                            z0,
                            z1,
                            y0: q[0],
                            slope: (y - q[0]) / (z1 - z0),
                            area_below: 0.0,
                            moment_below: 0.0,
                        });
                    }
                }
            }
            // Cumulative exact area and moment at each segment's foot.
            let (mut area, mut moment) = (0.0, 0.0);
            for seg in segments.iter_mut() {
                seg.area_below = area;
                seg.moment_below = moment;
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
                area0: 0.0,
                moment0: 0.0,
                breadth0: 0.0,
                has_area: area > 0.0,
                index: i,
            };
            if z_keel < 0.0 {
                let (a, q, b) = table.evaluate(0.0f64.min(z_deck));
                table.area0 = a;
                table.moment0 = q;
                table.breadth0 = if z_deck >= 0.0 { b } else { 0.0 };
            }
            sections.push(table);
        }
        Ok(WettedSurface {
            sections,
            rho: hull.rho,
            g: hull.g,
            mass: hull.mass.mass,
            x_g: hull.mass.lcg - origin_x,
            z_g: hull.mass.vcg - hull.draft,
            origin_x,
            rule: options.rule,
        })
    }

    /// Hydrostatic force and moment on the hull, including the weight, for heave `heave` \[m, up\],
    /// pitch `pitch` \[rad, bow down\] and the incident wave `wave` at time `t` \[s\] (docs/theory.md §7.2–7.3).
    ///
    /// Allocation-free. Never returns NaN: sections with a non-finite immersion contribute nothing and
    /// are counted in [`HydrostaticForce::non_finite_sections`].
    pub fn restoring_force(
        &self,
        heave: f64,
        pitch: f64,
        wave: &dyn WaveField,
        t: f64,
        variant: PressureVariant,
    ) -> HydrostaticForce {
        let mut sum_f = 0.0;
        let mut sum_xf = 0.0;
        let mut sum_q = 0.0;
        let mut volume = 0.0;
        let mut emerged = 0u32;
        let mut deck = 0u32;
        let mut non_finite = 0u32;
        for s in &self.sections {
            let w = heave - s.x * pitch;
            let zeta = wave.elevation(s.x, t);
            let z_star = zeta - w;
            if !z_star.is_finite() {
                non_finite += 1;
                continue;
            }
            if z_star <= s.z_keel {
                if s.area0 > 0.0 {
                    emerged += 1;
                }
                continue;
            }
            let z = if z_star > s.z_deck {
                if s.has_area {
                    deck += 1;
                }
                s.z_deck
            } else {
                z_star
            };
            let (a, q, b) = s.evaluate(z);
            // Paper: f = a_s − ζ b_w with the lid at the (clamped) water level z + w.
            let f = match variant {
                PressureVariant::Paper => a - (z + w) * b,
                PressureVariant::Buoyancy => a,
            };
            sum_f += s.weight * f;
            sum_xf += s.weight * s.x * f;
            sum_q += s.weight * q;
            volume += s.weight * a;
        }
        let rg = self.rho * self.g;
        let mg = self.mass * self.g;
        let pitch_term = if pitch.is_finite() { pitch } else { 0.0 };
        HydrostaticForce {
            heave: rg * sum_f - mg,
            pitch: -rg * sum_xf - rg * pitch_term * sum_q + mg * (self.x_g + self.z_g * pitch_term),
            wetted_volume: volume,
            emerged_sections: emerged,
            deck_immersed_sections: deck,
            non_finite_sections: non_finite,
        }
    }

    /// As [`WettedSurface::restoring_force`], but a non-finite immersion anywhere is an error.
    ///
    /// # Errors
    /// [`HydrostaticsError::NonFiniteInput`] naming the first offending station, the motion, the
    /// elevation and the time.
    pub fn try_restoring_force(
        &self,
        heave: f64,
        pitch: f64,
        wave: &dyn WaveField,
        t: f64,
        variant: PressureVariant,
    ) -> Result<HydrostaticForce, HydrostaticsError> {
        let force = self.restoring_force(heave, pitch, wave, t, variant);
        if force.non_finite_sections > 0 {
            for s in &self.sections {
                let elevation = wave.elevation(s.x, t);
                if !(elevation - (heave - s.x * pitch)).is_finite() {
                    return Err(HydrostaticsError::NonFiniteInput {
                        station: s.index,
                        x: s.x,
                        heave,
                        pitch,
                        elevation,
                        time: t,
                    });
                }
            }
        }
        Ok(force)
    }

    /// Force and moment at rest in still water (`x = 0`, `ζ = 0`), weight included:
    /// `[ρg∇ − m g, −ρg∫x a_s dx + m g x_G]` \[N, N·m\]. Zero when `ρ∇ = m` and LCB = LCG (docs/theory.md V15).
    pub fn static_force(&self) -> [f64; 2] {
        let rg = self.rho * self.g;
        let mg = self.mass * self.g;
        let (mut v, mut xv) = (0.0, 0.0);
        for s in &self.sections {
            v += s.weight * s.area0;
            xv += s.weight * s.x * s.area0;
        }
        [rg * v - mg, -rg * xv + mg * self.x_g]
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
            let wb = s.weight * s.breadth0;
            awp += wb;
            mwp += wb * s.x;
            iwp += wb * s.x * s.x;
            q += s.weight * s.moment0;
        }
        let c33 = rg * awp;
        let c35 = -rg * mwp;
        let c55 = rg * iwp + rg * q - self.mass * self.g * self.z_g;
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
            v += s.weight * s.area0;
            awp += s.weight * s.breadth0;
            mwp += s.weight * s.breadth0 * s.x;
        }
        v - awp * heave + mwp * pitch
    }

    /// The long-wave ("hydrostatic") part of the linear Froude–Krylov excitation per unit wave
    /// amplitude, `[ρg ∫ b e^{ikx} dx, −ρg ∫ x b e^{ikx} dx]` \[N/m, N·m/m\], `b` the still-water
    /// waterline breadth, `x` from O, `k` the wave number \[rad/m\] of `ζ = Re[ζa e^{i(kx + ω_e t)}]`.
    /// This is what Variant B's buoyancy contains at first order; subtract it from the linear
    /// Froude–Krylov excitation when running [`PressureVariant::Buoyancy`] (docs/theory.md §7.3).
    pub fn long_wave_froude_krylov(&self, wavenumber: f64) -> [C64; 2] {
        let rg = self.rho * self.g;
        let mut heave = C64::new(0.0, 0.0);
        let mut pitch = C64::new(0.0, 0.0);
        for s in &self.sections {
            let e = C64::from_polar(1.0, wavenumber * s.x) * (s.weight * s.breadth0);
            heave += e;
            pitch -= e * s.x;
        }
        [heave * rg, pitch * rg]
    }

    /// The linear wave excitation \[N, N·m per unit wave amplitude\] to use with `variant` for a wave
    /// component of wave number `wavenumber` \[rad/m\]: unchanged for [`PressureVariant::Paper`]; for
    /// [`PressureVariant::Buoyancy`] reduced by [`WettedSurface::long_wave_froude_krylov`] (the
    /// dynamic, Smith-type remainder of Froude–Krylov plus the unchanged diffraction, docs/theory.md §7.3).
    /// For an irregular sea apply it per component.
    pub fn excitation_for(
        &self,
        variant: PressureVariant,
        excitation: [C64; 2],
        wavenumber: f64,
    ) -> [C64; 2] {
        match variant {
            PressureVariant::Paper => excitation,
            PressureVariant::Buoyancy => {
                let lw = self.long_wave_froude_krylov(wavenumber);
                [excitation[0] - lw[0], excitation[1] - lw[1]]
            }
        }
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
        self.sections.iter().map(|s| s.weight * s.area0).sum()
    }

    /// Still-water waterplane area `∫ b dx` \[m²\].
    pub fn waterplane_area(&self) -> f64 {
        self.sections.iter().map(|s| s.weight * s.breadth0).sum()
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
        (self.x_g, self.z_g)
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
