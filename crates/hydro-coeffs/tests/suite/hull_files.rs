//! The committed hull files in `hulls/` are exactly what the documented generators produce, and
//! they load back through the TOML reader into equal hulls.
//!
//! Regenerate them with `SHIPSIM_WRITE_HULLS=1 cargo test --release -p hydro-coeffs --test suite hull_files`.

use std::path::{Path, PathBuf};

use hydro_coeffs::hull::design::{self, SectionTableParameters, WigleyParameters};
use hydro_coeffs::hull::transform::{self, TransformParameters};
use hydro_coeffs::hull::Hull;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// All generated hulls with their file names.
fn generated() -> Vec<(&'static str, Hull)> {
    let mut out = Vec::new();
    out.push((
        "wigley1.toml",
        design::wigley(&WigleyParameters::journee("Wigley I (Journee 1992)", 1.0)).unwrap(),
    ));
    out.push((
        "wigley3.toml",
        design::wigley(&WigleyParameters::journee("Wigley III (Journee 1992)", 0.0)).unwrap(),
    ));
    let csv = repo().join("hulls/source/s175_offsets_shipx_mgf.csv");
    let text = std::fs::read_to_string(&csv).unwrap();
    out.push((
        "s175.toml",
        design::hull_from_section_table(
            &text,
            &csv.display().to_string(),
            &SectionTableParameters::s175(),
        )
        .unwrap(),
    ));
    for (file, params) in [
        ("tanker.toml", "hulls/design/tanker-form.toml"),
        ("containership.toml", "hulls/design/containership-form.toml"),
    ] {
        let fp = design::FormParameters::from_toml_file(&repo().join(params)).unwrap();
        out.push((file, design::design(&fp).unwrap()));
    }
    let s175 = out[2].1.clone();
    let params = repo().join("hulls/design/containership-real.toml");
    let text = std::fs::read_to_string(&params).unwrap();
    let tp = TransformParameters::from_toml_str(&text, &params.display().to_string()).unwrap();
    out.push((
        "containership-real.toml",
        transform::transform(&s175, &tp).unwrap(),
    ));
    out
}

/// The real-form containership (S-175 lines transformed) has the main particulars of the paper's
/// Table 1, computed from the shipped file with the library's hydrostatics. Issue 9 asks for
/// 0.5 %; the transform matches ∇ and LCB to 1e-10 and L, B, T by construction, so 0.5 % only
/// leaves room for Table 1's rounding, while a broken shift (e.g. the S-175's own Cb 0.572 or its
/// LCB 1.5 % L aft scaled) fails it by ≥ 4 % in ∇ and 2.3 % L in LCB.
#[test]
fn real_form_containership_has_table_1_particulars() {
    let hull = Hull::from_toml_file(&repo().join("hulls/containership-real.toml")).unwrap();
    let h = hull.hydrostatics();
    // Table 1: Lpp 270 m, B 32.2 m, T 10.85 m, ∇ 56 097 m³, LCG 10.12 m aft of midship (= LCB
    // for equilibrium on even keel); LCB error relative to Lpp (a relative error of a position
    // near zero means nothing).
    let checks = [
        ("Lpp", h.lpp, 270.0, 270.0),
        ("B", h.beam, 32.2, 32.2),
        ("T", h.draft, 10.85, 10.85),
        ("volume", h.volume, 56097.0, 56097.0),
        ("LCB", h.lcb, -10.12, 270.0),
    ];
    for (what, got, want, scale) in checks {
        let err = (got - want).abs() / scale;
        println!(
            "containership-real {what}: {got:.6} vs Table 1 {want} (error {:.2e})",
            err
        );
        assert!(
            err < 0.005,
            "{what}: {got} vs {want}: error {err:.3e} > 0.5 %"
        );
    }
    // The mass properties are Table 1's, and the ship floats at its design draft on even keel.
    assert_eq!(
        (hull.mass.lcg, hull.mass.vcg, hull.mass.kyy),
        (-10.12, 13.49, 66.96)
    );
    assert!((hull.mass.mass - 1025.0 * 56097.0).abs() / hull.mass.mass < 1e-9);
    // The real lines survive: the S-175's bulb (a station forward of 0.45 L whose half-breadth
    // low down exceeds that higher up) and transom (aft stations dry at the keel) are there.
    let bulb = hull.stations.iter().any(|s| {
        s.x > 0.45 * h.lpp && s.half_breadth_at(0.15 * h.draft) > s.half_breadth_at(0.5 * h.draft)
    });
    assert!(bulb, "no bulb found in the transformed bow");
    assert!(hull
        .stations
        .iter()
        .any(|s| s.x < 0.0 && s.keel_z() > 0.5 * h.draft));
}

#[test]
fn committed_hull_files_match_their_generators() {
    let write = std::env::var_os("SHIPSIM_WRITE_HULLS").is_some();
    for (file, hull) in generated() {
        let path = repo().join("hulls").join(file);
        let text = hull.to_toml_string();
        if write {
            std::fs::write(&path, &text).unwrap();
            println!("wrote {}", path.display());
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e} (regenerate with SHIPSIM_WRITE_HULLS=1)",
                path.display()
            )
        });
        assert_eq!(
            committed, text,
            "{file} differs from its generator output (regenerate with SHIPSIM_WRITE_HULLS=1)"
        );
        let loaded = Hull::from_toml_file(&path).unwrap();
        assert_eq!(
            loaded, hull,
            "{file}: round trip through TOML changed the hull"
        );
        let h = loaded.hydrostatics();
        println!(
            "{file}: {} stations, L={} B={:.4} T={} V={:.6} m3 Cb={:.4} LCB={:.4} m KB={:.4} m Awp={:.4} LCF={:.4} C33={:.5e} C55={:.5e}",
            loaded.stations.len(), h.lpp, h.beam, h.draft, h.volume, h.cb, h.lcb, h.kb, h.awp, h.lcf, h.c33, h.c55
        );
    }
}
