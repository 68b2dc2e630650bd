//! Retardation kernels and constant radiation matrices from the zero-speed moments (docs/theory.md §6.2).
//! # Model
//!
//! The radiation force on the hull in the time domain is (docs/theory.md §6.2, index order (heave, pitch) =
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
//! This is an exact image of the Salvesen–Tuck–Faltinsen table without end terms (docs/theory.md §3): every
//! kernel comes from a zero-speed damping moment, which vanishes linearly at ω → 0, so no
//! low-frequency cut-off is needed (the `U²B^(0)/ω²` part of B55 is carried by Λ).
//!
//! # Numerical recipe (docs/theory.md §6.3)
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
//!   `ω_end = min(tail_extent·ω_N, π/dt)` (default `tail_extent` = 20, as docs/theory.md §6.3 suggests) on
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

mod data;
mod options;
mod transform;

use hydro_coeffs::strip::RadiationMoments;
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;
use thiserror::Error;

use data::{check_passivity, checked_nodes, fit_exponent, reject_spikes};
pub use options::{KernelOptions, D_OMEGA_NONDIM, MEMORY_LENGTH_NONDIM, OMEGA_MAX_NONDIM};
use transform::{transforms, Segment};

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
    /// `∫_{ω_end}^∞ |tail| dω / ∫_0^{ω_end} |B^(m)| dω` for m = 0, 1, 2: the relative part of K(0)
    /// left out by the band limit (infinite for a fitted exponent n ≤ 1).
    pub neglected_tail: [f64; 3],
    /// Share of `∫_0^{ω_end} |B^(m)| dω` carried by the fitted tail (beyond the data), m = 0, 1, 2.
    pub tail_share: [f64; 3],
    /// Upper end ω_end of the tail quadrature \[rad/s\].
    pub omega_end: f64,
    /// Memory length actually used, `(samples − 1)·dt` \[s\].
    pub memory_length: f64,
    /// Frequencies \[rad/s\] whose damping moments were rejected as irregular-frequency spikes and
    /// replaced by the robust local line (empty when rejection is off or nothing was found).
    pub rejected_frequencies: Vec<f64>,
}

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
    /// Velocity kernels K^v(t_j) (private: [`RadiationKernels::len`] and the trapezoid weights
    /// depend on both sample vectors having one length).
    velocity: Vec<Matrix2<f64>>,
    /// Displacement kernels K^d(t_j) (private, as `velocity`).
    displacement: Vec<Matrix2<f64>>,
}

impl RadiationKernels {
    /// Kernels from their parts: step `dt` \[s\] (positive, finite), speed U \[m/s\], A∞, B∞,
    /// C^R and the samples `K^v(t_j)`, `K^d(t_j)`, j = 0..n (one length n ≥ 1, finite values).
    pub fn new(
        dt: f64,
        speed: f64,
        added_mass_inf: Matrix2<f64>,
        damping_inf: Matrix2<f64>,
        restoring: Matrix2<f64>,
        velocity: Vec<Matrix2<f64>>,
        displacement: Vec<Matrix2<f64>>,
    ) -> Result<Self, KernelError> {
        if !(dt.is_finite() && dt > 0.0) {
            let reason = "must be positive and finite";
            return Err(KernelError::InvalidOption {
                field: "dt",
                value: dt,
                reason,
            });
        }
        if velocity.is_empty() || displacement.len() != velocity.len() {
            return Err(KernelError::LengthMismatch {
                field: "displacement",
                len: displacement.len(),
                expected: velocity.len().max(1),
            });
        }
        let kernels = RadiationKernels {
            velocity,
            displacement,
            dt,
            speed,
            added_mass_inf,
            damping_inf,
            restoring,
        };
        kernels.check_finite()?;
        Ok(kernels)
    }

    /// The first non-finite sample, as an error.
    fn check_finite(&self) -> Result<(), KernelError> {
        for (j, (v, d)) in self.velocity.iter().zip(&self.displacement).enumerate() {
            if let Some(&value) = v.iter().chain(d.iter()).find(|x| !x.is_finite()) {
                let field = "kernel samples";
                return Err(KernelError::NonFinite {
                    field,
                    index: j,
                    value,
                });
            }
        }
        Ok(())
    }

    /// Velocity kernels K^v(t_j), j = 0..len.
    pub fn velocity(&self) -> &[Matrix2<f64>] {
        &self.velocity
    }

    /// Displacement kernels K^d(t_j), j = 0..len.
    pub fn displacement(&self) -> &[Matrix2<f64>] {
        &self.displacement
    }

    /// Build the kernels and constant matrices of docs/theory.md §6.2 from zero-speed moments.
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
        let kernels = RadiationKernels::new(
            dt,
            speed,
            added_mass_inf,
            damping_inf,
            restoring,
            velocity,
            displacement,
        )?;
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
        self.check_finite()?;
        // The one trapezoid transform of the crate: the time loop's own weighted kernels. With
        // finite samples the only failure left is the step itself.
        let memory = crate::model::MemoryKernels::from_radiation_kernels(self, self.dt);
        let (kv, kd) = memory
            .map_err(|_| KernelError::InvalidOption {
                field: "dt",
                value: self.dt,
                reason: "must be positive and finite",
            })?
            .transforms(omega);
        let iw = Complex64::new(0.0, omega);
        let c = |m: &Matrix2<f64>| m.map(|x| Complex64::new(x, 0.0));
        Ok(c(&self.added_mass_inf) * iw
            + c(&self.damping_inf)
            + c(&self.restoring) / iw
            + kv
            + kd / iw)
    }

    /// A(ω), B(ω) \[2×2, (3,5) order\] realised by the truncated, discretised kernels and the
    /// constant matrices (docs/theory.md §6.1–6.2 with the trapezoid sums of [`RadiationKernels::impedance`]):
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
}
