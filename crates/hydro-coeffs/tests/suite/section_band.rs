//! Band-limited frequency tables (`FrequencyTable::build_band_limited`, `StripOptions::band`):
//! against the full-range table and direct solves inside the band, refusal outside it, the
//! strip model's direct solve there, and the binary form.

use hydro_coeffs::excitation::froude_krylov_section;
use hydro_coeffs::hull::Hull;
use hydro_coeffs::section::{
    FrequencyBand, FrequencyTable, SectionSolver, SolverOptions, DEFAULT_TOLERANCE,
};
use hydro_coeffs::strip::{StripModel, StripOptions};
use std::path::Path;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn hull(name: &str) -> Hull {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../hulls/{name}.toml"));
    Hull::from_toml_file(&path).expect("hull file")
}

/// The S-175 `rao` run of the issue: λ/L 0.3–3.0 at 20 kn, ω_e 0.355–2.315 rad/s.
fn s175_band() -> FrequencyBand {
    FrequencyBand::covering(&[0.355, 2.315]).unwrap()
}

fn tables(
    hull: &Hull,
    station: usize,
    band: &FrequencyBand,
) -> (SectionSolver, Vec<[f64; 2]>, FrequencyTable, FrequencyTable) {
    let contour = hull.stations[station].wetted_contour(hull.draft);
    let solver = SectionSolver::new(&contour, &SolverOptions::default()).unwrap();
    let full = FrequencyTable::build(&solver, &contour, RHO, G, DEFAULT_TOLERANCE)
        .unwrap()
        .expect("wetted");
    let banded =
        FrequencyTable::build_band_limited(&solver, &contour, RHO, G, DEFAULT_TOLERANCE, band)
            .unwrap()
            .expect("wetted");
    (solver, contour, full, banded)
}

#[test]
fn band_table_matches_full_table_and_direct_solves_inside_the_band() {
    // Off-node frequencies across the band, ends included, on a stern, midship and bow section
    // of the S-175 and the tanker's midship and a bow section. Errors in the table's own
    // measures (module docs of section::table): a33 against the section's max|a33| (the full
    // table's nodes), b33 against max(peak b33, ω·max|a33|), the diffraction integral at k = K
    // and K/4 as a force against the long-wave force. Each table accepts an interval when the
    // midpoint error is below DEFAULT_TOLERANCE = 1e-3; the estimate at a midpoint is not a
    // bound everywhere in the interval and two tables each within it can differ by twice it:
    // hence 3e-3, the bound of the full table's own test against direct solves.
    let band = s175_band();
    let omegas: Vec<f64> = (0..=40)
        .map(|i| band.lo() * (band.hi() / band.lo()).powf(i as f64 / 40.0))
        .collect();
    for (name, stations) in [("s175", &[1usize, 12, 21][..]), ("tanker", &[20, 37][..])] {
        let h = hull(name);
        for &station in stations {
            let (solver, contour, full, banded) = tables(&h, station, &band);
            let scale_a = full
                .frequencies()
                .iter()
                .map(|&w| full.interpolate(w).unwrap().0.abs())
                .fold(0.0, f64::max);
            let b_peak = full
                .frequencies()
                .iter()
                .map(|&w| full.interpolate(w).unwrap().1)
                .fold(0.0, f64::max);
            let f0 = froude_krylov_section(&contour, 0.0).abs();
            let (mut vs_full, mut vs_direct) = ([0.0f64; 3], [0.0f64; 3]);
            for &w in &omegas {
                let (a, b) = banded.interpolate(w).expect("inside the band");
                let (af, bf) = full.interpolate(w).unwrap();
                let direct = solver.solve(w, RHO, G).unwrap();
                let sb = b_peak.max(w * scale_a);
                let kk = w * w / G;
                let (mut df, mut dd) = (0.0f64, 0.0f64);
                for k in [kk, 0.25 * kk] {
                    let t = banded.diffraction_integral(w, k).unwrap();
                    let tf = full.diffraction_integral(w, k).unwrap();
                    let d = direct.contour_integral(|_, z, _, nz| (nz * (k * z).exp()).into());
                    df = df.max((t - tf).norm() * (kk * k).sqrt() / f0);
                    dd = dd.max((t - d).norm() * (kk * k).sqrt() / f0);
                }
                for (e, v) in
                    vs_full
                        .iter_mut()
                        .zip([(a - af).abs() / scale_a, (b - bf).abs() / sb, df])
                {
                    *e = e.max(v);
                }
                for (e, v) in vs_direct.iter_mut().zip([
                    (a - direct.added_mass).abs() / scale_a,
                    (b - direct.damping).abs() / sb,
                    dd,
                ]) {
                    *e = e.max(v);
                }
            }
            println!(
                "{name} station {station}: band table {} solves (full {}); vs full a33 {:.1e} \
                 b33 {:.1e} diffraction {:.1e}; vs direct {:.1e} {:.1e} {:.1e}",
                banded.solves(),
                full.solves(),
                vs_full[0],
                vs_full[1],
                vs_full[2],
                vs_direct[0],
                vs_direct[1],
                vs_direct[2]
            );
            assert!(
                vs_full.iter().chain(&vs_direct).all(|&e| e < 3e-3),
                "{name} station {station}"
            );
            assert!(banded.solves() < full.solves(), "{name} station {station}");
        }
    }
}

#[test]
fn band_table_refuses_frequencies_outside_the_band() {
    let h = hull("s175");
    let band = s175_band();
    let (_, _, _, t) = tables(&h, 12, &band);
    assert_eq!(t.band(), Some(band));
    assert_eq!((t.min_omega(), t.max_omega()), (band.lo(), band.hi()));
    for w in [band.lo(), 1.0, band.hi()] {
        assert!(t.interpolate(w).is_some() && t.diffraction_integral(w, 0.1).is_some());
    }
    // Just outside either end, far outside, ω = ∞: None, never an extrapolation (the margin
    // nodes beyond the ends are there for the stencil only).
    let below = band.lo() * (1.0 - 1e-12);
    let above = band.hi() * (1.0 + 1e-12);
    for w in [below, above, 0.01, 10.0, f64::INFINITY] {
        assert!(t.interpolate(w).is_none(), "ω = {w}");
        assert!(t.diffraction_integral(w, 0.1).is_none(), "ω = {w}");
    }
    // This band stays below the asymptotic branch: all nodes finite, a33∞ still exact.
    assert!(t.frequencies().iter().all(|w| w.is_finite()));
    // Nothing above the band is solved (no upper stencil margin: the top node is the band's
    // upper end, to the rounding of ω → ξ → ω); one margin node lies below its lower end.
    let nodes = t.frequencies();
    let top = nodes[nodes.len() - 1];
    assert!((top / band.hi() - 1.0).abs() < 1e-12, "top node {top}");
    assert!(nodes[0] < band.lo() && nodes[1] >= band.lo() * (1.0 - 1e-12));
    let solver = SectionSolver::new(
        &h.stations[12].wetted_contour(h.draft),
        &SolverOptions::default(),
    )
    .unwrap();
    assert_eq!(t.added_mass_inf(), solver.added_mass_inf(RHO));
    // The full-range table has no band and covers ω = ∞.
    let (_, _, full, _) = tables(&h, 12, &band);
    assert_eq!((full.band(), full.max_omega()), (None, f64::INFINITY));
}

#[test]
fn band_reaching_the_asymptotic_branch_ends_at_infinity() {
    // A band up to ω = ∞ (or past ξ = MAX_XI) keeps the full table's high-frequency end: the
    // ω = ∞ node and the tail, identical nodes there.
    let h = hull("s175");
    let band = FrequencyBand::new(1.0, f64::INFINITY).unwrap();
    let (solver, _, full, t) = tables(&h, 12, &band);
    let (a, b) = t.interpolate(f64::INFINITY).unwrap();
    assert_eq!((a, b), (full.added_mass_inf(), 0.0));
    // The table's ω = ∞ node is the solver's own ω = ∞ solve: equal but for rounding.
    assert!((a - solver.added_mass_inf(RHO)).abs() < 1e-9 * a.abs());
    assert!(t.interpolate(0.99).is_none() && t.interpolate(30.0).is_some());
    assert_eq!(t.frequencies().last(), Some(&f64::INFINITY));
    assert!(t.solves() < full.solves());
    // Bands far up the asymptotic branch (the CLI accepts λ/L = 1e-9) or a single frequency
    // still give a usable table.
    let c = [[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]];
    let box_solver = SectionSolver::new(&c, &SolverOptions::default()).unwrap();
    for (lo, hi) in [
        (1e10, 2e10),
        (1e300, f64::INFINITY),
        (1e-300, 1e-300),
        (2.0, 2.0),
    ] {
        let band = FrequencyBand::new(lo, hi).unwrap();
        let t = FrequencyTable::build_band_limited(&box_solver, &c, RHO, G, 1e-3, &band)
            .unwrap()
            .unwrap();
        if lo > 1e-3 {
            let (a, b) = t.interpolate(lo).expect("inside the band");
            assert!(a.is_finite() && b.is_finite() && b >= 0.0, "[{lo}, {hi}]");
        }
    }
}

#[test]
fn band_table_binary_form_round_trips() {
    let h = hull("s175");
    let (_, _, _, t) = tables(&h, 12, &s175_band());
    let mut bytes = Vec::new();
    t.encode(&mut bytes);
    let mut rest = &bytes[..];
    assert_eq!(
        FrequencyTable::decode_band_limited(&mut rest).as_ref(),
        Some(&t)
    );
    assert!(rest.is_empty());
    for cut in [bytes.len() - 8, bytes.len() - 1] {
        assert!(FrequencyTable::decode_band_limited(&mut &bytes[..cut]).is_none());
    }
    // Read as a full-range table, it is not the band-limited table (the band trailer is left).
    let mut rest = &bytes[..];
    let as_full = FrequencyTable::decode(&mut rest).unwrap();
    assert_eq!((as_full.band(), rest.len()), (None, 32));
}

#[test]
fn strip_model_solves_directly_outside_its_band() {
    // Inside the band the coefficients come from the band-limited tables (within the table
    // tolerance of a solve per frequency: 3e-3 of the largest coefficient, as above); outside
    // it every section is solved directly, exactly as with `direct_solves`.
    let h = hull("s175");
    let band = s175_band();
    let banded = StripModel::new(
        &h,
        &StripOptions {
            band: Some(band),
            ..StripOptions::default()
        },
    )
    .unwrap();
    let direct = crate::support::direct_solve_model(&h);
    let u = 10.0;
    for w in [0.2, 3.0] {
        assert_eq!(
            banded.coefficients(w, u).unwrap(),
            direct.coefficients(w, u).unwrap(),
            "ω_e = {w} outside the band"
        );
    }
    for w in [band.lo(), 0.8, 1.7, band.hi()] {
        let (a, b) = banded.coefficients(w, u).unwrap();
        let (ad, bd) = direct.coefficients(w, u).unwrap();
        let ea = (a - ad).abs().max() / ad.abs().max();
        let eb = (b - bd).abs().max() / bd.abs().max();
        assert!(ea < 3e-3 && eb < 3e-3, "ω_e = {w}: {ea:.1e} {eb:.1e}");
    }
    assert!(banded
        .frequency_tables()
        .unwrap()
        .iter()
        .flatten()
        .all(|t| t.band() == Some(band)));
}

#[test]
fn band_tables_do_not_fit_a_full_range_model() {
    // Tables are checked against the model's band when given back (the model cache's path):
    // band-limited tables never serve a full-range model, nor full-range tables a band model.
    let h = hull("s175");
    let band = StripOptions {
        band: Some(s175_band()),
        ..StripOptions::default()
    };
    let banded = StripModel::new(&h, &band).unwrap();
    let band_tables = banded.frequency_tables().unwrap().to_vec();
    let err = StripModel::with_frequency_tables(&h, &StripOptions::default(), band_tables.clone())
        .unwrap_err();
    assert!(err.to_string().contains("band"), "{err}");
    assert!(StripModel::with_frequency_tables(&h, &band, band_tables).is_ok());
    let full = StripModel::new(&h, &StripOptions::default()).unwrap();
    let full_tables = full.frequency_tables().unwrap().to_vec();
    assert!(StripModel::with_frequency_tables(&h, &band, full_tables).is_err());
}

#[test]
fn band_for_a_run_is_full_range_where_it_reaches_the_asymptotic_branch() {
    // The S-175 run of the issue (ω_e 0.355–2.315 rad/s, ξ ≤ 7.3 on the widest section) is
    // band-limited; the peer case at 5 kn (ω_e up to 5.7 rad/s, ξ ≈ 40 on the widest section)
    // would end at ω = ∞ on most sections and takes the full-range tables.
    let h = hull("s175");
    assert_eq!(
        StripOptions::band_for(&h, &[0.355, 1.0, 2.315]).unwrap(),
        Some(s175_band())
    );
    assert_eq!(StripOptions::band_for(&h, &[0.108, 5.73]).unwrap(), None);
    // The peer case at 0 kn (ω_e up to 3.15 rad/s, ξ ≈ 13 > BAND_TOP_XI on the widest
    // section) takes the full-range tables too, which the other speeds share.
    assert_eq!(StripOptions::band_for(&h, &[0.108, 3.15]).unwrap(), None);
    assert!(StripOptions::band_for(&h, &[]).is_err());
    assert!(StripOptions::band_for(&h, &[1.0, -1.0]).is_err());
    // The rule is the table's own: the widest section's band table ends at ω = ∞ exactly then.
    let widest = 0.5 * 25.4;
    assert!(!s175_band().reaches_asymptotic_branch(widest, G));
    assert!(FrequencyBand::covering(&[0.108, 5.73])
        .unwrap()
        .reaches_asymptotic_branch(widest, G));
}
