//! `exp_e1(Z) = e^Z E1(Z)`: the 12–13 digit reference table of docs/theory.md §2.2 (checked there against
//! an arbitrary-precision evaluation), continuity across every method switch, and the defining
//! differential equation f′ = f − 1/Z (an independent check in every region).

use hydro_coeffs::section::exp_e1;
use hydro_coeffs::C64;

#[test]
fn reference_table() {
    let t = [
        (-0.01, 0.01, 3.657896060992, -2.286335817336),
        (-1.0, 0.5, -0.2845622878967, -0.9241156630063),
        (-3.0, 0.0, -0.4945764013486, -0.1564106882283),
        (-5.0, 5.0, -0.09355278386987, -0.1223285753691),
        (-20.0, 1.0, -0.05264931988684, -0.002789856121564),
        (0.0, 2.0, 0.1445453030373, -0.3990209885942),
        (-0.5, 10.0, 0.00469119920345, -0.09886592612762),
    ];
    let mut worst = 0.0f64;
    for (a, b, re, im) in t {
        let v = exp_e1(C64::new(a, b));
        let r = C64::new(re, im);
        let e = (v - r).norm() / r.norm();
        println!("Z = {a}{b:+}i: {v:.13} vs {r:.13}: relative error {e:.2e}");
        worst = worst.max(e);
    }
    println!("worst relative error {worst:.2e}");
    // Acceptance 1e-10; the table itself has 12–13 significant digits.
    assert!(worst < 1e-10);
}

#[test]
fn continuity_across_switches() {
    // Method switches: |Z| = 2 (series → table), table cell edges (every 0.125 off a node),
    // the table border |Re Z| or Im Z = 32 (→ asymptotic), and the cut (Im Z = 0).
    let mut worst = 0.0f64;
    let eps = 1e-9;
    let mut probe = |z: C64, dir: C64| {
        let a = exp_e1(z - dir * eps);
        let b = exp_e1(z + dir * eps);
        // Allowed change over 2e-9 from the derivative f' = f − 1/Z.
        let slope = (exp_e1(z) - z.inv()).norm() * 2.0 * eps;
        let jump = ((a - b).norm() - slope).max(0.0) / a.norm();
        worst = worst.max(jump);
    };
    for k in 0..200 {
        let th = std::f64::consts::FRAC_PI_2 * (1.0 + k as f64 / 199.0);
        let u = C64::new(th.cos(), th.sin());
        probe(u * 2.0, u); // radial across |Z| = 2
    }
    for k in 0..400 {
        let t = -32.0 + 32.0 * k as f64 / 399.0;
        probe(C64::new(t.min(0.0), 31.875), C64::new(0.0, 1.0)); // table top edge
        probe(C64::new(-31.875, -t), C64::new(-1.0, 0.0)); // table left edge
        probe(
            C64::new(t, 0.125 + 0.25 * (k % 7) as f64),
            C64::new(0.0, 1.0),
        ); // cell edges
        probe(
            C64::new(-2.125 - 0.25 * (k % 100) as f64, 3.3),
            C64::new(1.0, 0.0),
        );
    }
    println!("worst relative jump across method/cell switches: {worst:.2e}");
    // The methods are each accurate to ~1e-13; a jump above 1e-10 would reveal a bad branch.
    assert!(worst < 1e-10);
    // On the cut the +0 side is taken: Im e^Z E1 = −π e^Z on the negative real axis.
    for x in [0.5, 3.0, 10.0, 25.0] {
        let v = exp_e1(C64::new(-x, 0.0));
        let w = exp_e1(C64::new(-x, -0.0));
        let expect = -std::f64::consts::PI * (-x).exp();
        println!("Z = −{x}: Im f = {:.6e}, −π e^Z = {expect:.6e}", v.im);
        assert!((v.im - expect).abs() < 1e-11 * v.norm().max(1e-300) + 1e-13);
        assert_eq!(v, w);
    }
}

#[test]
fn satisfies_its_differential_equation() {
    // f' = f − 1/Z, checked by a centred 4th-order difference in every evaluation region.
    let mut worst = 0.0f64;
    for &(re, im) in &[
        (-0.3, 0.4),
        (-1.5, 0.2),
        (-2.6, 1.1),
        (-7.0, 3.0),
        (-15.0, 0.05), // just above the cut (the difference stencil must not cross it)
        (-29.0, 20.0),
        (-35.0, 4.0),
        (-60.0, 70.0),
        (-0.2, 45.0),
    ] {
        let z = C64::new(re, im);
        let h = 1e-3 * z.norm().max(1.0);
        let d = C64::new(0.0, h); // step in Im (stays in the quarter plane)
        let fd = (exp_e1(z - d * 2.0) - exp_e1(z + d * 2.0)
            + (exp_e1(z + d) - exp_e1(z - d)) * 8.0)
            / (d * 12.0);
        let ode = exp_e1(z) - z.inv();
        let e = (fd - ode).norm() / ode.norm().max(exp_e1(z).norm());
        println!("Z = {z}: ODE residual {e:.2e}");
        worst = worst.max(e);
    }
    // 4th-order difference error ~h⁴ f⁽⁵⁾ and rounding ~1e-16/h: both below 1e-8 here.
    assert!(worst < 1e-8);
}
