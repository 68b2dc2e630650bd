//! One module per command; each returns its standard-output text or a classified error.

pub mod coeffs;
pub mod hull;
pub mod kernels;
pub mod merge;
pub mod plot_mcap;
pub mod rao;
pub mod sea;
pub mod sea_sweep;
pub mod section;
pub mod ship;
pub mod simulate;
pub mod sweep;
