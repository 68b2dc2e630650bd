//! Linear run in an irregular head sea (docs/theory.md §9, V16): tanker at its Table 1 speed in a
//! Pierson–Moskowitz sea Hs = 4 m, Tp = 10 s, 200 components, 3 h, started from rest with the
//! tanh ramp. The sample variance of heave and pitch after the ramp is compared with the
//! frequency-domain prediction `m0 = Σ |ξ(ω_n)/ζa|² a_n²/2` from the strip-theory RAOs at the
//! component frequencies (independent of the time-domain code).
//! `cargo test --release -p shipsim --test validation timedomain_irregular -- --nocapture`.

use shipsim::timesim::WaveFrequency;
use std::path::Path;

use shipsim::hydro_coeffs::hull::Hull;
use shipsim::hydro_coeffs::strip::StripOptions;
use shipsim::timesim::hydrostatics::HydrostaticsMode;
use shipsim::timesim::observe::{MemoryRecorder, Observer};
use shipsim::timesim::wave::{IrregularOptions, Spectrum, Wave};
use shipsim::timesim::{ShipModel, Simulation, WaveSpec};

#[test]
fn irregular_sea_variance_matches_spectral_prediction() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("hulls/tanker.toml");
    let hull = Hull::from_toml_file(&path).unwrap();
    let ship = ShipModel::new(&hull, &StripOptions::default()).unwrap();
    let mut sim = Simulation::regular(WaveFrequency::LengthRatio(1.0))
        .with_speed(hull.speed)
        .with_hydrostatics(HydrostaticsMode::Linear);
    sim.wave = WaveSpec::Irregular {
        spectrum: Spectrum::PiersonMoskowitz { hs: 4.0, tp: 10.0 },
        options: IrregularOptions::default(),
    };
    let t = std::time::Instant::now();
    let prepared = sim.prepare(&ship).unwrap();
    let comps = match &prepared.wave {
        Wave::Irregular(w) => w.components.clone(),
        _ => unreachable!(),
    };
    // The strip-theory responses at the component frequencies (computed once in `prepare`).
    let fr = &prepared.responses;
    assert_eq!(fr.len(), comps.len());
    let m0 = |k: usize| -> f64 {
        comps
            .iter()
            .zip(fr.iter())
            .map(|(c, r)| 0.5 * (r.motion[k].norm() * c.amplitude).powi(2))
            .sum()
    };
    let (m0_heave, m0_pitch) = (m0(0), m0(1));
    let mut rec = MemoryRecorder::default();
    let summary = prepared.run(&mut [&mut rec as &mut dyn Observer]).unwrap();
    let wall = t.elapsed();
    let ramp_end = prepared.options.ramp_time * 3.0; // tanh(3) = 0.995
    let after: Vec<_> = rec.samples.iter().filter(|s| s.time > ramp_end).collect();
    let n = after.len() as f64;
    let var = |f: &dyn Fn(&shipsim::timesim::StepSample) -> f64| {
        let mean = after.iter().map(|s| f(s)).sum::<f64>() / n;
        after.iter().map(|s| (f(s) - mean).powi(2)).sum::<f64>() / n
    };
    let (vh, vp) = (var(&|s| s.heave), var(&|s| s.pitch));
    let (eh, ep) = (vh / m0_heave - 1.0, vp / m0_pitch - 1.0);
    println!(
        "tanker, PM Hs 4 m Tp 10 s, {} components, {:.0} s at dt {:.4} s ({} steps, {wall:.1?} incl. set-up): \
         heave variance {vh:.4} m² vs m0 {m0_heave:.4} ({:+.1}%), pitch {vp:.3e} rad² vs {m0_pitch:.3e} ({:+.1}%), 2√m0 heave {:.3} m",
        comps.len(),
        summary.duration,
        summary.dt,
        summary.steps,
        100.0 * eh,
        100.0 * ep,
        2.0 * m0_heave.sqrt()
    );
    // 3 h ≈ 1000 mean periods; but the 200 unequally spaced components are only ~0.008 rad/s
    // apart, so cross terms average out only over ~13 beat periods (2π/Δω ≈ 800 s) in 3 h:
    // relative sampling error of the variance of order 1/√13·… ≈ 5–10%. Tolerance 12%.
    assert!(eh.abs() < 0.12 && ep.abs() < 0.12);
}
