//! State-space radiation: the memory convolutions replaced by stable rational models of
//! automatically chosen order (docs/theory.md §6.3, item 6; Perez & Fossen 2008; Gustavsen & Semlyen 1999).
//!
//! # What is fitted
//!
//! The memory force of the kernels module (docs/theory.md §6.2),
//! `μ(t) = ∫K^v(τ) ẋ(t−τ)dτ + ∫K^d(τ) x(t−τ)dτ` with `K^v = [[K0, −K1], [−K1, K2]]` and
//! `K^d = [[0, U·K0], [−U·K0, −U²·Λ]]`, `Λ = ∫₀ᵗK0`, is driven by three scalar zero-speed kernels
//! K^(m), m = 0, 1, 2. Each has the transfer function `K̂^(m)(s) = ∫₀^∞ K^(m)(t) e^{−st} dt`, with
//! `K̂^(m)(iω) = B^(m)(ω) + iω[A^(m)(ω) − A^(m)_∞]`. The target of the fit is the transform that
//! the discretised convolution realises (trapezoid sum over the sampled, truncated kernel,
//! [`crate::model::MemoryKernels::transforms`]), so a state-space run and a convolution run model
//! the same thing.
//!
//! Each `K̂^(m)` is fitted by a strictly proper rational function with real coefficients,
//! `K̂(s) ≈ Σ_n r_n/(s − p_n)` (real poles and complex-conjugate pairs), by vector fitting:
//! pole relocation by the linearised least-squares problem `σ(s)K̂(s) ≈ p(s)` on the frequency
//! samples (Gustavsen & Semlyen 1999), unstable poles reflected into the left half-plane after
//! every iteration, then the residues by linear least squares with the poles fixed and the exact
//! constraint `K̂(0) = Σ −r_n/p_n = 0` (the relative degree docs/theory.md §6.3 asks for: `K̂(0) = B(0) = 0`
//! and `K̂ ~ K(0)/s`). Because `K̂(0) = 0`, `Λ̂(s) = K̂(s)/s = Σ (r_n/p_n)/(s − p_n)` has the same
//! poles and no pole at 0: one state vector per input serves K0 and Λ.
//!
//! # Order and error
//!
//! The order is chosen automatically: the even orders 2, 4, …, [`FitOptions::max_order`] are tried
//! and the lowest whose **relative RMS error** over the fit band,
//! `ε = √(Σ_k |K̂_fit(iω_k) − K̂(iω_k)|² / Σ_k |K̂(iω_k)|²)`, is at most
//! [`FitOptions::tolerance`] (default 1%) is kept, provided every pole satisfies
//! `|p|·Δt ≤ 1` (well inside the RK4 stability region, so the states need no smaller step). The
//! band is `0 < ω ≤ ω_fit` (default: the kernel generator's data band, `15√(g/L)`), sampled at
//! [`FitOptions::points`] uniform frequencies.
//!
//! # Stability and passivity
//!
//! Stability: every fitted pole has `Re p < 0` (reflection guarantees it; it is checked and the
//! largest real part reported). Passivity: the fitted velocity-kernel matrix must dissipate, i.e.
//! its Hermitian part `Re K̂^v(iω) = [[Re K̂0, −Re K̂1], [−Re K̂1, Re K̂2]]` must be positive
//! semi-definite; the smallest eigenvalue of that matrix, scaled by `diag(1/√max Re K̂0,
//! 1/√max Re K̂2)`, is evaluated from 0 to the Nyquist frequency π/Δt on a dense grid and reported
//! with the frequency where it is smallest. A fit whose scaled eigenvalue is below
//! `−`[`FitOptions::passivity_tolerance`] is **not passive**: [`StateSpaceRadiation::from_kernels`]
//! then tries tighter tolerances (higher orders) and, if none is passive, returns
//! [`StateSpaceError::NotPassive`] with the figures — it is never used silently. The
//! speed-dependent matrix `K^d` is not part of the check: its antisymmetric part `U·K0` does no
//! work and `−U²Λ` is the radiation-restoring memory, not a dissipation.
//!
//! # State equations
//!
//! With `y = Σ c_j z_j` per subsystem (modal real form, blocks `[[σ, β], [−β, σ]]`, input vector
//! `[2, 0]` for a pair `σ ± iβ`, `[1]` for a real pole):
//!
//! ```text
//! μ3 = K0*(v3 + U·x5) − K1*v5
//! μ5 = −K1*v3 + K2*v5 − U·K0*x3 − U²·Λ*x5
//! ```
//!
//! so the state holds three copies of the K0 model (inputs v3 + U x5, x3, x5), two of K1 (v5, v3)
//! and one of K2 (v5); units of each state are those of its input times seconds.

use nalgebra::{Matrix2, Vector2};
use num_complex::Complex64 as C64;
use thiserror::Error;

use crate::kernels::RadiationKernels;

mod fit;
pub use fit::{fit_auto, fit_order, Pole, RationalFit};

/// Errors of the state-space fit. Every variant names the value concerned.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum StateSpaceError {
    /// A [`FitOptions`] field is out of range.
    #[error("state-space fit option `{field}` = {value} is invalid: {reason}")]
    InvalidOption {
        /// Field name.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// No order up to the maximum reaches the tolerance.
    #[error("state-space fit of K^({moment}): best relative RMS error {error:.3e} at order {order} exceeds the tolerance {tolerance:.3e} (raise max_order or the tolerance)")]
    ToleranceNotMet {
        /// Moment m.
        moment: usize,
        /// Best order tried.
        order: usize,
        /// Its error.
        error: f64,
        /// Tolerance asked for.
        tolerance: f64,
    },
    /// The fitted velocity-kernel matrix is not passive (report attached in the message).
    #[error("state-space fit is not passive: scaled Hermitian-part eigenvalue {min_eigenvalue:.3e} at omega = {omega:.4} rad/s (orders {orders:?}); use the convolution")]
    NotPassive {
        /// Smallest scaled eigenvalue of `Re K̂^v(iω)`.
        min_eigenvalue: f64,
        /// Frequency \[rad/s\] where it occurs.
        omega: f64,
        /// Orders of the K0, K1, K2 fits.
        orders: [usize; 3],
    },
    /// A least-squares or eigenvalue problem failed (degenerate data).
    #[error("state-space fit of K^({moment}) failed numerically: {reason}")]
    Numerical {
        /// Moment m.
        moment: usize,
        /// What failed.
        reason: &'static str,
    },
}

/// The memory model of a time-domain run.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum RadiationModel {
    /// Trapezoid convolution over the sampled kernels (docs/theory.md §6.3, item 5; the default).
    #[default]
    Convolution,
    /// Fitted state-space model (module docs) with these fit settings.
    StateSpace(FitOptions),
}

impl RadiationModel {
    /// `"convolution"` or `"state-space"`.
    pub fn name(&self) -> &'static str {
        match self {
            RadiationModel::Convolution => "convolution",
            RadiationModel::StateSpace(_) => "state-space",
        }
    }
}

/// Settings of the fit (frequencies in rad/s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FitOptions {
    /// Largest relative RMS error over the band accepted for each K̂^(m) (default 0.01).
    pub tolerance: f64,
    /// Highest (even) order tried (default 24).
    pub max_order: usize,
    /// Upper end of the fit band \[rad/s\]; `None` → `15√(g/L)` passed by the caller, or the
    /// Nyquist frequency if that is lower.
    pub omega_max: Option<f64>,
    /// Number of uniform frequencies in the band (default 400).
    pub points: usize,
    /// Pole-relocation iterations per order (default 12).
    pub iterations: usize,
    /// Scaled Hermitian-part eigenvalue below `−passivity_tolerance` means "not passive"
    /// (default 1e-3: round-off of fits whose damping is ~0 at high frequency).
    pub passivity_tolerance: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            tolerance: 0.01,
            max_order: 24,
            omega_max: None,
            points: 400,
            iterations: 12,
            passivity_tolerance: 1e-3,
        }
    }
}

impl FitOptions {
    fn validate(&self) -> Result<(), StateSpaceError> {
        let bad = |field, value, reason| {
            Err(StateSpaceError::InvalidOption {
                field,
                value,
                reason,
            })
        };
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return bad("tolerance", self.tolerance, "must be finite and > 0");
        }
        if self.max_order < 2 || self.max_order > 60 {
            return bad("max_order", self.max_order as f64, "must be in 2..=60");
        }
        if let Some(w) = self.omega_max {
            if !(w.is_finite() && w > 0.0) {
                return bad("omega_max", w, "must be finite and > 0");
            }
        }
        if self.points < 20 {
            return bad("points", self.points as f64, "must be at least 20");
        }
        if self.iterations == 0 {
            return bad("iterations", 0.0, "must be at least 1");
        }
        if !(self.passivity_tolerance.is_finite() && self.passivity_tolerance >= 0.0) {
            return bad(
                "passivity_tolerance",
                self.passivity_tolerance,
                "must be finite and ≥ 0",
            );
        }
        Ok(())
    }
}

/// The fit report that goes into the JSON summary.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FitReport {
    /// Orders of the K0, K1, K2 models.
    pub orders: [usize; 3],
    /// Total number of states (3·n0 + 2·n1 + n2).
    pub states: usize,
    /// Relative RMS error of each K̂^(m) fit over the band.
    pub errors: [f64; 3],
    /// Largest error of each fit relative to max |K̂^(m)|.
    pub max_errors: [f64; 3],
    /// Tolerance the fits met.
    pub tolerance: f64,
    /// Upper end of the fit band \[rad/s\].
    pub omega_fit: f64,
    /// Largest real part of all poles \[1/s\] (< 0: every subsystem stable).
    pub max_pole_real_part: f64,
    /// Largest pole magnitude times Δt (≤ 1 required).
    pub max_pole_dt: f64,
    /// Smallest scaled eigenvalue of `Re K̂^v(iω)` over 0 < ω ≤ π/Δt (≥ −tolerance: passive).
    pub passivity_min_eigenvalue: f64,
    /// Frequency \[rad/s\] of that smallest eigenvalue.
    pub passivity_omega: f64,
    /// Same figure for the convolution's own (target) transforms, for comparison.
    pub target_min_eigenvalue: f64,
    /// `true` if the fit is passive within the tolerance.
    pub passive: bool,
}

/// The memory force as a state-space model (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpaceRadiation {
    /// Forward speed U \[m/s\].
    pub speed: f64,
    /// Fits of K0, K1, K2.
    pub fits: [RationalFit; 3],
    /// Stability, passivity and error figures.
    pub report: FitReport,
    /// Flattened blocks for the time loop: (subsystem, pole) with state offset.
    blocks: Vec<Block>,
    states: usize,
}

/// One modal block of one input copy, flattened for the step loop.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Block {
    /// Input selector: 0: v3 + U x5, 1: x3, 2: x5, 3: v5, 4: v3.
    input: u8,
    /// The pole: one state (real) or two (a complex pair σ ± iβ).
    pole: Pole,
    /// Offset of the first state.
    offset: usize,
    /// Output weights into (μ3, μ5) for the one or two states.
    w3: [f64; 2],
    w5: [f64; 2],
}

/// `(Ẑ^v(ω), Ẑ^d(ω))` of the convolution target: the realised trapezoid transforms of K0, K1, K2.
fn target_transforms(kernels: &RadiationKernels, omega: f64) -> [C64; 3] {
    let mut out = [C64::new(0.0, 0.0); 3];
    for j in 0..kernels.len() {
        let t = j as f64 * kernels.dt;
        let e = C64::from_polar(kernels.trapezoid_weight(j) * kernels.dt, -omega * t);
        for (m, o) in out.iter_mut().enumerate() {
            *o += e * kernels.moment_kernel(m, j).unwrap_or(0.0);
        }
    }
    out
}

/// Smallest eigenvalue of the symmetric 2×2 `[[a, b], [b, c]]`.
fn min_eig2(a: f64, b: f64, c: f64) -> f64 {
    0.5 * (a + c) - (0.25 * (a - c) * (a - c) + b * b).sqrt()
}

impl StateSpaceRadiation {
    /// Fit the memory of `kernels` (module docs). `omega_band` is the default upper end of the fit
    /// band \[rad/s\] (the kernel generator's data band, `15√(g/L)`) used when
    /// `options.omega_max` is `None`.
    pub fn from_kernels(
        kernels: &RadiationKernels,
        omega_band: f64,
        options: &FitOptions,
    ) -> Result<Self, StateSpaceError> {
        options.validate()?;
        let dt = kernels.dt;
        let nyquist = std::f64::consts::PI / dt;
        let omega_fit = options.omega_max.unwrap_or(omega_band).min(nyquist);
        if !(omega_fit.is_finite() && omega_fit > 0.0) {
            return Err(StateSpaceError::InvalidOption {
                field: "omega_max",
                value: omega_fit,
                reason: "the fit band must be finite and > 0",
            });
        }
        let omegas: Vec<f64> = (1..=options.points)
            .map(|k| omega_fit * k as f64 / options.points as f64)
            .collect();
        let targets: Vec<[C64; 3]> = omegas
            .iter()
            .map(|&w| target_transforms(kernels, w))
            .collect();
        let pole_limit = 1.0 / dt;
        // Passivity grid: uniform over the fit band, then geometric up to Nyquist.
        let mut check: Vec<f64> = (1..=800).map(|k| omega_fit * k as f64 / 800.0).collect();
        let ratio = (nyquist / omega_fit).max(1.0).powf(1.0 / 200.0);
        let mut w = omega_fit;
        for _ in 0..200 {
            w *= ratio;
            check.push(w);
        }
        let target_check: Vec<[C64; 3]> = check
            .iter()
            .map(|&w| target_transforms(kernels, w))
            .collect();
        let passivity = |f: &dyn Fn(usize, usize) -> f64| {
            let s0 = (0..check.len())
                .map(|i| f(0, i))
                .fold(0.0, f64::max)
                .max(1e-300);
            let s2 = (0..check.len())
                .map(|i| f(2, i))
                .fold(0.0, f64::max)
                .max(1e-300);
            let mut worst = (f64::INFINITY, 0.0);
            for (i, &w) in check.iter().enumerate() {
                let e = min_eig2(f(0, i) / s0, f(1, i) / (s0 * s2).sqrt(), f(2, i) / s2);
                if e < worst.0 {
                    worst = (e, w);
                }
            }
            worst
        };
        // Hermitian part: [[Re K0, −Re K1], [−Re K1, Re K2]].
        let (target_min, _) = passivity(&|m, i| {
            let v = target_check[i][m].re;
            if m == 1 {
                -v
            } else {
                v
            }
        });
        let mut tolerance = options.tolerance;
        let mut last = None;
        for _ in 0..4 {
            let mut fits = Vec::with_capacity(3);
            for m in 0..3 {
                let data: Vec<C64> = targets.iter().map(|t| t[m]).collect();
                fits.push(fit_auto(
                    &omegas,
                    &data,
                    tolerance,
                    options.max_order,
                    options.iterations,
                    pole_limit,
                    m,
                )?);
            }
            let fits: [RationalFit; 3] = [fits[0].clone(), fits[1].clone(), fits[2].clone()];
            let evals: Vec<[f64; 3]> = check
                .iter()
                .map(|&w| {
                    let s = C64::new(0.0, w);
                    [fits[0].eval(s).re, -fits[1].eval(s).re, fits[2].eval(s).re]
                })
                .collect();
            let (min_e, at) = passivity(&|m, i| evals[i][m]);
            let orders = [fits[0].order, fits[1].order, fits[2].order];
            let report = FitReport {
                orders,
                states: 3 * orders[0] + 2 * orders[1] + orders[2],
                errors: [fits[0].error, fits[1].error, fits[2].error],
                max_errors: [fits[0].max_error, fits[1].max_error, fits[2].max_error],
                tolerance,
                omega_fit,
                max_pole_real_part: fits
                    .iter()
                    .map(RationalFit::max_real_part)
                    .fold(f64::NEG_INFINITY, f64::max),
                max_pole_dt: fits
                    .iter()
                    .map(RationalFit::max_pole_magnitude)
                    .fold(0.0, f64::max)
                    * dt,
                passivity_min_eigenvalue: min_e,
                passivity_omega: at,
                target_min_eigenvalue: target_min,
                passive: min_e >= -options.passivity_tolerance,
            };
            if report.passive {
                return Ok(Self::assemble(kernels.speed, fits, report));
            }
            last = Some((min_e, at, orders));
            // A higher order usually removes a small high-frequency violation.
            tolerance *= 0.5;
        }
        let (min_eigenvalue, omega, orders) = last.unwrap_or((f64::NAN, 0.0, [0; 3]));
        Err(StateSpaceError::NotPassive {
            min_eigenvalue,
            omega,
            orders,
        })
    }

    /// Assemble from given fits without any check (tests; `from_kernels` is the checked path).
    pub fn from_fits(speed: f64, fits: [RationalFit; 3], report: FitReport) -> Self {
        Self::assemble(speed, fits, report)
    }

    fn assemble(speed: f64, fits: [RationalFit; 3], report: FitReport) -> Self {
        let u = speed;
        // (moment, input, weight into μ3 (kernel), weight into μ5 (kernel or integral)).
        // μ3 = K0*(v3+U x5) − K1*v5 ;  μ5 = −K1*v3 + K2*v5 − U K0*x3 − U² Λ*x5.
        #[derive(Clone, Copy)]
        enum Out {
            Kernel(f64, f64),
            Integral5(f64),
        }
        let mut copies: Vec<(usize, u8, Out)> = vec![(0, 0, Out::Kernel(1.0, 0.0))];
        if u != 0.0 {
            copies.push((0, 1, Out::Kernel(0.0, -u)));
            copies.push((0, 2, Out::Integral5(-u * u)));
        }
        copies.push((1, 3, Out::Kernel(-1.0, 0.0)));
        copies.push((1, 4, Out::Kernel(0.0, -1.0)));
        copies.push((2, 3, Out::Kernel(0.0, 1.0)));
        let mut blocks = Vec::new();
        let mut offset = 0;
        for (m, input, out) in copies {
            let fit = &fits[m];
            let mut j = 0;
            for p in &fit.poles {
                let n = p.states();
                let (mut w3, mut w5) = ([0.0; 2], [0.0; 2]);
                for q in 0..n {
                    match out {
                        Out::Kernel(a3, a5) => {
                            w3[q] = a3 * fit.kernel_weights[j + q];
                            w5[q] = a5 * fit.kernel_weights[j + q];
                        }
                        Out::Integral5(a5) => w5[q] = a5 * fit.integral_weights[j + q],
                    }
                }
                blocks.push(Block {
                    input,
                    pole: *p,
                    offset,
                    w3,
                    w5,
                });
                offset += n;
                j += n;
            }
        }
        StateSpaceRadiation {
            speed,
            fits,
            report,
            blocks,
            states: offset,
        }
    }

    /// Number of radiation states.
    pub fn state_len(&self) -> usize {
        self.states
    }

    /// Memory force `μ = (μ3 [N], μ5 [N·m])` of the states `z` (length [`Self::state_len`]).
    #[inline]
    pub fn output(&self, z: &[f64]) -> Vector2<f64> {
        let (mut m3, mut m5) = (0.0, 0.0);
        for b in &self.blocks {
            let z0 = z[b.offset];
            m3 += b.w3[0] * z0;
            m5 += b.w5[0] * z0;
            if let Pole::Pair { .. } = b.pole {
                let z1 = z[b.offset + 1];
                m3 += b.w3[1] * z1;
                m5 += b.w5[1] * z1;
            }
        }
        Vector2::new(m3, m5)
    }

    /// State derivative `dz = A z + B u(x, v)` for displacement x (m, rad) and velocity v
    /// (m/s, rad/s); allocation-free.
    #[inline]
    pub fn derivative(&self, z: &[f64], x: &Vector2<f64>, v: &Vector2<f64>, dz: &mut [f64]) {
        let inputs = [v[0] + self.speed * x[1], x[0], x[1], v[1], v[0]];
        for b in &self.blocks {
            let u = inputs[b.input as usize];
            let z0 = z[b.offset];
            match b.pole {
                Pole::Pair { re, im } => {
                    let z1 = z[b.offset + 1];
                    dz[b.offset] = re * z0 + im * z1 + 2.0 * u;
                    dz[b.offset + 1] = -im * z0 + re * z1;
                }
                Pole::Real(re) => dz[b.offset] = re * z0 + u,
            }
        }
    }

    /// The state that motion `x = Re[ξ e^{st}]` for all past times leaves at time `t` (the forced
    /// solution of every block, `z = Re[(sI − A)⁻¹ B û e^{st}]`), written into `z`: the
    /// state-space counterpart of a history. `s = iω` is harmonic motion, `s = 0` a held
    /// displacement, a complex `s` a free mode (valid where the mode decays slower than the
    /// blocks, as the convolution's history assumes too).
    pub fn modal_state(&self, s: C64, xi: [C64; 2], t: f64, z: &mut [f64]) {
        let e = (s * t).exp();
        let inputs = [
            s * xi[0] + self.speed * xi[1],
            xi[0],
            xi[1],
            s * xi[1],
            s * xi[0],
        ];
        for b in &self.blocks {
            let u = inputs[b.input as usize] * e;
            match b.pole {
                Pole::Pair { re, im } => {
                    // (sI − A)⁻¹ [2, 0]ᵀ u.
                    let d = (s - re) * (s - re) + im * im;
                    z[b.offset] = (2.0 * (s - re) / d * u).re;
                    z[b.offset + 1] = (-2.0 * im / d * u).re;
                }
                Pole::Real(re) => z[b.offset] = (u / (s - re)).re,
            }
        }
    }

    /// The transforms of the fitted memory, `(Ẑ^v(iω), Ẑ^d(iω))`, in the layout of
    /// [`crate::model::MemoryKernels::transforms`]: `μ̂ = (iω Ẑ^v + Ẑ^d) ξ`.
    pub fn transforms(&self, omega: f64) -> (Matrix2<C64>, Matrix2<C64>) {
        self.transforms_laplace(C64::new(0.0, omega))
    }

    /// As [`Self::transforms`] at a complex frequency `s` (Laplace variable, `x ∝ e^{st}`).
    pub fn transforms_laplace(&self, s: C64) -> (Matrix2<C64>, Matrix2<C64>) {
        let k0 = self.fits[0].eval(s);
        let k1 = self.fits[1].eval(s);
        let k2 = self.fits[2].eval(s);
        let l = self.fits[0].eval_integral(s);
        let u = self.speed;
        (
            Matrix2::new(k0, -k1, -k1, k2),
            Matrix2::new(C64::new(0.0, 0.0), k0 * u, -k0 * u, -l * (u * u)),
        )
    }
}

/// The radiation states of a run and the scratch of their RK4 stages (allocated once per run;
/// the step loop allocates nothing).
#[derive(Debug, Clone)]
pub struct StateSpaceStepper {
    z: Vec<f64>,
    zs: Vec<f64>,
    k: [Vec<f64>; 4],
}

impl StateSpaceStepper {
    /// States of `ss` at t = 0 after the motion `x = Re[ξ e^{st}]` for t ≤ 0 (`None`: at rest).
    pub fn new(ss: &StateSpaceRadiation, history: Option<(C64, [C64; 2])>) -> Self {
        let n = ss.state_len();
        let mut z = vec![0.0; n];
        if let Some((s, xi)) = history {
            ss.modal_state(s, xi, 0.0, &mut z);
        }
        StateSpaceStepper {
            zs: z.clone(),
            z,
            k: [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        }
    }

    /// Memory force of the current (step-start) states.
    #[inline]
    pub fn output(&self, ss: &StateSpaceRadiation) -> Vector2<f64> {
        ss.output(&self.z)
    }

    /// RK4 stage `i` (0–3) at the stage motion (x, v): the slope `k_i` of the stage states (the
    /// step-start states for i = 0). For i < 3 the next stage states `z + h·k_i` are formed
    /// (h = Δt/2, Δt/2, Δt) and their memory force returned; for i = 3 the step is completed
    /// `z += Δt/6 (k0 + 2k1 + 2k2 + k3)` and the new memory force returned.
    #[inline]
    pub fn stage(
        &mut self,
        ss: &StateSpaceRadiation,
        i: usize,
        x: &Vector2<f64>,
        v: &Vector2<f64>,
        dt: f64,
    ) -> Vector2<f64> {
        let src = if i == 0 { &self.z } else { &self.zs };
        ss.derivative(src, x, v, &mut self.k[i]);
        if i < 3 {
            let h = if i == 2 { dt } else { 0.5 * dt };
            for ((zs, z), k) in self.zs.iter_mut().zip(&self.z).zip(&self.k[i]) {
                *zs = z + h * k;
            }
            ss.output(&self.zs)
        } else {
            let c = dt / 6.0;
            let [k0, k1, k2, k3] = &self.k;
            for (j, z) in self.z.iter_mut().enumerate() {
                *z += c * (k0[j] + 2.0 * k1[j] + 2.0 * k2[j] + k3[j]);
            }
            ss.output(&self.z)
        }
    }

    /// The first non-finite state, if any (index, value).
    pub fn non_finite(&self) -> Option<(usize, f64)> {
        self.z
            .iter()
            .copied()
            .enumerate()
            .find(|(_, v)| !v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// K̂(s) = s/((s+α)²+β²): exact order 2 with K̂(0) = 0.
    fn rational(alpha: f64, beta: f64, s: C64) -> C64 {
        s / ((s + alpha) * (s + alpha) + beta * beta)
    }

    #[test]
    fn recovers_an_exact_rational_kernel() {
        // Sum of two second-order systems: order 4 must reproduce it to round-off, with the
        // exact poles −α ± iβ (tolerances: least squares on 400 points, cond ~1e6 → 1e-8).
        let f = |s: C64| 1.0e6 * rational(0.4, 0.9, s) + 3.0e5 * rational(0.6, 1.8, s);
        let omegas: Vec<f64> = (1..=400).map(|k| 4.0 * k as f64 / 400.0).collect();
        let data: Vec<C64> = omegas.iter().map(|&w| f(C64::new(0.0, w))).collect();
        let fit = fit_order(&omegas, &data, 4, 12, 0).unwrap();
        println!(
            "exact rational: error {:.2e}, poles {:?}",
            fit.error, fit.poles
        );
        assert!(fit.error < 1e-8);
        let mut ims: Vec<(f64, f64)> = fit
            .poles
            .iter()
            .map(|p| match *p {
                Pole::Pair { re, im } => (re, im),
                Pole::Real(r) => (r, 0.0),
            })
            .collect();
        ims.sort_by(|a, b| a.1.total_cmp(&b.1));
        assert!((ims[0].0 + 0.4).abs() < 1e-6 && (ims[0].1 - 0.9).abs() < 1e-6);
        assert!((ims[1].0 + 0.6).abs() < 1e-6 && (ims[1].1 - 1.8).abs() < 1e-6);
        // Impulse response against the closed form K(t) = e^{−αt}(cos βt − α/β sin βt).
        for t in [0.0, 0.7, 3.0, 10.0] {
            let k = |a: f64, b: f64| (-a * t).exp() * ((b * t).cos() - a / b * (b * t).sin());
            let exact = 1.0e6 * k(0.4, 0.9) + 3.0e5 * k(0.6, 1.8);
            assert!((fit.impulse(t) - exact).abs() < 1e-6 * 1.3e6, "t {t}");
        }
        // Λ̂ = K̂/s: the integral weights reproduce 1/((s+α)²+β²).
        let s = C64::new(0.0, 0.77);
        let exact = 1.0e6 / ((s + 0.4) * (s + 0.4) + 0.81) + 3.0e5 / ((s + 0.6) * (s + 0.6) + 3.24);
        assert!((fit.eval_integral(s) - exact).norm() < 1e-7 * exact.norm());
        // Automatic order: order 4 is the first to meet 1e-6 (order 2 cannot: two resonances).
        let auto = fit_auto(&omegas, &data, 1e-6, 12, 12, 100.0, 0).unwrap();
        assert_eq!(auto.order, 4);
    }

    #[test]
    fn non_rational_kernel_converges_with_order() {
        // B(ω) = ω e^{−τω} (linear at ω → 0 and K ~ −1/t² like strip theory; not rational):
        // K(t) = (2/π)(τ²−t²)/(τ²+t²)² in closed form. The target is its trapezoid transform
        // (dt = 0.01 s, t ≤ 400 s), as for the ships' kernels.
        let tau = 1.0;
        let dt = 0.01;
        let n = 40_000;
        let k = |t: f64| 2.0 / PI * (tau * tau - t * t) / (tau * tau + t * t).powi(2);
        let omegas: Vec<f64> = (1..=200).map(|j| 4.0 * j as f64 / 200.0).collect();
        let data: Vec<C64> = omegas
            .iter()
            .map(|&w| {
                (0..=n)
                    .map(|j| {
                        let t = j as f64 * dt;
                        let wt = if j == 0 || j == n { 0.5 } else { 1.0 };
                        C64::from_polar(wt * dt * k(t), -w * t)
                    })
                    .sum()
            })
            .collect();
        let mut errors = Vec::new();
        for order in [2, 4, 6, 8] {
            let fit = fit_order(&omegas, &data, order, 12, 0).unwrap();
            assert!(fit.max_real_part() < 0.0);
            errors.push(fit.error);
        }
        println!("ω e^(−ω) kernel: errors by order 2,4,6,8: {errors:?}");
        // A rational fit of a non-rational function improves quickly with order; 8 states reach
        // the 1% default tolerance here.
        assert!(errors[3] < 0.01 && errors[3] < errors[0] / 10.0);
    }
}
