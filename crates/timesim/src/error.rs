//! The error of a time-domain run: every lower-level error kept typed (`#[from]`).

use thiserror::Error;

use crate::hydrostatics::HydrostaticsError;
use crate::kernels::KernelError;
use crate::model::ModelError;
use crate::observe::ObserverError;
use crate::state_space::StateSpaceError;
use crate::stats::StatisticsError;
use crate::wave::WaveError;

/// Errors of a time-domain run.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SimError {
    /// Wave construction.
    #[error(transparent)]
    Wave(#[from] WaveError),
    /// Model assembly.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// An observer failed.
    #[error(transparent)]
    Observer(#[from] ObserverError),
    /// Steady-state statistics could not be formed.
    #[error(transparent)]
    Statistics(#[from] StatisticsError),
    /// The frequency-domain stage failed.
    #[error(transparent)]
    Strip(#[from] hydro_coeffs::strip::StripError),
    /// The kernel generator failed.
    #[error("kernels: {0}")]
    Kernels(#[from] KernelError),
    /// The state-space radiation fit failed or is not passive.
    #[error("state-space radiation: {0}")]
    StateSpace(#[from] StateSpaceError),
    /// The hydrostatics tables could not be built.
    #[error("hydrostatics: {0}")]
    Hydrostatics(#[from] HydrostaticsError),
    /// The state became non-finite (the run is stopped, nothing is propagated).
    #[error("non-finite {field} = {value} at step {step} (t = {time} s)")]
    NonFinite {
        /// Step number (1-based).
        step: usize,
        /// Time \[s\].
        time: f64,
        /// Which quantity.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// The motion left a physical bound of the growth guard (`validity`, docs/theory.md §8.1): the
    /// run is stopped, its numbers would mean nothing.
    #[error(
        "run diverged at t = {time:.2} s (step {step}): |{quantity}| = {:.4} {unit} exceeds the \
         growth-guard bound {bound:.4} {unit} (docs/theory.md §8.1)", value.abs()
    )]
    Diverged {
        /// Step number (1-based).
        step: usize,
        /// Time \[s\].
        time: f64,
        /// `"heave"` or `"pitch"`.
        quantity: &'static str,
        /// Its value (signed) [m or rad].
        value: f64,
        /// The bound it exceeded [m or rad].
        bound: f64,
        /// Unit of value and bound.
        unit: &'static str,
    },
    /// A run option is invalid.
    #[error("option `{field}` = {value}: {reason}")]
    InvalidOption {
        /// Option name.
        field: &'static str,
        /// Value given.
        value: f64,
        /// Why.
        reason: &'static str,
    },
}
