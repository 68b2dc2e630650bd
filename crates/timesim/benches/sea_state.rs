//! Irregular-sea throughput with each radiation model (issue 10): the containership
//! (hulls/containership.toml, the heavier of the two ships) at its Table 1 speed in JONSWAP
//! Hs = 5 m, Tp = 12 s, 200 components (the default: random frequencies in unequal bins keep the
//! record from repeating within 3 h and resolve the RAO peaks, docs/theory.md §9), default Δt,
//! nonlinear hydrostatics with the default pressure variant F — simulated seconds per wall-clock
//! second on one thread.
//!
//! CI-sized by default: criterion times 120 simulated seconds of the nonlinear run per radiation
//! model (the step cost does not depend on the run's length: the memory and the wave are the
//! same at every step), and before it one such run per model is timed once and its
//! simulated/wall ratio printed. `SHIPSIM_BENCH_FULL=1` times one full 3 h run per model instead
//! (the figure of the closing note; minutes per model).
//!
//! The radiation force alone, in isolation (`radiation_force_per_step`): per time step, the
//! convolution pushes the state into the history ring and forms the memory sum over the sampled
//! kernels (the sum as `integrate` forms it: four kernels × four signals over the kernel length),
//! and the state-space model takes its four RK4 stages ([`timesim::state_space::StateSpaceStepper`],
//! the code the integrator runs). A second group (`radiation_part_linear_1800s`) measures the same
//! part inside whole runs: a linear regular-wave run with the memory off, with the convolution and
//! with the state-space model, the radiation part being the difference to the run without memory.
//! Peak memory of a streaming run is measured by the CLI (`/usr/bin/time -v shipsim simulate
//! --sea … --out run.mcap`), not here.

use std::hint::black_box;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use timesim::hydrostatics::HydrostaticsMode;
use timesim::integrate::History;
use timesim::nalgebra::Vector2;
use timesim::state_space::StateSpaceStepper;
use timesim::{
    FitOptions, IrregularOptions, MemoryKernels, RadiationModel, ShipModel, Simulation, Spectrum,
    WaveFrequency, WaveSpec,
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

/// The memory sum over the sampled kernels for the current history (as the integrator forms it).
fn memory_sum(m: &MemoryKernels, h: &History) -> Vector2<f64> {
    let (pv, pd) = m.past();
    let (mut s3, mut s5) = (0.0, 0.0);
    let [x3, x5, v3, v5] = h.columns();
    for i in 0..m.len().min(x3.len()) {
        s3 += pv[0][i] * v3[i] + pv[1][i] * v5[i] + pd[0][i] * x3[i] + pd[1][i] * x5[i];
        s5 += pv[2][i] * v3[i] + pv[3][i] * v5[i] + pd[2][i] * x3[i] + pd[3][i] * x5[i];
    }
    Vector2::new(s3, s5)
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
    let full = std::env::var_os("SHIPSIM_BENCH_FULL").is_some_and(|v| v == "1");
    let once = if full { 3.0 * 3600.0 } else { 120.0 };
    for (name, r) in models {
        let run = sea(&ship, r, once);
        let t = Instant::now();
        pool.install(|| black_box(run.run(&mut []).unwrap()));
        let wall = t.elapsed().as_secs_f64();
        eprintln!(
            "containership JONSWAP Hs 5 Tp 12, 200 components, nonlinear F, {once} s at dt {:.4} s ({} steps), {name}: {wall:.2} s wall → {:.0}× real time (load {})",
            run.options.dt,
            run.options.steps,
            once / wall,
            std::fs::read_to_string("/proc/loadavg").unwrap_or_default().trim()
        );
    }
    let mut g = c.benchmark_group("sea_state_nonlinear_120s");
    g.sample_size(10);
    for (name, r) in models {
        let run = sea(&ship, r, 120.0);
        g.bench_function(name, |b| {
            b.iter(|| pool.install(|| black_box(run.run(&mut []).unwrap().steps)))
        });
    }
    g.finish();
    // The radiation force alone, one time step each, on the sea state's model and step.
    let conv = sea(&ship, RadiationModel::Convolution, 120.0);
    let ss = sea(
        &ship,
        RadiationModel::StateSpace(FitOptions::default()),
        120.0,
    );
    let memory = &conv.model.memory;
    let fit = ss.model.state_space.as_ref().unwrap();
    let dt = ss.options.dt;
    eprintln!(
        "radiation per step: convolution over {} kernel samples (dt {:.4} s) vs state space of {} states",
        memory.len(),
        conv.options.dt,
        fit.state_len()
    );
    let mut g = c.benchmark_group("radiation_force_per_step");
    let mut history = History::new(memory.len());
    let mut k = 0u64;
    g.bench_function("convolution", |b| {
        b.iter(|| {
            k += 1;
            let t = k as f64 * 1e-3;
            history.push([t.sin(), 0.01 * t.cos(), t.cos(), -0.01 * t.sin()]);
            black_box(memory_sum(memory, &history))
        })
    });
    let mut stepper = StateSpaceStepper::new(fit, None);
    g.bench_function("state_space", |b| {
        b.iter(|| {
            k += 1;
            let t = k as f64 * 1e-3;
            let (x, v) = (
                Vector2::new(t.sin(), 0.01 * t.cos()),
                Vector2::new(t.cos(), -0.01 * t.sin()),
            );
            let mut f = Vector2::zeros();
            for i in 0..4 {
                f += stepper.stage(fit, i, &x, &v, dt);
            }
            black_box(f)
        })
    });
    g.finish();
    // Radiation part inside whole runs: linear regular wave, 1800 s, memory off / convolution /
    // state space.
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
