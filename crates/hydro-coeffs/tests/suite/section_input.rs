//! Input handling of the section solver: degenerate sections give zero coefficients, bad input
//! gives typed errors (never a panic or NaN).

use hydro_coeffs::section::{SectionError, SectionSolver, SolverOptions};
use hydro_coeffs::C64;

fn opts() -> SolverOptions {
    SolverOptions::default()
}

#[test]
fn empty_and_zero_draft_give_zero() {
    for c in [
        vec![],
        vec![[0.0, 0.0], [3.0, 0.0]],
        vec![[0.0, 0.5], [2.0, 1.0]],
        vec![[0.0, 0.0]],
    ] {
        let s = SectionSolver::new(&c, &opts()).unwrap();
        let r = s.solve(1.0, 1025.0, 9.81).unwrap();
        println!(
            "{c:?}: a33={} b33={} a33inf={}",
            r.added_mass,
            r.damping,
            s.added_mass_inf(1025.0)
        );
        assert_eq!(r.added_mass, 0.0);
        assert_eq!(r.damping, 0.0);
        assert_eq!(r.wave_amplitude_ratio, 0.0);
        assert_eq!(s.added_mass_inf(1025.0), 0.0);
        assert_eq!(r.contour_integral(|_, _, _, nz| nz.into()).norm(), 0.0);
        assert_eq!(s.area(), 0.0);
    }
}

#[test]
fn typed_errors() {
    let nan = SectionSolver::new(&[[0.0, -1.0], [f64::NAN, 0.0]], &opts());
    assert!(matches!(
        nan,
        Err(SectionError::NonFinite {
            index: 1,
            field: "y",
            ..
        })
    ));
    let neg = SectionSolver::new(&[[0.0, -1.0], [-0.5, -0.5], [1.0, 0.0]], &opts());
    assert!(matches!(
        neg,
        Err(SectionError::NegativeHalfBreadth { index: 1, .. })
    ));
    let open = SectionSolver::new(&[[0.0, -1.0], [1.0, -0.5]], &opts());
    assert!(matches!(open, Err(SectionError::OpenContour { .. })));
    let few = SectionSolver::new(
        &[[0.0, -1.0], [1.0, 0.0]],
        &SolverOptions {
            segments: 2,
            ..opts()
        },
    );
    assert!(matches!(
        few,
        Err(SectionError::InvalidOption {
            field: "segments",
            ..
        })
    ));
    let s = SectionSolver::new(&[[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]], &opts()).unwrap();
    for (w, rho, g) in [
        (0.0, 1025.0, 9.81),
        (f64::NAN, 1025.0, 9.81),
        (1.0, -1.0, 9.81),
        (1.0, 1025.0, f64::NAN),
    ] {
        let e = s.solve(w, rho, g);
        println!("solve({w}, {rho}, {g}) -> {:?}", e.as_ref().err());
        assert!(matches!(e, Err(SectionError::InvalidParameter { .. })));
    }
}

#[test]
fn clipping_and_tolerant_input() {
    // Box B = 2, T = 1 given with a point above the waterline and without the centreline point.
    let clean = SectionSolver::new(&[[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]], &opts()).unwrap();
    let messy = SectionSolver::new(
        &[[1e-12, -1.0], [1.0, -1.0], [1.0, -1.0], [1.0, 0.7]],
        &opts(),
    )
    .unwrap();
    let a = clean.solve(2.0, 1025.0, 9.81).unwrap();
    let b = messy.solve(2.0, 1025.0, 9.81).unwrap();
    println!("clean a33={} messy a33={}", a.added_mass, b.added_mass);
    // Same geometry after cleaning: identical to round-off.
    assert!((a.added_mass - b.added_mass).abs() < 1e-9 * a.added_mass);
    assert!((clean.beam() - 2.0).abs() < 1e-12 && (clean.draft() - 1.0).abs() < 1e-12);
    // Full area of the 2 × 1 box.
    assert!((clean.area() - 2.0).abs() < 1e-12);
    // Contour starting off the centreline: closed horizontally to y = 0.
    let off = SectionSolver::new(&[[1.0, -1.0], [1.0, 0.0]], &opts()).unwrap();
    let c = off.solve(2.0, 1025.0, 9.81).unwrap();
    assert!((c.added_mass - a.added_mass).abs() < 1e-9 * a.added_mass);
    // ω = ∞ through solve equals added_mass_inf.
    let inf = clean.solve(f64::INFINITY, 1025.0, 9.81).unwrap();
    assert_eq!(inf.added_mass, clean.added_mass_inf(1025.0));
    assert_eq!(inf.damping, 0.0);
}

#[test]
fn send_sync() {
    fn is<T: Send + Sync>() {}
    is::<SectionSolver>();
    is::<hydro_coeffs::section::SectionSolution>();
}

#[test]
fn repanelling_keeps_corners_and_length_ratio() {
    // docs/theory.md §2.3: neighbouring panel lengths within a factor ~3; chine points kept as nodes.
    let semi: Vec<[f64; 2]> = (0..=50)
        .map(|k| {
            let th = std::f64::consts::FRAC_PI_2 * k as f64 / 50.0;
            [th.sin(), -th.cos()]
        })
        .collect();
    type Shape = (&'static str, Vec<[f64; 2]>, Vec<[f64; 2]>);
    let shapes: Vec<Shape> = vec![
        ("semicircle", semi, vec![]),
        (
            "box",
            vec![[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]],
            vec![[1.0, -1.0]],
        ),
        (
            "hard chine V",
            vec![[0.0, -1.0], [0.8, -0.6], [1.0, 0.0]],
            vec![[0.8, -0.6]],
        ),
        (
            "bulb",
            vec![
                [0.0, -1.0],
                [0.45, -1.0],
                [0.62, -0.9],
                [0.65, -0.75],
                [0.55, -0.6],
                [0.35, -0.5],
                [0.45, -0.35],
                [0.58, -0.2],
                [0.5, 0.0],
            ],
            vec![],
        ),
        (
            "shallow",
            vec![[0.0, -0.05], [0.9, -0.05], [1.0, 0.0]],
            vec![[0.9, -0.05]],
        ),
    ];
    for (name, c, corners) in shapes {
        for n in [16usize, 32, 64] {
            let s = SectionSolver::new(
                &c,
                &SolverOptions {
                    segments: n,
                    ..SolverOptions::default()
                },
            )
            .unwrap();
            let nodes = s.panel_nodes();
            assert_eq!(nodes.len(), n + 1, "{name}");
            let len: Vec<f64> = nodes
                .windows(2)
                .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
                .collect();
            let ratio = len
                .windows(2)
                .map(|w| (w[0] / w[1]).max(w[1] / w[0]))
                .fold(0.0f64, f64::max);
            println!("{name} N={n}: max neighbour length ratio {ratio:.2}");
            assert!(ratio < 3.0, "{name}: ratio {ratio}");
            for cp in &corners {
                assert!(
                    nodes
                        .iter()
                        .any(|p| (p[0] - cp[0]).hypot(p[1] - cp[1]) < 1e-12),
                    "{name}: corner {cp:?} lost"
                );
            }
            assert_eq!(nodes[0][0], 0.0);
            assert_eq!(nodes[n][1], 0.0);
        }
    }
}

#[test]
fn odd_inputs_do_not_panic_or_nan() {
    // Scale: tiny and huge sections give the scaled answer (a33 ∝ L², ω scaled with √(g/L)).
    let unit = [[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]];
    let base = SectionSolver::new(&unit, &opts())
        .unwrap()
        .solve(2.0, 1025.0, 9.81)
        .unwrap();
    for l in [1e-4, 1e3] {
        let c: Vec<[f64; 2]> = unit.iter().map(|p| [p[0] * l, p[1] * l]).collect();
        let r = SectionSolver::new(&c, &opts())
            .unwrap()
            .solve(2.0 / l.sqrt(), 1025.0, 9.81)
            .unwrap();
        let e = r.added_mass / (base.added_mass * l * l) - 1.0;
        println!("scale {l}: a33 scaled error {e:.1e}");
        assert!(e.abs() < 1e-6);
    }
    let cases: Vec<Vec<[f64; 2]>> = vec![
        // returns to the centreline half way (a waist touching y = 0)
        vec![[0.0, -1.0], [1.0, -1.0], [0.0, -0.5], [1.0, 0.0]],
        // fin along the centreline before the hull proper
        vec![[0.0, -2.0], [0.0, -1.0], [1.0, -1.0], [1.0, 0.0]],
        // many input points
        (0..=20000)
            .map(|k| {
                let t = std::f64::consts::FRAC_PI_2 * k as f64 / 20000.0;
                [t.sin(), -t.cos()]
            })
            .collect(),
        // nearly flat, nearly vertical, zig-zag
        vec![[0.0, -1e-6], [1.0, 0.0]],
        vec![[0.0, -1.0], [1e-6, 0.0]],
        vec![
            [0.0, -1.0],
            [0.5, -0.9],
            [0.2, -0.8],
            [0.6, -0.6],
            [0.1, -0.4],
            [0.7, 0.0],
        ],
    ];
    for c in cases {
        let s = SectionSolver::new(&c, &opts()).unwrap();
        for w in [0.3, 1.0, 3.0, 10.0, f64::INFINITY] {
            let r = s.solve(w, 1025.0, 9.81).unwrap();
            assert!(r.added_mass.is_finite() && r.damping.is_finite() && r.damping >= 0.0);
            assert!(r
                .contour_integral(|_, z, _, nz| C64::new(nz * z, 0.0))
                .norm()
                .is_finite());
        }
    }
}
