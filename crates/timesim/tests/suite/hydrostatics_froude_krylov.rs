//! Variant F, the incident pressure over the instantaneous wetted surface (docs/theory.md §7.4), at the
//! force level. References independent of the code's closed-form `T_k` tables:
//! * the box section's closed form `f = ρg b [T − w + ζ e^{−k(T + z*)}]` (restrained and moving);
//! * direct Gauss–Legendre quadrature of the Wheeler-stretched pressure `p = ρg[Σ ζ_n e^{k_n(z − z*)} − z_e]`
//!   along each section polygon (`f = 2∫p dy` around the wetted contour, deck included when wet), for
//!   flat-bottomed, flared, V and tumblehome sections, crest, trough, emergence and wet deck, two
//!   wave components;
//! * the linear Froude–Krylov force of docs/theory.md §4.1 (closed form for the flared parabolic hull).

use crate::hydrostatics_support as support;

use std::f64::consts::PI;

use hydro_coeffs::hull::{Hull, Station};
use hydro_coeffs::C64;
use support::*;
use timesim::hydrostatics::{Lookup, Pose, PressureVariant, WettedSurface};

/// 16-point Gauss–Legendre nodes and weights on [0, 1] (from the [−1, 1] rule).
fn gauss16() -> Vec<(f64, f64)> {
    // Golub–Welsch would do; Newton on P_16 is short and exact to round-off.
    let n = 16;
    let mut out = Vec::new();
    for i in 1..=n {
        let mut x = (PI * (i as f64 - 0.25) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let (mut p0, mut p1) = (1.0, x);
        for k in 2..=n {
            let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
            p0 = p1;
            p1 = p2;
        }
        let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((0.5 * (x + 1.0), 0.5 * w));
    }
    out
}

/// Upward force per unit length / (ρg) on one section by direct quadrature of the Wheeler
/// pressure along its polygon `points` (`[y, z above keel]`, keel → deck), the section displaced
/// up by `w`, in the components `zetas` = (ζ_n at this x, k_n); body z from the still waterline
/// is `z_keel_frame − draft`.
fn direct_force(points: &[[f64; 2]], draft: f64, w: f64, zetas: &[(f64, f64)]) -> f64 {
    let zeta: f64 = zetas.iter().map(|z| z.0).sum();
    let z_star = zeta - w;
    // p/ρg at body height z (earth height z + w), valid for z ≤ z*.
    let p = |z: f64| -> f64 {
        zetas
            .iter()
            .map(|&(zn, k)| zn * (k * (z - z_star)).exp())
            .sum::<f64>()
            - (z + w)
    };
    let gl = gauss16();
    let mut f = 0.0;
    let pts: Vec<[f64; 2]> = points.iter().map(|q| [q[0], q[1] - draft]).collect();
    for s in pts.windows(2) {
        let ([ya, za], [yb, zb]) = (s[0], s[1]);
        if za >= z_star {
            break;
        }
        // Clip the segment at the water line z*.
        let (yb, zb) = if zb > z_star {
            let u = (z_star - za) / (zb - za);
            (ya + u * (yb - ya), z_star)
        } else {
            (yb, zb)
        };
        // 2 ∫ p dy along the segment (normal into the fluid: n3 ds = −dy on the half contour).
        let mut sum = 0.0;
        for &(u, wt) in &gl {
            sum += wt * p(za + u * (zb - za));
        }
        f += 2.0 * (yb - ya) * sum;
    }
    // Wet deck: the deck from the deck edge to the centreline carries the pressure there.
    let top = pts[pts.len() - 1];
    if z_star > top[1] {
        f += 2.0 * p(top[1]) * (0.0 - top[0]);
    }
    f
}

/// A hull of `n` identical sections `points` over length `lpp` (mass = ρ × its volume at `draft`).
fn prismatic(name: &str, lpp: f64, draft: f64, points: Vec<[f64; 2]>, n: usize) -> Hull {
    let stations: Vec<Station> = even_stations(lpp, n)
        .into_iter()
        .map(|x| Station {
            x,
            points: points.clone(),
        })
        .collect();
    let hull = test_hull(name, lpp, draft, 1.0, draft, stations);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let mut parts = hull.into_parts();
    parts.mass.mass = RHO * ws.displaced_volume();
    Hull::new(parts, name).unwrap()
}

#[test]
fn box_in_a_regular_wave_matches_the_closed_form_force() {
    // Box L 100, B 20, T 6, deck at 12 m (6 m freeboard); ζa = 2 m, three wavelengths; restrained
    // (w = 0) and with prescribed heave and pitch that keep z* inside (−T, freeboard).
    let (l, b, t_draft, depth) = (100.0, 20.0, 6.0, 12.0);
    let hull = box_hull(l, b, t_draft, depth, 21, 7.0);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let (x_g, z_g) = ws.centre_of_gravity();
    let mg = ws.mass() * G;
    let mut worst: f64 = 0.0;
    for lambda in [40.0, 100.0, 300.0] {
        let k = 2.0 * PI / lambda;
        let omega = (G * k).sqrt();
        let wave = Components(vec![component(2.0, k, omega, 0.0)]);
        let tables = ws.incident_pressure_tables(&[k]).unwrap();
        for (x3, x5) in [(0.0, 0.0), (1.3, 0.0), (-0.8, 0.02), (0.5, -0.03)] {
            for it in 0..12 {
                let t = it as f64 * 2.0 * PI / omega / 12.0;
                let f = ws.restoring_force_at(
                    Pose::new(x3, x5, &wave, t),
                    PressureVariant::FroudeKrylov,
                    Lookup::Tables(&tables),
                );
                let g = ws.restoring_force(x3, x5, &wave, t, PressureVariant::FroudeKrylov);
                assert_eq!(f.emerged_sections + f.deck_immersed_sections, 0);
                // Closed form per section with the code's longitudinal weights.
                let (mut s3, mut s5, mut sq, mut scale) = (0.0, 0.0, 0.0, 0.0);
                for (x, wgt) in ws.stations() {
                    let zeta = 2.0 * (k * x + omega * t).cos();
                    let w = x3 - x * x5;
                    let z_star = zeta - w;
                    let fs = b * (t_draft - w + zeta * (-k * (t_draft + z_star)).exp());
                    s3 += wgt * fs;
                    s5 += wgt * x * fs;
                    // q_s of the box: ∫_{−T}^{z*} b z dz.
                    sq += wgt * 0.5 * b * (z_star * z_star - t_draft * t_draft);
                    scale += wgt * fs.abs();
                }
                let f3 = RHO * G * s3 - mg;
                let f5 = -RHO * G * s5 - RHO * G * x5 * sq + mg * (x_g + z_g * x5);
                let e3 = (f.heave - f3).abs() / (RHO * G * scale);
                let e5 = (f.pitch - f5).abs() / (RHO * G * scale * 0.5 * l);
                let e_tab = (f.heave - g.heave).abs().max((f.pitch - g.pitch).abs() / l)
                    / (RHO * G * scale);
                worst = worst.max(e3).max(e5).max(e_tab);
            }
        }
    }
    println!(
        "box, Variant F vs closed form b[T − w + ζ e^(−k(T+z*))]: worst relative error {worst:.2e}"
    );
    // Acceptance 1e-9; both are exact formulas, only round-off (~1e-15 per term) remains.
    assert!(worst < 1e-9);
}

#[test]
fn sections_match_direct_quadrature_of_the_wheeler_pressure() {
    let draft = 6.0;
    let sections: [(&str, Vec<[f64; 2]>); 4] = [
        (
            "flat bottom, wall sides",
            vec![[0.0, 0.0], [8.0, 0.0], [8.0, 12.0]],
        ),
        (
            "flared",
            vec![
                [0.0, 0.0],
                [5.0, 0.0],
                [7.0, 4.0],
                [8.0, 6.0],
                [11.0, 10.0],
                [12.5, 12.0],
            ],
        ),
        ("V, no flat", vec![[0.0, 0.0], [6.0, 7.0], [7.5, 12.0]]),
        (
            "tumblehome",
            vec![[0.0, 0.0], [5.0, 0.0], [8.0, 4.0], [7.5, 8.0], [6.0, 12.0]],
        ),
    ];
    // Two components (a short and a long one), as in an irregular sea.
    let (k1, k2) = (2.0 * PI / 45.0, 2.0 * PI / 160.0);
    let wave = Components(vec![
        component(2.5, k1, 1.1, 0.3),
        component(3.0, k2, 0.7, -1.2),
    ]);
    let tables_ok = (k1, k2);
    let (mut emerged, mut deck, mut worst): (u32, u32, f64) = (0, 0, 0.0);
    for (label, points) in sections {
        let hull = prismatic(label, 100.0, draft, points.clone(), 11);
        let ws = WettedSurface::new(&hull, 0.0).unwrap();
        let tables = ws
            .incident_pressure_tables(&[tables_ok.0, tables_ok.1])
            .unwrap();
        let mg = ws.mass() * G;
        let mut worst_here: f64 = 0.0;
        // Heave/pitch states: level, deep (stern deck under water), high (bow out), crest/trough times.
        for (x3, x5) in [
            (0.0, 0.0),
            (-2.0, -0.09),
            (3.0, 0.12),
            (-4.5, 0.02),
            (6.5, -0.01),
        ] {
            for it in 0..8 {
                let t = it as f64 * 1.3;
                let f = ws.restoring_force_at(
                    Pose::new(x3, x5, &wave, t),
                    PressureVariant::FroudeKrylov,
                    Lookup::Tables(&tables),
                );
                emerged += f.emerged_sections;
                deck += f.deck_immersed_sections;
                let (mut s3, mut s5, mut scale) = (0.0, 0.0, 0.0);
                for (x, wgt) in ws.stations() {
                    let zetas: Vec<(f64, f64)> = wave
                        .0
                        .iter()
                        .map(|c| {
                            (
                                c.amplitude * (c.wavenumber * x + c.omega_e * t + c.phase).cos(),
                                c.wavenumber,
                            )
                        })
                        .collect();
                    let fs = direct_force(&points, draft, x3 - x * x5, &zetas);
                    s3 += wgt * fs;
                    s5 += wgt * x * fs;
                    scale += wgt * fs.abs().max(1.0);
                }
                // The pitch moment's −ρg x5 ∫q_s term is common to all variants (tested elsewhere):
                // compare F5 without it against −ρg ∫ x f dx.
                let sq: f64 = ws
                    .stations()
                    .enumerate()
                    .map(|(i, (x, wgt))| {
                        let zeta = wave
                            .0
                            .iter()
                            .map(|c| {
                                c.amplitude * (c.wavenumber * x + c.omega_e * t + c.phase).cos()
                            })
                            .sum::<f64>();
                        wgt * ws.section_properties(i, zeta - (x3 - x * x5)).unwrap().1
                    })
                    .sum();
                let (x_g, z_g) = ws.centre_of_gravity();
                let e3 = (f.heave + mg - RHO * G * s3).abs() / (RHO * G * scale);
                let m5 = f.pitch + RHO * G * x5 * sq - mg * (x_g + z_g * x5);
                let e5 = (m5 + RHO * G * s5).abs() / (RHO * G * scale * 50.0);
                worst_here = worst_here.max(e3).max(e5);
            }
        }
        println!("{label}: Variant F tables vs direct quadrature of the Wheeler pressure, worst {worst_here:.2e}");
        worst = worst.max(worst_here);
    }
    println!("emerged section-evaluations {emerged}, deck-immersed {deck}");
    // The states must exercise emergence and the wet deck.
    assert!(emerged > 0 && deck > 0);
    // Acceptance (docs/theory.md §7.4) 1e-9: 16-point Gauss on exp × linear is exact to round-off.
    assert!(worst < 1e-9, "worst {worst:.2e}");
}

#[test]
fn an_emerged_section_carries_zero_force() {
    // Box lifted clear of every crest (keel 1 m above the highest crest): only the weight remains,
    // in all three variants; with one end emerged, that end's sections contribute exactly nothing.
    let hull = box_hull(100.0, 20.0, 6.0, 12.0, 21, 7.0);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let k = 2.0 * PI / 80.0;
    let wave = Components(vec![component(2.0, k, (G * k).sqrt(), 0.0)]);
    let mg = ws.mass() * G;
    let (x_g, _) = ws.centre_of_gravity();
    for v in [
        PressureVariant::FroudeKrylov,
        PressureVariant::Buoyancy,
        PressureVariant::Paper,
    ] {
        let f = ws.restoring_force(6.0 + 2.0 + 1.0, 0.0, &wave, 0.7, v);
        println!(
            "{v}: lifted box F3 + mg = {:.3e} N, wetted volume {}",
            f.heave + mg,
            f.wetted_volume
        );
        assert_eq!(f.heave, -mg);
        assert_eq!(f.pitch, mg * x_g);
        assert_eq!(f.wetted_volume, 0.0);
        assert_eq!(f.emerged_sections, 21);
    }
    // Bow up by 15 m at the stem (x5 = −0.3, stern down 15 m): sections with x ≥ 30 m are out of the
    // water whatever the wave; their decay integral and area vanish.
    let (x3, x5) = (0.0, -0.3);
    let mut out = 0;
    for (i, (x, _)) in ws.stations().enumerate() {
        let z_star = 2.0 * (k * x).cos() - (x3 - x * x5);
        if x >= 30.0 {
            assert!(z_star <= -6.0);
            assert_eq!(ws.decay_integral(i, z_star, k), Some(0.0));
            assert_eq!(ws.section_properties(i, z_star), Some((0.0, 0.0, 0.0)));
            out += 1;
        }
    }
    let f = ws.restoring_force(x3, x5, &wave, 0.0, PressureVariant::FroudeKrylov);
    assert!(f.emerged_sections as usize >= out && out > 0);
}

#[test]
fn linear_limit_is_the_linear_froude_krylov_force() {
    // Flared parabolic hull: FK of docs/theory.md §4.1 in closed form,
    // f3 = ρg 2(1 − ξ²)[y_k e^{−kT} + s (1 − e^{−kT})/k] e^{ikx}, integrated finely along x; and the
    // tables' version Σ w ρg (b − k E_k(0)) e^{ikx}.
    let (l, yk, s, t_draft, depth) = (120.0, 6.0, 0.4, 7.0, 14.0);
    let hull = flared_parabolic_hull(l, yk, s, t_draft, depth, 41, 8.0);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    for lambda_over_l in [0.5, 1.0, 2.5, 20.0] {
        let k = 2.0 * PI / (lambda_over_l * l);
        let sec = |x: f64| {
            let f = (1.0 - (2.0 * x / l).powi(2)).max(0.0);
            2.0 * RHO * G * f * (yk * (-k * t_draft).exp() + s * (1.0 - (-k * t_draft).exp()) / k)
        };
        let n = 4000;
        let h = l / n as f64;
        let (mut r3, mut r5, mut scale) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0), 0.0);
        for i in 0..=n {
            let x = -0.5 * l + i as f64 * h;
            // Composite Simpson: 1, 4, 2, 4, …, 4, 1 times h/3.
            let c = if i == 0 || i == n {
                1.0
            } else {
                [2.0, 4.0][i % 2]
            };
            let wgt = c * h / 3.0;
            r3 += C64::from_polar(sec(x), k * x) * wgt;
            r5 -= C64::from_polar(x * sec(x), k * x) * wgt;
            scale += sec(x) * wgt;
        }
        let fk = ws.incident_froude_krylov(k);
        let e = ((fk[0] - r3).norm() / scale).max((fk[1] - r5).norm() / (scale * 0.5 * l));
        println!("λ/L {lambda_over_l}: F's linear FK vs closed form, relative {e:.2e}");
        worst = worst.max(e);
    }
    // 41-station Simpson against the fine reference, as the B test: (kh)⁴/180 ≈ 1e-5 at λ/L 0.5.
    assert!(worst < 1e-4);
}
