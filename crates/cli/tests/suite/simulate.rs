//! `shipsim simulate`: the JSON summary, linear time domain against the frequency domain, the
//! MCAP file (official Python reader when importable, always the Rust reader), input errors.

use crate::common::*;

/// Keys every JSON summary carries (space-separated).
const SUMMARY_KEYS: &str = "heave_pos heave_neg pitch_pos pitch_neg heave_fd pitch_fd wave_amplitude omega_e dt steps hydrostatics";

fn summary(args: &[&str]) -> serde_json::Value {
    let run = shipsim(args).ok();
    serde_json::from_str(&run.stdout).unwrap_or_else(|e| panic!("{e}: {}", run.stdout))
}

#[test]
fn linear_run_matches_the_frequency_domain() {
    let v = summary(&[
        "simulate",
        "--hull",
        &data("wigley5.toml"),
        "--lambda",
        "1.5",
        "--hydrostatics",
        "linear",
        "--json",
    ]);
    for k in SUMMARY_KEYS.split(' ') {
        assert!(!v[k].is_null(), "key {k} missing: {v}");
    }
    assert_eq!(v["hydrostatics"], "linear");
    let f = |k: &str| v[k].as_f64().unwrap();
    // Steepness 1/40 default: ζa = λ/80 (independent of the code).
    assert!((f("wave_amplitude") - 1.5 * 100.0 / 80.0).abs() < 1e-9);
    // Linear model started from its own periodic solution: ± peaks equal the FD amplitude. The
    // time-domain model realises the strip-theory coefficients to ~1% (kernel truncation and
    // discretisation, issue 4), so 2% is the honest band here.
    for (pos, neg, fd) in [
        ("heave_pos", "heave_neg", "heave_fd"),
        ("pitch_pos", "pitch_neg", "pitch_fd"),
    ] {
        let (p, n, a) = (f(pos), f(neg), f(fd));
        println!(
            "{pos} {p}, {neg} {n}, {fd} {a}: errors {:.4} / {:.4}",
            p / a - 1.0,
            n / a - 1.0
        );
        assert!(p > 0.0 && n > 0.0, "peaks are positive magnitudes");
        assert!((p / a - 1.0).abs() < 0.02 && (n / a - 1.0).abs() < 0.02);
    }
}

#[test]
fn text_summary() {
    let run = shipsim(&[
        "simulate",
        "--hull",
        &data("wigley5.toml"),
        "--lambda",
        "1.2",
    ])
    .ok();
    for needle in ["heave", "pitch", "nonlinear", "FD amplitude"] {
        assert!(run.stdout.contains(needle), "{needle} in {}", run.stdout);
    }
}

/// The README's main job: first exactly as the design card gives it, from an empty directory
/// (`--hull tanker.toml` is then the built-in hull), then as a fresh clone runs it (paths
/// relative to the workspace root).
#[test]
fn readme_main_job_tanker() {
    let empty = tempfile::tempdir().unwrap();
    let text = shipsim_in(
        empty.path(),
        &["simulate", "--hull", "tanker.toml", "--lambda", "2.4"],
    )
    .ok()
    .stdout;
    assert!(
        text.contains("Tanker") && text.contains("heave [m]"),
        "{text}"
    );
    let v = summary(&[
        "simulate",
        "--hull",
        "hulls/tanker.toml",
        "--lambda",
        "2.4",
        "--json",
    ]);
    assert_eq!(v["hydrostatics"], "nonlinear");
    let f = |k: &str| v[k].as_f64().unwrap();
    // The tanker is nearly wall-sided: the paper finds its nonlinear peaks close to the linear
    // ones (docs/theory.md §10); 5% leaves room for the small asymmetry it does have at steepness 1/40.
    for (p, n, fd) in [
        ("heave_pos", "heave_neg", "heave_fd"),
        ("pitch_pos", "pitch_neg", "pitch_fd"),
    ] {
        println!(
            "tanker λ/L 2.4: {p} {:.5}, {n} {:.5}, {fd} {:.5} (ratios {:.4}, {:.4})",
            f(p),
            f(n),
            f(fd),
            f(p) / f(fd),
            f(n) / f(fd)
        );
        assert!((f(p) / f(fd) - 1.0).abs() < 0.05 && (f(n) / f(fd) - 1.0).abs() < 0.05);
    }
}

#[test]
fn mcap_output_is_complete_and_readable() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run.mcap");
    let v = summary(&[
        "simulate",
        "--hull",
        &data("wigley5.toml"),
        "--lambda",
        "1.2",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let steps = v["steps"].as_u64().unwrap() as usize;
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        vec!["run.mcap".to_string()],
        "no temporary file left"
    );
    let bytes = std::fs::read(&out).unwrap();
    // Rust reader: summary section, channels with ros1msg schemas of float64 fields, counts,
    // monotonic log_time.
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("summary section present");
    let mut topics: Vec<String> = summary.channels.values().map(|c| c.topic.clone()).collect();
    topics.sort();
    println!("channels: {topics:?}, steps {steps}");
    assert_eq!(
        topics,
        [
            "/heave",
            "/pitch",
            "/state",
            "/wave_elevation_bow",
            "/wave_elevation_midship",
            "/wetted_volume"
        ]
    );
    for c in summary.channels.values() {
        let s = c.schema.as_ref().expect("schema");
        assert_eq!(s.encoding, "ros1msg");
        assert_eq!(c.message_encoding, "ros1");
        let text = std::str::from_utf8(&s.data).unwrap();
        let first = text.lines().next().unwrap();
        if c.topic == "/state" {
            assert_eq!(text.lines().count(), 7, "{text}");
            assert!(first.starts_with("float64 time "), "{text}");
        } else {
            // A one-field message named after its topic.
            assert_eq!(text.lines().count(), 1, "{text}");
            assert!(
                first.starts_with(&format!("float64 {} ", &c.topic[1..])),
                "{text}"
            );
        }
    }
    assert_eq!(summary.stats.as_ref().unwrap().metadata_count, 2);
    assert_eq!(summary.stats.as_ref().unwrap().attachment_count, 1);
    let mut count = std::collections::BTreeMap::<String, usize>::new();
    let mut last = std::collections::BTreeMap::<String, u64>::new();
    // Every channel's decoded messages in order, for the scalar channels to agree with /state
    // bit for bit.
    let mut values = std::collections::BTreeMap::<String, Vec<Vec<f64>>>::new();
    let stream = mcap::MessageStream::new_with_options(
        &bytes,
        mcap::read::Options::ValidateChunkCrcs.into(),
    )
    .unwrap();
    for m in stream {
        let m = m.unwrap();
        let t = m.channel.topic.clone();
        let prev = last.insert(t.clone(), m.log_time).unwrap_or(0);
        assert!(m.log_time >= prev, "monotonic log_time on {t}");
        *count.entry(t.clone()).or_default() += 1;
        let v = float64s(&m.data);
        assert!(v.iter().all(|x| x.is_finite()), "{t}: {v:?}");
        if t == "/state" {
            assert_eq!(v.len(), 7);
            // time [s] against log_time [ns] (rounded to 1 ns).
            assert!((v[0] * 1e9 - m.log_time as f64).abs() <= 1.0, "{v:?}");
        } else {
            assert_eq!(v.len(), 1, "{t}");
        }
        values.entry(t).or_default().push(v);
    }
    for t in &topics {
        assert_eq!(count[t], steps, "messages on {t} = steps");
    }
    for (t, field) in [("/heave", 1), ("/pitch", 2), ("/wetted_volume", 5)] {
        for (x, s) in values[t].iter().zip(&values["/state"]) {
            assert_eq!(x[0], s[field], "{t} against /state");
        }
    }
    // Last log_time = simulated duration steps·dt in ns (rounding to 1 ns).
    let dt = v["dt"].as_f64().unwrap();
    let expect = (steps as f64 * dt * 1e9).round() as i64;
    assert!((last["/heave"] as i64 - expect).abs() <= 1);
    // Official Python reader, when importable.
    if let Some(text) = python_mcap_check(&out, &[&steps.to_string()]) {
        println!("python mcap reader: {text}");
    }
}

#[test]
fn failed_run_leaves_no_file_and_bad_inputs_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.mcap");
    let o = out.to_str().unwrap();
    let b = data("wigley5.toml");
    shipsim(&[
        "simulate",
        "--hull",
        &b,
        "--lambda",
        "1",
        "--steepness",
        "1/0",
        "--out",
        o,
    ])
    .fails_with(2, &["--steepness", "1/0"]);
    shipsim(&[
        "simulate",
        "--hull",
        &b,
        "--lambda",
        "1",
        "--steepness",
        "1/40",
        "--amplitude",
        "1",
    ])
    .fails_with(2, &["--amplitude"]);
    shipsim(&["simulate", "--hull", &b, "--lambda", "-1"]).fails_with(2, &["--lambda", "-1"]);
    shipsim(&["simulate", "--hull", &b, "--lambda", "1", "--dt", "0"])
        .fails_with(2, &["--dt", "0"]);
    shipsim(&[
        "simulate",
        "--hull",
        &b,
        "--lambda",
        "1",
        "--duration",
        "nan",
    ])
    .fails_with(2, &["--duration"]);
    shipsim(&[
        "simulate",
        "--hull",
        &data("bad_station.toml"),
        "--lambda",
        "1",
        "--out",
        o,
    ])
    .fails_with(2, &["bad_station.toml"]);
    // Too short for the steady-state analysis (10 encounter periods needed): refused as bad input
    // before the run, naming the option and the limit.
    shipsim(&[
        "simulate",
        "--hull",
        &b,
        "--lambda",
        "1",
        "--duration",
        "5",
        "--out",
        o,
    ])
    .fails_with(2, &["--duration", "5 s", "10 encounter periods"]);
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "no file after failures"
    );
}

#[test]
fn pressure_variants_both_reduce_to_the_linear_model() {
    // docs/theory.md §7.3: Variant P (paper) and Variant B (buoyancy under the profile, Froude–Krylov
    // reduced by its long-wave part) agree at first order. At H/λ = 1/1000 the nonlinear part is
    // ~1/40 of the 1/40-steepness asymmetry, so both must match the frequency-domain amplitude
    // within the 2% band of the linear test above. Were B's long-wave FK not removed, the
    // hydrostatic wave force would be counted twice and heave would be off by tens of percent.
    for pressure in ["froude-krylov", "paper", "buoyancy"] {
        let v = summary(&[
            "simulate",
            "--hull",
            &data("wigley5.toml"),
            "--lambda",
            "1.5",
            "--steepness",
            "1/1000",
            "--pressure",
            pressure,
            "--json",
        ]);
        assert_eq!(v["hydrostatics"], "nonlinear");
        assert_eq!(v["pressure"], pressure);
        let f = |k: &str| v[k].as_f64().unwrap();
        for (pos, neg, fd) in [
            ("heave_pos", "heave_neg", "heave_fd"),
            ("pitch_pos", "pitch_neg", "pitch_fd"),
        ] {
            let (p, n, a) = (f(pos), f(neg), f(fd));
            println!(
                "{pressure}: {pos}/{fd} − 1 = {:+.4}, {neg}/{fd} − 1 = {:+.4}",
                p / a - 1.0,
                n / a - 1.0
            );
            assert!((p / a - 1.0).abs() < 0.02 && (n / a - 1.0).abs() < 0.02);
        }
    }
    // Linear mode reports no pressure variant (it does not apply).
    let v = summary(&[
        "simulate",
        "--hull",
        &data("wigley5.toml"),
        "--lambda",
        "1.5",
        "--hydrostatics",
        "linear",
        "--json",
    ]);
    assert!(v["pressure"].is_null());
    // The default is Variant F.
    let v = summary(&[
        "simulate",
        "--hull",
        &data("wigley5.toml"),
        "--lambda",
        "1.5",
        "--duration",
        "80",
        "--json",
    ]);
    assert_eq!(v["pressure"], "froude-krylov");
}

#[test]
fn pressure_with_linear_hydrostatics_is_an_input_error() {
    // The pressure split does not exist in the linear model: asking for both is bad input (exit 2),
    // for simulate and sweep alike.
    for cmd in [
        vec!["simulate", "--lambda", "1.5"],
        vec!["sweep", "--lambda", "1.0,1.5"],
    ] {
        let hull = data("wigley5.toml");
        let mut args = cmd.clone();
        args.extend([
            "--hull",
            &hull,
            "--hydrostatics",
            "linear",
            "--pressure",
            "paper",
        ]);
        shipsim(&args).fails_with(2, &["--pressure paper", "nonlinear"]);
    }
}

/// Issue 9 item 4: the S-175 at 40 kn diverges (its time-domain model has a negative quasi-static
/// pitch stiffness above ≈ 28.5 kn, docs/theory.md §7.5). The run must stop with exit 1 naming
/// the time, the quantity and the bound, print no summary, and leave no MCAP file.
#[test]
fn diverging_run_stops_naming_the_bound_and_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s175.mcap");
    let s175 = hull("s175.toml");
    let run = shipsim(&[
        "simulate",
        "--hull",
        &s175,
        "--lambda",
        "1.2",
        "--speed-knots",
        "40",
        "--out",
        out.to_str().unwrap(),
    ])
    .fails_with(
        1,
        &[
            "run diverged at t = ",
            "|pitch| = ",
            "growth-guard bound",
            "rad",
        ],
    );
    assert!(run.stdout.is_empty(), "no summary: {}", run.stdout);
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(left.is_empty(), "files left behind: {left:?}");
}

/// Issue 9 item 3: a run whose ends leave the water and whose deck goes under says so — counts,
/// time fractions and bow/stern relative motion in the summary, a warning on standard error
/// (not with --quiet, never on standard output).
#[test]
fn broken_assumptions_are_reported_and_warned() {
    let s175 = hull("s175.toml");
    let args = [
        "simulate",
        "--hull",
        s175.as_str(),
        "--lambda",
        "1.2",
        "--pressure",
        "paper",
        "--json",
    ];
    let run = shipsim(&args).ok();
    assert!(
        run.stderr
            .contains("warning: the model's assumptions are broken"),
        "{}",
        run.stderr
    );
    let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let events = v["emergence_events"].as_u64().unwrap();
    let fraction = v["emergence_fraction"].as_f64().unwrap();
    println!(
        "emergence events {events}, fraction {fraction}, bow {}",
        v["summary"]["bow"]
    );
    assert!(events > 0 && fraction > 0.0 && fraction < 1.0);
    assert!(v["deck_immersion_events"].as_u64().unwrap() > 0);
    assert_eq!(v["assumptions_broken"], serde_json::Value::Bool(true));
    // The S-175 file's bow station: draft 9.5 − 0.13 m, freeboard 11 − 9.5 m (hulls/s175.toml).
    let bow = &v["summary"]["bow"];
    assert!((bow["draft"].as_f64().unwrap() - 9.37).abs() < 1e-12);
    assert!((bow["freeboard"].as_f64().unwrap() - 1.5).abs() < 1e-12);
    assert!(
        bow["max_immersion"].as_f64().unwrap() > 1.5,
        "deck went under at the bow"
    );
    let quiet = shipsim(&[&args[..], &["--quiet"]].concat()).ok();
    assert!(!quiet.stderr.contains("warning"), "{}", quiet.stderr);
    let text = shipsim(&args[..7]).ok();
    assert!(text.stdout.contains("% of the time") && text.stdout.contains("bow (x = "));
    assert!(!text.stdout.contains("warning"));
}

/// Issue 9 item 4: the expert override runs a refused hull, with a warning naming the problem.
#[test]
fn allow_unstable_hull_overrides_the_loading_check() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(data("box.toml")).unwrap();
    let h = dir.path().join("h.toml");
    std::fs::write(&h, text.replacen("lcg = 0.0", "lcg = 60.0", 1)).unwrap();
    let args = ["coeffs", "--hull", h.to_str().unwrap(), "--omega", "0.5"];
    shipsim(&args).fails_with(2, &["mass.lcg", "--allow-unstable-hull"]);
    let run = shipsim(&[&args[..], &["--allow-unstable-hull"]].concat()).ok();
    assert!(
        run.stderr.contains("--allow-unstable-hull: running a hull"),
        "{}",
        run.stderr
    );
}
