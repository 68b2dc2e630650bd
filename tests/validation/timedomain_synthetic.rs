//! Time-domain integrator checks on a synthetic 2-DOF Cummins model with analytic kernels, so the
//! references are exact closed forms independent of the code under test:
//! * K^v(t) = e^{−αt} cos(βt) K0 has K̂(ω) = (α + iω)/((α + iω)² + β²) K0;
//! * K^d(t) = e^{−γt} D0 has K̂(ω) = D0/(γ + iω).
//!
//! Run with `cargo test --release -p shipsim --test validation timedomain_synthetic -- --nocapture` to see the figures.

use std::f64::consts::PI;

use num_complex::Complex64 as C64;
use shipsim::timesim::model::{
    CumminsModel, ExcitationComponent, LinearRestoring, MemoryKernels, Restoring, RestoringAt,
    RestoringSample,
};
use shipsim::timesim::nalgebra::{Matrix2, Vector2};
use shipsim::timesim::stats::wrap_phase;
use shipsim::timesim::wave::{RegularWave, Wave, WaveAmplitude};
use shipsim::timesim::{simulate, InitialCondition, RunOptions, SimError};
use shipsim::timesim::{MemoryRecorder, Observer};

const ALPHA: f64 = 0.8;
const BETA: f64 = 1.0;
const GAMMA: f64 = 0.5;

fn mass() -> Matrix2<f64> {
    Matrix2::new(1.0, 0.1, 0.1, 2.0)
}
fn a_inf() -> Matrix2<f64> {
    Matrix2::new(0.8, -0.05, -0.05, 1.5)
}
fn b_inf(u: f64) -> Matrix2<f64> {
    Matrix2::new(0.0, 0.2 * u, -0.2 * u, 0.0)
}
fn c_lin() -> Matrix2<f64> {
    Matrix2::new(4.0, 0.3, 0.3, 6.0)
}
fn c_rad(u: f64) -> Matrix2<f64> {
    Matrix2::new(0.0, 0.0, 0.0, -0.2 * u * u)
}
fn k0() -> Matrix2<f64> {
    Matrix2::new(0.6, -0.1, -0.1, 0.9)
}
fn d0(u: f64) -> Matrix2<f64> {
    Matrix2::new(0.0, 0.3 * u, -0.3 * u, -0.05 * u * u)
}

fn kernels(dt: f64, u: f64) -> MemoryKernels {
    let tm = 45.0; // e^{−0.5·45} = 1.7e-10: truncation negligible against every tolerance below.
    let n = (tm / dt).ceil() as usize + 1;
    let kv: Vec<Matrix2<f64>> = (0..n)
        .map(|j| {
            let t = j as f64 * dt;
            k0() * ((-ALPHA * t).exp() * (BETA * t).cos())
        })
        .collect();
    let kd: Vec<Matrix2<f64>> = (0..n)
        .map(|j| d0(u) * (-GAMMA * j as f64 * dt).exp())
        .collect();
    MemoryKernels::from_samples(dt, &kv, &kd).unwrap()
}

fn force() -> [C64; 2] {
    [C64::new(1.0, 0.3), C64::new(-0.4, 0.8)]
}

fn model(dt: f64, u: f64, omega: f64, memory: bool, restoring: Box<dyn Restoring>) -> CumminsModel {
    let mem = if memory {
        kernels(dt, u)
    } else {
        MemoryKernels::none(dt)
    };
    CumminsModel::new(
        mass(),
        a_inf(),
        b_inf(u),
        c_rad(u),
        mem,
        restoring,
        vec![ExcitationComponent {
            omega_e: omega,
            force: force(),
        }],
    )
    .unwrap()
}

fn linear() -> Box<dyn Restoring> {
    Box::new(LinearRestoring {
        stiffness: c_lin(),
        displaced_volume: 1.0,
        rho_g: 1.0,
    })
}

/// Exact continuous-time frequency-domain solution with the analytic kernel transforms.
fn exact_response(u: f64, omega: f64) -> [C64; 2] {
    let iw = C64::new(0.0, omega);
    let kv = (C64::new(ALPHA, omega)) / ((C64::new(ALPHA, omega)).powi(2) + BETA * BETA);
    let kd = C64::new(1.0, 0.0) / C64::new(GAMMA, omega);
    let m = mass() + a_inf();
    let c = c_lin() + c_rad(u);
    let z = |r: usize, k: usize| {
        C64::new(-omega * omega * m[(r, k)] + c[(r, k)], 0.0)
            + iw * b_inf(u)[(r, k)]
            + iw * kv * k0()[(r, k)]
            + kd * d0(u)[(r, k)]
    };
    let f = force();
    let det = z(0, 0) * z(1, 1) - z(0, 1) * z(1, 0);
    [
        (z(1, 1) * f[0] - z(0, 1) * f[1]) / det,
        (z(0, 0) * f[1] - z(1, 0) * f[0]) / det,
    ]
}

fn wave(omega: f64) -> Wave {
    Wave::Regular(
        RegularWave::from_frequency(omega, 0.0, 9.81, WaveAmplitude::Amplitude(1.0)).unwrap(),
    )
}

#[test]
fn linear_td_equals_fd_without_transient() {
    for u in [0.0, 1.0] {
        let omega = 1.2;
        let period = 2.0 * PI / omega;
        let dt = period / 100.0;
        let m = model(dt, u, omega, true, linear());
        let mut opts = RunOptions::new(dt, 100 * 20);
        opts.reference = Some(exact_response(u, omega));
        let mut rec = MemoryRecorder::default();
        let s = simulate(
            &m,
            &wave(omega),
            &opts,
            &mut [&mut rec as &mut dyn Observer],
        )
        .unwrap();
        let exact = exact_response(u, omega);
        let realised = m.harmonic_response(omega, force()).unwrap();
        for (name, st, ex, re) in [
            ("heave", s.heave, exact[0], realised[0]),
            ("pitch", s.pitch, exact[1], realised[1]),
        ] {
            let amp_err_exact = st.harmonic_amplitude / ex.norm() - 1.0;
            let amp_err_realised = st.harmonic_amplitude / re.norm() - 1.0;
            let peak_err = st.positive_peak / ex.norm() - 1.0;
            let phase_err = wrap_phase(st.harmonic_phase - ex.arg()).to_degrees();
            println!(
                "U={u} {name}: |x̂| TD {:.6} exact {:.6} ({amp_err_exact:+.2e}), vs realised FD {amp_err_realised:+.2e}, \
                 +peak {peak_err:+.2e}, phase err {phase_err:+.4}°, peak spread {:.1e}",
                st.harmonic_amplitude,
                ex.norm(),
                st.peak_spread
            );
            // Against the exact continuous solution: trapezoid error (ωΔt)²/12 ≈ 3e-4 on the memory
            // part only, so 1e-3 is a safe bound (the acceptance tolerance is 5e-3).
            assert!(amp_err_exact.abs() < 1e-3);
            assert!(peak_err.abs() < 1e-3);
            assert!(phase_err.abs() < 0.1);
            // Against the discretised model's own FD solution: only RK4 and the mid-stage memory
            // interpolation differ, O((ωΔt)⁴) ≈ 1e-5.
            assert!(amp_err_realised.abs() < 1e-4);
            // No start transient: successive per-period maxima equal to 1e-4.
            assert!(st.peak_spread < 1e-4);
        }
        // The first period already sits on the steady state (started from the FD history).
        let first_max = rec.samples[..100]
            .iter()
            .map(|x| x.heave)
            .fold(f64::MIN, f64::max);
        let rel = first_max / s.heave.max_mean - 1.0;
        println!("U={u}: first-period heave max vs steady state {rel:+.2e}");
        assert!(rel.abs() < 1e-3); // raw sample max: (π/100)²/2 = 5e-4 discretisation of the peak
    }
}

#[test]
fn dt_halving_changes_peaks_little() {
    let omega = 1.2;
    let period = 2.0 * PI / omega;
    let mut prev: Option<(f64, f64)> = None;
    for n in [60usize, 120] {
        let dt = period / n as f64;
        let m = model(dt, 1.0, omega, true, linear());
        let s = simulate(&m, &wave(omega), &RunOptions::new(dt, n * 20), &mut []).unwrap();
        if let Some((h, p)) = prev {
            let dh = s.heave.positive_peak / h - 1.0;
            let dp = s.pitch.positive_peak / p - 1.0;
            println!("dt T/60 → T/120: heave peak {dh:+.2e}, pitch peak {dp:+.2e}");
            // Acceptance: < 0.2%.
            assert!(dh.abs() < 2e-3 && dp.abs() < 2e-3);
        }
        prev = Some((s.heave.positive_peak, s.pitch.positive_peak));
    }
}

fn energy(x: &Vector2<f64>, v: &Vector2<f64>, u: f64) -> f64 {
    0.5 * v.dot(&((mass() + a_inf()) * v)) + 0.5 * x.dot(&((c_lin() + c_rad(u)) * x))
}

#[test]
fn energy_conserved_without_memory() {
    // V10: K ≡ 0, no waves; B∞ antisymmetric does no work, C + C^R symmetric: E is invariant.
    for u in [0.0, 1.0] {
        let omega_n = 1.5; // rough natural frequency; only sets the step
        let dt = 2.0 * PI / omega_n / 200.0;
        let mut m = model(dt, u, 1.0, false, linear());
        m.excitation.clear();
        let mut opts = RunOptions::new(dt, 200 * 100);
        opts.initial = InitialCondition::Displaced {
            heave: 0.1,
            pitch: 0.05,
        };
        opts.statistics = false;
        let mut rec = MemoryRecorder::default();
        let calm = Wave::Regular(
            RegularWave::from_frequency(1.0, 0.0, 9.81, WaveAmplitude::Amplitude(0.0)).unwrap(),
        );
        simulate(&m, &calm, &opts, &mut [&mut rec as &mut dyn Observer]).unwrap();
        let e0 = energy(&Vector2::new(0.1, 0.05), &Vector2::zeros(), u);
        let drift = rec
            .samples
            .iter()
            .map(|s| {
                let e = energy(
                    &Vector2::new(s.heave, s.pitch),
                    &Vector2::new(s.heave_velocity, s.pitch_velocity),
                    u,
                );
                (e / e0 - 1.0).abs()
            })
            .fold(0.0, f64::max);
        println!("U={u}: max |E/E0 − 1| over ~100 periods, 200 steps/period: {drift:.2e}");
        // Acceptance 0.1%; RK4's own error is ~2N(ωΔt)⁶/72 ≈ 1e-8 here.
        assert!(drift < 1e-3);
        assert!((m.energy(&Vector2::new(0.1, 0.05), &Vector2::zeros()) - e0).abs() < 1e-12);
    }
}

#[test]
fn free_decay_with_memory_is_passive() {
    // Zero speed (K^d = 0, B∞ = 0, C^R = 0): passive kernel (Re K̂ = α(α²+β²+ω²)/|…|² > 0), so E
    // must decrease on average; check the envelope (energy at successive upward zero crossings of
    // heave velocity is not meaningful for coupled modes, so use period-maxima of E).
    let dt = 0.02;
    let mut m = model(dt, 0.0, 1.0, true, linear());
    m.excitation.clear();
    let mut opts = RunOptions::new(dt, 3000);
    opts.initial = InitialCondition::Displaced {
        heave: 0.1,
        pitch: 0.0,
    };
    opts.statistics = false;
    let mut rec = MemoryRecorder::default();
    let calm = Wave::Regular(
        RegularWave::from_frequency(1.0, 0.0, 9.81, WaveAmplitude::Amplitude(0.0)).unwrap(),
    );
    simulate(&m, &calm, &opts, &mut [&mut rec as &mut dyn Observer]).unwrap();
    let e: Vec<f64> = rec
        .samples
        .iter()
        .map(|s| {
            energy(
                &Vector2::new(s.heave, s.pitch),
                &Vector2::new(s.heave_velocity, s.pitch_velocity),
                0.0,
            )
        })
        .collect();
    let chunk = 250; // 5 s windows
    let maxima: Vec<f64> = e
        .chunks(chunk)
        .map(|c| c.iter().cloned().fold(0.0, f64::max))
        .collect();
    println!("energy maxima per 5 s: {:?}", &maxima[..6]);
    for w in maxima.windows(2) {
        assert!(w[1] < w[0]);
    }
    assert!(maxima.last().unwrap() / maxima[0] < 0.05);
}

struct NanRestoring;
impl Restoring for NanRestoring {
    fn restoring(&self, at: &RestoringAt<'_>) -> RestoringSample {
        RestoringSample {
            heave: if at.t > 3.0 {
                f64::NAN
            } else {
                -4.0 * at.heave
            },
            ..Default::default()
        }
    }
    fn linear_restoring(&self) -> Matrix2<f64> {
        c_lin()
    }
    fn mode_name(&self) -> &'static str {
        "nan-test"
    }
}

#[test]
fn nan_is_reported_not_propagated() {
    let dt = 0.05;
    let m = model(dt, 0.0, 1.2, true, Box::new(NanRestoring));
    let mut opts = RunOptions::new(dt, 1000);
    opts.statistics = false;
    let err = simulate(&m, &wave(1.2), &opts, &mut []).unwrap_err();
    println!("{err}");
    match err {
        SimError::NonFinite { time, .. } => assert!(time > 3.0 && time < 3.2),
        e => panic!("unexpected error {e}"),
    }
}

#[test]
fn realised_coefficients_agree_with_closed_form_trapezoid_sums() {
    // The crate has one trapezoid transform (`MemoryKernels::transforms`), reached through the
    // kernel module's `RadiationKernels::rebuild` and through the simulator's
    // `CumminsModel::realised_coefficients` (what the FD-history initialisation solves). Both are
    // checked against the closed form of the same discrete sums: for sampled exponentials the
    // trapezoid sum is a finite geometric series, `dt [Σ_{j<n} q^j − (1 + q^{n−1})/2]` with
    // `q = e^{−a dt}`, a = α + iω ∓ iβ (the cosine's two halves) or γ + iω.
    use shipsim::timesim::kernels::RadiationKernels;
    let dt = 0.05;
    let u = 1.0;
    let n = 900;
    let rk = RadiationKernels::new(
        dt,
        u,
        a_inf(),
        b_inf(u),
        c_rad(u),
        (0..n)
            .map(|j| {
                let t = j as f64 * dt;
                k0() * ((-ALPHA * t).exp() * (BETA * t).cos())
            })
            .collect(),
        (0..n)
            .map(|j| d0(u) * (-GAMMA * j as f64 * dt).exp())
            .collect(),
    )
    .unwrap();
    let m = CumminsModel::from_kernels(mass(), &rk, dt, true, linear(), vec![]).unwrap();
    let trapezoid = |a: C64| {
        let q = (-a * dt).exp();
        let sum = (C64::new(1.0, 0.0) - q.powi(n)) / (C64::new(1.0, 0.0) - q);
        (sum - (C64::new(1.0, 0.0) + q.powi(n - 1)) * 0.5) * dt
    };
    let mut worst: f64 = 0.0;
    for omega in [0.2, 0.7, 1.2, 3.0] {
        let iw = C64::new(0.0, omega);
        let kv_hat = (trapezoid(C64::new(ALPHA, omega - BETA))
            + trapezoid(C64::new(ALPHA, omega + BETA)))
            * 0.5;
        let kd_hat = trapezoid(C64::new(GAMMA, omega));
        // Z = iωA∞ + B∞ + C^R/(iω) + K̂^v + K̂^d/(iω); B = Re Z, A = Im Z / ω.
        let z = |r: usize, k: usize| {
            iw * a_inf()[(r, k)]
                + b_inf(u)[(r, k)]
                + c_rad(u)[(r, k)] / iw
                + kv_hat * k0()[(r, k)]
                + kd_hat * d0(u)[(r, k)] / iw
        };
        let a_exact = Matrix2::from_fn(|r, k| z(r, k).im / omega);
        let b_exact = Matrix2::from_fn(|r, k| z(r, k).re);
        let scale = a_exact.abs().max().max(b_exact.abs().max());
        for (a, b) in [rk.rebuild(omega), m.realised_coefficients(omega)] {
            let d = (a - a_exact).abs().max().max((b - b_exact).abs().max()) / scale;
            worst = worst.max(d);
        }
    }
    println!("rebuild and realised_coefficients vs closed-form trapezoid sums: max rel. error {worst:.1e}");
    // Round-off of ~900-term sums of O(1) values and of the closed form's 1 − q^n: ~1e-13; 1e-10
    // leaves margin while any weight or lag error (≥ dt·|K| ≈ 1e-3 relative) fails.
    assert!(worst < 1e-10);
}
