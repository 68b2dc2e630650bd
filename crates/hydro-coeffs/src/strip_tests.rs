//! Unit tests of the strip model's integration weights and contour properties.

use super::*;

#[test]
fn trapezoid_weights_integrate_linear_exactly_on_uneven_grid() {
    // The trapezoidal rule is exact for linear integrands on any grid.
    let x = [-3.0, -2.5, -1.0, 0.2, 2.0, 4.0];
    let w = trapezoid_weights(&x);
    let int: f64 = x.iter().zip(&w).map(|(x, w)| w * (2.0 * x + 1.0)).sum();
    let exact = (16.0 + 4.0) - (9.0 - 3.0);
    assert!((int - exact).abs() < 1e-12, "{int} vs {exact}");
}

#[test]
fn integration_weights_integrate_quadratics_on_uneven_pairs() {
    // Composite Simpson on pairs of uneven intervals integrates the interpolating parabola,
    // exact for quadratics, and the weights reproduce the hull module's rule.
    let x = [-4.0, -3.5, -2.0, -0.5, 1.0, 1.5, 4.0];
    let w = integration_weights(&x);
    let f = |x: f64| -2.0 * x * x + 0.3 * x + 0.5;
    let int: f64 = x.iter().zip(&w).map(|(x, w)| w * f(*x)).sum();
    let anti = |x: f64| -2.0 * x.powi(3) / 3.0 + 0.15 * x * x + 0.5 * x;
    let exact = anti(4.0) - anti(-4.0);
    assert!(
        (int - exact).abs() < 1e-11 * exact.abs(),
        "{int} vs {exact}"
    );
    let direct = crate::hull::simpson_uneven(&x, &x.map(f));
    assert!((int - direct).abs() < 1e-11 * exact.abs());
}

#[test]
fn contour_properties_of_a_rectangle() {
    // Half rectangle b/2 = 2, T = 1: area 4, ∫ z dA = −b T²/2 = −2, beam 4.
    let c = [[0.0, -1.0], [2.0, -1.0], [2.0, 0.0]];
    let (beam, area, mz) = contour_properties(&c);
    assert!((beam - 4.0).abs() < 1e-14);
    assert!((area - 4.0).abs() < 1e-14);
    assert!((mz + 2.0).abs() < 1e-14);
}

#[test]
fn contour_properties_of_a_triangle() {
    // V section, half breadth 1 at the waterline, draft 1: area 1, ∫ z dA = −1/3.
    let c = [[0.0, -1.0], [1.0, 0.0]];
    let (_, area, mz) = contour_properties(&c);
    assert!((area - 1.0).abs() < 1e-14);
    assert!((mz + 1.0 / 3.0).abs() < 1e-14);
}
