//! The committed hull files in `hulls/` are exactly what the documented generators produce, and
//! they load back through the TOML reader into equal hulls.
//!
//! Regenerate them with `SHIPSIM_WRITE_HULLS=1 cargo test --release -p hydro-coeffs --test suite hull_files`.

use std::path::{Path, PathBuf};

use hydro_coeffs::hull::design::{self, SectionTableParameters, WigleyParameters};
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
    out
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
