//! # timesim — the time-domain half of shipsim
//!
//! Takes the frequency-domain results of `hydro-coeffs` (one plain data type,
//! [`hydro_coeffs::strip::RadiationMoments`], plus excitation and hull offsets) and turns them into
//! a time simulation of heave and pitch in head waves:
//! retardation kernels ([`kernels`]) → incident waves ([`wave`]) → hydrostatics, linear or over the
//! instantaneous wetted surface ([`hydrostatics`]) → equations of motion ([`model`]) → RK4 with the
//! memory convolution ([`integrate`]) → observers that stream each step ([`observe`]) → parallel
//! sweeps and pseudo-transfer functions ([`sweep`]). It knows no file formats.
//!
//! Conventions are those of `hydro-coeffs`: SI units, `e^{+iωt}`, z up, x forward, pitch positive
//! bow down, reference origin above the LCG, head waves `ζ = ζa cos(kx + ω_e t)`.

pub mod hydrostatics;
pub mod integrate;
pub mod kernels;
pub mod model;
pub mod observe;
pub mod sweep;
pub mod wave;

pub use integrate::{
    default_time_step, simulate, InitialCondition, PreparedRun, RunOptions, ShipModel, SimError,
    Simulation, WaveSpec, WettedRestoring,
};
pub use model::{CumminsModel, ExcitationComponent, LinearRestoring, MemoryKernels, Restoring};
pub use observe::{
    MemoryRecorder, MotionStatistics, Observer, ObserverError, PeakStatistics, RunInfo, StepSample,
    Summary,
};
pub use sweep::{merge_csv, run_cases, sweep_ship, Shard, SweepError, SweepPoint};
pub use wave::{
    IrregularOptions, IrregularWave, RegularWave, Spectrum, Wave, WaveAmplitude, WaveField,
};

/// Re-export of the linear-algebra crate used in the public API (`Matrix2`, `Vector2`).
pub use nalgebra;
