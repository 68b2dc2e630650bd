//! Criterion benchmark: all STF coefficients, excitation and RAOs of the S-175 at 100 wave
//! frequencies (0.3–1.6 rad/s, 20 knots), on one core (a rayon pool of 1 thread) and on all cores:
//! cold (a new model: section geometry, then every section's frequency table) and warm (tables
//! built, RAOs interpolated); the same cold RAOs with a solve per frequency and section
//! (`direct_solves`, the method before the tables), for the ratio.

use criterion::{criterion_group, criterion_main, Criterion};
use hydro_coeffs::hull::Hull;
use hydro_coeffs::strip::{StripModel, StripOptions};
use std::hint::black_box;
use std::path::Path;

fn load() -> Hull {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/s175.toml");
    Hull::from_toml_file(&path).expect("hulls/s175.toml")
}

fn bench(c: &mut Criterion) {
    let hull = load();
    let options = StripOptions::default();
    let model = StripModel::new(&hull, &options).expect("model");
    let omegas: Vec<f64> = (0..100).map(|i| 0.3 + 1.3 * i as f64 / 99.0).collect();
    let speed = 20.0 * 0.514444;
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    let mut group = c.benchmark_group("s175_strip");
    group.sample_size(10);
    group.bench_function("model_new_1_thread", |b| {
        b.iter(|| one.install(|| StripModel::new(black_box(&hull), &options).expect("model")))
    });
    group.bench_function("rao_100_freq_1_thread_cold", |b| {
        b.iter(|| {
            one.install(|| {
                StripModel::new(black_box(&hull), &options)
                    .expect("model")
                    .frequency_response(black_box(&omegas), speed)
                    .expect("rao")
            })
        })
    });
    let direct = StripOptions {
        direct_solves: true,
        ..StripOptions::default()
    };
    group.bench_function("rao_100_freq_1_thread_direct_solves", |b| {
        b.iter(|| {
            one.install(|| {
                StripModel::new(black_box(&hull), &direct)
                    .expect("model")
                    .frequency_response(black_box(&omegas), speed)
                    .expect("rao")
            })
        })
    });
    model.frequency_tables().expect("tables");
    group.bench_function("rao_100_freq_1_thread_warm", |b| {
        b.iter(|| {
            one.install(|| {
                model
                    .frequency_response(black_box(&omegas), speed)
                    .expect("rao")
            })
        })
    });
    group.bench_function("rao_100_freq_all_threads", |b| {
        b.iter(|| {
            model
                .frequency_response(black_box(&omegas), speed)
                .expect("rao")
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
