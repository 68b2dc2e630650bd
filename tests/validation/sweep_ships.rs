//! 30-point λ/L sweeps (0.5–3.0) of the paper's two ships with the default (nonlinear, paper
//! variant, H/λ = 1/40) model: `--jobs 1` and `--jobs 2` must give identical CSV, and three shards
//! merged must equal the unsharded run byte for byte. The pseudo-transfer functions are printed
//! beside the linear RAO, with the ± asymmetry; wall times are reported.
//! `cargo test --release -p shipsim --test validation sweep_ships -- --nocapture`.

use shipsim::timesim::WaveFrequency;
use std::time::Instant;

use shipsim::timesim::sweep::{merge, sweep_ship, Shard};
use shipsim::timesim::{ShipModel, Simulation};

fn load(name: &str) -> ShipModel {
    crate::strip_common::ship_model(name)
}

#[test]
fn thirty_point_sweeps_deterministic_and_shardable() {
    let lambdas: Vec<f64> = (0..30).map(|i| 0.5 + 2.5 * i as f64 / 29.0).collect();
    for name in ["tanker", "containership"] {
        let t = Instant::now();
        let ship = load(name);
        println!("{name}: ship model in {:.1?}", t.elapsed());
        let template =
            Simulation::regular(WaveFrequency::LengthRatio(1.0)).with_speed(ship.hull().speed);
        let t = Instant::now();
        let one = sweep_ship(&ship, &template, &lambdas, None, Some(1), &|| {}).unwrap();
        let t1 = t.elapsed();
        let t = Instant::now();
        let two = sweep_ship(&ship, &template, &lambdas, None, Some(2), &|| {}).unwrap();
        let t2 = t.elapsed();
        assert_eq!(one, two, "{name}: --jobs 1 and --jobs 2 differ");
        let t = Instant::now();
        let shards: Vec<(String, Vec<_>)> = (0..3)
            .map(|k| {
                let s = Shard { index: k, count: 3 };
                let pts = sweep_ship(&ship, &template, &lambdas, Some(s), Some(2), &|| {}).unwrap();
                (format!("{name}-{k}of3"), pts)
            })
            .collect();
        let t3 = t.elapsed();
        assert_eq!(
            merge(&shards).unwrap(),
            one,
            "{name}: sharded + merged differs"
        );
        let csv = table(&one);
        println!(
            "{name}: 30-point sweep wall time: jobs 1 {t1:.1?}, jobs 2 {t2:.1?}, 3 shards (jobs 2) {t3:.1?}; jobs 1 = jobs 2 = merged shards (bit-identical records)"
        );
        println!("{name} (nonlinear, H/λ = 1/40):\n{csv}");
        // Every printed value (λ/L, peaks and RAOs as magnitudes) is finite and non-negative.
        for line in csv.lines().skip(1) {
            for v in line.split(',').map(|v| v.parse::<f64>().unwrap()) {
                assert!(v.is_finite() && v >= 0.0, "{name}: `{line}`");
            }
        }
        if let Ok(dir) = std::env::var("SHIPSIM_SWEEP_OUT") {
            std::fs::write(format!("{dir}/sweep_{name}.csv"), &csv).unwrap();
        }
    }
}

/// The sweep as the CLI's CSV prints it (header, then one row per λ/L), for the printed figures.
fn table(points: &[shipsim::timesim::SweepPoint]) -> String {
    let header = "lambda_over_l,heave_pos,heave_neg,pitch_pos,pitch_neg,heave_rao,pitch_rao";
    let mut s = format!("{header}\n");
    for p in points {
        // The columns by name from the point's serde form (each an f64, printed as `{}`).
        let v = serde_json::to_value(p).expect("a sweep point serialises");
        let row: Vec<String> = header
            .split(',')
            .map(|k| v[k].as_f64().expect("numeric column").to_string())
            .collect();
        s += &row.join(",");
        s.push('\n');
    }
    s
}
