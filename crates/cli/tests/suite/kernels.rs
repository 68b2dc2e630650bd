//! `shipsim kernels`: CSV columns and the JSON constant matrices.

use crate::common::*;

#[test]
fn kernels_csv_and_json() {
    let run = shipsim(&[
        "kernels",
        "--hull",
        &data("wigley5.toml"),
        "--speed-knots",
        "0",
    ])
    .ok();
    let first = run.stdout.lines().next().unwrap();
    assert!(first.starts_with("t,K33,K35,K53,K55"), "{first}");
    let (_, rows) = parse_csv(&run.stdout);
    assert!(rows.len() > 10);
    assert_eq!(rows[0][0], 0.0);
    let json = shipsim(&[
        "kernels",
        "--hull",
        &data("wigley5.toml"),
        "--format",
        "json",
    ])
    .ok();
    let v: serde_json::Value = serde_json::from_str(&json.stdout).unwrap();
    for k in ["added_mass_inf", "damping_inf", "restoring"] {
        assert!(
            v[k].is_array(),
            "{k} in {}",
            &json.stdout[..json.stdout.len().min(400)]
        );
    }
}
