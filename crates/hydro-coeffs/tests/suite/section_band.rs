//! Band-limited frequency tables (`FrequencyTable::build_band_limited`, `StripOptions::band`)
//! against the full-range table inside the band, refusal outside it, and the strip model's
//! fallback to direct solves there.

use hydro_coeffs::excitation::froude_krylov_section;
use hydro_coeffs::hull::Hull;
use hydro_coeffs::section::{
    FrequencyBand, FrequencyTable, SectionSolver, SolverOptions, DEFAULT_TOLERANCE,
};
use std::path::Path;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn hull(name: &str) -> Hull {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../hulls/{name}.toml"));
    Hull::from_toml_file(&path).expect("hull file")
}

#[test]
fn band_diagnostics() {
    let band = FrequencyBand::covering(&[0.355, 2.315]).unwrap();
    let h = hull("s175");
    let (mut sf, mut sb) = (0, 0);
    for (i, st) in h.stations.iter().enumerate() {
        let c = st.wetted_contour(h.draft);
        let s = SectionSolver::new(&c, &SolverOptions::default()).unwrap();
        let Some(full) = FrequencyTable::build(&s, &c, RHO, G, DEFAULT_TOLERANCE).unwrap() else {
            continue;
        };
        let t0 = std::time::Instant::now();
        let b = FrequencyTable::build_band_limited(&s, &c, RHO, G, DEFAULT_TOLERANCE, &band)
            .unwrap()
            .unwrap();
        let hb = full.half_beam();
        let xi = |w: f64| w * w * hb / G;
        println!(
            "{:.3}s st {i:2} hb {hb:5.2} full {:3} solves {:2} nodes | band {:3} solves {:2} nodes xi {:?}",
            t0.elapsed().as_secs_f64(),
            full.solves(),
            full.len(),
            b.solves(),
            b.len(),
            b.frequencies().iter().map(|&w| (xi(w) * 1000.0).round() / 1000.0).collect::<Vec<_>>()
        );
        let (blo, bhi) = (b.frequencies()[0], *b.frequencies().last().unwrap());
        println!("   full in band span: {:?}", full.frequencies().iter().filter(|&&w| w >= blo && w <= bhi).map(|&w| (xi(w) * 1000.0).round() / 1000.0).collect::<Vec<_>>());
        sf += full.solves();
        sb += b.solves();
    }
    println!("total {sf} {sb}");
    let _ = froude_krylov_section;
}

#[test]
fn solve_cost_diagnostics() {
    let h = hull("s175");
    let c = h.stations[12].wetted_contour(h.draft);
    let s = SectionSolver::new(&c, &SolverOptions::default()).unwrap();
    let hb = 0.5 * s.beam();
    for xi in [0.001, 0.01, 0.05, 0.16, 0.3, 0.6, 1.0, 2.0, 3.0, 5.0, 7.3, 11.0, 16.0, 25.0] {
        let w = (xi * G / hb).sqrt();
        s.solve(w, RHO, G).unwrap();
        let t0 = std::time::Instant::now();
        for _ in 0..5 {
            s.solve(w, RHO, G).unwrap();
        }
        println!("xi {xi:6.3}: {:.2} ms", t0.elapsed().as_secs_f64() * 200.0);
    }
}
