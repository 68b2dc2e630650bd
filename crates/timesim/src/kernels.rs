//! Retardation kernels and constant radiation matrices from the zero-speed moments (THEORY §6.2).
//! OWNER: kernel helper.

use nalgebra::Matrix2;

/// The time-domain radiation model: `F^R(t) = −A∞ ẍ − B∞ ẋ − C^R x − ∫K^v(τ) ẋ(t−τ)dτ − ∫K^d(τ) x(t−τ)dτ`.
///
/// Index order of every 2×2 matrix: (heave, pitch) = (3, 5). Units follow from x3 [m], x5 [rad].
/// Kernels are sampled at `t_j = j·dt`, j = 0..len, and are zero beyond the memory length.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationKernels {
    /// Kernel sampling step [s]; equals the simulation time step.
    pub dt: f64,
    /// Forward speed U [m/s] the speed-dependent parts were built for.
    pub speed: f64,
    /// Infinite-frequency added mass matrix A∞ (speed-independent).
    pub added_mass_inf: Matrix2<f64>,
    /// Infinite-frequency damping B∞ (antisymmetric gyroscopic speed term).
    pub damping_inf: Matrix2<f64>,
    /// Radiation restoring matrix C^R.
    pub restoring: Matrix2<f64>,
    /// Velocity kernels K^v(t_j).
    pub velocity: Vec<Matrix2<f64>>,
    /// Displacement kernels K^d(t_j).
    pub displacement: Vec<Matrix2<f64>>,
}
