//! Wigley I and III (Journée 1992, Delft report 909) against the measured points copied second
//! hand in validation/wigley_journee1992_exp_points_secondhand.csv (confidence B).
//!
//! Acceptance (issue 3): heave RAO within 15 % of every measured point at Fn 0.2 and 0.3. Pitch
//! (only zero-speed points are available), the restrained-model wave loads and the forced-heave
//! coefficients are compared and reported. The file's pitch normalisation is θa/(2πζa/L) (the michell
//! author's finding); shipsim's θa/(kζa) is converted with θa/(2πζa/L) = [θa/(kζa)]/(λ/L).

use crate::strip_common::*;
use hydro_coeffs::hull::Hull;
use hydro_coeffs::strip::{StripModel, StripOptions};

struct Point {
    hull: String,
    froude: f64,
    group: String,
    x: f64,
    y_name: String,
    y: f64,
}

fn points() -> Vec<Point> {
    let path = validation_dir().join("wigley_journee1992_exp_points_secondhand.csv");
    let (h, rows) = read_csv(&path);
    let (ch, cf, cg, cx, cyn, cy) = (
        column(&h, "hull"),
        column(&h, "Fn"),
        column(&h, "quantity_group"),
        column(&h, "x_value"),
        column(&h, "y_name"),
        column(&h, "y_value"),
    );
    rows.iter()
        .filter(|r| r[cx] != "peak")
        .map(|r| Point {
            hull: r[ch].clone(),
            froude: num(&r[cf]),
            group: r[cg].clone(),
            x: num(&r[cx]),
            y_name: r[cyn].clone(),
            y: num(&r[cy]),
        })
        .collect()
}

fn model_for(name: &str) -> Option<(Hull, StripModel)> {
    let file = match name {
        "I" => "wigley1",
        "III" => "wigley3",
        _ => return None,
    };
    let hull = load_hull(file);
    let model = StripModel::new(&hull, &StripOptions::default()).expect("Wigley strip model");
    Some((hull, model))
}

#[test]
fn wigley_heave_rao_within_15_percent_of_journee_measurements() {
    let pts = points();
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    println!("hull  Fn   λ/L    measured  shipsim  error%");
    for name in ["III", "I"] {
        let (hull, model) = model_for(name).expect("hull");
        let speed_per_fn = (hull.g * hull.lpp).sqrt();
        for p in pts.iter().filter(|p| {
            p.hull == name
                && p.group == "table8_head_waves_motions"
                && p.y_name == "heave_a/zeta_a"
                && (p.froude == 0.2 || p.froude == 0.3)
        }) {
            let w0 = omega0_for(p.x, hull.lpp, hull.g);
            let fr = &model
                .frequency_response(&[w0], p.froude * speed_per_fn)
                .expect("response")[0];
            let err = 100.0 * (fr.heave_rao() - p.y) / p.y;
            println!(
                "{name:>4} {:.1}  {:5.3}  {:7.3}  {:7.3}  {err:+6.1}",
                p.froude,
                p.x,
                p.y,
                fr.heave_rao()
            );
            worst = worst.max(err.abs());
            checked += 1;
        }
    }
    println!("worst heave error {worst:.1}% over {checked} measured points");
    // 8 points in the file: III Fn 0.2 (3), III Fn 0.3 (4), I Fn 0.3 (1).
    assert_eq!(checked, 8, "expected 8 measured heave points at Fn 0.2/0.3");
    // Acceptance tolerance of issue 3. Strip theory neglects 3-D and forward-speed interaction
    // effects that matter on this slender 3 m model near resonance; the measured points themselves
    // carry model-test scatter of a few per cent.
    assert!(worst <= 15.0, "worst heave error {worst:.1}% > 15%");
}

#[test]
fn wigley_iii_zero_speed_heave_and_pitch_reported() {
    let pts = points();
    let (hull, model) = model_for("III").expect("hull");
    println!("Wigley III, Fn 0: quantity            λ/L   measured  shipsim  error%");
    let mut worst_heave: f64 = 0.0;
    let mut worst_pitch: f64 = 0.0;
    for p in pts
        .iter()
        .filter(|p| p.hull == "III" && p.group == "table10_head_waves_zero_speed")
    {
        let w0 = omega0_for(p.x, hull.lpp, hull.g);
        let fr = &model.frequency_response(&[w0], 0.0).expect("response")[0];
        let (value, is_pitch) = if p.y_name.starts_with("heave") {
            (fr.heave_rao(), false)
        } else {
            // θa/(2πζa/L) = θa/(kζa) · (k L / 2π) = pitch_rao / (λ/L).
            (fr.pitch_rao() / p.x, true)
        };
        let err = 100.0 * (value - p.y) / p.y;
        println!(
            "  {:<24} {:5.3}  {:7.3}  {:7.3}  {err:+6.1}",
            p.y_name, p.x, p.y, value
        );
        if is_pitch {
            worst_pitch = worst_pitch.max(err.abs());
        } else {
            worst_heave = worst_heave.max(err.abs());
        }
    }
    println!(
        "zero speed: worst heave error {worst_heave:.1}%, worst pitch error {worst_pitch:.1}%"
    );
    // Report-first comparison (the acceptance asks for Fn 0.2/0.3 heave only). The bound is a
    // gross-error guard: with the θa/(kζa) normalisation instead of 2π/L the pitch values would be
    // off by a factor λ/L (up to 100 %), and a sign or phase error in the excitation shows up as
    // tens of per cent.
    assert!(worst_heave <= 20.0 && worst_pitch <= 25.0);
}

#[test]
fn wigley_iii_wave_loads_and_forced_heave_reported() {
    let pts = points();
    let (hull, model) = model_for("III").expect("hull");
    let rho_vol = hull.rho * model.volume();
    let speed_per_fn = (hull.g * hull.lpp).sqrt();
    let c = model.restoring();
    let mut worst_f3: f64 = 0.0;
    println!("Wigley III restrained wave loads, Fn 0.3:");
    println!("  quantity               λ/L   measured  shipsim  error%");
    for p in pts
        .iter()
        .filter(|p| p.hull == "III" && p.group == "table6_wave_loads_restrained")
    {
        let w0 = omega0_for(p.x, hull.lpp, hull.g);
        let k = w0 * w0 / hull.g;
        let exc = model
            .excitation(w0, p.froude * speed_per_fn)
            .expect("excitation")
            .total();
        let value = if p.y_name.starts_with("|F3|") {
            exc[0].norm() / c[(0, 0)]
        } else {
            exc[1].norm() / (k * c[(1, 1)])
        };
        let err = 100.0 * (value - p.y) / p.y;
        if p.y_name.starts_with("|F3|") {
            worst_f3 = worst_f3.max(err.abs());
        }
        println!(
            "  {:<22} {:5.3}  {:7.3}  {:7.3}  {err:+6.1}",
            p.y_name, p.x, p.y, value
        );
    }
    println!("Wigley III forced heave / pitch coefficients (STF, no end terms):");
    println!("  quantity                          ω'    Fn   measured  shipsim  error%");
    for p in pts.iter().filter(|p| {
        p.hull == "III" && (p.group == "table2_forced_heave" || p.group == "table3_forced_pitch")
    }) {
        let we = p.x / (hull.lpp / hull.g).sqrt();
        let (a, b) = model
            .coefficients(we, p.froude * speed_per_fn)
            .expect("coefficients");
        let s = (hull.lpp / hull.g).sqrt();
        let value = match p.y_name.as_str() {
            "A33/(rho*Vol)" => a[(0, 0)] / rho_vol,
            "B33/(rho*Vol)*sqrt(L/g)" => b[(0, 0)] / rho_vol * s,
            "B55/(rho*Vol*L^2)*sqrt(L/g)" => b[(1, 1)] / (rho_vol * hull.lpp * hull.lpp) * s,
            other => panic!("unexpected quantity {other}"),
        };
        let err = 100.0 * (value - p.y) / p.y;
        println!(
            "  {:<32} {:4.2}  {:.1}  {:7.3}  {:7.3}  {err:+6.1}",
            p.y_name, p.x, p.froude, p.y, value
        );
    }
    // Gross-error guard on the heave wave force (measured on the restrained model): the
    // Haskind/STF excitation should be within the ~15 % that strip theory achieves on heave.
    assert!(worst_f3 <= 20.0, "heave wave load error {worst_f3:.1}%");
}
