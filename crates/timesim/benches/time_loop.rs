//! Time-loop throughput: simulated seconds per wall-clock second.
//!
//! A full-scale-sized linear Cummins model (Δt = 0.05 s, 100 s memory = 2,000 kernel samples per
//! entry, 2×2 velocity and displacement kernels, one regular-wave component). Criterion times a
//! 30-minute simulated run (CI-sized); before that, one full 3 h run (216,000 steps) is timed
//! once and its ratio printed, the figure quoted in the closing note. A second group runs the
//! tanker (hulls/tanker.toml, strip theory + kernels built once outside the timing) with the
//! nonlinear wetted-surface hydrostatics (41 stations per RK4 stage) for 30 simulated minutes,
//! and a third the tanker in the benchmark sea (JONSWAP Hs 5 m, Tp 12 s, 200 components,
//! Variant F) for 300 simulated seconds.

use std::hint::black_box;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Matrix2;
use num_complex::Complex64 as C64;
use timesim::model::{CumminsModel, ExcitationComponent, LinearRestoring, MemoryKernels};
use timesim::wave::{RegularWave, Wave, WaveAmplitude};
use timesim::{simulate, RunOptions};

const DT: f64 = 0.05;

fn model() -> CumminsModel {
    let n = 2001;
    let kv: Vec<Matrix2<f64>> = (0..n)
        .map(|j| {
            let t = j as f64 * DT;
            Matrix2::new(6e6, -1e7, -1e7, 4e10) * ((-0.4 * t).exp() * (0.9 * t).cos())
        })
        .collect();
    let kd: Vec<Matrix2<f64>> = (0..n)
        .map(|j| Matrix2::new(0.0, 4e7, -4e7, -2e9) * (-0.05 * j as f64 * DT).exp())
        .collect();
    CumminsModel::new(
        Matrix2::new(4.4e7, 0.0, 0.0, 9.2e10),
        Matrix2::new(4.0e7, -5e7, -5e7, 8e10),
        Matrix2::new(0.0, 3e8, -3e8, 0.0),
        Matrix2::new(0.0, 0.0, 0.0, -2e9),
        MemoryKernels::from_samples(DT, &kv, &kd).unwrap(),
        Box::new(LinearRestoring {
            stiffness: Matrix2::new(4.0e7, 1e8, 1e8, 7e10),
            displaced_volume: 42596.0,
            rho_g: 1025.0 * 9.81,
        }),
        vec![ExcitationComponent {
            omega_e: 0.7,
            force: [C64::new(4e7, 1e6), C64::new(-2e8, 1e9)],
        }],
    )
    .unwrap()
}

fn wave() -> Wave {
    Wave::Regular(
        RegularWave::from_frequency(0.5, 7.2, 9.81, WaveAmplitude::Amplitude(1.0)).unwrap(),
    )
}

fn run(model: &CumminsModel, wave: &Wave, seconds: f64) -> f64 {
    let mut opts = RunOptions::new(DT, (seconds / DT).round() as usize);
    opts.statistics = false;
    simulate(model, wave, &opts, &mut []).unwrap().heave.mean
}

/// One run of `prepared` (`seconds` simulated) timed and its ratio printed.
fn time_once(label: &str, prepared: &timesim::PreparedRun, seconds: f64) {
    let t = Instant::now();
    black_box(prepared.run(&mut []).unwrap());
    let wall = t.elapsed().as_secs_f64();
    eprintln!(
        "{label}, {seconds} s at dt {:.4} s ({} steps): {wall:.3} s wall → {:.0} simulated s per wall s",
        prepared.options.dt,
        prepared.options.steps,
        seconds / wall
    );
}

/// A criterion group `group` of 10 samples timing runs of `prepared` as `name`.
fn group(c: &mut Criterion, group: &str, name: &str, prepared: &timesim::PreparedRun) {
    let mut g = c.benchmark_group(group);
    g.sample_size(10);
    g.bench_function(name, |b| {
        b.iter(|| black_box(prepared.run(&mut []).unwrap().heave.positive_peak))
    });
    g.finish();
}

fn bench(c: &mut Criterion) {
    let (m, w) = (model(), wave());
    let t = Instant::now();
    black_box(run(&m, &w, 3.0 * 3600.0));
    let wall = t.elapsed().as_secs_f64();
    eprintln!(
        "3 h linear run (216,000 steps, 2,000-sample memory): {wall:.3} s wall → {:.0} simulated s per wall s",
        3.0 * 3600.0 / wall
    );
    let mut g = c.benchmark_group("time_loop");
    g.sample_size(10);
    g.bench_function("linear_1800s_dt0.05_mem100s", |b| {
        b.iter(|| black_box(run(&m, &w, 1800.0)))
    });
    g.finish();

    // Nonlinear tanker run.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/tanker.toml");
    let hull = hydro_coeffs::hull::Hull::from_toml_file(&path).unwrap();
    let ship = timesim::ShipModel::new(&hull, &Default::default()).unwrap();
    let prepared = timesim::Simulation::regular(timesim::WaveFrequency::LengthRatio(1.4))
        .with_speed(hull.speed)
        .with_duration(1800.0)
        .prepare(&ship)
        .unwrap();
    time_once("tanker nonlinear λ/L 1.4", &prepared, 1800.0);
    group(
        c,
        "time_loop_nonlinear",
        "tanker_nonlinear_1800s",
        &prepared,
    );

    // Nonlinear tanker run in the benchmark sea: JONSWAP Hs 5 m, Tp 12 s, 200
    // components, Variant F (41 stations × 200 components per RK4 stage).
    let sea = timesim::Simulation::new(timesim::WaveSpec::Irregular {
        spectrum: timesim::Spectrum::jonswap(5.0, 12.0, 3.3),
        options: timesim::IrregularOptions::default(),
    })
    .with_speed(hull.speed)
    .with_duration(300.0)
    .prepare(&ship)
    .unwrap();
    time_once("tanker nonlinear JONSWAP 200 components", &sea, 300.0);
    group(
        c,
        "time_loop_irregular",
        "tanker_nonlinear_jonswap200_300s",
        &sea,
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
