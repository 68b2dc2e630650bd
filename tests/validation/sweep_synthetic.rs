//! Sweep mechanics on a synthetic 2-DOF model (the ship sweeps are in `sweep_ships.rs`): results
//! in case order, identical for 1 and 2 threads, and sharded + merged equal to unsharded, byte for
//! byte in CSV form.

use num_complex::Complex64 as C64;
use shipsim::timesim::model::{CumminsModel, ExcitationComponent, LinearRestoring, MemoryKernels};
use shipsim::timesim::nalgebra::Matrix2;
use shipsim::timesim::sweep::{merge, run_cases, Shard, SweepPoint};
use shipsim::timesim::wave::{RegularWave, Wave, WaveAmplitude};
use shipsim::timesim::{simulate, RunOptions, SimError};

fn case(_i: usize, lambda_over_l: f64) -> Result<SweepPoint, SimError> {
    let lpp = 10.0;
    let w =
        RegularWave::from_length_ratio(lambda_over_l, lpp, 0.5, 9.81, WaveAmplitude::default())?;
    let dt = w.encounter_period() / 60.0;
    let n = (30.0 / dt) as usize;
    let kv: Vec<Matrix2<f64>> = (0..n)
        .map(|j| Matrix2::new(0.6, -0.1, -0.1, 0.9) * (-0.3 * j as f64 * dt).exp())
        .collect();
    let model = CumminsModel::new(
        Matrix2::new(1.0, 0.1, 0.1, 2.0),
        Matrix2::new(0.8, -0.05, -0.05, 1.5),
        Matrix2::zeros(),
        Matrix2::zeros(),
        MemoryKernels::from_samples(dt, &kv, &[])?,
        Box::new(LinearRestoring {
            stiffness: Matrix2::new(4.0, 0.3, 0.3, 6.0),
            displaced_volume: 1.0,
            rho_g: 1.0,
        }),
        vec![ExcitationComponent::from_wave(
            &w.component,
            [C64::new(4.0, 0.0), C64::new(0.0, -2.0 * w.wavenumber())],
        )],
    )?;
    let s = simulate(
        &model,
        &Wave::Regular(w),
        &RunOptions::new(dt, 60 * 15),
        &mut [],
    )?;
    // The summary's wave amplitude and wavenumber are those of `w`.
    assert_eq!(s.wave_amplitude, w.amplitude());
    assert_eq!(s.wavenumber, w.wavenumber());
    Ok(SweepPoint::from_summary(lambda_over_l, &s))
}

#[test]
fn sweep_deterministic_and_shardable() {
    let values: Vec<f64> = (0..30).map(|i| 0.5 + 2.5 * i as f64 / 29.0).collect();
    let t = std::time::Instant::now();
    let one = run_cases(&values, None, Some(1), case, &|| {}).unwrap();
    let t1 = t.elapsed();
    let t = std::time::Instant::now();
    let two = run_cases(&values, None, Some(2), case, &|| {}).unwrap();
    let t2 = t.elapsed();
    println!("30 synthetic cases: jobs 1 {t1:?}, jobs 2 {t2:?}");
    assert_eq!(one, two);
    assert!(one.iter().zip(&values).all(|(p, &l)| p.lambda_over_l == l));
    let shards: Vec<(String, Vec<SweepPoint>)> = (0..3)
        .map(|k| {
            let s = Shard { index: k, count: 3 };
            let pts = run_cases(&values, Some(s), Some(2), case, &|| {}).unwrap();
            assert_eq!(pts.len(), 10);
            (format!("shard{k}"), pts)
        })
        .collect();
    assert_eq!(merge(&shards).unwrap(), one);
    println!("sharded 3 ways + merged == unsharded: {} points", one.len());
}
