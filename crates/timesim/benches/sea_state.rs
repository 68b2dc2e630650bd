//! Irregular-sea throughput with each radiation model (issue 10): the containership
//! (hulls/containership.toml, the heavier of the two ships) at its Table 1 speed in JONSWAP
//! Hs = 5 m, Tp = 12 s, 200 components, default Δt, nonlinear hydrostatics (pressure variant P,
//! the default) — simulated seconds per wall-clock second on one thread.
//!
//! Before the criterion groups, one full 3 h run with each radiation model is timed once and its
//! ratio printed (the figures quoted in the closing note). Criterion then times 10 simulated
//! minutes of the nonlinear run per model, and the radiation part alone: a linear regular-wave run
//! (one component, cheap excitation and restoring) with the memory off, with the convolution and
//! with the state-space model; the radiation part is the difference to the run without memory.
//! Peak memory of a streaming run is measured by the CLI (`/usr/bin/time -v shipsim simulate
//! --sea … --out run.mcap`), not here.

use std::hint::black_box;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use timesim::hydrostatics::HydrostaticsMode;
use timesim::{
    FitOptions, IrregularOptions, RadiationModel, ShipModel, Simulation, Spectrum, WaveFrequency,
    WaveSpec,
};

fn sea(ship: &ShipModel, radiation: RadiationModel, duration: f64) -> timesim::PreparedRun {
    Simulation::new(WaveSpec::Irregular {
        spectrum: Spectrum::jonswap(5.0, 12.0, 3.3),
        options: IrregularOptions::default(),
    })
    .with_speed(ship.hull().speed)
    .with_hydrostatics(HydrostaticsMode::Nonlinear)
    .with_duration(duration)
    .with_radiation(radiation)
    .prepare(ship)
    .unwrap()
}

fn bench(c: &mut Criterion) {
    // One thread: the figures are per core.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/containership.toml");
    let hull = hydro_coeffs::hull::Hull::from_toml_file(&path).unwrap();
    let ship = ShipModel::new(&hull, &Default::default()).unwrap();
    let models = [
        ("convolution", RadiationModel::Convolution),
        (
            "state_space",
            RadiationModel::StateSpace(FitOptions::default()),
        ),
    ];
    for (name, r) in models {
        let run = sea(&ship, r, 3.0 * 3600.0);
        let t = Instant::now();
        pool.install(|| black_box(run.run(&mut []).unwrap()));
        let wall = t.elapsed().as_secs_f64();
        eprintln!(
            "containership JONSWAP Hs 5 Tp 12, 200 components, nonlinear, 3 h at dt {:.4} s ({} steps), {name}: {wall:.2} s wall → {:.0}× real time",
            run.options.dt,
            run.options.steps,
            10_800.0 / wall
        );
    }
    let mut g = c.benchmark_group("sea_state_nonlinear_600s");
    g.sample_size(10);
    for (name, r) in models {
        let run = sea(&ship, r, 600.0);
        g.bench_function(name, |b| {
            b.iter(|| pool.install(|| black_box(run.run(&mut []).unwrap().steps)))
        });
    }
    g.finish();
    // Radiation part: linear regular wave, 1800 s, memory off / convolution / state space.
    let mut g = c.benchmark_group("radiation_part_linear_1800s");
    g.sample_size(10);
    let base = Simulation::regular(WaveFrequency::LengthRatio(1.2))
        .with_speed(hull.speed)
        .with_hydrostatics(HydrostaticsMode::Linear)
        .with_dt(0.05)
        .with_duration(1800.0);
    let mut none = base.clone();
    none.memory = false;
    for (name, sim) in [
        ("no_memory", none),
        ("convolution", base.clone()),
        (
            "state_space",
            base.with_radiation(RadiationModel::StateSpace(FitOptions::default())),
        ),
    ] {
        let run = sim.prepare(&ship).unwrap();
        g.bench_function(name, |b| {
            b.iter(|| pool.install(|| black_box(run.run(&mut []).unwrap().steps)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
