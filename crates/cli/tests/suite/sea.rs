//! Irregular seas on the command line: seed batches (`sweep --sea … --seeds`: jobs, shards,
//! merge), the MCAP wave channels and sea metadata, `--plot-spectra`, the JONSWAP σ options.
//! Short runs (600 s, 40 components, linear hydrostatics) on the 100 m test Wigley hull.

use crate::common::*;

const SEA: [&str; 12] = [
    "--sea",
    "jonswap",
    "--hs",
    "3",
    "--tp",
    "9",
    "--duration",
    "600",
    "--components",
    "40",
    "--hydrostatics",
    "linear",
];

fn batch(extra: &[&str]) -> Run {
    let hull = data("wigley5.toml");
    let mut args = vec!["sweep", "--hull", hull.as_str(), "-q"];
    args.extend_from_slice(&SEA);
    args.extend_from_slice(extra);
    shipsim(&args)
}

/// The table part of a seed-batch CSV: (header, rows of fields).
fn table(csv: &str) -> (String, Vec<Vec<String>>) {
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap_or_default().to_string();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (header, rows)
}

fn provenance(csv: &str, key: &str) -> f64 {
    let prefix = format!("# {key} = ");
    csv.lines()
        .find_map(|l| l.strip_prefix(&prefix))
        .unwrap_or_else(|| panic!("no `{key}` in\n{csv}"))
        .parse()
        .unwrap()
}

#[test]
fn seed_batch_is_identical_for_any_jobs_and_shards() {
    let one = batch(&["--seeds", "1:4", "--jobs", "1"]).ok().stdout;
    let two = batch(&["--seeds", "1:4", "--jobs", "2"]).ok().stdout;
    assert_eq!(one, two, "--jobs 1 and --jobs 2 differ");
    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    for k in 0..2 {
        let shard = format!("{k}/2");
        let text = batch(&["--seeds", "1:4", "--shard", &shard]).ok().stdout;
        assert_eq!(table(&text).1.len(), 2, "shard {shard} holds 2 of 4 seeds");
        let path = dir.path().join(format!("s{k}.csv"));
        std::fs::write(&path, text).unwrap();
        files.push(path.display().to_string());
    }
    // Given in reverse order: merge sorts the rows by seed as the unsharded run does.
    let merged = shipsim(&["merge", &files[1], &files[0]]).ok().stdout;
    assert_eq!(merged, one, "merged shards differ from the unsharded run");
    let (header, rows) = table(&one);
    assert!(header.starts_with("seed,heave_mean,heave_std,heave_significant,"));
    let seeds: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(seeds, ["1", "2", "3", "4"]);
    // Each seed is its own sea: the significant heave differs between seeds and lies within
    // 4 standard errors of the spectral prediction (the provenance's Gaussian scatter for the
    // analysed length; 4σ so that a correct program fails this less than once in 10⁴ runs).
    let fd = provenance(&one, "fd_heave_significant_m");
    let scatter = provenance(&one, "fd_heave_significant_relative_scatter");
    let sig: Vec<f64> = rows.iter().map(|r| r[3].parse().unwrap()).collect();
    println!("heave 2σ per seed {sig:?}, FD {fd}, relative scatter {scatter}");
    for s in &sig {
        assert!((s / fd - 1.0).abs() < 4.0 * scatter, "{s} vs {fd}");
    }
    assert!(sig.windows(2).all(|w| w[0] != w[1]));
    println!("jobs 1 = jobs 2 = merge of 2 shards: {} bytes", one.len());
}

#[test]
fn seed_batch_rows_are_the_single_runs() {
    // The batch row of seed 3 holds the statistics `simulate --sea … --seed 3 --json` reports
    // (the same run: equal to the last bit through the shortest round-trip decimals).
    let csv = batch(&["--seeds", "3"]).ok().stdout;
    let (header, rows) = table(&csv);
    let hull = data("wigley5.toml");
    let mut args = vec!["simulate", "--hull", hull.as_str(), "--seed", "3", "--json"];
    args.extend_from_slice(&SEA);
    let v: serde_json::Value = serde_json::from_str(&shipsim(&args).ok().stdout).unwrap();
    let st = &v["statistics"];
    let columns: Vec<&str> = header.split(',').collect();
    let field = |name: &str| -> f64 {
        let i = columns.iter().position(|c| *c == name).unwrap();
        rows[0][i].parse().unwrap()
    };
    for (column, json) in [
        ("heave_significant", &st["heave"]["significant_amplitude"]),
        ("heave_crest_third", &st["heave"]["crest_third_mean"]),
        ("pitch_trough_third", &st["pitch"]["trough_third_mean"]),
        ("pitch_tz", &st["pitch"]["zero_upcrossing_period"]),
        (
            "relative_bow_significant",
            &st["relative_bow"]["significant_amplitude"],
        ),
        (
            "wave_significant",
            &st["wave_midship"]["significant_amplitude"],
        ),
        ("deck_immersions", &st["deck_immersions"]),
    ] {
        assert_eq!(field(column), json.as_f64().unwrap(), "{column}");
    }
}

#[test]
fn seed_batch_merge_refuses_foreign_or_incomplete_parts() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let s0 = batch(&["--seeds", "1:3", "--shard", "0/2"]).ok().stdout;
    let s1 = batch(&["--seeds", "1:3", "--shard", "1/2"]).ok().stdout;
    let a = write("a.csv", &s0);
    let b = write("b.csv", &s1);
    shipsim(&["merge", &a]).fails_with(2, &["shard(s) 1/2 missing"]);
    // A row of another seed in place of one of the shard's.
    let forged = s1.replacen("\n2,", "\n5,", 1);
    let c = write("c.csv", &forged);
    shipsim(&["merge", &a, &c]).fails_with(2, &["c.csv", "holds seeds [5]"]);
    // A value that is not a number.
    let row = s1.lines().find(|l| l.starts_with("2,")).unwrap();
    let mut fields: Vec<&str> = row.split(',').collect();
    fields[2] = "zz";
    let d = write("d.csv", &s1.replace(row, &fields.join(",")));
    shipsim(&["merge", &a, &d]).fails_with(2, &["d.csv", "heave_std", "is not a finite number"]);
    // Another batch (other seeds spec) and a λ sweep are not shards of this one.
    let other = batch(&["--seeds", "1:4", "--shard", "1/2"]).ok().stdout;
    let e = write("e.csv", &other);
    shipsim(&["merge", &a, &e]).fails_with(2, &["e.csv", "not shards of one sweep"]);
    let hull = data("wigley5.toml");
    let lambda = shipsim(&[
        "sweep",
        "--hull",
        &hull,
        "--lambda",
        "1.2",
        "--duration",
        "120",
        "--shard",
        "1/2",
        "-q",
    ])
    .ok()
    .stdout;
    let f = write("f.csv", &lambda);
    shipsim(&["merge", &a, &f]).fails_with(2, &["f.csv", "not a seed-batch CSV"]);
    shipsim(&["merge", &a, &b]).ok();
}

#[test]
fn sea_options_are_validated() {
    let hull = data("wigley5.toml");
    let run = |extra: &[&str]| {
        let mut args = vec!["simulate", "--hull", hull.as_str(), "-q"];
        args.extend_from_slice(&SEA);
        args.extend_from_slice(extra);
        shipsim(&args)
    };
    run(&["--sigma-a", "0"]).fails_with(2, &["--sigma-a", "0"]);
    run(&["--sigma-b", "0.6"]).fails_with(2, &["--sigma-b", "0.6"]);
    run(&["--sigma-a", "nan"]).fails_with(2, &["--sigma-a", "NaN"]);
    let pm = [
        "simulate",
        "--hull",
        &hull,
        "--sea",
        "pm",
        "--hs",
        "3",
        "--tp",
        "9",
        "--sigma-b",
        "0.1",
    ];
    shipsim(&pm).fails_with(2, &["--sigma-b", "not a parameter of --sea pm"]);
    // A spectrum parameter without --sea would otherwise be ignored by the regular-wave run.
    shipsim(&["simulate", "--hull", &hull, "--lambda", "1", "--hs", "3"])
        .fails_with(2, &["--hs", "only with --sea"]);
    batch(&[]).fails_with(2, &["--seeds", "required"]);
    batch(&["--seeds", "4:2"]).fails_with(2, &["--seeds", "4:2"]);
    batch(&["--seeds", "1,2,1"]).fails_with(2, &["--seeds", "seed 1 is given twice"]);
    batch(&["--seeds", "1:2", "--plot", "x.png"]).fails_with(2, &["--plot"]);
    // Wider σ_b: more energy above the peak, so a larger predicted wave variance.
    let fd = |extra: &[&str]| {
        let csv = batch(&[&["--seeds", "1"], extra].concat()).ok().stdout;
        assert!(csv.contains("# sigma_b = "));
        provenance(&csv, "fd_wave_significant_m")
    };
    let (std, wide) = (fd(&[]), fd(&["--sigma-b", "0.18"]));
    println!("FD wave 2√m0: σ_b 0.09 {std}, 0.18 {wide}");
    assert!(wide > std);
}

#[test]
fn sea_mcap_has_wave_channels_and_sea_metadata() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sea.mcap");
    let png = dir.path().join("spectra.png");
    let hull = data("wigley5.toml");
    let mut args = vec![
        "simulate",
        "--hull",
        hull.as_str(),
        "--json",
        "--seed",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--plot-spectra",
        png.to_str().unwrap(),
    ];
    args.extend_from_slice(&SEA);
    let v: serde_json::Value = serde_json::from_str(&shipsim(&args).ok().stdout).unwrap();
    let bytes = std::fs::read(&out).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().expect("summary");
    let topics: Vec<String> = summary.channels.values().map(|c| c.topic.clone()).collect();
    for t in ["/wave_elevation_midship", "/wave_elevation_bow", "/heave"] {
        assert!(topics.iter().any(|x| x == t), "channel {t} in {topics:?}");
    }
    // The metadata describe the sea, not a regular wave.
    let reader = mcap::read::LinearReader::new(&bytes).unwrap();
    let mut meta = None;
    for r in reader {
        if let mcap::records::Record::Metadata(m) = r.unwrap() {
            if m.name == "shipsim" {
                meta = Some(m.metadata);
            }
        }
    }
    let meta = meta.expect("shipsim metadata");
    println!("metadata {meta:?}");
    assert_eq!(meta["wave"], "irregular head sea");
    assert_eq!(meta["spectrum"], "jonswap");
    assert_eq!(meta["hs_m"], "3");
    assert_eq!(meta["sigma_a"], "0.07");
    assert_eq!(meta["seed"], "2");
    assert!(!meta.contains_key("lambda_over_l") && !meta.contains_key("wavelength_m"));
    // The midship channel after the ramp is the record the statistics were formed from: its
    // standard deviation equals theirs (two-pass here against the streaming Welford value:
    // rounding only, 1e-9 relative).
    let from = v["analysed_from"].as_f64().unwrap();
    let mut mid = Vec::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        if m.channel.topic == "/wave_elevation_midship" && m.log_time as f64 * 1e-9 > from + 1e-6 {
            let x = float64s(&m.data);
            assert_eq!(x.len(), 1, "one float64");
            mid.push(x[0]);
        }
    }
    let n = mid.len() as f64;
    let mean = mid.iter().sum::<f64>() / n;
    let std = (mid.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    let expect = v["statistics"]["wave_midship"]["std"].as_f64().unwrap();
    println!("midship channel σ {std} vs statistics {expect} over {n} samples");
    assert!((std / expect - 1.0).abs() < 1e-9);
    let png = std::fs::read(&png).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(
        v["plot_spectra"].as_str(),
        Some(dir.path().join("spectra.png").to_str().unwrap())
    );
}
