//! Hulls and wave fields built in code for the hydrostatics tests (independent of the hull files).
#![allow(dead_code)]

use hydro_coeffs::hull::{Hull, HullParts, MassProperties, Station};
use timesim::wave::{HarmonicSum, WaveComponent, WaveField};

/// Sea-water density [kg/m³] used by the test hulls.
pub const RHO: f64 = 1025.0;
/// Gravity.
pub const G: f64 = 9.81;

/// A valid test hull: sea water, LCG midship, k_yy = L/4, no speed.
pub fn test_hull(
    name: &str,
    lpp: f64,
    draft: f64,
    mass: f64,
    vcg: f64,
    stations: Vec<Station>,
) -> Hull {
    let mass = MassProperties {
        mass,
        lcg: 0.0,
        vcg,
        kyy: 0.25 * lpp,
    };
    let parts = HullParts {
        name: name.into(),
        lpp,
        draft,
        rho: RHO,
        g: G,
        mass,
        speed: 0.0,
        stations,
    };
    Hull::new(parts, name).expect("the test hull is valid")
}

/// `n` stations evenly spaced over [-L/2, L/2] (midship origin).
pub fn even_stations(lpp: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| -0.5 * lpp + lpp * i as f64 / (n - 1) as f64)
        .collect()
}

/// Wall-sided box: rectangular sections of beam `beam`, draft `draft`, deck at `depth` above the
/// keel; mass = ρ L B T (floats at the design draft), LCG midship, KG `kg`.
pub fn box_hull(lpp: f64, beam: f64, draft: f64, depth: f64, n: usize, kg: f64) -> Hull {
    let stations = even_stations(lpp, n)
        .into_iter()
        .map(|x| Station {
            x,
            points: vec![[0.0, 0.0], [0.5 * beam, 0.0], [0.5 * beam, depth]],
        })
        .collect();
    test_hull("box", lpp, draft, RHO * lpp * beam * draft, kg, stations)
}

/// Parabolic, flared hull: half-breadth `y(x, z) = (1 − ξ²)(y_keel + s z)`, ξ = 2x/L, z above the
/// baseline from 0 (keel, flat bottom of half-width (1 − ξ²) y_keel) to `depth`. Straight flared sides
/// (slope `s` = dy/dz), so every section is an exact polygon. The end stations (ξ = ±1) are lines of
/// zero breadth. Mass = ρ∇ with the closed-form ∇ = (2/3) L A0, A0 = 2(y_keel T + s T²/2); LCG midship.
#[allow(clippy::too_many_arguments)]
pub fn flared_parabolic_hull(
    lpp: f64,
    y_keel: f64,
    slope: f64,
    draft: f64,
    depth: f64,
    n: usize,
    kg: f64,
) -> Hull {
    let stations = even_stations(lpp, n)
        .into_iter()
        .map(|x| {
            let f = 1.0 - (2.0 * x / lpp).powi(2);
            let f = f.max(0.0);
            let mut points = vec![
                [0.0, 0.0],
                [f * y_keel, 0.0],
                [f * (y_keel + slope * depth), depth],
            ];
            // At the ends (f = 0) the keel and bilge points coincide: one zero-breadth line.
            points.dedup();
            Station { x, points }
        })
        .collect();
    let a0 = 2.0 * (y_keel * draft + 0.5 * slope * draft * draft);
    let volume = 2.0 / 3.0 * lpp * a0;
    test_hull("flared-parabolic", lpp, draft, RHO * volume, kg, stations)
}

/// Wigley-type hull (Journée's formula, α = 0 below the waterline) with a flared topside:
/// below the waterline `y = (B/2)(1 − ζ²)(1 − ξ²)(1 + 0.2ξ²)`, ζ = (z − T)/T; above it the side
/// flares out linearly, `y = y_wl(x) (1 + flare (z − T)/T)`, up to `depth`. Offsets sampled at
/// `m_below` + `m_above` points (a polygon). Mass = ρ × the closed-form formula volume 0.4622 LBT,
/// which differs from the polygon's volume by the sampling error, so this hull is NOT exactly in
/// equilibrium; it serves the Jacobian and flare tests. Fore-aft asymmetric when `lcg_shift` ≠ 0
/// (stations are shifted, not the shape).
#[allow(clippy::too_many_arguments)]
pub fn wigley_flared(
    lpp: f64,
    beam: f64,
    draft: f64,
    depth: f64,
    flare: f64,
    n: usize,
    m_below: usize,
    m_above: usize,
) -> Hull {
    let stations = even_stations(lpp, n)
        .into_iter()
        .map(|x| {
            let xi = 2.0 * x / lpp;
            let fx = ((1.0 - xi * xi) * (1.0 + 0.2 * xi * xi)).max(0.0);
            let mut points = Vec::new();
            for j in 0..=m_below {
                let z = draft * j as f64 / m_below as f64;
                let zeta = (z - draft) / draft;
                points.push([0.5 * beam * (1.0 - zeta * zeta) * fx, z]);
            }
            for j in 1..=m_above {
                let z = draft + (depth - draft) * j as f64 / m_above as f64;
                points.push([0.5 * beam * fx * (1.0 + flare * (z - draft) / draft), z]);
            }
            Station { x, points }
        })
        .collect();
    let volume = lpp * beam * draft * (2.0 / 3.0) * (1.0 - 0.8 / 3.0 - 0.04);
    test_hull("wigley-flared", lpp, draft, RHO * volume, draft, stations)
}

/// Calm water.
pub struct StillWater;
impl WaveField for StillWater {
    fn elevation(&self, _x: f64, _t: f64) -> f64 {
        0.0
    }
}

/// The same elevation everywhere at all times (the k → 0 limit of a long wave, frozen in time).
pub struct UniformElevation(pub f64);
impl WaveField for UniformElevation {
    fn elevation(&self, _x: f64, _t: f64) -> f64 {
        self.0
    }
}

/// Regular head wave ζ = ζa cos(kx + ω_e t) (docs/theory.md §1), written here independently of `wave.rs`.
pub struct Regular {
    /// Amplitude [m].
    pub amplitude: f64,
    /// Wave number [rad/m].
    pub k: f64,
    /// Encounter frequency [rad/s].
    pub omega_e: f64,
}
impl WaveField for Regular {
    fn elevation(&self, x: f64, t: f64) -> f64 {
        self.amplitude * (self.k * x + self.omega_e * t).cos()
    }
}

/// A wave field that returns NaN (to test the non-finite handling).
pub struct NanWave;
impl WaveField for NanWave {
    fn elevation(&self, _x: f64, _t: f64) -> f64 {
        f64::NAN
    }
}

/// A sum of harmonic components `ζ = Σ a_n cos(k_n x + ω_n t + ε_n)` that exposes them (and so
/// their wavenumbers) to Variant F through `WaveField::harmonic`.
pub struct Components(pub Vec<WaveComponent>);
impl WaveField for Components {
    fn elevation(&self, x: f64, t: f64) -> f64 {
        self.0
            .iter()
            .map(|c| c.amplitude * (c.wavenumber * x + c.omega_e * t + c.phase).cos())
            .sum()
    }
    fn harmonic(&self, _t: f64) -> Option<HarmonicSum<'_>> {
        Some(HarmonicSum {
            components: &self.0,
            factor: 1.0,
        })
    }
}

/// One component of amplitude `a` [m], wavenumber `k` [rad/m], encounter frequency `omega_e`
/// [rad/s] and phase `phase` [rad] (deep water: ω0 = √(g k)).
pub fn component(a: f64, k: f64, omega_e: f64, phase: f64) -> WaveComponent {
    WaveComponent {
        amplitude: a,
        omega0: (G * k).sqrt(),
        wavenumber: k,
        omega_e,
        phase,
    }
}
