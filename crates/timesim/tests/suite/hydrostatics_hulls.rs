//! The wetted-surface hydrostatics on the project's hull files against the hull module's own
//! hydrostatics (an independent implementation: clipped contours per draft and trim) and the strip
//! model's restoring matrix (docs/theory.md §3, §7.2, V15).

use crate::hydrostatics_support as support;

use std::path::{Path, PathBuf};

use hydro_coeffs::hull::Hull;
use hydro_coeffs::strip::{StripModel, StripOptions};
use nalgebra::Matrix2;
use support::*;
use timesim::hydrostatics::{PressureVariant, WettedSurface};

fn hull_files() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../hulls");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("hulls/ directory")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no hull files in {}", dir.display());
    files
}

fn load(path: &Path) -> Hull {
    Hull::from_toml_file(path).unwrap_or_else(|e| panic!("{e}"))
}

fn fd_stiffness(ws: &WettedSurface, d3: f64, d5: f64) -> Matrix2<f64> {
    let f = |x3: f64, x5: f64| {
        let r = ws.restoring_force(x3, x5, &StillWater, 0.0, PressureVariant::Paper);
        [r.heave, r.pitch]
    };
    let (p3, m3, p5, m5) = (f(d3, 0.0), f(-d3, 0.0), f(0.0, d5), f(0.0, -d5));
    Matrix2::new(
        -(p3[0] - m3[0]) / (2.0 * d3),
        -(p5[0] - m5[0]) / (2.0 * d5),
        -(p3[1] - m3[1]) / (2.0 * d3),
        -(p5[1] - m5[1]) / (2.0 * d5),
    )
}

#[test]
fn linear_restoring_equals_hull_and_strip_hydrostatics() {
    for path in hull_files() {
        let hull = load(&path);
        let ws = WettedSurface::new(&hull, hull.mass.lcg).unwrap();
        let hs = hull.hydrostatics();
        let c = ws.linear_restoring();
        let strip = StripModel::new(&hull, &StripOptions::default())
            .unwrap()
            .restoring();
        let scale_off = (hs.c33 * hs.c55).sqrt();
        let e33 = (c[(0, 0)] - hs.c33).abs() / hs.c33;
        let e35 = (c[(0, 1)] - hs.c35).abs() / scale_off;
        // The hull writes C55's volume term as ρg∇(z_B − z_G); the nonlinear force's Jacobian has
        // ρg∇z_B − m g z_G. They differ by (ρ∇ − m) g z_G when the file's mass is not exactly ρ∇.
        let z_g = hull.mass.vcg - hull.draft;
        let mass_term = (hull.rho * hs.volume - hull.mass.mass) * hull.g * z_g;
        let e55_raw = (c[(1, 1)] - hs.c55).abs() / hs.c55;
        let e55 = (c[(1, 1)] - hs.c55 - mass_term).abs() / hs.c55;
        let ev = (ws.displaced_volume() - hs.volume).abs() / hs.volume;
        // StripModel::restoring is the hull's C (ρg∇(z_B − z_G) form): same comparison.
        let mut cs = c;
        cs[(1, 1)] -= mass_term;
        let es = (cs - strip).abs().max() / hs.c33.max(hs.c55);
        println!(
            "{}: C33 {:.6e} (hull {:.6e}, rel {e33:.1e}); C35 {:.6e} (hull {:.6e}, rel {e35:.1e}); C55 {:.6e} (hull {:.6e}, raw rel {e55_raw:.1e}, after the (ρ∇−m)g z_G term {e55:.1e}); vs StripModel::restoring max rel {es:.1e}; ∇ {:.4} vs {:.4} (rel {ev:.1e})",
            hull.name, c[(0, 0)], hs.c33, c[(0, 1)], hs.c35, c[(1, 1)], hs.c55, ws.displaced_volume(), hs.volume
        );
        // Same Simpson weights and exact polygon clipping in both codes: round-off only (1e-9 leaves
        // room for the different summation order of the parallel-axis shift in the hull code).
        assert!(e33 < 1e-9 && e35 < 1e-9 && e55 < 1e-9 && ev < 1e-9 && es < 1e-9);
        // ρ∇ = m is imposed (or nearly) by every hull file: the raw difference stays tiny.
        assert!(e55_raw < 1e-3);
        // FD Jacobian of the nonlinear force at rest (steps 1 mm, 1e-5 rad; offset vertices at the
        // waterline make db_w/dz jump, an O(δ) error ≈ 1e-4 at most).
        let k = fd_stiffness(&ws, 1e-3, 1e-5);
        let ek = [
            (k[(0, 0)] - c[(0, 0)]).abs() / c[(0, 0)],
            (k[(0, 1)] - c[(0, 1)]).abs() / scale_off,
            (k[(1, 0)] - c[(1, 0)]).abs() / scale_off,
            (k[(1, 1)] - c[(1, 1)]).abs() / c[(1, 1)],
        ];
        println!("  FD Jacobian rel err {ek:?}");
        assert!(ek.iter().all(|&v| v < 3e-4));
    }
}

#[test]
fn static_equilibrium_matches_the_hull_module() {
    for path in hull_files() {
        let hull = load(&path);
        let hs = hull.hydrostatics();
        let mg = hull.mass.mass * hull.g;
        // V15 on the file as it is: the residual force is what the hull's own ∇ and LCB predict.
        let ws = WettedSurface::new(&hull, hull.mass.lcg).unwrap();
        let f = ws.restoring_force(0.0, 0.0, &StillWater, 0.0, PressureVariant::Paper);
        let f3_hull = hull.rho * hull.g * hs.volume - mg;
        let f5_hull = -hull.rho * hull.g * hs.volume * (hs.lcb - hull.mass.lcg);
        println!(
            "{}: at rest F3 = {:.4e} N ({:.2e} mg; hull: {:.4e}), F5 = {:.4e} N·m ({:.2e} mg·L; hull: {:.4e}), wetted volume {:.4} m³",
            hull.name, f.heave, f.heave / mg, f3_hull, f.pitch, f.pitch / (mg * hull.lpp), f5_hull, f.wetted_volume
        );
        assert!((f.heave - f3_hull).abs() < 1e-9 * mg);
        assert!((f.pitch - f5_hull).abs() < 1e-9 * mg * hull.lpp);
        // With m = ρ∇ and LCG = LCB from the hull module, the ship floats at rest: F = 0 to round-off.
        let mut balanced = hull.clone().into_parts();
        balanced.mass.mass = hull.rho * hs.volume;
        balanced.mass.lcg = hs.lcb;
        let balanced = Hull::new(balanced, "balanced").unwrap();
        let ws = WettedSurface::new(&balanced, balanced.mass.lcg).unwrap();
        let f = ws.restoring_force(0.0, 0.0, &StillWater, 0.0, PressureVariant::Paper);
        let mg = balanced.mass.mass * hull.g;
        println!(
            "  balanced (m = ρ∇, LCG = LCB): F3 = {:.2e} mg, F5 = {:.2e} mg·L",
            f.heave / mg,
            f.pitch / (mg * hull.lpp)
        );
        assert!(f.heave.abs() < 1e-9 * mg && f.pitch.abs() < 1e-9 * mg * hull.lpp);
        // And at the hull module's free-floating equilibrium (draft, trim by its Newton iteration),
        // expressed as heave/pitch about O, the wetted-surface force vanishes too.
        let eq = hull.equilibrium().unwrap();
        let x5 = eq.trim;
        let x3 = hull.draft - eq.draft - hull.mass.lcg * eq.trim;
        let ws = WettedSurface::new(&hull, hull.mass.lcg).unwrap();
        let f = ws.restoring_force(x3, x5, &StillWater, 0.0, PressureVariant::Paper);
        let mg = hull.mass.mass * hull.g;
        println!("  at the hull's equilibrium (draft {:.5} m, trim {:.3e} rad → x3 {:.3e} m, x5 {:.3e}): F3 = {:.2e} mg, F5 = {:.2e} mg·L", eq.draft, eq.trim, x3, x5, f.heave / mg, f.pitch / (mg * hull.lpp));
        // The Newton iteration's own tolerance bounds this (1e-6 of mg is a 0.1 mm draft error on these hulls).
        assert!(f.heave.abs() < 1e-6 * mg && f.pitch.abs() < 1e-6 * mg * hull.lpp);
    }
}

#[test]
fn restrained_hulls_in_a_long_wave_second_order_force() {
    // Uniform elevation ±ζ (k → 0), ship held at x = 0: the second-order heave force per variant
    // (docs/theory.md §7.3). Where the waterline breadth grows with z (flare) B's is positive and P's negative.
    for path in hull_files() {
        let hull = load(&path);
        let ws = WettedSurface::new(&hull, hull.mass.lcg).unwrap();
        let c33 = ws.linear_restoring()[(0, 0)];
        let s0 = ws.static_force();
        let zeta = hull.lpp / 80.0 * 0.5; // half the paper's 1/40-steepness amplitude at λ = L
        let mut line = format!("{}: ζ = ±{zeta:.3} m:", hull.name);
        for z in [zeta, -zeta] {
            let p = ws.restoring_force(0.0, 0.0, &UniformElevation(z), 0.0, PressureVariant::Paper);
            let b = ws.restoring_force(
                0.0,
                0.0,
                &UniformElevation(z),
                0.0,
                PressureVariant::Buoyancy,
            );
            let nl_p = p.heave - s0[0];
            let nl_b = b.heave - s0[0] - c33 * z;
            line += &format!(
                " [{z:+.3}: P {:+.3e} N, B {:+.3e} N = {:+.2}% of ρgA_wp ζ]",
                nl_p,
                nl_b,
                100.0 * nl_b / (c33 * z.abs())
            );
            assert!(nl_p.is_finite() && nl_b.is_finite());
        }
        println!("{line}");
    }
}

#[test]
fn long_wave_froude_krylov_is_the_strip_froude_krylov_long_wave_limit() {
    // The strip model's Froude–Krylov f3 = ρg e^{ikx} ∫ e^{kz} dy → ρg b e^{ikx} as kT → 0 (docs/theory.md
    // §4.1): X_FK − X_lw must vanish like O(kT) at fixed kL, and its phase convention (e^{+ikx}, x from
    // O, pitch −∫x f3) must agree with long_wave_froude_krylov's.
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../hulls/s175.toml");
    let hull = load(&path);
    let ws = WettedSurface::new(&hull, hull.mass.lcg).unwrap();
    let strip = StripModel::new(&hull, &StripOptions::default()).unwrap();
    let mut previous: Option<f64> = None;
    for lambda_over_l in [5.0, 10.0, 20.0, 40.0] {
        let k = 2.0 * std::f64::consts::PI / (lambda_over_l * hull.lpp);
        let omega0 = (k * hull.g).sqrt();
        let fr = &strip.frequency_response(&[omega0], 0.0).unwrap()[0];
        let lw = ws.long_wave_froude_krylov(fr.wavenumber);
        let e3 = (fr.froude_krylov[0] - lw[0]).norm() / lw[0].norm();
        let e5 = (fr.froude_krylov[1] - lw[1]).norm() / (lw[0].norm() * hull.lpp);
        let kt = fr.wavenumber * hull.draft;
        println!("S-175 λ/L = {lambda_over_l}: kT = {kt:.4}, |FK − X_lw| heave {e3:.3e} (/kT = {:.3}), pitch {e5:.3e} (/kT = {:.3})", e3 / kt, e5 / kt);
        // First order in kT with an O(1) constant (the heave deficit is ≈ k·∇/A_wp, 0.8 kT for the S-175).
        assert!(e3 < 1.5 * kt && e5 < 1.5 * kt);
        if let Some(p) = previous {
            // Halving k halves the difference (O(kT)): ratio between 1.6 and 2.4.
            let r = p / e3;
            assert!((1.6..2.4).contains(&r), "ratio {r}");
        }
        previous = Some(e3);
    }
}

/// ζ = ζa cos(kx + ωt), for the restrained-ship asymmetry report.
struct Head {
    amplitude: f64,
    k: f64,
    omega: f64,
}
impl timesim::wave::WaveField for Head {
    fn elevation(&self, x: f64, t: f64) -> f64 {
        self.amplitude * (self.k * x + self.omega * t).cos()
    }
}

#[test]
fn restrained_paper_ships_force_asymmetry_at_steepness_1_40() {
    // Restrained ship (x = 0) in a regular head wave of steepness H/λ = 1/40: total vertical force
    // and pitch moment = linear Froude–Krylov (full for P, reduced for B) + the hydrostatic force
    // over the wetted surface minus its static value. Report crest/trough peaks over the linear FK
    // amplitude. Diffraction is linear in both variants and left out. The flared containership must
    // be more asymmetric than the wall-sided tanker (issue 5's finding, here at force level).
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../hulls");
    let mut asym = Vec::new();
    for name in ["containership.toml", "tanker.toml"] {
        let hull = load(&dir.join(name));
        let ws = WettedSurface::new(&hull, hull.mass.lcg).unwrap();
        let strip = StripModel::new(&hull, &StripOptions::default()).unwrap();
        let s0 = ws.static_force();
        let mut worst = 0.0f64;
        for lambda_over_l in [1.0, 1.4, 2.0] {
            let lambda = lambda_over_l * hull.lpp;
            let k = 2.0 * std::f64::consts::PI / lambda;
            let omega = (k * hull.g).sqrt();
            let fr = &strip.frequency_response(&[omega], 0.0).unwrap()[0];
            let za = lambda / 80.0;
            let wave = Head {
                amplitude: za,
                k,
                omega,
            };
            for variant in [PressureVariant::Paper, PressureVariant::Buoyancy] {
                let fk = ws.excitation_for(variant, fr.froude_krylov, fr.froude_krylov, k);
                let (mut max3, mut min3, mut max5, mut min5) =
                    (f64::MIN, f64::MAX, f64::MIN, f64::MAX);
                let n = 256;
                for i in 0..n {
                    let t = i as f64 / n as f64 * 2.0 * std::f64::consts::PI / omega;
                    let e = hydro_coeffs::C64::from_polar(za, omega * t);
                    let h = ws.restoring_force(0.0, 0.0, &wave, t, variant);
                    let f3 = (fk[0] * e).re + h.heave - s0[0];
                    let f5 = (fk[1] * e).re + h.pitch - s0[1];
                    max3 = max3.max(f3);
                    min3 = min3.min(f3);
                    max5 = max5.max(f5);
                    min5 = min5.min(f5);
                }
                let a3 = fr.froude_krylov[0].norm() * za;
                let a5 = fr.froude_krylov[1].norm() * za;
                println!(
                    "{} λ/L {lambda_over_l} ζa {za:.2} m {variant}: heave +{:.3}/−{:.3}, pitch +{:.3}/−{:.3} of the linear FK amplitude",
                    hull.name, max3 / a3, -min3 / a3, max5 / a5, -min5 / a5
                );
                assert!(max3.is_finite() && min5.is_finite());
                worst = worst.max((max3 + min3).abs() / a3);
            }
        }
        asym.push(worst);
    }
    println!(
        "max |F3+ − F3−| / (2·|X_FK| ζa): containership {:.3}, tanker {:.3}",
        asym[0] / 2.0,
        asym[1] / 2.0
    );
    assert!(asym[0] > asym[1]);
}

#[test]
fn section_tables_equal_the_hull_module_clipping_at_any_height() {
    // The tables (uniform cells + exact in-cell integration) against the hull module's independent
    // clipped-polygon shoelace (`Station::immersed`) at 397 heights per station from below the keel
    // to above the deck, including cell boundaries, offset vertices and the still waterline.
    let mut worst = [0.0f64; 3];
    let mut evaluations = 0usize;
    for path in hull_files() {
        let hull = load(&path);
        let ws = WettedSurface::new(&hull, hull.mass.lcg).unwrap();
        for (i, st) in hull.stations.iter().enumerate() {
            let (keel, deck) = (st.keel_z(), st.deck_z());
            let span = (deck - keel).max(1e-9);
            let mut heights: Vec<f64> = (0..=360)
                .map(|j| keel - 0.05 * span + 1.1 * span * j as f64 / 360.0)
                .collect();
            heights.extend(st.points.iter().map(|p| p[1]));
            heights.push(hull.draft);
            let scale_a = (st.immersed(deck).area).max(1e-12);
            let y_max = st.points.iter().fold(0.0f64, |m, p| m.max(p[0])).max(1e-12);
            for z in heights {
                let Some((a, q, b)) = ws.section_properties(i, z - hull.draft) else {
                    continue; // station without vertical extent
                };
                let r = st.immersed(z);
                // Moment about the still waterline from the hull's moment about the baseline.
                let q_ref = r.moment_z - hull.draft * r.area;
                worst[0] = worst[0].max((a - r.area).abs() / scale_a);
                worst[1] = worst[1].max((q - q_ref).abs() / (scale_a * span.max(hull.draft)));
                if z > keel && z <= deck {
                    worst[2] = worst[2].max((b - 2.0 * r.half_breadth).abs() / (2.0 * y_max));
                }
                evaluations += 1;
            }
        }
    }
    println!("tables vs Station::immersed over {evaluations} (station, height) pairs on all hull files: max rel err area {:.1e}, moment {:.1e}, breadth {:.1e}", worst[0], worst[1], worst[2]);
    // Both exact for the polygons: round-off (1e-12 relative to the section's full area).
    assert!(worst.iter().all(|&w| w < 1e-10), "{worst:?}");
}
