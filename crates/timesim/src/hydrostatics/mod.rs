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
//! Forces (docs/theory.md §7.2–7.4), with `ρ` and `g` of the hull and `m` its mass, per unit length `ρg f`:
//! * [`PressureVariant::FroudeKrylov`] (Variant F, default): the whole linear incident pressure
//!   with Wheeler stretching, `p = ρg[Σ_n ζ_n e^{k_n(z_e − ζ)} − z_e]`, over the wetted hull up to
//!   the wave profile (where it vanishes), `f = a_s − Σ_n k_n ζ_n E_{k_n}(z*)` with
//!   `E_k(z*) = ∫_keel^{z_c} e^{k(z − z*)} B dz` (module `incident`); the excitation is the linear
//!   diffraction only ([`WettedSurface::excitation_for`]). For a sum of components
//!   ([`crate::wave::WaveField::harmonic`]) each acts with its own decay.
//! * [`PressureVariant::Buoyancy`] (Variant B): buoyancy of the volume under the profile,
//!   `f = a_s` (no lid term). The linear Froude–Krylov excitation must then be reduced by
//!   [`WettedSurface::long_wave_froude_krylov`], otherwise the long-wave part is counted twice.
//! * [`PressureVariant::Paper`] (Variant P, the literal reading of the paper's eqs. P12–P13):
//!   hydrostatic pressure `−ρ g z_e` over the wetted hull up to the wave profile, closed by the
//!   lid; `f = a_s − ζ b_w`, with the full linear excitation. It leaves `−ρgζ` on the hull at the
//!   waterline where the true pressure is zero (docs/theory.md §7.3), so it is not the default.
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
//! round-off), and a call allocates nothing. Variant F's integrals are tabulated once per run
//! ([`IncidentPressureTables`]): per wave component, station and segment foot the scaled integral
//! from the keel, completed in closed form inside the segment; for a single regular wave also
//! `E_k` itself on a uniform grid inside each segment with cubic Hermite interpolation (values and
//! the analytic slope `dE_k/dz* = B − k E_k`), the cells sized from a bound of the interpolation
//! error ([`HERMITE_TOLERANCE`] of the section area), so a lookup needs no `exp` or series; for
//! a sea of several components one grid per station shared by each band of components, storing
//! `E_n` at the cell feet over the components (struct of arrays) and completing it by its exact
//! Taylor series `E + E'd + E''d² ψ(kd)` (derivatives from `E' = B − kE`, universal `ψ`
//! coefficients, the same error bound), so the step loop finds the cell once per station and
//! sums all components in one vectorised loop. The exact closed form remains the reference
//! ([`WettedSurface::restoring_force`]).
//!
//! # Clipping
//! * `z*` at or below the keel (emergence): the section contributes nothing (`a_s = q_s = b_w = 0`);
//!   counted in [`HydrostaticForce::emerged_sections`] if the section is wet at rest.
//! * `z*` above the deck: the immersion is clamped to the deck (no green water); counted in
//!   [`HydrostaticForce::deck_immersed_sections`]. In the Paper variant the lid then lies at the
//!   deck edge (earth height `z_deck + w`), i.e. the pressure acts on the hull only and water over
//!   the deck presses on nothing; in the Buoyancy variant the buoyancy saturates at the deck; in
//!   Variant F the deck is wetted by the incident pressure: the integrals stop at the deck but the
//!   decay keeps the unclamped `z*` (docs/theory.md §7.4). An emerged section carries no force in any
//!   variant (in F it then also loses its share of the linear Froude–Krylov force).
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

use thiserror::Error;

mod forces;
mod incident;
mod phases;
mod sea;
mod single;
mod tables;

pub use forces::{Lookup, Pose};
pub use incident::{IncidentPressureTables, HERMITE_TOLERANCE};
pub use phases::StationPhases;
pub use tables::{WettedSurface, WettedSurfaceOptions};

/// Errors of building or evaluating the wetted-surface hydrostatics. Each variant names the hull,
/// the station (index and x from midship) or field and the offending value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HydrostaticsError {
    /// A parameter of the tables (the origin `origin_x`) is not finite.
    #[error("hull '{hull}': field '{field}' = {value} is invalid ({reason})")]
    InvalidParameter {
        /// Hull name.
        hull: String,
        /// Field name, e.g. `"origin_x"`.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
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

/// `s` (trimmed, any case) among the spellings `choices`, else an error naming `what` and the
/// accepted values `names`.
fn parse_choice<T: Copy>(
    s: &str,
    what: &str,
    choices: &[(&str, T)],
    names: &str,
) -> Result<T, String> {
    let key = s.trim().to_ascii_lowercase();
    choices
        .iter()
        .find(|(name, _)| *name == key)
        .map(|&(_, v)| v)
        .ok_or_else(|| format!("{what} '{key}' is not one of: {names}"))
}

impl FromStr for HydrostaticsMode {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        use HydrostaticsMode::*;
        let choices = [("linear", Linear), ("nonlinear", Nonlinear)];
        parse_choice(s, "hydrostatics mode", &choices, "linear, nonlinear")
    }
}

/// How the incident-wave pressure is split between hydrostatics and excitation (docs/theory.md §7.3).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "kebab-case")]
pub enum PressureVariant {
    /// Variant F (default): the linear incident pressure with Wheeler stretching integrated over
    /// the wetted hull up to the wave profile (docs/theory.md §7.4); the excitation keeps only the linear
    /// diffraction force.
    #[default]
    FroudeKrylov,
    /// Variant P (the literal reading of the paper's eqs. P12–P13): hydrostatic pressure `−ρ g z_e`
    /// up to the wave profile with the lid term, `f = a_s − ζ b_w`; carries no first-order wave
    /// force, so the full linear Froude–Krylov + diffraction excitation is kept.
    Paper,
    /// Variant B: buoyancy of the volume under the wave profile, `f = a_s`, no lid term; contains
    /// the long-wave Froude–Krylov part, so the linear excitation must be reduced by
    /// [`WettedSurface::long_wave_froude_krylov`].
    Buoyancy,
}

impl fmt::Display for PressureVariant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PressureVariant::FroudeKrylov => "froude-krylov",
            PressureVariant::Paper => "paper",
            PressureVariant::Buoyancy => "buoyancy",
        })
    }
}

impl FromStr for PressureVariant {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        use PressureVariant::*;
        let choices = [
            ("froude-krylov", FroudeKrylov),
            ("froude_krylov", FroudeKrylov),
            ("f", FroudeKrylov),
            ("paper", Paper),
            ("p", Paper),
            ("buoyancy", Buoyancy),
            ("b", Buoyancy),
        ];
        let names = "froude-krylov, buoyancy, paper";
        parse_choice(s, "pressure variant", &choices, names)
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

/// The clipping events of one force evaluation, counted station by station (module docs,
/// "Clipping"): `[emerged, deck immersed, non-finite]`.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Clipping(pub(super) [u32; 3]);

impl Clipping {
    /// The immersion to integrate to for the unclamped immersion `z_star` of a station with keel
    /// and deck `(z_keel, z_deck)`, wet at rest or not and with or without area (`flags`), and
    /// whether it was clamped at the deck; `None` (counted) when the station carries nothing.
    #[inline(always)]
    pub(super) fn clip(
        &mut self,
        z_star: f64,
        (z_keel, z_deck): (f64, f64),
        (wet_at_rest, has_area): (bool, bool),
    ) -> Option<(f64, bool)> {
        if !z_star.is_finite() {
            self.0[2] += 1;
            return None;
        }
        if z_star <= z_keel {
            self.0[0] += u32::from(wet_at_rest);
            return None;
        }
        let above = z_star > z_deck;
        self.0[1] += u32::from(above && has_area);
        Some((if above { z_deck } else { z_star }, above))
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
