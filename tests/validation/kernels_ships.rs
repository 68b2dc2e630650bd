//! Identity test of the retardation kernels (docs/theory.md §6.2, V8) for the paper's two ships at their
//! Table 1 speeds and the λ/L of the time-domain acceptance runs (tanker 0.8, 1.4, 2.4;
//! containership 1.0, 1.4, 2.0), plus the longest waves of the paper (λ/L = 3).
//!
//! Reference: `StripModel::coefficients` (STF table from the sectional a33, b33), independent of
//! the kernels, which are built from the zero-speed damping moments only.

use hydro_coeffs::hull::Hull;
use hydro_coeffs::strip::{StripModel, StripOptions};
use std::path::Path;
use timesim::kernels::{KernelOptions, RadiationKernels};

fn identity(file: &str, lambdas: &[f64]) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("hulls")
        .join(file);
    let hull = Hull::from_toml_file(&path).expect("hull file");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("strip model");
    let speed = hull.speed;
    let options = KernelOptions::for_ship(hull.lpp, hull.g, 0.05);
    let t0 = std::time::Instant::now();
    let moments = model
        .radiation_moments(&options.frequency_grid())
        .expect("moments");
    let (kern, report) =
        RadiationKernels::from_moments_with_report(&moments, speed, &options).unwrap();
    println!(
        "{file}: U = {speed:.3} m/s, t_m = {:.1} s, omega_max = {:.2} rad/s, moments + kernels in {:.1} s",
        report.memory_length,
        options.omega_max,
        t0.elapsed().as_secs_f64()
    );
    println!("  tails {:?}", report.tails);
    println!("  rejected spikes {:?}", report.rejected_frequencies);
    let runs: Vec<(f64, f64)> = lambdas
        .iter()
        .map(|&lol| {
            let k = 2.0 * std::f64::consts::PI / (lol * hull.lpp);
            let w0 = (hull.g * k).sqrt();
            (lol, w0 + w0 * w0 * speed / hull.g)
        })
        .collect();
    let stf: Vec<_> = runs
        .iter()
        .map(|&(_, w)| model.coefficients(w, speed).unwrap())
        .collect();
    let mut worst = 0.0f64;
    for (name, (r, c)) in ["33", "35", "53", "55"]
        .iter()
        .zip([(0, 0), (0, 1), (1, 0), (1, 1)])
    {
        let max_a = stf.iter().map(|x| x.0[(r, c)].abs()).fold(0.0, f64::max);
        let max_b = stf.iter().map(|x| x.1[(r, c)].abs()).fold(0.0, f64::max);
        let mut line = format!("  {name}:");
        for (&(lol, w), (a, b)) in runs.iter().zip(&stf) {
            let (ra, rb) = kern.rebuild(w);
            let ea = (ra[(r, c)] - a[(r, c)]).abs() / max_a;
            let eb = (rb[(r, c)] - b[(r, c)]).abs() / max_b;
            line += &format!(" λ/L {lol} (ω_e {w:.3}): A {ea:.2e} B {eb:.2e};");
            worst = worst.max(ea).max(eb);
        }
        println!("{line}");
    }
    println!("  worst identity error {worst:.3e} of max|coefficient|");
    // 1%: acceptance criterion of the identity test (docs/theory.md §6.2, V8); the expected error is the
    // truncation of Λ ~ 1/t at t_m, ≈ 2/(π ω t_m) of the U² parts of A55, B55.
    assert!(worst < 0.01);
}

#[test]
fn identity_tanker_table1_speed() {
    identity("tanker.toml", &[0.8, 1.4, 2.4, 3.0]);
}

#[test]
fn identity_containership_table1_speed() {
    identity("containership.toml", &[1.0, 1.4, 2.0, 3.0]);
}
