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
        // With several components the closed form serves (no cells).
        assert_eq!(
            ws.incident_pressure_tables(&ks)
                .unwrap()
                .hermite_components(),
            0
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
            let wave = Components(components.to_vec());
            let tables = ws.incident_pressure_tables(&[k]).unwrap();
            let phases = ws.station_phases(&components);
            for i in 0..400 {
                let t = i as f64 * 0.37;
                let (x3, x5) = (5.0 * (0.3 * t).sin(), 0.05 * (0.21 * t).cos());
                let rotor = [C64::from_polar(1.0, omega_e * t)];
                let phase = WavePhase {
                    components: &components,
                    rotors: &rotor,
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
