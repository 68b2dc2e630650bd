//! `shipsim section`: output columns, the semicircle against its exact infinite-frequency added
//! mass, clipping above the waterline, and input errors (SPEC, offsets CSV, numbers).

use crate::common::*;

const COLUMNS: [&str; 4] = ["omega", "a33", "b33", "wave_amplitude_ratio"];

#[test]
fn semicircle_columns_and_infinite_frequency_added_mass() {
    let run = shipsim(&[
        "section",
        "--offsets",
        &data("semicircle.csv"),
        "--omega",
        "inf,0.5:3:6",
    ])
    .ok();
    let mut lines = run.stdout.lines();
    assert_eq!(lines.next().unwrap(), COLUMNS.join(","));
    let first = lines.next().unwrap();
    assert!(first.starts_with("inf,"), "{first}");
    let a33_inf: f64 = first.split(',').nth(1).unwrap().parse().unwrap();
    // Exact: a33∞ = ρπR²/2 for a semicircle of radius R = 1 m (docs/theory.md §2.7). The 32-point input
    // polygon has 0.04% less area than the circle; the issue sets 0.5% for a33∞ at 32 panels.
    let exact = 1025.0 * std::f64::consts::PI / 2.0;
    let err = (a33_inf - exact).abs() / exact;
    println!("semicircle a33_inf = {a33_inf} kg/m vs rho*pi*R^2/2 = {exact} (rel. error {err:.4})");
    assert!(err < 0.005);
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|f| f.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 6);
    for r in &rows {
        assert!(r[1] > 0.0 && r[2] > 0.0 && r[3] > 0.0, "{r:?}");
    }
    let json = shipsim(&[
        "section",
        "--offsets",
        &data("semicircle.csv"),
        "--omega",
        "1",
        "--format",
        "json",
    ])
    .ok();
    let v: serde_json::Value = serde_json::from_str(&json.stdout).unwrap();
    for k in COLUMNS {
        assert!(v[0][k].is_number(), "{k}");
    }
}

#[test]
fn points_above_the_waterline_are_clipped() {
    // box_above_waterline.csv: (0,-2) (1,-2) (1,0.5); clipped it is the box (0,-2) (1,-2) (1,0).
    let dir = tempfile::tempdir().unwrap();
    let clipped = dir.path().join("box.csv");
    std::fs::write(&clipped, "y,z\n0,-2\n1,-2\n1,0\n").unwrap();
    let a = shipsim(&[
        "section",
        "--offsets",
        &data("box_above_waterline.csv"),
        "--omega",
        "inf,1",
    ])
    .ok();
    let b = shipsim(&[
        "section",
        "--offsets",
        clipped.to_str().unwrap(),
        "--omega",
        "inf,1",
    ])
    .ok();
    assert_eq!(a.stdout, b.stdout);
}

#[test]
fn bad_spec_numbers_and_offsets_exit_2() {
    let semi = data("semicircle.csv");
    shipsim(&["section", "--offsets", &semi, "--omega", "1,abc"])
        .fails_with(2, &["--omega", "abc"]);
    shipsim(&["section", "--offsets", &semi, "--omega", "0:1:0"])
        .fails_with(2, &["--omega", "0:1:0"]);
    shipsim(&["section", "--offsets", &semi, "--omega", "1:2"])
        .fails_with(2, &["--omega", "A:B:N"]);
    shipsim(&["section", "--offsets", &semi, "--omega", "-1"]).fails_with(2, &["--omega", "> 0"]);
    shipsim(&[
        "section",
        "--offsets",
        &semi,
        "--omega",
        "1",
        "--rho",
        "heavy",
    ])
    .fails_with(2, &["--rho", "heavy"]);
    shipsim(&["section", "--offsets", &semi, "--omega", "1", "--rho", "-5"])
        .fails_with(2, &["--rho", "-5"]);
    shipsim(&[
        "section",
        "--offsets",
        &data("bad_offsets_field.csv"),
        "--omega",
        "1",
    ])
    .fails_with(2, &["bad_offsets_field.csv", "3", "z", "abc"]);
    shipsim(&[
        "section",
        "--offsets",
        &data("bad_offsets_header.csv"),
        "--omega",
        "1",
    ])
    .fails_with(2, &["bad_offsets_header.csv", "header"]);
    shipsim(&["section", "--offsets", "/nonexistent/o.csv", "--omega", "1"])
        .fails_with(2, &["/nonexistent/o.csv"]);
}

/// A Lewis form x + iz = M(ζ + a1/ζ + a3/ζ³) on the unit circle, as offsets keel → waterline:
/// y = M[(1 + a1) sin θ − a3 sin 3θ], z = −M[(1 − a1) cos θ + a3 cos 3θ], θ ∈ [0, π/2].
fn lewis_csv(m: f64, a1: f64, a3: f64, points: usize) -> (String, Vec<[f64; 2]>) {
    let mut text = String::from("y,z\n");
    let mut pts = Vec::new();
    for k in 0..=points {
        let t = std::f64::consts::FRAC_PI_2 * k as f64 / points as f64;
        let y = (m * ((1.0 + a1) * t.sin() - a3 * (3.0 * t).sin())).max(0.0);
        let z = if k == points {
            0.0
        } else {
            -m * ((1.0 - a1) * t.cos() + a3 * (3.0 * t).cos())
        };
        text.push_str(&format!("{y},{z}\n"));
        pts.push([y, z]);
    }
    (text, pts)
}

/// Sections as drawn (issue 11): Lewis forms with a3 < −(1 − a1)/9 have their lowest point off
/// the centreline (a twin-skeg / tunnel bottom: z first goes *down* from the keel point). The
/// conformal map is univalent for these (a1, a3): the roots of ζ⁴ − a1ζ² − 3a3 lie inside the unit
/// circle. Their infinite-frequency heave added mass is exact (Lewis 1929; e.g. Journée & Massie,
/// Offshore Hydromechanics, §"Lewis conformal mapping"): a33(∞) = (πρ/2) M² [(1 + a1)² + 3 a3²].
#[test]
fn twin_skeg_and_tunnel_lewis_sections_match_the_exact_high_frequency_added_mass() {
    let dir = tempfile::tempdir().unwrap();
    let rho = 1025.0;
    for (name, a1, a3) in [("twin-skeg", 0.0, -0.15), ("tunnel", 0.1, -0.2)] {
        let m = 2.0;
        let (text, pts) = lewis_csv(m, a1, a3, 400);
        let lowest = pts.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        assert!(
            lowest < pts[0][1] - 1e-3,
            "{name}: lowest point must be off the centreline"
        );
        let file = dir.path().join(format!("{name}.csv"));
        std::fs::write(&file, text).unwrap();
        let exact = std::f64::consts::PI / 2.0 * rho * m * m * ((1.0 + a1).powi(2) + 3.0 * a3 * a3);
        let mut errors = Vec::new();
        for segments in ["64", "128"] {
            let run = shipsim(&[
                "section",
                "--offsets",
                file.to_str().unwrap(),
                "--omega",
                "inf,0.5,1,2",
                "--segments",
                segments,
            ])
            .ok();
            let rows = assert_columns(
                &run.stdout,
                &["omega", "a33", "b33", "wave_amplitude_ratio"],
            );
            let err = (rows[0][1] - exact).abs() / exact;
            println!(
                "{name} (a1 = {a1}, a3 = {a3}), {segments} panels: a33(∞) = {:.3} vs exact {exact:.3} \
                 (rel. error {err:.2e})",
                rows[0][1]
            );
            // Measured 1.2e-4 (twin-skeg) and 4e-4 (tunnel) at 64 panels, falling as N⁻² at 128;
            // the 400-point polygon itself differs from the curve by ~1e-5. 1e-3 leaves 2.5×.
            assert!(err < 1e-3, "{name}: a33(∞) {} vs exact {exact}", rows[0][1]);
            for r in &rows[1..] {
                assert!(
                    r[1].is_finite() && r[2] >= 0.0 && r[3] >= 0.0,
                    "{name}: row {r:?}"
                );
            }
            errors.push(err);
        }
        assert!(
            errors[1] < errors[0],
            "{name}: converges with panels: {errors:?}"
        );
    }
}

#[test]
fn self_intersecting_contour_is_refused_naming_the_segments() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("eight.csv");
    // Lines 2..6: the segment line 2 → 3 and the segment line 4 → 5 cross.
    std::fs::write(&file, "y,z\n0,-2\n2,-1\n2,-2\n0.5,-0.5\n1,0\n").unwrap();
    shipsim(&[
        "section",
        "--offsets",
        file.to_str().unwrap(),
        "--omega",
        "1",
    ])
    .fails_with(
        2,
        &[
            "self-intersecting",
            "segment line 2 → line 3",
            "segment line 4 → line 5",
        ],
    );
}
