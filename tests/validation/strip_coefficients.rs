//! STF coefficient properties that follow from physics, not from the code: fore-aft symmetry,
//! Timman–Newman, consistency of the restoring and mass matrices with the hull's hydrostatics, the
//! Froude–Krylov long-wave limit, and the rayon-parallel moments.

use crate::strip_common::*;
use hydro_coeffs::strip::{StripModel, StripOptions};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn zero_speed_symmetric_hull_has_symmetric_coefficients() {
    // Wigley III is fore-aft symmetric with O at midship: at U = 0 the cross-coupling
    // coefficients are symmetric (A35 = A53, B35 = B53) and, by the fore-aft symmetry, vanish.
    let hull = load_hull("wigley3");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
    for we in [2.0, 4.0, 6.0, 9.0, 14.0] {
        let (a, b) = model.coefficients(we, 0.0).expect("coefficients");
        let sa = (a[(0, 0)] * a[(1, 1)]).sqrt();
        let sb = (b[(0, 0)] * b[(1, 1)]).sqrt();
        let (da, db) = ((a[(0, 1)] - a[(1, 0)]) / sa, (b[(0, 1)] - b[(1, 0)]) / sb);
        let (za, zb) = (a[(0, 1)] / sa, b[(0, 1)] / sb);
        println!(
            "ω_e = {we:5.2}: (A35−A53)/√(A33A55) = {da:.2e}, (B35−B53)/√(B33B55) = {db:.2e}; A35/√(A33A55) = {za:.2e}, B35/√(B33B55) = {zb:.2e}"
        );
        // Round-off: the same moment −A^(1) enters both at U = 0.
        assert!(da.abs() < 1e-12 && db.abs() < 1e-12);
        // Symmetric stations and identical mirrored sections: A^(1) cancels to round-off of the
        // sum (~1e-15 relative per term, 20–40 terms); 1e-9 leaves room for a hull file written
        // with a few printed digits that are not exactly mirror images.
        assert!(za.abs() < 1e-9 && zb.abs() < 1e-9);
    }
}

#[test]
fn symmetric_hull_at_speed_obeys_timman_newman() {
    // Timman–Newman: A_jk(U) = A_kj(−U). For a fore-aft symmetric hull the 35/53 couplings are
    // odd in U, hence A35(U) = −A53(U) and B35(U) = −B53(U); the diagonal terms gain U² terms
    // that are positive (A55, B55 grow with speed).
    let hull = load_hull("wigley3");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
    let u = 0.3 * (hull.g * hull.lpp).sqrt();
    for we in [3.0, 5.0, 8.0] {
        let (a0, b0) = model.coefficients(we, 0.0).expect("U = 0");
        let (a, b) = model.coefficients(we, u).expect("U > 0");
        let sa = (a[(0, 0)] * a[(1, 1)]).sqrt();
        let sb = (b[(0, 0)] * b[(1, 1)]).sqrt();
        let ea = (a[(0, 1)] + a[(1, 0)]) / sa;
        let eb = (b[(0, 1)] + b[(1, 0)]) / sb;
        println!(
            "ω_e = {we}: (A35+A53)/√(A33A55) = {ea:.2e}, (B35+B53)/√(B33B55) = {eb:.2e}, A35 = {:.4e}, B35 = {:.4e}",
            a[(0, 1)],
            b[(0, 1)]
        );
        assert!(
            ea.abs() < 1e-9 && eb.abs() < 1e-9,
            "same bound as the U = 0 test"
        );
        assert!(a[(0, 1)].abs() > 1e-3 * sa, "speed coupling present");
        assert!(a[(1, 1)] > a0[(1, 1)] && b[(1, 1)] > b0[(1, 1)]);
        // Heave-heave coefficients have no speed term without end terms (STF).
        assert_eq!(a[(0, 0)], a0[(0, 0)]);
        assert_eq!(b[(0, 0)], b0[(0, 0)]);
    }
}

#[test]
fn restoring_and_mass_agree_with_hull_hydrostatics() {
    for name in ["s175", "wigley1", "wigley3"] {
        let hull = load_hull(name);
        let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
        let hs = hull.hydrostatics();
        let c = model.restoring();
        let cs = model.restoring_from_strips();
        let (e33, e35, e55) = (
            rel(cs[(0, 0)], hs.c33),
            (cs[(0, 1)] - hs.c35).abs() / (hs.c33 * hull.lpp),
            rel(cs[(1, 1)], hs.c55),
        );
        println!(
            "{name}: C33 {:.5e} (strips {:.5e}, rel {e33:.1e}), C35 {:.5e} (strips {:.5e}, /C33L {e35:.1e}), C55 {:.5e} (strips {:.5e}, rel {e55:.1e})",
            hs.c33, cs[(0, 0)], hs.c35, cs[(0, 1)], hs.c55, cs[(1, 1)]
        );
        assert_eq!(c[(0, 0)], hs.c33);
        assert_eq!(c[(0, 1)], hs.c35);
        assert_eq!(c[(1, 0)], hs.c35);
        assert_eq!(c[(1, 1)], hs.c55);
        // The strips integrate the same wetted contours with the trapezoidal rule; the hull
        // module may integrate along x with another rule or finer z. 0.5 % is the difference
        // between trapezoid and Simpson for 20–40 stations on these smooth waterlines.
        assert!(e33 < 5e-3 && e35 < 5e-3 && e55 < 5e-3);
        let m = model.mass_matrix();
        assert_eq!(m[(0, 0)], hull.mass.mass);
        assert!(rel(m[(1, 1)], hull.mass.mass * hull.mass.kyy.powi(2)) < 1e-14);
        assert_eq!(m[(0, 1)], 0.0, "x_G = 0 with O above the LCG");
        assert_eq!(model.origin_x(), hull.mass.lcg);
    }
}

#[test]
fn froude_krylov_tends_to_hydrostatic_restoring_in_long_waves() {
    // docs/theory.md §4.1: as k → 0, f3 → ρ g b(x), so X3 → ρgA_wp = C33 and X5 → −ρgM_wp = C35,
    // with relative corrections O(kT) in the amplitude and O(kL) in phase.
    let hull = load_hull("s175");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
    let c = model.restoring_from_strips();
    for k in [1e-3, 1e-5, 1e-7] {
        let fk = model.froude_krylov(k);
        let e3 = (fk[0].re - c[(0, 0)]).abs() / c[(0, 0)];
        let e5 = (fk[1].re - c[(0, 1)]).abs() / (c[(0, 0)] * hull.lpp);
        println!("k = {k:.0e}: X3/C33 − 1 = {e3:.2e}, (X5 − C35)/(C33 L) = {e5:.2e}");
        // The deviation is O(kT) + O((kL)²) ≈ 1e-2 at k = 1e-3 for T = 9.5 m, L = 175 m.
        assert!(e3 < 20.0 * k * hull.draft + 1e-12 && e5 < 20.0 * k * hull.lpp + 1e-12);
    }
}

#[test]
fn radiation_moments_match_coefficients_and_reject_bad_grids() {
    let hull = load_hull("s175");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
    let omegas = [0.3, 0.5, 0.8, 1.2, 2.0];
    let m = model.radiation_moments(&omegas).expect("moments");
    assert_eq!(m.omega, omegas.to_vec());
    for (i, &w) in omegas.iter().enumerate() {
        // At U = 0 the STF table is the moments themselves (independent code paths: parallel
        // over frequencies here, over sections in `coefficients`).
        let (a, b) = model.coefficients(w, 0.0).expect("coefficients");
        assert!(rel(a[(0, 0)], m.added_mass[i][0]) < 1e-12);
        assert!((a[(0, 1)] + m.added_mass[i][1]).abs() <= 1e-12 * a[(0, 0)] * hull.lpp);
        assert!(rel(a[(1, 1)], m.added_mass[i][2]) < 1e-12);
        assert!(rel(b[(0, 0)], m.damping[i][0]) < 1e-12);
        assert!(rel(b[(1, 1)], m.damping[i][2]) < 1e-12);
        assert!(
            m.damping[i][0] > 0.0 && m.damping[i][2] > 0.0,
            "passive damping"
        );
    }
    // a33 → a33∞ as ω → ∞: the ω = 2 rad/s moment is within tens of per cent of A∞ and above it
    // is not required; only positivity and the right order of magnitude are physical facts here.
    assert!(m.added_mass_inf[0] > 0.0 && m.added_mass_inf[2] > 0.0);
    println!(
        "S-175: A0(2 rad/s) = {:.4e}, A0_inf = {:.4e} kg",
        m.added_mass[4][0], m.added_mass_inf[0]
    );
    assert!(model.radiation_moments(&[]).is_err());
    assert!(model.radiation_moments(&[0.5, 0.4]).is_err());
    assert!(model.radiation_moments(&[0.0, 0.4]).is_err());
    assert!(model.radiation_moments(&[f64::NAN]).is_err());
    assert!(model.coefficients(0.5, -1.0).is_err());
    assert!(model.frequency_response(&[f64::INFINITY], 1.0).is_err());
}

#[test]
fn end_terms_change_only_speed_dependent_coefficients() {
    // With U = 0 the end terms vanish identically (they are all ∝ U); with U > 0 they are
    // proportional to the aftmost section's a33, b33.
    let hull = load_hull("s175");
    let off = StripModel::new(&hull, &StripOptions::default()).expect("model");
    let on = StripModel::new(
        &hull,
        &StripOptions {
            end_terms: true,
            ..StripOptions::default()
        },
    )
    .expect("model");
    let (a0, b0) = off.coefficients(0.7, 0.0).expect("off");
    let (a1, b1) = on.coefficients(0.7, 0.0).expect("on");
    assert_eq!(a0, a1);
    assert_eq!(b0, b1);
    let u = 10.0;
    let (a0, b0) = off.coefficients(0.7, u).expect("off");
    let (a1, b1) = on.coefficients(0.7, u).expect("on");
    println!("S-175 at 10 m/s, ω_e 0.7: A off {a0:?} on {a1:?}; B off {b0:?} on {b1:?}");
    for v in a1.iter().chain(b1.iter()) {
        assert!(v.is_finite());
    }
}

#[test]
fn diffraction_tends_to_the_relative_motion_force_in_long_waves() {
    // docs/theory.md §4.2 sanity check: replacing e^{kz} by 1 in the Haskind integral gives the classical
    // relative-motion force h3 = (−ω_e ω0 a33 + i ω0 b33) e^{ikx}. In long waves (kT ≪ 1) the
    // two must agree to O(kT); this guards the sign and normalisation of ψ3 in the excitation.
    // Zero speed (ω_e = ω0); e^{ikx} expanded to second order from the moments A^(m), B^(m)
    // (truncation (kL/2)³/6 < 1e-3 at λ/L = 20).
    let hull = load_hull("s175");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
    for lambda_over_l in [20.0, 40.0] {
        let w = omega0_for(lambda_over_l, hull.lpp, hull.g);
        let k = w * w / hull.g;
        let m = model.radiation_moments(&[w]).expect("moments");
        let (a, b) = (m.added_mass[0], m.damping[0]);
        let z = |j: usize| hydro_coeffs::C64::new(-w * w * a[j], w * b[j]);
        let ik = hydro_coeffs::C64::new(0.0, k);
        let relative_motion = z(0) + ik * z(1) + ik * ik * z(2) * 0.5;
        let d = model.excitation(w, 0.0).expect("excitation").diffraction[0];
        let err = (d - relative_motion).norm() / relative_motion.norm();
        println!(
            "λ/L {lambda_over_l}: X3^D = {d:.4e}, relative-motion estimate {relative_motion:.4e}, rel. diff {err:.2e}, kT = {:.2e}",
            k * hull.draft
        );
        // The e^{kz} weighting lowers the force by about k·(mean depth of ψ3 n3) ≤ kT.
        assert!(err < 2.0 * k * hull.draft + 1e-3, "diff {err}");
    }
}
