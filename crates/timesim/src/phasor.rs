//! The trigonometry of the incident wave and the excitation by rotation (docs/theory.md §8).
//!
//! Every wave or excitation component `n` enters the step loop through `e^{iω_n t}` at the three
//! distinct RK4 stage times `t_k`, `t_k + Δt/2`, `t_k + Δt`. Instead of a `sin_cos` per component,
//! stage and station, a [`PhasorClock`] keeps `P_n(t_k) = e^{iω_n t_k}` and multiplies it by the
//! precomputed half-step rotor `R_n = e^{iω_n Δt/2}` twice per step; the stations' spatial phases
//! `a_n e^{i(k_n x_s + ε_n)}` are tabulated once per run (`hydrostatics::StationPhases`), so a
//! station's elevation is `Re[Σ_n q_{n,s} P_n(t)]`.
//!
//! Drift bound: a product of two unit complex numbers rounded to f64 errs by at most 4ε
//! (ε = 2⁻⁵³) in modulus and phase, and `R_n` itself by ε, so after `m` rotations
//! `|P̃_n − P_n| ≤ 5mε`. The clock re-evaluates `P_n` directly (`sin_cos` of ω_n·t at the very
//! times the integrator uses) every [`RENORMALISE_EVERY`] steps, so `m ≤ 2·RENORMALISE_EVERY`
//! and the error stays below `10 · 256 · 1.1e-16 ≈ 2.8e-13`, less than the rounding of the argument
//! `ω_n t` of a direct `cos` after ~500 s (|ω t| > 2⁹ ⇒ ulp ≥ 1.1e-13). Deterministic: the
//! same run gives bit-identical phasors.

use num_complex::Complex64 as C64;

use crate::wave::WaveComponent;

/// Steps between direct re-evaluations of the phasors (the drift bound of the module docs).
pub const RENORMALISE_EVERY: usize = 256;

/// The incident wave at one stage time as rotating phasors: `ζ(x, t) = factor · Σ_n Re[a_n
/// e^{i(k_n x + ε_n)} rotors_n]` with `rotors_n = e^{iω_{e,n} t}`.
#[derive(Debug, Clone, Copy)]
pub struct WavePhase<'a> {
    /// The wave's components (amplitude, wavenumber, encounter frequency, phase).
    pub components: &'a [WaveComponent],
    /// `e^{iω_{e,n} t}` of each component at the stage time.
    pub rotors: &'a [C64],
    /// The common factor (start-up ramp) at the stage time [–].
    pub factor: f64,
}

/// `e^{iω_n t}` of a set of frequencies at the stage times of a fixed-step integrator (module docs).
#[derive(Debug, Clone)]
pub struct PhasorClock {
    omega: Vec<f64>,
    half: Vec<C64>,
    now: Vec<C64>,
    mid: Vec<C64>,
    end: Vec<C64>,
    dt: f64,
    step: usize,
}

#[inline]
fn exact(omega: f64, t: f64) -> C64 {
    let (s, c) = (omega * t).sin_cos();
    C64::new(c, s)
}

impl PhasorClock {
    /// A clock for frequencies `omega` [rad/s] and step `dt` \[s\] at step 0 (t = 0); the stage
    /// phasors of the first step are ready.
    pub fn new(omega: impl IntoIterator<Item = f64>, dt: f64) -> Self {
        let omega: Vec<f64> = omega.into_iter().collect();
        let half = omega.iter().map(|&w| exact(w, 0.5 * dt)).collect();
        let n = omega.len();
        let mut clock = PhasorClock {
            omega,
            half,
            now: vec![C64::new(1.0, 0.0); n],
            mid: vec![C64::new(0.0, 0.0); n],
            end: vec![C64::new(0.0, 0.0); n],
            dt,
            step: 0,
        };
        clock.stages();
        clock
    }

    /// Number of frequencies.
    pub fn len(&self) -> usize {
        self.omega.len()
    }

    /// Whether the clock has no frequencies.
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }

    /// `e^{iω t_k}` at the current step's start `t_k = k·Δt`.
    #[inline]
    pub fn now(&self) -> &[C64] {
        &self.now
    }

    /// `e^{iω (t_k + Δt/2)}`.
    #[inline]
    pub fn mid(&self) -> &[C64] {
        &self.mid
    }

    /// `e^{iω (k + 1)Δt}`.
    #[inline]
    pub fn end(&self) -> &[C64] {
        &self.end
    }

    /// Move to the next step (allocation-free): the end phasors become the start ones and the
    /// next step's mid and end phasors are rotated (or re-evaluated, module docs).
    #[inline]
    pub fn advance(&mut self) {
        std::mem::swap(&mut self.now, &mut self.end);
        self.step += 1;
        self.stages();
    }

    fn stages(&mut self) {
        if (self.step + 1).is_multiple_of(RENORMALISE_EVERY) {
            // The integrator's own stage times: t + 0.5Δt with t = kΔt, and (k + 1)Δt.
            let t = self.step as f64 * self.dt;
            let t_end = (self.step + 1) as f64 * self.dt;
            for ((m, e), &w) in self.mid.iter_mut().zip(&mut self.end).zip(&self.omega) {
                *m = exact(w, t + 0.5 * self.dt);
                *e = exact(w, t_end);
            }
        } else {
            for (((m, e), &p), &r) in self
                .mid
                .iter_mut()
                .zip(&mut self.end)
                .zip(&self.now)
                .zip(&self.half)
            {
                *m = p * r;
                *e = *m * r;
            }
        }
    }
}

/// The incident wave's elevation at a few fixed points `x_p` [m from O], sampled once per time
/// step by an observer, by rotation: `ζ(x_p, t) = Re Σ_n a_n e^{i(k_n x_p + ε_n)} e^{iω_{e,n} t}`
/// (no ramp) with `e^{iω_{e,n} t}` advanced by the full-step rotor `e^{iω_{e,n} Δt}` between
/// consecutive steps and re-evaluated directly every [`RENORMALISE_EVERY`] steps or after a gap,
/// so the drift bound of the module docs holds (≤ 5·256·ε ≈ 2.8e-13 of each amplitude).
#[derive(Debug, Clone)]
pub struct PointWaves<const P: usize> {
    omega: Vec<f64>,
    /// Per component the spatial phases of the points.
    q: Vec<[C64; P]>,
    step_rotor: Vec<C64>,
    now: Vec<C64>,
    /// The step `now` belongs to.
    last: Option<usize>,
}

impl<const P: usize> PointWaves<P> {
    /// For the components `components`, the points `points` [m from O] and the step `dt` \[s\].
    pub fn new(components: &[WaveComponent], points: [f64; P], dt: f64) -> Self {
        PointWaves {
            omega: components.iter().map(|c| c.omega_e).collect(),
            q: components
                .iter()
                .map(|c| points.map(|x| C64::from_polar(c.amplitude, c.wavenumber * x + c.phase)))
                .collect(),
            step_rotor: components.iter().map(|c| exact(c.omega_e, dt)).collect(),
            now: vec![C64::new(1.0, 0.0); components.len()],
            last: None,
        }
    }

    /// The elevations \[m\] at the points at step `step`, time `t = step·Δt` \[s\]
    /// (allocation-free).
    pub fn elevations(&mut self, step: usize, t: f64) -> [f64; P] {
        let rotate =
            self.last.is_some_and(|l| l + 1 == step) && !step.is_multiple_of(RENORMALISE_EVERY);
        if rotate {
            for (p, &r) in self.now.iter_mut().zip(&self.step_rotor) {
                *p *= r;
            }
        } else if self.last != Some(step) {
            for (p, &w) in self.now.iter_mut().zip(&self.omega) {
                *p = exact(w, t);
            }
        }
        self.last = Some(step);
        let mut out = [0.0; P];
        for (q, r) in self.q.iter().zip(&self.now) {
            for (o, q) in out.iter_mut().zip(q) {
                *o += q.re * r.re - q.im * r.im;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_waves_track_direct_evaluation() {
        // 200 components at two points over 3 h of 0.093 s steps (observed every step, with
        // one gap): against the direct sum of cosines at every step. Bound: the rotation's
        // 2.8e-13 per unit amplitude (module docs) plus the direct evaluation's own argument
        // rounding, 2·(ulp(ω t) + ω ulp(t) + ulp(k x)) per unit amplitude, summed over the
        // components.
        let components: Vec<WaveComponent> = (0..200)
            .map(|i| {
                let w = 0.26 + 1.3 * i as f64 / 199.0;
                WaveComponent {
                    amplitude: 0.1 + 0.01 * (i % 7) as f64,
                    omega0: w,
                    wavenumber: w * w / 9.81,
                    omega_e: w + 0.1 * w * w,
                    phase: 0.37 * i as f64,
                }
            })
            .collect();
        let dt = 0.093;
        let points = [121.5, -3.0];
        let mut waves = PointWaves::new(&components, points, dt);
        let ulp = |x: f64| f64::EPSILON * x.abs();
        let mut worst: f64 = 0.0;
        for step in (1..116_000usize).filter(|&s| s != 500) {
            let t = step as f64 * dt;
            let got = waves.elevations(step, t);
            for (p, &x) in points.iter().enumerate() {
                let direct: f64 = components.iter().map(|c| c.elevation(x, t)).sum();
                let bound: f64 = components
                    .iter()
                    .map(|c| {
                        let arg = ulp(c.omega_e * t) + c.omega_e * ulp(t) + ulp(c.wavenumber * x);
                        c.amplitude * (2.8e-13 + 2.0 * arg)
                    })
                    .sum();
                worst = worst.max((got[p] - direct).abs() / bound);
            }
        }
        println!("point waves vs direct cosines over 3 h: worst |difference| / bound {worst:.2}");
        assert!(worst <= 1.0, "{worst}");
    }

    #[test]
    fn rotation_tracks_direct_evaluation() {
        // 50 frequencies over 0.2–3.5 rad/s, 120,000 steps of 0.09 s (3 h): every stage phasor
        // against sin_cos at the same time. The direct value has its own error, the rounding of
        // the argument ω·t (≤ ulp(ω t)/2 from the product, ω·ulp(t)/2 from t = kΔt), and so do the
        // clock's re-evaluated anchors; the rotation adds ≤ 10·256·ε ≈ 2.8e-13 (module docs).
        // Bound per step: 2.8e-13 + 2·(ulp(ω t) + ω ulp(t)) (anchor and reference), i.e. the
        // rotation may not be worse than the direct evaluation's own rounding, at any time.
        let omega: Vec<f64> = (0..50).map(|i| 0.2 + 3.3 * i as f64 / 49.0).collect();
        let dt = 0.09;
        let ulp = |x: f64| f64::EPSILON * x.abs().max(f64::MIN_POSITIVE);
        let mut clock = PhasorClock::new(omega.iter().copied(), dt);
        let mut worst_ratio: f64 = 0.0;
        let mut worst_early: f64 = 0.0;
        for k in 0..120_000usize {
            let t = k as f64 * dt;
            let t_end = (k + 1) as f64 * dt;
            for (i, &w) in omega.iter().enumerate() {
                let err = (clock.now()[i] - exact(w, t))
                    .norm()
                    .max((clock.mid()[i] - exact(w, t + 0.5 * dt)).norm())
                    .max((clock.end()[i] - exact(w, t_end)).norm());
                let bound = 2.8e-13 + 2.0 * (ulp(w * t_end) + w * ulp(t_end));
                worst_ratio = worst_ratio.max(err / bound);
                if k < 10 * RENORMALISE_EVERY {
                    worst_early = worst_early.max(err);
                }
            }
            clock.advance();
        }
        println!("worst |rotated − direct| / bound over 3 h: {worst_ratio:.2}; first 10 windows: {worst_early:.2e}");
        assert!(worst_ratio <= 1.0, "drift {worst_ratio} × bound");
        // Early on (ω t < 810, argument rounding ≤ 1.1e-13) the rotation's own drift shows: it
        // must stay within its bound 2.8e-13 plus the two roundings of the argument.
        assert!(worst_early < 6e-13, "early drift {worst_early:e}");
    }
}
