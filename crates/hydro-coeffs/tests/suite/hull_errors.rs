//! Malformed hull TOML and offsets CSV give typed errors naming the file, station/point (or line)
//! and field.

use hydro_coeffs::hull::{parse_offsets_csv, read_offsets_csv, Hull, HullError, StationProblem};

const GOOD: &str = r#"
name = "box"
lpp = 10.0
draft = 1.0

[mass]
vcg = 1.0
kyy = 2.5

[[station]]
x = -5.0
offsets = [[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]]

[[station]]
x = 0.0
offsets = [[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]]

[[station]]
x = 5.0
offsets = [[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]]
"#;

fn load(text: &str) -> Result<Hull, HullError> {
    Hull::from_toml_str(text, "test.toml")
}

#[test]
fn good_box_loads_with_defaults() {
    let h = load(GOOD).unwrap();
    // Box 10 × 2 × 1 m in sea water: ∇ = 20 m³ exactly, mass defaults to ρ∇, LCG to LCB = 0.
    assert_eq!(h.rho, 1025.0);
    assert_eq!(h.g, 9.81);
    assert!((h.mass.mass - 1025.0 * 20.0).abs() < 1e-9);
    assert!(h.mass.lcg.abs() < 1e-12);
    let hs = h.hydrostatics();
    println!(
        "box: V = {}, Cb = {}, KB = {}, Awp = {}",
        hs.volume, hs.cb, hs.kb, hs.awp
    );
    assert!((hs.volume - 20.0).abs() < 1e-12 && (hs.kb - 0.5).abs() < 1e-12);
    assert!((hs.cb - 1.0).abs() < 1e-12 && (hs.awp - 20.0).abs() < 1e-12);
    let again = Hull::from_toml_str(&h.to_toml_string(), "again.toml").unwrap();
    assert_eq!(again, h);
}

fn expect_station(text: &str, station: usize, check: impl Fn(&StationProblem) -> bool) {
    match load(text) {
        Err(e @ HullError::Station { .. }) => {
            println!("{e}");
            let msg = e.to_string();
            assert!(msg.contains("test.toml"), "{msg}");
            if let HullError::Station {
                station: s,
                problem,
                ..
            } = &e
            {
                assert_eq!(*s, station, "{msg}");
                assert!(check(problem), "{msg}");
            }
        }
        other => panic!("expected a station error, got {other:?}"),
    }
}

#[test]
fn unsorted_stations_are_rejected() {
    let text = GOOD.replacen("x = 5.0", "x = -1.0", 1);
    expect_station(
        &text,
        2,
        |p| matches!(p, StationProblem::NotAscending { previous_x } if *previous_x == 0.0),
    );
    let text = GOOD.replacen("x = 0.0", "x = -5.0", 1);
    expect_station(&text, 1, |p| {
        matches!(p, StationProblem::NotAscending { .. })
    });
}

#[test]
fn nan_and_infinite_numbers_are_rejected() {
    let text = GOOD.replacen(
        "[1.0, 2.0]]\n\n[[station]]\nx = 0.0",
        "[nan, 2.0]]\n\n[[station]]\nx = 0.0",
        1,
    );
    expect_station(
        &text,
        0,
        |p| matches!(p, StationProblem::NonFinite { point: 2, field: "y", value } if value.is_nan()),
    );
    let text = GOOD.replacen(
        "x = 0.0\noffsets = [[0.0, 0.0], [1.0, 0.0]",
        "x = 0.0\noffsets = [[0.0, 0.0], [1.0, inf]",
        1,
    );
    expect_station(&text, 1, |p| {
        matches!(
            p,
            StationProblem::NonFinite {
                point: 1,
                field: "z",
                ..
            }
        )
    });
    let text = GOOD.replacen("lpp = 10.0", "lpp = nan", 1);
    match load(&text) {
        Err(e @ HullError::InvalidValue { .. }) => {
            println!("{e}");
            assert!(e.to_string().contains("`lpp`"));
        }
        other => panic!("{other:?}"),
    }
    let text = GOOD.replacen("kyy = 2.5", "kyy = -2.5", 1);
    match load(&text) {
        Err(e @ HullError::InvalidValue { .. }) => {
            println!("{e}");
            assert!(e.to_string().contains("`mass.kyy`"));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn negative_half_breadth_and_bad_girth_order_are_rejected() {
    let text = GOOD.replacen(
        "x = 5.0\noffsets = [[0.0, 0.0], [1.0, 0.0]",
        "x = 5.0\noffsets = [[0.0, 0.0], [-1.0, 0.0]",
        1,
    );
    expect_station(
        &text,
        2,
        |p| matches!(p, StationProblem::NegativeHalfBreadth { point: 1, value } if *value == -1.0),
    );
    let text = GOOD.replacen(
        "x = 5.0\noffsets = [[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]]",
        "x = 5.0\noffsets = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.5]]",
        1,
    );
    expect_station(&text, 2, |p| {
        matches!(p, StationProblem::ZDecreasing { point: 2, .. })
    });
    let text = GOOD.replacen(
        "x = 5.0\noffsets = [[0.0, 0.0], [1.0, 0.0]",
        "x = 5.0\noffsets = [[0.5, 0.0], [1.0, 0.0]",
        1,
    );
    expect_station(&text, 2, |p| {
        matches!(p, StationProblem::KeelOffCentreline { .. })
    });
    let text = GOOD.replacen(
        "x = 5.0\noffsets = [[0.0, 0.0], [1.0, 0.0]",
        "x = 5.0\noffsets = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]",
        1,
    );
    expect_station(&text, 2, |p| {
        matches!(p, StationProblem::DuplicatePoint { point: 2, .. })
    });
    // Tumblehome (y decreasing with z) is allowed.
    let text = GOOD.replacen("[1.0, 2.0]]\n", "[1.0, 1.5], [0.8, 2.0]]\n", 3);
    load(&text).unwrap();
}

#[test]
fn missing_fields_are_named() {
    for (remove, field) in [
        ("lpp = 10.0\n", "lpp"),
        ("draft = 1.0\n", "draft"),
        ("kyy = 2.5\n", "mass.kyy"),
        ("vcg = 1.0\n", "mass.vcg"),
        ("name = \"box\"\n", "name"),
    ] {
        match load(&GOOD.replacen(remove, "", 1)) {
            Err(e @ HullError::MissingField { .. }) => {
                println!("{e}");
                assert!(
                    e.to_string().contains(&format!("`{field}`"))
                        && e.to_string().contains("test.toml")
                );
            }
            other => panic!("removing {remove:?}: {other:?}"),
        }
    }
    match load(&GOOD.replacen("x = 0.0\n", "", 1)) {
        Err(e @ HullError::MissingField { .. }) => {
            println!("{e}");
            assert!(e.to_string().contains("`station[1].x`"));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn toml_syntax_errors_report_file_and_line() {
    // Line 4 (1-based; the text starts with a newline) loses its closing quote / value.
    let text = GOOD.replacen("draft = 1.0", "draft = = 1.0", 1);
    match load(&text) {
        Err(e @ HullError::Toml { .. }) => {
            println!("{e}");
            if let HullError::Toml { line, file, .. } = &e {
                assert_eq!(*line, 4);
                assert_eq!(file, "test.toml");
            }
        }
        other => panic!("{other:?}"),
    }
    // Wrong type: a string for a number.
    let text = GOOD.replacen("lpp = 10.0", "lpp = \"ten\"", 1);
    match load(&text) {
        Err(e @ HullError::Toml { .. }) => {
            println!("{e}");
            assert!(matches!(e, HullError::Toml { line: 3, .. }));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn unknown_fields_are_rejected_with_their_name_and_line() {
    let text = GOOD.replacen("draft = 1.0", "draft = 1.0\nbeam = 2.0", 1);
    match load(&text) {
        Err(e @ HullError::Toml { .. }) => {
            println!("{e}");
            assert!(e.to_string().contains("beam"));
            assert!(matches!(e, HullError::Toml { line: 5, .. }));
        }
        other => panic!("{other:?}"),
    }
    let text = GOOD.replacen("x = 5.0", "x = 5.0\nz = 1.0", 1);
    match load(&text) {
        Err(e @ HullError::Toml { .. }) => {
            println!("{e}");
            assert!(e.to_string().contains('z'));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn too_few_stations_and_conflicting_mass_are_rejected() {
    let cut = GOOD.rfind("[[station]]").unwrap();
    match load(&GOOD[..cut]) {
        Err(e @ HullError::TooFewStations { count: 2, .. }) => println!("{e}"),
        other => panic!("{other:?}"),
    }
    let text = GOOD.replacen(
        "vcg = 1.0",
        "vcg = 1.0\nmass = 20500.0\ndisplacement = 20.5",
        1,
    );
    match load(&text) {
        Err(e @ HullError::ConflictingFields { .. }) => println!("{e}"),
        other => panic!("{other:?}"),
    }
    let text = GOOD.replacen("vcg = 1.0", "vcg = 1.0\ndisplacement = 20.0", 1);
    assert_eq!(load(&text).unwrap().mass.mass, 20_000.0);
}

#[test]
fn missing_file_is_an_io_error_naming_it() {
    let e = Hull::from_toml_file(std::path::Path::new("/nonexistent/hull.toml")).unwrap_err();
    println!("{e}");
    assert!(matches!(e, HullError::Io { .. }) && e.to_string().contains("/nonexistent/hull.toml"));
    let e = read_offsets_csv(std::path::Path::new("/nonexistent/o.csv")).unwrap_err();
    assert!(matches!(e, HullError::Io { .. }));
}

#[test]
fn offsets_csv_errors_name_file_line_and_field() {
    let ok = parse_offsets_csv("y,z\n0,-1\n0.5,-0.9\n1,0\n1.0,0.5\n", "o.csv").unwrap();
    assert_eq!(ok.len(), 4);
    for (text, line, field) in [
        ("y,q\n0,-1\n1,0\n", 1, "header"),
        ("y,z\n0,-1\n1,abc\n", 3, "z"),
        ("y,z\n0,-1\n-1,0\n", 3, "y"),
        ("y,z\n0,-1\nnan,0\n", 3, "y"),
        // z may decrease along a contour (a twin-skeg section, issue 11): no error for
        // "0,-1 then 1,-2"; a repeated point still is one.
        ("y,z\n0,-1\n0,-1\n", 3, "row"),
        ("y,z\n0.2,-1\n1,0\n", 2, "y"),
        ("y,z\n0,-1\n1,0,3\n", 3, "row"),
        ("y,z\n0,-1\n", 2, "row"),
    ] {
        match parse_offsets_csv(text, "o.csv") {
            Err(e @ HullError::Csv { .. }) => {
                println!("{e}");
                if let HullError::Csv {
                    line: l,
                    field: f,
                    file,
                    ..
                } = &e
                {
                    assert_eq!(
                        (*l, f.as_str(), file.as_str()),
                        (line, field, "o.csv"),
                        "{text:?}"
                    );
                }
            }
            other => panic!("{text:?}: {other:?}"),
        }
    }
}

#[test]
fn wetted_contour_and_half_breadth_clip_exactly() {
    let h = load(GOOD).unwrap();
    let s = &h.stations[1];
    // Box section: keel (0,0), bilge (1,0), deck edge (1,2); waterline at z = 1.
    let c = s.wetted_contour(1.0);
    assert_eq!(c, vec![[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]]);
    assert!(s.wetted_contour(0.0).is_empty() && s.wetted_contour(-1.0).is_empty());
    assert_eq!(s.half_breadth_at(0.5), 1.0);
    // A V section: clipped by interpolation.
    let v = hydro_coeffs::hull::Station {
        x: 0.0,
        points: vec![[0.0, 0.0], [2.0, 2.0], [1.0, 3.0]],
    };
    assert_eq!(v.wetted_contour(1.0), vec![[0.0, -1.0], [1.0, 0.0]]);
    // Outermost crossing with tumblehome: at z = 2.5 the polyline is at y = 1.5.
    assert_eq!(v.half_breadth_at(2.5), 1.5);
    assert_eq!(v.half_breadth_at(3.5), 0.0);
    // Immersed area of the V to z = 1: triangle 2 × (1 × 1 / 2) = 1 m², centroid 2/3 above keel.
    let p = v.immersed(1.0);
    assert!((p.area - 1.0).abs() < 1e-15 && (p.moment_z / p.area - 2.0 / 3.0).abs() < 1e-15);
    // Deck immersed: area clamps at the deck (V to z=2 plus trapezoid 2..3: 2·(2 + 0.5·(2+1)·1)).
    let p = v.immersed(10.0);
    assert!((p.area - 2.0 * (2.0 + 1.5)).abs() < 1e-12 && p.half_breadth == 0.0);
}

#[test]
fn the_documented_example_loads() {
    let doc = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/hull-format.md"),
    )
    .unwrap();
    let start = doc
        .find("```toml\n")
        .expect("toml example in docs/hull-format.md")
        + 8;
    let end = start + doc[start..].find("```").unwrap();
    let hull = Hull::from_toml_str(&doc[start..end], "docs/hull-format.md").unwrap();
    let h = hull.hydrostatics();
    println!(
        "docs example: {} V = {} m3, mass = {} kg",
        hull.name, h.volume, hull.mass.mass
    );
    // The example's box: 10 × 2 × 1 m → ∇ = 20 m³ (exact for polygon sections and Simpson).
    assert!((h.volume - 20.0).abs() < 1e-12);
    assert_eq!(hull.mass.mass, 20_500.0);
}

#[test]
fn wetted_contour_with_the_deck_immersed_is_extended_wall_sided() {
    let v = hydro_coeffs::hull::Station {
        x: 0.0,
        points: vec![[0.0, 0.0], [2.0, 2.0], [1.0, 3.0]],
    };
    assert_eq!(
        v.wetted_contour(4.0),
        vec![[0.0, -4.0], [2.0, -2.0], [1.0, -1.0], [1.0, 0.0]]
    );
    assert_eq!(
        v.wetted_contour(3.0),
        vec![[0.0, -3.0], [2.0, -1.0], [1.0, 0.0]]
    );
}
