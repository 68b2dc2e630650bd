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
    let run = shipsim(&[
        "plot",
        mcap.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ])
    .ok();
    assert!(run.stdout.contains("samples"), "{}", run.stdout);
    assert_png(&png);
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
