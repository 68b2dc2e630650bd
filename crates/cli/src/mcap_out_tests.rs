//! Unit tests of the MCAP recorder (module `mcap_out`).

use super::*;

fn metadata() -> RunMetadata {
    RunMetadata {
        hull_name: "test".into(),
        hull_file: "hull.toml".into(),
        speed: 7.2,
        lambda_over_l: 2.4,
        wavelength: 400.0,
        wave_amplitude: 5.0,
        omega0: 0.39,
        omega_e: 0.5,
        hydrostatics: "nonlinear".into(),
        pressure: "froude-krylov".into(),
        dt: 0.1,
        duration: 10.0,
        sea: Vec::new(),
        probes: None,
    }
}

/// A fake sample stream: a harmonic heave/pitch oscillation.
fn fake(i: usize) -> Sample {
    let t = i as f64 * 0.1;
    Sample {
        step: timesim::StepSample {
            step: i,
            time: t,
            heave: (0.5 * t).cos(),
            pitch: 0.01 * (0.5 * t).sin(),
            heave_velocity: -0.5 * (0.5 * t).sin(),
            pitch_velocity: 0.005 * (0.5 * t).cos(),
            wetted_volume: 42_000.0 + (0.5 * t).cos(),
            wave_elevation_at_origin: 5.0 * (0.5 * t).cos(),
            ..Default::default()
        },
        wave_midship: 0.0,
        wave_bow: 0.0,
    }
}

#[test]
fn writes_readable_file_and_no_temp() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    let mut rec = McapRecorder::create(&path, &metadata(), "hull.toml", b"name = 'x'\n").unwrap();
    let steps = 101;
    for i in 0..steps {
        rec.record(&fake(i)).unwrap();
    }
    rec.finish(&RunStatus {
        status: "complete",
        signal: None,
        steps_planned: steps,
    })
    .unwrap();
    let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "only the final file remains");
    let bytes = std::fs::read(&path).unwrap();
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("summary present");
    assert_eq!(summary.channels.len(), 4);
    let stats = summary.stats.expect("statistics");
    assert_eq!(stats.message_count, 4 * steps as u64);
    assert_eq!(stats.attachment_count, 1);
    assert_eq!(stats.metadata_count, 2, "run description and status");
    let mut last = [0u64; 4];
    let mut count = [0usize; 4];
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let k = TOPICS.iter().position(|t| *t == m.channel.topic).unwrap();
        assert!(m.log_time >= last[k]);
        last[k] = m.log_time;
        count[k] += 1;
        let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
        assert!(v.is_object());
    }
    assert_eq!(count, [steps; 4]);
    python_check(&path, steps);
}

/// The official Python reader, when importable (CI installs it); the Rust checks above always run.
fn python_check(path: &Path, samples: usize) {
    let have = std::process::Command::new("python3")
        .args(["-c", "import mcap"])
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if !have {
        println!("python mcap reader not importable; Rust reader checks only");
        return;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/check_mcap.py");
    let out = std::process::Command::new("python3")
        .arg(script)
        .arg(path)
        .arg(samples.to_string())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "python mcap check failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    println!(
        "python mcap reader: {}",
        String::from_utf8_lossy(&out.stdout)
    );
}

#[test]
fn unfinished_or_bad_sample_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.mcap");
    {
        let mut rec = McapRecorder::create(&path, &metadata(), "h.toml", b"").unwrap();
        rec.record(&fake(0)).unwrap();
        let mut s = fake(1);
        s.step.heave = f64::NAN;
        assert!(matches!(
            rec.record(&s),
            Err(McapOutError::NonFinite { .. })
        ));
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}
