//! The nonlinear hydrostatics linearise to the linear restoring matrix C (docs/theory.md §3, §7.2, V15):
//! a finite-difference Jacobian of `restoring_force` at x = 0, ζ = 0 against `linear_restoring()`,
//! `linear_restoring()` against closed-form C of hulls built in code, and the static equilibrium.

use crate::hydrostatics_support as support;

use hydro_coeffs::hull::{Hull, HullError, HullParts, StationProblem};
use nalgebra::Matrix2;
use support::*;
use timesim::hydrostatics::{
    quadrature_weights, HydrostaticsError, LongitudinalRule, PressureVariant, WettedSurface,
};

/// Central-difference Jacobian −∂F/∂x at x = 0 in still water.
fn fd_stiffness(ws: &WettedSurface, variant: PressureVariant, d3: f64, d5: f64) -> Matrix2<f64> {
    let f = |x3: f64, x5: f64| {
        let r = ws.restoring_force(x3, x5, &StillWater, 0.0, variant);
        [r.heave, r.pitch]
    };
    let (p3, m3) = (f(d3, 0.0), f(-d3, 0.0));
    let (p5, m5) = (f(0.0, d5), f(0.0, -d5));
    Matrix2::new(
        -(p3[0] - m3[0]) / (2.0 * d3),
        -(p5[0] - m5[0]) / (2.0 * d5),
        -(p3[1] - m3[1]) / (2.0 * d3),
        -(p5[1] - m5[1]) / (2.0 * d5),
    )
}

fn rel_err(a: &Matrix2<f64>, b: &Matrix2<f64>) -> [f64; 4] {
    // Off-diagonals measured against √(C33 C55) (they can be zero).
    let scale_off = (b[(0, 0)] * b[(1, 1)]).abs().sqrt();
    [
        (a[(0, 0)] - b[(0, 0)]).abs() / b[(0, 0)].abs(),
        (a[(0, 1)] - b[(0, 1)]).abs() / scale_off,
        (a[(1, 0)] - b[(1, 0)]).abs() / scale_off,
        (a[(1, 1)] - b[(1, 1)]).abs() / b[(1, 1)].abs(),
    ]
}

#[test]
fn finite_difference_jacobian_equals_linear_restoring() {
    // Flared Wigley (polygon offsets with vertices between the FD points) with O shifted 3 m
    // forward of midship so that C35 ≠ 0.
    let hull = wigley_flared(100.0, 10.0, 6.25, 12.0, 0.8, 31, 24, 12);
    for origin_x in [0.0, 3.0] {
        let ws = WettedSurface::new(&hull, origin_x).unwrap();
        let c = ws.linear_restoring();
        for variant in [PressureVariant::Paper, PressureVariant::Buoyancy] {
            // Steps 1 mm and 1e-5 rad (0.5 mm at the ends): a_s is piecewise quadratic in z*, so the
            // central difference is exact except in cells where an offset vertex lies within ±1 mm
            // of the waterline (the waterline itself is a vertex here: b_w is continuous there, the
            // kink in db_w/dz gives an O(δ) error ≈ 1e-4 relative at most).
            let k = fd_stiffness(&ws, variant, 1e-3, 1e-5);
            let e = rel_err(&k, &c);
            println!(
                "origin {origin_x} m, {variant}: C = [{:.6e} {:.6e}; {:.6e} {:.6e}], FD rel err [33 {:.1e}, 35 {:.1e}, 53 {:.1e}, 55 {:.1e}]",
                c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)], e[0], e[1], e[2], e[3]
            );
            assert!(e.iter().all(|&v| v < 2e-4), "{e:?}");
        }
        // The matrix is symmetric by construction of the theory (C35 = C53).
        assert!((c[(0, 1)] - c[(1, 0)]).abs() <= 1e-12 * c[(0, 1)].abs().max(1.0));
    }
}

#[test]
fn linear_restoring_matches_closed_form_for_flared_parabolic_hull() {
    let (l, yk, s, t, d, kg) = (120.0, 8.0, 0.3, 6.0, 14.0, 9.0);
    let hull = flared_parabolic_hull(l, yk, s, t, d, 41, kg);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let c = ws.linear_restoring();
    // Closed forms of y = (1 − ξ²)(y_k + s z): b0 = 2(y_k + sT), A_wp = (2/3) L b0, I_wp = b0 L³/30,
    // ∫q_s dx = (2/3) L Q0 with Q0 = −y_k T² − s T³/3, m = ρ (2/3) L A0.
    let b0 = 2.0 * (yk + s * t);
    let q0 = -yk * t * t - s * t.powi(3) / 3.0;
    let mg = hull.mass.mass * G;
    let c33 = RHO * G * 2.0 / 3.0 * l * b0;
    let c55 = RHO * G * b0 * l.powi(3) / 30.0 + RHO * G * 2.0 / 3.0 * l * q0 - mg * (kg - t);
    let e33 = (c[(0, 0)] - c33).abs() / c33;
    let e55 = (c[(1, 1)] - c55).abs() / c55;
    println!("flared parabolic hull: C33 {:.8e} vs {:.8e} (rel {e33:.1e}); C55 {:.8e} vs {:.8e} (rel {e55:.1e}); C35 {:.2e}", c[(0, 0)], c33, c[(1, 1)], c55, c[(0, 1)]);
    // Simpson is exact for the quadratic b(x): round-off. I_wp's integrand is quartic: Simpson's
    // error 16 (h/L)⁴ = 6e-6 at h = L/40, so 2e-5.
    assert!(e33 < 1e-12);
    assert!(e55 < 2e-5);
    assert!(c[(0, 1)].abs() < 1e-9 * (c33 * c55).sqrt());
    // FD Jacobian as well (vertices only at keel and deck: central differences are exact here).
    let k = fd_stiffness(&ws, PressureVariant::Paper, 1e-2, 1e-4);
    let e = rel_err(&k, &c);
    println!("  FD Jacobian rel err {e:?}");
    assert!(e.iter().all(|&v| v < 1e-7));
}

#[test]
fn static_equilibrium_at_rest() {
    // V15: with m = ρ∇ and LCG = LCB the still-water force vanishes. ∇ and LCB here are closed forms
    // (flared parabolic hull: ∇ = (2/3) L A0, LCB = 0 by symmetry; box: LBT).
    let hull = flared_parabolic_hull(120.0, 8.0, 0.3, 6.0, 14.0, 41, 9.0);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let f = ws.restoring_force(0.0, 0.0, &StillWater, 0.0, PressureVariant::Paper);
    let s = ws.static_force();
    let mg = hull.mass.mass * G;
    println!("flared parabolic hull at rest: F3 = {:.3e} N ({:.1e} mg), F5 = {:.3e} N·m ({:.1e} mg L); volume {:.6} vs closed form {:.6} m³", f.heave, f.heave / mg, f.pitch, f.pitch / (mg * 120.0), f.wetted_volume, hull.mass.mass / RHO);
    // Simpson exact for the quadratic area curve: round-off only (1e-12).
    assert!(f.heave.abs() < 1e-12 * mg);
    assert!(f.pitch.abs() < 1e-12 * mg * 120.0);
    assert!((s[0] - f.heave).abs() < 1e-6 && (s[1] - f.pitch).abs() < 1e-6);
    // Variant B is identical in still water (lid term zero at ζ = 0, w = 0).
    let b = ws.restoring_force(0.0, 0.0, &StillWater, 0.0, PressureVariant::Buoyancy);
    assert!((b.heave - f.heave).abs() < 1e-9 * mg && (b.pitch - f.pitch).abs() < 1e-9 * mg);
}

#[test]
fn quadrature_weights_are_exact_for_quadratics_on_uneven_stations() {
    // Uneven stations with an odd and an even number of intervals.
    for xs in [
        vec![-50.0, -47.0, -40.0, -25.0, 0.0, 22.0, 38.0, 46.0, 50.0],
        vec![
            -50.0, -47.0, -40.0, -25.0, 0.0, 22.0, 38.0, 46.0, 49.0, 50.0,
        ],
    ] {
        let w = quadrature_weights(&xs, LongitudinalRule::Simpson);
        let (a, b) = (xs[0], *xs.last().unwrap());
        for p in 0..=2 {
            let num: f64 = xs.iter().zip(&w).map(|(x, w)| w * x.powi(p)).sum();
            let exact = (b.powi(p + 1) - a.powi(p + 1)) / (p + 1) as f64;
            assert!(
                (num - exact).abs() < 1e-9 * 100f64.powi(p + 1),
                "p = {p}: {num} vs {exact}"
            );
        }
        let wt = quadrature_weights(&xs, LongitudinalRule::Trapezoid);
        let num: f64 = xs.iter().zip(&wt).map(|(x, w)| w * x).sum();
        assert!((num - (b * b - a * a) / 2.0).abs() < 1e-9);
    }
}

/// The hydrostatics never see an invalid hull: each defect the wetted-surface tables used to
/// check on their own is refused by `Hull::new` with a typed error naming station, point and
/// field; the tables check only what is theirs (the origin).
#[test]
fn invalid_hulls_give_typed_errors() {
    let good = box_hull(100.0, 20.0, 6.0, 12.0, 5, 7.0);
    let rejected = |edit: &dyn Fn(&mut HullParts)| {
        let mut parts = good.clone().into_parts();
        edit(&mut parts);
        let e = Hull::new(parts, "box").unwrap_err();
        println!("{e}");
        e
    };
    let station = |e: HullError| match e {
        HullError::Station {
            station, problem, ..
        } => (station, problem),
        other => panic!("not a station error: {other}"),
    };
    let (i, p) = station(rejected(&|h| h.stations[2].x = h.stations[1].x));
    assert!(i == 2 && matches!(p, StationProblem::NotAscending { .. }));
    let (i, p) = station(rejected(&|h| h.stations[3].points[1][0] = -1.0));
    assert!(i == 3 && matches!(p, StationProblem::NegativeHalfBreadth { point: 1, .. }));
    let (i, p) = station(rejected(&|h| h.stations[0].points[2][1] = f64::NAN));
    assert!(i == 0 && matches!(p, StationProblem::NonFinite { field: "z", .. }));
    let (i, p) = station(rejected(&|h| h.stations[1].points[2][1] = -1.0));
    assert!(i == 1 && matches!(p, StationProblem::ZDecreasing { point: 2, .. }));
    assert!(matches!(
        rejected(&|h| h.rho = 0.0),
        HullError::InvalidValue { ref field, .. } if field == "rho"
    ));
    assert!(matches!(
        rejected(&|h| h.stations.truncate(1)),
        HullError::TooFewStations { count: 1, .. }
    ));
    assert!(matches!(
        WettedSurface::new(&good, f64::INFINITY).unwrap_err(),
        HydrostaticsError::InvalidParameter {
            field: "origin_x",
            ..
        }
    ));
}
