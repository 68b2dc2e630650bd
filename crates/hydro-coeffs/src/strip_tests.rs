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

#[test]
fn identical_sections_share_one_solver_and_table() {
    // The tanker's parallel middle body: 39 immersed stations, 27 distinct wetted contours. A
    // twin's table is a copy of its first station's, and equals a table built from scratch for
    // the twin's own contour (the section results depend on nothing else).
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/tanker.toml");
    let hull = Hull::from_toml_file(&path).expect("tanker hull");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
    let wet: Vec<&Strip> = model.strips.iter().filter(|s| s.solver.is_some()).collect();
    let distinct = wet.iter().filter(|s| s.twin == s.index).count();
    assert_eq!((wet.len(), distinct), (39, 27));
    for s in &wet {
        let first = &model.strips[s.twin];
        assert_eq!(s.contour, first.contour);
        let (a, b) = (s.solver.as_ref().unwrap(), first.solver.as_ref().unwrap());
        assert!(
            Arc::ptr_eq(a, b),
            "station {} shares station {}'s solver",
            s.index,
            s.twin
        );
    }
    let tables = model.frequency_tables().expect("tables");
    let twin = wet.iter().find(|s| s.twin != s.index).expect("a twin");
    assert_eq!(tables[twin.index], tables[twin.twin]);
    let own = SectionSolver::new(&twin.contour, &StripOptions::default().solver).unwrap();
    let fresh =
        FrequencyTable::build(&own, &twin.contour, hull.rho, hull.g, DEFAULT_TOLERANCE).unwrap();
    assert_eq!(tables[twin.index], fresh);
}
