//! Classical fourth-order Runge–Kutta with the memory convolution on a ring-buffer history
//! (docs/theory.md §8). This file holds the integrator only; a whole run (observers, statistics,
//! the frequency-domain start) is [`crate::simulation::simulate`].
//!
//! * Fixed step Δt equal to the kernel step (default: [`crate::simulation::default_time_step`]).
//! * Memory within a step: with `H_k = Σ_{j≥1} Δt w_j [K^v_j v_{k−j} + K^d_j x_{k−j}]` (the fixed
//!   past part of the trapezoid sum at t_k), stage 1 (t_n) uses `H_n`, stage 4 (t_{n+1}) `H_{n+1}`,
//!   stages 2–3 (t_n + Δt/2) the quadratic interpolation `(3H_{n+1} + 6H_n − H_{n−1})/8`; the
//!   τ ∈ [0, Δt] end weight `Δt/2 K(0)` always multiplies the stage value. One convolution per step.
//! * The history is a pre-allocated, mirrored ring buffer (each sample stored twice so the window
//!   of the last `len` samples is one contiguous slice). The step loop allocates nothing.
//! * Initialisation: the history for t ∈ [−t_m, 0] follows the [`InitialCondition`]; the
//!   frequency-domain start uses the solution that the discretised model realises
//!   ([`CumminsModel::harmonic_response`]), so a linear regular-wave run is periodic from t = 0.
//! * Every step's state is checked; a non-finite value stops the run with [`SimError::NonFinite`].

use nalgebra::Vector2;
use num_complex::Complex64 as C64;

use crate::error::SimError;
use crate::model::{CumminsModel, ModelError, RestoringAt, RestoringSample};
use crate::observe::StepSample;
use crate::phasor::{PhasorClock, WavePhase};
use crate::state_space::StateSpaceStepper;
use crate::wave::{ramp_factor, RampedWave, WaveComponent, WaveField};

/// How the motion before t = 0 is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InitialCondition {
    /// At rest at x = 0 for t ≤ 0 (use with a ramp).
    Rest,
    /// Held at a displacement for t < 0 and released at t = 0 with zero velocity (free decay).
    Displaced {
        /// Heave \[m\].
        heave: f64,
        /// Pitch \[rad\].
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

/// Pre-allocated mirrored ring buffer of the last `len` states `x3, x5, v3, v5`, one column per
/// quantity (structure of arrays, so the convolution reads each as a contiguous slice).
#[derive(Debug, Clone)]
pub struct History {
    len: usize,
    pos: usize,
    /// Columns x3, x5, v3, v5, each of `2·len` samples (every sample stored twice).
    columns: [Vec<f64>; 4],
}

impl History {
    /// A history of `len` samples, all zero.
    pub fn new(len: usize) -> Self {
        History {
            len,
            pos: 0,
            columns: std::array::from_fn(|_| vec![0.0; 2 * len]),
        }
    }

    /// Push the newest sample (x3, x5, v3, v5); the oldest is dropped.
    #[inline]
    pub fn push(&mut self, s: [f64; 4]) {
        if self.len == 0 {
            return;
        }
        self.pos = (self.pos + 1) % self.len;
        for (column, value) in self.columns.iter_mut().zip(s) {
            column[self.pos] = value;
            column[self.pos + self.len] = value;
        }
    }

    /// The last `len` samples of x3, x5, v3 and v5, oldest first, newest last.
    #[inline]
    pub fn columns(&self) -> [&[f64]; 4] {
        let start = if self.len == 0 { 0 } else { self.pos + 1 };
        let end = start + self.len;
        let c = &self.columns;
        [
            &c[0][start..end],
            &c[1][start..end],
            &c[2][start..end],
            &c[3][start..end],
        ]
    }
}

/// Lags summed per pass of the convolution: independent partial sums (one per lag modulo 4), so
/// the loop is not bound by the latency of one running sum and vectorises across lags.
const LANES: usize = 4;

/// Steps whose convolutions share one pass over the kernels (see [`Convolution`]).
const STEPS: usize = 4; // `far_parts_lanes` has one accumulator per step

/// The memory convolution of the step loop over kernels built once per run.
///
/// The kernels are stored in blocks of [`LANES`] lags: per block the columns `[K^v_33, K^v_53,
/// K^v_35, K^v_55, K^d_33, K^d_53, K^d_35, K^d_55]` over its lags (trapezoid-weighted, oldest lag
/// first, as [`crate::model::MemoryKernels`]), the lags left over one per row.
///
/// The sum at step `n + m` (window `W_m`, newest sample last) is `Σ_i K_i W_m[i]`. For
/// `m < STEPS` its terms with `i < L − m` use samples already in the window at step `n`
/// (`W_m[i] = W_0[i + m]`), so at every [`STEPS`]-th step one pass over the kernels computes these
/// "far" parts of the next [`STEPS`] sums (each kernel value is loaded once for four sums, which
/// halves the cost of this memory-bound loop); each step then adds its `m` newest terms. Lane `l`
/// of a sum holds its lags `≡ l (mod 4)`, the lanes and the newest terms are combined in a fixed
/// order: deterministic, and different from one running sum by float rounding only. The AVX build
/// performs exactly the same operations (no fused multiply-add), so both give the same bits.
#[derive(Debug, Clone, Default)]
struct Convolution {
    blocks: Vec<[[f64; LANES]; 8]>,
    rest: Vec<[f64; 8]>,
    /// Whether the CPU runs the AVX build of the sum (same arithmetic, wider registers).
    avx: bool,
    /// The far parts of the current group of steps, and the position in it.
    far: [[f64; 2]; STEPS],
    phase: usize,
}

impl Convolution {
    fn new(model: &CumminsModel) -> Self {
        let m = &model.memory;
        let (pv, pd) = (&m.past_velocity, &m.past_displacement);
        #[cfg(target_arch = "x86_64")]
        let avx = std::arch::is_x86_feature_detected!("avx");
        #[cfg(not(target_arch = "x86_64"))]
        let avx = false;
        Self::from_lags(m.len, avx, |i| {
            [
                pv[0][i], pv[2][i], pv[1][i], pv[3][i], pd[0][i], pd[2][i], pd[1][i], pd[3][i],
            ]
        })
    }

    /// `len` lags of interleaved kernels `lag(i)` (the layout of [`Convolution`]).
    fn from_lags(len: usize, avx: bool, lag: impl Fn(usize) -> [f64; 8]) -> Self {
        let full = len / LANES;
        let blocks = (0..full)
            .map(|b| std::array::from_fn(|c| std::array::from_fn(|l| lag(b * LANES + l)[c])))
            .collect();
        Convolution {
            blocks,
            rest: (full * LANES..len).map(lag).collect(),
            avx,
            far: [[0.0; 2]; STEPS],
            phase: 0,
        }
    }

    /// The 8 kernel values of lag `i`.
    #[inline]
    fn lag(&self, i: usize) -> [f64; 8] {
        match self.blocks.get(i / LANES) {
            Some(b) => {
                let l = i % LANES;
                [
                    b[0][l], b[1][l], b[2][l], b[3][l], b[4][l], b[5][l], b[6][l], b[7][l],
                ]
            }
            None => self.rest[i - self.blocks.len() * LANES],
        }
    }

    /// Past part of the convolution `H` for the history just pushed (call once after every push;
    /// allocation-free).
    #[inline]
    fn next(&mut self, h: &History) -> Vector2<f64> {
        let cols = h.columns();
        let len = cols[0].len();
        if self.phase == 0 {
            self.far = self.far_parts(cols);
        }
        let m = self.phase;
        self.phase = (m + 1) % STEPS;
        let [mut h3, mut h5] = self.far[m];
        // The m newest lags, whose samples arrived after the far parts were formed.
        for i in len.saturating_sub(m)..len {
            let (k, [x3, x5, v3, v5]) = (self.lag(i), sample(cols, i));
            h3 += k[0] * v3 + k[2] * v5 + k[4] * x3 + k[6] * x5;
            h5 += k[1] * v3 + k[3] * v5 + k[5] * x3 + k[7] * x5;
        }
        Vector2::new(h3, h5)
    }

    #[inline]
    fn far_parts(&self, cols: [&[f64]; 4]) -> [[f64; 2]; STEPS] {
        #[cfg(target_arch = "x86_64")]
        if self.avx {
            // SAFETY: `avx` is set only where the CPU reports AVX (`Convolution::new`).
            return unsafe { far_parts_avx(self, cols) };
        }
        far_parts_lanes(self, cols)
    }
}

/// [`far_parts_lanes`] with AVX intrinsics: the same multiplications and additions in the same
/// order (no fused multiply-add), 4 steps a register, so both give the same bits.
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn far_parts_avx(conv: &Convolution, cols: [&[f64]; 4]) -> [[f64; 2]; STEPS] {
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_broadcast_sd, _mm256_loadu_pd, _mm256_mul_pd,
        _mm256_setzero_pd, _mm256_storeu_pd,
    };
    let len = cols[0].len();
    let shared = shared_blocks(conv, len);
    let mut acc: [[__m256d; LANES]; 2] = [[_mm256_setzero_pd(); LANES]; 2];
    if shared > 0 {
        // Lags 0 .. 4·shared − 1 plus STEPS − 1 newer samples are read.
        let span = shared * LANES + STEPS - 1;
        let [a3, a5, b3, b5] = cols.map(|c| c[..span].as_ptr());
        for (b, k) in conv.blocks[..shared].iter().enumerate() {
            for l in 0..LANES {
                let i = b * LANES + l;
                // SAFETY: i + STEPS ≤ span, within the columns (checked by the slicing above).
                let (xa3, xa5, xb3, xb5) = unsafe {
                    (
                        _mm256_loadu_pd(a3.add(i)),
                        _mm256_loadu_pd(a5.add(i)),
                        _mm256_loadu_pd(b3.add(i)),
                        _mm256_loadu_pd(b5.add(i)),
                    )
                };
                for (r, acc) in acc.iter_mut().enumerate() {
                    let kk = |c: usize| _mm256_broadcast_sd(&k[c][l]);
                    let mut t = _mm256_mul_pd(kk(r), xb3);
                    t = _mm256_add_pd(t, _mm256_mul_pd(kk(2 + r), xb5));
                    t = _mm256_add_pd(t, _mm256_mul_pd(kk(4 + r), xa3));
                    t = _mm256_add_pd(t, _mm256_mul_pd(kk(6 + r), xa5));
                    acc[l] = _mm256_add_pd(acc[l], t);
                }
            }
        }
    }
    let mut sums = [[[0.0f64; STEPS]; LANES]; 2];
    for (sum, acc) in sums.iter_mut().zip(&acc) {
        for (s, a) in sum.iter_mut().zip(acc) {
            // SAFETY: `s` holds 4 doubles.
            unsafe { _mm256_storeu_pd(s.as_mut_ptr(), *a) };
        }
    }
    finish(conv, cols, shared, sums)
}

/// Blocks whose lags all have their samples for every m: 4b + 3 + (STEPS − 1) < L.
#[inline(always)]
fn shared_blocks(conv: &Convolution, len: usize) -> usize {
    ((len + 1).saturating_sub(STEPS) / LANES).min(conv.blocks.len())
}

/// Sample `i` of the window columns `cols` (x3, x5, v3, v5).
#[inline(always)]
fn sample(cols: [&[f64]; 4], i: usize) -> [f64; 4] {
    [cols[0][i], cols[1][i], cols[2][i], cols[3][i]]
}

/// `far[m] = Σ_{i < L − m} K_i W[i + m]` for m < [`STEPS`] over the window columns `cols`
/// (x3, x5, v3, v5), see [`Convolution`].
///
/// The accumulators are `acc[r][l][m]`: row `r`, lags ≡ `l` (mod 4), step `m`. For lag `i` the
/// samples of the four steps, `W[i..i + 4]`, are contiguous, so the AVX build
/// ([`far_parts_avx`]) loads them as one register per column and broadcasts each kernel value:
/// 8 accumulator registers, which leave room in the 16 AVX registers (holding 4 lags of the
/// kernels a register instead needs 8 more and spills). Each entry sees the products, sums and
/// order that the layout of [`Convolution`] defines, so every build gives the same bits.
#[inline]
fn far_parts_lanes(conv: &Convolution, cols: [&[f64]; 4]) -> [[f64; 2]; STEPS] {
    let len = cols[0].len();
    let shared = shared_blocks(conv, len);
    let mut acc = [[[0.0f64; STEPS]; LANES]; 2];
    let [a3, a5, b3, b5] = cols;
    for (b, k) in conv.blocks[..shared].iter().enumerate() {
        for l in 0..LANES {
            let i = b * LANES + l;
            for (r, acc) in acc.iter_mut().enumerate() {
                for (m, acc) in acc[l].iter_mut().enumerate() {
                    let j = i + m;
                    *acc += k[r][l] * b3[j]
                        + k[2 + r][l] * b5[j]
                        + k[4 + r][l] * a3[j]
                        + k[6 + r][l] * a5[j];
                }
            }
        }
    }
    finish(conv, cols, shared, acc)
}

/// The far parts from the accumulators `acc[r][l][m]` of the `shared` blocks: each step's
/// remaining lags one by one into lane 0, then the lanes combined in a fixed order.
#[inline(always)]
fn finish(
    conv: &Convolution,
    cols: [&[f64]; 4],
    shared: usize,
    acc: [[[f64; STEPS]; LANES]; 2],
) -> [[f64; 2]; STEPS] {
    let len = cols[0].len();
    std::array::from_fn(|m| {
        let mut lanes = [[0.0f64; LANES]; 2];
        for (r, lane) in lanes.iter_mut().enumerate() {
            *lane = std::array::from_fn(|l| acc[r][l][m]);
        }
        for i in shared * LANES..len.saturating_sub(m) {
            let k = conv.lag(i);
            let [x3, x5, v3, v5] = sample(cols, i + m);
            for (r, acc) in lanes.iter_mut().enumerate() {
                acc[0] += k[r] * v3 + k[2 + r] * v5 + k[4 + r] * x3 + k[6 + r] * x5;
            }
        }
        let total = |a: [f64; LANES]| (a[0] + a[1]) + (a[2] + a[3]);
        [total(lanes[0]), total(lanes[1])]
    })
}

/// Memory force of the state-space radiation states (zero without state-space radiation).
#[inline]
fn radiation_output(model: &CumminsModel, r: Option<&StateSpaceStepper>) -> Vector2<f64> {
    match (model.state_space.as_ref(), r) {
        (Some(ss), Some(r)) => r.output(ss),
        _ => Vector2::zeros(),
    }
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
    /// The memory convolution ([`Convolution`]).
    convolution: Convolution,
    h_prev: Vector2<f64>,
    h_cur: Vector2<f64>,
    h_next: Vector2<f64>,
    /// Acceleration and restoring sample at the current state (FSAL: stage 1 of the next step).
    a_cur: Vector2<f64>,
    rest_cur: RestoringSample,
    /// Radiation states when the model uses state-space radiation instead of the convolution.
    radiation: Option<StateSpaceStepper>,
    /// `e^{iω_e t}` of the excitation components at the stage times (module [`crate::phasor`]).
    excitation_clock: PhasorClock,
    /// The same for the wave's harmonic components, if the field is such a sum.
    wave_clock: Option<WaveClock<'a>>,
}

/// The wave's harmonic components (as the field reports them at t = 0), their rotors at the stage
/// times and their complex amplitudes `a_n e^{iε_n}` at O.
struct WaveClock<'a> {
    components: &'a [WaveComponent],
    clock: PhasorClock,
    at_origin: Vec<C64>,
}

/// Which of a step's distinct stage times.
#[derive(Clone, Copy)]
enum Stage {
    /// t_k.
    Start,
    /// t_k + Δt/2.
    Mid,
    /// t_k + Δt.
    End,
}

fn rotors(clock: &PhasorClock, stage: Stage) -> &[C64] {
    match stage {
        Stage::Start => clock.now(),
        Stage::Mid => clock.mid(),
        Stage::End => clock.end(),
    }
}

impl<'a> Integrator<'a> {
    /// Set up the history and the state at t = 0. `initial` must not be `FrequencyDomain` (resolve
    /// it to `Harmonic` first, see [`crate::simulation::simulate`]).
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
        let mut convolution = Convolution::new(model);
        let mut history = History::new(len);
        // Fill samples t_{−len−1} … t_{−2}; then H_{−1}; push t_{−1}: H_0; push t_0: H_1.
        let first = -(len as isize) - 1;
        for j in first..=-2 {
            history.push(state_at(j as f64 * dt));
        }
        let h_prev = convolution.next(&history);
        history.push(state_at(-dt));
        let h_cur = convolution.next(&history);
        let s0 = state_at(0.0);
        history.push(s0);
        let h_next = convolution.next(&history);
        let radiation = model.state_space.as_ref().map(|ss| {
            let motion = match initial {
                InitialCondition::Rest | InitialCondition::FrequencyDomain => None,
                InitialCondition::Displaced { heave, pitch } => Some((
                    C64::new(0.0, 0.0),
                    [C64::new(heave, 0.0), C64::new(pitch, 0.0)],
                )),
                InitialCondition::Harmonic { omega, xi } => Some((C64::new(0.0, omega), xi)),
                InitialCondition::Mode { s, xi } => Some((s, xi)),
            };
            StateSpaceStepper::new(ss, motion)
        });
        let h_cur = h_cur + radiation_output(model, radiation.as_ref());
        let excitation_clock = PhasorClock::new(model.excitation.iter().map(|e| e.omega_e), dt);
        let wave_clock = wave.harmonic(0.0).map(|h| WaveClock {
            components: h.components,
            clock: PhasorClock::new(h.components.iter().map(|c| c.omega_e), dt),
            at_origin: h
                .components
                .iter()
                .map(|c| C64::from_polar(c.amplitude, c.phase))
                .collect(),
        });
        let mut it = Integrator {
            model,
            wave: RampedWave { wave, ramp_time },
            dt,
            step: 0,
            x: Vector2::new(s0[0], s0[1]),
            v: Vector2::new(s0[2], s0[3]),
            history,
            convolution,
            h_prev,
            h_cur,
            h_next,
            a_cur: Vector2::zeros(),
            rest_cur: RestoringSample::default(),
            radiation,
            excitation_clock,
            wave_clock,
        };
        let f0 = it.excitation(0.0, Stage::Start);
        let (x0, v0, h0) = (it.x, it.v, it.h_cur);
        let (a, r) = it.derivative(0.0, Stage::Start, &x0, &v0, &h0, &f0);
        it.h_cur -= radiation_output(model, it.radiation.as_ref());
        it.a_cur = a;
        it.rest_cur = r;
        Ok(it)
    }

    /// Ramped excitation force at stage time `t` (computed once per distinct stage time: stages
    /// 2 and 3 share t + Δt/2, stage 4 and the next step's first stage share t + Δt).
    #[inline]
    fn excitation(&self, t: f64, stage: Stage) -> Vector2<f64> {
        let ramp = ramp_factor(self.wave.ramp_time, t);
        if ramp == 0.0 {
            Vector2::zeros()
        } else {
            self.model
                .excitation_force_phased(rotors(&self.excitation_clock, stage))
                * ramp
        }
    }

    /// The wave at stage time `t` as rotating phasors (`None` if the field is not a harmonic sum
    /// or reports other components than at t = 0).
    #[inline]
    fn wave_phase(&self, t: f64, stage: Stage) -> Option<WavePhase<'_>> {
        let wc = self.wave_clock.as_ref()?;
        let h = self.wave.harmonic(t)?;
        std::ptr::eq(h.components, wc.components).then(|| WavePhase {
            components: h.components,
            rotors: rotors(&wc.clock, stage),
            factor: h.factor,
        })
    }

    /// Wave elevation at O at stage time `t` \[m\].
    fn elevation_at_origin(&self, t: f64, stage: Stage) -> f64 {
        match (self.wave_phase(t, stage), self.wave_clock.as_ref()) {
            (Some(p), Some(wc)) => {
                p.factor
                    * wc.at_origin
                        .iter()
                        .zip(p.rotors)
                        .map(|(a, r)| a.re * r.re - a.im * r.im)
                        .sum::<f64>()
            }
            _ => self.wave.elevation(0.0, t),
        }
    }

    /// Acceleration at stage time `t` for stage state (x, v), past-memory part `h` and excitation
    /// `f_exc` (from [`Self::excitation`] at `t`).
    #[inline]
    fn derivative(
        &self,
        t: f64,
        stage: Stage,
        x: &Vector2<f64>,
        v: &Vector2<f64>,
        h: &Vector2<f64>,
        f_exc: &Vector2<f64>,
    ) -> (Vector2<f64>, RestoringSample) {
        let m = self.model;
        let phase = self.wave_phase(t, stage);
        let r = m.restoring.restoring(&RestoringAt {
            heave: x[0],
            pitch: x[1],
            wave: &self.wave,
            t,
            phase: phase.as_ref(),
        });
        let mu = h + m.memory.velocity_end * v + m.memory.displacement_end * x;
        let a = m.acceleration(x, v, f_exc, &Vector2::new(r.heave, r.pitch), &mu);
        (a, r)
    }

    /// Current time \[s\].
    pub fn time(&self) -> f64 {
        self.step as f64 * self.dt
    }
    /// Current displacement (x3 \[m\], x5 \[rad\]).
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
        // State-space radiation: the radiation states take the same RK4 stages (zero otherwise).
        let ss = self.model.state_space.as_ref();
        let mut radiation = self.radiation.take();
        let mut stage =
            |i: usize, xs: &Vector2<f64>, vs: &Vector2<f64>| match (ss, radiation.as_mut()) {
                (Some(ss), Some(r)) => r.stage(ss, i, xs, vs, dt),
                _ => Vector2::zeros(),
            };
        let m2 = stage(0, &x, &v);
        let (f_mid, f_end) = (
            self.excitation(t + 0.5 * dt, Stage::Mid),
            self.excitation(t + dt, Stage::End),
        );
        let (a2, _) = self.derivative(t + 0.5 * dt, Stage::Mid, &x2, &v2, &(h_mid + m2), &f_mid);
        let x3 = x + v2 * (0.5 * dt);
        let v3 = v + a2 * (0.5 * dt);
        let m3 = stage(1, &x2, &v2);
        let (a3, _) = self.derivative(t + 0.5 * dt, Stage::Mid, &x3, &v3, &(h_mid + m3), &f_mid);
        let x4 = x + v3 * dt;
        let v4 = v + a3 * dt;
        let m4 = stage(2, &x3, &v3);
        let (a4, _) = self.derivative(t + dt, Stage::End, &x4, &v4, &(self.h_next + m4), &f_end);
        let m_new = stage(3, &x4, &v4);
        self.radiation = radiation;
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
        self.h_next = self.convolution.next(&self.history);
        if let Some((_, value)) = self.radiation.as_ref().and_then(|r| r.non_finite()) {
            return Err(SimError::NonFinite {
                step: self.step,
                time,
                field: "radiation state",
                value,
            });
        }
        let (a, r) = self.derivative(time, Stage::End, &xn, &vn, &(self.h_cur + m_new), &f_end);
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
        let wave_elevation_at_origin = self.elevation_at_origin(time, Stage::End);
        self.excitation_clock.advance();
        if let Some(wc) = self.wave_clock.as_mut() {
            wc.clock.advance();
        }
        Ok(StepSample {
            step: self.step,
            time,
            heave: xn[0],
            pitch: xn[1],
            heave_velocity: vn[0],
            pitch_velocity: vn[1],
            wetted_volume: r.wetted_volume,
            wave_elevation_at_origin,
            restoring_heave: r.heave,
            restoring_pitch: r.pitch,
            emerged_sections: r.emerged_sections,
            deck_immersed_sections: r.deck_immersed_sections,
        })
    }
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

    /// The lag-per-lane form of the far parts (the layout's definition in [`Convolution`]):
    /// one register of 4 lags per kernel column and step.
    fn far_parts_by_lag(conv: &Convolution, cols: [&[f64]; 4]) -> [[f64; 2]; STEPS] {
        let shared = shared_blocks(conv, cols[0].len());
        let mut acc = [[[0.0f64; LANES]; 2]; STEPS];
        for (b, k) in conv.blocks[..shared].iter().enumerate() {
            for (m, acc) in acc.iter_mut().enumerate() {
                let x = |c: usize| &cols[c][m + b * LANES..m + b * LANES + LANES];
                let (a3, a5, b3, b5) = (x(0), x(1), x(2), x(3));
                for r in 0..2 {
                    for l in 0..LANES {
                        acc[r][l] += k[r][l] * b3[l]
                            + k[2 + r][l] * b5[l]
                            + k[4 + r][l] * a3[l]
                            + k[6 + r][l] * a5[l];
                    }
                }
            }
        }
        // The same tail (the remaining lags into lane 0, the lanes combined) for both forms.
        finish(
            conv,
            cols,
            shared,
            std::array::from_fn(|r| std::array::from_fn(|l| std::array::from_fn(|m| acc[m][r][l]))),
        )
    }

    #[test]
    fn step_lanes_equal_lag_lanes_to_the_bit() {
        let kernel = |i: usize| -> [f64; 8] {
            std::array::from_fn(|c| ((i * 11 + c * 5) as f64 * 0.29).cos() * (1.0 + c as f64))
        };
        for len in [0, 1, 3, 4, 5, 6, 7, 8, 9, 15, 16, 17, 100, 1601] {
            let conv = Convolution::from_lags(len, false, kernel);
            let mut h = History::new(len);
            for n in 0..2 * len + 9 {
                h.push(std::array::from_fn(|c| {
                    ((n * 3 + c) as f64 * 0.17).sin() * 10f64.powi(c as i32 - 1)
                }));
                let cols = h.columns();
                let want = far_parts_by_lag(&conv, cols);
                assert_eq!(far_parts_lanes(&conv, cols), want, "len {len}, n {n}");
                #[cfg(target_arch = "x86_64")]
                if std::arch::is_x86_feature_detected!("avx") {
                    // SAFETY: the CPU reports AVX.
                    assert_eq!(
                        unsafe { far_parts_avx(&conv, cols) },
                        want,
                        "len {len}, n {n}"
                    );
                }
            }
        }
    }

    #[test]
    fn grouped_convolution_equals_the_direct_sum() {
        // Kernels and states of mixed signs and scales; window lengths around the block sizes.
        let kernel = |i: usize| -> [f64; 8] {
            std::array::from_fn(|c| ((i * 7 + c * 3) as f64 * 0.37).sin() * (1.0 + c as f64))
        };
        let state = |n: usize| -> [f64; 4] {
            std::array::from_fn(|c| ((n * 5 + c) as f64 * 0.11).cos() * 10f64.powi(c as i32 - 2))
        };
        for len in [0, 1, 2, 3, 4, 5, 7, 8, 9, 17, 100, 1001] {
            let mut h = History::new(len);
            let mut plain = Convolution::from_lags(len, false, kernel);
            #[cfg(target_arch = "x86_64")]
            let mut wide =
                Convolution::from_lags(len, std::arch::is_x86_feature_detected!("avx"), kernel);
            for n in 0..3 * len + 11 {
                h.push(state(n));
                let got = plain.next(&h);
                // Direct sum in one pass, as the convolution is defined.
                let cols = h.columns();
                let (mut d3, mut d5, mut scale) = (0.0, 0.0, 0.0);
                for i in 0..len {
                    let (k, [x3, x5, v3, v5]) = (kernel(i), cols.map(|c| c[i]));
                    d3 += k[0] * v3 + k[2] * v5 + k[4] * x3 + k[6] * x5;
                    d5 += k[1] * v3 + k[3] * v5 + k[5] * x3 + k[7] * x5;
                    scale += k.iter().map(|v| v.abs()).sum::<f64>() * 10.0;
                }
                // Only the grouping of the sum differs: ≤ len · ε · Σ|terms| (ε = 1.1e-16).
                let tol = 1e-15 * (len as f64 + 1.0) * scale + 1e-300;
                assert!(
                    (got[0] - d3).abs() <= tol && (got[1] - d5).abs() <= tol,
                    "len {len}, n {n}"
                );
                // The AVX build performs the very same operations: identical bits.
                #[cfg(target_arch = "x86_64")]
                assert_eq!(wide.next(&h), got, "len {len}, n {n}");
            }
        }
    }

    #[test]
    fn ring_buffer_window() {
        let mut h = History::new(3);
        for i in 1..=5 {
            h.push([i as f64, 0.0, 0.0, 0.0]);
        }
        assert_eq!(h.columns()[0], [3.0, 4.0, 5.0]);
        // No memory (state-space radiation, memory off): an empty window, no convolution.
        let mut empty = History::new(0);
        empty.push([1.0; 4]);
        assert!(empty.columns()[0].is_empty());
        assert_eq!(Convolution::default().next(&empty), Vector2::zeros());
    }
}
