//! Long- and short-wave limits of the heave and pitch RAOs (docs/theory.md §5, V13).
//!
//! Long waves: the ship follows the wave, heave → 1 with phase 0, bow-down pitch lags the crest by
//! a quarter period (phase → −90°). The pitch amplitude tends to I′/(I′ + ∇(z_B − z_G)), with
//! I′ = I_wp − M_wp²/A_wp the waterplane's second moment about the LCF (= `i_long`), because C55
//! keeps ρg∇(z_B − z_G) while the strip-theory excitation has no matching term (the FK surge
//! force's moment and the surge inertia that would cancel it are not modelled): a static solve
//! of C ξ = X^FK(k → 0) gives exactly this value. For ships it is 1.015–1.02.
//! Short waves: the exciting forces decay like e^{−kT}, so both RAOs → 0.

use crate::strip_common::*;
use hydro_coeffs::strip::{StripModel, StripOptions};

#[test]
fn long_and_short_wave_limits() {
    for (name, fn_) in [
        ("s175", 0.0),
        ("s175", 0.25),
        ("wigley3", 0.0),
        ("wigley3", 0.3),
    ] {
        let hull = load_hull(name);
        let model = StripModel::new(&hull, &StripOptions::default()).expect("model");
        let hs = hull.hydrostatics();
        // z_B − z_G = KB − KG.
        let expected_pitch = hs.i_long / (hs.i_long + hs.volume * (hs.kb - hull.mass.vcg));
        let speed = fn_ * (hull.g * hull.lpp).sqrt();
        println!(
            "{name} Fn {fn_}: expected long-wave pitch I'/(I'+∇(zB−zG)) = {expected_pitch:.5}"
        );
        let long = [20.0, 100.0, 400.0];
        let omegas: Vec<f64> = long
            .iter()
            .map(|l| omega0_for(*l, hull.lpp, hull.g))
            .collect();
        let res = model
            .frequency_response(&omegas, speed)
            .expect("long waves");
        for (l, fr) in long.iter().zip(&res) {
            println!(
                "  λ/L {l:6.1}: heave {:.5} phase {:7.2}°, pitch {:.5} phase {:7.2}°",
                fr.heave_rao(),
                fr.heave_phase().to_degrees(),
                fr.pitch_rao(),
                fr.pitch_phase().to_degrees()
            );
        }
        let fr = &res[2];
        // At λ/L = 400 the dynamic terms ω²(m + A33)/C33 and the O(kT) FK decay are below
        // 0.1 %; 0.5 % in amplitude and 1° in phase leave room for the slow (log ω) growth of
        // the low-frequency added mass.
        assert!(
            (fr.heave_rao() - 1.0).abs() < 5e-3,
            "heave {}",
            fr.heave_rao()
        );
        assert!(fr.heave_phase().to_degrees().abs() < 1.0);
        assert!(
            (fr.pitch_rao() - expected_pitch).abs() < 5e-3,
            "pitch {}",
            fr.pitch_rao()
        );
        assert!((fr.pitch_phase().to_degrees() + 90.0).abs() < 1.0);
        // The approach is monotone towards the limit from λ/L = 20 to 400 in heave.
        assert!(
            (res[2].heave_rao() - 1.0).abs() <= (res[0].heave_rao() - 1.0).abs() + 1e-6,
            "heave approaches 1"
        );

        let short = [0.2, 0.1, 0.05];
        let omegas: Vec<f64> = short
            .iter()
            .map(|l| omega0_for(*l, hull.lpp, hull.g))
            .collect();
        let res = model
            .frequency_response(&omegas, speed)
            .expect("short waves");
        for (l, fr) in short.iter().zip(&res) {
            println!(
                "  λ/L {l:5.2}: heave {:.2e}, pitch {:.2e}, |X3|/C33 {:.2e}",
                fr.heave_rao(),
                fr.pitch_rao(),
                fr.excitation[0].norm() / hs.c33
            );
        }
        // e^{−kT} at λ/L = 0.05 is e^{−2π T/(0.05 L)} < 1e-3 for both hulls (T/L ≥ 0.054);
        // 1e-2 bounds both RAOs with margin for the diffraction part.
        for fr in &res[1..] {
            assert!(fr.heave_rao() < 1e-2 && fr.pitch_rao() < 1e-2);
        }
    }
}
