//! `shipsim coeffs | rao`: exact output columns, JSON forms, physical limits, errors.

use crate::common::*;

const COEFFS: [&str; 9] = [
    "omega_e", "A33", "A35", "A53", "A55", "B33", "B35", "B53", "B55",
];
/// The exact header, as the program prints it.
const RAO_HEADER: &str =
    "lambda_over_l,omega,omega_e,heave_amp,heave_phase_deg,pitch_amp,pitch_phase_deg";

#[test]
fn coeffs_columns_and_zero_speed_symmetry_of_a_box() {
    let run = shipsim(&[
        "coeffs",
        "--hull",
        &data("box.toml"),
        "--speed-knots",
        "0",
        "--omega",
        "0.4:1.2:3",
    ])
    .ok();
    let rows = assert_columns(&run.stdout, &COEFFS);
    assert_eq!(rows.len(), 3);
    for r in &rows {
        // Fore-aft symmetric box about O at zero speed: A35 = A53 = 0 and B35 = B53 = 0 up to
        // round-off relative to A33·L (docs/theory.md §3).
        let scale_a = r[1] * 100.0;
        let scale_b = r[5] * 100.0;
        println!(
            "ω_e {}: A35/(A33 L) = {:.2e}, B35/(B33 L) = {:.2e}",
            r[0],
            r[2] / scale_a,
            r[6] / scale_b
        );
        assert!(r[1] > 0.0 && r[5] > 0.0 && r[4] > 0.0 && r[8] > 0.0);
        assert!((r[2] - r[3]).abs() <= 1e-9 * scale_a);
        assert!((r[6] - r[7]).abs() <= 1e-9 * scale_b);
    }
    let json = shipsim(&[
        "coeffs",
        "--hull",
        &data("box.toml"),
        "--omega",
        "0.8",
        "--format",
        "json",
    ])
    .ok();
    let v: serde_json::Value = serde_json::from_str(&json.stdout).unwrap();
    for k in COEFFS {
        assert!(v[0][k].is_number(), "{k}");
    }
}

#[test]
fn rao_columns_and_long_wave_limit() {
    let run = shipsim(&["rao", "--hull", &data("box.toml"), "--lambda", "0.5,1,30"]).ok();
    let rows = assert_columns(&run.stdout, &header(RAO_HEADER));
    assert_eq!(rows.len(), 3);
    // λ/L = 30: the ship follows the wave; heave and pitch RAO → 1 (docs/theory.md §5). The remaining
    // deviation is O((kL)²) with kL = 2π/30 ≈ 0.21, so 10% is the honest band.
    let long = &rows[2];
    println!("λ/L = 30: heave_amp {}, pitch_amp {}", long[3], long[5]);
    assert!((long[3] - 1.0).abs() < 0.1 && (long[5] - 1.0).abs() < 0.1);
    // ω = √(g k), k = 2π/(λ/L · L): independent of the code.
    let k = 2.0 * std::f64::consts::PI / (0.5 * 100.0);
    assert!((rows[0][1] - (9.81 * k).sqrt()).abs() < 1e-12);
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("rao.png");
    shipsim(&[
        "rao",
        "--hull",
        &data("box.toml"),
        "--lambda",
        "0.5:2:4",
        "--plot",
        png.to_str().unwrap(),
    ])
    .ok();
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
}

#[test]
fn bad_inputs_exit_2() {
    let b = data("box.toml");
    shipsim(&["coeffs", "--hull", &b, "--omega", "x:1:3"]).fails_with(2, &["--omega", "x"]);
    shipsim(&["coeffs", "--hull", &b, "--speed-knots", "-3"])
        .fails_with(2, &["--speed-knots", "-3"]);
    shipsim(&["coeffs", "--hull", &b, "--speed-knots", "fast"])
        .fails_with(2, &["--speed-knots", "fast"]);
    shipsim(&["rao", "--hull", &b, "--lambda", "1,,2"]).fails_with(2, &["--lambda", "empty entry"]);
    shipsim(&["rao", "--hull", &data("bad_station.toml")])
        .fails_with(2, &["bad_station.toml", "station"]);
    shipsim(&["kernels", "--hull", &data("bad_syntax.toml")]).fails_with(2, &["bad_syntax.toml"]);
    shipsim(&["kernels", "--hull", &b, "--dt", "-1"]).fails_with(2, &["--dt", "-1"]);
}
