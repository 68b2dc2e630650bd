//! Wall-sided box hull: the nonlinear hydrostatics must be exactly linear in heave, equal to the
//! linear model in pitch up to the cubic `−ρg x5 ∫q_s` term, insensitive to the wave under the
//! Paper variant, and its wetted volume must equal the displaced volume (docs/theory.md §7.2, V14).
//! References are closed-form box formulas, independent of the code.

use crate::hydrostatics_support as support;

use support::*;
use timesim::hydrostatics::{Pose, PressureVariant, WettedSurface};

const L: f64 = 100.0;
const B: f64 = 20.0;
const T: f64 = 6.0;
const D: f64 = 12.0; // deck above keel: 6 m freeboard
const KG: f64 = 7.0;

fn surface() -> WettedSurface {
    let hull = box_hull(L, B, T, D, 21, KG);
    WettedSurface::new(&hull, hull.mass.lcg).expect("valid box")
}

#[test]
fn box_heave_is_exactly_linear_inside_the_sides() {
    let ws = surface();
    let c33_exact = RHO * G * L * B;
    let c = ws.linear_restoring();
    let c33_err = (c[(0, 0)] - c33_exact).abs() / c33_exact;
    println!(
        "box C33 = {:.6e} N/m, closed form ρgLB = {:.6e}, rel err {:.2e}",
        c[(0, 0)],
        c33_exact,
        c33_err
    );
    // Both rules integrate a constant breadth exactly: only round-off remains.
    assert!(c33_err < 1e-12);
    let mut worst: f64 = 0.0;
    for variant in [PressureVariant::Paper, PressureVariant::Buoyancy] {
        // Draft changes from almost the keel (rise 5.9 m) to almost the deck (sink 5.9 m).
        for i in -59..=59 {
            if i == 0 {
                continue;
            }
            let x3 = 0.1 * i as f64;
            let f = ws.restoring_force(x3, 0.0, &StillWater, 0.0, variant);
            let lin = -c33_exact * x3;
            let rel = (f.heave - lin).abs() / lin.abs();
            worst = worst.max(rel);
            assert_eq!(
                f.emerged_sections + f.deck_immersed_sections + f.non_finite_sections,
                0
            );
            // Wetted volume LB(T − x3), closed form.
            let v_exact = L * B * (T - x3);
            assert!((f.wetted_volume - v_exact).abs() / v_exact < 1e-12);
        }
    }
    println!("box heave: max |F3_nl − F3_lin| / |F3_lin| over −5.9 ≤ x3 ≤ 5.9 m, both variants = {worst:.2e}");
    // Acceptance asks 0.5%; the box is exactly linear, so only round-off (relative to mg ≈ 1e8 N
    // subtracted from buoyancy, at |x3| ≥ 0.1 m) can remain: 1e-10 leaves a wide margin above it.
    assert!(worst < 1e-10);
}

#[test]
fn box_pitch_equals_linear_up_to_the_cubic_term() {
    let ws = surface();
    let c = ws.linear_restoring();
    // C55 = ρg B L³/12 + ρg ∫q_s dx − m g z_G, ∫q_s dx = −L B T²/2, z_G = KG − T (closed form).
    let mg = RHO * L * B * T * G;
    let c55_exact = RHO * G * B * L.powi(3) / 12.0 - RHO * G * L * B * T * T / 2.0 - mg * (KG - T);
    let c55_err = (c[(1, 1)] - c55_exact).abs() / c55_exact;
    println!(
        "box C55 = {:.8e} N·m/rad, closed form {:.8e}, rel err {:.2e}; C35 = {:.3e}",
        c[(1, 1)],
        c55_exact,
        c55_err,
        c[(0, 1)]
    );
    // Simpson on the 21 even stations is exact for ∫x² dx: round-off only.
    assert!(c55_err < 1e-12);
    assert!(c[(0, 1)].abs() < 1e-6 * c[(0, 0)] * L);
    let mut worst_cubic: f64 = 0.0;
    let mut worst_rel_at_01: f64 = 0.0;
    for i in -20..=20 {
        if i == 0 {
            continue;
        }
        // |x5| ≤ 0.1 rad keeps the ends (x = ±50 m, 5 m travel) inside the sides (6 m each way).
        let x5 = 0.005 * i as f64;
        for variant in [PressureVariant::Paper, PressureVariant::Buoyancy] {
            let f = ws.restoring_force(0.0, x5, &StillWater, 0.0, variant);
            assert_eq!(f.emerged_sections + f.deck_immersed_sections, 0);
            let lin = -c55_exact * x5;
            // Cubic term: −ρg x5 ∫ B z*²/2 dx with z* = x x5 → −ρg B x5³ L³/24 (closed form).
            let cubic = -RHO * G * B * x5.powi(3) * L.powi(3) / 24.0;
            let cubic_err = (f.pitch - lin - cubic).abs() / lin.abs();
            worst_cubic = worst_cubic.max(cubic_err);
            if x5.abs() <= 0.09 + 1e-12 {
                worst_rel_at_01 = worst_rel_at_01.max((f.pitch - lin).abs() / lin.abs());
            }
            // The heave force of a pitched box: ∫x dx = 0, so exactly zero.
            assert!(f.heave.abs() < 1e-9 * mg);
        }
    }
    println!("box pitch: max |F5_nl − F5_lin| / |F5_lin| for |x5| ≤ 0.09 rad = {worst_rel_at_01:.3e} (the cubic term); after removing the closed-form cubic: {worst_cubic:.2e}");
    // After the cubic only round-off is left (1e-10 relative to the linear moment at x5 ≥ 0.005).
    assert!(worst_cubic < 1e-10);
    // V14: in practice < 0.5 %. The cubic is x5²/2 · ρgBL³/12 / C55 ≈ 0.515 x5², i.e. 0.42 % at
    // 0.09 rad (5.2°, far beyond the pitch amplitudes of the runs); at 0.1 rad it reaches 0.515 %.
    assert!(worst_rel_at_01 < 0.005);
}

#[test]
fn box_paper_variant_ignores_the_wave_and_buoyancy_variant_adds_archimedes() {
    let ws = surface();
    let c = ws.linear_restoring();
    let mut worst_p3: f64 = 0.0;
    let mut worst_p5: f64 = 0.0;
    let mut worst_b3: f64 = 0.0;
    let k = 2.0 * std::f64::consts::PI / 80.0;
    let wave = Regular {
        amplitude: 2.5,
        k,
        omega_e: 0.7,
    };
    for it in 0..24 {
        let t = it as f64 * 0.4;
        // Motions that with the 2.5 m wave stay inside the sides: |z*| ≤ 2.5 + 1 + 50·0.04 = 5.5 m < 6 m.
        let x3 = 1.0 * (0.7 * t + 0.3).cos();
        let x5 = 0.04 * (0.7 * t - 0.9).cos();
        let p = ws.restoring_force(x3, x5, &wave, t, PressureVariant::Paper);
        let b = ws.restoring_force(x3, x5, &wave, t, PressureVariant::Buoyancy);
        assert_eq!(p.emerged_sections + p.deck_immersed_sections, 0);
        let lin3 = -c[(0, 0)] * x3 - c[(0, 1)] * x5;
        let lin5 = -c[(1, 0)] * x3 - c[(1, 1)] * x5;
        let scale3 = c[(0, 0)] * 1.0;
        worst_p3 = worst_p3.max((p.heave - lin3).abs() / scale3);
        // Pitch: the remaining term is the cubic −ρg x5 ∫ B z*²/2 dx, z* = ζ − w; reference by a
        // 2001-point Simpson sum of the closed-form integrand.
        let n = 2001;
        let mut cubic = 0.0;
        for j in 0..n {
            let x = -0.5 * L + L * j as f64 / (n - 1) as f64;
            let zs = wave.amplitude * (k * x + 0.7 * t).cos() - (x3 - x * x5);
            let wj = if j == 0 || j == n - 1 {
                1.0
            } else if j % 2 == 1 {
                4.0
            } else {
                2.0
            };
            cubic += wj * zs * zs;
        }
        cubic *= L / (n - 1) as f64 / 3.0;
        let cubic = -RHO * G * x5 * B * cubic / 2.0;
        worst_p5 = worst_p5.max((p.pitch - lin5 - cubic).abs() / (c[(1, 1)] * 0.04));
        // Buoyancy variant: + ρg B ∫ζ dx, ∫cos(kx + ωt) dx = 2 sin(kL/2) cos(ωt)/k (closed form).
        let archimedes =
            RHO * G * B * wave.amplitude * 2.0 * (0.5 * k * L).sin() * (0.7 * t).cos() / k;
        worst_b3 = worst_b3.max((b.heave - lin3 - archimedes).abs() / scale3);
        assert!((b.wetted_volume - p.wetted_volume).abs() < 1e-9 * p.wetted_volume);
    }
    println!("box in a 2.5 m, λ = 80 m wave: Paper |F3 − (−C x)|/C33·1m = {worst_p3:.2e}; Paper pitch after the cubic term /(C55·0.04) = {worst_p5:.2e}; Buoyancy heave − Archimedes /C33·1m = {worst_b3:.2e}");
    // Paper heave: exact (round-off). Pitch and Buoyancy compare the 21-station Simpson sum with a
    // 2001-point reference of a wave with kh = 0.39: Simpson's error (kh)⁴/180 ≈ 1.3e-4 of the wave
    // terms bounds what may remain; 1e-3 leaves margin.
    assert!(worst_p3 < 1e-10);
    assert!(worst_p5 < 1e-3);
    assert!(worst_b3 < 1e-3);
}

#[test]
fn box_still_water_volume_and_clipping_events() {
    let ws = surface();
    let v_exact = L * B * T;
    let f0 = ws.restoring_force(0.0, 0.0, &StillWater, 0.0, PressureVariant::Paper);
    let v_err = (f0.wetted_volume - v_exact).abs() / v_exact;
    println!("box still water: wetted volume {:.6} m³ vs LBT {:.6} m³ (rel err {v_err:.2e}); static F = ({:.3e} N, {:.3e} N·m)", f0.wetted_volume, v_exact, f0.heave, f0.pitch);
    assert!(v_err < 1e-3, "acceptance: 0.1 %");
    assert!(v_err < 1e-12, "exact for a box: round-off only");
    // V15: floats at the design draft (mass = ρLBT, LCG midship): zero to round-off (1e-12 of mg).
    let mg = RHO * G * v_exact;
    assert!(f0.heave.abs() < 1e-12 * mg && f0.pitch.abs() < 1e-12 * mg * L);

    // Lifted clear of the water: every section emerged, only the weight remains.
    let up = ws.restoring_force(T + 1.0, 0.0, &StillWater, 0.0, PressureVariant::Paper);
    println!(
        "lifted 1 m clear: F3 = {:.4e} N (−mg = {:.4e}), emerged = {}",
        up.heave, -mg, up.emerged_sections
    );
    assert_eq!(up.emerged_sections, 21);
    assert_eq!(up.wetted_volume, 0.0);
    assert!((up.heave + mg).abs() < 1e-12 * mg);

    // Sunk 2 m below the deck (x3 = −8 m): clamped at the deck, 21 deck events.
    let p = ws.restoring_force(
        -(D - T) - 2.0,
        0.0,
        &StillWater,
        0.0,
        PressureVariant::Paper,
    );
    let b = ws.restoring_force(
        -(D - T) - 2.0,
        0.0,
        &StillWater,
        0.0,
        PressureVariant::Buoyancy,
    );
    assert_eq!(p.deck_immersed_sections, 21);
    assert!((p.wetted_volume - L * B * D).abs() < 1e-9 * L * B * D);
    // Paper: pressure on the hull only (bottom 14 m deep): ρg L B 14 − mg; Buoyancy saturates at ρg L B D − mg.
    let p_exact = RHO * G * L * B * (T + 8.0) - mg;
    let b_exact = RHO * G * L * B * D - mg;
    println!("sunk to 2 m over the deck: Paper F3 = {:.6e} (hull-only pressure {:.6e}), Buoyancy F3 = {:.6e} (saturated {:.6e}), deck events {}", p.heave, p_exact, b.heave, b_exact, p.deck_immersed_sections);
    assert!((p.heave - p_exact).abs() < 1e-9 * mg);
    assert!((b.heave - b_exact).abs() < 1e-9 * mg);

    // Half the ship out of the water by pitch (bow up by 0.2 rad: the bow rises 10 m).
    let f = ws.restoring_force(0.0, -0.2, &StillWater, 0.0, PressureVariant::Paper);
    println!(
        "pitched −0.2 rad: emerged {}, deck {}",
        f.emerged_sections, f.deck_immersed_sections
    );
    assert!(f.emerged_sections > 0 && f.deck_immersed_sections > 0);
    assert!(f.heave.is_finite() && f.pitch.is_finite());
}

#[test]
fn non_finite_input_is_counted_and_reported_never_nan() {
    let ws = surface();
    let f = ws.restoring_force(0.0, 0.0, &NanWave, 0.0, PressureVariant::Paper);
    assert!(f.heave.is_finite() && f.pitch.is_finite() && f.wetted_volume.is_finite());
    assert_eq!(f.non_finite_sections, 21);
    let f = ws.restoring_force(f64::NAN, 0.0, &StillWater, 0.0, PressureVariant::Buoyancy);
    assert!(f.heave.is_finite() && f.pitch.is_finite());
    assert_eq!(f.non_finite_sections, 21);
    let err = ws
        .try_restoring_force(
            Pose::new(0.0, f64::NAN, &StillWater, 3.0),
            PressureVariant::Paper,
        )
        .unwrap_err();
    println!("non-finite pitch → {err}");
    assert!(err.to_string().contains("pitch = NaN"));
    assert!(ws
        .try_restoring_force(
            Pose::new(0.1, 0.01, &StillWater, 3.0),
            PressureVariant::Paper
        )
        .is_ok());
}
