//! Wave terms of the two pressure variants (docs/theory.md §7.2–7.3, V14): the small-amplitude limit, the
//! first-order wave force of Variant B against `long_wave_froude_krylov` (and a fine-quadrature
//! reference), and the second-order long-wave force of a restrained flared hull against Archimedes.

use crate::hydrostatics_support as support;

use std::f64::consts::PI;

use hydro_coeffs::C64;
use support::*;
use timesim::hydrostatics::{PressureVariant, WettedSurface};

const L: f64 = 120.0;
const YK: f64 = 8.0;
const S: f64 = 0.3; // flare dy/dz
const T: f64 = 6.0;
const D: f64 = 14.0;

fn flared() -> (hydro_coeffs::hull::Hull, WettedSurface) {
    let hull = flared_parabolic_hull(L, YK, S, T, D, 41, 9.0);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    (hull, ws)
}

/// Fine composite-Simpson reference of ∫_{-L/2}^{L/2} f(x) dx (4001 points).
fn fine_integral(f: impl Fn(f64) -> C64) -> C64 {
    let n = 4001;
    let h = L / (n - 1) as f64;
    let mut s = C64::new(0.0, 0.0);
    for j in 0..n {
        let x = -0.5 * L + h * j as f64;
        let w = if j == 0 || j == n - 1 {
            1.0
        } else if j % 2 == 1 {
            4.0
        } else {
            2.0
        };
        s += f(x) * w;
    }
    s * (h / 3.0)
}

fn breadth(x: f64) -> f64 {
    2.0 * (1.0 - (2.0 * x / L).powi(2)) * (YK + S * T)
}

#[test]
fn small_amplitude_limit_is_linear_with_order_zeta_error() {
    let (_hull, ws) = flared();
    let c = ws.linear_restoring();
    let lambda = L;
    let k = 2.0 * PI / lambda;
    let omega = 0.6;
    for variant in [
        PressureVariant::Paper,
        PressureVariant::Buoyancy,
        PressureVariant::FroudeKrylov,
    ] {
        let lw = ws.long_wave_froude_krylov(k);
        let fk = ws.incident_froude_krylov(k);
        let mut rels = Vec::new();
        for za in [0.6, 0.06, 0.006, 0.0006] {
            let wave = Regular {
                amplitude: za,
                k,
                omega_e: omega,
            };
            let (mut worst, mut scale) = (0.0f64, 0.0f64);
            for it in 0..32 {
                let t = it as f64 * (2.0 * PI / omega) / 32.0;
                // Motions proportional to ζa (a typical RAO: heave 0.8 ζa, pitch 0.6 kζa, phase-shifted).
                let x3 = 0.8 * za * (omega * t - 0.4).cos();
                let x5 = 0.6 * k * za * (omega * t + 1.1).cos();
                let f = match variant {
                    PressureVariant::FroudeKrylov => {
                        let f_wave = Components(vec![component(za, k, omega, 0.0)]);
                        ws.restoring_force(x3, x5, &f_wave, t, variant)
                    }
                    _ => ws.restoring_force(x3, x5, &wave, t, variant),
                };
                let s0 = ws.static_force();
                let e = C64::from_polar(za, omega * t);
                let (wave3, wave5) = match variant {
                    // Variant P carries no first-order wave force (docs/theory.md §7.2).
                    PressureVariant::Paper => (0.0, 0.0),
                    // Variant B carries the long-wave Froude–Krylov part Re[X_lw ζa e^{iωt}].
                    PressureVariant::Buoyancy => ((lw[0] * e).re, (lw[1] * e).re),
                    // Variant F carries the whole linear Froude–Krylov force (THEORY §7.4).
                    PressureVariant::FroudeKrylov => ((fk[0] * e).re, (fk[1] * e).re),
                };
                let lin3 = -c[(0, 0)] * x3 - c[(0, 1)] * x5 + wave3;
                let lin5 = -c[(1, 0)] * x3 - c[(1, 1)] * x5 + wave5;
                let r3 = (f.heave - s0[0] - lin3) / c[(0, 0)];
                let r5 = (f.pitch - s0[1] - lin5) / c[(1, 1)];
                worst = worst.max(r3.abs().max(r5.abs() * k));
                scale = scale.max((lin3 / c[(0, 0)]).abs().max((lin5 / c[(1, 1)]).abs() * k));
            }
            rels.push(worst / scale);
        }
        println!(
            "{variant}: relative nonlinear remainder for ζa = 0.6, 0.06, 0.006, 0.0006 m: {:?}",
            rels
        );
        // O(ζa): each tenfold reduction of ζa divides the remainder by ~10 (8–12 allowed: the
        // quadratic flare term dominates, with an O(ζa²) cubic admixture at the largest amplitude).
        for w in rels.windows(2) {
            let ratio = w[0] / w[1];
            assert!((8.0..12.5).contains(&ratio), "ratio {ratio}");
        }
        // Acceptance "nonlinear equals linear within 0.5 %" at small amplitude: ζa = 0.006 m here is
        // steepness 1e-4; the remainder must be far below 0.5 %.
        assert!(rels[2] < 5e-3 * 0.1);
    }
}

#[test]
fn buoyancy_first_order_wave_term_equals_long_wave_froude_krylov() {
    let (_hull, ws) = flared();
    for lambda_over_l in [0.5, 1.0, 2.0, 4.0] {
        let k = 2.0 * PI / (lambda_over_l * L);
        let lw = ws.long_wave_froude_krylov(k);
        // Linearised Variant-B wave force by central differences in ζa at x = 0:
        // ζ = Re[ζa e^{ikx} e^{iωt}]: t = 0 gives Re X, ωt = −π/2 gives Im X.
        let za = 1e-3;
        let meas = |t: f64| {
            let p = ws.restoring_force(
                0.0,
                0.0,
                &Regular {
                    amplitude: za,
                    k,
                    omega_e: 1.0,
                },
                t,
                PressureVariant::Buoyancy,
            );
            let m = ws.restoring_force(
                0.0,
                0.0,
                &Regular {
                    amplitude: -za,
                    k,
                    omega_e: 1.0,
                },
                t,
                PressureVariant::Buoyancy,
            );
            [
                (p.heave - m.heave) / (2.0 * za),
                (p.pitch - m.pitch) / (2.0 * za),
            ]
        };
        let (re, im) = (meas(0.0), meas(-0.5 * PI));
        let fd = [C64::new(re[0], im[0]), C64::new(re[1], im[1])];
        // Independent reference: fine quadrature of ρg ∫ b e^{ikx} dx and −ρg ∫ x b e^{ikx} dx with the
        // closed-form breadth b(x).
        let r3 = fine_integral(|x| C64::from_polar(RHO * G * breadth(x), k * x));
        let r5 = fine_integral(|x| -C64::from_polar(RHO * G * x * breadth(x), k * x));
        // Scales that do not vanish where the oscillating integrals nearly cancel: the integrals of
        // the absolute integrands, ρg ∫ b dx and ρg ∫ |x| b dx (fine reference).
        let s3 = fine_integral(|x| C64::new(RHO * G * breadth(x), 0.0)).re;
        let s5 = fine_integral(|x| C64::new(RHO * G * x.abs() * breadth(x), 0.0)).re;
        let e_fd = ((fd[0] - lw[0]).norm() / s3).max((fd[1] - lw[1]).norm() / s5);
        let e_ref = ((lw[0] - r3).norm() / s3).max((lw[1] - r5).norm() / s5);
        println!("λ/L = {lambda_over_l}: X_lw = ({:.5e}, {:.5e}) / ({:.5e}, {:.5e}); FD-vs-lw {e_fd:.1e}, lw-vs-fine-quadrature {e_ref:.1e}", lw[0].re, lw[0].im, lw[1].re, lw[1].im);
        // The B buoyancy is piecewise quadratic in ζ: the central difference is exact (round-off of
        // differencing ~1e8 N forces over 1 mm: 1e-8 relative).
        assert!(e_fd < 1e-6);
        // 41-station Simpson vs 4001-point reference; at λ/L = 0.5, kh = 0.21: (kh)⁴/180 ≈ 1e-5 of
        // the integrand scale, the breadth (quadratic) adds nothing. 1e-4 leaves margin.
        assert!(e_ref < 1e-4);

        // Identity of docs/theory.md §7.3: FK_linear − X_lw (Variant B's reduced excitation) + the linearised
        // B buoyancy wave term = FK_linear. FK_linear of this section in closed form:
        // f3 = ρg e^{ikx} 2 (1 − ξ²)[y_k e^{−kT} + s (1 − e^{−kT})/k].
        let fk_sec = |x: f64| {
            let f = 1.0 - (2.0 * x / L).powi(2);
            2.0 * RHO * G * f * (YK * (-k * T).exp() + S * (1.0 - (-k * T).exp()) / k)
        };
        let fk3 = fine_integral(|x| C64::from_polar(fk_sec(x), k * x));
        let fk5 = fine_integral(|x| -C64::from_polar(x * fk_sec(x), k * x));
        let reduced = ws.excitation_for(PressureVariant::Buoyancy, [fk3, fk5], [fk3, fk5], k);
        let unchanged = ws.excitation_for(PressureVariant::Paper, [fk3, fk5], [fk3, fk5], k);
        assert_eq!(unchanged, [fk3, fk5]);
        let total3 = reduced[0] + fd[0];
        let total5 = reduced[1] + fd[1];
        let e_id = ((total3 - fk3).norm() / s3).max((total5 - fk5).norm() / s5);
        println!("  FK_linear = ({:.5e}, {:.5e}); |FK − X_lw + B_lin − FK| rel {e_id:.1e}; dynamic remainder |FK − X_lw|/|FK| = {:.3}", fk3.re, fk3.im, (fk3 - lw[0]).norm() / fk3.norm().max(1.0));
        assert!(e_id < 1e-6);
    }
    // Long-wave limit k → 0: X_lw → ρg A_wp (the heave FK limit of docs/theory.md §4.1).
    let lw0 = ws.long_wave_froude_krylov(1e-9);
    let c33 = ws.linear_restoring()[(0, 0)];
    assert!((lw0[0].re - c33).abs() < 1e-9 * c33 && lw0[0].im.abs() < 1e-6 * c33);
}

#[test]
fn paper_variant_has_no_first_order_wave_force() {
    let (_hull, ws) = flared();
    let k = 2.0 * PI / L;
    let za = 1e-3;
    let mg = ws.mass() * G;
    let mut worst = 0.0f64;
    for t in [0.0, -0.5 * PI] {
        let p = ws.restoring_force(
            0.0,
            0.0,
            &Regular {
                amplitude: za,
                k,
                omega_e: 1.0,
            },
            t,
            PressureVariant::Paper,
        );
        let m = ws.restoring_force(
            0.0,
            0.0,
            &Regular {
                amplitude: -za,
                k,
                omega_e: 1.0,
            },
            t,
            PressureVariant::Paper,
        );
        worst = worst.max(((p.heave - m.heave) / (2.0 * za)).abs() / ws.linear_restoring()[(0, 0)]);
    }
    println!("Paper variant ∂F3/∂ζa at ζa = 0, relative to C33: {worst:.1e}");
    // Round-off of differencing forces of order mg over 1 mm.
    assert!(worst < 1e-8 * mg / ws.linear_restoring()[(0, 0)] * 1e3);
}

#[test]
fn restrained_flared_hull_in_a_long_wave_shows_the_second_order_signs() {
    let (_hull, ws) = flared();
    let c33 = ws.linear_restoring()[(0, 0)];
    // Uniform elevation = the k → 0 wave, ship restrained at x = 0; the linear FK is then ρg A_wp ζ.
    // Closed form: b' = db_w/dz = 2 s (1 − ξ²), ∫ b' dx = (4/3) s L; Archimedes exact second order
    // = +½ ρg ∫b' dx ζ² = (2/3) ρg s L ζ².
    for zeta in [-2.0, -1.0, -0.5, 0.5, 1.0, 2.0] {
        let s0 = ws.static_force();
        let p = ws.restoring_force(
            0.0,
            0.0,
            &UniformElevation(zeta),
            0.0,
            PressureVariant::Paper,
        );
        let b = ws.restoring_force(
            0.0,
            0.0,
            &UniformElevation(zeta),
            0.0,
            PressureVariant::Buoyancy,
        );
        let second = 2.0 / 3.0 * RHO * G * S * L * zeta * zeta;
        let archimedes = c33 * zeta + second;
        // Total heave force of each variant including the linear FK it is run with:
        let total_p = p.heave - s0[0] + c33 * zeta; // P keeps the full FK (→ ρg A_wp ζ)
        let total_b = b.heave - s0[0]; // B's reduced FK → 0 as k → 0
        let nl_p = total_p - c33 * zeta;
        let nl_b = total_b - c33 * zeta;
        println!("ζ = {zeta:+.1} m: second-order force Paper {nl_p:+.5e} N, Buoyancy {nl_b:+.5e} N, exact +½ρg∫b'dx ζ² = {second:+.5e} N; B total vs Archimedes rel {:.1e}", (total_b - archimedes).abs() / archimedes.abs());
        // Straight flare: a_s is exactly quadratic in ζ and Simpson exact for the quadratic b'(x):
        // round-off (1e-9 of the second-order force, which is ≥ 1e5 N here).
        assert!((nl_b - second).abs() < 1e-6 * second);
        assert!((nl_p + second).abs() < 1e-6 * second);
        assert!(nl_b > 0.0 && nl_p < 0.0);
    }
}

#[test]
fn moving_flared_hull_nonlinear_parts_match_theory_formulas() {
    // docs/theory.md §7.3: with a_s = a0 + b z* + ½ b' z*² (straight flare), P's nonlinear part is
    // ρg b'(z*²/2 − ζ z*) and B's ρg b' z*²/2, z* = ζ − w. Heaving hull in a uniform elevation.
    let (_hull, ws) = flared();
    let c33 = ws.linear_restoring()[(0, 0)];
    let s0 = ws.static_force();
    let bp = 4.0 / 3.0 * S * L; // ∫ b' dx, closed form
    let mut worst: f64 = 0.0;
    for &zeta in &[-1.5, -0.4, 0.0, 0.7, 2.0] {
        for &x3 in &[-1.0, -0.3, 0.5, 1.2] {
            let zs = zeta - x3;
            let p = ws.restoring_force(
                x3,
                0.0,
                &UniformElevation(zeta),
                0.0,
                PressureVariant::Paper,
            );
            let b = ws.restoring_force(
                x3,
                0.0,
                &UniformElevation(zeta),
                0.0,
                PressureVariant::Buoyancy,
            );
            let p_theory = -c33 * x3 + RHO * G * bp * (zs * zs / 2.0 - zeta * zs);
            let b_theory = c33 * zs + RHO * G * bp * zs * zs / 2.0;
            worst = worst.max(((p.heave - s0[0]) - p_theory).abs() / c33);
            worst = worst.max(((b.heave - s0[0]) - b_theory).abs() / c33);
        }
    }
    println!("moving flared hull: max |F − theory| / C33·1m over ζ ∈ [−1.5, 2], x3 ∈ [−1, 1.2] = {worst:.1e}");
    // Exact polynomial identities; Simpson exact for the quadratic b(x), b'(x): round-off.
    assert!(worst < 1e-9);
}
