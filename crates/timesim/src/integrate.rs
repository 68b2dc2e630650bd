//! Classical fourth-order Runge–Kutta with the memory convolution on a ring-buffer history
//! (THEORY §8). OWNER: simulation helper.
//!
//! * Fixed step Δt equal to the kernel step. Default from the encounter period T_e:
//!   `Δt = T_e / n` with `n = max(60, ⌈T_e / Δt_max⌉)` and `Δt_max = 0.1 s · min(1, √(L/100 m))`
//!   (0.1 s at full scale, Froude-scaled for models: 0.017 s for a 3 m model), so
//!   `Δt ≤ T_e/60`, `Δt ≤ Δt_max` and a period holds a whole number of steps; see
//!   [`default_time_step`].
//! * Memory within a step: with `H_k = Σ_{j≥1} Δt w_j [K^v_j v_{k−j} + K^d_j x_{k−j}]` (the fixed
//!   past part of the trapezoid sum at t_k), stage 1 (t_n) uses `H_n`, stage 4 (t_{n+1}) `H_{n+1}`,
//!   stages 2–3 (t_n + Δt/2) the quadratic interpolation `(3H_{n+1} + 6H_n − H_{n−1})/8`; the
//!   τ ∈ [0, Δt] end weight `Δt/2 K(0)` always multiplies the stage value. One convolution per step.
//! * The history is a pre-allocated, mirrored ring buffer (each sample stored twice so the window
//!   of the last `len` samples is one contiguous slice). The step loop allocates nothing.
//! * Initialisation: the history for t ∈ [−t_m, 0] is the frequency-domain solution that the
//!   discretised model realises ([`CumminsModel::harmonic_response`]), so a linear regular-wave
//!   run is periodic from t = 0. Irregular seas start from rest with a `tanh(t/T_r)` ramp.
//! * Every step's state is checked; a non-finite value stops the run with [`SimError::NonFinite`].

use std::f64::consts::PI;
use std::sync::Arc;

use hydro_coeffs::hull::Hull;
use hydro_coeffs::response::FrequencyResponse;
use hydro_coeffs::strip::{RadiationMoments, StripModel, StripOptions};
use nalgebra::{Matrix2, Vector2};
use num_complex::Complex64 as C64;
use thiserror::Error;

use crate::hydrostatics::{HydrostaticsMode, PressureVariant, WettedSurface};
use crate::kernels::{KernelOptions, RadiationKernels};
use crate::model::{
    CumminsModel, ExcitationComponent, LinearRestoring, MemoryKernels, ModelError, Restoring,
    RestoringSample,
};
use crate::observe::{
    MotionStatistics, Observer, ObserverError, PeakStatistics, RunInfo, StatisticsError,
    StepSample, Summary,
};
use crate::wave::{
    ramp_factor, IrregularOptions, IrregularWave, RampedWave, RegularWave, Spectrum, Wave,
    WaveAmplitude, WaveError, WaveField,
};

/// Errors of a time-domain run.
#[derive(Debug, Error)]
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
    Kernels(String),
    /// The hydrostatics tables could not be built.
    #[error("hydrostatics: {0}")]
    Hydrostatics(String),
    /// The state became non-finite (the run is stopped, nothing is propagated).
    #[error("non-finite {field} = {value} at step {step} (t = {time} s)")]
    NonFinite {
        /// Step number (1-based).
        step: usize,
        /// Time [s].
        time: f64,
        /// Which quantity.
        field: &'static str,
        /// Its value.
        value: f64,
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

/// Default time step [s] for encounter period `encounter_period` [s] and ship length `lpp` [m]
/// (module docs): a whole number n ≥ 60 of steps per period, Δt ≤ 0.1 s · min(1, √(L/100)).
pub fn default_time_step(encounter_period: f64, lpp: f64) -> f64 {
    let dt_max = 0.1 * (lpp / 100.0).sqrt().min(1.0);
    let n = (encounter_period / dt_max).ceil().max(60.0);
    encounter_period / n
}

/// How the motion before t = 0 is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InitialCondition {
    /// At rest at x = 0 for t ≤ 0 (use with a ramp).
    Rest,
    /// Held at a displacement for t < 0 and released at t = 0 with zero velocity (free decay).
    Displaced {
        /// Heave [m].
        heave: f64,
        /// Pitch [rad].
        pitch: f64,
    },
    /// `x(t) = Re[ξ e^{iωt}]` for t ≤ 0.
    Harmonic {
        /// Frequency [rad/s].
        omega: f64,
        /// Complex amplitudes (heave m, pitch rad).
        xi: [C64; 2],
    },
    /// The frequency-domain solution of the discretised model for the (single-component) wave.
    FrequencyDomain,
    /// `x(t) = Re[ξ e^{st}]` for t ≤ 0 at a complex frequency s (e.g. a free mode from
    /// [`CumminsModel::free_mode`]: the run then continues that mode exactly).
    Mode {
        /// Laplace variable s = −σ + iω_d [1/s].
        s: C64,
        /// Complex amplitudes (heave m, pitch rad).
        xi: [C64; 2],
    },
}

/// Options of one run of an assembled model.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// Time step [s] (must equal the kernel step).
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Initial condition.
    pub initial: InitialCondition,
    /// Ramp time T_r [s] on excitation and elevation (0: none).
    pub ramp_time: f64,
    /// Compute steady-state peak statistics (requires ≥ `discard + analyse` encounter periods).
    pub statistics: bool,
    /// Leading encounter periods discarded by the statistics (≥ 5).
    pub discard_periods: usize,
    /// Minimum analysed periods (≥ 5).
    pub min_analysed_periods: usize,
    /// Frequency-domain reference amplitudes (strip theory) to put beside the peaks.
    pub reference: Option<[C64; 2]>,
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
        }
    }
}

/// Pre-allocated mirrored ring buffer of the last `len` states (x3, x5, v3, v5).
#[derive(Debug, Clone)]
pub struct History {
    len: usize,
    pos: usize,
    buf: [Vec<f64>; 4],
}

impl History {
    /// A history of `len` samples, all zero.
    pub fn new(len: usize) -> Self {
        History {
            len,
            pos: 0,
            buf: [
                vec![0.0; 2 * len],
                vec![0.0; 2 * len],
                vec![0.0; 2 * len],
                vec![0.0; 2 * len],
            ],
        }
    }

    /// Push the newest sample (x3, x5, v3, v5); the oldest is dropped.
    #[inline]
    pub fn push(&mut self, s: [f64; 4]) {
        if self.len == 0 {
            return;
        }
        self.pos = (self.pos + 1) % self.len;
        for (b, v) in self.buf.iter_mut().zip(s) {
            b[self.pos] = v;
            b[self.pos + self.len] = v;
        }
    }

    /// Window of component `c` (0: x3, 1: x5, 2: v3, 3: v5), oldest first, newest last.
    #[inline]
    pub fn window(&self, c: usize) -> &[f64] {
        &self.buf[c][self.pos + 1..self.pos + 1 + self.len]
    }
}

/// Past part of the convolution `H` for the current history (allocation-free).
#[inline]
fn convolve(model: &CumminsModel, h: &History) -> Vector2<f64> {
    let m = &model.memory;
    let n = m.len;
    if n == 0 {
        return Vector2::zeros();
    }
    let (x3, x5, v3, v5) = (h.window(0), h.window(1), h.window(2), h.window(3));
    let (pv, pd) = (&m.past_velocity, &m.past_displacement);
    let (a33, a35, a53, a55) = (&pv[0][..n], &pv[1][..n], &pv[2][..n], &pv[3][..n]);
    let (d33, d35, d53, d55) = (&pd[0][..n], &pd[1][..n], &pd[2][..n], &pd[3][..n]);
    let (x3, x5, v3, v5) = (&x3[..n], &x5[..n], &v3[..n], &v5[..n]);
    let (mut s3, mut s5) = (0.0, 0.0);
    for i in 0..n {
        s3 += a33[i] * v3[i] + a35[i] * v5[i] + d33[i] * x3[i] + d35[i] * x5[i];
        s5 += a53[i] * v3[i] + a55[i] * v5[i] + d53[i] * x3[i] + d55[i] * x5[i];
    }
    Vector2::new(s3, s5)
}

/// The RK4 integrator over an assembled model and a wave.
pub struct Integrator<'a> {
    model: &'a CumminsModel,
    wave: RampedWave<'a>,
    dt: f64,
    step: usize,
    x: Vector2<f64>,
    v: Vector2<f64>,
    history: History,
    h_prev: Vector2<f64>,
    h_cur: Vector2<f64>,
    h_next: Vector2<f64>,
    /// Acceleration and restoring sample at the current state (FSAL: stage 1 of the next step).
    a_cur: Vector2<f64>,
    rest_cur: RestoringSample,
}

impl<'a> Integrator<'a> {
    /// Set up the history and the state at t = 0. `initial` must not be `FrequencyDomain` (resolve
    /// it to `Harmonic` first, see [`simulate`]).
    pub fn new(
        model: &'a CumminsModel,
        wave: &'a dyn WaveField,
        dt: f64,
        initial: InitialCondition,
        ramp_time: f64,
    ) -> Result<Self, SimError> {
        if dt <= 0.0 || !dt.is_finite() {
            return Err(SimError::InvalidOption {
                field: "dt",
                value: dt,
                reason: "must be finite and > 0",
            });
        }
        if (model.memory.dt - dt).abs() > 1e-9 * dt {
            return Err(ModelError::KernelStep {
                kernel_dt: model.memory.dt,
                dt,
            }
            .into());
        }
        let state_at = |t: f64| -> [f64; 4] {
            match initial {
                InitialCondition::Rest | InitialCondition::FrequencyDomain => [0.0; 4],
                InitialCondition::Displaced { heave, pitch } => [heave, pitch, 0.0, 0.0],
                InitialCondition::Mode { s, xi } => {
                    let e = (s * t).exp();
                    [
                        (xi[0] * e).re,
                        (xi[1] * e).re,
                        (s * xi[0] * e).re,
                        (s * xi[1] * e).re,
                    ]
                }
                InitialCondition::Harmonic { omega, xi } => {
                    let e = C64::from_polar(1.0, omega * t);
                    let iw = C64::new(0.0, omega);
                    [
                        (xi[0] * e).re,
                        (xi[1] * e).re,
                        (iw * xi[0] * e).re,
                        (iw * xi[1] * e).re,
                    ]
                }
            }
        };
        let len = model.memory.len;
        let mut history = History::new(len);
        // Fill samples t_{−len−1} … t_{−2}; then H_{−1}; push t_{−1}: H_0; push t_0: H_1.
        let first = -(len as isize) - 1;
        for j in first..=-2 {
            history.push(state_at(j as f64 * dt));
        }
        let h_prev = convolve(model, &history);
        history.push(state_at(-dt));
        let h_cur = convolve(model, &history);
        let s0 = state_at(0.0);
        history.push(s0);
        let h_next = convolve(model, &history);
        let mut it = Integrator {
            model,
            wave: RampedWave { wave, ramp_time },
            dt,
            step: 0,
            x: Vector2::new(s0[0], s0[1]),
            v: Vector2::new(s0[2], s0[3]),
            history,
            h_prev,
            h_cur,
            h_next,
            a_cur: Vector2::zeros(),
            rest_cur: RestoringSample::default(),
        };
        let (a, r) = it.derivative(0.0, &it.x.clone(), &it.v.clone(), &it.h_cur.clone());
        it.a_cur = a;
        it.rest_cur = r;
        Ok(it)
    }

    /// Acceleration at time `t` for stage state (x, v) and past-memory part `h`.
    #[inline]
    fn derivative(
        &self,
        t: f64,
        x: &Vector2<f64>,
        v: &Vector2<f64>,
        h: &Vector2<f64>,
    ) -> (Vector2<f64>, RestoringSample) {
        let m = self.model;
        let ramp = ramp_factor(self.wave.ramp_time, t);
        let f_exc = if ramp == 0.0 {
            Vector2::zeros()
        } else {
            m.excitation_force(t) * ramp
        };
        let r = m.restoring.restoring(x[0], x[1], &self.wave, t);
        let mu = h + m.memory.velocity_end * v + m.memory.displacement_end * x;
        let a = m.acceleration(x, v, &f_exc, &Vector2::new(r.heave, r.pitch), &mu);
        (a, r)
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.step as f64 * self.dt
    }
    /// Current displacement (x3 [m], x5 [rad]).
    pub fn displacement(&self) -> Vector2<f64> {
        self.x
    }
    /// Current velocity.
    pub fn velocity(&self) -> Vector2<f64> {
        self.v
    }

    /// Advance one step of Δt (allocation-free).
    pub fn step(&mut self) -> Result<StepSample, SimError> {
        let dt = self.dt;
        let t = self.time();
        let (x, v) = (self.x, self.v);
        let h_mid = (self.h_next * 3.0 + self.h_cur * 6.0 - self.h_prev) * 0.125;
        let a1 = self.a_cur;
        let v1 = v;
        let x2 = x + v1 * (0.5 * dt);
        let v2 = v + a1 * (0.5 * dt);
        let (a2, _) = self.derivative(t + 0.5 * dt, &x2, &v2, &h_mid);
        let x3 = x + v2 * (0.5 * dt);
        let v3 = v + a2 * (0.5 * dt);
        let (a3, _) = self.derivative(t + 0.5 * dt, &x3, &v3, &h_mid);
        let x4 = x + v3 * dt;
        let v4 = v + a3 * dt;
        let (a4, _) = self.derivative(t + dt, &x4, &v4, &self.h_next);
        let xn = x + (v1 + v2 * 2.0 + v3 * 2.0 + v4) * (dt / 6.0);
        let vn = v + (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (dt / 6.0);
        self.step += 1;
        let time = self.time();
        check_finite(
            self.step,
            time,
            &[
                ("heave", xn[0]),
                ("pitch", xn[1]),
                ("heave velocity", vn[0]),
                ("pitch velocity", vn[1]),
            ],
        )?;
        self.x = xn;
        self.v = vn;
        self.history.push([xn[0], xn[1], vn[0], vn[1]]);
        self.h_prev = self.h_cur;
        self.h_cur = self.h_next;
        self.h_next = convolve(self.model, &self.history);
        let (a, r) = self.derivative(time, &xn, &vn, &self.h_cur);
        check_finite(
            self.step,
            time,
            &[
                ("heave acceleration", a[0]),
                ("pitch acceleration", a[1]),
                ("restoring heave force", r.heave),
                ("restoring pitch moment", r.pitch),
                ("wetted volume", r.wetted_volume),
            ],
        )?;
        self.a_cur = a;
        self.rest_cur = r;
        Ok(StepSample {
            step: self.step,
            time,
            heave: xn[0],
            pitch: xn[1],
            heave_velocity: vn[0],
            pitch_velocity: vn[1],
            wetted_volume: r.wetted_volume,
            wave_elevation_at_origin: self.wave.elevation(0.0, time),
            restoring_heave: r.heave,
            restoring_pitch: r.pitch,
            emerged_sections: r.emerged_sections,
            deck_immersed_sections: r.deck_immersed_sections,
        })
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
            reason: "THEORY §10 asks for ≥ 5 discarded and ≥ 5 analysed periods",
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
    // The discretised model's own periodic solution for the regular wave.
    let realised = if comps.len() == 1 && model.excitation.len() == 1 {
        Some(model.harmonic_response(model.excitation[0].omega_e, model.excitation[0].force)?)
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
    for _ in 0..options.steps {
        let s = integ.step()?;
        let (em, dk) = (s.emerged_sections > 0, s.deck_immersed_sections > 0);
        em_steps += em as usize;
        dk_steps += dk as usize;
        em_events += (em && !em_prev) as usize;
        dk_events += (dk && !dk_prev) as usize;
        (em_prev, dk_prev) = (em, dk);
        if options.statistics {
            peaks.observe(&s)?;
        }
        for o in observers.iter_mut() {
            o.observe(&s)?;
        }
    }
    let (heave, pitch, analysed, discarded) = if options.statistics {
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
    };
    for o in observers.iter_mut() {
        o.end(&summary)?;
    }
    Ok(summary)
}

/// The first non-finite value among `values` (named fields at `step`, `time`) as a typed error,
/// so NaN never propagates into the state (allocation-free: a slice of pairs on the stack).
fn check_finite(step: usize, time: f64, values: &[(&'static str, f64)]) -> Result<(), SimError> {
    match values.iter().find(|(_, v)| !v.is_finite()) {
        Some(&(field, value)) => Err(SimError::NonFinite {
            step,
            time,
            field,
            value,
        }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_buffer_window() {
        let mut h = History::new(3);
        for i in 1..=5 {
            h.push([i as f64, 0.0, 0.0, 0.0]);
        }
        assert_eq!(h.window(0), &[3.0, 4.0, 5.0]);
    }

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

// ---------------------------------------------------------------------------------------------
// Ship-level simulation: strip theory + kernels + hydrostatics → model → run.
// ---------------------------------------------------------------------------------------------

/// Restoring over the instantaneous wetted surface (THEORY §7), weight included, with the static
/// imbalance at rest in still water (hull-table precision, THEORY V15) removed so that x = 0 is the
/// equilibrium of both the linear and the nonlinear model.
#[derive(Debug, Clone)]
pub struct WettedRestoring {
    /// The hull tables.
    pub surface: Arc<WettedSurface>,
    /// Pressure variant.
    pub variant: PressureVariant,
    /// `WettedSurface::static_force()` [N, N·m], subtracted from every evaluation.
    pub static_imbalance: [f64; 2],
    linear: Matrix2<f64>,
}

impl WettedRestoring {
    /// Wrap `surface` with `variant`.
    pub fn new(surface: Arc<WettedSurface>, variant: PressureVariant) -> Self {
        let static_imbalance = surface.static_force();
        let linear = surface.linear_restoring();
        WettedRestoring {
            surface,
            variant,
            static_imbalance,
            linear,
        }
    }
}

impl Restoring for WettedRestoring {
    #[inline]
    fn restoring(&self, heave: f64, pitch: f64, wave: &dyn WaveField, t: f64) -> RestoringSample {
        let f = self
            .surface
            .restoring_force(heave, pitch, wave, t, self.variant);
        RestoringSample {
            heave: if f.non_finite_sections > 0 {
                f64::NAN
            } else {
                f.heave - self.static_imbalance[0]
            },
            pitch: f.pitch - self.static_imbalance[1],
            wetted_volume: f.wetted_volume,
            emerged_sections: f.emerged_sections,
            deck_immersed_sections: f.deck_immersed_sections,
        }
    }
    fn linear_restoring(&self) -> Matrix2<f64> {
        self.linear
    }
    fn mode_name(&self) -> &'static str {
        "nonlinear"
    }
}

/// A hull prepared once for any number of runs: strip-theory model, zero-speed radiation moments
/// on the kernel generator's recommended grid, and the wetted-surface tables.
pub struct ShipModel {
    /// The strip-theory model (its hull, mass and restoring matrices).
    pub strip: StripModel,
    /// Zero-speed radiation moments on [`KernelOptions::frequency_grid`].
    pub moments: RadiationMoments,
    /// Hydrostatic tables for the nonlinear mode.
    pub surface: Arc<WettedSurface>,
    /// Number of round-off-level negative damping values zeroed ([`clean_damping_noise`]).
    pub damping_noise_zeroed: usize,
    /// Frequency [rad/s] above which the damping data were dropped ([`trim_unreliable_damping`]).
    pub high_frequency_cut: Option<f64>,
}

impl std::fmt::Debug for ShipModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ShipModel")
            .field("hull", &self.strip.hull().name)
            .field("frequencies", &self.moments.omega.len())
            .finish()
    }
}

impl ShipModel {
    /// Build the strip model, solve the radiation moments on the recommended grid (in parallel)
    /// and tabulate the wetted surface.
    pub fn new(hull: &Hull, options: &StripOptions) -> Result<Self, SimError> {
        let strip = StripModel::new(hull, options)?;
        let moments = strip.radiation_moments(&moment_frequency_grid(hull.lpp, hull.g))?;
        Self::assemble(hull, strip, moments)
    }

    /// As [`ShipModel::new`] with precomputed radiation moments (for example read back from a
    /// file), cleaned in the same way.
    pub fn with_moments(
        hull: &Hull,
        options: &StripOptions,
        moments: RadiationMoments,
    ) -> Result<Self, SimError> {
        let strip = StripModel::new(hull, options)?;
        Self::assemble(hull, strip, moments)
    }

    fn assemble(
        hull: &Hull,
        strip: StripModel,
        mut moments: RadiationMoments,
    ) -> Result<Self, SimError> {
        let damping_noise_zeroed = clean_damping_noise(&mut moments);
        let high_frequency_cut = trim_unreliable_damping(&mut moments);
        let surface = WettedSurface::new(hull, strip.origin_x())
            .map_err(|e| SimError::Hydrostatics(e.to_string()))?;
        Ok(ShipModel {
            strip,
            moments,
            surface: Arc::new(surface),
            damping_noise_zeroed,
            high_frequency_cut,
        })
    }

    /// The hull.
    pub fn hull(&self) -> &Hull {
        self.strip.hull()
    }

    /// Kernel options for step `dt` (ship-scaled defaults, optional memory length override).
    pub fn kernel_options(&self, dt: f64, memory_length: Option<f64>) -> KernelOptions {
        let h = self.hull();
        let mut o = KernelOptions::for_ship(h.lpp, h.g, dt);
        // The close-fit solver removes irregular frequencies itself (interior lid), and the
        // generator's spike rejection was seen to flag the smooth low-frequency rise of the
        // tanker's B^(0) (0.024–0.145 rad/s) and replace it, which moved the rebuilt A55 by 6% at
        // 0.5 rad/s and broke TD = FD by 2.7%; so it is switched off here.
        o.spike_threshold = None;
        if let Some(tm) = memory_length {
            o.memory_length = tm;
        }
        o
    }

    /// Retardation kernels at speed `speed` [m/s] and step `dt` [s].
    pub fn kernels(
        &self,
        speed: f64,
        dt: f64,
        memory_length: Option<f64>,
    ) -> Result<RadiationKernels, SimError> {
        let options = self.kernel_options(dt, memory_length);
        // The kernel generator sums its parallel chunks with rayon's fold/reduce, whose grouping
        // depends on work stealing; on one thread the order is fixed, so the kernels (and every
        // result downstream) are bit-for-bit reproducible whatever the caller's thread count. The
        // transforms take milliseconds, so nothing is lost.
        let generate = || RadiationKernels::from_moments(&self.moments, speed, &options);
        let result = match single_thread_pool() {
            Some(pool) => pool.install(generate),
            None => generate(),
        };
        result.map_err(|e| SimError::Kernels(e.to_string()))
    }
}

/// Frequencies [rad/s] at which [`ShipModel::new`] solves the radiation moments: uniform steps
/// Δω = 0.2√(g/L) from Δω up to the kernel generator's ω_max (`OMEGA_MAX_NONDIM`·√(g/L)), i.e.
/// twice the generator's recommended step ([`KernelOptions::frequency_grid`]) and just inside its
/// echo limit Δω < 2π/t_m = 0.209√(g/L). B^(m)(ω) is smooth (irregular frequencies removed), so
/// the generator's piecewise-linear interpolant errs by about (Δω)²B''/8 ≈ 0.1% near the damping
/// peak, while the section solves, which dominate the set-up time, are halved. The TD-vs-RAO
/// tests measure what this costs at the run frequencies.
pub fn moment_frequency_grid(lpp: f64, g: f64) -> Vec<f64> {
    let scale = (g / lpp).sqrt();
    let n = (crate::kernels::OMEGA_MAX_NONDIM / 0.2).round() as usize;
    (1..=n).map(|i| 0.2 * i as f64 * scale).collect()
}

/// Relative size below which a negative even damping moment is treated as round-off noise.
pub const DAMPING_NOISE: f64 = 1e-6;

/// Set to zero the negative values of the even damping moments `B^(0)`, `B^(2)` whose magnitude
/// is below [`DAMPING_NOISE`] × max|B^(m)|: at high frequency deep sections radiate almost
/// nothing (b33 ∝ e^{−2KT}) and the close-fit solution there is round-off around zero, which the
/// kernel generator's passivity check (B^(0), B^(2) ≥ 0) would otherwise reject. Larger negative
/// values are left alone (and rejected downstream). Returns how many values were zeroed.
pub fn clean_damping_noise(moments: &mut RadiationMoments) -> usize {
    let mut count = 0;
    for m in [0usize, 2] {
        let max = moments
            .damping
            .iter()
            .map(|b| b[m].abs())
            .fold(0.0, f64::max);
        for b in moments.damping.iter_mut() {
            if b[m] < 0.0 && -b[m] <= DAMPING_NOISE * max {
                b[m] = 0.0;
                count += 1;
            }
        }
    }
    count
}

/// Drop the high-frequency end of the moments from the first frequency above the damping peak at
/// which an even damping moment `B^(0)` or `B^(2)` is negative (impossible physically: a passive
/// section radiates energy). Returns the last frequency kept [rad/s], or `None` if nothing was
/// dropped.
///
/// Why: at high frequency (KT ≫ 1) the deep sections radiate almost nothing and the close-fit
/// solutions there were seen to go wrong (tanker: B^(0) < 0 from 2.77 rad/s, values up to −40% of
/// the peak further up; containership from 3.13 rad/s). Beyond the kept range the kernel generator
/// extends B^(m) by its fitted power-law tail (kernels module), which is what THEORY §6.3 does
/// above ω_max anyway. At least 16 frequencies are always kept.
pub fn trim_unreliable_damping(moments: &mut RadiationMoments) -> Option<f64> {
    let n = moments.omega.len();
    let peak = (0..n)
        .max_by(|&a, &b| moments.damping[a][0].total_cmp(&moments.damping[b][0]))
        .unwrap_or(0);
    let bad = (peak..n).find(|&i| moments.damping[i][0] < 0.0 || moments.damping[i][2] < 0.0)?;
    let keep = bad.max(16).min(n);
    if keep == n {
        return None;
    }
    moments.omega.truncate(keep);
    moments.added_mass.truncate(keep);
    moments.damping.truncate(keep);
    moments.omega.last().copied()
}

/// A shared one-thread rayon pool for reproducible reductions (None if it cannot be built).
fn single_thread_pool() -> Option<&'static rayon::ThreadPool> {
    static POOL: std::sync::OnceLock<Option<rayon::ThreadPool>> = std::sync::OnceLock::new();
    POOL.get_or_init(|| rayon::ThreadPoolBuilder::new().num_threads(1).build().ok())
        .as_ref()
}

/// The incident wave of a simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WaveSpec {
    /// Regular head wave of length `lambda_over_l · Lpp`.
    Regular {
        /// λ/L [–].
        lambda_over_l: f64,
        /// Amplitude or steepness (default H/λ = 1/40).
        amplitude: WaveAmplitude,
    },
    /// Regular head wave of earth-frame frequency `omega0` [rad/s].
    RegularFrequency {
        /// ω0 [rad/s].
        omega0: f64,
        /// Amplitude or steepness.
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
/// Defaults: hull speed, H/λ = 1/40, nonlinear hydrostatics (the paper's model) with the paper's
/// pressure variant, memory on, Δt from [`default_time_step`], duration 30 encounter periods for
/// regular waves (the first `max(5, ⅓)` discarded, the rest analysed) and 3 h for irregular seas
/// (tanh ramp over 3 peak encounter periods, no peak statistics).
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Forward speed U [m/s].
    pub speed: f64,
    /// Incident wave.
    pub wave: WaveSpec,
    /// Linear or nonlinear hydrostatics.
    pub hydrostatics: HydrostaticsMode,
    /// Pressure split of the nonlinear mode.
    pub variant: PressureVariant,
    /// Time step [s]; `None` → [`default_time_step`].
    pub dt: Option<f64>,
    /// Duration [s]; `None` → 30 encounter periods (regular) or 3 h (irregular).
    pub duration: Option<f64>,
    /// Memory convolution on (default) or off (K ≡ 0, for the V10 energy check).
    pub memory: bool,
    /// Kernel memory length override [s].
    pub memory_length: Option<f64>,
    /// Initial condition; `None` → frequency-domain history (regular) or rest (irregular).
    pub initial: Option<InitialCondition>,
    /// Leading periods discarded by the statistics; `None` → max(5, periods/3).
    pub discard_periods: Option<usize>,
    /// Ramp time [s]; `None` → 0 (regular) or 3 peak encounter periods (irregular).
    pub ramp_time: Option<f64>,
    /// Steady-state peak statistics; `None` → on for regular waves, off for irregular seas.
    pub statistics: Option<bool>,
}

impl Simulation {
    /// A regular-wave run at λ/L with defaults (module docs), at speed `speed` [m/s].
    pub fn regular(speed: f64, lambda_over_l: f64) -> Self {
        Simulation {
            speed,
            wave: WaveSpec::Regular {
                lambda_over_l,
                amplitude: WaveAmplitude::default(),
            },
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
        }
    }

    /// Set the wave amplitude/steepness of a regular wave (no effect on irregular seas).
    pub fn with_amplitude(mut self, a: WaveAmplitude) -> Self {
        match &mut self.wave {
            WaveSpec::Regular { amplitude, .. } | WaveSpec::RegularFrequency { amplitude, .. } => {
                *amplitude = a
            }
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
    /// Set the time step [s].
    pub fn with_dt(mut self, dt: f64) -> Self {
        self.dt = Some(dt);
        self
    }
    /// Set the duration [s].
    pub fn with_duration(mut self, duration: f64) -> Self {
        self.duration = Some(duration);
        self
    }

    /// Assemble the model and run options for `ship` without running.
    pub fn prepare(&self, ship: &ShipModel) -> Result<PreparedRun, SimError> {
        let hull = ship.hull();
        let g = hull.g;
        if !self.speed.is_finite() || self.speed < 0.0 {
            return Err(SimError::InvalidOption {
                field: "speed",
                value: self.speed,
                reason: "must be finite and ≥ 0 (head seas)",
            });
        }
        let wave = match self.wave {
            WaveSpec::Regular {
                lambda_over_l,
                amplitude,
            } => Wave::Regular(RegularWave::from_length_ratio(
                lambda_over_l,
                hull.lpp,
                self.speed,
                g,
                amplitude,
            )?),
            WaveSpec::RegularFrequency { omega0, amplitude } => Wave::Regular(
                RegularWave::from_frequency(omega0, self.speed, g, amplitude)?,
            ),
            WaveSpec::Irregular { spectrum, options } => {
                Wave::Irregular(IrregularWave::new(spectrum, self.speed, g, options)?)
            }
        };
        let omega_e = wave.characteristic_encounter_frequency();
        let period = 2.0 * PI / omega_e;
        let irregular = matches!(wave, Wave::Irregular(_));
        let dt = match self.dt {
            Some(dt) if dt > 0.0 && dt.is_finite() => dt,
            Some(dt) => {
                return Err(SimError::InvalidOption {
                    field: "dt",
                    value: dt,
                    reason: "must be finite and > 0",
                })
            }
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
        let duration = match self.duration {
            Some(d) if d > 0.0 && d.is_finite() => d,
            Some(d) => {
                return Err(SimError::InvalidOption {
                    field: "duration",
                    value: d,
                    reason: "must be finite and > 0",
                })
            }
            None if irregular => 3.0 * 3600.0,
            None => 30.0 * period,
        };
        let steps = (duration / dt * (1.0 + 1e-12)).floor().max(1.0) as usize;
        let kernels = ship.kernels(self.speed, dt, self.memory_length)?;
        // Linear excitation per component from strip theory (FK + diffraction).
        let omegas: Vec<f64> = wave.components().iter().map(|c| c.omega0).collect();
        let responses = ship.strip.frequency_response(&omegas, self.speed)?;
        let nonlinear = self.hydrostatics == HydrostaticsMode::Nonlinear;
        let excitation: Vec<ExcitationComponent> = wave
            .components()
            .iter()
            .zip(&responses)
            .map(|(c, r)| {
                let x = if nonlinear {
                    ship.surface
                        .excitation_for(self.variant, r.excitation, r.wavenumber)
                } else {
                    r.excitation
                };
                ExcitationComponent::from_wave(c, x)
            })
            .collect();
        let restoring: Box<dyn Restoring> = if nonlinear {
            Box::new(WettedRestoring::new(ship.surface.clone(), self.variant))
        } else {
            Box::new(LinearRestoring {
                stiffness: ship.strip.restoring(),
                displaced_volume: ship.surface.displaced_volume(),
                rho_g: hull.rho * g,
            })
        };
        let memory = if self.memory {
            MemoryKernels::from_radiation_kernels(&kernels, dt)?
        } else {
            MemoryKernels::none(dt)
        };
        let model = CumminsModel::new(
            ship.strip.mass_matrix(),
            kernels.added_mass_inf,
            kernels.damping_inf,
            kernels.restoring,
            memory,
            restoring,
            excitation,
        )?;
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
        let (reference, fd) = match (&wave, responses.first()) {
            (Wave::Regular(w), Some(r)) => (
                Some([r.motion[0] * w.amplitude(), r.motion[1] * w.amplitude()]),
                Some(r.clone()),
            ),
            _ => (None, None),
        };
        options.reference = reference;
        Ok(PreparedRun {
            model,
            wave,
            options,
            kernels,
            frequency_response: fd,
            responses,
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

/// An assembled run (model, wave, options), inspectable before it is run.
pub struct PreparedRun {
    /// The equations of motion.
    pub model: CumminsModel,
    /// The incident wave.
    pub wave: Wave,
    /// Step, duration, initial condition, statistics.
    pub options: RunOptions,
    /// The kernels used (also when memory is off, for reference).
    pub kernels: RadiationKernels,
    /// Strip-theory frequency response of a regular wave (per unit amplitude).
    pub frequency_response: Option<FrequencyResponse>,
    /// Strip-theory frequency responses (per unit amplitude) of every wave component, in the
    /// order of `wave.components()`.
    pub responses: Vec<FrequencyResponse>,
}

impl PreparedRun {
    /// Run, streaming to `observers`.
    pub fn run(&self, observers: &mut [&mut dyn Observer]) -> Result<Summary, SimError> {
        simulate(&self.model, &self.wave, &self.options, observers)
    }
}
