//! S-175 heave and pitch RAOs in head seas against VERES (STF strip theory, computed, confidence A
//! as a copy of the program output; validation/README.md, S-175 VERES RAOs).
//!
//! Acceptance (issue 3): at 0, 10 and 20 knots, for 0.5 ≤ λ/L ≤ 2.5, the heave and pitch amplitude
//! within 5 % of VERES's peak value at every λ/L; the max and mean errors are printed.
//!
//! What is compared: VERES reports motions at G (2.547 m aft of Lpp/2, 9.55 m above BL); shipsim
//! at O on the waterline above the LCG, i.e. on the same vertical. Heave and pitch amplitudes do
//! not depend on the height of the reference point in a heave–pitch model, so amplitudes compare
//! directly. Phases: the README leaves VERES's phase origin (Lpp/2 or G) open and notes its pitch is
//! bow-up positive; the second test below compares the complex values with the crest at G (= O
//! here, same x) and pitch negated, and reports the phase differences.

use crate::strip_common::*;
use hydro_coeffs::strip::{StripModel, StripOptions};
use hydro_coeffs::C64;

struct Row {
    knots: f64,
    lambda_over_l: f64,
    omega0: f64,
    speed: f64,
    heave: f64,
    pitch: f64,
    /// VERES complex heave per unit ζa (as in the file).
    heave_c: C64,
    /// VERES complex pitch [rad/m], bow-up positive.
    pitch_c: C64,
}

fn veres_rows(knots: f64) -> Vec<Row> {
    let path = validation_dir().join("s175_veres_computed_heave_pitch_head_seas.csv");
    let (h, rows) = read_csv(&path);
    let (ck, cu, cw, cl, c3, c5) = (
        column(&h, "speed_knots"),
        column(&h, "speed_m_s"),
        column(&h, "omega0_rad_s"),
        column(&h, "lambda_over_L"),
        column(&h, "heave_amp_over_zeta_a"),
        column(&h, "pitch_amp_over_k_zeta_a"),
    );
    rows.iter()
        .map(|r| Row {
            knots: num(&r[ck]),
            lambda_over_l: num(&r[cl]),
            omega0: num(&r[cw]),
            speed: num(&r[cu]),
            heave: num(&r[c3]),
            pitch: num(&r[c5]),
            heave_c: C64::new(
                num(&r[column(&h, "heave_re")]),
                num(&r[column(&h, "heave_im")]),
            ),
            pitch_c: C64::new(
                num(&r[column(&h, "pitch_re_rad_per_m")]),
                num(&r[column(&h, "pitch_im_rad_per_m")]),
            ),
        })
        .filter(|r| (r.knots - knots).abs() < 1e-9)
        .collect()
}

#[test]
fn s175_heave_and_pitch_within_5_percent_of_veres_peak() {
    let hull = load_hull("s175");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("S-175 strip model");
    let hs = hull.hydrostatics();
    println!(
        "S-175: volume {:.1} m3, mass {:.1} t, LCG {:.3} m, KG {:.3} m, kyy {:.2} m, C33 {:.4e}, C55 {:.4e}",
        hs.volume,
        hull.mass.mass / 1e3,
        hull.mass.lcg,
        hull.mass.vcg,
        hull.mass.kyy,
        hs.c33,
        hs.c55
    );
    let mut worst: f64 = 0.0;
    for knots in [0.0, 10.0, 20.0] {
        let all = veres_rows(knots);
        assert!(all.len() >= 30, "VERES rows for {knots} kn: {}", all.len());
        let rows: Vec<&Row> = all
            .iter()
            .filter(|r| (0.5..=2.5).contains(&r.lambda_over_l))
            .collect();
        let speed = rows[0].speed;
        let omegas: Vec<f64> = rows.iter().map(|r| r.omega0).collect();
        let res = model
            .frequency_response(&omegas, speed)
            .expect("frequency response");
        let heave_peak = rows.iter().map(|r| r.heave).fold(0.0, f64::max);
        let pitch_peak = rows.iter().map(|r| r.pitch).fold(0.0, f64::max);
        println!(
            "--- {knots} kn (U = {speed:.4} m/s): VERES peaks heave {heave_peak:.4}, pitch {pitch_peak:.4}"
        );
        println!("  λ/L    ω_e    heave  VERES  err%pk | pitch  VERES  err%pk");
        let (mut max3, mut max5, mut sum3, mut sum5): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
        for (r, fr) in rows.iter().zip(&res) {
            let e3 = 100.0 * (fr.heave_rao() - r.heave) / heave_peak;
            let e5 = 100.0 * (fr.pitch_rao() - r.pitch) / pitch_peak;
            println!(
                "  {:5.3}  {:5.3}  {:5.3}  {:5.3}  {:6.2} | {:5.3}  {:5.3}  {:6.2}",
                r.lambda_over_l,
                fr.omega_e,
                fr.heave_rao(),
                r.heave,
                e3,
                fr.pitch_rao(),
                r.pitch,
                e5
            );
            max3 = max3.max(e3.abs());
            max5 = max5.max(e5.abs());
            sum3 += e3.abs();
            sum5 += e5.abs();
        }
        let n = rows.len() as f64;
        println!(
            "  {knots} kn: heave error max {max3:.2}% mean {:.2}% of peak; pitch error max {max5:.2}% mean {:.2}% of peak ({} points)",
            sum3 / n,
            sum5 / n,
            rows.len()
        );
        worst = worst.max(max3).max(max5);
    }
    // Acceptance tolerance of issue 3: 5 % of VERES's peak. Both codes are STF strip theory with
    // close-fit sections, so the remaining differences come from the section method (panel count,
    // irregular-frequency treatment), station integration and mass data; see the closing note.
    assert!(
        worst <= 5.0,
        "worst error {worst:.2}% of the VERES peak exceeds 5%"
    );
}

fn wrap_deg(d: f64) -> f64 {
    let mut d = d % 360.0;
    if d > 180.0 {
        d -= 360.0;
    }
    if d < -180.0 {
        d += 360.0;
    }
    d
}

#[test]
fn s175_phases_agree_with_veres_with_the_crest_at_g() {
    // VERES: motion = Re{(Re + i Im) ζa e^{iω_e t}} (README, inferred), pitch bow-up positive.
    // shipsim: crest at O (above the LCG = G's x), pitch bow-down positive. If VERES's phase
    // origin is G the phases agree directly after negating pitch; were it Lpp/2 they would differ
    // by k·2.55 m (up to 10° at λ/L = 0.5).
    let hull = load_hull("s175");
    let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
    let mut worst: f64 = 0.0;
    for knots in [0.0, 10.0, 20.0] {
        let all = veres_rows(knots);
        let rows: Vec<&Row> = all
            .iter()
            .filter(|r| (0.5..=2.5).contains(&r.lambda_over_l))
            .collect();
        let omegas: Vec<f64> = rows.iter().map(|r| r.omega0).collect();
        let res = model
            .frequency_response(&omegas, rows[0].speed)
            .expect("frequency response");
        let heave_peak = rows.iter().map(|r| r.heave).fold(0.0, f64::max);
        let pitch_peak = rows.iter().map(|r| r.pitch).fold(0.0, f64::max);
        println!("--- {knots} kn: phase [deg] shipsim / VERES (pitch negated), difference");
        for (r, fr) in rows.iter().zip(&res) {
            let p3 = fr.heave_phase().to_degrees();
            let v3 = r.heave_c.arg().to_degrees();
            let p5 = fr.pitch_phase().to_degrees();
            let v5 = (-r.pitch_c).arg().to_degrees();
            let (d3, d5) = (wrap_deg(p3 - v3), wrap_deg(p5 - v5));
            println!(
                "  λ/L {:5.3}: heave {p3:7.1} / {v3:7.1} ({d3:+6.1}) | pitch {p5:7.1} / {v5:7.1} ({d5:+6.1})",
                r.lambda_over_l
            );
            // Phases are only meaningful where the amplitude is not near a zero: compare where
            // the VERES amplitude is at least 20 % of its peak.
            if r.heave >= 0.2 * heave_peak {
                worst = worst.max(d3.abs());
            }
            if r.pitch >= 0.2 * pitch_peak {
                worst = worst.max(d5.abs());
            }
        }
    }
    println!("worst phase difference where amplitude >= 20% of peak: {worst:.1} deg");
    // 6°: the amplitudes agree within 5 % of the peak; on the flank of the 20 kn heave resonance
    // (relative width ~20 %) a 1–2 % shift of the natural frequency is a few degrees of phase.
    assert!(worst < 6.0, "worst phase difference {worst:.1} deg");
}

/// Max and mean |error| in % of VERES's peak for heave and pitch at one speed, 0.5 ≤ λ/L ≤ 2.5.
fn errors_vs_veres(model: &StripModel, knots: f64) -> [f64; 4] {
    let all = veres_rows(knots);
    let rows: Vec<&Row> = all
        .iter()
        .filter(|r| (0.5..=2.5).contains(&r.lambda_over_l))
        .collect();
    let omegas: Vec<f64> = rows.iter().map(|r| r.omega0).collect();
    let res = model
        .frequency_response(&omegas, rows[0].speed)
        .expect("frequency response");
    let hp = rows.iter().map(|r| r.heave).fold(0.0, f64::max);
    let pp = rows.iter().map(|r| r.pitch).fold(0.0, f64::max);
    let mut e = [0.0f64; 4];
    for (r, fr) in rows.iter().zip(&res) {
        let e3 = (100.0 * (fr.heave_rao() - r.heave) / hp).abs();
        let e5 = (100.0 * (fr.pitch_rao() - r.pitch) / pp).abs();
        e[0] = e[0].max(e3);
        e[1] += e3 / rows.len() as f64;
        e[2] = e[2].max(e5);
        e[3] += e5 / rows.len() as f64;
    }
    e
}

#[test]
fn s175_sensitivity_of_the_remaining_difference() {
    // Diagnosis of the remaining difference (largest at the 20 kn heave resonance, λ/L ≈ 1.08).
    // VERES's own excitation forces (input.re8 of the same MSS folder, read by hand for this
    // study: 20 kn, ω0 = 0.524–0.598 rad/s) agree with shipsim's FK + Haskind/STF excitation
    // within 1 % in |X3| and 1.5 % in |X5|, so the difference sits in the radiation coefficients,
    // amplified by the resonance. Candidates printed here: end terms, mass (VERES's specified
    // 24 589 t), and the 2-D section discretisation (VERES panels each section on its offset points,
    // 8–14 panels per half section here, without extrapolation; shipsim re-panels to N = 32 and
    // Richardson-extrapolates).
    use hydro_coeffs::section::SolverOptions;
    let hull = load_hull("s175");
    let coarse = |segments: usize| StripOptions {
        end_terms: false,
        solver: SolverOptions {
            segments,
            richardson: false,
            ..SolverOptions::default()
        },
        ..StripOptions::default()
    };
    let mut heavier = hull.clone().into_parts();
    heavier.mass.mass = 24_589.0e3; // VERES "specified" displacement [t → kg]
    let heavier = hydro_coeffs::hull::Hull::new(heavier, "s175-heavier").unwrap();
    let variants: Vec<(&str, StripModel)> = vec![
        (
            "default (N=32, Richardson)",
            StripModel::new(&hull, &StripOptions::default()).unwrap(),
        ),
        (
            "end terms on",
            StripModel::new(
                &hull,
                &StripOptions {
                    end_terms: true,
                    ..StripOptions::default()
                },
            )
            .unwrap(),
        ),
        (
            "mass 24 589 t",
            StripModel::new(&heavier, &StripOptions::default()).unwrap(),
        ),
        (
            "N=32, no Richardson",
            StripModel::new(&hull, &coarse(32)).unwrap(),
        ),
        (
            "N=12, no Richardson",
            StripModel::new(&hull, &coarse(12)).unwrap(),
        ),
        (
            "N=8, no Richardson",
            StripModel::new(&hull, &coarse(8)).unwrap(),
        ),
    ];
    println!("variant                      | speed | heave max / mean | pitch max / mean  (% of VERES peak)");
    let mut worst = Vec::new();
    for (name, model) in &variants {
        let mut w: f64 = 0.0;
        for knots in [0.0, 10.0, 20.0] {
            let e = errors_vs_veres(model, knots);
            println!(
                "{name:<28} | {knots:4.0}  | {:5.2} / {:4.2}      | {:5.2} / {:4.2}",
                e[0], e[1], e[2], e[3]
            );
            w = w.max(e[0]).max(e[2]);
        }
        worst.push(w);
    }
    // The VERES-like coarse sections (N = 8–12, no extrapolation) must agree better with VERES
    // than the converged default; the mass and end-term variants are printed for the record.
    assert!(
        worst[4] < worst[0] && worst[5] < worst[0],
        "worst errors {worst:?}"
    );
}
