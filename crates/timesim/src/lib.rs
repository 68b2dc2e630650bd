//! # timesim — the time-domain half of shipsim
//!
//! Takes the frequency-domain results of `hydro-coeffs` (one plain data type,
//! [`hydro_coeffs::strip::RadiationMoments`], plus excitation and hull offsets) and turns them into
//! a time simulation of heave and pitch in head waves:
//! retardation kernels ([`kernels`]) → incident waves ([`wave`]) → hydrostatics, linear or over the
//! instantaneous wetted surface ([`hydrostatics`]) → equations of motion ([`model`]) → RK4 with the
//! memory convolution ([`integrate`]) → observers that stream each step ([`observe`]) and
//! steady-state statistics ([`stats`]) → parallel sweeps and pseudo-transfer functions ([`sweep`]).
//! The user-facing pieces: the ship model ([`ship::ShipModel`]: a hull prepared once), a run's
//! configuration ([`simulation::Simulation`]) and its errors ([`error::SimError`]). Optional
//! state-space radiation replaces the memory convolution ([`state_space`]); sea-state statistics
//! and their spectral predictions are in [`sea_stats`].
//!
//! Conventions are those of `hydro-coeffs`: SI units, `e^{+iωt}`, z up, x forward, pitch positive
//! bow down, reference origin above the LCG, head waves `ζ = ζa cos(kx + ω_e t)`.

#![warn(missing_docs)]

pub mod error;
pub mod hydrostatics;
pub mod integrate;
pub mod kernels;
pub mod model;
pub mod observe;
pub mod phasor;
pub mod response_table;
pub mod sea_stats;
pub mod sea_stream;
pub mod ship;
pub mod simulation;
pub mod state_space;
pub mod stats;
pub mod sweep;
pub mod validity;
pub mod wave;

pub use error::SimError;
pub use integrate::{InitialCondition, Integrator};
pub use model::{CumminsModel, ExcitationComponent, LinearRestoring, MemoryKernels, Restoring};
pub use observe::{MemoryRecorder, Observer, ObserverError, RunInfo, StepSample, Summary};
pub use ship::{ShipModel, WettedRestoring};
pub use simulation::{default_time_step, simulate, PreparedRun, RunOptions, Simulation, WaveSpec};
pub use state_space::{FitOptions, FitReport, RadiationModel, StateSpaceRadiation};
pub use stats::{MotionStatistics, PeakStatistics, StatisticsError};
pub use sweep::{merge, run_cases, sweep_ship, Shard, SweepError, SweepPoint};
pub use validity::MotionBounds;
pub use wave::{
    IrregularOptions, IrregularWave, RegularWave, Spectrum, Wave, WaveAmplitude, WaveField,
    WaveFrequency,
};

/// Re-export of the linear-algebra crate used in the public API (`Matrix2`, `Vector2`).
pub use nalgebra;
