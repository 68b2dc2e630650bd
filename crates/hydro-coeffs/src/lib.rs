//! # hydro-coeffs — the frequency-domain half of shipsim
//!
//! Pipeline (data flows one way):
//! hull geometry ([`hull`]) → 2-D sectional coefficients by the Frank close-fit method ([`section`]) →
//! ship coefficients by Salvesen–Tuck–Faltinsen strip theory with forward speed ([`strip`]) →
//! head-wave exciting forces, Froude–Krylov plus Haskind–Newman diffraction ([`excitation`]) →
//! 2×2 equations of motion and transfer functions ([`response`]).
//!
//! ## Conventions (binding at every public boundary; docs/theory.md §0–1)
//! * SI units: m, s, kg, N, rad. Frequencies in rad/s.
//! * Time factor `e^{+iωt}`: a harmonic quantity is `q(t) = Re[q̂ e^{iω_e t}]`.
//! * Axes: x forward, y to port, z up; the still waterline is z = 0 in the ship-fixed frame that moves
//!   forward at constant speed U.
//! * Modes: heave x3 (m, positive up), pitch x5 (rad, positive **bow down**); a hull point at x is
//!   displaced vertically by `x3 − x·x5`.
//! * Reference origin O for the equations of motion: on the still waterline directly above the LCG
//!   (the paper's choice). Hull files give stations in metres from midship, positive forward.
//! * Head waves travel towards −x: `ζ(x,t) = ζa cos(kx + ω_e t)`, crest at O at t = 0,
//!   `ω_e = ω0 + ω0²U/g`.
//! * Radiation force: `F_k = −A_kj ẍ_j − B_kj ẋ_j`.

#![warn(missing_docs)]

pub mod error;
pub mod excitation;
pub mod hull;
pub mod linalg;
pub mod response;
pub mod section;
pub mod strip;
pub mod waves;

/// Complex number type used throughout (shared with faer, nalgebra and rustfft).
pub type C64 = num_complex::Complex64;

pub use error::HydroError;
