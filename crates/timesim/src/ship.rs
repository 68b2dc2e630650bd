//! The ship model: a hull prepared once for any number of runs — strip-theory coefficients, the
//! zero-speed radiation moments the kernels are built from, and the wetted-surface tables of the
//! nonlinear restoring (docs/theory.md §3, §6, §7).

use std::sync::Arc;

use hydro_coeffs::hull::Hull;
use hydro_coeffs::response::FrequencyResponse;
use hydro_coeffs::strip::{RadiationMoments, StripModel, StripOptions};
use hydro_coeffs::waves::WaveFrequency;
use nalgebra::Matrix2;
use num_complex::Complex64 as C64;

use crate::error::SimError;
use crate::hydrostatics::{
    HydrostaticForce, IncidentPressureTables, Lookup, Pose, PressureVariant, StationPhases,
    WettedSurface,
};
use crate::kernels::{KernelOptions, RadiationKernels};
use crate::model::{Restoring, RestoringAt, RestoringSample};
use crate::wave::{Wave, WaveComponent};

/// Restoring over the instantaneous wetted surface (docs/theory.md §7), weight included, with the static
/// imbalance at rest in still water (hull-table precision, docs/theory.md V15) removed so that x = 0 is the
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
    /// Variant F's tables for the run's wave components (`None`: computed on the fly).
    tables: Option<IncidentPressureTables>,
    /// The stations' spatial phases of the run's wave components (elevation by rotation).
    phases: Option<StationPhases>,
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
            tables: None,
            phases: None,
        }
    }

    /// Build the stations' spatial phases of the components of `wave` and, for Variant F, its
    /// incident-pressure tables (once per run).
    pub fn with_wave(mut self, wave: &Wave) -> Result<Self, SimError> {
        self.phases = Some(self.surface.station_phases(wave.components()));
        if self.variant == PressureVariant::FroudeKrylov {
            let ks: Vec<f64> = wave.components().iter().map(|c| c.wavenumber).collect();
            self.tables = Some(self.surface.incident_pressure_tables(&ks)?);
        }
        Ok(self)
    }
}

impl WettedRestoring {
    /// The sample of a force evaluation, static imbalance removed (NaN heave if a section's
    /// immersion was not finite, so that the integrator stops with a typed error).
    #[inline]
    fn sample(&self, f: HydrostaticForce) -> RestoringSample {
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
}

impl Restoring for WettedRestoring {
    #[inline]
    fn restoring(&self, at: &RestoringAt<'_>) -> RestoringSample {
        let pose = Pose::new(at.heave, at.pitch, at.wave, at.t);
        let lookup = match (&self.phases, at.phase) {
            (Some(phases), Some(phase)) => Lookup::Phased {
                tables: self.tables.as_ref(),
                phases,
                phase,
            },
            _ => self.tables.as_ref().map_or(Lookup::Direct, Lookup::Tables),
        };
        self.sample(self.surface.restoring_force_at(pose, self.variant, lookup))
    }
    fn linear_restoring(&self) -> Matrix2<f64> {
        self.linear
    }
    fn mode_name(&self) -> &'static str {
        "nonlinear"
    }
    fn linear_wave_force(&self, c: &WaveComponent) -> [C64; 2] {
        let per_unit = match self.variant {
            PressureVariant::Paper => return [C64::new(0.0, 0.0); 2],
            PressureVariant::Buoyancy => self.surface.long_wave_froude_krylov(c.wavenumber),
            PressureVariant::FroudeKrylov => self.surface.incident_froude_krylov(c.wavenumber),
        };
        let a = C64::from_polar(c.amplitude, c.phase);
        [a * per_unit[0], a * per_unit[1]]
    }
}

/// A hull prepared once for any number of runs: strip-theory model, zero-speed radiation moments
/// on the kernel generator's recommended grid, and the wetted-surface tables.
///
/// The parts are private behind getters: the moments and the tables are derived from the strip
/// model's hull, so replacing one alone would leave the model inconsistent.
pub struct ShipModel {
    strip: StripModel,
    moments: RadiationMoments,
    surface: Arc<WettedSurface>,
    damping_noise_zeroed: usize,
    high_frequency_cut: Option<f64>,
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
    /// The strip-theory model (its hull, mass and restoring matrices).
    pub fn strip(&self) -> &StripModel {
        &self.strip
    }

    /// Zero-speed radiation moments on [`KernelOptions::frequency_grid`].
    pub fn moments(&self) -> &RadiationMoments {
        &self.moments
    }

    /// Hydrostatic tables for the nonlinear mode.
    pub fn surface(&self) -> &Arc<WettedSurface> {
        &self.surface
    }

    /// Number of round-off-level negative damping values zeroed ([`clean_damping_noise`]).
    pub fn damping_noise_zeroed(&self) -> usize {
        self.damping_noise_zeroed
    }

    /// Frequency \[rad/s\] above which the damping data were dropped
    /// ([`trim_unreliable_damping`]).
    pub fn high_frequency_cut(&self) -> Option<f64> {
        self.high_frequency_cut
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

    /// As [`ShipModel::new`] with the default strip-theory options.
    pub fn from_hull(hull: &Hull) -> Result<Self, SimError> {
        Self::new(hull, &StripOptions::default())
    }

    /// Strip-theory responses per unit wave amplitude (RAOs, phases, coefficients) at the waves
    /// `waves` and forward speed `speed` [m/s], e.g. `ship.rao(&waves, ship.hull().speed)`; see
    /// [`FrequencyResponse::heave_rao`] and [`FrequencyResponse::pitch_rao`].
    pub fn rao(
        &self,
        waves: &[WaveFrequency],
        speed: f64,
    ) -> Result<Vec<FrequencyResponse>, SimError> {
        let h = self.hull();
        let omegas: Vec<f64> = waves.iter().map(|w| w.omega0(h.lpp, h.g)).collect();
        Ok(self.strip.frequency_response(&omegas, speed)?)
    }

    /// As [`ShipModel::new`] from a strip model already built, for example with its section
    /// frequency tables read back from a cache ([`StripModel::with_frequency_tables`]): the
    /// radiation moments are then interpolated, nothing is solved.
    pub fn from_strip(strip: StripModel) -> Result<Self, SimError> {
        let hull = strip.hull().clone();
        let moments = strip.radiation_moments(&moment_frequency_grid(hull.lpp, hull.g))?;
        Self::assemble(&hull, strip, moments)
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
        let surface = WettedSurface::new(hull, strip.origin_x())?;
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

    /// Retardation kernels at speed `speed` [m/s] and step `dt` \[s\].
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
        let result = SINGLE_THREAD_POOL.with(|pool| match pool {
            Some(pool) => pool.install(generate),
            None => generate(),
        });
        Ok(result?)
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
/// extends B^(m) by its fitted power-law tail (kernels module), which is what docs/theory.md §6.3 does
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

thread_local! {
    /// A one-thread rayon pool per calling thread for reproducible reductions (None if it cannot
    /// be built): per thread, so that the runs of a parallel sweep, each generating its kernels
    /// at its own time step, do not queue for one shared pool (they did: a 30-point sweep ran
    /// its kernel generations one after another).
    static SINGLE_THREAD_POOL: Option<rayon::ThreadPool> =
        rayon::ThreadPoolBuilder::new().num_threads(1).build().ok();
}
