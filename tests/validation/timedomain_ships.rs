//! Linear time domain vs frequency domain on the paper's two ships (docs/theory.md V9), free decay (V11,
//! V12), energy conservation without memory (V10) and time-step halving, on the hull files
//! `hulls/tanker.toml` and `hulls/containership.toml` at the Table 1 speeds.
//!
//! The reference is the strip-theory RAO (`StripModel::frequency_response`), computed
//! independently of the time-domain code (kernels, convolution, RK4). Figures are printed;
//! `cargo test --release -p shipsim --test validation timedomain_ships -- --nocapture`.

use shipsim::timesim::WaveFrequency;
use std::f64::consts::PI;
use std::path::Path;
use std::sync::OnceLock;

use shipsim::hydro_coeffs::hull::Hull;
use shipsim::hydro_coeffs::strip::StripOptions;
use shipsim::timesim::hydrostatics::HydrostaticsMode;
use shipsim::timesim::stats::wrap_phase;
use shipsim::timesim::wave::WaveAmplitude;
use shipsim::timesim::InitialCondition;
use shipsim::timesim::{MemoryRecorder, Observer};
use shipsim::timesim::{ShipModel, Simulation};

fn ship(name: &str) -> &'static ShipModel {
    static TANKER: OnceLock<ShipModel> = OnceLock::new();
    static CONTAINER: OnceLock<ShipModel> = OnceLock::new();
    let cell = if name == "tanker" {
        &TANKER
    } else {
        &CONTAINER
    };
    cell.get_or_init(|| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("hulls/{name}.toml"));
        let hull = Hull::from_toml_file(&path).unwrap();
        let t = std::time::Instant::now();
        let cache = std::env::var("SHIPSIM_MOMENTS_CACHE").ok().map(|d| format!("{d}/{name}.json"));
        let s = match cache.as_ref().and_then(|c| std::fs::read_to_string(c).ok()) {
            Some(text) => ShipModel::with_moments(&hull, &StripOptions::default(), serde_json::from_str(&text).unwrap()).unwrap(),
            None => {
                let s = ShipModel::new(&hull, &StripOptions::default()).unwrap();
                if let Some(c) = &cache {
                    std::fs::write(c, serde_json::to_string(s.moments()).unwrap()).unwrap();
                }
                s
            }
        };
        println!(
            "{name}: ship model ({} frequencies kept, cut at {:?} rad/s, {} noise-level negative damping values zeroed) in {:.1?}",
            s.moments().omega.len(),
            s.high_frequency_cut(),
            s.damping_noise_zeroed(),
            t.elapsed()
        );
        s
    })
}

#[test]
fn linear_td_matches_rao() {
    let mut worst: (f64, f64) = (0.0, 0.0);
    for (name, cases) in [
        ("tanker", [0.8, 1.4, 2.4]),
        ("containership", [1.0, 1.4, 2.0]),
    ] {
        let s = ship(name);
        let speed = s.hull().speed;
        for l in cases {
            let sim = Simulation::regular(WaveFrequency::LengthRatio(l))
                .with_speed(speed)
                .with_hydrostatics(HydrostaticsMode::Linear);
            let out = sim.run(s, &mut []).unwrap();
            let za = out.wave_amplitude;
            let kza = za * out.wavenumber;
            for (mode, st, fd, ph, scale) in [
                ("heave", out.heave, out.heave_fd, out.heave_fd_phase, za),
                ("pitch", out.pitch, out.pitch_fd, out.pitch_fd_phase, kza),
            ] {
                let e_h = st.harmonic_amplitude / fd - 1.0;
                let e_pos = st.positive_peak / fd - 1.0;
                let e_neg = st.negative_peak / fd - 1.0;
                let e_ph = wrap_phase(st.harmonic_phase - ph).to_degrees();
                println!(
                    "{name} λ/L {l}: {mode} RAO {:.4} | TD harmonic {:+.3}%, +peak {:+.3}%, −peak {:+.3}%, phase {:+.3}° (dt {:.4} s, {} steps)",
                    fd / scale,
                    100.0 * e_h,
                    100.0 * e_pos,
                    100.0 * e_neg,
                    e_ph,
                    out.dt,
                    out.steps
                );
                worst.0 = worst.0.max(e_h.abs()).max(e_pos.abs()).max(e_neg.abs());
                worst.1 = worst.1.max(e_ph.abs());
            }
        }
    }
    println!(
        "worst amplitude error {:.3}%, worst phase error {:.3}°",
        100.0 * worst.0,
        worst.1
    );
    // Acceptance (issue 4): amplitudes within 0.5%, phases within 1°.
    assert!(worst.0 < 5e-3);
    assert!(worst.1 < 1.0);
}

/// Natural heave frequency from ωn = √(C33/(m + A33(ωn))), A33 from strip theory at zero speed.
fn heave_natural_frequency(s: &ShipModel) -> f64 {
    let c33 = s.strip().restoring()[(0, 0)];
    let m = s.strip().mass_matrix()[(0, 0)];
    let mut w = (c33 / (2.0 * m)).sqrt();
    for _ in 0..30 {
        let (a, _) = s.strip().coefficients(w, 0.0).unwrap();
        w = (c33 / (m + a[(0, 0)])).sqrt();
    }
    w
}

/// Zero up-crossing times of a sampled signal (linear interpolation).
fn upcrossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    (1..x.len())
        .filter(|&i| x[i - 1] < 0.0 && x[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]))
        .collect()
}

fn calm(speed: f64) -> Simulation {
    let mut sim = Simulation::regular(WaveFrequency::LengthRatio(1.0))
        .with_speed(speed)
        .with_amplitude(WaveAmplitude::Amplitude(0.0))
        .with_hydrostatics(HydrostaticsMode::Linear);
    sim.statistics = Some(false);
    sim
}

fn decay_record(s: &ShipModel, tn: f64, initial: InitialCondition) -> (Vec<f64>, Vec<f64>) {
    let mut sim = calm(0.0).with_dt(tn / 100.0).with_duration(6.0 * tn);
    sim.initial = Some(initial);
    let mut rec = MemoryRecorder::default();
    sim.run(s, &mut [&mut rec as &mut dyn Observer]).unwrap();
    (
        rec.samples.iter().map(|x| x.time).collect(),
        rec.samples.iter().map(|x| x.heave).collect(),
    )
}

/// Mean up-crossing period over the first `n` cycles and the positive peak of each cycle.
fn decay_period(t: &[f64], x: &[f64], n: usize) -> (f64, Vec<f64>) {
    let up = upcrossings(t, x);
    assert!(up.len() > n, "only {} up-crossings", up.len());
    let peaks = up
        .windows(2)
        .map(|w| {
            t.iter()
                .zip(x)
                .filter(|(tt, _)| **tt > w[0] && **tt < w[1])
                .map(|(_, v)| *v)
                .fold(f64::MIN, f64::max)
        })
        .collect();
    ((up[n] - up[0]) / n as f64, peaks)
}

#[test]
fn free_decay_heave_period_and_decay() {
    // Zero speed, no waves, memory on, linear restoring; Δt = Tn/100. Two starts:
    // (a) the discretised model's own least-damped heave mode, x(t) = Re[ξ e^{st}] for t ≤ 0 with
    //     det Z(s) = 0 (Newton from s = iωn): the run must continue that mode, so its period equals
    //     2π/Im s to integration accuracy (a check of the integrator with memory, ~1e-4), and
    //     2π/Im s is compared with the undamped estimate Tn = 2π√((m + A33(ωn))/C33) (acceptance 2%);
    // (b) released from a held 0.5 m heave displacement (the classic decay test), reported: the
    //     release also excites the faster-decaying, higher-frequency part of the radiation
    //     memory, so its first cycles are shorter than the mode's period.
    for name in ["tanker", "containership"] {
        let s = ship(name);
        let wn = heave_natural_frequency(s);
        let tn = 2.0 * PI / wn;
        let prepared = calm(0.0).with_dt(tn / 100.0).prepare(s).unwrap();
        let (root, xi) = prepared
            .model
            .free_mode(num_complex::Complex64::new(-0.05 * wn, wn))
            .unwrap();
        let mode_period = 2.0 * PI / root.im;
        let (t, x) = decay_record(
            s,
            tn,
            InitialCondition::Mode {
                s: root,
                xi: [xi[0] * 0.5, xi[1] * 0.5],
            },
        );
        let (td_mode, peaks_mode) = decay_period(&t, &x, 4);
        let decay_ratio = peaks_mode[1] / peaks_mode[0];
        let expected_ratio = (2.0 * PI * root.re / root.im).exp();
        let (t2, x2) = decay_record(
            s,
            tn,
            InitialCondition::Displaced {
                heave: 0.5,
                pitch: 0.0,
            },
        );
        let (td_release, peaks_release) = decay_period(&t2, &x2, 4);
        let e_mode = mode_period / tn - 1.0;
        println!(
            "{name}: ωn {wn:.4} rad/s, Tn = 2π√((m+A33(ωn))/C33) = {tn:.3} s | least-damped mode s = {root:.5} (ζ = {:.3}, pitch/heave {:.2e} rad/m): \
             2π/Im s = {mode_period:.3} s ({:+.2}% vs Tn), TD from the mode {td_mode:.3} s ({:+.3}% vs 2π/Im s), cycle decay {decay_ratio:.4} vs e^(2πRe s/Im s) {expected_ratio:.4} | \
             release from 0.5 m: mean period of first 4 cycles {td_release:.3} s ({:+.2}% vs Tn), peaks {:?}",
            -root.re / root.norm(),
            xi[1].norm(),
            100.0 * e_mode,
            100.0 * (td_mode / mode_period - 1.0),
            100.0 * (td_release / tn - 1.0),
            peaks_release.iter().map(|p| format!("{p:.4}")).collect::<Vec<_>>()
        );
        // Integrator with memory continues the model's own mode (RK4 at 100 steps/period: ~1e-5).
        assert!((td_mode / mode_period - 1.0).abs() < 1e-3);
        assert!((decay_ratio / expected_ratio - 1.0).abs() < 1e-2);
        // Acceptance: within 2% of the undamped estimate.
        assert!(e_mode.abs() < 0.02);
        // The motion decays, cycle after cycle, from either start.
        assert!(peaks_mode.windows(2).all(|p| p[1] < p[0]));
        assert!(peaks_release.windows(2).all(|p| p[1] < p[0]));
    }
}

#[test]
fn energy_conserved_without_memory() {
    // V10: kernels off, end terms off, at the Table 1 speed: B∞ antisymmetric (no work) and
    // C + C^R symmetric, so the pseudo-energy is invariant; RK4's own error at 100 steps per
    // period over 100 periods is ~2N(ωΔt)⁶/72 ≈ 1e-6.
    for name in ["tanker", "containership"] {
        let s = ship(name);
        let tn = 2.0 * PI / heave_natural_frequency(s);
        let mut sim = calm(s.hull().speed)
            .with_dt(tn / 100.0)
            .with_duration(100.0 * tn);
        sim.memory = false;
        sim.initial = Some(InitialCondition::Displaced {
            heave: 0.5,
            pitch: 0.005,
        });
        let prepared = sim.prepare(s).unwrap();
        let mut rec = MemoryRecorder::default();
        prepared.run(&mut [&mut rec as &mut dyn Observer]).unwrap();
        let m = &prepared.model;
        let x0 = shipsim::timesim::nalgebra::Vector2::new(0.5, 0.005);
        let e0 = m.energy(&x0, &shipsim::timesim::nalgebra::Vector2::zeros());
        let drift = rec
            .samples
            .iter()
            .map(|q| {
                let x = shipsim::timesim::nalgebra::Vector2::new(q.heave, q.pitch);
                let v =
                    shipsim::timesim::nalgebra::Vector2::new(q.heave_velocity, q.pitch_velocity);
                (m.energy(&x, &v) / e0 - 1.0).abs()
            })
            .fold(0.0, f64::max);
        println!(
            "{name}: U = {:.3} m/s, memory off, {} steps over 100 heave periods: max |E/E0 − 1| = {drift:.2e}",
            s.hull().speed,
            rec.samples.len()
        );
        assert!(drift < 1e-3); // acceptance 0.1%
    }
}

#[test]
fn dt_halving_changes_peaks_little() {
    for (name, l) in [("tanker", 1.4), ("containership", 1.4)] {
        let s = ship(name);
        let base = Simulation::regular(WaveFrequency::LengthRatio(l)).with_speed(s.hull().speed); // nonlinear, steepness 1/40
        let a = base.run(s, &mut []).unwrap();
        let b = base
            .clone()
            .with_dt(a.dt / 2.0)
            .with_duration(a.duration)
            .run(s, &mut [])
            .unwrap();
        let mut worst: f64 = 0.0;
        for (q, x, y) in [
            ("heave+", a.heave.positive_peak, b.heave.positive_peak),
            ("heave−", a.heave.negative_peak, b.heave.negative_peak),
            ("pitch+", a.pitch.positive_peak, b.pitch.positive_peak),
            ("pitch−", a.pitch.negative_peak, b.pitch.negative_peak),
        ] {
            let d = y / x - 1.0;
            worst = worst.max(d.abs());
            print!("{q} {:+.3}%  ", 100.0 * d);
        }
        println!("← {name} λ/L {l} nonlinear, dt {:.4} → {:.4} s", a.dt, b.dt);
        assert!(worst < 2e-3); // acceptance: < 0.2%
    }
}

/// Nonlinear vs linear ± peaks and first harmonics at speed `speed` [m/s]. Returns the worst
/// relative difference (of the linear value), the worst difference in RAO units (heave / ζa,
/// pitch / kζa), and the line.
fn nonlinear_vs_linear_at(s: &ShipModel, speed: f64, l: f64, steepness: f64) -> (f64, f64, String) {
    let sim = Simulation::regular(WaveFrequency::LengthRatio(l))
        .with_speed(speed)
        .with_amplitude(WaveAmplitude::Steepness(steepness));
    let lin = sim
        .clone()
        .with_hydrostatics(HydrostaticsMode::Linear)
        .run(s, &mut [])
        .unwrap();
    let non = sim.run(s, &mut []).unwrap();
    let (za, kza) = (lin.wave_amplitude, lin.wave_amplitude * lin.wavenumber);
    let mut worst: f64 = 0.0;
    let mut worst_rao: f64 = 0.0;
    let mut line = String::new();
    for (q, x, y, scale) in [
        (
            "heave+",
            lin.heave.positive_peak,
            non.heave.positive_peak,
            za,
        ),
        (
            "heave−",
            lin.heave.negative_peak,
            non.heave.negative_peak,
            za,
        ),
        (
            "pitch+",
            lin.pitch.positive_peak,
            non.pitch.positive_peak,
            kza,
        ),
        (
            "pitch−",
            lin.pitch.negative_peak,
            non.pitch.negative_peak,
            kza,
        ),
        (
            "heave|x̂|",
            lin.heave.harmonic_amplitude,
            non.heave.harmonic_amplitude,
            za,
        ),
        (
            "pitch|x̂|",
            lin.pitch.harmonic_amplitude,
            non.pitch.harmonic_amplitude,
            kza,
        ),
    ] {
        let d = y / x - 1.0;
        worst = worst.max(d.abs());
        worst_rao = worst_rao.max((y - x).abs() / scale);
        line += &format!(" {q} {:+.3}%", 100.0 * d);
    }
    line += &format!(" | worst in RAO units {worst_rao:.2e}");
    (worst, worst_rao, line)
}

#[test]
fn nonlinear_small_amplitude_limit() {
    // Issues 5 and 9: nonlinear (default Variant F) at H/λ = 1/1000 vs the linear model, both
    // ships, Table 1 speed (three λ/L) and 0 kn (one λ/L). Acceptance 0.5%, measured in RAO units
    // (ΔH±/ζa, ΔH5±/kζa and the first harmonics < 0.005). The ± peaks relative to
    // the response are printed: where the heave RAO is small (tanker λ/L 0.8, H3 ≈ 0.1) F's
    // second-order mean heave (docs/theory.md §7.3, ∝ kζa², the ship in the incident pressure gradient)
    // shifts them by ~1.7% of the response at 1/1000, i.e. 0.17% of ζa, and by a tenth of that at
    // 1/10000 — a nonlinearity of the model, not a mismatch. At 1/10000 the deviation must shrink
    // by at least 5× (a mismatch would not scale with ζa).
    for name in ["tanker", "containership"] {
        let lambdas: [f64; 3] = if name == "tanker" {
            [0.8, 1.4, 2.4]
        } else {
            [1.0, 1.4, 2.0]
        };
        let mut worst: f64 = 0.0;
        let mut worst_rao: f64 = 0.0;
        let mut runs = vec![(ship(name).hull().speed, lambdas[0]), (0.0, lambdas[1])];
        runs.extend(lambdas[1..].iter().map(|&l| (ship(name).hull().speed, l)));
        for (speed, l) in runs {
            let (w3, r3, line3) = nonlinear_vs_linear_at(ship(name), speed, l, 1e-3);
            let (w4, _, line4) = nonlinear_vs_linear_at(ship(name), speed, l, 1e-4);
            let kn = speed / 0.514444;
            println!("{name} {kn:.1} kn λ/L {l} H/λ 1/1000 nonlinear vs linear:{line3}");
            println!(
                "{name} {kn:.1} kn λ/L {l} H/λ 1/10000 nonlinear vs linear:{line4}  (ratio of worst deviations {:.2})",
                w3 / w4.max(1e-12)
            );
            worst = worst.max(w3);
            worst_rao = worst_rao.max(r3);
            assert!(
                w4 < 0.2 * w3 || w4 < 1e-4,
                "{name} λ/L {l}: deviation does not shrink with ζa"
            );
        }
        println!(
            "{name} worst at 1/1000: {:.3}% of the linear response, {:.2e} in RAO units (acceptance 0.5%)",
            100.0 * worst,
            worst_rao
        );
        assert!(
            worst_rao < 5e-3,
            "{name}: nonlinear vs linear {worst_rao:.2e} at 1/1000"
        );
    }
}

#[test]
fn flare_asymmetry_at_steepness_one_fortieth() {
    // Issue 5 / docs/theory.md §10: ± peak asymmetry at H/λ = 1/40, λ/L 1.2–1.6, paper variant (default)
    // and buoyancy variant. Ratios are reported as they come out. Checked: finite, positive, and
    // the linear run is symmetric to 1e-4 (so the asymmetry is the hydrostatics' own).
    use shipsim::timesim::hydrostatics::PressureVariant;
    for name in ["tanker", "containership"] {
        let s = ship(name);
        for l in [1.2, 1.4, 1.6] {
            let base =
                Simulation::regular(WaveFrequency::LengthRatio(l)).with_speed(s.hull().speed);
            let lin = base
                .clone()
                .with_hydrostatics(HydrostaticsMode::Linear)
                .run(s, &mut [])
                .unwrap();
            assert!((lin.heave.positive_peak / lin.heave.negative_peak - 1.0).abs() < 1e-4);
            for v in [PressureVariant::Paper, PressureVariant::Buoyancy] {
                let o = base.clone().with_variant(v).run(s, &mut []).unwrap();
                let (za, kza) = (o.wave_amplitude, o.wave_amplitude * o.wavenumber);
                println!(
                    "{name} λ/L {l} {v}: heave +{:.3} −{:.3} (RAO {:.3}) ratio +/− {:.3}; pitch +{:.3} −{:.3} (RAO {:.3}) ratio +/− {:.3}; mean heave {:+.3} m, pitch {:+.5} rad; emergence steps {}, deck steps {}",
                    o.heave.positive_peak / za,
                    o.heave.negative_peak / za,
                    o.heave_fd / za,
                    o.heave.positive_peak / o.heave.negative_peak,
                    o.pitch.positive_peak / kza,
                    o.pitch.negative_peak / kza,
                    o.pitch_fd / kza,
                    o.pitch.positive_peak / o.pitch.negative_peak,
                    o.heave.mean,
                    o.pitch.mean,
                    o.emergence_steps,
                    o.deck_immersion_steps
                );
                for x in [
                    o.heave.positive_peak,
                    o.heave.negative_peak,
                    o.pitch.positive_peak,
                    o.pitch.negative_peak,
                ] {
                    assert!(x.is_finite() && x > 0.0);
                }
            }
        }
    }
}

#[test]
fn froude_krylov_linear_part_is_strip_theorys() {
    // Variant F's first-order wave force (from its T_k tables on the offsets, by parts) must be the
    // strip-theory Froude–Krylov force (contour integral of docs/theory.md §4.1 on the strips), so that F
    // with diffraction only is the linear model at small amplitude. Same polygons and weights:
    // they agree to round-off.
    for name in ["tanker", "containership"] {
        let s = ship(name);
        let l = s.hull().lpp;
        let mut worst: f64 = 0.0;
        for lambda_over_l in [0.4, 1.0, 2.4, 20.0] {
            let k = 2.0 * PI / (lambda_over_l * l);
            let f = s.surface().incident_froude_krylov(k);
            let x = s.strip().froude_krylov(k);
            let e = ((f[0] - x[0]).norm() / x[0].norm()).max((f[1] - x[1]).norm() / x[1].norm());
            worst = worst.max(e);
        }
        println!(
            "{name}: |FK(F tables) − FK(strip)| / |FK(strip)| worst over λ/L 0.4–20: {worst:.2e}"
        );
        // Round-off of sums of ~40 terms of alternating sign: 1e-9 is generous.
        assert!(worst < 1e-9);
    }
}

#[test]
fn froude_krylov_in_long_waves() {
    // docs/theory.md §7.4: in long waves F → B (both → linear). Containership, Table 1 speed, H/λ = 1/40:
    // λ/L = 20, F and B peaks within 1% (second-order estimate 0.03%); λ/L = 40 (ζa = 135 m), both
    // contour the wave: bounded, within 2% of the FD amplitude (on main before the FD-start fix they
    // reached 1e93 m: B and F were started from the linear solution of their reduced excitation).
    use shipsim::timesim::hydrostatics::PressureVariant;
    let s = ship("containership");
    let u = s.hull().speed;
    for l in [20.0, 40.0] {
        let run = |v| {
            Simulation::regular(WaveFrequency::LengthRatio(l))
                .with_speed(u)
                .with_variant(v)
                .run(s, &mut [])
                .unwrap()
        };
        let f = run(PressureVariant::FroudeKrylov);
        let b = run(PressureVariant::Buoyancy);
        let mut worst_fb: f64 = 0.0;
        let mut worst_fd: f64 = 0.0;
        for (x, y, fd) in [
            (f.heave.positive_peak, b.heave.positive_peak, f.heave_fd),
            (f.heave.negative_peak, b.heave.negative_peak, f.heave_fd),
            (f.pitch.positive_peak, b.pitch.positive_peak, f.pitch_fd),
            (f.pitch.negative_peak, b.pitch.negative_peak, f.pitch_fd),
        ] {
            worst_fb = worst_fb.max((x / y - 1.0).abs());
            worst_fd = worst_fd.max((x / fd - 1.0).abs()).max((y / fd - 1.0).abs());
        }
        println!(
            "containership λ/L {l}: F vs B peaks worst {:.3}%, F and B vs FD worst {:.3}% (heave FD {:.2} m, F mean {:+.4} m, B mean {:+.4} m)",
            100.0 * worst_fb,
            100.0 * worst_fd,
            f.heave_fd,
            f.heave.mean,
            b.heave.mean
        );
        if l == 20.0 {
            assert!(worst_fb < 0.01, "acceptance: F = B within 1% at λ/L ≥ 20");
        }
        // Contouring: the response is the wave itself to a fraction of a percent (linear pitch
        // RAO differs from the TD pitch by ~1% here, V13), 2% bounds it.
        assert!(worst_fd < 0.02);
    }
}
