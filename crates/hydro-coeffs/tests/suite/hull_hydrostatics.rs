//! Hydrostatics from offsets against independent references: the Wigley formula integrated
//! analytically, the published S-175 particulars, finite differences of the volume, and the
//! free-floating equilibrium.

use std::path::{Path, PathBuf};

use hydro_coeffs::hull::design::{self, WigleyParameters};
use hydro_coeffs::hull::Hull;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Exact integrals of the Wigley formula η(ξ, ζ) (polynomial), for L, B, T:
/// returns (volume, waterplane area, waterplane second moment about midship, KB).
fn wigley_exact(alpha: f64, l: f64, b: f64, t: f64) -> (f64, f64, f64, f64) {
    // ∫_{-1}^{1} (1-ξ²)(1+0.2ξ²) dξ = 2 - 0.8·2/3 - 0.2·2/5
    let fx = 2.0 - 0.8 * 2.0 / 3.0 - 0.2 * 2.0 / 5.0;
    // ∫_{-1}^{1} (1-ξ²)⁴ dξ = 256/315
    let gx = 256.0 / 315.0;
    // ∫_{-1}^{0} (1-ζ²) dζ = 2/3 ; ∫_{-1}^{0} ζ²(1-ζ⁸) dζ = 1/3 - 1/11
    let fz = 2.0 / 3.0;
    let gz = 1.0 / 3.0 - 1.0 / 11.0;
    // ∫ ζ(1-ζ²) dζ over [-1,0] = -1/4 ; ∫ ζ³(1-ζ⁸) dζ = -1/4 + 1/12
    let fz1 = -0.25;
    let gz1 = -0.25 + 1.0 / 12.0;
    // y = (B/2) η, x = (L/2) ξ, z = T ζ ; V = 2 ∫∫ y dx dz
    let vol = b * (l / 2.0) * t * (fz * fx + alpha * gz * gx);
    let mz = b * (l / 2.0) * t * t * (fz1 * fx + alpha * gz1 * gx); // ∫ z dV, z from the waterline
    let kb = t + mz / vol;
    let awp = b * (l / 2.0) * fx;
    // ∫ ξ²(1-ξ²)(1+0.2ξ²) dξ = 2/3 - 0.8·2/5 - 0.2·2/7
    let fx2 = 2.0 / 3.0 - 0.8 * 2.0 / 5.0 - 0.2 * 2.0 / 7.0;
    let iwp = b * (l / 2.0).powi(3) * fx2;
    (vol, awp, iwp, kb)
}

#[test]
fn wigley_hydrostatics_match_the_analytic_integrals() {
    for (name, alpha) in [("Wigley I", 1.0), ("Wigley III", 0.0)] {
        let p = WigleyParameters::journee(name, alpha);
        let hull = design::wigley(&p).unwrap();
        let h = hull.hydrostatics();
        let (v, awp, iwp, kb) = wigley_exact(alpha, p.lpp, p.beam, p.draft);
        let ev = (h.volume - v) / v;
        let ea = (h.awp - awp) / awp;
        let ei = (h.i_long - iwp) / iwp;
        let ekb = (h.kb - kb) / kb;
        println!(
            "{name}: V = {:.6} (exact {v:.6}, err {:.4}%), Awp = {:.6} (exact {awp:.6}, err {:.4}%), \
             I_L = {:.6} (exact {iwp:.6}, err {:.4}%), KB = {:.6} (exact {kb:.6}, err {:.4}%), LCB = {:.2e}, LCF = {:.2e}, Cb = {:.4}",
            h.volume, 100.0 * ev, h.awp, 100.0 * ea, h.i_long, 100.0 * ei, h.kb, 100.0 * ekb, h.lcb, h.lcf, h.cb
        );
        // Acceptance (issue 2): volume and waterplane area within 0.2 % of the analytic values.
        assert!(ev.abs() < 2e-3, "{name}: volume error {ev}");
        assert!(ea.abs() < 2e-3, "{name}: waterplane-area error {ea}");
        // Same quadrature, so the same 0.2 % budget for the other moments.
        assert!(ei.abs() < 2e-3, "{name}: I_long error {ei}");
        assert!(ekb.abs() < 2e-3, "{name}: KB error {ekb}");
        // Fore-aft symmetric hull: LCB, LCF vanish to round-off (1e-12 L).
        assert!(h.lcb.abs() < 1e-12 * p.lpp && h.lcf.abs() < 1e-12 * p.lpp);
        // README §1a: C33 = 6121 N/m and ρ g I_L = 2876 N·m (formula values, 4 digits).
        let c33_ref = 6121.0;
        let c55_ref = 2876.0;
        let e33 = (h.c33 - c33_ref) / c33_ref;
        let e55 = (1000.0 * 9.81 * h.i_long - c55_ref) / c55_ref;
        println!("{name}: C33 = {:.1} N/m (README 6121, err {:.3}%), rho g I_L = {:.1} (README 2876, err {:.3}%)",
            h.c33, 100.0 * e33, 1000.0 * 9.81 * h.i_long, 100.0 * e55);
        // 4-digit reference values: 0.05 % rounding plus the 0.2 % quadrature budget.
        assert!(e33.abs() < 2.5e-3 && e55.abs() < 2.5e-3);
    }
}

#[test]
fn wigley_hydrostatics_at_other_drafts_and_trim() {
    // Volume at draft d < T: the formula integrated analytically over ζ ∈ [-1, d/T - 1] is not a
    // closed form we want to hand-code, so check the conservation law dV/dT = A_wp instead, and
    // that a small trim of a symmetric hull leaves the volume unchanged to second order.
    let p = WigleyParameters::journee("Wigley I", 1.0);
    let hull = design::wigley(&p).unwrap();
    for d in [0.6 * p.draft, p.draft, 1.2 * p.draft] {
        let dd = 1e-4 * p.draft;
        let v_plus = hull.hydrostatics_at(d + dd, 0.0).volume;
        let v_minus = hull.hydrostatics_at(d - dd, 0.0).volume;
        let awp = hull.hydrostatics_at(d, 0.0).awp;
        let fd = (v_plus - v_minus) / (2.0 * dd);
        let e = (fd - awp) / awp;
        println!("draft {d:.4}: dV/dT = {fd:.6}, Awp = {awp:.6}, rel diff {e:.2e}");
        // Piecewise-linear offsets between waterlines: the central difference is exact except
        // where d ± dd straddles an offset height; 1e-3 covers that kink.
        assert!(e.abs() < 1e-3);
    }
    let h0 = hull.hydrostatics();
    let theta = 0.01;
    let h1 = hull.hydrostatics_at(p.draft, theta);
    // Bow down trim moves the buoyancy forward: dLCB/dθ ≈ I_L/V > 0; symmetric hull, volume
    // change O(θ²).
    let slope = h1.lcb / theta;
    let expect = h0.i_long / h0.volume;
    println!(
        "trim 0.01 rad: LCB = {:.5} m, LCB/θ = {slope:.4}, I_L/V = {expect:.4}, dV/V = {:.2e}",
        h1.lcb,
        (h1.volume - h0.volume) / h0.volume
    );
    // LCB/θ = BM_L to first order; 2 % covers the O(θ) waterplane change over the 0.01 rad trim.
    assert!(((slope - expect) / expect).abs() < 0.02);
}

#[test]
fn s175_hydrostatics_match_the_published_particulars() {
    let hull = Hull::from_toml_file(&repo().join("hulls/s175.toml")).unwrap();
    let h = hull.hydrostatics();
    // Validation README §2a/2b: VERES computed displacement 24 609.6 t (ρ = 1025) → ∇ = 24 009 m³;
    // trapezoid integration of the same offsets 24 015 m³; Cb 0.569, Cw 0.709, Cm 0.966, KB 5.207 m,
    // LCB 2.55 m aft, GM_L 204.4 m (with KG 9.55).
    let v_ref = 24_609.6e3 / 1025.0;
    let ev = (h.volume - v_ref) / v_ref;
    println!(
        "S-175: V = {:.1} m3 (VERES {v_ref:.1}, err {:.3}%), Cb = {:.4} (0.569), Cwp = {:.4} (0.709), Cm = {:.4} (0.966), \
         KB = {:.3} (5.207), LCB = {:.3} (-2.55), GM_L = {:.1} (204.4), B = {:.2}",
        h.volume, 100.0 * ev, h.cb, h.cwp, h.cm, h.kb, h.lcb, h.gml, h.beam
    );
    // Different integration rules along x on a coarse, uneven station set (VERES vs Simpson here):
    // 0.5 % is the spread between the README's own two figures (24 015 trapezoid vs 24 009) plus
    // the rule difference on 24 stations.
    assert!(ev.abs() < 5e-3);
    assert!((h.cb - 0.569).abs() < 0.005);
    assert!((h.cwp - 0.709).abs() < 0.01);
    assert!((h.kb - 5.207).abs() < 0.05);
    assert!((h.lcb + 2.55).abs() < 0.15);
    assert!((h.beam - 25.4).abs() < 1e-9);
    // GM_L: 2 % (waterplane second moment on 24 stations with different rules).
    assert!(((h.gml - 204.4) / 204.4).abs() < 0.02);
}

#[test]
fn hulls_with_mass_rho_v_and_lcg_lcb_float_at_design_draft_even_keel() {
    let mut hulls = vec![
        design::wigley(&WigleyParameters::journee("Wigley I", 1.0)).unwrap(),
        design::wigley(&WigleyParameters::journee("Wigley III", 0.0)).unwrap(),
    ];
    for f in ["tanker.toml", "containership.toml", "s175.toml"] {
        let p = repo().join("hulls").join(f);
        if p.exists() {
            let text = std::fs::read_to_string(&p).unwrap();
            // Drop the explicit mass and LCG: the loader then takes mass = ρ∇ and LCG = LCB.
            let stripped: String = text
                .lines()
                .filter(|l| !l.starts_with("mass = ") && !l.starts_with("lcg = "))
                .map(|l| format!("{l}\n"))
                .collect();
            hulls.push(Hull::from_toml_str(&stripped, &p.display().to_string()).unwrap());
        }
    }
    for hull in hulls {
        let h = hull.hydrostatics_at(hull.draft, 0.0);
        let force = hull.rho * h.volume - hull.mass.mass; // kg
        let moment = h.volume * (h.lcb - hull.mass.lcg); // m⁴
                                                         // Start the equilibrium search from a disturbed state: 10 % deeper and 0.5° bow down.
        let eq = hull
            .equilibrium_from(1.1 * hull.draft, 0.5f64.to_radians())
            .unwrap();
        println!(
            "{}: buoyancy - weight at T = {force:.3e} kg, moment = {moment:.3e} m4; equilibrium draft {:.6} (T = {}), trim {:.2e} rad after {} Newton steps",
            hull.name, eq.draft, hull.draft, eq.trim, eq.iterations
        );
        // Mass = ρ∇ and LCG = LCB are consistent by construction up to round-off (1e-9 relative); the
        // Newton iteration stops at a residual of 1e-10 ∇, i.e. ~1e-10 T / (A_wp T/∇) in draft.
        assert!(force.abs() < 1e-9 * hull.mass.mass);
        assert!(moment.abs() < 1e-9 * h.volume * hull.lpp);
        assert!((eq.draft - hull.draft).abs() < 1e-7 * hull.draft);
        assert!(eq.trim.abs() < 1e-7 * hull.draft / hull.lpp);
        // Disturbed: the hydrostatic restoring points back (heave down → more buoyancy; bow down →
        // buoyancy moves forward → bow-up moment about G).
        let hd = hull.hydrostatics_at(1.1 * hull.draft, 0.0);
        assert!(hull.rho * hd.volume > hull.mass.mass);
        let ht = hull.hydrostatics_at(hull.draft, 0.01);
        assert!(ht.lcb + (ht.kb - hull.mass.vcg) * 0.01 > hull.mass.lcg);
    }
}

#[test]
fn restoring_coefficients_equal_finite_differences_of_the_hydrostatic_force() {
    // Independent of the waterplane integrals: differentiate the buoyancy force and its moment
    // about O (computed from volumes only) with respect to heave and pitch.
    let p = WigleyParameters::journee("Wigley I", 1.0);
    let hull = design::wigley(&p).unwrap();
    let h = hull.hydrostatics();
    let rg = hull.rho * hull.g;
    let xo = hull.mass.lcg;
    let (kg, t) = (hull.mass.vcg, hull.draft);
    // Heave x3 up, pitch x5 bow down: local immersion z_wl(x) = T - x3 + (x - xo)·x5.
    let force = |x3: f64, x5: f64| {
        let hs = hull.hydrostatics_at(t - x3 - xo * x5, x5);
        let f3 = rg * hs.volume - hull.mass.mass * hull.g;
        // Pitch moment about O (positive bow down): -ρg∇ x_B' + m g x_G', horizontal arms in the
        // earth frame (+z x5 shift), z from the waterline.
        let xb = hs.lcb - xo + (hs.kb - t) * x5;
        let xg = (kg - t) * x5;
        let f5 = -rg * hs.volume * xb + hull.mass.mass * hull.g * xg;
        (f3, f5)
    };
    let e = 1e-4;
    let (f3p, f5p) = force(e * t, 0.0);
    let (f3m, f5m) = force(-e * t, 0.0);
    let c33 = -(f3p - f3m) / (2.0 * e * t);
    let c53 = -(f5p - f5m) / (2.0 * e * t);
    let a = e * t / p.lpp;
    let (f3p, f5p) = force(0.0, a);
    let (f3m, f5m) = force(0.0, -a);
    let c35 = -(f3p - f3m) / (2.0 * a);
    let c55 = -(f5p - f5m) / (2.0 * a);
    println!(
        "C33 {:.3} vs FD {c33:.3}; C35 {:.3e} vs FD {c35:.3e}, C53 FD {c53:.3e}; C55 {:.4} vs FD {c55:.4}",
        h.c33, h.c35, h.c55
    );
    // Central differences of piecewise-polynomial station data: 0.1 % of the diagonal terms.
    assert!(((c33 - h.c33) / h.c33).abs() < 1e-3);
    assert!(((c55 - h.c55) / h.c55).abs() < 1e-3);
    assert!((c35 - h.c35).abs() < 1e-3 * (h.c33 * h.c55).sqrt());
    assert!((c53 - h.c35).abs() < 1e-3 * (h.c33 * h.c55).sqrt());
}

#[test]
fn hydrostatics_stay_finite_from_dry_to_submerged_and_equilibrium_fails_cleanly() {
    for f in [
        "s175.toml",
        "containership.toml",
        "tanker.toml",
        "wigley1.toml",
    ] {
        let hull = Hull::from_toml_file(&repo().join("hulls").join(f)).unwrap();
        let deck = hull.stations.iter().map(|s| s.deck_z()).fold(0.0, f64::max);
        let mut v_prev = -1.0;
        for k in 0..=60 {
            // From 10 % of the deck height below the keel to 20 % above the deck.
            let d = -0.1 * deck + 1.3 * deck * k as f64 / 60.0;
            for trim in [-0.02, 0.0, 0.02] {
                let h = hull.hydrostatics_at(d, trim);
                let v = serde_json::to_value(&h).unwrap();
                for (key, val) in v.as_object().unwrap() {
                    assert!(
                        val.as_f64().is_some_and(f64::is_finite),
                        "{f}: d={d} trim={trim}: {key} = {val}"
                    );
                }
                assert!(h.volume >= 0.0);
            }
            let v = hull.hydrostatics_at(d, 0.0).volume;
            // Volume is non-decreasing with draft (the sections never shrink with immersion).
            assert!(
                v >= v_prev - 1e-12 * v.max(1.0),
                "{f}: volume decreased at d = {d}"
            );
            v_prev = v;
        }
        // Heavier than the hull can carry: a typed error, no NaN.
        let mut heavy = hull.clone().into_parts();
        heavy.mass.mass *= 10.0;
        let heavy = Hull::new(heavy, f).unwrap();
        let e = heavy.equilibrium().unwrap_err();
        println!("{f}: {e}");
        assert!(matches!(
            e,
            hydro_coeffs::hull::HullError::NoEquilibrium { .. }
        ));
        assert!(hull.checked_hydrostatics_at(f64::NAN, 0.0).is_err());
    }
}

#[test]
fn trimmed_box_barge_matches_closed_form_hydrostatics() {
    // Box L × B, deck D, 5 uneven stations; at midship draft T and trim θ (bow down) the local
    // draft is T + xθ: V = BLT, LCB = θL²/(12T), KB = T/2 + θ²L²/(24T), Awp = BL, LCF = 0,
    // I_L = BL³/12 (all exact while the waterline stays between keel and deck).
    let (l, b, d) = (20.0, 4.0, 6.0);
    let xs = [-10.0, -6.0, 1.0, 3.0, 10.0];
    let mut text =
        format!("name = \"box\"\nlpp = {l:?}\ndraft = 2.0\n[mass]\nvcg = 2.0\nkyy = 5.0\n");
    for x in xs {
        text += &format!(
            "[[station]]\nx = {x:?}\noffsets = [[0.0, 0.0], [{:?}, 0.0], [{:?}, {d:?}]]\n",
            b / 2.0,
            b / 2.0
        );
    }
    let hull = Hull::from_toml_str(&text, "box.toml").unwrap();
    let mut worst: f64 = 0.0;
    for (t, theta) in [(2.0, 0.0), (2.0, 0.05), (3.0, -0.08), (1.5, 0.02)] {
        let h = hull.hydrostatics_at(t, theta);
        let refs = [
            ("volume", h.volume, b * l * t),
            ("lcb", h.lcb, theta * l * l / (12.0 * t)),
            ("kb", h.kb, t / 2.0 + theta * theta * l * l / (24.0 * t)),
            ("awp", h.awp, b * l),
            ("lcf", h.lcf, 0.0),
            ("i_long", h.i_long, b * l.powi(3) / 12.0),
        ];
        for (what, got, want) in refs {
            let e = (got - want).abs() / want.abs().max(1.0);
            worst = worst.max(e);
            // Polygon sections are exact and Simpson is exact for the quadratic-in-x integrands:
            // only round-off (1e-12) remains.
            assert!(e < 1e-12, "T={t} θ={theta}: {what} = {got}, exact {want}");
        }
    }
    println!("trimmed box: worst relative error {worst:.2e} over 4 draft/trim cases");
}

#[test]
fn wigley_volume_error_converges_with_resolution() {
    let mut prev = f64::INFINITY;
    for (stations, below) in [(11, 12), (21, 24), (31, 48), (61, 96)] {
        let mut p = WigleyParameters::journee("Wigley I", 1.0);
        p.stations = stations;
        p.intervals_below = below;
        let h = design::wigley(&p).unwrap().hydrostatics();
        let (v, awp, _, _) = wigley_exact(1.0, p.lpp, p.beam, p.draft);
        let ev = ((h.volume - v) / v).abs();
        let ea = ((h.awp - awp) / awp).abs();
        println!("Wigley I, {stations} stations x {below} intervals: |volume error| {:.4}%, |Awp error| {:.5}%", 100.0 * ev, 100.0 * ea);
        // Second-order (trapezoid in z) convergence: each refinement must reduce the error.
        assert!(ev < prev);
        prev = ev;
    }
}

#[test]
fn hydrostatics_timing_is_reported() {
    let hull = Hull::from_toml_file(&repo().join("hulls/containership.toml")).unwrap();
    let n = 2000;
    let t0 = std::time::Instant::now();
    let mut acc = 0.0;
    for k in 0..n {
        acc += hull
            .hydrostatics_at(hull.draft * (0.9 + 0.2 * k as f64 / n as f64), 0.0)
            .volume;
    }
    let per = t0.elapsed().as_secs_f64() / n as f64;
    println!("containership (41 stations x 40 points): hydrostatics_at {:.1} us per call (checksum {acc:.3e})", 1e6 * per);
    let t0 = std::time::Instant::now();
    let eq = hull.equilibrium_from(1.05 * hull.draft, 0.002).unwrap();
    println!(
        "equilibrium from a disturbed start: {} Newton steps, {:.2} ms",
        eq.iterations,
        1e3 * t0.elapsed().as_secs_f64()
    );
    assert!(acc.is_finite());
}
