//! Streaming observers of a time-domain run and an in-memory recorder.
//!
//! The simulation core never knows about files: it calls [`Observer::begin`] once, then
//! [`Observer::observe`] after every time step (so a run of `steps` steps produces exactly `steps`
//! samples, at t = dt, 2dt, …, steps·dt; the initial state at t = 0 is in [`RunInfo`]), and finally
//! [`Observer::end`] with the [`Summary`].
//!
//! An observer steers the run: `observe` returns [`ControlFlow::Continue`] to go on or
//! [`ControlFlow::Break`] to stop after this step (the run then ends normally, `end` is called, and
//! [`Summary::stopped_at_step`] says where it stopped), and an `Err` to abort it. An observer's own
//! error type travels inside [`ObserverError::Custom`] (see [`ObserverError::custom`]).

use std::ops::ControlFlow;

use thiserror::Error;

use crate::stats::MotionStatistics;
use crate::validity::EndMotion;

/// Error raised by an observer (for example an I/O failure of a file writer); it aborts the run.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum ObserverError {
    /// Input/output failure, with the path or resource concerned.
    #[error("{resource}: {message}")]
    Io {
        /// File or resource name.
        resource: String,
        /// What failed.
        message: String,
    },
    /// Any other failure of a named observer.
    #[error("observer {observer}: {message}")]
    Other {
        /// Observer name.
        observer: String,
        /// What failed.
        message: String,
    },
    /// The observer's own typed error (kept as the source, downcastable).
    #[error("observer {observer}: {source}")]
    Custom {
        /// Observer name.
        observer: String,
        /// The observer's error.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

impl ObserverError {
    /// Wrap an observer's own error `source`, naming the observer.
    pub fn custom(
        observer: impl Into<String>,
        source: impl Into<Box<dyn std::error::Error + Send + Sync>>,
    ) -> Self {
        ObserverError::Custom {
            observer: observer.into(),
            source: source.into(),
        }
    }
}

/// What a run is about to do; passed to [`Observer::begin`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RunInfo {
    /// Time step Δt \[s\].
    pub dt: f64,
    /// Number of steps the run will take.
    pub steps: usize,
    /// Simulated duration `steps · dt` \[s\].
    pub duration: f64,
    /// Forward speed U [m/s].
    pub speed: f64,
    /// (Characteristic) encounter frequency ω_e [rad/s]; for irregular seas that of the peak.
    pub omega_e: f64,
    /// Encounter period 2π/ω_e \[s\].
    pub encounter_period: f64,
    /// Wave amplitude ζa \[m\] (regular wave) or Hs/2 (irregular sea).
    pub wave_amplitude: f64,
    /// Wavenumber k [1/m] (regular wave) or that of the spectral peak.
    pub wavenumber: f64,
    /// `"linear"` or `"nonlinear"`.
    pub hydrostatics: String,
    /// Heave x3 \[m\] at t = 0.
    pub initial_heave: f64,
    /// Pitch x5 [rad, bow down] at t = 0.
    pub initial_pitch: f64,
}

/// The state after one time step; passed to [`Observer::observe`]. The default is all zero.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct StepSample {
    /// Step number, 1-based (the sample after the first step is 1).
    pub step: usize,
    /// Simulated time t \[s\].
    pub time: f64,
    /// Heave x3 [m, up] at O.
    pub heave: f64,
    /// Pitch x5 [rad, bow down].
    pub pitch: f64,
    /// Heave velocity [m/s].
    pub heave_velocity: f64,
    /// Pitch velocity [rad/s].
    pub pitch_velocity: f64,
    /// Instantaneous immersed volume \[m³\]: in nonlinear mode under the incident-wave profile; in
    /// linear mode the linearised still-water volume `∇ − A_wp x3 + M_wp x5`.
    pub wetted_volume: f64,
    /// Incident-wave elevation at O \[m\].
    pub wave_elevation_at_origin: f64,
    /// Restoring heave force \[N\] (linear −(Cx)₃, or nonlinear hydrostatic force including weight).
    pub restoring_heave: f64,
    /// Restoring pitch moment [N·m].
    pub restoring_pitch: f64,
    /// Number of sections whose keel is out of the water at this step.
    pub emerged_sections: u32,
    /// Number of sections whose deck is under water at this step.
    pub deck_immersed_sections: u32,
}

#[cfg(test)]
impl StepSample {
    /// A sample with the given step, time \[s\], heave \[m\] and pitch \[rad\], everything else zero.
    pub(crate) fn at_rest_except(step: usize, time: f64, heave: f64, pitch: f64) -> Self {
        StepSample {
            step,
            time,
            heave,
            pitch,
            ..Self::default()
        }
    }
}

/// Totals and results of a run; passed to [`Observer::end`] and returned by the simulation.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Summary {
    /// Heave statistics \[m\].
    pub heave: MotionStatistics,
    /// Pitch statistics \[rad\].
    pub pitch: MotionStatistics,
    /// Number of encounter periods analysed (the last ones of the run).
    pub periods_analysed: usize,
    /// Number of leading encounter periods discarded as transient.
    pub periods_discarded: usize,
    /// Frequency-domain (strip-theory RAO) heave amplitude |ξ3| \[m\] for this wave, if known.
    pub heave_fd: f64,
    /// Frequency-domain pitch amplitude |ξ5| \[rad\].
    pub pitch_fd: f64,
    /// Frequency-domain heave phase \[rad\].
    pub heave_fd_phase: f64,
    /// Frequency-domain pitch phase \[rad\].
    pub pitch_fd_phase: f64,
    /// Heave amplitude of the frequency-domain solution the discretised time-domain model realises
    /// (the one used for the history before t = 0) \[m\].
    pub heave_fd_realised: f64,
    /// Pitch amplitude of that realised frequency-domain solution \[rad\].
    pub pitch_fd_realised: f64,
    /// Wave amplitude ζa \[m\].
    pub wave_amplitude: f64,
    /// Wavenumber k [1/m].
    pub wavenumber: f64,
    /// Encounter frequency ω_e [rad/s].
    pub omega_e: f64,
    /// Time step \[s\].
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Simulated duration \[s\].
    pub duration: f64,
    /// `"linear"` or `"nonlinear"`.
    pub hydrostatics: String,
    /// Number of steps with at least one emerged section (keel out of the water).
    pub emergence_steps: usize,
    /// Number of emergence events (a step with emerged sections following one without).
    pub emergence_events: usize,
    /// Number of steps with at least one deck-immersed section.
    pub deck_immersion_steps: usize,
    /// Number of deck-immersion events.
    pub deck_immersion_events: usize,
    /// The step after which an observer stopped the run ([`ControlFlow::Break`]); `None` for a run
    /// that took all its steps. A stopped run forms no peak statistics (they stay zero).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped_at_step: Option<usize>,
    /// Relative motion at the foremost station against its draft and freeboard (`None` for a
    /// run without the validity pass, [`crate::validity`]).
    pub bow: Option<EndMotion>,
    /// Relative motion at the aftmost station.
    pub stern: Option<EndMotion>,
}

impl Summary {
    /// Fraction of the steps with at least one emerged section \[–\].
    pub fn emergence_fraction(&self) -> f64 {
        self.emergence_steps as f64 / self.steps.max(1) as f64
    }
    /// Fraction of the steps with at least one deck-immersed section \[–\].
    pub fn deck_immersion_fraction(&self) -> f64 {
        self.deck_immersion_steps as f64 / self.steps.max(1) as f64
    }
    /// Whether the model's assumptions broke in this run: sections emerged or decks went under,
    /// or the bow/stern relative motion went beyond the local draft or freeboard.
    pub fn assumptions_broken(&self) -> bool {
        self.emergence_events > 0
            || self.deck_immersion_events > 0
            || [self.bow, self.stern]
                .iter()
                .flatten()
                .any(|e| e.beyond_limits())
    }
}

/// Receives a run as it happens.
pub trait Observer {
    /// Called once before the first step.
    fn begin(&mut self, _info: &RunInfo) -> Result<(), ObserverError> {
        Ok(())
    }
    /// Called after every step; must not allocate if the run is to stay allocation-free.
    /// Return `Ok(ControlFlow::Break(()))` to stop the run after this step, `Err` to abort it.
    fn observe(&mut self, sample: &StepSample) -> Result<ControlFlow<()>, ObserverError>;
    /// Called once after the last step.
    fn end(&mut self, _summary: &Summary) -> Result<(), ObserverError> {
        Ok(())
    }
}

/// Keeps every sample in memory (tests, plotting). Reserves `steps` samples in `begin`, so
/// `observe` does not allocate.
#[derive(Debug, Default, Clone)]
pub struct MemoryRecorder {
    /// The run description.
    pub info: Option<RunInfo>,
    /// All samples, in order.
    pub samples: Vec<StepSample>,
    /// The final summary.
    pub summary: Option<Summary>,
}

impl Observer for MemoryRecorder {
    fn begin(&mut self, info: &RunInfo) -> Result<(), ObserverError> {
        self.info = Some(info.clone());
        self.samples.clear();
        self.samples.reserve(info.steps);
        Ok(())
    }
    fn observe(&mut self, sample: &StepSample) -> Result<ControlFlow<()>, ObserverError> {
        self.samples.push(*sample);
        Ok(ControlFlow::Continue(()))
    }
    fn end(&mut self, summary: &Summary) -> Result<(), ObserverError> {
        self.summary = Some(summary.clone());
        Ok(())
    }
}
