//! Hull geometry: stations of offsets, the TOML hull file, offsets CSV, hydrostatics at any draft and
//! trim, and the form generator for the paper's ships.
//!
//! Coordinates in a hull file: `x` in metres from midship (Lpp/2), positive forward; offsets are
//! `(y, z)` with `y` the half-breadth (≥ 0) and `z` the height above the baseline (keel), ordered
//! along the girth from the keel (or the lowest point) up to the deck. The design waterline is at
//! `z = draft`.
//!
//! OWNER: hull helper. The types below are the agreed interface; extend, don't rename.

use thiserror::Error;

/// Errors of hull loading and validation; every variant names the file and the offending item.
#[derive(Debug, Error)]
pub enum HullError {
    /// Catch-all placeholder until the hull module lands.
    #[error("{file}: {message}")]
    Invalid {
        /// File (or "<string>") the hull came from.
        file: String,
        /// What is wrong, naming station/point/field/value.
        message: String,
    },
}

/// Mass properties of the ship.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MassProperties {
    /// Ship mass [kg].
    pub mass: f64,
    /// Longitudinal centre of gravity [m from midship, positive forward].
    pub lcg: f64,
    /// Vertical centre of gravity KG [m above baseline].
    pub vcg: f64,
    /// Pitch radius of gyration about G [m].
    pub kyy: f64,
}

/// One cross-section (station) of the hull.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Station {
    /// Station position [m from midship, positive forward].
    pub x: f64,
    /// Offset points `[y, z]`: half-breadth [m] and height above baseline [m], keel → deck.
    pub points: Vec<[f64; 2]>,
}

/// A ship hull with its mass properties.
#[derive(Debug, Clone, PartialEq)]
pub struct Hull {
    /// Ship name.
    pub name: String,
    /// Length between perpendiculars [m].
    pub lpp: f64,
    /// Design draft T (even keel) [m above baseline].
    pub draft: f64,
    /// Water density [kg/m³].
    pub rho: f64,
    /// Gravitational acceleration [m/s²].
    pub g: f64,
    /// Mass properties.
    pub mass: MassProperties,
    /// Default forward speed [m/s].
    pub speed: f64,
    /// Stations, strictly ascending in x.
    pub stations: Vec<Station>,
}
