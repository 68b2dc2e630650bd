//! Salvesen–Tuck–Faltinsen strip theory with forward speed: heave/pitch coefficients (THEORY §3).
//!
//! OWNER: strip helper.

use thiserror::Error;

/// Errors of the strip-theory stage.
#[derive(Debug, Error)]
pub enum StripError {
    /// Placeholder until strip theory lands.
    #[error("strip theory: {0}")]
    Invalid(String),
}

/// Zero-speed sectional-coefficient moments over the hull, the plain data type that crosses into
/// the time domain (THEORY §3, §6.2). All moments are taken about the reference origin O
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
