//! The per-section frequency table (`section::FrequencyTable`) against direct close-fit solves at
//! frequencies between its nodes, and the strip-level RAOs with the table against the RAOs with a
//! solve at every frequency (`StripOptions::direct_solves`).

use hydro_coeffs::excitation::froude_krylov_section;
use hydro_coeffs::hull::Hull;
use hydro_coeffs::section::{
    FrequencyTable, SectionSolver, SolverOptions, DEFAULT_TOLERANCE, MAX_XI, MIN_XI,
};
use hydro_coeffs::strip::{StripModel, StripOptions};
use std::path::Path;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn s175() -> Hull {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls/s175.toml");
    Hull::from_toml_file(&path).expect("hulls/s175.toml")
}

/// Errors of the table at frequencies off its nodes, in the scales of its error control
/// (a33: max|a33|; b33: max(max b33, ω max|a33|); diffraction: the section's long-wave force),
/// over `xis` (ξ = K b/2), the diffraction integral at the wave numbers `k_ratios` × K.
fn errors(station: usize, xis: &[f64], k_ratios: &[f64]) -> (f64, f64, f64, usize) {
    let hull = s175();
    let contour = hull.stations[station].wetted_contour(hull.draft);
    let solver = SectionSolver::new(&contour, &SolverOptions::default()).expect("solver");
    let table = FrequencyTable::build(&solver, &contour, RHO, G, DEFAULT_TOLERANCE)
        .expect("table")
        .expect("wetted");
    let hb = 0.5 * solver.beam();
    let nodes = table.frequencies();
    let scale_a = solver.added_mass_inf(RHO).abs().max(
        nodes
            .iter()
            .filter(|w| w.is_finite())
            .map(|&w| solver.solve(w, RHO, G).unwrap().added_mass.abs())
            .fold(0.0, f64::max),
    );
    let (mut ea, mut eb, mut ed) = (0.0f64, 0.0f64, 0.0f64);
    let b_peak = nodes
        .iter()
        .filter(|w| w.is_finite())
        .map(|&w| table.interpolate(w).unwrap().1)
        .fold(0.0, f64::max);
    let f0 = froude_krylov_section(&contour, 0.0);
    for &xi in xis {
        let w = (xi * G / hb).sqrt();
        let direct = solver.solve(w, RHO, G).unwrap();
        let (a, b) = table.interpolate(w).expect("inside the table");
        ea = ea.max((a - direct.added_mass).abs() / scale_a);
        eb = eb.max((b - direct.damping).abs() / b_peak.max(w * scale_a));
        let kk = w * w / G;
        for k in k_ratios.iter().map(|r| r * kk) {
            let d = direct.contour_integral(|_, z, _, nz| (nz * (k * z).exp()).into());
            let t = table.diffraction_integral(w, k).unwrap();
            ed = ed.max((t - d).norm() * (kk * k).sqrt() / f0);
        }
    }
    (ea, eb, ed, table.solves())
}

/// The tables of a midship (12) and a fine bow (21) section against direct solves at `count`
/// off-node ξ = K b/2 in the solved range (geometric, not aligned with the lattice), the
/// diffraction integral at `k_ratios` × K; each error below `bound`.
fn check_between_nodes(count: usize, k_ratios: &[f64], bound: f64) {
    let xis: Vec<f64> = (0..count)
        .map(|i| {
            let u = i as f64 / (count - 1) as f64;
            MIN_XI * 1.37 * (MAX_XI / MIN_XI / 1.37).powf(u) * 0.97
        })
        .collect();
    for station in [12, 21] {
        let (ea, eb, ed, solves) = errors(station, &xis, k_ratios);
        println!(
            "S-175 station {station}: table of {solves} solves; at {count} frequencies (ξ \
             {:.1e}..{:.1}), k/K {k_ratios:?}: max error a33 {ea:.2e}, b33 {eb:.2e}, \
             diffraction {ed:.2e}",
            xis[0],
            xis[count - 1]
        );
        assert!(ea < bound && eb < bound && ed < bound, "station {station}");
    }
}

#[test]
fn table_matches_direct_solves_between_nodes() {
    // The error control bisects until the four-point interpolant predicts each new midpoint
    // within DEFAULT_TOLERANCE = 1e-3 of its scale (the diffraction integral checked at k = K
    // and K/4). Here the diffraction integral is also checked at k = K/2 and K/10, which the
    // control does not see, and the estimate at a midpoint is not a bound everywhere in the
    // interval: hence 3× the tolerance. (At K/10 these 14 frequencies miss a 4.2e-3 excursion
    // of station 12 at ξ ≈ 17: see the next test.)
    check_between_nodes(14, &[1.0, 0.5, 0.1], 3e-3);
}

#[test]
fn table_matches_direct_solves_densely_where_the_control_measures() {
    // As above at 40 frequencies (ξ 1.3e-3 … 29), the diffraction integral at k = K, K/2 and
    // K/4: the range of k/K the error control spans (it measures K and K/4); 3× its tolerance
    // as above. (At k = K/10, outside that range, these 40 frequencies find 4.2e-3 on station
    // 12 at ξ ≈ 17, which the 14 of the test above miss: docs/theory.md §2.8, "The diffraction
    // integral at low k/K"; measuring K/10 in the control too was measured at +25–35 % of a
    // cold model build and not taken.)
    check_between_nodes(40, &[1.0, 0.5, 0.25], 3e-3);
}

#[test]
fn table_tail_towards_the_infinite_frequency_limit() {
    // Above MAX_XI nothing is solved: the last interval interpolates towards the exact ω = ∞
    // limits (a33∞, b33 = 0, ψ∞). Measured against direct solves at ξ = 20 and 30 (2.5× MAX_XI
    // at most, to keep the direct solves cheap). The tail is accepted on its parent interval's
    // test only, so the bound is the looser 1 %; the figures printed are what it really is.
    let (ea, eb, ed, _) = errors(12, &[1.7 * MAX_XI, 2.5 * MAX_XI], &[1.0, 0.5, 0.1]);
    println!("S-175 station 12 tail: a33 {ea:.2e}, b33 {eb:.2e}, diffraction {ed:.2e}");
    assert!(ea < 1e-2 && eb < 1e-2 && ed < 1e-2);
    // A shallow stern section (T/(b/2) = 0.5), where b33 decays slowly (≈ ξ^−0.6) and the power
    // law fitted below MAX_XI is the least accurate, at 1.5·MAX_XI = 45: measured a33 1.3e-3,
    // b33 and diffraction 4.4e-3 (of the section's peak damping and long-wave force); bound 5 %,
    // the error measured at 3.75·MAX_XI when the table stopped at ξ = 8 (3.4e-2).
    let (ea, eb, ed, _) = errors(1, &[1.5 * MAX_XI], &[1.0, 0.5, 0.1]);
    println!("S-175 station 1 tail: a33 {ea:.2e}, b33 {eb:.2e}, diffraction {ed:.2e}");
    assert!(ea < 1e-2 && eb < 5e-2 && ed < 5e-2);
}

#[test]
fn table_rejects_bad_tolerance_and_skips_dry_sections() {
    let c = [[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]];
    let s = SectionSolver::new(&c, &SolverOptions::default()).unwrap();
    for tol in [0.0, -1.0, f64::NAN] {
        assert!(FrequencyTable::build(&s, &c, RHO, G, tol).is_err());
    }
    let dry = SectionSolver::new(&[], &SolverOptions::default()).unwrap();
    assert!(FrequencyTable::build(&dry, &[], RHO, G, 1e-3)
        .unwrap()
        .is_none());
    let t = FrequencyTable::build(&s, &c, RHO, G, 1e-3)
        .unwrap()
        .unwrap();
    assert!(t.interpolate(0.5 * t.min_omega()).is_none());
    assert!(t.interpolate(f64::NAN).is_none());
    // ω = ∞ gives the exact limit.
    let (a, b) = t.interpolate(f64::INFINITY).unwrap();
    assert!((a - s.added_mass_inf(RHO)).abs() < 1e-9 * a.abs() && b == 0.0);
}

#[test]
fn rao_with_table_matches_direct_solves() {
    // S-175 at 20 kn, λ/L 0.4–3: the RAOs from interpolated coefficients and diffraction against
    // a solve per frequency. 0.5 % of the long-wave RAO (heave 1, pitch ~1): five times the
    // interpolation tolerance, for the amplification of coefficient errors near the resonance.
    let hull = s175();
    let table = StripModel::new(&hull, &StripOptions::default()).unwrap();
    let direct = crate::support::direct_solve_model(&hull);
    let omegas: Vec<f64> = (0..12)
        .map(|i| {
            let lambda = hull.lpp * (0.4 + 2.6 * i as f64 / 11.0);
            (2.0 * std::f64::consts::PI * G / lambda).sqrt()
        })
        .collect();
    let u = 20.0 * 0.514444;
    let rt = table.frequency_response(&omegas, u).unwrap();
    let rd = direct.frequency_response(&omegas, u).unwrap();
    let (mut eh, mut ep) = (0.0f64, 0.0f64);
    for (t, d) in rt.iter().zip(&rd) {
        eh = eh.max((t.motion[0] - d.motion[0]).norm());
        ep = ep.max((t.motion[1] - d.motion[1]).norm() / d.wavenumber);
    }
    println!("S-175 20 kn: max |Δ heave RAO| {eh:.2e}, max |Δ pitch RAO| {ep:.2e}");
    assert!(eh < 5e-3 && ep < 5e-3);
}

#[test]
fn table_binary_form_round_trips_and_rejects_damage() {
    // The model cache's form: read back bit for bit (PartialEq on every f64), and a truncated or
    // structurally inconsistent encoding is refused rather than trusted.
    let c = [[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]];
    let s = SectionSolver::new(&c, &SolverOptions::default()).unwrap();
    let t = FrequencyTable::build(&s, &c, RHO, G, DEFAULT_TOLERANCE)
        .unwrap()
        .unwrap();
    let mut bytes = Vec::new();
    t.encode(&mut bytes);
    let mut rest = &bytes[..];
    assert_eq!(FrequencyTable::decode(&mut rest).as_ref(), Some(&t));
    assert!(rest.is_empty(), "decode left {} bytes", rest.len());
    for cut in [0, 7, 8, bytes.len() / 2, bytes.len() - 1] {
        assert!(
            FrequencyTable::decode(&mut &bytes[..cut]).is_none(),
            "cut at {cut}"
        );
    }
    // A node count that no longer matches the other arrays (the first count, of `v`, at byte 32).
    let mut bad = bytes.clone();
    bad[32] -= 1;
    assert!(FrequencyTable::decode(&mut &bad[..]).is_none());
}
