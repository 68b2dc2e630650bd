//! # shipsim — time-domain vertical ship motions in head waves
//!
//! Facade crate for embedding: re-exports the frequency-domain crate [`hydro_coeffs`] and the
//! time-domain crate [`timesim`].
pub use hydro_coeffs;
pub use timesim;
