//! The Cummins equations of heave and pitch (docs/theory.md §6.2, §8).
//!
//! ```text
//! (M + A∞) ẍ + B∞ ẋ + C^R x + μ(t) = F_exc(t) + F_rest(x, t)
//! μ(t) = ∫₀^{t_m} K^v(τ) ẋ(t−τ) dτ + ∫₀^{t_m} K^d(τ) x(t−τ) dτ      (trapezoid rule on t_j = j·dt)
//! ```
//! with x = (x3 [m, up], x5 [rad, bow down]) at the origin O above the LCG. The restoring force is
//! either linear, `F_rest = −C x` with C from strip theory, or nonlinear over the instantaneous
//! wetted surface (docs/theory.md §7, hydrostatics weight included); C^R and all radiation terms stay linear.
//! Excitation is linear: `F_exc(t) = Σ_n Re[F̂_n e^{iω_{e,n} t}]`, `F̂_n = a_n e^{iε_n} X(ω_n)`.
//!
//! The discretised model realises, for harmonic motion `x = Re[ξ e^{iωt}]`, the impedance
//! `Z(ω) = −ω²(M + A∞) + iω B∞ + C + C^R + iω Ẑ^v(ω) + Ẑ^d(ω)` with
//! `Ẑ(ω) = Σ_j w_j Δt K(t_j) e^{−iω t_j}` (trapezoid weights w_0 = w_last = ½, else 1), which is
//! what [`CumminsModel::harmonic_response`] solves: the history before t = 0 is then the exact
//! periodic solution of the discrete model, and a linear run has no start transient.

use hydro_coeffs::linalg;
use nalgebra::{Matrix2, Vector2};
use num_complex::Complex64 as C64;
use thiserror::Error;

use crate::kernels::RadiationKernels;
use crate::phasor::WavePhase;
use crate::state_space::StateSpaceRadiation;
use crate::wave::{WaveComponent, WaveField};

/// Errors of model assembly.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ModelError {
    /// A matrix or value is not finite.
    #[error("model input `{field}` is not finite: {value}")]
    NonFinite {
        /// Which input.
        field: &'static str,
        /// Offending value.
        value: f64,
    },
    /// The generalised inertia M + A∞ cannot be inverted.
    #[error("generalised inertia M + A∞ is singular (det = {det})")]
    SingularInertia {
        /// Its determinant.
        det: f64,
    },
    /// The frequency-domain impedance is singular at this frequency.
    #[error("frequency-domain impedance singular at ω = {omega} rad/s")]
    SingularImpedance {
        /// Frequency [rad/s].
        omega: f64,
    },
    /// Kernel sampling step differs from the simulation step.
    #[error(
        "kernel step {kernel_dt} s differs from the simulation step {dt} s (they must be equal)"
    )]
    KernelStep {
        /// Kernel step \[s\].
        kernel_dt: f64,
        /// Requested simulation step \[s\].
        dt: f64,
    },
    /// Kernel arrays are inconsistent.
    #[error("kernels: {reason}")]
    Kernels {
        /// What is wrong.
        reason: String,
    },
}

/// One evaluation of the restoring force.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RestoringSample {
    /// Heave force [N, up].
    pub heave: f64,
    /// Pitch moment [N·m, bow down positive].
    pub pitch: f64,
    /// Immersed volume \[m³\].
    pub wetted_volume: f64,
    /// Sections with the keel out of the water.
    pub emerged_sections: u32,
    /// Sections with the deck under water.
    pub deck_immersed_sections: u32,
}

/// Where and when a restoring force is evaluated: the ship's displacement and the sea.
#[derive(Clone, Copy)]
pub struct RestoringAt<'a> {
    /// Heave \[m\].
    pub heave: f64,
    /// Pitch \[rad\].
    pub pitch: f64,
    /// The incident wave.
    pub wave: &'a dyn WaveField,
    /// Time \[s\].
    pub t: f64,
    /// The incident wave at `t` as rotating phasors ([`crate::phasor`]) when the run keeps them,
    /// which a restoring model may use instead of evaluating `wave` (equal to rounding).
    pub phase: Option<&'a WavePhase<'a>>,
}

/// The restoring (hydrostatic + weight) force model; evaluated at every RK4 stage, so it must not
/// allocate.
pub trait Restoring: Send + Sync {
    /// Force at the displacement and in the sea of `at`.
    fn restoring(&self, at: &RestoringAt<'_>) -> RestoringSample;
    /// Its linearisation C about x = 0 in still water (`F ≈ −C x`).
    fn linear_restoring(&self) -> Matrix2<f64>;
    /// `"linear"` or `"nonlinear"`.
    fn mode_name(&self) -> &'static str;
    /// The first-order wave force this restoring contains for wave component `component`, as a
    /// complex amplitude (heave N, pitch N·m; wave amplitude and phase included): zero for linear
    /// restoring and Variant P, the long-wave Froude–Krylov part for Variant B, the whole linear
    /// Froude–Krylov force for Variant F (THEORY §7.3–7.4). The frequency-domain history of a
    /// regular-wave run adds it to the (reduced) excitation, so that it is the linear solution.
    fn linear_wave_force(&self, _component: &WaveComponent) -> [C64; 2] {
        [C64::new(0.0, 0.0); 2]
    }
}

/// Linear restoring `F = −C x` (docs/theory.md §3). The reported volume is the linearised still-water
/// volume `∇ − A_wp x3 + M_wp x5 = ∇ − (C33 x3 + C35 x5)/(ρg)`.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearRestoring {
    /// Restoring matrix C about O [N/m, N, N·m/rad].
    pub stiffness: Matrix2<f64>,
    /// Still-water displaced volume ∇ \[m³\].
    pub displaced_volume: f64,
    /// ρ g [N/m³].
    pub rho_g: f64,
}

impl Restoring for LinearRestoring {
    #[inline]
    fn restoring(&self, at: &RestoringAt<'_>) -> RestoringSample {
        let (heave, pitch) = (at.heave, at.pitch);
        let f = -(self.stiffness * Vector2::new(heave, pitch));
        let c = &self.stiffness;
        RestoringSample {
            heave: f[0],
            pitch: f[1],
            wetted_volume: self.displaced_volume
                - (c[(0, 0)] * heave + c[(0, 1)] * pitch) / self.rho_g,
            emerged_sections: 0,
            deck_immersed_sections: 0,
        }
    }
    fn linear_restoring(&self) -> Matrix2<f64> {
        self.stiffness
    }
    fn mode_name(&self) -> &'static str {
        "linear"
    }
}

/// One harmonic excitation component: `F(t) = Re[force · e^{iω_e t}]` [N, N·m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExcitationComponent {
    /// Encounter frequency [rad/s].
    pub omega_e: f64,
    /// Complex force amplitudes (heave N, pitch N·m), wave amplitude and phase included.
    pub force: [C64; 2],
}

impl ExcitationComponent {
    /// Component for wave component `w` with the per-unit-amplitude excitation `x_per_unit`
    /// (crest at O at t = 0 convention, docs/theory.md §4.3).
    pub fn from_wave(w: &WaveComponent, x_per_unit: [C64; 2]) -> Self {
        let a = C64::from_polar(w.amplitude, w.phase);
        ExcitationComponent {
            omega_e: w.omega_e,
            force: [a * x_per_unit[0], a * x_per_unit[1]],
        }
    }
}

/// Trapezoid-weighted memory kernels laid out for the time-step loop.
///
/// `past_*[i]` holds `Δt w_j K(t_j)` for lag `j = len − i` (i = 0 is the oldest lag), so that the
/// convolution over the history window (oldest first) is a forward dot product; the lag-0 term
/// `Δt/2 K(0)` multiplies the current stage value.
#[derive(Debug, Clone, PartialEq)]
///
/// The fields are private to the crate (read them through the getters): `len` is the length of
/// every weighted-kernel vector, and the time loop's history buffer is sized by it.
pub struct MemoryKernels {
    /// Time step \[s\].
    pub(crate) dt: f64,
    /// Number of past samples (lags 1..=len).
    pub(crate) len: usize,
    /// `Δt/2 · K^v(0)`.
    pub(crate) velocity_end: Matrix2<f64>,
    /// `Δt/2 · K^d(0)`.
    pub(crate) displacement_end: Matrix2<f64>,
    /// Weighted velocity kernels, entries (33, 35, 53, 55), reversed lag order.
    pub(crate) past_velocity: [Vec<f64>; 4],
    /// Weighted displacement kernels, entries (33, 35, 53, 55), reversed lag order.
    pub(crate) past_displacement: [Vec<f64>; 4],
}

impl MemoryKernels {
    /// Time step \[s\].
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Number of past samples (lags 1..=len).
    pub fn len(&self) -> usize {
        self.len
    }

    /// `true` without memory (no past samples).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// `Δt/2 · K^v(0)` and `Δt/2 · K^d(0)`, the lag-0 terms.
    pub fn lag_zero(&self) -> (Matrix2<f64>, Matrix2<f64>) {
        (self.velocity_end, self.displacement_end)
    }

    /// Weighted velocity and displacement kernels `Δt w_j K(t_j)`, entries (33, 35, 53, 55), each
    /// of length [`MemoryKernels::len`], oldest lag first.
    pub fn past(&self) -> (&[Vec<f64>; 4], &[Vec<f64>; 4]) {
        (&self.past_velocity, &self.past_displacement)
    }

    /// No memory (K ≡ 0).
    pub fn none(dt: f64) -> Self {
        MemoryKernels {
            dt,
            len: 0,
            velocity_end: Matrix2::zeros(),
            displacement_end: Matrix2::zeros(),
            past_velocity: Default::default(),
            past_displacement: Default::default(),
        }
    }

    /// From sampled kernels `K(t_j)`, j = 0..n (n ≥ 1; zero beyond).
    pub fn from_samples(
        dt: f64,
        velocity: &[Matrix2<f64>],
        displacement: &[Matrix2<f64>],
    ) -> Result<Self, ModelError> {
        let n = velocity.len().max(displacement.len());
        if n == 0 {
            return Ok(Self::none(dt));
        }
        for (name, ks) in [("velocity", velocity), ("displacement", displacement)] {
            for (j, k) in ks.iter().enumerate() {
                if let Some(v) = k.iter().find(|v| !v.is_finite()) {
                    return Err(ModelError::Kernels {
                        reason: format!("{name} kernel sample {j} is not finite ({v})"),
                    });
                }
            }
        }
        let get = |ks: &[Matrix2<f64>], j: usize| ks.get(j).copied().unwrap_or_else(Matrix2::zeros);
        let weight = |j: usize| {
            if j == 0 || j == n - 1 {
                0.5 * dt
            } else {
                dt
            }
        };
        let len = n - 1;
        let mut pv: [Vec<f64>; 4] = Default::default();
        let mut pd: [Vec<f64>; 4] = Default::default();
        for e in 0..4 {
            pv[e] = vec![0.0; len];
            pd[e] = vec![0.0; len];
        }
        let idx = [(0, 0), (0, 1), (1, 0), (1, 1)];
        for i in 0..len {
            let j = len - i;
            let (kv, kd) = (get(velocity, j), get(displacement, j));
            for (e, &(r, c)) in idx.iter().enumerate() {
                pv[e][i] = weight(j) * kv[(r, c)];
                pd[e][i] = weight(j) * kd[(r, c)];
            }
        }
        // With a single sample the lag-0 weight is that of a one-point rule: Δt/2 (both ends).
        Ok(MemoryKernels {
            dt,
            len,
            velocity_end: get(velocity, 0) * (0.5 * dt),
            displacement_end: get(displacement, 0) * (0.5 * dt),
            past_velocity: pv,
            past_displacement: pd,
        })
    }

    /// From the kernel generator's output; `dt` must equal the kernel step.
    pub fn from_radiation_kernels(k: &RadiationKernels, dt: f64) -> Result<Self, ModelError> {
        if k.dt.is_nan() || k.dt <= 0.0 || (k.dt - dt).abs() > 1e-9 * dt {
            return Err(ModelError::KernelStep {
                kernel_dt: k.dt,
                dt,
            });
        }
        Self::from_samples(dt, k.velocity(), k.displacement())
    }

    /// The realised transforms `(Ẑ^v(ω), Ẑ^d(ω))`, `Ẑ = Σ_j Δt w_j K(t_j) e^{−iω t_j}`.
    pub fn transforms(&self, omega: f64) -> (Matrix2<C64>, Matrix2<C64>) {
        self.weighted_sums(|lag| C64::from_polar(1.0, -omega * lag * self.dt))
    }

    /// The realised transforms at a complex frequency s: `Ẑ(s) = Σ_j Δt w_j K(t_j) e^{−s t_j}`.
    pub fn transforms_laplace(&self, s: C64) -> (Matrix2<C64>, Matrix2<C64>) {
        self.weighted_sums(|lag| (-s * (lag * self.dt)).exp())
    }

    /// `Σ_j Δt w_j K(t_j) · phase(j)` for velocity and displacement kernels (lag-0 term included).
    fn weighted_sums(&self, phase: impl Fn(f64) -> C64) -> (Matrix2<C64>, Matrix2<C64>) {
        let mut zv = self.velocity_end.map(|v| C64::new(v, 0.0));
        let mut zd = self.displacement_end.map(|v| C64::new(v, 0.0));
        let idx = [(0, 0), (0, 1), (1, 0), (1, 1)];
        for i in 0..self.len {
            let e = phase((self.len - i) as f64);
            for (n, &(r, c)) in idx.iter().enumerate() {
                zv[(r, c)] += e * self.past_velocity[n][i];
                zd[(r, c)] += e * self.past_displacement[n][i];
            }
        }
        (zv, zd)
    }
}

/// The assembled equations of motion.
pub struct CumminsModel {
    /// Rigid-body mass matrix M about O (private: the cached inverse of M + A∞ depends on it).
    mass: Matrix2<f64>,
    /// Infinite-frequency added mass A∞ (private, as `mass`).
    added_mass_inf: Matrix2<f64>,
    /// Infinite-frequency damping B∞ (antisymmetric speed term).
    pub damping_inf: Matrix2<f64>,
    /// Radiation restoring C^R.
    pub radiation_restoring: Matrix2<f64>,
    /// Memory kernels (trapezoid-weighted).
    pub memory: MemoryKernels,
    /// Restoring force model.
    pub restoring: Box<dyn Restoring>,
    /// Excitation components.
    pub excitation: Vec<ExcitationComponent>,
    /// State-space radiation replacing the convolution (then `memory` is empty), if chosen.
    pub state_space: Option<StateSpaceRadiation>,
    inertia_inv: Matrix2<f64>,
}

impl std::fmt::Debug for CumminsModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CumminsModel")
            .field("mass", &self.mass)
            .field("added_mass_inf", &self.added_mass_inf)
            .field("damping_inf", &self.damping_inf)
            .field("radiation_restoring", &self.radiation_restoring)
            .field("memory_len", &self.memory.len)
            .field(
                "state_space_states",
                &self.state_space.as_ref().map(|s| s.state_len()),
            )
            .field("restoring", &self.restoring.mode_name())
            .field("excitation_components", &self.excitation.len())
            .finish()
    }
}

fn check_matrix(field: &'static str, m: &Matrix2<f64>) -> Result<(), ModelError> {
    match m.iter().find(|v| !v.is_finite()) {
        Some(&value) => Err(ModelError::NonFinite { field, value }),
        None => Ok(()),
    }
}

impl CumminsModel {
    /// Assemble from the rigid-body mass, the constant radiation matrices, the memory kernels, a
    /// restoring model and the excitation components.
    pub fn new(
        mass: Matrix2<f64>,
        added_mass_inf: Matrix2<f64>,
        damping_inf: Matrix2<f64>,
        radiation_restoring: Matrix2<f64>,
        memory: MemoryKernels,
        restoring: Box<dyn Restoring>,
        excitation: Vec<ExcitationComponent>,
    ) -> Result<Self, ModelError> {
        check_matrix("mass", &mass)?;
        check_matrix("added_mass_inf", &added_mass_inf)?;
        check_matrix("damping_inf", &damping_inf)?;
        check_matrix("radiation_restoring", &radiation_restoring)?;
        check_matrix("restoring", &restoring.linear_restoring())?;
        for e in &excitation {
            for v in [
                e.omega_e,
                e.force[0].re,
                e.force[0].im,
                e.force[1].re,
                e.force[1].im,
            ] {
                if !v.is_finite() {
                    return Err(ModelError::NonFinite {
                        field: "excitation",
                        value: v,
                    });
                }
            }
        }
        let inertia = mass + added_mass_inf;
        let det = inertia.determinant();
        let inertia_inv = inertia
            .try_inverse()
            .filter(|_| det.abs() > 0.0 && det.is_finite())
            .ok_or(ModelError::SingularInertia { det })?;
        Ok(CumminsModel {
            mass,
            added_mass_inf,
            damping_inf,
            radiation_restoring,
            memory,
            restoring,
            excitation,
            state_space: None,
            inertia_inv,
        })
    }

    /// Replace the memory convolution by the state-space model `ss` (docs/theory.md §6.3): the
    /// convolution kernels are dropped and every frequency-domain method of the model uses the
    /// fitted transforms, so a frequency-domain start is the state-space model's own solution.
    pub fn with_state_space(mut self, ss: StateSpaceRadiation) -> Self {
        self.memory = MemoryKernels::none(self.memory.dt);
        self.state_space = Some(ss);
        self
    }

    /// The memory transforms `(Ẑ^v(ω), Ẑ^d(ω))` of the model: the convolution's trapezoid sums,
    /// plus the fitted state-space transforms if state-space radiation is on.
    pub fn memory_transforms(&self, omega: f64) -> (Matrix2<C64>, Matrix2<C64>) {
        let (zv, zd) = self.memory.transforms(omega);
        match &self.state_space {
            Some(ss) => {
                let (sv, sd) = ss.transforms_laplace(C64::new(0.0, omega));
                (zv + sv, zd + sd)
            }
            None => (zv, zd),
        }
    }

    /// Assemble with the constant matrices and kernels of `kernels` (step `dt`).
    pub fn from_kernels(
        mass: Matrix2<f64>,
        kernels: &RadiationKernels,
        dt: f64,
        memory_on: bool,
        restoring: Box<dyn Restoring>,
        excitation: Vec<ExcitationComponent>,
    ) -> Result<Self, ModelError> {
        let memory = if memory_on {
            MemoryKernels::from_radiation_kernels(kernels, dt)?
        } else {
            MemoryKernels::none(dt)
        };
        Self::new(
            mass,
            kernels.added_mass_inf,
            kernels.damping_inf,
            kernels.restoring,
            memory,
            restoring,
            excitation,
        )
    }

    /// `(M + A∞)⁻¹`.
    pub fn inertia_inverse(&self) -> &Matrix2<f64> {
        &self.inertia_inv
    }

    /// Rigid-body mass matrix M about O \[kg, kg·m, kg·m²\] (set at construction only, so that
    /// the cached `(M + A∞)⁻¹` stays consistent).
    pub fn mass(&self) -> &Matrix2<f64> {
        &self.mass
    }

    /// Infinite-frequency added mass A∞ (set at construction only, as [`CumminsModel::mass`]).
    pub fn added_mass_inf(&self) -> &Matrix2<f64> {
        &self.added_mass_inf
    }

    /// Linear excitation force at time `t` \[s\] (heave N, pitch N·m), not ramped.
    #[inline]
    pub fn excitation_force(&self, t: f64) -> Vector2<f64> {
        self.excitation_sum(|e| {
            let (s, c) = (e.omega_e * t).sin_cos();
            C64::new(c, s)
        })
    }

    /// As [`CumminsModel::excitation_force`] from `rotors[n] = e^{iω_{e,n} t}` of the excitation
    /// components (in order; [`crate::phasor::PhasorClock`]), without trigonometry.
    #[inline]
    pub fn excitation_force_phased(&self, rotors: &[C64]) -> Vector2<f64> {
        let mut r = rotors.iter();
        self.excitation_sum(|_| r.next().copied().unwrap_or_default())
    }

    /// `Σ_n Re[F̂_n rotor_n]` with `rotor(component)` = `e^{iω_{e,n} t}`.
    #[inline]
    fn excitation_sum(&self, mut rotor: impl FnMut(&ExcitationComponent) -> C64) -> Vector2<f64> {
        let mut f = Vector2::zeros();
        for e in &self.excitation {
            let p = rotor(e);
            f[0] += e.force[0].re * p.re - e.force[0].im * p.im;
            f[1] += e.force[1].re * p.re - e.force[1].im * p.im;
        }
        f
    }

    /// The impedance the discretised model realises at ω [rad/s], with linear restoring:
    /// `Z = −ω²(M + A∞) + iω B∞ + C + C^R + iω Ẑ^v + Ẑ^d` (so `Z ξ = F̂`).
    pub fn impedance(&self, omega: f64) -> Matrix2<C64> {
        let (zv, zd) = self.memory_transforms(omega);
        let iw = C64::new(0.0, omega);
        self.coefficients().impedance(omega) + zv * iw + zd
    }

    /// The model's linear impedance at a complex frequency `s` (Laplace variable, `x ∝ e^{st}`):
    /// `Z(s) = s²(M + A∞) + s B∞ + C + C^R + s Ẑ^v(s) + Ẑ^d(s)`,
    /// `Ẑ(s) = Σ_j Δt w_j K(t_j) e^{−s t_j}`; `Z(iω)` equals [`CumminsModel::impedance`].
    pub fn impedance_laplace(&self, s: C64) -> Matrix2<C64> {
        let (mut zv, mut zd) = self.memory.transforms_laplace(s);
        if let Some(ss) = &self.state_space {
            let (sv, sd) = ss.transforms_laplace(s);
            zv += sv;
            zd += sd;
        }
        self.coefficients().impedance_laplace(s) + zv * s + zd
    }

    /// The model's inertia `M + A∞`, damping `B∞` and stiffness `C + C^R`.
    fn coefficients(&self) -> linalg::Coefficients {
        linalg::Coefficients {
            mass: self.inertia(),
            damping: self.damping_inf,
            stiffness: self.stiffness(),
        }
    }

    /// Generalised inertia `M + A∞`.
    fn inertia(&self) -> Matrix2<f64> {
        self.mass + self.added_mass_inf
    }

    /// Linear stiffness `C + C^R` (restoring plus radiation restoring).
    fn stiffness(&self) -> Matrix2<f64> {
        self.restoring.linear_restoring() + self.radiation_restoring
    }

    /// A free (unforced) mode of the linear model: the root `s` of `det Z(s) = 0` nearest to
    /// `guess` by Newton's method, and its mode shape normalised to unit heave (or unit pitch if
    /// the heave component vanishes). `x(t) = Re[ξ e^{st}]` solves the homogeneous equations.
    pub fn free_mode(&self, guess: C64) -> Result<(C64, [C64; 2]), ModelError> {
        let det = |s: C64| linalg::determinant(&self.impedance_laplace(s));
        let mut s = guess;
        for _ in 0..100 {
            let h = 1e-7 * s.norm().max(1e-3);
            let f = det(s);
            let d = (det(s + h) - det(s - h)) / (2.0 * h);
            if d.norm() == 0.0 || !d.norm().is_finite() {
                return Err(ModelError::SingularImpedance { omega: s.im });
            }
            let step = f / d;
            s -= step;
            if step.norm() < 1e-13 * s.norm() {
                break;
            }
        }
        if !s.norm().is_finite() {
            return Err(ModelError::SingularImpedance { omega: guess.im });
        }
        let z = self.impedance_laplace(s);
        // Null vector from the second row (or the first if that row vanishes).
        let mut xi = [z[(1, 1)], -z[(1, 0)]];
        if xi[0].norm() + xi[1].norm() == 0.0 {
            xi = [-z[(0, 1)], z[(0, 0)]];
        }
        let norm = if xi[0].norm() > 1e-12 * xi[1].norm() {
            xi[0]
        } else {
            xi[1]
        };
        Ok((s, [xi[0] / norm, xi[1] / norm]))
    }

    /// Frequency-domain response `ξ = Z(ω)⁻¹ F̂` of the discretised linear model.
    pub fn harmonic_response(&self, omega: f64, force: [C64; 2]) -> Result<[C64; 2], ModelError> {
        linalg::solve(&self.impedance(omega), &force).ok_or(ModelError::SingularImpedance { omega })
    }

    /// The equivalent frequency-domain coefficients `(A(ω), B(ω))` the discretised kernels realise
    /// (for comparison with strip theory): `ω²A − iωB = ω²A∞ − iωB∞ − C^R − iωẐ^v − Ẑ^d`.
    pub fn realised_coefficients(&self, omega: f64) -> (Matrix2<f64>, Matrix2<f64>) {
        let (zv, zd) = self.memory_transforms(omega);
        let mut a = Matrix2::zeros();
        let mut b = Matrix2::zeros();
        let iw = C64::new(0.0, omega);
        for r in 0..2 {
            for k in 0..2 {
                let f = C64::new(
                    omega * omega * self.added_mass_inf[(r, k)] - self.radiation_restoring[(r, k)],
                    0.0,
                ) - iw * self.damping_inf[(r, k)]
                    - iw * zv[(r, k)]
                    - zd[(r, k)];
                a[(r, k)] = f.re / (omega * omega);
                b[(r, k)] = -f.im / omega;
            }
        }
        (a, b)
    }

    /// Pseudo-energy `E = ½ vᵀ(M + A∞)v + ½ xᵀ(C + C^R)x` \[J\] (docs/theory.md V10).
    pub fn energy(&self, x: &Vector2<f64>, v: &Vector2<f64>) -> f64 {
        let c = self.restoring.linear_restoring() + self.radiation_restoring;
        0.5 * v.dot(&((self.mass + self.added_mass_inf) * v)) + 0.5 * x.dot(&(c * x))
    }

    /// Acceleration for given forces: `(M + A∞)⁻¹ [F_exc + F_rest − B∞ v − C^R x − μ]`.
    #[inline]
    pub fn acceleration(
        &self,
        x: &Vector2<f64>,
        v: &Vector2<f64>,
        excitation: &Vector2<f64>,
        restoring: &Vector2<f64>,
        memory: &Vector2<f64>,
    ) -> Vector2<f64> {
        self.inertia_inv
            * (excitation + restoring
                - self.damping_inf * v
                - self.radiation_restoring * x
                - memory)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transforms_of_an_exponential_kernel() {
        // K(t) = e^{−αt}: ∫₀^∞ e^{−αt} e^{−iωt} dt = 1/(α + iω); the trapezoid sum errs by
        // O((Δt)²(α² + ω²)/12) ≈ 1e-4 here, truncation at t_m = 40/α by e^{−40}.
        let alpha = 0.5;
        let dt = 0.02;
        let n = (40.0 / alpha / dt) as usize;
        let ks: Vec<Matrix2<f64>> = (0..=n)
            .map(|j| Matrix2::identity() * (-alpha * j as f64 * dt).exp())
            .collect();
        let mk = MemoryKernels::from_samples(dt, &ks, &[]).unwrap();
        for omega in [0.3, 1.0, 2.0] {
            let (zv, _) = mk.transforms(omega);
            let exact = C64::new(1.0, 0.0) / C64::new(alpha, omega);
            let rel = (zv[(0, 0)] - exact).norm() / exact.norm();
            println!("ω {omega}: trapezoid transform rel err {rel:.2e}");
            assert!(rel < 2e-4);
            assert_eq!(zv[(0, 1)], C64::new(0.0, 0.0));
        }
    }
}
