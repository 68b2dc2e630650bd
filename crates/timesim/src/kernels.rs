//! Retardation kernels and constant radiation matrices from the zero-speed moments (THEORY §6.2).
//! OWNER: kernel helper.
//!
//! # Model
//!
//! The radiation force on the hull in the time domain is (THEORY §6.2, index order (heave, pitch) =
//! (3, 5), x3 in m positive up, x5 in rad positive bow down, `e^{+iωt}`)
//!
//! ```text
//! F^R(t) = −A∞ ẍ − B∞ ẋ − C^R x − ∫₀^{t_m} K^v(τ) ẋ(t−τ) dτ − ∫₀^{t_m} K^d(τ) x(t−τ) dτ
//! ```
//!
//! with, from the zero-speed sectional moments `A^(m)`, `B^(m)` (m = 0, 1, 2, about O) and the speed U:
//!
//! ```text
//! A∞  = [[A0∞, −A1∞], [−A1∞, A2∞]]      B∞ = [[0, U·A0∞], [−U·A0∞, 0]]      C^R = [[0, 0], [0, −U²·A0∞]]
//! K^v = [[K0, −K1], [−K1, K2]]          K^d = [[0, U·K0], [−U·K0, −U²·Λ]]
//! K^(m)(t) = (2/π) ∫₀^∞ B^(m)(ω) cos ωt dω,     Λ(t) = ∫₀ᵗ K0 = (2/π) ∫₀^∞ B^(0)(ω)/ω · sin ωt dω
//! ```
//!
//! This is an exact image of the Salvesen–Tuck–Faltinsen table without end terms (THEORY §3): every
//! kernel comes from a zero-speed damping moment, which vanishes linearly at ω → 0, so no
//! low-frequency cut-off is needed (the `U²B^(0)/ω²` part of B55 is carried by Λ).
//!
//! # Numerical recipe (THEORY §6.3)
//!
//! * **Frequency data.** `B^(m)(ω)` is given on any strictly ascending grid ω₁ < … < ω_N (the
//!   recommended one is [`KernelOptions::frequency_grid`]). It is extended linearly to `B = 0` at
//!   ω = 0 and interpolated linearly between the nodes.
//! * **Irregular-frequency spikes.** Residual irregular frequencies of the sectional solver (e.g.
//!   those a rigid interior lid reintroduces at high KT) show up as isolated spikes of a few grid
//!   points, sometimes with negative damping. Unless [`KernelOptions::spike_threshold`] is `None`,
//!   each point is compared with a Theil–Sen line (median of pairwise slopes; robust to ~29 %
//!   outliers) through up to 12 unflagged neighbours (±6 points, the exact B(0) = 0 included);
//!   the worst point whose deviation exceeds the threshold (default 15 %) of the local level
//!   (max |B| over the neighbours) is
//!   flagged, and the search repeats (detection on B^(0) and B^(2); the odd B^(1) may be near zero
//!   and change sign). The flagged points of all three moments are replaced by their
//!   lines and listed in [`KernelReport::rejected_frequencies`]. Runs of more than 6 adjacent
//!   flagged points are not spikes and are kept as they are (a wide band of negative damping is
//!   then reported by the passivity check instead of being hidden). Smooth damping curves deviate
//!   from such a line by about 2 % at most (curvature at the peak), so genuine data are kept.
//!   Passivity is checked after this step.
//! * **High-frequency tail.** Beyond ω_N, `B^(m)(ω) ≈ c ω^{-n}`. The exponent n is found by
//!   least-squares regression of `ln|B|` on `ln ω` over the last [`KernelOptions::tail_fit_fraction`]
//!   (default 20 %) of the frequency range; the factor c is then set so that the tail is continuous
//!   with the last data point (a jump at ω_N would put a spurious `sin(ω_N t)/t` ripple into K).
//!   If the moment changes sign inside the fit window (possible for the odd moment B^(1)) the
//!   exponent of B^(0) is used. The exponent must be positive (a decaying tail): a
//!   [`KernelError::TailFit`] is returned if it is not. The tail is integrated out to
//!   `ω_end = min(tail_extent·ω_N, π/dt)` (default `tail_extent` = 20, as THEORY §6.3 suggests) on
//!   a geometric grid of `tail_segments` (256) nodes, where the linear interpolant of `ω^{-n}` is
//!   within `n²·1.4e-5` of it; what lies beyond is neglected and reported
//!   ([`KernelReport::neglected_tail`]). The cap at the Nyquist frequency π/dt is deliberate: the
//!   kernels are sampled at dt, so damping above π/dt cannot be represented by the discrete
//!   convolution and would only alias back onto low frequencies as a constant offset of B
//!   (`Σ_k B(2πk/dt)`), which at speed is amplified by U/ω² in A35, A53. The sampled kernels are
//!   therefore those of the damping band-limited to ω_end. Strip-theory moments decay slowly
//!   (the shallow end sections keep radiating at high frequency; the S-175's fitted exponents are
//!   about 1.4–2), so K near t = 0 depends on this tail while the rebuilt A, B at the frequencies
//!   of the runs hardly do.
//! * **Transform.** The integrals over ω are evaluated *exactly* for the piecewise-linear
//!   interpolant (Filon-type quadrature: on a segment of centre ω̄ and half-width h,
//!   `∫(f̄ + s(ω−ω̄)) cos ωt dω = 2h[f̄ cos ω̄t · sinc(ht) − s h sin ω̄t · j₁(ht)]`), so the integrand's
//!   oscillation at large t costs no accuracy. Λ uses the piecewise-linear interpolant of `B^(0)/ω`
//!   (equal to the constant `B^(0)(ω₁)/ω₁` on the first segment, where B is linear).
//! * **Sampling and truncation.** The kernels are sampled at `t_j = j·dt`, j = 0…n with
//!   `n = ⌈t_m/dt⌉`, dt the simulation step, and are zero beyond `t_n ≥ t_m`. Strip-theory K0 decays
//!   like `−(2β/π)/t²` and Λ only like `(2β/π)/t` (β = ρ∫b²dx), so t_m must be long: the default is
//!   `t_m = 30·√(L/g)` (127 s for the S-175, 16.6 s for a 3 m model). The truncation error of the
//!   rebuilt B55, A55 at speed is about `2/(π ω t_m)` of their `U²/ω²` part.
//! * **What the discrete model realises.** The simulator evaluates the memory integrals by the
//!   trapezoidal rule `dt Σ_j w_j K(t_j) ẋ(t − t_j)` with `w_0 = w_n = ½`, `w_j = 1` otherwise.
//!   [`RadiationKernels::rebuild`] returns the A(ω), B(ω) of *that* sum, including truncation and
//!   sampling (aliasing) effects, so a history filled with the rebuilt frequency-domain solution is
//!   an exact periodic solution of the discrete model.

use hydro_coeffs::strip::RadiationMoments;
use nalgebra::Matrix2;
use num_complex::Complex64;
use rayon::prelude::*;
use std::f64::consts::PI;
use thiserror::Error;

/// Errors of the kernel generator. Every variant names the offending field and value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum KernelError {
    /// A [`KernelOptions`] field is out of range or not finite.
    #[error("kernel options: `{field}` = {value} is invalid: {reason}")]
    InvalidOption {
        /// Field name.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// The frequency grid of the moments is unusable.
    #[error("radiation moments: frequency grid invalid at index {index} (omega = {value} rad/s): {reason}")]
    BadGrid {
        /// Index into `RadiationMoments::omega`.
        index: usize,
        /// Offending frequency \[rad/s\].
        value: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// A per-frequency table does not have one row per frequency.
    #[error(
        "radiation moments: `{field}` has {len} rows, expected {expected} (one per frequency)"
    )]
    LengthMismatch {
        /// Field name.
        field: &'static str,
        /// Rows found.
        len: usize,
        /// Rows expected.
        expected: usize,
    },
    /// NaN or infinity in the input.
    #[error("non-finite value in `{field}` at index {index}: {value}")]
    NonFinite {
        /// Field name (with the moment index where relevant).
        field: &'static str,
        /// Index of the frequency (or 0 for scalars).
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// B^(0) or B^(2) is negative: the kernel would not be passive.
    #[error("negative damping moment B^({moment}) = {value} at omega = {omega} rad/s: passivity requires B^(0), B^(2) >= 0")]
    NegativeDamping {
        /// Moment index m (0 or 2).
        moment: usize,
        /// Frequency \[rad/s\].
        omega: f64,
        /// Offending value.
        value: f64,
    },
    /// The high-frequency tail `c ω^{-n}` could not be fitted with n > 1.
    #[error("high-frequency tail of B^({moment}): fitted exponent n = {exponent} ({reason})")]
    TailFit {
        /// Moment index m.
        moment: usize,
        /// Fitted exponent (NaN if none could be fitted).
        exponent: f64,
        /// What went wrong.
        reason: &'static str,
    },
    /// The forward speed is not finite.
    #[error("speed U = {0} m/s is not finite")]
    InvalidSpeed(f64),
    /// `rebuild` needs a positive, finite frequency.
    #[error("rebuild frequency omega = {0} rad/s must be positive and finite")]
    InvalidFrequency(f64),
}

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
    /// gives t_m = 127 s, ω_max = 3.55 rad/s (KT ≈ 12), Δω = 0.0237 rad/s (THEORY §6.3: t_m ≥
    /// 100 s at full scale, Δω ≤ 0.02–0.05 rad/s); for a 3 m model t_m = 16.6 s, ω_max = 27 rad/s.
    /// ω_max is below THEORY's 6–8 rad/s to keep the section solves cheap (their cost grows with
    /// frequency); the fitted tail carries the rest. For the S-175, doubling ω_max to 7.1 rad/s
    /// changes the A(ω), B(ω) realised at the run frequencies by < 0.05% of their maxima and
    /// K^(0) by 0.8% of max|K^(0)|, but K^(1), K^(2) near t = 0 by 6% and 3% (slowly decaying
    /// moments; see `tests/kernels_s175.rs`). Invalid arguments are reported by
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
        let positive = |field: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(KernelError::InvalidOption {
                    field,
                    value,
                    reason: "must be positive and finite",
                })
            }
        };
        positive("dt", self.dt)?;
        positive("memory_length", self.memory_length)?;
        positive("omega_max", self.omega_max)?;
        positive("d_omega", self.d_omega)?;
        if self.memory_length < self.dt {
            return Err(KernelError::InvalidOption {
                field: "memory_length",
                value: self.memory_length,
                reason: "must be at least one time step dt",
            });
        }
        if self.d_omega * 4.0 > self.omega_max {
            return Err(KernelError::InvalidOption {
                field: "d_omega",
                value: self.d_omega,
                reason: "must be at most omega_max / 4 (a grid needs several points)",
            });
        }
        if !(self.tail_fit_fraction > 0.0 && self.tail_fit_fraction < 1.0) {
            return Err(KernelError::InvalidOption {
                field: "tail_fit_fraction",
                value: self.tail_fit_fraction,
                reason: "must lie strictly between 0 and 1",
            });
        }
        if !(self.tail_extent.is_finite() && self.tail_extent > 1.0) {
            return Err(KernelError::InvalidOption {
                field: "tail_extent",
                value: self.tail_extent,
                reason: "must be finite and greater than 1",
            });
        }
        if let Some(t) = self.spike_threshold {
            if !(t.is_finite() && t > 0.0) {
                return Err(KernelError::InvalidOption {
                    field: "spike_threshold",
                    value: t,
                    reason: "must be positive and finite (or None to disable)",
                });
            }
        }
        if self.tail_segments < 8 {
            return Err(KernelError::InvalidOption {
                field: "tail_segments",
                value: self.tail_segments as f64,
                reason: "must be at least 8",
            });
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

/// Fitted high-frequency tail `B^(m)(ω) ≈ coefficient · ω^{-exponent}` for ω > `omega_start`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TailFit {
    /// Moment index m of `B^(m)`.
    pub moment: usize,
    /// Decay exponent n (> 1).
    pub exponent: f64,
    /// Factor c \[kg·m^m/s · (rad/s)^n\]; chosen for continuity at `omega_start`.
    pub coefficient: f64,
    /// Last data frequency ω_N \[rad/s\], where the tail starts.
    pub omega_start: f64,
    /// `true` if the exponent was fitted to this moment, `false` if borrowed from B^(0).
    pub own_fit: bool,
}

/// Diagnostics of a kernel generation: tails, quadrature extent and what was neglected.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct KernelReport {
    /// Tail fits for m = 0, 1, 2.
    pub tails: [TailFit; 3],
    /// Upper end of the tail quadrature \[rad/s\].
    pub omega_end: f64,
    /// `∫_{ω_end}^∞ |tail| dω / ∫_0^{ω_end} |B^(m)| dω` for m = 0, 1, 2: the relative part of K(0)
    /// left out by the band limit (infinite for a fitted exponent n ≤ 1).
    pub neglected_tail: [f64; 3],
    /// Share of `∫_0^{ω_end} |B^(m)| dω` carried by the fitted tail (beyond the data), m = 0, 1, 2.
    pub tail_share: [f64; 3],
    /// Memory length actually used, `(samples − 1)·dt` \[s\].
    pub memory_length: f64,
    /// Frequencies \[rad/s\] whose damping moments were rejected as irregular-frequency spikes and
    /// replaced by the robust local line (empty when rejection is off or nothing was found).
    pub rejected_frequencies: Vec<f64>,
}

/// Serialisable summary of the constant matrices (what `shipsim kernels --format json` prints).
///
/// Matrices are nested arrays `[[m33, m35], [m53, m55]]` (row = force/moment, column = motion).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct KernelSummary {
    /// Sampling step \[s\].
    pub dt: f64,
    /// Forward speed \[m/s\].
    pub speed: f64,
    /// Memory length `(samples − 1)·dt` \[s\].
    pub memory_length: f64,
    /// Number of kernel samples.
    pub samples: usize,
    /// A∞ \[kg, kg·m; kg·m, kg·m²\].
    pub added_mass_inf: [[f64; 2]; 2],
    /// B∞ \[kg/s …\], antisymmetric.
    pub damping_inf: [[f64; 2]; 2],
    /// C^R \[N/m …\].
    pub restoring: [[f64; 2]; 2],
}

/// CSV header of [`RadiationKernels::csv_row`]: time, velocity kernels K^v, displacement kernels K^d.
pub const KERNEL_CSV_HEADER: &str = "t,K33,K35,K53,K55,Kd33,Kd35,Kd53,Kd55";

/// The time-domain radiation model: `F^R(t) = −A∞ ẍ − B∞ ẋ − C^R x − ∫K^v(τ) ẋ(t−τ)dτ − ∫K^d(τ) x(t−τ)dτ`.
///
/// Index order of every 2×2 matrix: (heave, pitch) = (3, 5). Units follow from x3 \[m\], x5 \[rad\].
/// Kernels are sampled at `t_j = j·dt`, j = 0..len, and are zero beyond the memory length.
/// The memory integrals are meant to be evaluated with the trapezoidal rule (end weights ½); see
/// the module documentation and [`RadiationKernels::rebuild`].
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationKernels {
    /// Kernel sampling step \[s\]; equals the simulation time step.
    pub dt: f64,
    /// Forward speed U \[m/s\] the speed-dependent parts were built for.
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

/// One segment of the piecewise-linear interpolant: centre, half width, and for each of the four
/// transformed functions (B0, B1, B2 for cosine; B0/ω for sine) its mean value and slope·half-width.
#[derive(Clone, Copy)]
struct Segment {
    mid: f64,
    half: f64,
    mean: [f64; 4],
    slope_half: [f64; 4],
}

/// sin(x)/x, accurate near 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 0.1 {
        let x2 = x * x;
        1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)))
    } else {
        x.sin() / x
    }
}

/// Spherical Bessel j₁(x) = (sin x − x cos x)/x², accurate near 0.
fn bessel_j1(x: f64) -> f64 {
    if x.abs() < 0.1 {
        let x2 = x * x;
        x / 3.0 * (1.0 - x2 / 10.0 * (1.0 - x2 / 28.0 * (1.0 - x2 / 54.0)))
    } else {
        let (s, c) = x.sin_cos();
        (s / x - c) / x
    }
}

/// Validate moments; returns the nodes (ω = 0 prepended) and node values of B0, B1, B2.
fn checked_nodes(m: &RadiationMoments) -> Result<(Vec<f64>, [Vec<f64>; 3]), KernelError> {
    let n = m.omega.len();
    if n < 4 {
        return Err(KernelError::BadGrid {
            index: n,
            value: m.omega.last().copied().unwrap_or(f64::NAN),
            reason: "at least 4 frequencies are needed",
        });
    }
    if m.damping.len() != n {
        return Err(KernelError::LengthMismatch {
            field: "damping",
            len: m.damping.len(),
            expected: n,
        });
    }
    if m.added_mass.len() != n {
        return Err(KernelError::LengthMismatch {
            field: "added_mass",
            len: m.added_mass.len(),
            expected: n,
        });
    }
    let mut prev = 0.0;
    for (i, &w) in m.omega.iter().enumerate() {
        if !w.is_finite() {
            return Err(KernelError::NonFinite {
                field: "omega",
                index: i,
                value: w,
            });
        }
        if w <= prev {
            return Err(KernelError::BadGrid {
                index: i,
                value: w,
                reason: if i == 0 {
                    "frequencies must be positive"
                } else {
                    "frequencies must be strictly ascending"
                },
            });
        }
        prev = w;
    }
    const B_FIELDS: [&str; 3] = ["damping[B^(0)]", "damping[B^(1)]", "damping[B^(2)]"];
    const A_FIELDS: [&str; 3] = [
        "added_mass[A^(0)]",
        "added_mass[A^(1)]",
        "added_mass[A^(2)]",
    ];
    for (i, (b, a)) in m.damping.iter().zip(&m.added_mass).enumerate() {
        for k in 0..3 {
            if !b[k].is_finite() {
                return Err(KernelError::NonFinite {
                    field: B_FIELDS[k],
                    index: i,
                    value: b[k],
                });
            }
            if !a[k].is_finite() {
                return Err(KernelError::NonFinite {
                    field: A_FIELDS[k],
                    index: i,
                    value: a[k],
                });
            }
        }
    }
    for (k, &a) in m.added_mass_inf.iter().enumerate() {
        if !a.is_finite() {
            return Err(KernelError::NonFinite {
                field: "added_mass_inf",
                index: k,
                value: a,
            });
        }
    }
    let mut nodes = Vec::with_capacity(n + 1);
    nodes.push(0.0);
    nodes.extend_from_slice(&m.omega);
    let column = |k: usize| {
        let mut v = Vec::with_capacity(n + 1);
        v.push(0.0);
        v.extend(m.damping.iter().map(|b| b[k]));
        v
    };
    Ok((nodes, [column(0), column(1), column(2)]))
}

/// Passivity of the even moments (nodes include ω = 0 at index 0). A relative tolerance of 1e-6
/// of the peak admits round-off of the sectional solver at high frequency, where B is many orders
/// below its peak.
fn check_passivity(nodes: &[f64], values: &[Vec<f64>; 3]) -> Result<(), KernelError> {
    for k in [0usize, 2] {
        let peak = values[k].iter().map(|b| b.abs()).fold(0.0, f64::max);
        for (i, &b) in values[k].iter().enumerate() {
            if b < -1e-6 * peak {
                return Err(KernelError::NegativeDamping {
                    moment: k,
                    omega: nodes[i],
                    value: b,
                });
            }
        }
    }
    Ok(())
}

/// Theil–Sen line through `(x, y)` evaluated at `x0`: median pairwise slope, median intercept.
fn theil_sen_at(x: &[f64], y: &[f64], x0: f64, scratch: &mut Vec<f64>) -> f64 {
    let median = |v: &mut Vec<f64>| {
        v.sort_by(|a, b| a.total_cmp(b));
        let n = v.len();
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    };
    scratch.clear();
    for a in 0..x.len() {
        for b in a + 1..x.len() {
            scratch.push((y[b] - y[a]) / (x[b] - x[a]));
        }
    }
    let slope = median(scratch);
    scratch.clear();
    scratch.extend(x.iter().zip(y).map(|(xi, yi)| yi - slope * (xi - x0)));
    median(scratch)
}

/// Irregular-frequency spike rejection (see the module documentation). `values[k][0]` is the
/// ω = 0 node and is never flagged. Returns the flagged node indices (ascending); their values
/// are replaced in place.
fn reject_spikes(nodes: &[f64], values: &mut [Vec<f64>; 3], threshold: f64) -> Vec<usize> {
    const HALF: usize = 6;
    let n = nodes.len();
    let mut flagged = vec![false; n];
    let mut scratch = Vec::with_capacity(2 * HALF * HALF * 2);
    let (mut wx, mut wy, mut wa) = (Vec::new(), Vec::new(), Vec::new());
    // Prediction of node i of moment k from up to 2·HALF unflagged data neighbours.
    let mut predict = |i: usize, k: usize, flagged: &[bool], values: &[Vec<f64>; 3]| {
        wx.clear();
        wy.clear();
        wa.clear();
        let (mut lo, mut hi) = (i, i);
        while wx.len() < 2 * HALF && (lo > 0 || hi + 1 < n) {
            // Alternate sides so the window stays centred where possible.
            for side in [0, 1] {
                let j = if side == 0 {
                    if lo > 0 {
                        lo -= 1;
                        lo
                    } else {
                        continue;
                    }
                } else if hi + 1 < n {
                    hi += 1;
                    hi
                } else {
                    continue;
                };
                if !flagged[j] && wx.len() < 2 * HALF {
                    wx.push(nodes[j]);
                    wy.push(values[k][j]);
                    wa.push(values[k][j].abs());
                }
            }
            if hi - lo > 6 * HALF {
                break;
            }
        }
        if wx.len() < 4 {
            return None;
        }
        let p = theil_sen_at(&wx, &wy, nodes[i], &mut scratch);
        let level = wa.iter().fold(p.abs(), |m, &v| m.max(v));
        Some((p, level))
    };
    let max_passes = n / 4;
    for _ in 0..max_passes {
        let mut worst: Option<(usize, f64)> = None;
        for i in 1..n {
            if flagged[i] {
                continue;
            }
            // Detection on the even (positive) moments only: the odd B^(1) can be near zero and
            // change sign, which makes its relative deviation meaningless; an irregular frequency
            // of any station spikes B^(0) and B^(2) alike.
            for k in [0usize, 2] {
                if let Some((p, level)) = predict(i, k, &flagged, values) {
                    if level <= 0.0 {
                        continue;
                    }
                    let rel = (values[k][i] - p).abs() / level;
                    if rel > threshold && worst.is_none_or(|(_, w)| rel > w) {
                        worst = Some((i, rel));
                    }
                }
            }
        }
        match worst {
            Some((i, _)) => flagged[i] = true,
            None => break,
        }
    }
    // Irregular-frequency spikes are narrow: a run of more than MAX_RUN flagged neighbours is a
    // feature of the data (or a wide defect that must be reported, not hidden), so unflag it.
    const MAX_RUN: usize = 6;
    let mut i = 1;
    while i < n {
        if flagged[i] {
            let start = i;
            while i < n && flagged[i] {
                i += 1;
            }
            if i - start > MAX_RUN {
                flagged[start..i].iter_mut().for_each(|f| *f = false);
            }
        } else {
            i += 1;
        }
    }
    let out: Vec<usize> = (1..n).filter(|&i| flagged[i]).collect();
    for &i in &out {
        for k in 0..3 {
            if let Some((p, _)) = predict(i, k, &flagged, values) {
                values[k][i] = p;
            }
        }
    }
    out
}

/// Log–log regression of |B| on ω over the fit window; `None` if the window changes sign or has zeros.
fn fit_exponent(omega: &[f64], values: &[f64]) -> Option<f64> {
    let sign = values[0].signum();
    if values.iter().any(|v| *v == 0.0 || v.signum() != sign) {
        return None;
    }
    let npts = omega.len() as f64;
    let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
    for (w, v) in omega.iter().zip(values) {
        let x = w.ln();
        let y = v.abs().ln();
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    let denom = npts * sxx - sx * sx;
    if denom <= 0.0 {
        return None;
    }
    Some(-(npts * sxy - sx * sy) / denom)
}

impl RadiationKernels {
    /// Build the kernels and constant matrices of THEORY §6.2 from zero-speed moments.
    ///
    /// `m`: moments on a strictly ascending positive grid (at least 4 points, spacing below
    /// `2π/t_m` so that the interpolant's kinks put no echo inside the memory). `speed`: U \[m/s\].
    /// `options`: see [`KernelOptions`]; `options.omega_max`/`d_omega` only define the recommended
    /// grid, the data's own range is used here.
    pub fn from_moments(
        m: &RadiationMoments,
        speed: f64,
        options: &KernelOptions,
    ) -> Result<RadiationKernels, KernelError> {
        Self::from_moments_with_report(m, speed, options).map(|(k, _)| k)
    }

    /// As [`RadiationKernels::from_moments`], also returning the [`KernelReport`] (tail fits etc.).
    pub fn from_moments_with_report(
        m: &RadiationMoments,
        speed: f64,
        options: &KernelOptions,
    ) -> Result<(RadiationKernels, KernelReport), KernelError> {
        options.validate()?;
        if !speed.is_finite() {
            return Err(KernelError::InvalidSpeed(speed));
        }
        let (mut nodes, mut values) = checked_nodes(m)?;
        let n_data = nodes.len() - 1; // index of ω_N
        let rejected = match options.spike_threshold {
            Some(threshold) => reject_spikes(&nodes, &mut values, threshold),
            None => Vec::new(),
        };
        let rejected_frequencies: Vec<f64> = rejected.iter().map(|&i| nodes[i]).collect();
        check_passivity(&nodes, &values)?;
        let samples = options.samples();
        let t_last = (samples - 1) as f64 * options.dt;
        let max_step = nodes.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        if max_step * t_last > 2.0 * PI {
            let idx = nodes
                .windows(2)
                .position(|w| w[1] - w[0] == max_step)
                .unwrap_or(0);
            return Err(KernelError::BadGrid {
                index: idx,
                value: nodes[idx + 1],
                reason: "frequency spacing exceeds 2*pi/memory_length: the grid would echo inside the memory",
            });
        }

        // --- tail fits ---
        let omega_n = nodes[n_data];
        let window_start = {
            let lo = (1.0 - options.tail_fit_fraction) * omega_n;
            let first = nodes.iter().position(|&w| w >= lo).unwrap_or(n_data);
            first.clamp(1, n_data.saturating_sub(2).max(1))
        };
        let fit_window = |k: usize| {
            fit_exponent(
                &nodes[window_start..=n_data],
                &values[k][window_start..=n_data],
            )
        };
        let n0 = match fit_window(0) {
            Some(n) => n,
            None if values[0][n_data] == 0.0 => f64::INFINITY,
            None => {
                return Err(KernelError::TailFit {
                    moment: 0,
                    exponent: f64::NAN,
                    reason: "B^(0) has zeros in the fit window",
                })
            }
        };
        let mut tails = [TailFit {
            moment: 0,
            exponent: n0,
            coefficient: 0.0,
            omega_start: omega_n,
            own_fit: true,
        }; 3];
        for (k, tail) in tails.iter_mut().enumerate() {
            let (exponent, own) = match fit_window(k) {
                Some(e) => (e, true),
                None => (n0, false),
            };
            let last = values[k][n_data];
            if last != 0.0 && !(exponent.is_finite() && exponent > 0.0) {
                return Err(KernelError::TailFit {
                    moment: k,
                    exponent,
                    reason: "the tail must decay (finite exponent > 0); extend omega_max",
                });
            }
            *tail = TailFit {
                moment: k,
                exponent: if last == 0.0 { f64::INFINITY } else { exponent },
                coefficient: if last == 0.0 {
                    0.0
                } else {
                    last * omega_n.powf(exponent)
                },
                omega_start: omega_n,
                own_fit: own,
            };
        }

        // Data-range integrals of |B| (trapezoid of the interpolant) for the report.
        let data_abs: [f64; 3] = std::array::from_fn(|k| {
            nodes
                .windows(2)
                .zip(values[k].windows(2))
                .map(|(w, v)| 0.5 * (w[1] - w[0]) * (v[0].abs() + v[1].abs()))
                .sum()
        });

        // --- tail nodes (geometric), up to min(tail_extent·ω_N, π/dt) ---
        let omega_end = (options.tail_extent * omega_n).min(PI / options.dt);
        if omega_end > omega_n {
            let ratio = (omega_end / omega_n).powf(1.0 / options.tail_segments as f64);
            let mut w = omega_n;
            for s in 0..options.tail_segments {
                w = if s + 1 == options.tail_segments {
                    omega_end
                } else {
                    w * ratio
                };
                nodes.push(w);
                for (k, tail) in tails.iter().enumerate() {
                    let v = if tail.coefficient == 0.0 {
                        0.0
                    } else {
                        tail.coefficient * w.powf(-tail.exponent)
                    };
                    values[k].push(v);
                }
            }
        }
        let omega_end = omega_end.max(omega_n);
        // ∫_a^b c ω^{-n} dω (b may be ∞: infinite for n ≤ 1).
        let integral_tail = |tail: &TailFit, a: f64, b: f64| {
            if tail.coefficient == 0.0 {
                0.0
            } else if (tail.exponent - 1.0).abs() < 1e-12 {
                tail.coefficient * (b / a).ln()
            } else {
                tail.coefficient * (a.powf(1.0 - tail.exponent) - b.powf(1.0 - tail.exponent))
                    / (tail.exponent - 1.0)
            }
        };
        let mut neglected_tail = [0.0; 3];
        let mut tail_share = [0.0; 3];
        for k in 0..3 {
            let kept = integral_tail(&tails[k], omega_n, omega_end).abs();
            let total = data_abs[k] + kept;
            if total > 0.0 {
                neglected_tail[k] =
                    integral_tail(&tails[k], omega_end, f64::INFINITY).abs() / total;
                tail_share[k] = kept / total;
            }
        }

        // --- B0/ω for Λ: constant B0(ω1)/ω1 on [0, ω1] (B linear there) ---
        let g_values: Vec<f64> = nodes
            .iter()
            .zip(&values[0])
            .enumerate()
            .map(|(i, (w, b))| {
                if i == 0 {
                    values[0][1] / nodes[1]
                } else {
                    b / w
                }
            })
            .collect();

        let segments: Vec<Segment> = (0..nodes.len() - 1)
            .map(|i| {
                let (a, b) = (nodes[i], nodes[i + 1]);
                let half = 0.5 * (b - a);
                let f = |v: &[f64]| (0.5 * (v[i] + v[i + 1]), 0.5 * (v[i + 1] - v[i]));
                let (m0, s0) = f(&values[0]);
                let (m1, s1) = f(&values[1]);
                let (m2, s2) = f(&values[2]);
                let (mg, sg) = f(&g_values);
                Segment {
                    mid: 0.5 * (a + b),
                    half,
                    mean: [m0, m1, m2, mg],
                    slope_half: [s0, s1, s2, sg],
                }
            })
            .collect();

        // --- transforms at t_j = j dt ---
        let dt = options.dt;
        let raw = transforms(&segments, dt, samples);

        let u = speed;
        let a_inf = m.added_mass_inf;
        let added_mass_inf = Matrix2::new(a_inf[0], -a_inf[1], -a_inf[1], a_inf[2]);
        // `0.0 - x` rather than `-x`: no negative zeros in the printed tables at U = 0.
        let damping_inf = Matrix2::new(0.0, u * a_inf[0], 0.0 - u * a_inf[0], 0.0);
        let restoring = Matrix2::new(0.0, 0.0, 0.0, 0.0 - u * u * a_inf[0]);
        let velocity = raw
            .iter()
            .map(|r| Matrix2::new(r[0], -r[1], -r[1], r[2]))
            .collect();
        let displacement = raw
            .iter()
            .map(|r| Matrix2::new(0.0, u * r[0], 0.0 - u * r[0], 0.0 - u * u * r[3]))
            .collect();
        let kernels = RadiationKernels {
            dt,
            speed,
            added_mass_inf,
            damping_inf,
            restoring,
            velocity,
            displacement,
        };
        let report = KernelReport {
            tails,
            omega_end,
            neglected_tail,
            tail_share,
            memory_length: t_last,
            rejected_frequencies,
        };
        Ok((kernels, report))
    }

    /// Number of kernel samples (t = 0 … t_m).
    pub fn len(&self) -> usize {
        self.velocity.len()
    }

    /// `true` if there are no samples (memory switched off).
    pub fn is_empty(&self) -> bool {
        self.velocity.is_empty()
    }

    /// Memory length `(len − 1)·dt` \[s\].
    pub fn memory_length(&self) -> f64 {
        self.len().saturating_sub(1) as f64 * self.dt
    }

    /// Trapezoidal weight `w_j` of sample j in the memory sum `dt Σ w_j K(t_j) ẋ(t − t_j)`:
    /// ½ at both ends, 1 inside (a single sample gets weight ½).
    pub fn trapezoid_weight(&self, j: usize) -> f64 {
        if j == 0 || j + 1 == self.len() {
            0.5
        } else {
            1.0
        }
    }

    /// Zero-speed kernel K^(m)(t_j) of moment m = 0, 1, 2, read back from K^v (None if out of range).
    pub fn moment_kernel(&self, moment: usize, j: usize) -> Option<f64> {
        let k = self.velocity.get(j)?;
        match moment {
            0 => Some(k[(0, 0)]),
            1 => Some(-k[(0, 1)]),
            2 => Some(k[(1, 1)]),
            _ => None,
        }
    }

    /// Complex impedance `Z(ω) = B(ω) + iω A(ω)` that the discretised model realises:
    /// `Z = iωA∞ + B∞ + C^R/(iω) + K̂^v + K̂^d/(iω)` with the trapezoid sums
    /// `K̂ = dt Σ_j w_j K(t_j) e^{−iω t_j}`. ω \[rad/s\] must be positive and finite.
    pub fn impedance(&self, omega: f64) -> Result<Matrix2<Complex64>, KernelError> {
        if !(omega.is_finite() && omega > 0.0) {
            return Err(KernelError::InvalidFrequency(omega));
        }
        let mut kv = Matrix2::<Complex64>::zeros();
        let mut kd = Matrix2::<Complex64>::zeros();
        for (j, (v, d)) in self.velocity.iter().zip(&self.displacement).enumerate() {
            let t = j as f64 * self.dt;
            let (s, c) = (omega * t).sin_cos();
            let e = Complex64::new(c, -s) * (self.trapezoid_weight(j) * self.dt);
            kv += v.map(|x| e * x);
            kd += d.map(|x| e * x);
        }
        let iw = Complex64::new(0.0, omega);
        let c = |m: &Matrix2<f64>| m.map(|x| Complex64::new(x, 0.0));
        Ok(c(&self.added_mass_inf) * iw
            + c(&self.damping_inf)
            + c(&self.restoring) / iw
            + kv
            + kd / iw)
    }

    /// A(ω), B(ω) \[2×2, (3,5) order\] realised by the truncated, discretised kernels and the
    /// constant matrices (THEORY §6.1–6.2 with the trapezoid sums of [`RadiationKernels::impedance`]):
    /// `B = Re Z`, `A = Im Z / ω`. Use it for the no-transient initialisation. For ω ≤ 0 or
    /// non-finite ω the result is undefined and both matrices are NaN; use
    /// [`RadiationKernels::try_rebuild`] to get the error instead.
    pub fn rebuild(&self, omega: f64) -> (Matrix2<f64>, Matrix2<f64>) {
        self.try_rebuild(omega)
            .unwrap_or_else(|_| (Matrix2::repeat(f64::NAN), Matrix2::repeat(f64::NAN)))
    }

    /// As [`RadiationKernels::rebuild`], with an error for ω ≤ 0 or non-finite ω.
    pub fn try_rebuild(&self, omega: f64) -> Result<(Matrix2<f64>, Matrix2<f64>), KernelError> {
        let z = self.impedance(omega)?;
        Ok((z.map(|x| x.im / omega), z.map(|x| x.re)))
    }

    /// Serialisable summary of the constant matrices (for `shipsim kernels --format json`).
    pub fn summary(&self) -> KernelSummary {
        let nested = |m: &Matrix2<f64>| [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]];
        KernelSummary {
            dt: self.dt,
            speed: self.speed,
            memory_length: self.memory_length(),
            samples: self.len(),
            added_mass_inf: nested(&self.added_mass_inf),
            damping_inf: nested(&self.damping_inf),
            restoring: nested(&self.restoring),
        }
    }

    /// Row j of the kernel table, columns as in [`KERNEL_CSV_HEADER`]:
    /// `t, K^v_33, K^v_35, K^v_53, K^v_55, K^d_33, K^d_35, K^d_53, K^d_55` (None if out of range).
    pub fn csv_row(&self, j: usize) -> Option<[f64; 9]> {
        let v = self.velocity.get(j)?;
        let d = self.displacement.get(j)?;
        Some([
            j as f64 * self.dt,
            v[(0, 0)],
            v[(0, 1)],
            v[(1, 0)],
            v[(1, 1)],
            d[(0, 0)],
            d[(0, 1)],
            d[(1, 0)],
            d[(1, 1)],
        ])
    }
}

/// `[K0, K1, K2, Λ](t_j)`, t_j = j·dt: exact transforms of the piecewise-linear interpolants,
/// times 2/π. Segments are processed in parallel chunks; along t the phases `e^{iω̄t_j}` and
/// `e^{iht_j}` advance by complex rotation, recomputed exactly every 64 samples (drift ≤ 64 ulp).
fn transforms(segments: &[Segment], dt: f64, samples: usize) -> Vec<[f64; 4]> {
    const RESYNC: usize = 64;
    let zero = || vec![[0.0f64; 4]; samples];
    let mut out = segments
        .par_chunks(32)
        .fold(zero, |mut acc, chunk| {
            for s in chunk {
                let w = 2.0 * s.half;
                let (rot_ms, rot_mc) = (s.mid * dt).sin_cos();
                let (rot_hs, rot_hc) = (s.half * dt).sin_cos();
                let (mut sin_m, mut cos_m, mut sin_h, mut cos_h) = (0.0, 1.0, 0.0, 1.0);
                for (j, a) in acc.iter_mut().enumerate() {
                    let t = j as f64 * dt;
                    if j % RESYNC == 0 && j > 0 {
                        (sin_m, cos_m) = (s.mid * t).sin_cos();
                        (sin_h, cos_h) = (s.half * t).sin_cos();
                    }
                    let x = s.half * t;
                    let (sc, j1) = if x.abs() < 0.1 {
                        (sinc(x), bessel_j1(x))
                    } else {
                        let sc = sin_h / x;
                        (sc, (sc - cos_h) / x)
                    };
                    let (cs, sj) = (w * cos_m * sc, w * sin_m * j1);
                    a[0] += s.mean[0] * cs - s.slope_half[0] * sj;
                    a[1] += s.mean[1] * cs - s.slope_half[1] * sj;
                    a[2] += s.mean[2] * cs - s.slope_half[2] * sj;
                    a[3] += w * (s.mean[3] * sin_m * sc + s.slope_half[3] * cos_m * j1);
                    (sin_m, cos_m) = (
                        sin_m * rot_mc + cos_m * rot_ms,
                        cos_m * rot_mc - sin_m * rot_ms,
                    );
                    (sin_h, cos_h) = (
                        sin_h * rot_hc + cos_h * rot_hs,
                        cos_h * rot_hc - sin_h * rot_hs,
                    );
                }
            }
            acc
        })
        .reduce(zero, |mut a, b| {
            for (x, y) in a.iter_mut().zip(&b) {
                for k in 0..4 {
                    x[k] += y[k];
                }
            }
            a
        });
    for a in out.iter_mut() {
        *a = a.map(|v| v * (2.0 / PI));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        // Both branches at x = 0.1 ± ε must agree to round-off of the closed form (~1e-15/x²).
        for x in [0.0999999, 0.1, 0.1000001] {
            let (s, c) = f64::sin_cos(x);
            let sc = s / x;
            let j1 = (s / x - c) / x;
            assert!((sinc(x) - sc).abs() < 1e-14, "sinc {x}");
            assert!((bessel_j1(x) - j1).abs() < 1e-13, "j1 {x}");
        }
    }

    #[test]
    fn segment_transform_matches_fine_quadrature() {
        // One linear segment f = 2 + 3(ω − 1) on [0.5, 1.5]: exact Filon formula against composite
        // Simpson with 20,000 panels (error ~1e-13 for these t) — an independent check.
        let seg = Segment {
            mid: 1.0,
            half: 0.5,
            mean: [2.0, 0.0, 0.0, 2.0],
            slope_half: [1.5, 0.0, 0.0, 1.5],
        };
        let dt = 0.37;
        let out = transforms(&[seg], dt, 200);
        for (j, o) in out.iter().enumerate() {
            let t = j as f64 * dt;
            let n = 20_000;
            let h = 1.0 / n as f64;
            let (mut c, mut s) = (0.0, 0.0);
            for i in 0..=n {
                let w = 0.5 + i as f64 * h;
                let f = 2.0 + 3.0 * (w - 1.0);
                let wt = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                c += wt * f * (w * t).cos();
                s += wt * f * (w * t).sin();
            }
            let (c, s) = (c * h / 3.0 * 2.0 / PI, s * h / 3.0 * 2.0 / PI);
            assert!((o[0] - c).abs() < 1e-10, "cos t = {t}: {} vs {c}", o[0]);
            assert!((o[3] - s).abs() < 1e-10, "sin t = {t}: {} vs {s}", o[3]);
        }
    }
}
