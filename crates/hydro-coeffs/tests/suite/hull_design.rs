//! The generated tanker and containership reproduce the paper's Table 1 (docs/theory.md §11), and the
//! form generator has the shape features the brief asks for (parallel body / flare, deck height).

use std::path::{Path, PathBuf};

use hydro_coeffs::hull::design::{self, FormParameters};
use hydro_coeffs::hull::{Hull, HullError};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

struct Table1 {
    file: &'static str,
    lpp: f64,
    beam: f64,
    draft: f64,
    volume: f64,
    cb: f64,
    lcb: f64,
    kg: f64,
    kyy: f64,
    speed_knots: f64,
}

// Paper Table 1 (docs/theory.md §11). Containership Cb = ∇/(LBT) = 0.595 (the printed 0.598 disagrees
// with its own ∇, issue 3).
const SHIPS: [Table1; 2] = [
    Table1 {
        file: "containership.toml",
        lpp: 270.0,
        beam: 32.2,
        draft: 10.85,
        volume: 56_097.0,
        cb: 0.595,
        lcb: -10.12,
        kg: 13.49,
        kyy: 66.96,
        speed_knots: 24.5,
    },
    Table1 {
        file: "tanker.toml",
        lpp: 168.56,
        beam: 28.0,
        draft: 10.9,
        volume: 42_596.0,
        cb: 0.828,
        lcb: 1.66,
        kg: 8.956,
        kyy: 45.85,
        speed_knots: 14.0,
    },
];

#[test]
fn paper_ships_reproduce_table_1_within_half_a_percent() {
    for s in SHIPS {
        let hull = Hull::from_toml_file(&repo().join("hulls").join(s.file)).unwrap();
        let h = hull.hydrostatics();
        let rel = |a: f64, b: f64| (a - b) / b;
        let errs = [
            ("Lpp", h.lpp, s.lpp, rel(h.lpp, s.lpp)),
            ("B", h.beam, s.beam, rel(h.beam, s.beam)),
            ("T", h.draft, s.draft, rel(h.draft, s.draft)),
            ("volume", h.volume, s.volume, rel(h.volume, s.volume)),
            ("Cb", h.cb, s.cb, rel(h.cb, s.cb)),
            // LCB relative to Lpp (a relative error of a small distance is meaningless).
            ("LCB", h.lcb, s.lcb, (h.lcb - s.lcb) / s.lpp),
        ];
        for (what, got, want, e) in errs {
            println!(
                "{}: {what} = {got:.5} (Table 1: {want}), error {:.4}%",
                s.file,
                100.0 * e
            );
            // Acceptance (issue 3): Table 1 within 0.5 %.
            assert!(e.abs() < 5e-3, "{}: {what} error {e}", s.file);
        }
        println!(
            "{}: Cm = {:.4}, Cp = {:.4}, Cwp = {:.4}, KB = {:.3} m, LCF = {:.3} m, GM_L = {:.1} m, C33 = {:.4e} N/m, C55 = {:.4e} N m",
            s.file, h.cm, h.cp, h.cwp, h.kb, h.lcf, h.gml, h.c33, h.c55
        );
        // Mass properties copied from Table 1 (exact); the mass is ρ∇ of the generated offsets.
        assert_eq!(hull.mass.vcg, s.kg);
        assert_eq!(hull.mass.kyy, s.kyy);
        assert_eq!(hull.mass.lcg, s.lcb);
        assert!((hull.speed_knots() - s.speed_knots).abs() < 1e-12);
        assert!(((hull.mass.mass - hull.rho * s.volume) / hull.mass.mass).abs() < 5e-3);
        // It floats at its design draft: LCB = LCG to 1 mm, so the trim is negligible.
        let eq = hull.equilibrium().unwrap();
        println!(
            "{}: equilibrium draft {:.5} m, trim {:.2e} rad",
            s.file, eq.draft, eq.trim
        );
        assert!((eq.draft - s.draft).abs() < 1e-3 && eq.trim.abs() < 1e-5);
    }
}

/// Angle of the side from the vertical between the waterline and the deck at one station [deg].
fn side_angle_deg(hull: &Hull, i: usize) -> f64 {
    let st = &hull.stations[i];
    let yw = st.half_breadth_at(hull.draft);
    let top = st.points[st.points.len() - 1];
    ((top[0] - yw) / (top[1] - hull.draft)).atan().to_degrees()
}

#[test]
fn containership_has_marked_flare_and_tanker_vertical_sides() {
    let c = Hull::from_toml_file(&repo().join("hulls/containership.toml")).unwrap();
    let t = Hull::from_toml_file(&repo().join("hulls/tanker.toml")).unwrap();
    let l = c.lpp;
    let mut in_band = 0;
    let mut in_zone = 0;
    for (i, s) in c.stations.iter().enumerate() {
        let d_end = 0.5 * l - s.x.abs();
        let a = side_angle_deg(&c, i);
        if d_end < 0.3 * l {
            in_zone += 1;
            // The deck-edge cap at B/2 may reduce the mean angle near the mid-body; count stations
            // whose mean side angle lies in the 10–30° band of docs/theory.md §11.
            if (10.0 - 1e-9..=30.0 + 1e-9).contains(&a) {
                in_band += 1;
            }
        } else {
            assert!(
                a.abs() < 1e-9,
                "containership mid-body station {i}: side angle {a}"
            );
        }
    }
    println!("containership: {in_band} of {in_zone} end-zone stations have 10-30 deg flare; deck at {} m = {:.2} T",
        c.stations[0].deck_z(), c.stations[0].deck_z() / c.draft);
    // At least half of the 0.3 L end zones carry 10–30° flare (the rest: near the zone border,
    // where it fades to vertical, or capped at B/2).
    assert!(2 * in_band >= in_zone);
    let mut max_angle: f64 = 0.0;
    for i in 0..t.stations.len() {
        max_angle = max_angle.max(side_angle_deg(&t, i));
    }
    let flat: Vec<_> = t
        .stations
        .iter()
        .filter(|s| (2.0 * s.half_breadth_at(t.draft) - 28.0).abs() < 1e-9)
        .map(|s| s.x)
        .collect();
    let pmb = flat.last().unwrap() - flat.first().unwrap();
    println!(
        "tanker: max side angle {max_angle:.2} deg, full-beam stations over {pmb:.1} m = {:.3} Lpp, deck {:.2} T",
        pmb / t.lpp,
        t.stations[0].deck_z() / t.draft
    );
    // Near-vertical sides (the 8° bow flare is confined to the forward 0.15 L) and a parallel
    // middle body of at least 0.3 L (full-beam stations; the waterline is fuller than the area curve).
    assert!(max_angle <= 8.0 + 1e-9);
    assert!(pmb >= 0.3 * t.lpp - 1e-9);
    assert!((c.stations[0].deck_z() - 2.0 * c.draft).abs() < 1e-9);
    assert!((t.stations[0].deck_z() - 1.8 * t.draft).abs() < 1e-9);
}

#[test]
fn form_parameters_round_trip_and_bad_parameters_are_typed_errors() {
    let p = FormParameters::from_toml_file(&repo().join("hulls/design/tanker-form.toml")).unwrap();
    let again = FormParameters::from_toml_str(&p.to_toml_string(), "again.toml").unwrap();
    assert_eq!(again, p);
    let mut bad = p.clone();
    bad.volume = 0.99 * bad.lpp * bad.beam * bad.draft; // Cp > 1 with Cm = 0.99
    let e = design::design(&bad).unwrap_err();
    println!("{e}");
    assert!(matches!(e, HullError::Design { ref field, .. } if field == "volume"));
    let mut bad = p.clone();
    bad.depth = 0.5 * bad.draft;
    assert!(
        matches!(design::design(&bad), Err(HullError::Design { ref field, .. }) if field == "depth")
    );
    let e = FormParameters::from_toml_str("name = \"x\"\nlpp = 1.0\nbogus = 2\n", "p.toml")
        .unwrap_err();
    println!("{e}");
    assert!(matches!(e, HullError::Toml { line: 3, .. }));
}

#[test]
fn design_hits_other_targets_too() {
    // The Newton solve on the area-curve exponents is general, not tuned to Table 1: perturb the
    // targets by a few percent of ∇ and of Lpp in LCB and require the same 1e-6 accuracy.
    let base = FormParameters::from_toml_file(&repo().join("hulls/design/containership-form.toml"))
        .unwrap();
    for (dv, dlcb) in [(-0.03, 0.0), (0.03, 0.0), (0.0, 0.01), (0.02, -0.01)] {
        let mut p = base.clone();
        p.volume *= 1.0 + dv;
        p.lcb += dlcb * p.lpp;
        p.lcg = None;
        let t0 = std::time::Instant::now();
        let hull = design::design(&p).unwrap();
        let h = hull.hydrostatics();
        println!(
            "target V {:.1}, LCB {:.3}: got V {:.3}, LCB {:.5} in {:.0} ms",
            p.volume,
            p.lcb,
            h.volume,
            h.lcb,
            1e3 * t0.elapsed().as_secs_f64()
        );
        // Converged to 1e-10 relative; 1e-6 leaves room for round-off in the comparison.
        assert!(((h.volume - p.volume) / p.volume).abs() < 1e-6);
        assert!(((h.lcb - p.lcb) / p.lpp).abs() < 1e-6);
        assert_eq!(hull.mass.lcg, h.lcb);
    }
}
