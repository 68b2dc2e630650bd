//! State-space radiation (docs/theory.md §6.3 item 6) on the paper's two ships at their Table 1 speeds:
//! the fitted K̂^(m) against the convolution's own transforms (order, error, stability,
//! passivity), and the linear responses of the two memory models compared.
//! `cargo test --release -p shipsim --test validation state_space_ships -- --nocapture`.

use num_complex::Complex64;
use shipsim::timesim::kernels::OMEGA_MAX_NONDIM;
use shipsim::timesim::model::MemoryKernels;
use shipsim::timesim::nalgebra::Vector2;
use shipsim::timesim::state_space::{FitOptions, StateSpaceRadiation};
use shipsim::timesim::ShipModel;

fn ship(name: &str) -> ShipModel {
    crate::strip_common::ship_model(name)
}

#[test]
fn ships_fit_is_stable_passive_and_accurate() {
    for name in ["tanker", "containership"] {
        let s = ship(name);
        let hull = s.hull();
        let dt = 0.05;
        let kernels = s.kernels(hull.speed, dt, None).unwrap();
        let band = OMEGA_MAX_NONDIM * (hull.g / hull.lpp).sqrt();
        let t = std::time::Instant::now();
        let ss = match StateSpaceRadiation::from_kernels(&kernels, band, &FitOptions::default()) {
            Ok(ss) => ss,
            Err(e) => panic!("{name}: {e}"),
        };
        println!("{name}: fit in {:.2?}: {:?}", t.elapsed(), ss.report);
        let r = &ss.report;
        // Stable subsystems, passive within the documented tolerance, each fit within the error
        // it reports meeting (the fit's own acceptance rules; the independent check is the
        // response comparison below).
        assert!(r.passive && r.max_pole_real_part < 0.0 && r.max_pole_dt <= 1.0);
        assert!(r.errors.iter().all(|&e| e <= r.tolerance));
        // Response to the strip-theory excitation over the band of a JONSWAP Tp = 12 s sea
        // ([0.5, 3]·ωp), with the two memory models in the same linear equations of motion:
        // x̂ = Z⁻¹X, Z = −ω²(M + A∞) + iωB∞ + C + C^R + iωẐ^v + Ẑ^d.
        let conv = MemoryKernels::from_radiation_kernels(&kernels, dt).unwrap();
        let wp = 2.0 * std::f64::consts::PI / 12.0;
        let omegas: Vec<f64> = (0..=60)
            .map(|k| wp * (0.5 + 2.5 * k as f64 / 60.0))
            .collect();
        let fr = s.strip().frequency_response(&omegas, hull.speed).unwrap();
        let (m, c) = (s.strip().mass_matrix(), s.strip().restoring());
        let c64 = |x: f64| Complex64::new(x, 0.0);
        let (mut worst, mut peak) = ([0.0f64; 2], [0.0f64; 2]);
        for f in &fr {
            let w = f.omega_e;
            let iw = Complex64::new(0.0, w);
            let base = (m + kernels.added_mass_inf).map(|x| c64(-w * w * x))
                + kernels.damping_inf.map(|x| iw * x)
                + (c + kernels.restoring).map(c64);
            let x = Vector2::new(f.excitation[0], f.excitation[1]);
            let (zv, zd) = conv.transforms(w);
            let (sv, sd) = ss.transforms(w);
            let xc = (base + zv * iw + zd).try_inverse().unwrap() * x;
            let xs = (base + sv * iw + sd).try_inverse().unwrap() * x;
            for k in 0..2 {
                worst[k] = worst[k].max((xs[k] - xc[k]).norm());
                peak[k] = peak[k].max(xc[k].norm());
            }
        }
        let rel = [worst[0] / peak[0], worst[1] / peak[1]];
        println!(
            "{name}: state-space vs convolution RAO over [0.5, 3]ωp (Tp 12 s): heave {:.2e}, pitch {:.2e} of the peak",
            rel[0], rel[1]
        );
        // The 1% RMS agreement of the histories needs the RAOs to agree to better than
        // that where the response has energy; 1% of the peak RAO is the bound used here.
        assert!(rel[0] < 0.01 && rel[1] < 0.01);
    }
}
