//! One (section, ω) solve of the Frank close-fit solver at N = 16, 32, 64 panels per half
//! contour, plain and with Richardson extrapolation, plus `exp_e1`. CI-sized: short warm-up and
//! measurement times (`cargo bench -p hydro-coeffs --bench section_solve`).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hydro_coeffs::section::{exp_e1, SectionSolver, SolverOptions};
use hydro_coeffs::C64;
use std::hint::black_box;
use std::time::Duration;

/// A ship-like section: B = 32 m, T = 10.85 m, bilge radius 3 m (containership midship).
fn midship() -> Vec<[f64; 2]> {
    let (hb, t, r) = (16.0, 10.85, 3.0);
    let mut c = vec![[0.0, -t], [hb - r, -t]];
    for k in 1..=12 {
        let th = std::f64::consts::FRAC_PI_2 * k as f64 / 12.0;
        c.push([hb - r + r * th.sin(), -t + r - r * th.cos()]);
    }
    c.push([hb, 0.0]);
    c
}

fn bench(c: &mut Criterion) {
    let contour = midship();
    let omega = 0.8; // rad/s, near the middle of the encounter range
    let mut group = c.benchmark_group("section_solve");
    group
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .sample_size(20);
    for n in [16usize, 32, 64] {
        for rich in [false, true] {
            let s = SectionSolver::new(
                &contour,
                &SolverOptions {
                    segments: n,
                    richardson: rich,
                    irregular_frequency_removal: true,
                },
            )
            .expect("valid section");
            let id = if rich { "richardson" } else { "plain" };
            group.bench_with_input(BenchmarkId::new(id, n), &n, |b, _| {
                b.iter(|| black_box(s.solve(black_box(omega), 1025.0, 9.81).unwrap().damping))
            });
        }
    }
    group.bench_function("setup_N32_richardson", |b| {
        b.iter(|| {
            black_box(SectionSolver::new(black_box(&contour), &SolverOptions::default()).unwrap())
        })
    });
    group.bench_function("exp_e1_mixed_args", |b| {
        let zs: Vec<C64> = (0..64)
            .map(|k| C64::new(-0.37 * k as f64, 0.29 * (k % 17) as f64))
            .collect();
        b.iter(|| {
            let mut acc = C64::new(0.0, 0.0);
            for z in &zs {
                acc += exp_e1(black_box(*z));
            }
            black_box(acc)
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
