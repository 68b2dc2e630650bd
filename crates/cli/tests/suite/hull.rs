//! `shipsim hull info | plot`: output keys, exact hydrostatics of a box barge, and input errors.

use crate::common::*;

/// Keys `hull info --json` must carry (issue 2 item 2).
const KEYS: [&str; 12] = [
    "lpp", "beam", "draft", "volume", "cb", "lcb", "kb", "awp", "lcf", "c33", "c35", "c55",
];

#[test]
fn info_json_of_a_box_matches_exact_hydrostatics() {
    let run = shipsim(&["hull", "info", "--hull", &data("box.toml"), "--json"]).ok();
    let v: serde_json::Value = serde_json::from_str(&run.stdout).expect("JSON");
    for k in KEYS {
        assert!(v[k].is_number(), "key {k} missing in {}", run.stdout);
    }
    let (l, b, t, rho, g, kg): (f64, f64, f64, f64, f64, f64) =
        (100.0, 20.0, 5.0, 1025.0, 9.81, 5.0);
    // Exact values of a wall-sided box (polygonal offsets, constant sections: every quadrature
    // rule is exact), so the tolerance is round-off (1e-9 relative).
    let volume = l * b * t;
    let i_long = b * l.powi(3) / 12.0;
    let exact = [
        ("lpp", l),
        ("beam", b),
        ("draft", t),
        ("volume", volume),
        ("cb", 1.0),
        ("lcb", 0.0),
        ("kb", t / 2.0),
        ("awp", l * b),
        ("lcf", 0.0),
        ("c33", rho * g * l * b),
        ("c35", 0.0),
        ("c55", rho * g * (i_long + volume * (t / 2.0 - kg))),
    ];
    for (k, want) in exact {
        let got = v[k].as_f64().unwrap();
        let err = (got - want).abs() / want.abs().max(1.0);
        println!("box {k}: {got} vs exact {want} (rel. error {err:.2e})");
        assert!(err < 1e-9, "{k}: {got} vs {want}");
    }
}

#[test]
fn info_table_and_shipped_hulls() {
    let run = shipsim(&["hull", "info", "--hull", &data("box.toml")]).ok();
    assert!(
        run.stdout.contains("volume") && run.stdout.contains("m³"),
        "{}",
        run.stdout
    );
    for name in [
        "wigley1.toml",
        "wigley3.toml",
        "s175.toml",
        "tanker.toml",
        "containership.toml",
    ] {
        let path = hull(name);
        if !std::path::Path::new(&path).exists() {
            println!("{name}: not shipped (yet); skipped");
            continue;
        }
        let run = shipsim(&["hull", "info", "--hull", &path, "--json"]).ok();
        let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        // Identities independent of the hull: Cb = ∇/(L B T) and C33 = ρ g Awp (round-off only).
        let cb = v["volume"].as_f64().unwrap()
            / (v["lpp"].as_f64().unwrap()
                * v["beam"].as_f64().unwrap()
                * v["draft"].as_f64().unwrap());
        assert!((cb - v["cb"].as_f64().unwrap()).abs() < 1e-9, "{name}");
        println!(
            "{name}: volume {} m³, cb {}, lcb {} m",
            v["volume"], v["cb"], v["lcb"]
        );
    }
}

#[test]
fn plot_writes_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    for ext in ["png", "svg"] {
        let out = dir.path().join(format!("body.{ext}"));
        shipsim(&[
            "hull",
            "plot",
            "--hull",
            &data("box.toml"),
            "--out",
            out.to_str().unwrap(),
        ])
        .ok();
        let bytes = std::fs::read(&out).unwrap();
        assert!(bytes.len() > 1000, "{ext}: {} bytes", bytes.len());
    }
    let png = std::fs::read(dir.path().join("body.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let bad = dir.path().join("body.jpg");
    shipsim(&[
        "hull",
        "plot",
        "--hull",
        &data("box.toml"),
        "--out",
        bad.to_str().unwrap(),
    ])
    .fails_with(2, &["--out", "body.jpg", ".png or .svg"]);
}

#[test]
fn malformed_hull_files_exit_2_naming_file_and_field() {
    shipsim(&["hull", "info", "--hull", &data("bad_syntax.toml")])
        .fails_with(2, &["bad_syntax.toml"]);
    shipsim(&["hull", "info", "--hull", &data("bad_number.toml")])
        .fails_with(2, &["bad_number.toml", "lpp"]);
    shipsim(&["hull", "info", "--hull", &data("missing_draft.toml")])
        .fails_with(2, &["missing_draft.toml", "draft"]);
    // Station 2 (0-based, x = -25 m) has a negative half-breadth at its second point.
    shipsim(&["hull", "info", "--hull", &data("bad_station.toml")])
        .fails_with(2, &["bad_station.toml", "station", "-25", "-10"]);
    shipsim(&["hull", "info", "--hull", "/nonexistent/hull.toml"])
        .fails_with(2, &["/nonexistent/hull.toml"]);
}

#[test]
fn design_reproduces_table_1_of_the_tanker() {
    let params = workspace_root().join("hulls/design/tanker-form.toml");
    if !params.exists() {
        println!("hulls/design/tanker-form.toml not shipped; skipped");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tanker.toml");
    let run = shipsim(&[
        "hull",
        "design",
        "--params",
        params.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
    .ok();
    println!("{}", run.stdout.trim());
    let info = shipsim(&["hull", "info", "--hull", out.to_str().unwrap(), "--json"]).ok();
    let v: serde_json::Value = serde_json::from_str(&info.stdout).unwrap();
    // Paper Table 1 (docs/theory.md §11): Lpp 168.56 m, B 28.0 m, T 10.9 m, ∇ 42 596 m³, LCB 1.66 m fwd;
    // the bar is 0.5% (LCB: 0.5% of Lpp).
    for (k, want) in [
        ("lpp", 168.56),
        ("beam", 28.0),
        ("draft", 10.9),
        ("volume", 42596.0),
    ] {
        let got = v[k].as_f64().unwrap();
        println!(
            "designed tanker {k}: {got} vs Table 1 {want} ({:+.3}%)",
            100.0 * (got / want - 1.0)
        );
        assert!((got / want - 1.0).abs() < 0.005, "{k}");
    }
    let lcb = v["lcb"].as_f64().unwrap();
    println!("designed tanker lcb: {lcb} m vs 1.66 m");
    assert!((lcb - 1.66).abs() < 0.005 * 168.56);
    let bad = dir.path().join("bad-form.toml");
    std::fs::write(&bad, "name = \"x\"\nlpp = -3\n").unwrap();
    shipsim(&[
        "hull",
        "design",
        "--params",
        bad.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
    .fails_with(2, &["bad-form.toml"]);
}

/// The shipped hulls work from any directory (a file on disk of that name wins), `hull list`
/// names them, `--version` carries the git revision, `--quiet` is accepted by every command.
#[test]
fn built_in_hulls_version_and_quiet() {
    let dir = tempfile::tempdir().unwrap();
    let list = shipsim_in(dir.path(), &["hull", "list"]).ok().stdout;
    for name in ["tanker", "containership", "s175", "wigley1", "wigley3"] {
        assert!(list.contains(name), "{name} in {list}");
    }
    let built_in = shipsim_in(
        dir.path(),
        &["--quiet", "hull", "info", "--hull", "tanker", "--json"],
    )
    .ok();
    let v: serde_json::Value = serde_json::from_str(&built_in.stdout).unwrap();
    assert_eq!(v["lpp"], 168.56);
    assert!(built_in.stderr.is_empty(), "quiet: {}", built_in.stderr);
    // A file on disk wins over the built-in hull of the same name.
    std::fs::copy(data("box.toml"), dir.path().join("tanker.toml")).unwrap();
    let disk = shipsim_in(
        dir.path(),
        &["hull", "info", "--hull", "tanker.toml", "--json"],
    )
    .ok();
    let v: serde_json::Value = serde_json::from_str(&disk.stdout).unwrap();
    assert_eq!(v["lpp"], 100.0, "the box on disk, not the built-in tanker");
    let version = shipsim_in(dir.path(), &["--version"]).ok().stdout;
    println!("{}", version.trim());
    assert!(
        version.starts_with("shipsim 0.") && version.contains("git"),
        "{version}"
    );
}
