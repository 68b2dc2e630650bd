//! Settings of the kernel generator and the ship-scaled defaults.

use super::KernelError;

/// Non-dimensional default memory length `t_m·√(g/L)`; 30 gives 127 s for the 175 m S-175.
pub const MEMORY_LENGTH_NONDIM: f64 = 30.0;
/// Non-dimensional default highest frequency `ω_max·√(L/g)`; 15 gives 3.55 rad/s for the S-175.
pub const OMEGA_MAX_NONDIM: f64 = 15.0;
/// Non-dimensional default frequency step `Δω·√(L/g)`; 0.1 gives 0.024 rad/s for the S-175.
pub const D_OMEGA_NONDIM: f64 = 0.1;

/// Settings of the kernel generator.
///
/// Frequencies in rad/s (encounter frequency), times in s. [`KernelOptions::for_ship`] scales the
/// frequency and time settings with `√(L/g)` so that a 3 m model and a 175 m ship are treated alike.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct KernelOptions {
    /// Kernel sampling step \[s\]; must equal the simulation time step.
    pub dt: f64,
    /// Memory length t_m \[s\]: kernels are zero beyond the first sample at or after t_m.
    pub memory_length: f64,
    /// Highest frequency of the recommended grid \[rad/s\].
    pub omega_max: f64,
    /// Step of the recommended uniform grid \[rad/s\]; also its lowest frequency.
    pub d_omega: f64,
    /// Fraction of the data's frequency range (at its top) used for the tail regression (0.2).
    pub tail_fit_fraction: f64,
    /// The fitted tail is integrated from ω_N to `min(tail_extent·ω_N, π/dt)` (default 20).
    pub tail_extent: f64,
    /// Irregular-frequency spike rejection threshold (default `Some(0.15)`, `None` disables); see
    /// the module documentation. A data point whose damping moment deviates from a robust local
    /// line through its neighbours by more than this fraction of the local level is replaced.
    pub spike_threshold: Option<f64>,
    /// Number of geometric segments of the tail quadrature (256; ratio 1000^(1/256) = 1.027 per segment).
    pub tail_segments: usize,
}

impl Default for KernelOptions {
    /// Full-scale defaults for a 175 m ship with a 0.05 s time step.
    fn default() -> Self {
        Self::for_ship(175.0, 9.81, 0.05)
    }
}

impl KernelOptions {
    /// Options scaled with the ship: `t_m = 30√(L/g)`, `ω_max = 15√(g/L)`, `Δω = 0.1√(g/L)`.
    ///
    /// `lpp` \[m\], `g` \[m/s²\], `dt` the simulation time step \[s\]. For the S-175 (L = 175 m) this
    /// gives t_m = 127 s, ω_max = 3.55 rad/s (KT ≈ 12), Δω = 0.0237 rad/s (docs/theory.md §6.3: t_m ≥
    /// 100 s at full scale, Δω ≤ 0.02–0.05 rad/s); for a 3 m model t_m = 16.6 s, ω_max = 27 rad/s.
    /// ω_max is below docs/theory.md's 6–8 rad/s to keep the section solves cheap (their cost grows with
    /// frequency); the fitted tail carries the rest. For the S-175, doubling ω_max to 7.1 rad/s
    /// changes the A(ω), B(ω) realised at the run frequencies by < 0.05% of their maxima and
    /// K^(0) by 0.8% of max|K^(0)|, but K^(1), K^(2) near t = 0 by 6% and 3% (slowly decaying
    /// moments; see `tests/validation/kernels_s175.rs`). Invalid arguments are reported by
    /// [`KernelOptions::validate`].
    pub fn for_ship(lpp: f64, g: f64, dt: f64) -> Self {
        let time_scale = (lpp / g).sqrt();
        Self {
            dt,
            memory_length: MEMORY_LENGTH_NONDIM * time_scale,
            omega_max: OMEGA_MAX_NONDIM / time_scale,
            d_omega: D_OMEGA_NONDIM / time_scale,
            tail_fit_fraction: 0.2,
            tail_extent: 20.0,
            spike_threshold: Some(0.15),
            tail_segments: 256,
        }
    }

    /// Check every field (finite, positive, consistent); the first violation is returned.
    pub fn validate(&self) -> Result<(), KernelError> {
        let invalid =
            |field: &'static str, value: f64, reason: &'static str| KernelError::InvalidOption {
                field,
                value,
                reason,
            };
        let positive = |field: &'static str, value: f64| match value.is_finite() && value > 0.0 {
            true => Ok(()),
            false => Err(invalid(field, value, "must be positive and finite")),
        };
        positive("dt", self.dt)?;
        positive("memory_length", self.memory_length)?;
        positive("omega_max", self.omega_max)?;
        positive("d_omega", self.d_omega)?;
        if self.memory_length < self.dt {
            return Err(invalid(
                "memory_length",
                self.memory_length,
                "must be at least one time step dt",
            ));
        }
        if self.d_omega * 4.0 > self.omega_max {
            return Err(invalid(
                "d_omega",
                self.d_omega,
                "must be at most omega_max / 4 (a grid needs several points)",
            ));
        }
        if !(self.tail_fit_fraction > 0.0 && self.tail_fit_fraction < 1.0) {
            return Err(invalid(
                "tail_fit_fraction",
                self.tail_fit_fraction,
                "must lie strictly between 0 and 1",
            ));
        }
        if !(self.tail_extent.is_finite() && self.tail_extent > 1.0) {
            return Err(invalid(
                "tail_extent",
                self.tail_extent,
                "must be finite and greater than 1",
            ));
        }
        if let Some(t) = self.spike_threshold {
            if !(t.is_finite() && t > 0.0) {
                return Err(invalid(
                    "spike_threshold",
                    t,
                    "must be positive and finite (or None to disable)",
                ));
            }
        }
        if self.tail_segments < 8 {
            return Err(invalid(
                "tail_segments",
                self.tail_segments as f64,
                "must be at least 8",
            ));
        }
        Ok(())
    }

    /// Recommended frequencies \[rad/s\] for `StripModel::radiation_moments`: the uniform grid
    /// `Δω, 2Δω, …, ω_max` (ω = 0 is added by the generator as B = 0). Empty if the options are
    /// invalid (see [`KernelOptions::validate`]).
    pub fn frequency_grid(&self) -> Vec<f64> {
        if self.validate().is_err() {
            return Vec::new();
        }
        let n = (self.omega_max / self.d_omega).round() as usize;
        (1..=n).map(|k| k as f64 * self.d_omega).collect()
    }

    /// Number of kernel samples, `⌈t_m/dt⌉ + 1` (t = 0 included).
    pub fn samples(&self) -> usize {
        (self.memory_length / self.dt - 1e-9).ceil().max(1.0) as usize + 1
    }
}
