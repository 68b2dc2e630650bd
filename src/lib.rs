//! # shipsim — time-domain vertical ship motions in head waves
//!
//! Heave and pitch of a ship in regular or irregular head waves: Frank close-fit sections →
//! Salvesen–Tuck–Faltinsen strip theory → retardation kernels → Cummins equations integrated by
//! RK4 with linear or nonlinear (instantaneous wetted surface) hydrostatics (docs/theory.md).
//!
//! Everything an embedding program needs is in [`prelude`]:
//!
//! * [`Hull`](prelude::Hull) — a validated hull (`Hull::from_toml_file`, format in
//!   `docs/hull-format.md`, or `Hull::new` from its parts), read-only once built;
//! * [`ShipModel`](prelude::ShipModel) — a hull prepared once (strip theory, radiation moments,
//!   wetted-surface tables) for RAOs ([`ShipModel::rao`](prelude::ShipModel::rao)) and any number of
//!   runs;
//! * [`WaveFrequency`](prelude::WaveFrequency) — a wave given by ω0, wavelength, λ/L or period;
//! * [`Simulation`](prelude::Simulation) — a run's configuration, every option defaulted (the
//!   hull's speed, steepness 1/40, nonlinear hydrostatics, Δt from the encounter period);
//! * [`Observer`](prelude::Observer) with [`StepSample`](prelude::StepSample) and
//!   [`RunInfo`](prelude::RunInfo) — stream a run, stop it early, carry your own error;
//! * [`Summary`](prelude::Summary) — steady-state peaks and the frequency-domain reference;
//! * [`sweep_ship`](prelude::sweep_ship) and [`SweepPoint`](prelude::SweepPoint) — parallel runs
//!   over λ/L;
//! * [`Error`](enum@crate::Error) — one error type over both crates.
//!
//! Units are SI (m, s, kg, N, rad); pitch is positive bow down; head waves
//! `ζ = ζa cos(kx + ω_e t)` with a crest at the origin (on the waterline above the LCG) at t = 0.
//!
//! ```
//! use shipsim::prelude::*;
//! use std::ops::ControlFlow;
//!
//! /// Counts the steps with the bow out of the water and stops after 200 steps.
//! struct Emergence(usize);
//! impl Observer for Emergence {
//!     fn observe(&mut self, s: &StepSample) -> Result<ControlFlow<()>, ObserverError> {
//!         self.0 += (s.emerged_sections > 0) as usize;
//!         Ok(if s.step == 200 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) })
//!     }
//! }
//!
//! fn main() -> Result<(), Error> {
//!     // A small generated hull (a 3 m model keeps the example quick).
//!     let hull = Hull::from_toml_str(HULL, "model.toml")?;
//!     let ship = ShipModel::from_hull(&hull)?;
//!     let rao = ship.rao(&[WaveFrequency::LengthRatio(1.2)], hull.speed)?;
//!     assert!(rao[0].heave_rao() > 0.0 && rao[0].pitch_rao() > 0.0);
//!
//!     let mut emergence = Emergence(0);
//!     let summary = Simulation::regular(WaveFrequency::LengthRatio(1.2))
//!         .with_hydrostatics(HydrostaticsMode::Linear)
//!         .run(&ship, &mut [&mut emergence])?;
//!     assert_eq!(summary.stopped_at_step, Some(200));
//!     Ok(())
//! }
//! # const HULL: &str = include_str!("../hulls/wigley3.toml");
//! ```

#![warn(missing_docs)]

pub use hydro_coeffs;
pub use timesim;

hydro_coeffs::layered_error! {
    /// Any error of the shipsim libraries, each kept as its own typed error (match on the variant
    /// to get at the offending file, field or value).
    #[non_exhaustive]
    pub enum Error {
        /// Hull geometry or hull file.
        Hull(hydro_coeffs::hull::HullError),
        /// 2-D sectional solver.
        Section(hydro_coeffs::section::SectionError),
        /// Strip theory and frequency-domain response.
        Strip(hydro_coeffs::strip::StripError),
        /// Any frequency-domain error, layered.
        Hydro(hydro_coeffs::HydroError),
        /// A time-domain run (its cause inside: kernels, hydrostatics, wave, model, observer, …).
        Simulation(timesim::SimError),
        /// The kernel generator.
        Kernels(timesim::kernels::KernelError),
        /// The hydrostatic tables.
        Hydrostatics(timesim::hydrostatics::HydrostaticsError),
        /// Wave construction.
        Wave(timesim::wave::WaveError),
        /// Model assembly.
        Model(timesim::model::ModelError),
        /// An observer failed.
        Observer(timesim::ObserverError),
        /// Steady-state statistics.
        Statistics(timesim::StatisticsError),
        /// A sweep, shard or merge.
        Sweep(timesim::SweepError),
    }
}

/// The handful of types an embedding program meets (see the crate documentation).
pub mod prelude {
    pub use super::Error;
    pub use hydro_coeffs::hull::Hull;
    pub use hydro_coeffs::response::FrequencyResponse;
    pub use hydro_coeffs::waves::WaveFrequency;
    pub use timesim::hydrostatics::{HydrostaticsMode, PressureVariant};
    pub use timesim::sweep::{sweep_ship, Shard, SweepPoint};
    pub use timesim::{
        MemoryRecorder, Observer, ObserverError, RunInfo, ShipModel, Simulation, StepSample,
        Summary, WaveAmplitude,
    };
}
