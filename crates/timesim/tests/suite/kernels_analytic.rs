//! Kernel generator against closed-form references (no ship needed), and its typed errors.
//!
//! Reference 1: the rational second-order system K̂(s) = s/((s+α)²+β²), whose kernel
//! K(t) = e^{−αt}(cos βt − (α/β) sin βt), damping B(ω) = 2αω²/((α²+β²−ω²)² + 4α²ω²),
//! added mass A(ω) − A∞ = (α²+β²−ω²)/((α²+β²−ω²)² + 4α²ω²) and Λ(t) = ∫₀ᵗK = e^{−αt} sin βt / β
//! are all exact. Its damping decays only like 2α/ω², a hard case for the tail.
//!
//! Reference 2: B(ω) = ω e^{−τω}, linear at ω → 0 like strip theory, with
//! K(t) = (2/π)(τ²−t²)/(τ²+t²)² (the −1/t² tail of strip-theory K^(0)) and Λ(t) = (2/π) t/(τ²+t²)
//! (the 1/t tail).

use hydro_coeffs::strip::RadiationMoments;
use std::f64::consts::PI;
use timesim::kernels::{KernelError, KernelOptions, RadiationKernels};

#[derive(Clone, Copy)]
struct Rational {
    alpha: f64,
    beta: f64,
}

impl Rational {
    fn denom(&self, w: f64) -> (f64, f64) {
        let d0 = self.alpha * self.alpha + self.beta * self.beta - w * w;
        (d0, d0 * d0 + 4.0 * self.alpha * self.alpha * w * w)
    }
    fn damping(&self, w: f64) -> f64 {
        let (_, d) = self.denom(w);
        2.0 * self.alpha * w * w / d
    }
    fn added_mass_minus_inf(&self, w: f64) -> f64 {
        let (d0, d) = self.denom(w);
        d0 / d
    }
    fn kernel(&self, t: f64) -> f64 {
        (-self.alpha * t).exp()
            * ((self.beta * t).cos() - self.alpha / self.beta * (self.beta * t).sin())
    }
    fn lambda(&self, t: f64) -> f64 {
        (-self.alpha * t).exp() * (self.beta * t).sin() / self.beta
    }
}

/// A moment as a linear combination of rational systems: Σ c_i · system_i.
type Combo = Vec<(f64, Rational)>;

fn combo_b(c: &Combo, w: f64) -> f64 {
    c.iter().map(|(s, r)| s * r.damping(w)).sum()
}
fn combo_a(c: &Combo, w: f64) -> f64 {
    c.iter().map(|(s, r)| s * r.added_mass_minus_inf(w)).sum()
}
fn combo_k(c: &Combo, t: f64) -> f64 {
    c.iter().map(|(s, r)| s * r.kernel(t)).sum()
}

const A_INF: [f64; 3] = [2.0e6, 3.0e6, 5.0e8];

/// B^(0) > 0, B^(1) changing sign (odd moment), B^(2) > 0; magnitudes like a small ship.
fn rational_moments() -> [Combo; 3] {
    let r_a = Rational {
        alpha: 0.4,
        beta: 0.9,
    };
    let r_b = Rational {
        alpha: 0.6,
        beta: 1.3,
    };
    [
        vec![(1.0e6, r_a)],
        vec![(3.0e6, r_b), (-2.0e6, r_a)],
        vec![(4.0e8, r_b), (1.0e8, r_a)],
    ]
}

fn moments_from(
    omegas: &[f64],
    b: impl Fn(usize, f64) -> f64,
    a: impl Fn(usize, f64) -> f64,
) -> RadiationMoments {
    RadiationMoments {
        omega: omegas.to_vec(),
        added_mass: omegas
            .iter()
            .map(|&w| [a(0, w), a(1, w), a(2, w)])
            .collect(),
        damping: omegas
            .iter()
            .map(|&w| [b(0, w), b(1, w), b(2, w)])
            .collect(),
        added_mass_inf: A_INF,
    }
}

fn options(omega_max: f64, dt: f64) -> KernelOptions {
    KernelOptions {
        dt,
        memory_length: 100.0,
        omega_max,
        d_omega: 0.02,
        ..KernelOptions::default()
    }
}

fn rational_case(omega_max: f64) -> (RadiationMoments, [Combo; 3], KernelOptions) {
    let combos = rational_moments();
    // dt = 0.025 s: the sampled kernel aliases the 1/ω² tail into a constant offset of B,
    // Σ_{k≠0} B(2πk/dt) ≈ 3.3 α (dt/2π)² ≈ 2e-5 of the tail factor (4x more at dt = 0.05).
    // Δω = 0.01: the rebuild is evaluated between nodes, where the linear interpolant of B is
    // off by h²B''/8 (≈ 4e-4 of the peak at Δω = 0.02, amplified by U/ω² in A35, A53).
    let opts = KernelOptions {
        d_omega: 0.01,
        ..options(omega_max, 0.025)
    };
    let grid = opts.frequency_grid();
    let m = moments_from(
        &grid,
        |k, w| combo_b(&combos[k], w),
        |k, w| A_INF[k] + combo_a(&combos[k], w),
    );
    (m, combos, opts)
}

#[test]
fn rational_system_kernels_match_closed_form() {
    // ω_max = 32: the 1/ω² tail of this system is extrapolated by a power law whose exponent is
    // fitted locally (slightly above the asymptotic 2); at ω_max = 8 that alone costs 2.3e-3 of
    // K(0), at 16 it costs 3e-4 (2e-3 for the partly cancelling B^(1)).
    let (m, combos, opts) = rational_case(32.0);
    // The kernels are those of the damping band-limited to min(tail_extent·ω_N, π/dt); this
    // system's 1/ω² tail beyond ω_end = 6283 rad/s still holds (2/π)(2α/ω_end) = 8e-5 of K(0).
    // dt = 0.5 ms and tail_extent = 1000 push ω_end there; the comparison covers t ≤ 20 s.
    let opts = KernelOptions {
        dt: 0.0005,
        memory_length: 20.0,
        tail_extent: 1000.0,
        ..opts
    };
    let (kern, report) = RadiationKernels::from_moments_with_report(&m, 0.0, &opts).unwrap();
    println!("tail fits: {:?}", report.tails);
    // Smooth data: the irregular-frequency spike rejection must leave every point alone.
    assert!(
        report.rejected_frequencies.is_empty(),
        "{:?}",
        report.rejected_frequencies
    );
    println!(
        "tail share of int|B|: {:?}, left out beyond {:.0} rad/s: {:?}",
        report.tail_share, report.omega_end, report.neglected_tail
    );
    assert_eq!(kern.len(), 40001);
    for (k, combo) in combos.iter().enumerate() {
        let mut max_err = 0.0f64;
        let mut max_k = 0.0f64;
        for j in 0..kern.len() {
            let t = j as f64 * kern.dt;
            let exact = combo_k(combo, t);
            max_k = max_k.max(exact.abs());
            max_err = max_err.max((kern.moment_kernel(k, j).unwrap() - exact).abs());
        }
        println!(
            "K^({k}): max |K - exact| / max|K| = {:.3e}",
            max_err / max_k
        );
        // 1e-3: the brief's target. The error budget is the power-law fit of the 1/ω² tail
        // (about 1e-4 at ω_max = 32) and the linear interpolation at Δω = 0.01 (about 1e-5).
        assert!(max_err / max_k < 1e-3, "K^({k}) error {}", max_err / max_k);
    }
    // Λ = ∫K^(0): closed form e^{−αt} sin βt/β (times the combination factor 1e6).
    let r = combos[0][0].1;
    let mut max_err = 0.0f64;
    let mut max_l = 0.0f64;
    // K^d_55 = −U²Λ vanishes at U = 0, so Λ is read back from kernels built at U = 1 m/s.
    let kern1 = RadiationKernels::from_moments(&m, 1.0, &opts).unwrap();
    for j in 0..kern1.len() {
        let t = j as f64 * kern1.dt;
        let exact = 1.0e6 * r.lambda(t);
        let lam = -kern1.displacement()[j][(1, 1)];
        max_err = max_err.max((lam - exact).abs());
        max_l = max_l.max(exact.abs());
    }
    println!("Lambda: max |Λ - exact| / max|Λ| = {:.3e}", max_err / max_l);
    // Same budget as K; B/ω is interpolated linearly instead of B, an O(Δω²) difference.
    assert!(max_err / max_l < 1e-3);
}

#[test]
fn rational_system_rebuild_reproduces_added_mass_and_damping() {
    let (m, combos, opts) = rational_case(32.0);
    let kern = RadiationKernels::from_moments(&m, 0.0, &opts).unwrap();
    let omegas: Vec<f64> = (1..=60).map(|i| 0.05 * i as f64).collect();
    for (k, combo) in combos.iter().enumerate() {
        let (mut ea, mut eb, mut ma, mut mb) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for &w in &omegas {
            let (a, b) = kern.rebuild(w);
            let (am, bm) = match k {
                0 => (a[(0, 0)], b[(0, 0)]),
                1 => (-a[(0, 1)], -b[(0, 1)]),
                _ => (a[(1, 1)], b[(1, 1)]),
            };
            let a_exact = A_INF[k] + combo_a(combo, w);
            let b_exact = combo_b(combo, w);
            ea = ea.max((am - a_exact).abs());
            eb = eb.max((bm - b_exact).abs());
            ma = ma.max((a_exact - A_INF[k]).abs());
            mb = mb.max(b_exact.abs());
        }
        println!(
            "moment {k}: rebuilt A - exact: {:.3e} of max|A-A∞|; rebuilt B - exact: {:.3e} of max|B|",
            ea / ma,
            eb / mb
        );
        // 1e-3: kernel error (above), linear interpolation between the Δω = 0.01 nodes (the
        // test frequencies fall between nodes; h²B''/8 ≈ 1e-4 of the peak) and trapezoid aliasing
        // of the 1/ω² tail (above); truncation at 100 s is e^{−40}, negligible.
        assert!(ea / ma < 1e-3 && eb / mb < 1e-3);
    }
}

/// The STF table (docs/theory.md §3, no end terms) built from the exact moments.
fn stf(a: [f64; 3], b: [f64; 3], u: f64, w: f64) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    let w2 = w * w;
    (
        [
            [a[0], -a[1] - u / w2 * b[0]],
            [-a[1] + u / w2 * b[0], a[2] + u * u / w2 * a[0]],
        ],
        [
            [b[0], -b[1] + u * a[0]],
            [-b[1] - u * a[0], b[2] + u * u / w2 * b[0]],
        ],
    )
}

#[test]
fn rational_system_forward_speed_identity() {
    let (m, combos, opts) = rational_case(32.0);
    let u = 5.0;
    let kern = RadiationKernels::from_moments(&m, u, &opts).unwrap();
    let omegas: Vec<f64> = (6..=60).map(|i| 0.05 * i as f64).collect();
    let coeffs: Vec<_> = omegas
        .iter()
        .map(|&w| {
            let a: [f64; 3] = std::array::from_fn(|k| A_INF[k] + combo_a(&combos[k], w));
            let b: [f64; 3] = std::array::from_fn(|k| combo_b(&combos[k], w));
            stf(a, b, u, w)
        })
        .collect();
    for r in 0..2 {
        for c in 0..2 {
            let max_a = coeffs.iter().map(|x| x.0[r][c].abs()).fold(0.0, f64::max);
            let max_b = coeffs.iter().map(|x| x.1[r][c].abs()).fold(0.0, f64::max);
            let (mut ea, mut eb) = (0.0f64, 0.0f64);
            for (&w, (a, b)) in omegas.iter().zip(&coeffs) {
                let (ra, rb) = kern.rebuild(w);
                ea = ea.max((ra[(r, c)] - a[r][c]).abs());
                eb = eb.max((rb[(r, c)] - b[r][c]).abs());
            }
            let name = ["3", "5"];
            println!(
                "U = {u} m/s: A{}{} err {:.3e}, B{}{} err {:.3e} (of max|coef|)",
                name[r],
                name[c],
                ea / max_a,
                name[r],
                name[c],
                eb / max_b
            );
            // 1e-3 as above: with exponentially decaying Λ the speed terms add no truncation error,
            // but U/ω² (up to 55 s/m here) amplifies the constant offset that the sampled kernel's
            // aliasing of the 1/ω² tail (Σ_k B(2πk/dt) ≈ 1e-4 of max B) puts into B^(0).
            assert!(ea / max_a < 1e-3 && eb / max_b < 1e-3);
        }
    }
}

#[test]
fn doubling_omega_max_changes_kernels_by_less_than_one_percent() {
    let (m8, _, opts8) = rational_case(16.0);
    let (m16, _, opts16) = rational_case(32.0);
    let k8 = RadiationKernels::from_moments(&m8, 0.0, &opts8).unwrap();
    let k16 = RadiationKernels::from_moments(&m16, 0.0, &opts16).unwrap();
    for k in 0..3 {
        let mut d = 0.0f64;
        let mut mx = 0.0f64;
        for j in 0..k8.len() {
            let a = k8.moment_kernel(k, j).unwrap();
            let b = k16.moment_kernel(k, j).unwrap();
            d = d.max((a - b).abs());
            mx = mx.max(b.abs());
        }
        println!(
            "K^({k}): omega_max 16 -> 32 changes K by {:.3e} of max|K|",
            d / mx
        );
        // docs/theory.md §6.3 criterion: < 1%.
        assert!(d / mx < 0.01);
    }
}

#[test]
fn linear_low_frequency_damping_gives_strip_theory_tails() {
    // B(ω) = b ω e^{−τω}: the low-frequency behaviour of strip theory, β = b.
    let (b, tau) = (1.0e6, 1.0);
    let opts = options(8.0, 0.05);
    let grid = opts.frequency_grid();
    let bm = |w: f64| b * w * (-tau * w).exp();
    let m = moments_from(&grid, |_, w| bm(w), |k, _| A_INF[k]);
    let u = 8.0;
    let (kern, report) = RadiationKernels::from_moments_with_report(&m, u, &opts).unwrap();
    println!("tail fits: {:?}", report.tails);
    assert!(
        report.rejected_frequencies.is_empty(),
        "{:?}",
        report.rejected_frequencies
    );
    let k_exact = |t: f64| 2.0 / PI * b * (tau * tau - t * t) / (tau * tau + t * t).powi(2);
    let l_exact = |t: f64| 2.0 / PI * b * t / (tau * tau + t * t);
    let (mut ek, mut el, mut mk, mut ml) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for j in 0..kern.len() {
        let t = j as f64 * kern.dt;
        ek = ek.max((kern.moment_kernel(0, j).unwrap() - k_exact(t)).abs());
        el = el.max((-kern.displacement()[j][(1, 1)] / (u * u) - l_exact(t)).abs());
        mk = mk.max(k_exact(t).abs());
        ml = ml.max(l_exact(t).abs());
    }
    println!(
        "omega*exp(-omega): K err {:.3e} of max|K|, Lambda err {:.3e} of max|Λ|",
        ek / mk,
        el / ml
    );
    // 2e-3 for K: the power-law fit (n ≈ 6.2) to an exponential tail misestimates ∫_8^∞ B
    // (0.3% of ∫B) by about a third, i.e. ~1e-3 of K(0); Λ weights the tail by 1/ω and sees less.
    assert!(ek / mk < 2e-3 && el / ml < 1e-3);

    // B55 = B^(2) + U² B^(0)/ω² rebuilt from the truncated Λ (t_m = 100 s): Λ ~ (2β/π)/t is cut at
    // t_m, which leaves U²(2β/π)cos(ωt_m)/(ω² t_m) in B55, i.e. 2β/(π t_m B^(0)(ω)) of its U² part
    // (docs/theory.md §6.2's 2/(π ω t_m) where B^(0) ≈ βω).
    let mut worst = 0.0f64;
    for i in 4..=60 {
        let w = 0.05 * i as f64;
        let (_, rb) = kern.rebuild(w);
        let exact = bm(w) + u * u * bm(w) / (w * w);
        let rel = (rb[(1, 1)] - exact).abs() / (u * u * bm(w) / (w * w));
        let predicted = 2.0 * b / (PI * 100.0 * bm(w));
        worst = worst.max(rel / predicted);
        assert!(
            rel < 1.5 * predicted + 1e-3,
            "omega {w}: B55 truncation {rel:.3e}, predicted {predicted:.3e}"
        );
    }
    println!("B55 truncation error / predicted 2/(pi w t_m): at most {worst:.2}");
}

#[test]
fn options_scale_with_ship() {
    let full = KernelOptions::for_ship(175.0, 9.81, 0.05);
    let model = KernelOptions::for_ship(3.0, 9.81, 0.005);
    println!("S-175: {full:?}\n3 m model: {model:?}");
    // docs/theory.md §6.2–6.3: t_m ≥ 100 s at full scale, Δω ≤ 0.05 rad/s; ω_max above the run
    // frequencies (≤ 1.6 rad/s) with margin.
    assert!(full.memory_length >= 100.0);
    assert!(full.omega_max > 3.0 && full.d_omega <= 0.05);
    let s = (175.0f64 / 3.0).sqrt();
    assert!((full.memory_length / model.memory_length - s).abs() < 1e-12);
    assert!((model.omega_max / full.omega_max - s).abs() < 1e-12);
    let grid = full.frequency_grid();
    assert!((grid[0] - full.d_omega).abs() < 1e-15);
    assert!((grid.last().unwrap() - full.omega_max).abs() < full.d_omega);
    assert_eq!(
        full.samples(),
        (full.memory_length / 0.05).ceil() as usize + 1
    );
}

#[test]
fn typed_errors_for_bad_input() {
    let (m, _, opts) = rational_case(8.0);
    let mut bad = m.clone();
    bad.damping[10][0] = f64::NAN;
    assert!(matches!(
        RadiationKernels::from_moments(&bad, 0.0, &opts),
        Err(KernelError::NonFinite { index: 10, .. })
    ));
    // Negative B^(2) over a band too wide to be an irregular-frequency spike.
    let mut bad = m.clone();
    for row in &mut bad.damping[20..60] {
        row[2] = -1.0e6;
    }
    let e = RadiationKernels::from_moments(&bad, 0.0, &opts).unwrap_err();
    println!("{e}");
    assert!(matches!(e, KernelError::NegativeDamping { moment: 2, .. }));
    let mut bad = m.clone();
    bad.omega.swap(3, 4);
    assert!(matches!(
        RadiationKernels::from_moments(&bad, 0.0, &opts),
        Err(KernelError::BadGrid { index: 4, .. })
    ));
    let mut bad = m.clone();
    bad.damping.pop();
    assert!(matches!(
        RadiationKernels::from_moments(&bad, 0.0, &opts),
        Err(KernelError::LengthMismatch { .. })
    ));
    let mut bad = m.clone();
    bad.added_mass_inf[1] = f64::INFINITY;
    assert!(matches!(
        RadiationKernels::from_moments(&bad, 0.0, &opts),
        Err(KernelError::NonFinite { .. })
    ));
    assert!(matches!(
        RadiationKernels::from_moments(&m, f64::NAN, &opts),
        Err(KernelError::InvalidSpeed(_))
    ));
    let bad_opts = KernelOptions {
        spike_threshold: Some(f64::NAN),
        ..opts
    };
    assert!(matches!(
        RadiationKernels::from_moments(&m, 0.0, &bad_opts),
        Err(KernelError::InvalidOption {
            field: "spike_threshold",
            ..
        })
    ));
    let bad_opts = KernelOptions { dt: -0.1, ..opts };
    assert!(matches!(
        RadiationKernels::from_moments(&m, 0.0, &bad_opts),
        Err(KernelError::InvalidOption { field: "dt", .. })
    ));
    // A grid coarser than 2π/t_m would echo inside the memory.
    let coarse: Vec<f64> = (1..=40).map(|i| 0.2 * i as f64).collect();
    let cm = moments_from(&coarse, |_, w| w * (-w).exp(), |k, _| A_INF[k]);
    let e = RadiationKernels::from_moments(&cm, 0.0, &opts).unwrap_err();
    println!("{e}");
    assert!(matches!(e, KernelError::BadGrid { .. }));
    // Damping that does not decay cannot have a finite K(0).
    let flat = moments_from(&opts.frequency_grid(), |_, w| w.min(1.0), |k, _| A_INF[k]);
    let e = RadiationKernels::from_moments(&flat, 0.0, &opts).unwrap_err();
    println!("{e}");
    assert!(matches!(e, KernelError::TailFit { moment: 0, .. }));
    let kern = RadiationKernels::from_moments(&m, 0.0, &opts).unwrap();
    assert!(matches!(
        kern.try_rebuild(0.0),
        Err(KernelError::InvalidFrequency(_))
    ));
    assert!(kern.rebuild(-1.0).0[(0, 0)].is_nan());
}

#[test]
fn constant_matrices_at_speed() {
    let (m, _, opts) = rational_case(8.0);
    let kern = RadiationKernels::from_moments(&m, 5.0, &opts).unwrap();
    // B∞ antisymmetric U·A^(0)_∞, C^R_55 = −U²A^(0)_∞ (docs/theory.md §6.2), exact by construction.
    assert_eq!(kern.damping_inf[(0, 1)], 5.0 * A_INF[0]);
    assert_eq!(kern.damping_inf[(1, 0)], -5.0 * A_INF[0]);
    assert_eq!(kern.restoring[(1, 1)], -25.0 * A_INF[0]);
    assert_eq!(kern.added_mass_inf[(0, 1)], -A_INF[1]);
    // K^v symmetric (K35 = K53 = −K1), K^d antisymmetric off the diagonal (±U·K0).
    let (v, d) = (kern.velocity()[3], kern.displacement()[3]);
    assert_eq!(v[(0, 1)], v[(1, 0)]);
    assert_eq!(d[(0, 1)], -d[(1, 0)]);
}

#[test]
fn timing_full_scale_defaults() {
    // Cost of one kernel generation and one rebuild at the S-175 defaults (synthetic moments).
    let opts = KernelOptions::for_ship(175.0, 9.81, 0.05);
    let grid = opts.frequency_grid();
    let m = moments_from(&grid, |_, w| 1.0e6 * w * (-w).exp(), |k, _| A_INF[k]);
    let t0 = std::time::Instant::now();
    let kern = RadiationKernels::from_moments(&m, 10.0, &opts).unwrap();
    let build = t0.elapsed().as_secs_f64();
    let t0 = std::time::Instant::now();
    let mut acc = 0.0;
    for i in 1..=100 {
        acc += kern.rebuild(0.01 * i as f64).1[(0, 0)];
    }
    let rebuild = t0.elapsed().as_secs_f64() / 100.0;
    println!(
        "S-175 defaults: {} frequencies, {} samples: from_moments {:.1} ms, rebuild {:.1} µs (checksum {acc:.3e})",
        grid.len(),
        kern.len(),
        build * 1e3,
        rebuild * 1e6
    );
    assert!(acc.is_finite());
}

#[test]
fn irregular_frequency_spikes_are_rejected() {
    // The ω e^{−ω} case with spikes like those of a lid-induced irregular frequency: isolated
    // points and a 4-point cluster, some with negative damping.
    let (b, tau) = (1.0e6, 1.0);
    let opts = options(8.0, 0.05);
    let grid = opts.frequency_grid();
    let bm = |w: f64| b * w * (-tau * w).exp();
    let clean = moments_from(&grid, |_, w| bm(w), |k, _| A_INF[k]);
    let mut spiky = clean.clone();
    let spikes: [(usize, f64); 7] = [
        (60, 0.5),
        (150, -3.0),
        (151, 1.8),
        (250, -1.0),
        (251, -1.2),
        (252, -0.9),
        (253, -1.1),
    ];
    for &(i, f) in &spikes {
        for k in 0..3 {
            spiky.damping[i][k] *= f;
        }
    }
    // Without rejection the negative damping is refused (passivity).
    let off = KernelOptions {
        spike_threshold: None,
        ..opts
    };
    assert!(matches!(
        RadiationKernels::from_moments(&spiky, 0.0, &off),
        Err(KernelError::NegativeDamping { .. })
    ));
    let (kern, report) = RadiationKernels::from_moments_with_report(&spiky, 0.0, &opts).unwrap();
    println!("rejected: {:?}", report.rejected_frequencies);
    let expected: Vec<f64> = spikes.iter().map(|&(i, _)| grid[i]).collect();
    assert_eq!(report.rejected_frequencies, expected);
    let reference = RadiationKernels::from_moments(&clean, 0.0, &opts).unwrap();
    let mut d = 0.0f64;
    let mut mx = 0.0f64;
    for j in 0..kern.len() {
        d = d.max(
            (kern.moment_kernel(0, j).unwrap() - reference.moment_kernel(0, j).unwrap()).abs(),
        );
        mx = mx.max(reference.moment_kernel(0, j).unwrap().abs());
    }
    println!(
        "K^(0) with rejected spikes vs clean data: {:.3e} of max|K|",
        d / mx
    );
    // 1e-4: the replaced points lie on a local line; the deviation from the smooth curve there
    // is ~h²B'' per point, times 7 points of width Δω in ∫B.
    assert!(d / mx < 1e-4);
}
