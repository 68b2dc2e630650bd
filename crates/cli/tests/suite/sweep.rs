//! `shipsim sweep`: columns, determinism across `--jobs`, shard + merge = unsharded, plot, errors.

use crate::common::*;

/// The exact header, as the program prints it.
const COLUMNS_HEADER: &str = "lambda_over_l,heave_pos,heave_neg,pitch_pos,pitch_neg,heave_rao,pitch_rao,heave_mean,pitch_mean,emergence_events,deck_immersion_events";

fn sweep(extra: &[&str]) -> String {
    let b = data("wigley5.toml");
    let mut args = vec![
        "sweep",
        "--hull",
        b.as_str(),
        "--lambda",
        "0.8,1.2,1.6",
        "--duration",
        "120",
    ];
    args.extend_from_slice(extra);
    shipsim(&args).ok().stdout
}

#[test]
fn jobs_shards_and_merge_agree() {
    let one = sweep(&["--jobs", "1"]);
    let rows = assert_columns(&one, &header(COLUMNS_HEADER));
    assert_eq!(rows.len(), 3);
    for r in &rows {
        println!(
            "λ/L {}: heave +{} −{} (RAO {}), pitch +{} −{} (RAO {})",
            r[0], r[1], r[2], r[5], r[3], r[4], r[6]
        );
    }
    let two = sweep(&["--jobs", "2"]);
    assert_eq!(one, two, "--jobs 1 and --jobs 2 give identical CSV");
    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    for shard in shard_names() {
        let text = sweep(&["--shard", &shard]);
        let p = dir.path().join(format!("shard{}.csv", files.len()));
        std::fs::write(&p, text).unwrap();
        files.push(p.to_string_lossy().into_owned());
    }
    let mut args = vec!["merge"];
    args.extend(files.iter().map(String::as_str));
    let merged = shipsim(&args).ok().stdout;
    assert_eq!(merged, one, "sharded + merged equals unsharded");
}

/// The shards of a 2-way split (K/N, 0 ≤ K < N).
fn shard_names() -> Vec<String> {
    vec!["0/2".into(), "1/2".into()]
}

#[test]
fn json_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("fig14.png");
    let text = sweep(&["--format", "json", "--plot", png.to_str().unwrap()]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    for k in header(COLUMNS_HEADER) {
        assert!(v[0][k].is_number(), "{k}");
    }
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
}

#[test]
fn bad_sweep_inputs_exit_2() {
    let b = data("wigley5.toml");
    shipsim(&["sweep", "--hull", &b, "--lambda", "1:2"]).fails_with(2, &["--lambda"]);
    shipsim(&["sweep", "--hull", &b, "--lambda", "1", "--shard", "3/2"])
        .fails_with(2, &["--shard", "3/2"]);
    shipsim(&["sweep", "--hull", &b, "--lambda", "1", "--jobs", "0"]).fails_with(2, &["--jobs"]);
    shipsim(&["sweep", "--hull", &b, "--lambda", "1", "--plot", "x.gif"])
        .fails_with(2, &["--plot", "x.gif"]);
}
