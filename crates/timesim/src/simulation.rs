//! A run's configuration and the run itself: [`Simulation`] (wave, speed, duration, Δt, model
//! variants; every unset option has a documented default) is prepared on a [`ShipModel`] into a
//! [`PreparedRun`], which [`simulate`] integrates while streaming each step to the observers.
//!
//! Default time step from the encounter period T_e: `Δt = T_e / n` with
//! `n = max(60, ⌈T_e / Δt_max⌉)` and `Δt_max = 0.1 s · min(1, √(L/100 m))` (0.1 s at full scale,
//! Froude-scaled for models: 0.017 s for a 3 m model), so `Δt ≤ T_e/60`, `Δt ≤ Δt_max` and a period
//! holds a whole number of steps; see [`default_time_step`]. Irregular seas start from rest with a
//! `tanh(t/T_r)` ramp.

use std::f64::consts::PI;
use std::sync::Arc;

use hydro_coeffs::response::FrequencyResponse;
use num_complex::Complex64 as C64;

use crate::error::SimError;
use crate::hydrostatics::{HydrostaticsMode, PressureVariant};
use crate::integrate::{InitialCondition, Integrator};
use crate::kernels::{RadiationKernels, OMEGA_MAX_NONDIM};
use crate::model::{CumminsModel, ExcitationComponent, LinearRestoring, Restoring};
use crate::observe::{Observer, RunInfo, Summary};
use crate::phasor::PointWaves;
use crate::response_table::{ResponseTable, DEFAULT_POINTS};
use crate::ship::{ShipModel, WettedRestoring};
use crate::state_space::{FitReport, RadiationModel, StateSpaceRadiation};
use crate::stats::{MotionStatistics, PeakStatistics};
use crate::validity::RunGuard;
use crate::wave::{
    ramp_factor, IrregularOptions, IrregularWave, RegularWave, Spectrum, Wave, WaveAmplitude,
    WaveError, WaveFrequency,
};

/// Default time step \[s\] for encounter period `encounter_period` \[s\] and ship length `lpp` \[m\]
/// (module docs): a whole number n ≥ 60 of steps per period, Δt ≤ 0.1 s · min(1, √(L/100)).
pub fn default_time_step(encounter_period: f64, lpp: f64) -> f64 {
    let dt_max = 0.1 * (lpp / 100.0).sqrt().min(1.0);
    let n = (encounter_period / dt_max).ceil().max(60.0);
    encounter_period / n
}

/// Options of one run of an assembled model.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// Time step \[s\] (must equal the kernel step).
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Initial condition.
    pub initial: InitialCondition,
    /// Ramp time T_r \[s\] on excitation and elevation (0: none).
    pub ramp_time: f64,
    /// Compute steady-state peak statistics (requires ≥ `discard + analyse` encounter periods).
    pub statistics: bool,
    /// Leading encounter periods discarded by the statistics (≥ 5).
    pub discard_periods: usize,
    /// Minimum analysed periods (≥ 5).
    pub min_analysed_periods: usize,
    /// Frequency-domain reference amplitudes (strip theory) to put beside the peaks.
    pub reference: Option<[C64; 2]>,
    /// Growth guard and bow/stern relative-motion record: the run stops with
    /// [`SimError::Diverged`] when heave or pitch leaves its bounds (`None`: no guard, no record;
    /// [`Simulation::prepare`] always sets it, docs/theory.md §8.1).
    pub guard: Option<RunGuard>,
}

impl RunOptions {
    /// `steps` steps of `dt`, frequency-domain start, statistics on (5 discarded, ≥ 5 analysed).
    pub fn new(dt: f64, steps: usize) -> Self {
        RunOptions {
            dt,
            steps,
            initial: InitialCondition::FrequencyDomain,
            ramp_time: 0.0,
            statistics: true,
            discard_periods: 5,
            min_analysed_periods: 5,
            reference: None,
            guard: None,
        }
    }
}

/// Run an assembled model in `wave` and stream every step to `observers`; returns the summary.
///
/// For `InitialCondition::FrequencyDomain` the wave must have a single component (regular wave);
/// the history is the discretised model's own harmonic solution.
pub fn simulate(
    model: &CumminsModel,
    wave: &Wave,
    options: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<Summary, SimError> {
    let dt = options.dt;
    if options.steps == 0 {
        return Err(SimError::InvalidOption {
            field: "steps",
            value: 0.0,
            reason: "at least one step is needed",
        });
    }
    if options.discard_periods < 5 || options.min_analysed_periods < 5 {
        return Err(SimError::InvalidOption {
            field: "discard_periods/min_analysed_periods",
            value: options.discard_periods.min(options.min_analysed_periods) as f64,
            reason: "docs/theory.md §10 asks for ≥ 5 discarded and ≥ 5 analysed periods",
        });
    }
    let comps = wave.components();
    let omega_e = wave.characteristic_encounter_frequency();
    let (wave_amplitude, wavenumber) = match wave {
        Wave::Regular(w) => (w.amplitude(), w.wavenumber()),
        Wave::Irregular(w) => (
            0.5 * w.spectrum.significant_height(),
            w.spectrum.peak_frequency().powi(2) / w.g,
        ),
    };
    // The discretised model's own periodic solution for the regular wave. The restoring's own
    // first-order wave force (Variants B and F) is added back, so that this is the linear model's
    // solution whatever the pressure variant (docs/theory.md §7.3–7.4).
    let realised = if comps.len() == 1 && model.excitation.len() == 1 {
        let [r3, r5] = model.restoring.linear_wave_force(&comps[0]);
        let [f3, f5] = model.excitation[0].force;
        Some(model.harmonic_response(model.excitation[0].omega_e, [f3 + r3, f5 + r5])?)
    } else {
        None
    };
    let initial = match options.initial {
        InitialCondition::FrequencyDomain => match realised {
            Some(xi) => InitialCondition::Harmonic {
                omega: model.excitation[0].omega_e,
                xi,
            },
            None => {
                return Err(SimError::InvalidOption {
                    field: "initial",
                    value: comps.len() as f64,
                    reason: "a frequency-domain start needs a single-component (regular) wave",
                })
            }
        },
        other => other,
    };
    let mut integ = Integrator::new(model, wave, dt, initial, options.ramp_time)?;
    let info = RunInfo {
        dt,
        steps: options.steps,
        duration: dt * options.steps as f64,
        speed: match wave {
            Wave::Regular(w) => w.speed,
            Wave::Irregular(w) => w.speed,
        },
        omega_e,
        encounter_period: 2.0 * PI / omega_e,
        wave_amplitude,
        wavenumber,
        hydrostatics: model.restoring.mode_name().to_string(),
        initial_heave: integ.displacement()[0],
        initial_pitch: integ.displacement()[1],
    };
    let mut peaks = PeakStatistics::new(options.discard_periods, options.min_analysed_periods);
    if options.statistics {
        peaks.begin(&info)?;
    }
    for o in observers.iter_mut() {
        o.begin(&info)?;
    }
    let (mut em_steps, mut em_events, mut dk_steps, mut dk_events) = (0, 0, 0, 0);
    let (mut em_prev, mut dk_prev) = (false, false);
    let mut stopped_at_step = None;
    let mut guard = options.guard;
    // The wave at the end stations by rotation (no `cos` per component and step).
    let mut ends = guard.map(|g| PointWaves::new(wave.components(), [g.bow.x, g.stern.x], dt));
    for _ in 0..options.steps {
        let s = integ.step()?;
        if let (Some(g), Some(ends)) = (&mut guard, &mut ends) {
            let ramp = ramp_factor(options.ramp_time, s.time);
            let zeta = if ramp == 0.0 {
                [0.0; 2]
            } else {
                ends.elevations(s.step, s.time).map(|z| ramp * z)
            };
            g.step_with(&s, zeta)?;
        }
        let (em, dk) = (s.emerged_sections > 0, s.deck_immersed_sections > 0);
        em_steps += em as usize;
        dk_steps += dk as usize;
        em_events += (em && !em_prev) as usize;
        dk_events += (dk && !dk_prev) as usize;
        (em_prev, dk_prev) = (em, dk);
        if options.statistics {
            peaks.push(s.time, s.heave, s.pitch);
        }
        let mut stop = false;
        for o in observers.iter_mut() {
            stop |= o.observe(&s)?.is_break();
        }
        if stop {
            stopped_at_step = Some(s.step);
            break;
        }
    }
    let (heave, pitch, analysed, discarded) = if options.statistics && stopped_at_step.is_none() {
        peaks.result()?
    } else {
        (
            MotionStatistics::default(),
            MotionStatistics::default(),
            0,
            0,
        )
    };
    let reference = options.reference.or(realised).unwrap_or_default();
    let realised = realised.unwrap_or_default();
    let summary = Summary {
        heave,
        pitch,
        periods_analysed: analysed,
        periods_discarded: discarded,
        heave_fd: reference[0].norm(),
        pitch_fd: reference[1].norm(),
        heave_fd_phase: reference[0].arg(),
        pitch_fd_phase: reference[1].arg(),
        heave_fd_realised: realised[0].norm(),
        pitch_fd_realised: realised[1].norm(),
        wave_amplitude,
        wavenumber,
        omega_e,
        dt,
        steps: options.steps,
        duration: info.duration,
        hydrostatics: info.hydrostatics.clone(),
        emergence_steps: em_steps,
        emergence_events: em_events,
        deck_immersion_steps: dk_steps,
        deck_immersion_events: dk_events,
        stopped_at_step,
        bow: guard.map(|g| g.bow),
        stern: guard.map(|g| g.stern),
    };
    for o in observers.iter_mut() {
        o.end(&summary)?;
    }
    Ok(summary)
}

/// The incident wave of a simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum WaveSpec {
    /// Regular head wave.
    Regular {
        /// Its frequency: ω0, wavelength, λ/L or period.
        frequency: WaveFrequency,
        /// Amplitude or steepness (default H/λ = 1/40).
        amplitude: WaveAmplitude,
    },
    /// Irregular long-crested head sea.
    Irregular {
        /// Spectrum.
        spectrum: Spectrum,
        /// Realisation options (components, seed, band).
        options: IrregularOptions,
    },
}

/// A simulation request: the builder/config a CLI fills in and runs on a [`ShipModel`].
///
/// Defaults: the hull's speed, H/λ = 1/40, nonlinear hydrostatics (the paper's model) with the
/// paper's pressure variant, memory on, Δt from [`default_time_step`], duration 30 encounter
/// periods for regular waves (the first `max(5, ⅓)` discarded, the rest analysed) and 3 h for
/// irregular seas (tanh ramp over 3 peak encounter periods, no peak statistics).
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Forward speed U [m/s]; `None` → the hull's service speed.
    pub speed: Option<f64>,
    /// Incident wave.
    pub wave: WaveSpec,
    /// Linear or nonlinear hydrostatics.
    pub hydrostatics: HydrostaticsMode,
    /// Pressure split of the nonlinear mode.
    pub variant: PressureVariant,
    /// Time step \[s\]; `None` → [`default_time_step`].
    pub dt: Option<f64>,
    /// Duration \[s\]; `None` → 30 encounter periods (regular) or 3 h (irregular).
    pub duration: Option<f64>,
    /// Memory convolution on (default) or off (K ≡ 0, for the V10 energy check).
    pub memory: bool,
    /// Kernel memory length override \[s\].
    pub memory_length: Option<f64>,
    /// Initial condition; `None` → frequency-domain history (regular) or rest (irregular).
    pub initial: Option<InitialCondition>,
    /// Leading periods discarded by the statistics; `None` → max(5, periods/3).
    pub discard_periods: Option<usize>,
    /// Ramp time \[s\]; `None` → 0 (regular) or 3 peak encounter periods (irregular).
    pub ramp_time: Option<f64>,
    /// Steady-state peak statistics; `None` → on for regular waves, off for irregular seas.
    pub statistics: Option<bool>,
    /// Memory model: the convolution (default) or a fitted state-space model (docs/theory.md §6.3).
    pub radiation: RadiationModel,
    /// Precomputed responses for irregular seas (shared by the seeds of a batch); `None` → a
    /// table of [`DEFAULT_POINTS`] frequencies is solved in `prepare`. Ignored if it does not
    /// cover the sea's band at the run's speed.
    pub response_table: Option<Arc<ResponseTable>>,
}

impl Simulation {
    /// A regular-wave run with defaults (module docs) at the hull's speed, e.g.
    /// `Simulation::regular(WaveFrequency::LengthRatio(2.4))`.
    pub fn regular(frequency: WaveFrequency) -> Self {
        Self::new(WaveSpec::Regular {
            frequency,
            amplitude: WaveAmplitude::default(),
        })
    }

    /// A run in the wave `wave` with every other setting at its default.
    pub fn new(wave: WaveSpec) -> Self {
        Simulation {
            speed: None,
            wave,
            hydrostatics: HydrostaticsMode::default(),
            variant: PressureVariant::default(),
            dt: None,
            duration: None,
            memory: true,
            memory_length: None,
            initial: None,
            discard_periods: None,
            ramp_time: None,
            statistics: None,
            radiation: RadiationModel::Convolution,
            response_table: None,
        }
    }

    /// Set the forward speed U [m/s] (default: the hull's).
    pub fn with_speed(mut self, speed: f64) -> Self {
        self.speed = Some(speed);
        self
    }

    /// Set the memory model (convolution or state space).
    pub fn with_radiation(mut self, radiation: RadiationModel) -> Self {
        self.radiation = radiation;
        self
    }

    /// Set the wave amplitude/steepness of a regular wave (no effect on irregular seas).
    pub fn with_amplitude(mut self, a: WaveAmplitude) -> Self {
        match &mut self.wave {
            WaveSpec::Regular { amplitude, .. } => *amplitude = a,
            WaveSpec::Irregular { .. } => {}
        }
        self
    }
    /// Set the hydrostatics mode.
    pub fn with_hydrostatics(mut self, mode: HydrostaticsMode) -> Self {
        self.hydrostatics = mode;
        self
    }
    /// Set the pressure variant.
    pub fn with_variant(mut self, variant: PressureVariant) -> Self {
        self.variant = variant;
        self
    }
    /// Set the time step \[s\].
    pub fn with_dt(mut self, dt: f64) -> Self {
        self.dt = Some(dt);
        self
    }
    /// Set the duration \[s\].
    pub fn with_duration(mut self, duration: f64) -> Self {
        self.duration = Some(duration);
        self
    }

    /// Assemble the model and run options for `ship` without running.
    pub fn prepare(&self, ship: &ShipModel) -> Result<PreparedRun, SimError> {
        let hull = ship.hull();
        let g = hull.g;
        let speed = self.speed.unwrap_or(hull.speed);
        if !speed.is_finite() || speed < 0.0 {
            return Err(SimError::InvalidOption {
                field: "speed",
                value: speed,
                reason: "must be finite and ≥ 0 (head seas)",
            });
        }
        let wave = match self.wave {
            WaveSpec::Regular {
                frequency: WaveFrequency::LengthRatio(lambda_over_l),
                amplitude,
            } => Wave::Regular(RegularWave::from_length_ratio(
                lambda_over_l,
                hull.lpp,
                speed,
                g,
                amplitude,
            )?),
            WaveSpec::Regular {
                frequency,
                amplitude,
            } => {
                let v = frequency.value();
                if !(v.is_finite() && v > 0.0) {
                    return Err(WaveError::InvalidParameter {
                        field: frequency.field(),
                        value: v,
                        reason: "must be finite and > 0",
                    }
                    .into());
                }
                Wave::Regular(RegularWave::from_frequency(
                    frequency.omega0(hull.lpp, g),
                    speed,
                    g,
                    amplitude,
                )?)
            }
            WaveSpec::Irregular { spectrum, options } => {
                Wave::Irregular(IrregularWave::new(spectrum, speed, g, options)?)
            }
        };
        let omega_e = wave.characteristic_encounter_frequency();
        let period = 2.0 * PI / omega_e;
        let irregular = matches!(wave, Wave::Irregular(_));
        let dt = match positive_option("dt", self.dt)? {
            Some(dt) => dt,
            None => {
                let mut dt = default_time_step(period, hull.lpp);
                if irregular {
                    let we_max = wave
                        .components()
                        .iter()
                        .map(|c| c.omega_e)
                        .fold(0.0, f64::max);
                    dt = dt.min(2.0 * PI / we_max / 20.0);
                }
                dt
            }
        };
        let duration = match positive_option("duration", self.duration)? {
            Some(d) => d,
            None if irregular => 3.0 * 3600.0,
            None => 30.0 * period,
        };
        let steps = (duration / dt * (1.0 + 1e-12)).floor().max(1.0) as usize;
        let kernels = ship.kernels(speed, dt, self.memory_length)?;
        // Linear excitation per component from strip theory (FK + diffraction); for an irregular
        // sea interpolated from a response table over its band (module `response_table`).
        let omegas: Vec<f64> = wave.components().iter().map(|c| c.omega0).collect();
        let responses = match &wave {
            Wave::Irregular(w) => {
                let wp = w.spectrum.peak_frequency();
                let (lo, hi) = (
                    w.options.omega_min_factor * wp,
                    w.options.omega_max_factor * wp,
                );
                let table = match &self.response_table {
                    Some(t) if t.covers(speed, lo, hi) => t.clone(),
                    _ => ResponseTable::new(ship, speed, lo, hi, DEFAULT_POINTS)?,
                };
                omegas.iter().map(|&w0| table.at(w0)).collect()
            }
            Wave::Regular(_) => ship.strip().frequency_response(&omegas, speed)?,
        };
        let nonlinear = self.hydrostatics == HydrostaticsMode::Nonlinear;
        let excitation: Vec<ExcitationComponent> = wave
            .components()
            .iter()
            .zip(&responses)
            .map(|(c, r)| {
                let x = if nonlinear {
                    ship.surface().excitation_for(
                        self.variant,
                        r.excitation,
                        r.froude_krylov,
                        r.wavenumber,
                    )
                } else {
                    r.excitation
                };
                ExcitationComponent::from_wave(c, x)
            })
            .collect();
        let restoring: Box<dyn Restoring> = if nonlinear {
            Box::new(WettedRestoring::new(ship.surface().clone(), self.variant).with_wave(&wave)?)
        } else {
            Box::new(LinearRestoring {
                stiffness: ship.strip().restoring(),
                displaced_volume: ship.surface().displaced_volume(),
                rho_g: hull.rho * g,
            })
        };
        let mut model = CumminsModel::from_kernels(
            ship.strip().mass_matrix(),
            &kernels,
            dt,
            self.memory,
            restoring,
            excitation,
        )?;
        if let (RadiationModel::StateSpace(fit), true) = (&self.radiation, self.memory) {
            let band = OMEGA_MAX_NONDIM * (g / hull.lpp).sqrt();
            // A non-passive or inaccurate fit is an error here, never used silently.
            let ss = StateSpaceRadiation::from_kernels(&kernels, band, fit)?;
            model = model.with_state_space(ss);
        }
        let periods = PeakStatistics::whole_periods(steps as f64 * dt, period);
        let discard = self.discard_periods.unwrap_or((periods / 3).max(5));
        let mut options = RunOptions::new(dt, steps);
        options.initial = self.initial.unwrap_or(if irregular {
            InitialCondition::Rest
        } else {
            InitialCondition::FrequencyDomain
        });
        options.ramp_time = self
            .ramp_time
            .unwrap_or(if irregular { 3.0 * period } else { 0.0 });
        options.statistics = self.statistics.unwrap_or(!irregular);
        options.discard_periods = discard.max(5);
        let reference = match (&wave, responses.first()) {
            (Wave::Regular(w), Some(r)) => {
                Some([r.motion[0] * w.amplitude(), r.motion[1] * w.amplitude()])
            }
            _ => None,
        };
        options.reference = reference;
        options.guard = Some(RunGuard::for_hull(
            hull,
            match &wave {
                Wave::Regular(w) => w.amplitude(),
                Wave::Irregular(w) => 0.5 * w.spectrum.significant_height(),
            },
            reference.map(|[h, p]| [h.norm(), p.norm()]),
        ));
        Ok(PreparedRun {
            model,
            wave,
            responses,
            options,
            kernels,
        })
    }

    /// Prepare and run on `ship`, streaming to `observers`.
    pub fn run(
        &self,
        ship: &ShipModel,
        observers: &mut [&mut dyn Observer],
    ) -> Result<Summary, SimError> {
        self.prepare(ship)?.run(observers)
    }
}

/// An optional option `field` that, when given, must be finite and > 0.
fn positive_option(field: &'static str, value: Option<f64>) -> Result<Option<f64>, SimError> {
    match value {
        Some(v) if !(v > 0.0 && v.is_finite()) => Err(SimError::InvalidOption {
            field,
            value: v,
            reason: "must be finite and > 0",
        }),
        other => Ok(other),
    }
}

/// An assembled run (model, wave, options), inspectable before it is run.
pub struct PreparedRun {
    /// The equations of motion.
    pub model: CumminsModel,
    /// The incident wave.
    pub wave: Wave,
    /// Strip-theory frequency responses (per unit amplitude) of every wave component, in the
    /// order of `wave.components()`.
    pub responses: Vec<FrequencyResponse>,
    /// Step, duration, initial condition, statistics.
    pub options: RunOptions,
    /// The kernels used (also when memory is off, for reference).
    pub kernels: RadiationKernels,
}

impl PreparedRun {
    /// Strip-theory frequency response (per unit amplitude) of a regular wave: that of its one
    /// component; `None` for an irregular sea.
    pub fn frequency_response(&self) -> Option<&FrequencyResponse> {
        match self.wave {
            Wave::Regular(_) => self.responses.first(),
            Wave::Irregular(_) => None,
        }
    }

    /// The state-space fit's report (order, error, stability, passivity) when state-space
    /// radiation is used (that of `model.state_space`).
    pub fn state_space(&self) -> Option<&FitReport> {
        self.model.state_space.as_ref().map(|ss| &ss.report)
    }

    /// Run, streaming to `observers`.
    pub fn run(&self, observers: &mut [&mut dyn Observer]) -> Result<Summary, SimError> {
        simulate(&self.model, &self.wave, &self.options, observers)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_dt() {
        // Full scale: T_e = 12 s → 120 steps of 0.1 s; short period 3 s → 60 steps per period.
        assert!((default_time_step(12.0, 170.0) - 0.1).abs() < 1e-12);
        assert!((default_time_step(3.0, 170.0) - 0.05).abs() < 1e-12);
        // 3 m model, T_e = 1.2 s: Δt_max = 0.0173 s → 70 steps.
        let dt = default_time_step(1.2, 3.0);
        assert!(dt <= 0.1 * (0.03f64).sqrt() && dt <= 1.2 / 60.0);
    }
}
