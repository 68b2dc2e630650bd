//! The paper's claims (Fonseca & Guedes Soares 1994, docs/paper.md "Claims") measured on the
//! tanker and both containership forms (`containership`: invented form, `containership-real`: the
//! S-175's lines transformed to Table 1) with the three pressure variants F, B, P, at the Table 1
//! speeds and steepness H/λ = 1/40. The test prints the claims table of docs/paper.md:
//! `cargo test --release -p shipsim --test validation paper_claims -- --nocapture`.
//!
//! Hard assertions only for what follows from the model independently of the paper's ships:
//! (a) the linear time-domain run reproduces the frequency-domain RAO (the Cummins equations are
//! exact for the strip-theory model), and (f) the retardation functions decay (the damping is a
//! smooth function of ω, so its cosine transform vanishes for long times). Claims (b)–(e) are
//! statements about the paper's hull forms; they are measured and reported (holds / does not
//! hold), not asserted: a hull form for which they do not hold is not a defect of the code.

use shipsim::timesim::hydrostatics::{HydrostaticsMode, PressureVariant};
use shipsim::timesim::{ShipModel, Simulation, Summary, WaveFrequency};

use crate::strip_common::ship_model;

/// Wave lengths λ/L of the paper's time histories (Figs 6–13: 1.4, 2.4) and of claim (c) (1.0),
/// plus 2.0 for the containership's Figs 10–13.
const LAMBDAS: [f64; 4] = [1.0, 1.4, 2.0, 2.4];

const VARIANTS: [(PressureVariant, &str); 3] = [
    (PressureVariant::FroudeKrylov, "F"),
    (PressureVariant::Buoyancy, "B"),
    (PressureVariant::Paper, "P"),
];

/// Deviations of the steady-state + and − peaks from the FD amplitude in transfer-function units
/// (heave over ζa, pitch over kζa, the axes of the paper's Figs 14–15): relative to the FD
/// amplitude itself they blow up where the RAO is small (the tanker's heave at λ = L, 0.13 ζa).
#[derive(Clone, Copy, Default)]
struct Dev {
    pos: f64,
    neg: f64,
}

impl Dev {
    fn of(s: &Summary) -> [Dev; 2] {
        [
            Dev {
                pos: (s.heave.positive_peak - s.heave_fd) / s.wave_amplitude,
                neg: (s.heave.negative_peak - s.heave_fd) / s.wave_amplitude,
            },
            Dev {
                pos: (s.pitch.positive_peak - s.pitch_fd) / (s.wavenumber * s.wave_amplitude),
                neg: (s.pitch.negative_peak - s.pitch_fd) / (s.wavenumber * s.wave_amplitude),
            },
        ]
    }
    fn max(self) -> f64 {
        self.pos.abs().max(self.neg.abs())
    }
}

fn run(ship: &ShipModel, lambda: f64, mode: HydrostaticsMode, variant: PressureVariant) -> Summary {
    Simulation::regular(WaveFrequency::LengthRatio(lambda))
        .with_speed(ship.hull().speed)
        .with_hydrostatics(mode)
        .with_variant(variant)
        .run(ship, &mut [])
        .unwrap()
}

fn verdict(holds: bool) -> &'static str {
    if holds {
        "holds"
    } else {
        "does not hold"
    }
}

/// Kernel decay of one diagonal kernel: (first time |K| < ½ max |K| [s], largest |K| after 30 s
/// over max |K|).
fn kernel_decay(ship: &ShipModel, mode: usize) -> (f64, f64) {
    let k = ship.kernels(ship.hull().speed, 0.05, None).unwrap();
    let v: Vec<f64> = k.velocity().iter().map(|m| m[(mode, mode)].abs()).collect();
    let peak = v.iter().cloned().fold(0.0, f64::max);
    let half = v.iter().position(|&x| x < 0.5 * peak).unwrap_or(v.len()) as f64 * k.dt;
    let from = (30.0 / k.dt).ceil() as usize;
    let tail = v.iter().skip(from).cloned().fold(0.0, f64::max);
    (half, tail / peak)
}

#[test]
fn paper_claims_table() {
    let ships = ["tanker", "containership", "containership-real"];
    // Nonlinearity index per ship, variant and mode: the largest |peak − FD| (over ζa, kζa) over
    // LAMBDAS.
    let mut index = [[[0.0f64; 2]; 3]; 3];
    let mut table = String::new();
    let mut worst_linear: f64 = 0.0;
    for (si, name) in ships.iter().enumerate() {
        let ship = ship_model(name);
        // (a) linear TD = FD.
        let mut lin_err: f64 = 0.0;
        for &l in &LAMBDAS {
            let s = run(
                &ship,
                l,
                HydrostaticsMode::Linear,
                PressureVariant::default(),
            );
            for (a, fd) in [
                (s.heave.harmonic_amplitude, s.heave_fd),
                (s.pitch.harmonic_amplitude, s.pitch_fd),
            ] {
                lin_err = lin_err.max((a / fd - 1.0).abs());
            }
        }
        worst_linear = worst_linear.max(lin_err);
        table.push_str(&format!(
            "| {name} | (a) linear TD = FD | all | worst amplitude error {:.3} % over λ/L {LAMBDAS:?} | {} |\n",
            100.0 * lin_err,
            verdict(lin_err < 5e-3)
        ));
        // (f) kernels.
        let (h3, t3) = kernel_decay(&ship, 0);
        let (h5, t5) = kernel_decay(&ship, 1);
        let f_holds =
            t3 < 0.05 && t5 < 0.05 && (0.5..=5.0).contains(&h3) && (0.5..=5.0).contains(&h5);
        table.push_str(&format!(
            "| {name} | (f) kernels significant ~2 s, gone after 20–30 s | all | K33, K55 fall below half their peak at {h3:.2} s, {h5:.2} s; largest |K| after 30 s {:.2} %, {:.2} % of the peak | {} |\n",
            100.0 * t3,
            100.0 * t5,
            verdict(f_holds)
        ));
        // Issue 9, claim (f): hard. The tail bound 5 % of the peak is "gone" at plotting
        // resolution (the paper's Figs 4–5); the half-peak time window 0.5–5 s is "significant
        // for the first two seconds" with a factor 2.5 either way for the ship size (√(L/g)
        // differs by 1.3 between the ships).
        assert!(
            t3 < 0.05 && t5 < 0.05,
            "{name}: kernel tails {t3:.3}, {t5:.3} of the peak after 30 s"
        );
        assert!(
            (0.5..=5.0).contains(&h3) && (0.5..=5.0).contains(&h5),
            "{name}: half-peak times {h3} s, {h5} s"
        );
        for (vi, &(variant, vname)) in VARIANTS.iter().enumerate() {
            let mut devs = Vec::new();
            for &l in &LAMBDAS {
                let s = run(&ship, l, HydrostaticsMode::Nonlinear, variant);
                let d = Dev::of(&s);
                index[si][vi][0] = index[si][vi][0].max(d[0].max());
                index[si][vi][1] = index[si][vi][1].max(d[1].max());
                devs.push((l, d, s.emergence_events, s.deck_immersion_events));
            }
            // (b) heave + peaks ≈ linear, − peaks differ: at the paper's λ/L 1.4 and 2.4, the +
            // deviation is below 0.02 ζa and below half the − deviation.
            let b: Vec<String> = devs
                .iter()
                .filter(|d| d.0 == 1.4 || d.0 == 2.4)
                .map(|d| {
                    format!(
                        "λ/L {}: + peak {:+.3}, − peak {:+.3}",
                        d.0, d.1[0].pos, d.1[0].neg
                    )
                })
                .collect();
            let b_holds = devs
                .iter()
                .filter(|d| d.0 == 1.4 || d.0 == 2.4)
                .all(|d| d.1[0].pos.abs() < 0.02 && d.1[0].pos.abs() < 0.5 * d.1[0].neg.abs());
            table.push_str(&format!(
                "| {name} | (b) heave + peaks ≈ linear, − peaks differ | {vname} | {} | {} |\n",
                b.join("; "),
                verdict(b_holds)
            ));
            // (c) at λ = L nearly linear: every peak within 0.05 (ζa or kζa) of the FD amplitude.
            let c = devs[0];
            let c_dev = c.1[0].max().max(c.1[1].max());
            table.push_str(&format!(
                "| {name} | (c) nearly linear at λ = L | {vname} | largest deviation {:.3} (heave + {:+.3} / − {:+.3}, pitch + {:+.3} / − {:+.3}; {} emergence, {} deck-immersion events) | {} |\n",
                c_dev,
                c.1[0].pos,
                c.1[0].neg,
                c.1[1].pos,
                c.1[1].neg,
                c.2,
                c.3,
                verdict(c_dev < 0.05)
            ));
            // (e) more nonlinear in pitch than in heave.
            let [nh, np] = index[si][vi];
            table.push_str(&format!(
                "| {name} | (e) pitch more nonlinear than heave | {vname} | index heave {:.3}, pitch {:.3} | {} |\n",
                nh,
                np,
                verdict(np > nh)
            ));
        }
    }
    // (d) small for the tanker, large for the containership: the containership's index (largest
    // |peak − FD| over λ/L and both modes) at least twice the tanker's.
    for (si, name) in ships.iter().enumerate().skip(1) {
        for (vi, &(_, vname)) in VARIANTS.iter().enumerate() {
            let t = index[0][vi][0].max(index[0][vi][1]);
            let c = index[si][vi][0].max(index[si][vi][1]);
            table.push_str(&format!(
                "| tanker vs {name} | (d) small for the tanker, large for the containership | {vname} | index tanker {:.3}, {name} {:.3} (ratio {:.1}) | {} |\n",
                t,
                c,
                c / t,
                verdict(c > 2.0 * t)
            ));
        }
    }
    println!("| ship | claim | variant | measured | verdict |\n|---|---|---|---|---|\n{table}");
    // Issue 9, claim (a): hard. The linear time-domain model and the RAO share the strip-theory
    // coefficients; the remaining error is the kernel truncation and the RK4 step, 0.5 % as in
    // timedomain_ships::linear_td_matches_rao (issue 4's acceptance).
    assert!(
        worst_linear < 5e-3,
        "linear TD vs FD: worst {:.3} %",
        100.0 * worst_linear
    );
}
