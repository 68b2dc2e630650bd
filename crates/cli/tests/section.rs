//! `shipsim section`: output columns, the semicircle against its exact infinite-frequency added
//! mass, clipping above the waterline, and input errors (SPEC, offsets CSV, numbers).

mod common;
use common::*;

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
    // Exact: a33∞ = ρπR²/2 for a semicircle of radius R = 1 m (THEORY §2.7). The 32-point input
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
