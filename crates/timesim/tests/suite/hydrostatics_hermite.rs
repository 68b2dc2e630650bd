//! Variant F's tabulated decay integral (cubic Hermite cells per offset segment, and the
//! single-wave piece tables of the step loop) against the exact closed form, on the project's
//! hull files (docs/theory.md §7.4).

use crate::hydrostatics_support as support;

use std::f64::consts::PI;
use std::path::PathBuf;

use hydro_coeffs::hull::Hull;
use num_complex::Complex64 as C64;
use support::*;
use timesim::hydrostatics::{Lookup, Pose, PressureVariant, WettedSurface, HERMITE_TOLERANCE};
use timesim::phasor::WavePhase;
use timesim::wave::{IrregularOptions, IrregularWave, Spectrum};

/// The wetted surface of hull file `name` (origin midship) and its length over the stations.
fn surface(name: &str) -> (WettedSurface, f64) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../hulls/{name}.toml"));
    let hull = Hull::from_toml_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let (lo, hi) = ws
        .stations()
        .fold((f64::MAX, f64::MIN), |(lo, hi), (x, _)| {
            (lo.min(x), hi.max(x))
        });
    (ws, hi - lo)
}

/// Wavenumbers from λ = 3 L down to λ = 6 m (the shortest wave any command accepts is longer).
fn wavenumbers(lpp: f64) -> Vec<f64> {
    let mut ks: Vec<f64> = [3.0, 2.4, 1.0, 0.5, 0.3]
        .iter()
        .map(|r| 2.0 * PI / (r * lpp))
        .collect();
    ks.push(2.0 * PI / 6.0);
    ks.push(0.0);
    ks
}

#[test]
fn hermite_decay_integral_matches_the_closed_form() {
    for name in ["tanker", "containership", "s175"] {
        let (ws, length) = surface(name);
        let ks = wavenumbers(length);
        // One table per wavenumber (the Hermite cells are built for a single component).
        let tables: Vec<_> = ks
            .iter()
            .map(|&k| ws.incident_pressure_tables(&[k]).unwrap())
            .collect();
        for (t, k) in tables.iter().zip(&ks) {
            assert_eq!(
                t.hermite_components(),
                1,
                "{name}: k = {k} within the node budget"
            );
        }
        let bound = tables.iter().map(|t| t.error_bound()).fold(0.0, f64::max);
        // Several components share per-station grids (module `sea`), all of them tabulated.
        assert_eq!(
            ws.incident_pressure_tables(&ks)
                .unwrap()
                .hermite_components(),
            ks.len()
        );
        let mut worst: f64 = 0.0;
        // Station indices of the hull file; stations without geometry give None.
        for station in 0..ws.station_count() + 8 {
            // Full area up to the deck (the immersion is clamped there): the tolerance's scale.
            let Some((full, _, _)) = ws.section_properties(station, 1e4) else {
                continue;
            };
            for (n, &k) in ks.iter().enumerate() {
                // z* from below the keel to above the deck of every hull, 0.7 cm apart (not a
                // divisor of the cell heights, so points fall everywhere inside the cells).
                for i in 0..=12_000 {
                    let z = -45.0 + i as f64 * 0.007;
                    let exact = ws.decay_integral(station, z, k).unwrap();
                    let tab = ws
                        .tabulated_decay_integral(&tables[n], 0, station, z)
                        .unwrap();
                    worst = worst.max((tab - exact).abs() / full.max(1e-300));
                }
            }
        }
        println!(
            "{name}: Hermite E_k vs closed form, worst |error| / station area {worst:.2e} \
             (bound {HERMITE_TOLERANCE:e}; largest cell bound {:.2e} m²)",
            bound
        );
        // The cells are sized for an interpolation error ≤ 1e-12 of the station area (the worst
        // measured is ≈ 1e-12: the bound is met and tight); rounding adds a few ulp of the area
        // (E ≤ a_s). 1e-11 leaves a factor 10 over the design bound and no more: an error
        // in the cells or slopes that grows the interpolation error tenfold fails.
        assert!(worst < 1e-11, "{name}: {worst:e}");
    }
}

/// The step loop's evaluation (phasors and the tables of `components`) against the closed form at
/// the poses `(t, heave, pitch)` of `poses`: the worst relative error (heave over ρg∇, pitch over
/// ρg∇L, volume over ∇) and the emerged and deck-immersed station counts (equal in both).
fn fast_vs_exact(
    ws: &WettedSurface,
    lpp: f64,
    components: &[timesim::wave::WaveComponent],
    poses: impl Iterator<Item = (f64, f64, f64)>,
) -> (f64, u32, u32) {
    let wave = Components(components.to_vec());
    let ks: Vec<f64> = components.iter().map(|c| c.wavenumber).collect();
    let tables = ws.incident_pressure_tables(&ks).unwrap();
    let phases = ws.station_phases(components);
    let (mut worst, mut emerged, mut deck) = (0.0f64, 0, 0);
    for (t, x3, x5) in poses {
        let rotors: Vec<C64> = components
            .iter()
            .map(|c| C64::from_polar(1.0, c.omega_e * t))
            .collect();
        let phase = WavePhase {
            components,
            rotors: &rotors,
            factor: 1.0,
        };
        let lookup = Lookup::Phased {
            tables: Some(&tables),
            phases: &phases,
            phase: &phase,
        };
        let variant = PressureVariant::FroudeKrylov;
        let fast = ws.restoring_force_at(Pose::new(x3, x5, &wave, t), variant, lookup);
        let exact = ws.restoring_force(x3, x5, &wave, t, variant);
        assert_eq!(fast.emerged_sections, exact.emerged_sections);
        assert_eq!(fast.deck_immersed_sections, exact.deck_immersed_sections);
        emerged += fast.emerged_sections;
        deck += fast.deck_immersed_sections;
        let scale = RHO * G * ws.displaced_volume();
        let e = (fast.heave - exact.heave).abs() / scale
            + (fast.pitch - exact.pitch).abs() / (scale * lpp)
            + (fast.wetted_volume - exact.wetted_volume).abs() / ws.displaced_volume();
        worst = worst.max(e);
    }
    (worst, emerged, deck)
}

#[test]
fn single_wave_fast_path_matches_the_exact_force() {
    // The step loop's evaluation (one regular wave, phasors and piece tables) against the
    // closed-form evaluation at poses that also emerge the ends and immerse the deck.
    for name in ["tanker", "containership"] {
        let (ws, lpp) = surface(name);
        let mut worst: f64 = 0.0;
        let (mut emerged, mut deck) = (0, 0);
        for ratio in [0.5, 1.0, 2.4] {
            let k = 2.0 * PI / (ratio * lpp);
            let omega_e = (G * k).sqrt() + 0.3;
            let components = [component(0.04 * ratio * lpp, k, omega_e, 0.3)];
            let poses = (0..400).map(|i| {
                let t = i as f64 * 0.37;
                (t, 5.0 * (0.3 * t).sin(), 0.05 * (0.21 * t).cos())
            });
            let (w, e, d) = fast_vs_exact(&ws, lpp, &components, poses);
            worst = worst.max(w);
            emerged += e;
            deck += d;
        }
        println!("{name}: fast path vs exact force, worst relative error {worst:.2e}; emerged {emerged}, deck {deck}");
        assert!(
            emerged > 0 && deck > 0,
            "{name}: the poses must reach the keel and the deck"
        );
        // Relative to the displacement: the Hermite bound (1e-12 of each station's area) plus the
        // phasor and re-expansion rounding (~1e-15); measured ≤ 2e-13, so 1e-10 is a margin of
        // 100 over the design bound, far below any physical effect (the sweep's peaks move ~1e-12).
        assert!(worst < 1e-10, "{name}: {worst:e}");
    }
}

/// The 200 components of the benchmark sea (JONSWAP Hs 5 m, Tp 12 s, head seas at
/// `speed` m/s, seed `seed`).
fn jonswap(speed: f64, seed: u64) -> Vec<timesim::wave::WaveComponent> {
    let spectrum = Spectrum::Jonswap {
        hs: 5.0,
        tp: 12.0,
        gamma: 3.3,
        sigma_a: 0.07,
        sigma_b: 0.09,
    };
    let options = IrregularOptions {
        seed,
        ..IrregularOptions::default()
    };
    IrregularWave::new(spectrum, speed, G, options)
        .unwrap()
        .components
}

#[test]
fn sea_grid_decay_integral_matches_the_closed_form() {
    // The shared grids of a 200-component sea (and of the 7 wavenumbers from λ = 3 L to 6 m and
    // k = 0) against the exact closed form at random immersions, every station and component.
    for name in ["tanker", "containership", "s175"] {
        let (ws, length) = surface(name);
        for ks in [
            jonswap(0.0, 7)
                .iter()
                .map(|c| c.wavenumber)
                .collect::<Vec<_>>(),
            wavenumbers(length),
        ] {
            let tables = ws.incident_pressure_tables(&ks).unwrap();
            assert_eq!(
                tables.hermite_components(),
                ks.len(),
                "{name}: within budget"
            );
            let bound = tables.error_bound();
            let mut rng = 0x9e37_79b9_7f4a_7c15u64;
            let mut uniform = || {
                rng ^= rng << 13;
                rng ^= rng >> 7;
                rng ^= rng << 17;
                (rng >> 11) as f64 / (1u64 << 53) as f64
            };
            let (mut worst, mut worst_over_bound, mut count) = (0.0f64, 0.0f64, 0usize);
            for station in 0..ws.station_count() + 8 {
                let Some((full, _, _)) = ws.section_properties(station, 1e4) else {
                    continue;
                };
                for (n, &k) in ks.iter().enumerate() {
                    // z* uniform from below the keel (−45 m) to above every deck (+40 m).
                    for _ in 0..40 {
                        let z = -45.0 + 85.0 * uniform();
                        let exact = ws.decay_integral(station, z, k).unwrap();
                        let tab = ws.tabulated_decay_integral(&tables, n, station, z).unwrap();
                        let err = (tab - exact).abs();
                        worst = worst.max(err / full.max(1e-300));
                        // The design bound (the truncated series, module `sea`: ≤ 1e-12 of the
                        // station area) plus rounding: the closed form and the series each round
                        // to a few ulp of E ≤ a_s, i.e. ≲ 1e-15 of the area; 1e-14 covers it.
                        worst_over_bound = worst_over_bound.max(err / (bound + 1e-14 * full));
                        count += 1;
                    }
                }
            }
            println!(
                "{name}, {} components: sea grid E_k vs closed form at {count} points, worst |error| / station area {worst:.2e}, worst error / (bound + rounding) {worst_over_bound:.2e} (bound {bound:.2e} m², {:.1} MB)",
                ks.len(),
                tables.hermite_bytes() as f64 / 1e6
            );
            assert!(bound > 0.0, "{name}: a bound is reported");
            assert!(worst_over_bound <= 1.0, "{name}: {worst_over_bound}");
            // Per station the cells are sized for HERMITE_TOLERANCE (1e-12) of its area; the
            // measured worst is ≈ 0.9e-12 (the bound is met and tight), rounding adds ≲ 1e-15.
            assert!(worst <= HERMITE_TOLERANCE + 1e-14, "{name}: {worst:e}");
        }
    }
}

#[test]
fn sea_grid_fast_path_matches_the_exact_force() {
    // The step loop's evaluation of a 200-component sea (phasors and shared grids) against the
    // closed-form evaluation at poses that also emerge the ends and immerse the deck.
    for name in ["tanker", "containership"] {
        let (ws, lpp) = surface(name);
        let components = jonswap(3.0, 11);
        let poses = (0..200).map(|i| {
            let t = i as f64 * 0.93;
            (t, 6.0 * (0.3 * t).sin(), 0.06 * (0.21 * t).cos())
        });
        let (worst, emerged, deck) = fast_vs_exact(&ws, lpp, &components, poses);
        println!("{name}: sea fast path vs exact force, worst relative error {worst:.2e}; emerged {emerged}, deck {deck}");
        assert!(
            emerged > 0 && deck > 0,
            "{name}: the poses must reach the keel and the deck"
        );
        // Relative to the displacement: per station the tables err by ≤ 1e-12 of its full area
        // for each component, weighted by k_n|ζ_n| ≤ k_n a_n, so the heave force by
        // ≤ 1e-12·Σ k_n a_n·V_full/∇ of ρg∇ and the pitch moment (|x| ≤ L/2) by half that of
        // ρg∇L, the volume not at all; the reordered sums round to ~1e-15 (measured ≈ 2e-15).
        let full_volume = ws
            .restoring_force(-1e3, 0.0, &StillWater, 0.0, PressureVariant::Buoyancy)
            .wetted_volume;
        let sum_ka: f64 = components.iter().map(|c| c.wavenumber * c.amplitude).sum();
        let design = 1.5 * HERMITE_TOLERANCE * sum_ka * full_volume / ws.displaced_volume();
        assert!(
            worst <= design + 1e-14,
            "{name}: {worst:e} (design bound {design:e})"
        );
    }
}
