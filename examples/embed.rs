//! Embedding shipsim: load a hull, RAOs at three wavelengths, then the paper's nonlinear run at
//! λ/L = 2.4 with a custom observer that collects the wetted volume. Run with
//! `cargo run --release --example embed`.

use shipsim::prelude::*;
use std::ops::ControlFlow;

/// Collects the instantaneous wetted volume [m³] of every step.
struct WettedVolume(Vec<f64>);

impl Observer for WettedVolume {
    fn observe(&mut self, s: &StepSample) -> Result<ControlFlow<()>, ObserverError> {
        self.0.push(s.wetted_volume);
        Ok(ControlFlow::Continue(()))
    }
}

fn main() -> Result<(), Error> {
    let hull =
        Hull::from_toml_file(concat!(env!("CARGO_MANIFEST_DIR"), "/hulls/tanker.toml").as_ref())?;
    let ship = ShipModel::from_hull(&hull)?;
    let waves = [0.8, 1.2, 2.4].map(WaveFrequency::LengthRatio);
    for (w, r) in waves.iter().zip(ship.rao(&waves, hull.speed)?) {
        println!(
            "{w}: heave {:.3} m/m, pitch {:.3} (per kζa)",
            r.heave_rao(),
            r.pitch_rao()
        );
    }
    let mut volume = WettedVolume(Vec::new());
    let s = Simulation::regular(WaveFrequency::LengthRatio(2.4)).run(&ship, &mut [&mut volume])?;
    let (min, max) = volume
        .0
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    println!(
        "nonlinear λ/L = 2.4: heave +{:.3}/−{:.3} m, pitch +{:.4}/−{:.4} rad ({} periods)",
        s.heave.positive_peak,
        s.heave.negative_peak,
        s.pitch.positive_peak,
        s.pitch.negative_peak,
        s.periods_analysed
    );
    println!(
        "wetted volume {min:.0} … {max:.0} m³ over {} steps",
        volume.0.len()
    );
    Ok(())
}
