//! Salvesen–Tuck–Faltinsen strip theory with forward speed: heave/pitch coefficients (docs/theory.md §3).
//!
//! The hull is cut into its stations. Every station with an immersed part at the design draft gets
//! one 2-D Frank close-fit solver ([`SectionSolver`]) built once, in [`StripModel::new`] (stations
//! with identical wetted contours, a parallel middle body, share one solver and one frequency
//! table). At each
//! encounter frequency every section is solved exactly once and the sectional added mass `a33` and
//! damping `b33` are integrated over the length (composite Simpson rule on the, possibly uneven,
//! station spacing, the same rule as the hull's hydrostatics) into the zero-speed moments
//! `A^(m) = ∫ x^m a33 dx`, `B^(m) = ∫ x^m b33 dx` (m = 0, 1, 2), with `x` measured from the
//! reference origin O on the still waterline above the LCG (`x = x_station − LCG`).
//!
//! The speed-dependent ship coefficients follow the STF table (docs/theory.md §3), `ω` = encounter
//! frequency ω_e, `U` = forward speed:
//!
//! | | added mass | damping |
//! |---|---|---|
//! | 33 | `A^(0)` | `B^(0)` |
//! | 35 | `−A^(1) − U/ω²·B^(0)` | `−B^(1) + U·A^(0)` |
//! | 53 | `−A^(1) + U/ω²·B^(0)` | `−B^(1) − U·A^(0)` |
//! | 55 | `A^(2) + U²/ω²·A^(0)` | `B^(2) + U²/ω²·B^(0)` |
//!
//! The transom (end) terms of the aftmost station `x_A` are added when
//! [`StripOptions::end_terms`] is set (off by default; docs/theory.md §3 second table).
//!
//! Matrix index order everywhere: 0 = heave (mode 3, m, positive up), 1 = pitch (mode 5, rad,
//! positive **bow down**). `A[(0, 1)]` is `A35` (heave force per pitch acceleration).

use crate::hull::{simpson_weights, Hull};
use crate::section::{
    FrequencyBand, FrequencyTable, SectionError, SectionSolver, SolverOptions, DEFAULT_TOLERANCE,
};
use crate::C64;
use nalgebra::Matrix2;
use rayon::prelude::*;
use std::sync::{Arc, OnceLock};
use thiserror::Error;

mod station_tables;
use station_tables::{check_tables_fit, largest_first, share_identical_sections, table_cost_rank};

/// Errors of the strip-theory stage. Every variant names the offending quantity and value.
#[derive(Debug, Clone, Error)]
pub enum StripError {
    /// A hull property needed by strip theory is missing, non-finite or out of range.
    #[error("hull `{hull}`: invalid {field} = {value}")]
    InvalidHull {
        /// Hull name.
        hull: String,
        /// Field name (e.g. `mass.kyy`).
        field: &'static str,
        /// The offending value.
        value: f64,
    },
    /// The hull has fewer than two stations or no station is immersed at the design draft.
    #[error("hull `{hull}`: {message}")]
    NoWettedHull {
        /// Hull name.
        hull: String,
        /// What is missing.
        message: String,
    },
    /// The 2-D section solver failed on one station.
    #[error("station {station} (x = {x} m from midship): {source}")]
    Section {
        /// Station index in the hull file (0 = aftmost).
        station: usize,
        /// Station x [m from midship].
        x: f64,
        /// The solver's error.
        #[source]
        source: SectionError,
    },
    /// A frequency argument is not finite and positive, or a list is not strictly ascending.
    #[error("{name}[{index}] = {value} rad/s: {reason}")]
    InvalidFrequency {
        /// Argument name (`omega`, `omega0`, `omega_e`).
        name: &'static str,
        /// Index in the argument list.
        index: usize,
        /// The offending value [rad/s].
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// The forward speed is not finite or negative (head waves need U ≥ 0).
    #[error("speed = {value} m/s: must be finite and >= 0")]
    InvalidSpeed {
        /// The offending value [m/s].
        value: f64,
    },
    /// A computed quantity came out non-finite (never propagated silently).
    #[error("non-finite {quantity} at omega = {omega} rad/s: {value}")]
    NonFinite {
        /// What was computed.
        quantity: &'static str,
        /// Frequency at which it happened [rad/s].
        omega: f64,
        /// The value (NaN or ±inf).
        value: f64,
    },
    /// The 2×2 equations of motion are singular at this frequency.
    #[error("singular equations of motion at omega0 = {omega0} rad/s (|det| = {determinant})")]
    SingularEquations {
        /// Wave frequency [rad/s].
        omega0: f64,
        /// Modulus of the determinant of the complex 2×2 system.
        determinant: f64,
    },
}

/// Zero-speed sectional-coefficient moments over the hull, the plain data type that crosses into
/// the time domain (docs/theory.md §3, §6.2). All moments are taken about the reference origin O
/// (above the LCG): `A^(m)(ω) = ∫ x^m a33(x; ω) dx`, `B^(m)(ω) = ∫ x^m b33(x; ω) dx`, m = 0, 1, 2.
///
/// Units: `A^(m)` in kg·m^m, `B^(m)` in kg·m^m/s, ω in rad/s (encounter frequency).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RadiationMoments {
    /// Frequencies [rad/s], strictly ascending, > 0.
    pub omega: Vec<f64>,
    /// `[A^(0), A^(1), A^(2)]` at each frequency.
    pub added_mass: Vec<[f64; 3]>,
    /// `[B^(0), B^(1), B^(2)]` at each frequency.
    pub damping: Vec<[f64; 3]>,
    /// `[A^(0)_∞, A^(1)_∞, A^(2)_∞]`, from a33∞ (φ = 0 on the free surface).
    pub added_mass_inf: [f64; 3],
}

/// Options of the strip-theory model.
#[derive(Debug, Clone, Default)]
pub struct StripOptions {
    /// Add the STF transom (end) terms of the aftmost station to the coefficients and to the
    /// diffraction excitation (docs/theory.md §3, §4.2). Default `false`.
    pub end_terms: bool,
    /// Options of the 2-D close-fit solver used for every section.
    pub solver: SolverOptions,
    /// Solve every section at every requested frequency instead of interpolating its
    /// [`FrequencyTable`] (default `false`: each section is tabulated once, on first use, over all
    /// frequencies with error control, and every speed, wavelength and frequency grid is
    /// interpolated from it). For checking the interpolation; much slower for many frequencies.
    pub direct_solves: bool,
    /// Encounter-frequency band [rad/s] of a frequency-domain run that knows its frequencies in
    /// advance: the tables are then band-limited ([`FrequencyTable::build_band_limited`]), far
    /// cheaper than the full range, and every section is solved directly at a frequency outside
    /// the band (never extrapolated). Default `None`: full-range tables, `ξ` from
    /// [`MIN_XI`](crate::section::MIN_XI) to `ω = ∞`, as the time domain (kernels, simulations)
    /// needs (a band-limited model there would solve every kernel frequency outside the band
    /// directly: correct, but slow). Part of the model cache key.
    pub band: Option<FrequencyBand>,
}

/// Highest `ξ = K b/2` that the top of a frequency-domain run's band may reach on the hull's
/// widest section for [`StripOptions::band_for`] to band-limit the tables. Measured on the
/// S-175 (one thread): the run (ω_e ≤ 2.38 rad/s, ξ = 7.3) builds band tables in 0.39 s
/// against 1.26 s for the full range; the peer case at 0 kn (ω_e ≤ 3.2 rad/s, ξ ≈ 13) in 0.7 s
/// against 1.3 s, so that a sequence of runs at several speeds sharing one cache paid the band
/// entry and then the full one (2.0 s against 1.3 s for the full entry alone).
pub const BAND_TOP_XI: f64 = 10.0;

impl StripOptions {
    /// The band for a frequency-domain run of `hull` that asks for exactly the encounter
    /// frequencies `omega_e` [rad/s]: [`FrequencyBand::covering`] them (its ends rounded
    /// outwards to the grid `2^{j/4}` rad/s, so that nearby runs share tables and cache
    /// entries), or `None` (full-range tables) when that band's top reaches `ξ = K b/2` above
    /// [`BAND_TOP_XI`] on the hull's widest section at the design draft (which also keeps it off
    /// the asymptotic branch, [`FrequencyBand::reaches_asymptotic_branch`]): the band-limited tables would then
    /// save little (the high-frequency solves, on refined meshes, cost most of a full table),
    /// while the full-range tables are shared, through the model cache, with every run of the
    /// hull (other speeds and wavelengths, the time domain).
    ///
    /// # Errors
    /// [`StripError::InvalidFrequency`] for an empty list or a frequency that is NaN or ≤ 0.
    pub fn band_for(hull: &Hull, omega_e: &[f64]) -> Result<Option<FrequencyBand>, StripError> {
        let band = FrequencyBand::covering(omega_e).map_err(|_| {
            let (index, value) = omega_e
                .iter()
                .copied()
                .enumerate()
                .find(|&(_, w)| w.is_nan() || w <= 0.0)
                .unwrap_or((0, f64::NAN));
            StripError::InvalidFrequency {
                name: "omega_e",
                index,
                value,
                reason: "band of an empty list or of a frequency <= 0",
            }
        })?;
        let widest = hull
            .stations
            .iter()
            .filter_map(|s| s.wetted_contour(hull.draft).last().map(|p| p[0]))
            .fold(0.0, f64::max);
        // ξ ≤ BAND_TOP_XI keeps the band's top, and a factor 1.5 above it, below
        // MAX_XI, so such a band never reaches the asymptotic branch on any section.
        let top_xi = band.hi() * band.hi() * widest / hull.g;
        Ok((top_xi <= BAND_TOP_XI).then_some(band))
    }
}

/// One strip: a station of the hull at the design draft.
#[derive(Debug)]
pub(crate) struct Strip {
    /// Index of the station in the hull file.
    pub(crate) index: usize,
    /// Station x relative to O \[m\] (positive forward).
    pub(crate) x: f64,
    /// Integration weight of this station over x \[m\] (Simpson on uneven spacing).
    pub(crate) weight: f64,
    /// Wetted half contour `[y, z]`, z ≤ 0 from the waterline, keel → waterline.
    pub(crate) contour: Vec<[f64; 2]>,
    /// Waterline beam (full) \[m\]; 0 for a dry station.
    pub(crate) beam: f64,
    /// Immersed area (full section) [m²].
    pub(crate) area: f64,
    /// First moment of the immersed area about the waterline, ∫ z dA [m³] (negative).
    pub(crate) area_moment_z: f64,
    /// The 2-D solver; `None` for a dry station (zero coefficients). Stations with the same
    /// wetted contour (a parallel middle body) share one solver, hence its meshes.
    pub(crate) solver: Option<Arc<SectionSolver>>,
    /// Index of the first strip with this strip's contour (bit for bit): the strip whose
    /// frequency table this one copies. Its own index when no earlier strip has the contour.
    pub(crate) twin: usize,
}

/// Sectional coefficients of all strips at one encounter frequency (interpolated from the
/// strips' frequency tables, or one solve per section).
pub(crate) struct SectionSweep {
    /// Encounter frequency [rad/s].
    pub(crate) omega_e: f64,
    /// `a33` per strip [kg/m] (0 for dry strips).
    pub(crate) a33: Vec<f64>,
    /// `b33` per strip [kg/(m·s)].
    pub(crate) b33: Vec<f64>,
    /// Diffraction integral `∮ψ3(ω_e) n3 e^{kz} ds` per strip [m²] at the wave number asked
    /// for (0 for dry strips, and when no wave number was given).
    pub(crate) diffraction: Vec<C64>,
}

/// Salvesen–Tuck–Faltinsen strip-theory model of one hull at its design draft (even keel).
///
/// Reference origin O: on the still waterline, directly above the LCG; `origin_x()` is its x from
/// midship. Pitch is positive bow down; a hull point at `x` (from O) moves vertically by
/// `x3 − x·x5`.
#[derive(Debug)]
pub struct StripModel {
    hull: Hull,
    end_terms: bool,
    origin_x: f64,
    strips: Vec<Strip>,
    mass: Matrix2<f64>,
    restoring: Matrix2<f64>,
    volume: f64,
    added_mass_inf: [f64; 3],
    direct_solves: bool,
    /// Band of the tables (`None`: full range), from [`StripOptions::band`].
    band: Option<FrequencyBand>,
    /// Per strip, its frequency table (`None` for dry strips), built on first use.
    tables: OnceLock<Result<Vec<Option<FrequencyTable>>, StripError>>,
}

/// Integration weights over the (possibly uneven, ascending) station abscissae `x`: those of the
/// hull module's composite Simpson rule ([`simpson_weights`], the rule of [`Hull::hydrostatics`]),
/// so that the strip integrals and the hydrostatics agree to round-off.
pub(crate) fn integration_weights(x: &[f64]) -> Vec<f64> {
    simpson_weights(x)
}

/// Trapezoidal integration weights over (possibly uneven) abscissae `x` (ascending).
#[cfg(test)]
pub(crate) fn trapezoid_weights(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut w = vec![0.0; n];
    for i in 1..n {
        let h = x[i] - x[i - 1];
        w[i - 1] += 0.5 * h;
        w[i] += 0.5 * h;
    }
    w
}

fn contour_properties(contour: &[[f64; 2]]) -> (f64, f64, f64) {
    // Full-section beam, area and ∫ z dA from the half contour (keel → waterline), closed by the
    // centreline and the waterline: area = 2 ∫ y dz along the contour (z rising), moment likewise.
    let mut area = 0.0;
    let mut moment = 0.0;
    for s in contour.windows(2) {
        let ([y0, z0], [y1, z1]) = (s[0], s[1]);
        let dz = z1 - z0;
        // ∫ y dz and ∫ y z dz over the straight segment (y, z linear in the parameter).
        area += 0.5 * (y0 + y1) * dz;
        moment += dz * (y0 * (2.0 * z0 + z1) + y1 * (z0 + 2.0 * z1)) / 6.0;
    }
    let beam = contour.last().map_or(0.0, |p| 2.0 * p[0]);
    (beam, 2.0 * area, 2.0 * moment)
}

impl StripModel {
    /// Build the strip model: one [`SectionSolver`] per immersed station at the design draft
    /// (`Station::wetted_contour(hull.draft)`), station x taken relative to O (`x − mass.lcg`);
    /// dry stations contribute zero. The mass matrix is about O with `x_G = 0`; the restoring
    /// matrix is that of [`Hull::hydrostatics`] (docs/theory.md §3).
    ///
    /// # Errors
    /// [`StripError::InvalidHull`] for non-positive or non-finite mass, radius of gyration, draft,
    /// density or g; [`StripError::NoWettedHull`] for fewer than two stations or no immersed
    /// station; [`StripError::Section`] when a section solver cannot be built.
    pub fn new(hull: &Hull, options: &StripOptions) -> Result<StripModel, StripError> {
        Self::assemble(hull, options, None)
    }

    /// [`StripModel::new`], with the frequency tables given when `tables` is `Some` (then checked
    /// against the stations, and `a33∞` taken from their `ω = ∞` nodes, so nothing is meshed).
    fn assemble(
        hull: &Hull,
        options: &StripOptions,
        tables: Option<Vec<Option<FrequencyTable>>>,
    ) -> Result<StripModel, StripError> {
        let bad = |field: &'static str, value: f64| StripError::InvalidHull {
            hull: hull.name.clone(),
            field,
            value,
        };
        for (field, value) in [
            ("mass.mass", hull.mass.mass),
            ("mass.kyy", hull.mass.kyy),
            ("draft", hull.draft),
            ("rho", hull.rho),
            ("g", hull.g),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(bad(field, value));
            }
        }
        for (field, value) in [("mass.lcg", hull.mass.lcg), ("mass.vcg", hull.mass.vcg)] {
            if !value.is_finite() {
                return Err(bad(field, value));
            }
        }
        if hull.stations.len() < 2 {
            return Err(StripError::NoWettedHull {
                hull: hull.name.clone(),
                message: format!(
                    "{} station(s); strip theory needs at least 2",
                    hull.stations.len()
                ),
            });
        }
        let origin_x = hull.mass.lcg;
        let xs: Vec<f64> = hull.stations.iter().map(|s| s.x - origin_x).collect();
        let weights = integration_weights(&xs);
        let strips: Vec<Strip> = hull
            .stations
            .par_iter()
            .enumerate()
            .map(|(index, station)| {
                let contour = station.wetted_contour(hull.draft);
                let (beam, area, area_moment_z) = contour_properties(&contour);
                let solver = if contour.len() >= 2 && area > 0.0 {
                    Some(Arc::new(
                        SectionSolver::new(&contour, &options.solver).map_err(|source| {
                            StripError::Section {
                                station: index,
                                x: station.x,
                                source,
                            }
                        })?,
                    ))
                } else {
                    None
                };
                Ok(Strip {
                    index,
                    x: xs[index],
                    weight: weights[index],
                    contour,
                    beam,
                    area,
                    area_moment_z,
                    solver,
                    twin: index,
                })
            })
            .collect::<Result<_, StripError>>()?;
        let mut strips = strips;
        share_identical_sections(&mut strips);
        if strips.iter().all(|s| s.solver.is_none()) {
            return Err(StripError::NoWettedHull {
                hull: hull.name.clone(),
                message: format!(
                    "no station is immersed at the design draft {} m",
                    hull.draft
                ),
            });
        }
        if let Some(t) = &tables {
            check_tables_fit(hull, &strips, t, options.band)?;
        }
        let rho = hull.rho;
        // Per-strip a33∞ in parallel: without cached tables each first call meshes its section
        // (re-panelling, the base meshes and the ω = ∞ solve), the only section work before the
        // tables are built. Summed below in station order (deterministic).
        let strip_inf: Vec<Option<f64>> = strips
            .par_iter()
            .enumerate()
            .map(|(i, s)| {
                s.solver.as_ref().map(|solver| match &tables {
                    // The table's ω = ∞ node holds this same a33∞ (no meshing needed).
                    Some(t) => t[i].as_ref().map_or(0.0, FrequencyTable::added_mass_inf),
                    None => solver.added_mass_inf(rho),
                })
            })
            .collect();
        let mut added_mass_inf = [0.0; 3];
        for (s, a) in strips.iter().zip(strip_inf) {
            if let Some(a) = a {
                if !a.is_finite() {
                    return Err(StripError::NonFinite {
                        quantity: "a33_inf",
                        omega: f64::INFINITY,
                        value: a,
                    });
                }
                added_mass_inf[0] += s.weight * a;
                added_mass_inf[1] += s.weight * s.x * a;
                added_mass_inf[2] += s.weight * s.x * s.x * a;
            }
        }
        let m = hull.mass.mass;
        let kyy = hull.mass.kyy;
        let mass = Matrix2::new(m, 0.0, 0.0, m * kyy * kyy);
        let hs = hull.hydrostatics();
        let restoring = Matrix2::new(hs.c33, hs.c35, hs.c35, hs.c55);
        for (field, value) in [
            ("hydrostatics.c33", hs.c33),
            ("hydrostatics.c35", hs.c35),
            ("hydrostatics.c55", hs.c55),
        ] {
            if !value.is_finite() {
                return Err(bad(field, value));
            }
        }
        Ok(StripModel {
            hull: hull.clone(),
            end_terms: options.end_terms,
            origin_x,
            strips,
            mass,
            restoring,
            volume: hs.volume,
            added_mass_inf,
            direct_solves: options.direct_solves,
            band: options.band,
            tables: match tables {
                Some(t) => OnceLock::from(Ok(t)),
                None => OnceLock::new(),
            },
        })
    }

    /// The hull this model was built from.
    pub fn hull(&self) -> &Hull {
        &self.hull
    }

    /// x of the reference origin O from midship [m, positive forward] (= LCG).
    pub fn origin_x(&self) -> f64 {
        self.origin_x
    }

    /// Whether the transom (end) terms are included.
    pub fn end_terms(&self) -> bool {
        self.end_terms
    }

    /// Number of strips (stations, dry ones included).
    pub fn station_count(&self) -> usize {
        self.strips.len()
    }

    /// Station positions relative to O \[m\] and their integration weights \[m\].
    pub fn station_positions(&self) -> Vec<(f64, f64)> {
        self.strips.iter().map(|s| (s.x, s.weight)).collect()
    }

    /// Mass matrix about O [kg, kg·m²]: `diag(m, m·kyy²)` since `x_G = 0` with O above the LCG
    /// (docs/theory.md §5).
    pub fn mass_matrix(&self) -> Matrix2<f64> {
        self.mass
    }

    /// Linear restoring matrix about O, `[[C33, C35], [C53, C55]]` [N/m, N, N, N·m/rad], taken from
    /// [`Hull::hydrostatics`]: `C33 = ρgA_wp`, `C35 = C53 = −ρgM_wp`,
    /// `C55 = ρgI_wp + ρg∇(z_B − z_G)` (docs/theory.md §3).
    pub fn restoring(&self) -> Matrix2<f64> {
        self.restoring
    }

    /// The same restoring matrix integrated from this model's own strips (waterline beams and
    /// immersed-area moments of the wetted contours, same Simpson weights): a consistency check of
    /// [`StripModel::restoring`]. `z_B` is from the strip areas, `z_G = KG − T`.
    pub fn restoring_from_strips(&self) -> Matrix2<f64> {
        let rho_g = self.hull.rho * self.hull.g;
        let (mut awp, mut mwp, mut iwp, mut vol, mut vz) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for s in &self.strips {
            awp += s.weight * s.beam;
            mwp += s.weight * s.x * s.beam;
            iwp += s.weight * s.x * s.x * s.beam;
            vol += s.weight * s.area;
            vz += s.weight * s.area_moment_z;
        }
        let z_b = if vol > 0.0 { vz / vol } else { 0.0 };
        let z_g = self.hull.mass.vcg - self.hull.draft;
        Matrix2::new(
            rho_g * awp,
            -rho_g * mwp,
            -rho_g * mwp,
            rho_g * iwp + rho_g * vol * (z_b - z_g),
        )
    }

    /// Displaced volume ∇ at the design draft from [`Hull::hydrostatics`], in m³.
    pub fn volume(&self) -> f64 {
        self.volume
    }

    /// Infinite-frequency moments `[A^(0)_∞, A^(1)_∞, A^(2)_∞]` about O [kg·m^m].
    pub fn added_mass_inf_moments(&self) -> [f64; 3] {
        self.added_mass_inf
    }

    pub(crate) fn strips(&self) -> &[Strip] {
        &self.strips
    }

    /// The strips' frequency tables (`None` for dry strips), built on first use: every section
    /// in parallel on the rayon pool, so call this before entering a parallel loop. Full-range
    /// tables, or band-limited ones when [`StripOptions::band`] is set.
    ///
    /// # Errors
    /// A section solve failure while tabulating.
    pub fn frequency_tables(&self) -> Result<&[Option<FrequencyTable>], StripError> {
        let built = self.tables.get_or_init(|| {
            let (rho, g) = (self.hull.rho, self.hull.g);
            // One table per distinct wetted section (twins copy it), the costliest first.
            let mut jobs: Vec<&Strip> = self
                .strips
                .iter()
                .filter(|s| s.twin == s.index && s.solver.is_some())
                .collect();
            jobs.sort_by(|a, b| table_cost_rank(b).total_cmp(&table_cost_rank(a)));
            let built = largest_first(&jobs, |s| {
                let solver = s.solver.as_deref().expect("jobs have a solver");
                match &self.band {
                    None => FrequencyTable::build(solver, &s.contour, rho, g, DEFAULT_TOLERANCE),
                    Some(band) => FrequencyTable::build_band_limited(
                        solver,
                        &s.contour,
                        rho,
                        g,
                        DEFAULT_TOLERANCE,
                        band,
                    ),
                }
                .map_err(|source| StripError::Section {
                    station: s.index,
                    x: s.x + self.origin_x,
                    source,
                })
            });
            let mut by_strip: Vec<Option<FrequencyTable>> = vec![None; self.strips.len()];
            for (s, t) in jobs.iter().zip(built) {
                by_strip[s.index] = t?;
            }
            for s in &self.strips {
                if s.twin != s.index {
                    by_strip[s.index] = by_strip[s.twin].clone();
                }
            }
            Ok(by_strip)
        });
        match built {
            Ok(t) => Ok(t),
            Err(e) => Err(e.clone()),
        }
    }

    /// [`StripModel::new`] with the frequency tables given (e.g. read back from a cache, as
    /// produced by [`StripModel::frequency_tables`] for the same hull and options): nothing is
    /// solved until a frequency below a table's range is asked for.
    ///
    /// # Errors
    /// Those of [`StripModel::new`], and [`StripError::NoWettedHull`] when the tables do not
    /// fit the hull's stations (count, dry stations, or a waterline beam differing from the
    /// table's) or the options' band ([`StripOptions::band`]: a band-limited table never serves
    /// a full-range model, nor a full-range table a band-limited one).
    pub fn with_frequency_tables(
        hull: &Hull,
        options: &StripOptions,
        tables: Vec<Option<FrequencyTable>>,
    ) -> Result<StripModel, StripError> {
        Self::assemble(hull, options, Some(tables))
    }

    /// Make sure the tables exist before a parallel loop over frequencies (no-op with
    /// `direct_solves`).
    pub(crate) fn prepare_tables(&self) -> Result<(), StripError> {
        if !self.direct_solves {
            self.frequency_tables()?;
        }
        Ok(())
    }

    /// Sectional coefficients of every strip at `omega_e`, and the diffraction integrals for wave
    /// number `k` when given: interpolated from the frequency tables (solved directly with
    /// `direct_solves`, below a table's lowest frequency, or outside the band of band-limited
    /// tables). `parallel` spreads the sections over
    /// the rayon pool (used when a single frequency is asked for).
    pub(crate) fn solve_sections(
        &self,
        omega_e: f64,
        k: Option<f64>,
        parallel: bool,
    ) -> Result<SectionSweep, StripError> {
        let rho = self.hull.rho;
        let g = self.hull.g;
        let tables = if self.direct_solves {
            None
        } else {
            Some(self.frequency_tables()?)
        };
        let solve_one = |(i, s): (usize, &Strip)| -> Result<(f64, f64, C64), StripError> {
            let Some(solver) = &s.solver else {
                return Ok((0.0, 0.0, C64::new(0.0, 0.0)));
            };
            let table = tables.and_then(|t| t[i].as_ref());
            let tabulated = table.and_then(|t| {
                let (a, b) = t.interpolate(omega_e)?;
                let d = match k {
                    Some(k) => t.diffraction_integral(omega_e, k)?,
                    None => C64::new(0.0, 0.0),
                };
                Some((a, b, d))
            });
            let (a, b, d) = match tabulated {
                Some(v) => v,
                None => {
                    let sol =
                        solver
                            .solve(omega_e, rho, g)
                            .map_err(|source| StripError::Section {
                                station: s.index,
                                x: s.x + self.origin_x,
                                source,
                            })?;
                    let d = match k {
                        Some(k) => {
                            sol.contour_integral(|_y, z, _ny, nz| C64::new(nz * (k * z).exp(), 0.0))
                        }
                        None => C64::new(0.0, 0.0),
                    };
                    (sol.added_mass, sol.damping, d)
                }
            };
            for (quantity, value) in [("a33", a), ("b33", b), ("diffraction integral", d.norm())] {
                if !value.is_finite() {
                    return Err(StripError::NonFinite {
                        quantity,
                        omega: omega_e,
                        value,
                    });
                }
            }
            Ok((a, b, d))
        };
        let per_strip: Vec<(f64, f64, C64)> = if parallel {
            self.strips
                .par_iter()
                .enumerate()
                .map(solve_one)
                .collect::<Result<_, _>>()?
        } else {
            self.strips
                .iter()
                .enumerate()
                .map(solve_one)
                .collect::<Result<_, _>>()?
        };
        Ok(SectionSweep {
            omega_e,
            a33: per_strip.iter().map(|v| v.0).collect(),
            b33: per_strip.iter().map(|v| v.1).collect(),
            diffraction: per_strip.iter().map(|v| v.2).collect(),
        })
    }

    /// Zero-speed moments `[A^(0), A^(1), A^(2)]`, `[B^(0), B^(1), B^(2)]` of a sweep about O.
    pub(crate) fn moments(&self, sweep: &SectionSweep) -> ([f64; 3], [f64; 3]) {
        let mut a = [0.0; 3];
        let mut b = [0.0; 3];
        for (i, s) in self.strips.iter().enumerate() {
            let (wa, wb) = (s.weight * sweep.a33[i], s.weight * sweep.b33[i]);
            a[0] += wa;
            a[1] += wa * s.x;
            a[2] += wa * s.x * s.x;
            b[0] += wb;
            b[1] += wb * s.x;
            b[2] += wb * s.x * s.x;
        }
        (a, b)
    }

    /// STF added-mass and damping matrices from the moments of a sweep (docs/theory.md §3), with the end
    /// terms of the aftmost strip when enabled.
    pub(crate) fn stf_matrices(
        &self,
        sweep: &SectionSweep,
        speed: f64,
    ) -> (Matrix2<f64>, Matrix2<f64>) {
        let (a, b) = self.moments(sweep);
        let w = sweep.omega_e;
        let u = speed;
        let uw2 = u / (w * w);
        let mut am = Matrix2::new(
            a[0],
            -a[1] - uw2 * b[0],
            -a[1] + uw2 * b[0],
            a[2] + u * uw2 * a[0],
        );
        let mut bm = Matrix2::new(
            b[0],
            -b[1] + u * a[0],
            -b[1] - u * a[0],
            b[2] + u * uw2 * b[0],
        );
        if self.end_terms {
            let xa = self.strips[0].x;
            let (aa, ba) = (sweep.a33[0], sweep.b33[0]);
            am[(0, 0)] += -uw2 * ba;
            am[(0, 1)] += uw2 * xa * ba - u * uw2 * aa;
            am[(1, 0)] += uw2 * xa * ba;
            am[(1, 1)] += -uw2 * xa * xa * ba + u * uw2 * xa * aa;
            bm[(0, 0)] += u * aa;
            bm[(0, 1)] += -u * xa * aa - u * uw2 * ba;
            bm[(1, 0)] += -u * xa * aa;
            bm[(1, 1)] += u * xa * xa * aa + u * uw2 * xa * ba;
        }
        (am, bm)
    }

    /// STF added mass `A` [kg, kg·m, kg·m²] and damping `B` [kg/s, kg·m/s, kg·m²/s] at encounter
    /// frequency `omega_e` [rad/s] and forward speed `speed` [m/s] (docs/theory.md §3); sections solved in
    /// parallel. Index 0 = heave, 1 = pitch (bow down).
    ///
    /// # Errors
    /// [`StripError::InvalidFrequency`], [`StripError::InvalidSpeed`], or a section failure.
    pub fn coefficients(
        &self,
        omega_e: f64,
        speed: f64,
    ) -> Result<(Matrix2<f64>, Matrix2<f64>), StripError> {
        check_frequency("omega_e", 0, omega_e)?;
        check_speed(speed)?;
        self.prepare_tables()?;
        let sweep = self.solve_sections(omega_e, None, true)?;
        Ok(self.stf_matrices(&sweep, speed))
    }

    /// Zero-speed moments about O at the (encounter) frequencies `omegas` [rad/s, strictly
    /// ascending, finite, > 0], plus the infinite-frequency moments. Frequencies are spread over
    /// the rayon pool; each section is solved once per frequency.
    ///
    /// # Errors
    /// [`StripError::InvalidFrequency`] for an empty, unordered or non-positive list, or a
    /// section failure.
    pub fn radiation_moments(&self, omegas: &[f64]) -> Result<RadiationMoments, StripError> {
        if omegas.is_empty() {
            return Err(StripError::InvalidFrequency {
                name: "omega",
                index: 0,
                value: f64::NAN,
                reason: "empty frequency list",
            });
        }
        for (i, &w) in omegas.iter().enumerate() {
            check_frequency("omega", i, w)?;
            if i > 0 && w <= omegas[i - 1] {
                return Err(StripError::InvalidFrequency {
                    name: "omega",
                    index: i,
                    value: w,
                    reason: "frequencies must be strictly ascending",
                });
            }
        }
        self.prepare_tables()?;
        let per_frequency: Vec<([f64; 3], [f64; 3])> = omegas
            .par_iter()
            .map(|&w| {
                let sweep = self.solve_sections(w, None, false)?;
                Ok(self.moments(&sweep))
            })
            .collect::<Result<_, StripError>>()?;
        let (added_mass, damping) = per_frequency.into_iter().unzip();
        Ok(RadiationMoments {
            omega: omegas.to_vec(),
            added_mass,
            damping,
            added_mass_inf: self.added_mass_inf,
        })
    }
}

pub(crate) fn check_frequency(
    name: &'static str,
    index: usize,
    value: f64,
) -> Result<(), StripError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(StripError::InvalidFrequency {
            name,
            index,
            value,
            reason: "must be finite and > 0",
        })
    }
}

pub(crate) fn check_speed(value: f64) -> Result<(), StripError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(StripError::InvalidSpeed { value })
    }
}

#[cfg(test)]
#[path = "strip_tests.rs"]
mod tests;
