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

/// `fake(i)` with wave probes (distinct values on every field, so a swapped field shows).
fn fake_probed(i: usize) -> Sample {
    let mut s = fake(i);
    let t = s.step.time;
    s.wave_midship = 4.0 * (0.5 * t + 0.3).cos();
    s.wave_bow = 4.0 * (0.5 * t + 1.1).cos();
    s
}

/// The values a channel's message must hold for sample `s`, in field order.
fn expected(topic: &str, s: &Sample) -> Vec<f64> {
    let st = &s.step;
    match topic {
        "/heave" => vec![st.heave],
        "/pitch" => vec![st.pitch],
        "/wetted_volume" => vec![st.wetted_volume],
        "/state" => vec![
            st.time,
            st.heave,
            st.pitch,
            st.heave_velocity,
            st.pitch_velocity,
            st.wetted_volume,
            st.wave_elevation_at_origin,
        ],
        "/wave_elevation_midship" => vec![s.wave_midship],
        "/wave_elevation_bow" => vec![s.wave_bow],
        other => panic!("unexpected topic {other}"),
    }
}

/// Little-endian `float64`s of a ros1 message of `float64` fields.
fn decode(data: &[u8]) -> Vec<f64> {
    assert_eq!(data.len() % 8, 0, "whole float64 fields");
    data.chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect()
}

/// Writes `steps` samples of `sample` (with the probes if `probes`) and returns the bytes.
fn write_run(dir: &Path, steps: usize, probes: bool, sample: fn(usize) -> Sample) -> Vec<u8> {
    let path = dir.join("run.mcap");
    let mut meta = metadata();
    if probes {
        meta.probes = Some([0.0, 160.0]);
    }
    let mut rec = McapRecorder::create(&path, &meta, "hull.toml", b"name = 'x'\n").unwrap();
    for i in 0..steps {
        rec.record(&sample(i)).unwrap();
    }
    assert_eq!(rec.samples(), steps as u64);
    rec.finish(&RunStatus {
        status: "complete",
        signal: None,
        steps_planned: steps,
    })
    .unwrap();
    let entries: Vec<_> = std::fs::read_dir(dir).unwrap().collect();
    assert_eq!(entries.len(), 1, "only the final file remains");
    std::fs::read(&path).unwrap()
}

/// Every channel round-trips bit for bit, through the linear reader (chunk CRCs checked) and
/// through the chunk and message indexes; schemas, encodings, statistics and CRCs are right.
#[test]
fn every_channel_round_trips_through_both_readers() {
    let dir = tempfile::tempdir().unwrap();
    // 10,000 steps × 282 bytes: three 1 MiB chunks, so the chunk boundaries are exercised.
    let steps = 10_000;
    let bytes = write_run(dir.path(), steps, true, fake_probed);
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("summary present");
    assert_eq!(summary.channels.len(), 6);
    for c in summary.channels.values() {
        let spec = CHANNELS.iter().find(|s| s.topic == c.topic).unwrap();
        assert_eq!(c.message_encoding, "ros1");
        let schema = c.schema.as_ref().expect("schema");
        assert_eq!(schema.encoding, "ros1msg");
        assert_eq!(schema.name, spec.schema_name);
        let text = std::str::from_utf8(&schema.data).unwrap();
        let names: Vec<&str> = spec.fields.iter().map(|f| f.name).collect();
        assert_eq!(float64_fields(text), Some(names), "{text}");
    }
    let stats = summary.stats.as_ref().expect("statistics");
    assert_eq!(stats.message_count, 6 * steps as u64);
    assert_eq!(stats.channel_count, 6);
    assert_eq!(stats.schema_count, 6);
    assert_eq!(stats.attachment_count, 1);
    assert_eq!(stats.metadata_count, 2, "run description and status");
    assert_eq!(stats.chunk_count, 3);
    assert_eq!(summary.chunk_indexes.len(), 3);
    assert!(stats
        .channel_message_counts
        .values()
        .all(|&n| n == steps as u64));
    let last_ns = (fake(steps - 1).step.time * 1e9).round() as u64;
    assert_eq!(
        (stats.message_start_time, stats.message_end_time),
        (0, last_ns)
    );

    // Linear read, chunk CRCs validated: every message in step order, bit-identical.
    let mut count = [0usize; 6];
    let stream = mcap::MessageStream::new_with_options(
        &bytes,
        mcap::read::Options::ValidateChunkCrcs.into(),
    )
    .unwrap();
    for m in stream {
        let m = m.unwrap();
        let k = CHANNELS
            .iter()
            .position(|c| c.topic == m.channel.topic)
            .unwrap();
        let s = fake_probed(count[k]);
        assert_eq!(m.sequence as usize, count[k]);
        assert_eq!(m.log_time, (s.step.time * 1e9).round() as u64);
        assert_eq!(m.publish_time, m.log_time);
        let got: Vec<u64> = decode(&m.data).iter().map(|v| v.to_bits()).collect();
        let want: Vec<u64> = expected(&m.channel.topic, &s)
            .iter()
            .map(|v| v.to_bits())
            .collect();
        assert_eq!(got, want, "{} step {}", m.channel.topic, count[k]);
        count[k] += 1;
    }
    assert_eq!(count, [steps; 6]);

    // Indexed read: every message index entry of every chunk points at its message in the
    // decompressed chunk; the first and last entry of each go through the crate's seek.
    let mut indexed = 0;
    let mut chunk_start = 0;
    for ci in &summary.chunk_indexes {
        assert!(
            ci.message_start_time >= chunk_start && ci.message_end_time >= ci.message_start_time
        );
        chunk_start = ci.message_end_time;
        assert_eq!(ci.compression, "zstd");
        let at = (ci.chunk_start_offset + ci.chunk_length - ci.compressed_size) as usize;
        let records = zstd::bulk::decompress(
            &bytes[at..at + ci.compressed_size as usize],
            ci.uncompressed_size as usize,
        )
        .unwrap();
        for (channel, entries) in summary.read_message_indexes(&bytes, ci).unwrap() {
            for e in &entries {
                let r = &records[e.offset as usize..];
                assert_eq!(r[0], 0x05, "a message record");
                assert_eq!(u16::from_le_bytes([r[9], r[10]]), channel.id);
                assert_eq!(
                    u64::from_le_bytes(r[15..23].try_into().unwrap()),
                    e.log_time
                );
                indexed += 1;
            }
            for e in [&entries[0], &entries[entries.len() - 1]] {
                let m = summary.seek_message(&bytes, ci, e).unwrap();
                assert_eq!(m.channel.topic, channel.topic);
                assert_eq!(m.log_time, e.log_time);
                let s = fake_probed(m.sequence as usize);
                assert_eq!(decode(&m.data), expected(&channel.topic, &s));
            }
        }
    }
    assert_eq!(indexed, 6 * steps);

    // Attachment and metadata through their indexes (the attachment CRC is checked on read).
    assert_eq!(summary.attachment_indexes.len(), 1);
    let a = mcap::read::attachment(&bytes, &summary.attachment_indexes[0]).unwrap();
    assert_eq!(
        (a.name.as_str(), a.media_type.as_str()),
        ("hull.toml", "application/toml")
    );
    assert_eq!(&a.data[..], b"name = 'x'\n");
    let names: Vec<String> = summary
        .metadata_indexes
        .iter()
        .map(|i| mcap::read::metadata(&bytes, i).unwrap().name)
        .collect();
    assert_eq!(names, ["shipsim", "shipsim_status"]);

    // Data-section and summary CRCs, recomputed. The footer is the last 8 + 29 bytes: opcode,
    // length, summary_start, summary_offset_start, summary_crc; the data end record (13 bytes)
    // ends where the summary starts.
    let footer = mcap::read::footer(&bytes).unwrap();
    let summary_start = footer.summary_start as usize;
    let n = bytes.len();
    let summary_crc = u32::from_le_bytes(bytes[n - 12..n - 8].try_into().unwrap());
    assert_eq!(summary_crc, crc32fast::hash(&bytes[summary_start..n - 12]));
    let data_end = summary_start - 13;
    assert_eq!(bytes[data_end], 0x0F, "data end record");
    let data_crc = u32::from_le_bytes(bytes[data_end + 9..summary_start].try_into().unwrap());
    assert_eq!(data_crc, crc32fast::hash(&bytes[..data_end]));
    python_check(&dir.path().join("run.mcap"), steps);
}

/// Without the wave probes: the four channels, and the python reader's checks.
#[test]
fn four_channels_without_probes() {
    let dir = tempfile::tempdir().unwrap();
    let steps = 101;
    let bytes = write_run(dir.path(), steps, false, fake);
    let summary = mcap::Summary::read(&bytes).unwrap().expect("summary");
    let mut topics: Vec<&str> = summary
        .channels
        .values()
        .map(|c| c.topic.as_str())
        .collect();
    topics.sort();
    assert_eq!(topics, ["/heave", "/pitch", "/state", "/wetted_volume"]);
    assert_eq!(summary.stats.unwrap().message_count, 4 * steps as u64);
    let mut n = 0;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let s = fake(m.sequence as usize);
        assert_eq!(decode(&m.data), expected(&m.channel.topic, &s));
        n += 1;
    }
    assert_eq!(n, 4 * steps);
    python_check(&dir.path().join("run.mcap"), steps);
}

#[test]
fn schema_text_parses_back() {
    for c in &CHANNELS {
        let names: Vec<&str> = c.fields.iter().map(|f| f.name).collect();
        assert_eq!(float64_fields(&c.schema()), Some(names));
    }
    assert_eq!(float64_fields("# a\n\nfloat64 x  # m\n"), Some(vec!["x"]));
    assert_eq!(float64_fields("float32 x\n"), None);
    assert_eq!(float64_fields("float64 x y\n"), None);
    assert_eq!(float64_fields("string name\n"), None);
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
            Err(McapOutError::NonFinite { field: "heave", .. })
        ));
        let mut s = fake(1);
        s.wave_bow = f64::INFINITY;
        // Without the probes the probe values are not recorded, so not checked.
        rec.record(&s).unwrap();
        let mut s = fake(2);
        s.step.time = 0.05;
        assert!(matches!(rec.record(&s), Err(McapOutError::Time { .. })));
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn non_finite_probe_is_refused_with_its_name() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("probe.mcap");
    let mut meta = metadata();
    meta.probes = Some([0.0, 160.0]);
    {
        let mut rec = McapRecorder::create(&path, &meta, "h.toml", b"").unwrap();
        let mut s = fake_probed(0);
        s.wave_bow = f64::NAN;
        assert!(matches!(
            rec.record(&s),
            Err(McapOutError::NonFinite {
                field: "wave_elevation_bow",
                ..
            })
        ));
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// A run interrupted before its first sample still leaves a valid file: no chunks, zero counts.
#[test]
fn zero_samples_give_a_valid_empty_file() {
    let dir = tempfile::tempdir().unwrap();
    let bytes = write_run(dir.path(), 0, true, fake_probed);
    let summary = mcap::Summary::read(&bytes).unwrap().expect("summary");
    assert_eq!(summary.channels.len(), 6);
    assert!(summary.chunk_indexes.is_empty());
    let stats = summary.stats.expect("statistics");
    assert_eq!((stats.message_count, stats.chunk_count), (0, 0));
    assert!(stats.channel_message_counts.values().all(|&n| n == 0));
    assert_eq!(mcap::MessageStream::new(&bytes).unwrap().count(), 0);
    python_check(&dir.path().join("run.mcap"), 0);
}
