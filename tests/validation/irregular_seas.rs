//! Irregular head seas (docs/theory.md §9) on the paper's two ships at their Table 1 speeds:
//! JONSWAP Hs = 5 m, Tp = 12 s, γ = 3.3, 200 components, started from rest with the tanh ramp.
//! `cargo test --release --test validation irregular_seas -- --nocapture` prints the measured figures.

use std::sync::OnceLock;

use shipsim::timesim::hydrostatics::HydrostaticsMode;
use shipsim::timesim::observe::Observer;
use shipsim::timesim::response_table::{ResponseTable, DEFAULT_POINTS};
use shipsim::timesim::sea_stats::{
    hann_spectral_window, predict, welch, BowPoint, SeaStateRecorder,
};
use shipsim::timesim::{
    FitOptions, IrregularOptions, RadiationModel, ShipModel, Simulation, Spectrum, WaveSpec,
};

fn ship(name: &str) -> &'static ShipModel {
    static TANKER: OnceLock<ShipModel> = OnceLock::new();
    static CONTAINER: OnceLock<ShipModel> = OnceLock::new();
    let cell = if name == "tanker" {
        &TANKER
    } else {
        &CONTAINER
    };
    cell.get_or_init(|| crate::strip_common::ship_model(name))
}

const JONSWAP: Spectrum = Spectrum::jonswap(5.0, 12.0, 3.3);

fn sea(ship: &ShipModel, seed: u64, hydrostatics: HydrostaticsMode, duration: f64) -> Simulation {
    Simulation::new(WaveSpec::Irregular {
        spectrum: JONSWAP,
        options: IrregularOptions {
            seed,
            ..IrregularOptions::default()
        },
    })
    .with_speed(ship.hull().speed)
    .with_hydrostatics(hydrostatics)
    .with_duration(duration)
}

/// Run and record after the ramp (3 ramp times: tanh(3) = 0.995).
fn record(ship: &ShipModel, sim: &Simulation) -> (SeaStateRecorder, std::time::Duration) {
    let prepared = sim.prepare(ship).unwrap();
    let skip = 3.0 * prepared.options.ramp_time;
    record_prepared(ship, &prepared, skip)
}

/// Run `prepared` and record after `skip` seconds.
fn record_prepared(
    ship: &ShipModel,
    prepared: &shipsim::timesim::PreparedRun,
    skip: f64,
) -> (SeaStateRecorder, std::time::Duration) {
    let mut rec = SeaStateRecorder::new(
        prepared.wave.clone(),
        prepared.options.ramp_time,
        BowPoint::of_hull(ship.hull()),
        skip,
    )
    .with_records();
    let t = std::time::Instant::now();
    prepared.run(&mut [&mut rec as &mut dyn Observer]).unwrap();
    (rec, t.elapsed())
}

#[test]
fn state_space_histories_match_convolution() {
    for name in ["tanker", "containership"] {
        let s = ship(name);
        let base = sea(s, 3, HydrostaticsMode::Linear, 1800.0);
        let (conv, t_conv) = record(s, &base);
        let ss_sim = base
            .clone()
            .with_radiation(RadiationModel::StateSpace(FitOptions::default()));
        let (ss, t_ss) = record(s, &ss_sim);
        let rms = |a: &[f64]| (a.iter().map(|v| v * v).sum::<f64>() / a.len() as f64).sqrt();
        let diff = |a: &[f64], b: &[f64]| {
            let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
            rms(&d) / rms(a)
        };
        let (dh, dp) = (diff(&conv.heave, &ss.heave), diff(&conv.pitch, &ss.pitch));
        println!(
            "{name}: state space vs convolution, 1800 s JONSWAP linear: RMS difference heave {:.3}%, pitch {:.3}% of the response RMS; run {t_conv:.2?} vs {t_ss:.2?}",
            100.0 * dh,
            100.0 * dp
        );
        // Issue 10: within 1% RMS of the response.
        assert!(dh < 0.01 && dp < 0.01);
    }
}

/// Response table over the realisation's band [0.5, 3]·ωp at the ship's speed (shared by seeds).
fn table(s: &ShipModel) -> std::sync::Arc<ResponseTable> {
    let wp = JONSWAP.peak_frequency();
    ResponseTable::new(s, s.hull().speed, 0.5 * wp, 3.0 * wp, DEFAULT_POINTS).unwrap()
}

#[test]
fn linear_significant_motions_match_spectral_prediction() {
    for name in ["tanker", "containership"] {
        let s = ship(name);
        let tab = table(s);
        let seeds: Vec<u64> = (1..=10).collect();
        let t = std::time::Instant::now();
        // Two threads (the CI machine's cores), seeds split by parity.
        let results: Vec<(u64, SeaStateRecorder)> = std::thread::scope(|scope| {
            let handles: Vec<_> = (0..2)
                .map(|k| {
                    let tab = tab.clone();
                    let seeds = seeds.clone();
                    scope.spawn(move || {
                        seeds
                            .into_iter()
                            .filter(|seed| seed % 2 == k)
                            .map(|seed| {
                                let mut sim = sea(s, seed, HydrostaticsMode::Linear, 10_800.0);
                                sim.response_table = Some(tab.clone());
                                (seed, record(s, &sim).0)
                            })
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().unwrap())
                .collect()
        });
        let wall = t.elapsed();
        let duration = results[0].1.heave.len() as f64 * results[0].1.dt();
        let pred = predict(&tab, BowPoint::of_hull(s.hull()), &JONSWAP, 2000, duration);
        let scatter = [
            pred.heave.significant_amplitude_relative_scatter(duration),
            pred.pitch.significant_amplitude_relative_scatter(duration),
        ];
        println!(
            "{name}: 10 seeds × 3 h linear in {wall:.1?}; analysed {duration:.0} s; predicted 2√m0 heave {:.3} m, pitch {:.3}°; Gaussian sampling scatter of 2σ̂ heave {:.2}%, pitch {:.2}%",
            pred.heave.significant_amplitude,
            pred.pitch.significant_amplitude.to_degrees(),
            100.0 * scatter[0],
            100.0 * scatter[1]
        );
        let mut mean = [0.0; 2];
        for (seed, rec) in &results {
            let st = rec.statistics().unwrap();
            let e = [
                st.heave.significant_amplitude / pred.heave.significant_amplitude - 1.0,
                st.pitch.significant_amplitude / pred.pitch.significant_amplitude - 1.0,
            ];
            println!(
                "  seed {seed:2}: heave 2σ {:.3} m ({:+.2}%), pitch 2σ {:.3}° ({:+.2}%), Tz heave {:.2} s (FD {:.2}), crest/trough heave {:.3}",
                st.heave.significant_amplitude,
                100.0 * e[0],
                st.pitch.significant_amplitude.to_degrees(),
                100.0 * e[1],
                st.heave.zero_upcrossing_period,
                pred.heave.zero_upcrossing_period,
                st.heave.asymmetry()
            );
            // Each seed within 3 standard errors of a Gaussian record of this length (the
            // deterministic-amplitude realisation scatters less than a Gaussian process).
            for k in 0..2 {
                assert!(
                    e[k].abs() < 3.0 * scatter[k],
                    "{name} seed {seed} mode {k}: {}",
                    e[k]
                );
                mean[k] += e[k] / results.len() as f64;
            }
        }
        // Welch spectrum of heave (Hann, 16384-sample segments ≈ 820 s, 50% overlap, averaged over
        // the 10 seeds) against RAO²·S mapped to encounter frequency and seen through the same
        // spectral window (`hann_spectral_window`: the expected value of a Welch estimate),
        // compared band by band (0.1 rad/s bands holding ≥ 5% of m0): ~250 segments × 13 bins per
        // band give a sampling scatter of ~3% (the realisation's deterministic amplitudes scatter
        // less). Tolerance 8%.
        let u = s.hull().speed;
        let g = s.hull().g;
        let seg = 16_384;
        let mut psd: Vec<f64> = Vec::new();
        let mut omegas = Vec::new();
        for (_, rec) in &results {
            let (w, p) = welch(&rec.heave, rec.dt(), seg).unwrap();
            if psd.is_empty() {
                psd = vec![0.0; p.len()];
                omegas = w;
            }
            for (a, b) in psd.iter_mut().zip(&p) {
                *a += b / results.len() as f64;
            }
        }
        let dt = results[0].1.dt();
        let dw = omegas[1] - omegas[0];
        // S_R(ω_e) on a fine grid of ω0 (dω_e = (1 + 2ω0U/g) dω0).
        let fine: Vec<(f64, f64)> = (0..4000)
            .map(|i| {
                let w0 = tab.band.0 + (tab.band.1 - tab.band.0) * i as f64 / 3999.0;
                let r = tab.at(w0);
                (
                    r.omega_e,
                    r.motion[0].norm_sqr() * JONSWAP.density(w0) / (1.0 + 2.0 * w0 * u / g),
                )
            })
            .collect();
        let expected = |wk: f64| -> f64 {
            fine.windows(2)
                .map(|p| {
                    let h = p[1].0 - p[0].0;
                    0.5 * h
                        * (p[0].1 * hann_spectral_window(wk - p[0].0, dt, seg)
                            + p[1].1 * hann_spectral_window(wk - p[1].0, dt, seg))
                })
                .sum()
        };
        let mut worst: f64 = 0.0;
        for k in 0..40 {
            let (a, b) = (0.1 * k as f64, 0.1 * (k + 1) as f64);
            let bins: Vec<usize> = (0..omegas.len())
                .filter(|&i| omegas[i] >= a && omegas[i] < b)
                .collect();
            let fd: f64 = bins.iter().map(|&i| expected(omegas[i]) * dw).sum();
            if fd < 0.05 * pred.heave.m0 {
                continue;
            }
            let td: f64 = bins.iter().map(|&i| psd[i] * dw).sum();
            println!(
                "  Welch heave band {a:.1}–{b:.1} rad/s: {td:.4} m² vs windowed RAO²·S {fd:.4} m² ({:+.1}%)",
                100.0 * (td / fd - 1.0)
            );
            worst = worst.max((td / fd - 1.0).abs());
        }
        assert!(worst < 0.08, "{name}: Welch vs RAO²·S worst band {worst}");
        println!(
            "{name}: mean over 10 seeds: heave {:+.2}%, pitch {:+.2}%",
            100.0 * mean[0],
            100.0 * mean[1]
        );
        // Issue 10: within 5% on average over 10 seeds.
        assert!(mean[0].abs() < 0.05 && mean[1].abs() < 0.05);
    }
}

#[test]
fn nonlinear_asymmetry_and_small_amplitude_limit() {
    let mut asym = Vec::new();
    for name in ["tanker", "containership"] {
        let s = ship(name);
        let tab = table(s);
        // Paired runs in the same sea (seed 1, 30 min): the linear run's own crest/trough ratio is
        // sampling noise (±1–2% over 30 min), which the pairing removes from the difference.
        let run = |mode, hs: f64, duration: f64| {
            let mut sim = sea(s, 1, mode, duration);
            if let WaveSpec::Irregular { spectrum, .. } = &mut sim.wave {
                *spectrum = Spectrum::jonswap(hs, 12.0, 3.3);
            }
            sim.response_table = Some(tab.clone());
            let (rec, wall) = record(s, &sim);
            (rec.statistics().unwrap(), wall)
        };
        let (lin, _) = run(HydrostaticsMode::Linear, 5.0, 1800.0);
        let (non, wall) = run(HydrostaticsMode::Nonlinear, 5.0, 1800.0);
        let d = [
            non.heave.asymmetry() - lin.heave.asymmetry(),
            non.pitch.asymmetry() - lin.pitch.asymmetry(),
        ];
        println!(
            "{name}: Hs 5 m, 30 min, seed 1, nonlinear ({wall:.1?}) vs linear: heave crest/trough (1/3) {:.3}/{:.3} m = {:.3} (linear {:.3}), mean {:+.3} m; pitch {:.3}/{:.3}° = {:.3} (linear {:.3}), mean {:+.3}°; deck immersions {} (linear {}), bow emergences {} (linear {})",
            non.heave.crest_third_mean,
            non.heave.trough_third_mean,
            non.heave.asymmetry(),
            lin.heave.asymmetry(),
            non.heave.mean,
            non.pitch.crest_third_mean.to_degrees(),
            non.pitch.trough_third_mean.to_degrees(),
            non.pitch.asymmetry(),
            lin.pitch.asymmetry(),
            non.pitch.mean.to_degrees(),
            non.deck_immersions,
            lin.deck_immersions,
            non.bow_emergences,
            lin.bow_emergences
        );
        asym.push(d[0].abs() + d[1].abs());
        // Hs → 0: nonlinear statistics converge to the linear ones (same seed, 10 min).
        let (lin, _) = run(HydrostaticsMode::Linear, 0.05, 600.0);
        let (non, _) = run(HydrostaticsMode::Nonlinear, 0.05, 600.0);
        let d = [
            non.heave.std / lin.heave.std - 1.0,
            non.pitch.std / lin.pitch.std - 1.0,
            non.heave.asymmetry() - lin.heave.asymmetry(),
            non.pitch.asymmetry() - lin.pitch.asymmetry(),
        ];
        println!(
            "{name}: Hs 0.05 m nonlinear vs linear: σ heave {:+.3}%, pitch {:+.3}%; asymmetry difference heave {:+.4}, pitch {:+.4}",
            100.0 * d[0],
            100.0 * d[1],
            d[2],
            d[3]
        );
        // The small-amplitude nonlinear model differs from the linear one only by terms of
        // relative size kζ (~1e-3 at Hs 0.05 m) and the hull-table linearisation (< 0.5%, as in
        // the regular-wave small-amplitude tests): 1% on σ, 0.01 on the asymmetry ratio.
        assert!(d[0].abs() < 0.01 && d[1].abs() < 0.01);
        assert!(d[2].abs() < 0.01 && d[3].abs() < 0.01);
    }
    println!(
        "nonlinear change of crest/trough (1/3) ratios, |Δheave| + |Δpitch|: tanker {:.4}, containership {:.4}",
        asym[0], asym[1]
    );
    // docs/theory.md §10: the flare nonlinearity is large for the containership, small for the
    // tanker.
    assert!(asym[1] > asym[0]);
}

#[test]
fn same_seed_is_bit_identical() {
    // Two runs of the same seed (nonlinear, 10 min, each on its own thread so that nothing but the
    // inputs is shared) give bit-identical records; another seed gives another sea.
    let s = ship("containership");
    let tab = table(s);
    let run = |seed| {
        let mut sim = sea(s, seed, HydrostaticsMode::Nonlinear, 600.0);
        sim.response_table = Some(tab.clone());
        record(s, &sim).0
    };
    let (a, b) = std::thread::scope(|sc| {
        let ha = sc.spawn(|| run(7));
        let hb = sc.spawn(|| run(7));
        (ha.join().unwrap(), hb.join().unwrap())
    });
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert!(!a.heave.is_empty());
    assert_eq!(bits(&a.heave), bits(&b.heave));
    assert_eq!(bits(&a.pitch), bits(&b.pitch));
    assert_eq!(bits(&a.relative_bow), bits(&b.relative_bow));
    let c = run(8);
    assert_ne!(bits(&a.heave), bits(&c.heave));
    println!(
        "seed 7 twice: {} samples bit-identical; seed 8 differs",
        a.heave.len()
    );
}

#[test]
fn nonlinear_sea_tables_match_the_closed_form_histories() {
    // Variant F's step-loop tables for a 200-component sea (shared per-station grids, module
    // `hydrostatics::sea`) against the same run with every integral in closed form and every
    // elevation by `cos` (no tables, no phasors): 120 s of the tanker in the benchmark sea (the
    // reference costs ~0.2 s per simulated second).
    use shipsim::timesim::hydrostatics::PressureVariant;
    use shipsim::timesim::ship::WettedRestoring;
    let s = ship("tanker");
    let prepared = sea(s, 1, HydrostaticsMode::Nonlinear, 120.0)
        .prepare(s)
        .unwrap();
    let mut exact = sea(s, 1, HydrostaticsMode::Nonlinear, 120.0)
        .prepare(s)
        .unwrap();
    exact.model.restoring = Box::new(WettedRestoring::new(
        s.surface().clone(),
        PressureVariant::FroudeKrylov,
    ));
    let ((fast, t_fast), (slow, t_slow)) = (
        record_prepared(s, &prepared, 0.0),
        record_prepared(s, &exact, 0.0),
    );
    let worst = |a: &[f64], b: &[f64]| {
        let peak = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
            / peak
    };
    let (dh, dp) = (
        worst(&slow.heave, &fast.heave),
        worst(&slow.pitch, &fast.pitch),
    );
    println!(
        "tanker 120 s JONSWAP nonlinear F: tables vs closed form, max |difference| / peak: heave {dh:.2e}, pitch {dp:.2e} ({} samples); run {t_fast:.2?} vs {t_slow:.2?}",
        fast.heave.len()
    );
    assert_eq!(fast.heave.len(), slow.heave.len());
    // Each force differs by ≤ ~1e-12 of the displacement (the tables' design bound, see the
    // hydrostatics_hermite tests; the phasors add ~1e-13), and the damped, forced motion responds
    // in proportion (measured 2e-14 of the peak over 300 s): 1e-10 leaves a margin of 100 over
    // the design bound and fails for any real error in the tables.
    assert!(dh < 1e-10 && dp < 1e-10, "heave {dh:e}, pitch {dp:e}");
}
