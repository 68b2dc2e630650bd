//! Two-dimensional sectional hydrodynamics by Frank's close-fit pulsating-source method
//! (docs/theory.md §2): heave added mass `a33`, damping `b33`, radiated-wave amplitude ratio and the
//! contour potential `ψ3` of a symmetric section in deep water.
//!
//! # Method
//! * The half contour (keel on the centreline → waterline, `[y, z]`, waterline `z = 0`, fluid in
//!   `z < 0`) is re-panelled into `segments` straight panels, clustered towards the bilge, chines
//!   and the waterline (corners with a turning angle above 25° are kept as nodes). Each panel
//!   carries a constant source strength; its mirror image `y → −y` carries the same strength
//!   (heave is a symmetric mode). Collocation at the panel midpoints.
//! * Green function `G = ln r − ln r1 − 2F + 2πi e^{KV} cos KX` (docs/theory.md §2.2, `e^{+iωt}`,
//!   outgoing waves), `K = ω²/g`. The logarithms, and the two non-smooth parts of `∇H`, are
//!   integrated in closed form; the bounded wave part by Gauss–Legendre (graded near the free
//!   surface). `e^Z E1(Z)` comes from [`exp_e1`]'s methods (series / Taylor table / asymptotic);
//!   in the assembly the exponential `e^Z` of each (point, node) pair is the product of
//!   per-point factors `e^{K(z + iy)}` computed once per frequency, and the frequency-independent
//!   part of `ln Z` is formed once per mesh, so the O(N²) pair loop calls no `exp`, `sincos` or
//!   `ln` (results as with one `exp` per pair, to rounding).
//! * The complex dense system is solved by LU with partial pivoting (faer, `Par::Seq`; callers
//!   parallelise over sections and frequencies).
//! * `a33 = −ρ Re ∮ ψ3 n3 ds`, both halves (docs/theory.md §2.4). The radiated-wave amplitude ratio
//!   `Ā` is the far-field amplitude of the radiated wave, `ψ3 → A e^{Kz − iK|y|}`, `Ā = K|A|`,
//!   with `A` from Green's theorem between `ψ3` and `e^{Kz + iKy}` on the hull,
//!   `A = −i ∮_C e^{Kz+iKy} [Kψ3 (n_z + i n_y) − n3] ds` (equivalent to summing the far fields of
//!   the sources, but independent of the lid discretisation). The damping is the radiated energy
//!   flux `b33 = ρ g² Ā² / ω³`; the pressure integral `b33 = ρω Im ∮ψ3 n3 ds` is reported as
//!   `damping_pressure`, and the two agree to the discretisation error (the energy identity,
//!   tested). The energy-flux form is ≥ 0 by construction and stays accurate at high frequency,
//!   where the pressure form is the small imaginary part of a nearly real number.
//! * `ω = ∞` ([`SectionSolver::added_mass_inf`], or `solve(f64::INFINITY, ..)`): `ψ = 0` on the
//!   free surface, `G∞ = ln r − ln r1`, a real system in closed form (the paper's "modified Frank
//!   method"). No irregular frequencies there.
//!
//! # Irregular frequencies
//! The plain source method fails at the eigenfrequencies of the interior problem (docs/theory.md §2.6:
//! `u = 0` on C, `u_z = K u` on the interior waterline); for a semicircle the first is at
//! `KR ≈ 1.82`. With `SolverOptions::irregular_frequency_removal` (default) the solver adds an
//! **interior rigid lid**: `M ≈ N/4` extra source panels on `z = 0` covering the whole interior
//! waterline `0 ≤ y ≤ b/2` (reaching the waterline corner, so no gap eigenvalue `K ≈ 2.8/δ`),
//! clustered towards the corner, mirrored, with the condition **`∂ψ/∂z = 0` (from below) at
//! their midpoints**. On `z = 0` this row reads `K ψ_l − 2π σ_l = 0`, because G satisfies
//! `∂G/∂z = K G` there and the own panel adds the jump of the double-strength surface source.
//! The interior problem becomes Dirichlet on C / Neumann on the lid, uniquely solvable at every
//! K (∫|∇u|² = 0 ⇒ u ≡ 0), so no irregular frequency remains; the exterior solution is unchanged.
//!
//! Deviation from docs/theory.md §2.6, which recommends `ψ = 0` on the lid: with the lid reaching the
//! corner, `ψ = 0` makes the interior Dirichlet data jump at the waterline corner (from `ψ_ext`
//! to 0), which produces 1/r source densities there; we measured a33 +24 % and b33 −16 % at
//! ξ = ω²R/g = 0.25 for the semicircle with it (N = 32, with or without Richardson), the kind of
//! error docs/theory.md reports ("about 10 % at all frequencies"). The Neumann lid keeps the interior
//! data continuous and agrees with the plain method to ~0.1 % away from the irregular frequency.
//!
//! **High frequency.** The lid sources end abruptly at the corner and radiate with full
//! strength; resolving them needs `K·ℓ ≲ 0.25` at the corner. For `K·ℓ_corner > 0.25` the solver
//! therefore uses a refined mesh level (up to 7 levels, built once on first use and cached):
//! hull and lid panels are bisected towards the waterline corner to `max(h, 0.5·distance)`,
//! `h = ℓ_corner/2^level`, the lid additionally to `K·ℓ ≤ 1` everywhere, and so are hull panels
//! reaching within `3/K` of the free surface (the bottom of very shallow sections). Refinements are nested
//! (the fine mesh of a Richardson pair is the bisection of the coarse one). Panel counts then
//! exceed `segments`.
//!
//! Detection: every solution carries an estimate of the reciprocal condition number of its
//! system matrix ([`SectionSolution::reciprocal_condition`], smallest singular value by inverse
//! iteration over the Frobenius norm); [`SectionSolution::irregular_frequency_suspected`] is set
//! when it falls below a threshold (plain method near an irregular frequency, or a lid failure).
//!
//! # Accuracy
//! Constant-strength panels converge at first order in 1/N. With `SolverOptions::richardson`
//! (default) every result — `a33`, `b33`, `Ā`, `a33∞` and [`SectionSolution::contour_integral`] —
//! is extrapolated as `2·c(N) − c(N/2)`, where the `N/2` mesh is every other node of the `N` mesh
//! (corners are kept because each corner-delimited piece has an even number of panels).

mod band;
mod e1;
mod geometry;
mod kernel;
mod linalg;
mod mesh;
mod refine;
mod solve;
mod table;

pub use band::FrequencyBand;
pub use e1::exp_e1;
pub use table::{
    FrequencyTable, DEFAULT_TOLERANCE, MAX_XI, MIN_XI, NEGLIGIBLE_DAMPING, TABLE_RULES,
};

use crate::C64;
use kernel::Quadrature;
use mesh::Mesh;
use refine::{Level, Wetted, MAX_LEVEL};
use solve::MeshSolution;
use std::sync::{Arc, Mutex, OnceLock};
use thiserror::Error;

/// Errors of the sectional solver (typed; the offending index/field/value is carried).
#[derive(Debug, Clone, Error)]
pub enum SectionError {
    /// A contour coordinate is NaN or infinite.
    #[error("section contour point {index}: {field} = {value} is not finite")]
    NonFinite {
        /// Index of the point in the input contour.
        index: usize,
        /// `"y"` or `"z"`.
        field: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A half-breadth is negative (beyond round-off).
    #[error("section contour point {index}: half-breadth y = {value} m is negative")]
    NegativeHalfBreadth {
        /// Index of the point in the input contour.
        index: usize,
        /// The offending value \[m\].
        value: f64,
    },
    /// The wetted contour does not reach the waterline `z = 0`.
    #[error("section contour does not reach the waterline z = 0: it ends at y = {last_y} m, z = {last_z} m")]
    OpenContour {
        /// Last point's half-breadth \[m\].
        last_y: f64,
        /// Last point's z \[m\] (< 0).
        last_z: f64,
    },
    /// Invalid solver option.
    #[error("section solver option {field} = {value} is invalid: {reason}")]
    InvalidOption {
        /// Option name.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// Why.
        reason: &'static str,
    },
    /// Invalid physical parameter (frequency, density, gravity).
    #[error("section solve: {field} = {value} is invalid (must be finite and > 0{extra})")]
    InvalidParameter {
        /// Parameter name (`omega`, `rho`, `g`).
        field: &'static str,
        /// Offending value.
        value: f64,
        /// Extra note (e.g. that ω = ∞ is allowed).
        extra: &'static str,
    },
    /// The linear system produced a non-finite solution (should not happen; reported rather than
    /// propagating NaN).
    #[error("section solve at omega = {omega} rad/s produced a non-finite {what}")]
    NonFiniteResult {
        /// Frequency [rad/s].
        omega: f64,
        /// Which quantity.
        what: &'static str,
    },
}

/// Options of the close-fit solver.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverOptions {
    /// Number of panels per half contour (default 32). Rounded up to an even number; at least 4.
    pub segments: usize,
    /// Remove irregular frequencies with the interior `ψ = 0` lid (default true).
    pub irregular_frequency_removal: bool,
    /// Richardson extrapolation `2·c(N) − c(N/2)` of every result (default true).
    pub richardson: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            segments: 32,
            irregular_frequency_removal: true,
            richardson: true,
        }
    }
}

/// Threshold of [`SectionSolution::reciprocal_condition`] below which an irregular frequency is
/// reported when the lid is off (a regular plain system has ~0.05–0.2; at the semicircle's first
/// irregular frequency it drops to ~1e-3).
pub const IRREGULAR_FREQUENCY_RCOND: f64 = 5e-3;
/// Same threshold with the interior lid on: the lid system's estimate falls smoothly with
/// frequency (≈2e-4 at K·b/2 = 40), so only a much smaller value indicates trouble.
pub const IRREGULAR_FREQUENCY_RCOND_LID: f64 = 1e-5;

#[derive(Debug)]
enum Kind {
    /// Empty, dry or zero-draft section: all coefficients zero.
    Degenerate,
    /// A wetted contour, meshed on first use.
    Wetted(Box<Lazy>),
}

/// A wetted section's validated contour; its meshes (re-panelling, the frequency-independent
/// influence integrals and the `ω = ∞` solution) are built on the first call that needs them, so
/// that a model whose frequency tables come from a cache meshes nothing.
#[derive(Debug)]
struct Lazy {
    contour: geometry::CleanContour,
    segments: usize,
    richardson: bool,
    meshes: OnceLock<Wetted>,
}

impl Lazy {
    fn get(&self) -> &Wetted {
        self.meshes.get_or_init(|| {
            let (c, n) = (&self.contour, self.segments);
            let params = geometry::repanel(c, n);
            let hull_params: Vec<f64> = params.iter().step_by(2).copied().collect();
            let half_beam = c.points.last().map(|p| p[0]).unwrap_or(0.0);
            // Lid: M ≈ N/4 panels (fine mesh), clustered towards the waterline corner.
            let mc = n.div_ceil(8).max(1);
            let lid_params: Vec<f64> = (0..=mc)
                .map(|k| {
                    if k == mc {
                        half_beam
                    } else {
                        half_beam * (0.5 * std::f64::consts::PI * k as f64 / mc as f64).sin()
                    }
                })
                .collect();
            let hl = hull_params.len();
            let corner_len = (hull_params[hl - 1] - hull_params[hl - 2])
                .min(lid_params[mc] - lid_params[mc - 1]);
            let mut w = Wetted {
                contour: c.clone(),
                arc: c.arc(),
                hull_params,
                lid_params,
                corner_len,
                base: Arc::new(Level {
                    fine: Arc::new(Mesh::new(&[], &[], false)),
                    coarse: None,
                }),
                refined: (0..MAX_LEVEL).map(|_| Mutex::new(None)).collect(),
            };
            w.base = Arc::new(w.build_level(0, self.richardson, true));
            w
        })
    }
}

/// Frank close-fit solver for one symmetric section (see the module docs for the method).
///
/// Built once per section (the contour validated; the meshes and their frequency-independent
/// integrals are computed on the first solve that needs them, so a solver whose results come
/// from a cached table costs nothing), then
/// [`SectionSolver::solve`] per frequency. `Send + Sync`: solve frequencies/sections in parallel.
#[derive(Debug)]
pub struct SectionSolver {
    kind: Kind,
    options: SolverOptions,
    quadrature: Quadrature,
    half_beam: f64,
    draft: f64,
    area: f64,
}

/// Result of one `(section, ω)` solve. Per unit length, SI.
#[derive(Debug, Clone)]
pub struct SectionSolution {
    /// Frequency ω [rad/s] (the encounter frequency in strip theory); may be `f64::INFINITY`.
    pub omega: f64,
    /// Heave added mass a33 [kg/m].
    pub added_mass: f64,
    /// Heave damping b33 [kg/(m·s)], from the radiated energy flux `ρ g² Ā² / ω³` (≥ 0 by
    /// construction, and robust at high frequency where the pressure integral is the small
    /// imaginary part of a nearly real quantity).
    pub damping: f64,
    /// Heave damping from the pressure integral, `2ρω Im Σ ψ_i n3_i ℓ_i` [kg/(m·s)]: an
    /// independent estimate of `damping` (they agree to the discretisation error; tested to
    /// 0.5 % for the semicircle, 0.1 ≤ ω²R/g ≤ 3).
    pub damping_pressure: f64,
    /// Radiated-wave amplitude ratio Ā = (wave amplitude far away) / (heave amplitude) [–].
    pub wave_amplitude_ratio: f64,
    /// Estimate of σ_min(D)/‖D‖_F of the (finest) system matrix; small values flag an irregular
    /// frequency. `1.0` for degenerate sections and ω = ∞.
    pub reciprocal_condition: f64,
    /// True when the reciprocal condition estimate of any mesh of the solve falls below
    /// [`IRREGULAR_FREQUENCY_RCOND`] (lid off) or [`IRREGULAR_FREQUENCY_RCOND_LID`] (lid on).
    pub irregular_frequency_suspected: bool,
    potential: Potential,
}

#[derive(Debug, Clone)]
enum Potential {
    Zero,
    Real {
        fine: (Arc<Mesh>, Arc<Vec<f64>>),
        coarse: Option<(Arc<Mesh>, Arc<Vec<f64>>)>,
    },
    Complex {
        fine: (Arc<Mesh>, Vec<C64>),
        coarse: Option<(Arc<Mesh>, Vec<C64>)>,
    },
}

impl SectionSolution {
    /// The terms `(z_i, w_i)` of `contour_integral(|_, z, _, nz| nz·e^{kz}) = Σ_i w_i e^{k z_i}`,
    /// valid for every `k` (both halves and the Richardson combination folded into `w_i`): what
    /// the frequency table keeps of a solution for the diffraction integral.
    pub(crate) fn depth_terms(&self) -> (Vec<f64>, Vec<C64>) {
        fn add(
            mesh: &Mesh,
            factor: f64,
            psi: &dyn Fn(usize) -> C64,
            z: &mut Vec<f64>,
            w: &mut Vec<C64>,
        ) {
            for (i, p) in mesh.hull.iter().enumerate() {
                z.push(p.mid[1]);
                w.push(psi(i) * (2.0 * factor * p.n[1] * p.len));
            }
        }
        let (mut z, mut w) = (Vec::new(), Vec::new());
        match &self.potential {
            Potential::Zero => {}
            Potential::Real { fine, coarse } => {
                let f = if coarse.is_some() { 2.0 } else { 1.0 };
                add(&fine.0, f, &|i| C64::new(fine.1[i], 0.0), &mut z, &mut w);
                if let Some(c) = coarse {
                    add(&c.0, -1.0, &|i| C64::new(c.1[i], 0.0), &mut z, &mut w);
                }
            }
            Potential::Complex { fine, coarse } => {
                let f = if coarse.is_some() { 2.0 } else { 1.0 };
                add(&fine.0, f, &|i| fine.1[i], &mut z, &mut w);
                if let Some(c) = coarse {
                    add(&c.0, -1.0, &|i| c.1[i], &mut z, &mut w);
                }
            }
        }
        (z, w)
    }

    /// `∮_C ψ3 f(y, z, n_y, n_z) ds` over the FULL contour (both halves), where `ψ3` \[m\] is the
    /// unit-heave-velocity potential (`∂ψ3/∂n = n3` on C, velocity potential
    /// `Φ = Re[iω ξ̂3 ψ3 e^{iωt}]`, docs/theory.md §2.4), `(n_y, n_z)` the unit normal INTO THE FLUID, `y`
    /// port positive, `z ≤ 0` below the waterline. Midpoint rule on the panels (the mirror half
    /// evaluated at `(−y, z, −n_y, n_z)`); Richardson-extrapolated when enabled. Units: m × \[f\] × m.
    ///
    /// Example: `−ρ·contour_integral(|_, _, _, nz| nz.into())` equals `a33 − i b33/ω`.
    pub fn contour_integral(&self, f: impl Fn(f64, f64, f64, f64) -> C64) -> C64 {
        fn one(
            mesh: &Mesh,
            psi: &dyn Fn(usize) -> C64,
            f: &dyn Fn(f64, f64, f64, f64) -> C64,
        ) -> C64 {
            let mut acc = C64::new(0.0, 0.0);
            for (i, p) in mesh.hull.iter().enumerate() {
                let v =
                    f(p.mid[0], p.mid[1], p.n[0], p.n[1]) + f(-p.mid[0], p.mid[1], -p.n[0], p.n[1]);
                acc += psi(i) * v * p.len;
            }
            acc
        }
        match &self.potential {
            Potential::Zero => C64::new(0.0, 0.0),
            Potential::Real { fine, coarse } => {
                let a = one(&fine.0, &|i| C64::new(fine.1[i], 0.0), &f);
                match coarse {
                    Some(c) => 2.0 * a - one(&c.0, &|i| C64::new(c.1[i], 0.0), &f),
                    None => a,
                }
            }
            Potential::Complex { fine, coarse } => {
                let a = one(&fine.0, &|i| fine.1[i], &f);
                match coarse {
                    Some(c) => 2.0 * a - one(&c.0, &|i| c.1[i], &f),
                    None => a,
                }
            }
        }
    }
}

impl SectionSolver {
    /// Build the solver for a half contour `[y, z]` ordered keel → waterline, waterline at
    /// `z = 0` (as from `Station::wetted_contour`).
    ///
    /// Input rules (tolerant where unambiguous, typed errors otherwise):
    /// * every coordinate finite ([`SectionError::NonFinite`]); `y ≥ 0` (tiny negative values
    ///   within 1e-9 of the contour size are set to 0, otherwise
    ///   [`SectionError::NegativeHalfBreadth`]);
    /// * points above `z = 0` are clipped at the first crossing of the waterline; a contour that
    ///   never reaches `z = 0` is [`SectionError::OpenContour`];
    /// * if the first point is off the centreline, `(0, z_first)` is prepended; leading points on
    ///   the centreline (a zero-thickness fin) are dropped except the last; duplicates removed;
    /// * an empty contour, zero draft or zero waterline beam gives a valid solver with zero
    ///   coefficients.
    ///
    /// `options.segments` must be ≥ 4 (odd values are rounded up to even).
    pub fn new(
        contour: &[[f64; 2]],
        options: &SolverOptions,
    ) -> Result<SectionSolver, SectionError> {
        Self::build(contour, options, Quadrature::Standard)
    }

    /// Same as [`SectionSolver::new`] with a much denser quadrature of the wave part everywhere
    /// (8-point Gauss on graded sub-intervals). Slow; for verifying the production quadrature.
    pub fn new_reference_quadrature(
        contour: &[[f64; 2]],
        options: &SolverOptions,
    ) -> Result<SectionSolver, SectionError> {
        Self::build(contour, options, Quadrature::Reference)
    }

    fn build(
        contour: &[[f64; 2]],
        options: &SolverOptions,
        quadrature: Quadrature,
    ) -> Result<SectionSolver, SectionError> {
        if options.segments < 4 || options.segments > 4096 {
            return Err(SectionError::InvalidOption {
                field: "segments",
                value: options.segments as f64,
                reason: "must be between 4 and 4096",
            });
        }
        let n = options.segments + options.segments % 2;
        let mut opts = options.clone();
        opts.segments = n;
        match geometry::validate(contour)? {
            geometry::Validated::Degenerate { half_beam } => Ok(SectionSolver {
                kind: Kind::Degenerate,
                options: opts,
                quadrature,
                half_beam,
                draft: 0.0,
                area: 0.0,
            }),
            geometry::Validated::Contour(c) => {
                let half_beam = c.points.last().map(|p| p[0]).unwrap_or(0.0);
                let draft = -c.points.iter().map(|p| p[1]).fold(0.0, f64::min);
                let area = geometry::full_area(&c.points);
                Ok(SectionSolver {
                    kind: Kind::Wetted(Box::new(Lazy {
                        contour: c,
                        segments: n,
                        richardson: opts.richardson,
                        meshes: OnceLock::new(),
                    })),
                    options: opts,
                    quadrature,
                    half_beam,
                    draft,
                    area,
                })
            }
        }
    }

    /// Drop the refined high-frequency meshes cached by earlier solves and the base meshes'
    /// per-mesh logarithms (memory; rebuilt when needed). Called once a section's frequency
    /// table is built.
    pub(crate) fn release_refined_meshes(&self) {
        if let Kind::Wetted(w) = &self.kind {
            if let Some(w) = w.meshes.get() {
                w.release_refined();
            }
        }
    }

    /// Waterline beam (full) \[m\].
    pub fn beam(&self) -> f64 {
        2.0 * self.half_beam
    }

    /// Draft (depth of the deepest contour point below the waterline) \[m\].
    pub fn draft(&self) -> f64 {
        self.draft
    }

    /// Full (both halves) immersed section area \[m²\].
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The options in use (segments rounded to even).
    pub fn options(&self) -> &SolverOptions {
        &self.options
    }

    /// Panel nodes `[y, z]` of the finest half-contour mesh (keel → waterline); empty for a
    /// degenerate section.
    pub fn panel_nodes(&self) -> Vec<[f64; 2]> {
        match &self.kind {
            Kind::Degenerate => Vec::new(),
            Kind::Wetted(w) => {
                let fine = &w.get().base.fine;
                let mut v: Vec<[f64; 2]> = fine.hull.iter().map(|p| p.a).collect();
                if let Some(l) = fine.hull.last() {
                    v.push(l.b);
                }
                v
            }
        }
    }

    /// Infinite-frequency heave added mass a33∞ [kg/m] (`ψ = 0` on the free surface),
    /// Richardson-extrapolated when enabled. `rho` in kg/m³.
    pub fn added_mass_inf(&self, rho: f64) -> f64 {
        match &self.kind {
            Kind::Degenerate => 0.0,
            Kind::Wetted(w) => {
                let w = w.get();
                let (fine, coarse) = (&w.base.fine, &w.base.coarse);
                let c = match coarse {
                    Some(c) => 2.0 * fine.a33_inf_per_rho - c.a33_inf_per_rho,
                    None => fine.a33_inf_per_rho,
                };
                rho * c
            }
        }
    }

    /// Solve the heave radiation problem at frequency `omega` [rad/s] (> 0, or `f64::INFINITY`
    /// for the `ψ = 0` limit), water density `rho` [kg/m³] and gravity `g` [m/s²].
    pub fn solve(&self, omega: f64, rho: f64, g: f64) -> Result<SectionSolution, SectionError> {
        self.solve_with(omega, rho, g, false)
    }

    /// [`SectionSolver::solve`] on the coarse mesh of the Richardson pair alone (about a fifth
    /// of the pair's cost, without the extrapolation: first-order accurate, ~1 % at
    /// `segments = 32`); the pair's solve when there is no pair (Richardson off). For estimates
    /// that need no more, such as an error scale.
    pub(crate) fn solve_coarse(
        &self,
        omega: f64,
        rho: f64,
        g: f64,
    ) -> Result<SectionSolution, SectionError> {
        self.solve_with(omega, rho, g, true)
    }

    fn solve_with(
        &self,
        omega: f64,
        rho: f64,
        g: f64,
        coarse_only: bool,
    ) -> Result<SectionSolution, SectionError> {
        if omega.is_nan() || omega <= 0.0 {
            return Err(SectionError::InvalidParameter {
                field: "omega",
                value: omega,
                extra: "; +inf is allowed",
            });
        }
        for (field, value) in [("rho", rho), ("g", g)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SectionError::InvalidParameter {
                    field,
                    value,
                    extra: "",
                });
            }
        }
        let wet = match &self.kind {
            Kind::Degenerate => {
                return Ok(SectionSolution {
                    omega,
                    added_mass: 0.0,
                    damping: 0.0,
                    damping_pressure: 0.0,
                    wave_amplitude_ratio: 0.0,
                    reciprocal_condition: 1.0,
                    irregular_frequency_suspected: false,
                    potential: Potential::Zero,
                })
            }
            Kind::Wetted(w) => w.get(),
        };
        if omega.is_infinite() {
            let (fine, coarse) = (&wet.base.fine, &wet.base.coarse);
            return Ok(SectionSolution {
                omega,
                added_mass: self.added_mass_inf(rho),
                damping: 0.0,
                damping_pressure: 0.0,
                wave_amplitude_ratio: 0.0,
                reciprocal_condition: 1.0,
                irregular_frequency_suspected: false,
                potential: Potential::Real {
                    fine: (fine.clone(), Arc::new(fine.psi_inf.clone())),
                    coarse: coarse
                        .as_ref()
                        .map(|c| (c.clone(), Arc::new(c.psi_inf.clone()))),
                },
            });
        }
        let k = omega * omega / g;
        if !(k.is_finite() && k > 0.0) {
            return Err(SectionError::InvalidParameter {
                field: "omega",
                value: omega,
                extra: "; omega²/g overflowed or underflowed",
            });
        }
        let lid = self.options.irregular_frequency_removal;
        let lvl = wet.level(wet.level_for(k), self.options.richardson);
        let (fine, coarse) = match (&lvl.coarse, coarse_only) {
            (Some(c), true) => (c, &None),
            _ => (&lvl.fine, &lvl.coarse),
        };
        let sf = fine.solve(k, lid, self.quadrature);
        let sc = coarse.as_ref().map(|c| c.solve(k, lid, self.quadrature));
        // a33 and the pressure-integral damping from ψ; the radiated-wave amplitude from the
        // complex far-field amplitude (Richardson on the complex value, so Ā stays ≥ 0).
        let coef = |s: &MeshSolution| -> (f64, f64) {
            (
                -2.0 * rho * s.half_sum.re,
                2.0 * rho * omega * s.half_sum.im,
            )
        };
        let (af, bf) = coef(&sf);
        let (a, bp, far) = match &sc {
            Some(c) => {
                let (ac, bc) = coef(c);
                (2.0 * af - ac, 2.0 * bf - bc, 2.0 * sf.far - c.far)
            }
            None => (af, bf, sf.far),
        };
        let w = k * far.norm();
        // Damping from the radiated energy flux (docs/theory.md §2.7): b33 = ρ g² Ā² / ω³.
        let b = rho * g * g * w * w / (omega * omega * omega);
        for (what, v) in [
            ("added mass", a),
            ("damping", b),
            ("pressure damping", bp),
            ("wave amplitude ratio", w),
        ] {
            if !v.is_finite() {
                return Err(SectionError::NonFiniteResult { omega, what });
            }
        }
        let rc = sf
            .rcond
            .min(sc.as_ref().map(|c| c.rcond).unwrap_or(f64::INFINITY));
        Ok(SectionSolution {
            omega,
            added_mass: a,
            damping: b,
            damping_pressure: bp,
            wave_amplitude_ratio: w,
            reciprocal_condition: sf.rcond,
            irregular_frequency_suspected: rc
                < if lid {
                    IRREGULAR_FREQUENCY_RCOND_LID
                } else {
                    IRREGULAR_FREQUENCY_RCOND
                },
            potential: Potential::Complex {
                fine: (fine.clone(), sf.psi),
                coarse: match (coarse, sc) {
                    (Some(c), Some(s)) => Some((c.clone(), s.psi)),
                    _ => None,
                },
            },
        })
    }
}
