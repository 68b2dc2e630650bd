//! The paper's figures (docs/paper.md): `hull transform`, `coeffs --plot`, `kernels --plot`,
//! `simulate --plot`, `shipsim plot RUN.mcap`, and their input errors.

use crate::common::{data, hull, shipsim, workspace_root};

/// A PNG written by the command: present, a PNG signature, and more than a blank canvas (a
/// 1000-px white PNG compresses to a few kB; drawn curves and text make it tens of kB).
fn assert_png(path: &std::path::Path) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..4], b"\x89PNG", "{}", path.display());
    assert!(
        bytes.len() > 20_000,
        "{}: {} bytes",
        path.display(),
        bytes.len()
    );
}

/// `hull transform` through the CLI writes exactly the shipped real-form containership.
/// `shipsim plot MCAP --out PNG` succeeds, prints `expect` and writes a PNG.
fn plot_ok(mcap: &std::path::Path, png: &std::path::Path, expect: &str) {
    let run = shipsim(&[
        "plot",
        mcap.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ])
    .ok();
    assert!(run.stdout.contains(expect), "{}", run.stdout);
    assert_png(png);
}

#[test]
fn hull_transform_reproduces_the_shipped_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cs.toml");
    let params = workspace_root().join("hulls/design/containership-real.toml");
    let run = shipsim(&[
        "hull",
        "transform",
        "--from",
        &hull("s175.toml"),
        "--params",
        params.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
    .ok();
    assert!(run.stdout.contains("c_f ="), "{}", run.stdout);
    let shipped = std::fs::read_to_string(workspace_root().join("hulls/containership-real.toml"));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), shipped.unwrap());
    // A target the shift cannot reach (Cb 0.9 from the S-175's 0.57) is bad input naming it.
    let bad = dir.path().join("bad.toml");
    let text = std::fs::read_to_string(&params)
        .unwrap()
        .replace("volume = 56097.0", "volume = 84800.0");
    std::fs::write(&bad, text).unwrap();
    shipsim(&[
        "hull",
        "transform",
        "--from",
        &hull("s175.toml"),
        "--params",
        bad.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
    .fails_with(2, &["volume"]);
}

#[test]
fn coeffs_kernels_and_simulate_plots() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n);
    let b = data("box.toml");
    let png = p("c.png");
    shipsim(&[
        "coeffs",
        "--hull",
        &b,
        "--omega",
        "0.5:2:4",
        "--plot",
        png.to_str().unwrap(),
    ])
    .ok();
    assert_png(&png);
    let png = p("k.png");
    shipsim(&["kernels", "--hull", &b, "--plot", png.to_str().unwrap()]).ok();
    assert_png(&png);
    let png = p("s.png");
    let mcap = p("run.mcap");
    shipsim(&[
        "simulate",
        "--hull",
        &b,
        "--lambda",
        "1.5",
        "--plot",
        png.to_str().unwrap(),
        "--plot-window",
        "20",
        "--out",
        mcap.to_str().unwrap(),
    ])
    .ok();
    assert_png(&png);
    let png = p("m.png");
    plot_ok(&mcap, &png, "samples");
    // Bad input: not an MCAP file, a bad extension, a non-positive window (exit 2).
    shipsim(&["plot", &b, "--out", png.to_str().unwrap()])
        .fails_with(2, &["not a shipsim MCAP run"]);
    shipsim(&[
        "plot",
        mcap.to_str().unwrap(),
        "--out",
        p("m.jpg").to_str().unwrap(),
    ])
    .fails_with(2, &[".png or .svg"]);
    shipsim(&[
        "simulate",
        "--hull",
        &b,
        "--lambda",
        "1.5",
        "--plot",
        png.to_str().unwrap(),
        "--plot-window",
        "-1",
    ])
    .fails_with(2, &["plot-window"]);
}

/// An MCAP file with one `/state` channel of `encoding` and `schema` (name, encoding, text), and
/// `n` messages of a 0.1 s step made by `message(t)`.
fn state_file(
    path: &std::path::Path,
    encoding: &str,
    schema: (&str, &str, &str),
    n: usize,
    message: impl Fn(f64) -> Vec<u8>,
) {
    let mut w = mcap::Writer::new(std::io::BufWriter::new(
        std::fs::File::create(path).unwrap(),
    ))
    .unwrap();
    let meta = [
        ("hull", "legacy"),
        ("hydrostatics", "linear"),
        ("wave", "x"),
    ];
    w.write_metadata(&mcap::records::Metadata {
        name: "shipsim".into(),
        metadata: meta.map(|(k, v)| (k.to_string(), v.to_string())).into(),
    })
    .unwrap();
    let id = w
        .add_schema(schema.0, schema.1, schema.2.as_bytes())
        .unwrap();
    let channel = w
        .add_channel(id, "/state", encoding, &Default::default())
        .unwrap();
    for i in 0..n {
        let t = i as f64 * 0.1;
        let header = mcap::records::MessageHeader {
            channel_id: channel,
            sequence: i as u32,
            log_time: (t * 1e9) as u64,
            publish_time: (t * 1e9) as u64,
        };
        w.write_to_known_channel(&header, &message(t)).unwrap();
    }
    w.finish().unwrap();
}

/// `shipsim plot` reads the JSON `/state` messages of files from earlier builds, and refuses a
/// `ros1` `/state` whose schema lacks a field it plots.
#[test]
fn plot_reads_legacy_json_and_checks_the_ros1_schema() {
    let dir = tempfile::tempdir().unwrap();
    let legacy = dir.path().join("legacy.mcap");
    state_file(
        &legacy,
        "json",
        ("shipsim.State", "jsonschema", "{}"),
        300,
        |t| {
            format!(
            r#"{{"time":{t},"heave":{},"pitch":{},"heave_velocity":0,"pitch_velocity":0,"wetted_volume":1,"wave_elevation":0}}"#,
            t.sin(),
            0.01 * t.cos()
        )
        .into_bytes()
        },
    );
    let png = dir.path().join("legacy.png");
    plot_ok(&legacy, &png, "300 samples");
    // A ros1 /state without `time`.
    let bad = dir.path().join("bad.mcap");
    state_file(
        &bad,
        "ros1",
        ("shipsim/State", "ros1msg", "float64 heave\n"),
        10,
        |t| t.to_le_bytes().to_vec(),
    );
    shipsim(&[
        "plot",
        bad.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ])
    .fails_with(2, &["not a shipsim MCAP run", "float64 time"]);
}
