//! Incident head waves in the ship frame: regular and irregular (docs/theory.md §1, §9).
//!
//! Conventions: the ship moves forward (+x) at speed `U` [m/s] into waves travelling towards −x.
//! In the ship-fixed frame a single component is `ζ(x, t) = a cos(k x + ω_e t + ε)`, with the wave
//! frequency `ω0` [rad/s] in the earth frame, the deep-water wavenumber `k = ω0²/g` [1/m] and the
//! encounter frequency `ω_e = ω0 + k U` [rad/s]. A regular wave has `ε = 0`: a crest at O at t = 0.

use std::f64::consts::PI;

use thiserror::Error;

/// An incident wave elevation field in the ship-fixed frame moving with the ship.
pub trait WaveField: Send + Sync {
    /// Elevation ζ \[m\] at longitudinal position `x` [m, relative to O, positive forward] and time `t` \[s\].
    fn elevation(&self, x: f64, t: f64) -> f64;

    /// The field at time `t` \[s\] as a sum of harmonic components times a common factor,
    /// `ζ(x, t) = factor · Σ_n c_n.elevation(x, t)`, when it is one. The incident-pressure
    /// hydrostatics (Variant F, THEORY §7.4) need every component's wavenumber for its pressure
    /// decay `e^{k_n (z − ζ)}`. `None` (the default) for a field that is not such a sum (still
    /// water, a custom field): Variant F then applies no dynamic pressure (the long-wave limit).
    fn harmonic(&self, _t: f64) -> Option<HarmonicSum<'_>> {
        None
    }
}

/// A wave field written as `factor · Σ components` at one instant (see [`WaveField::harmonic`]).
#[derive(Debug, Clone, Copy)]
pub struct HarmonicSum<'a> {
    /// The harmonic components.
    pub components: &'a [WaveComponent],
    /// The factor multiplying every component at this instant (a start-up ramp; 1 without one) [–].
    pub factor: f64,
}

/// Errors of wave construction; each names the offending field and value.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum WaveError {
    /// A parameter is out of its physical range (non-finite, negative, zero where it must not be).
    #[error("wave parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        /// Name of the parameter.
        field: &'static str,
        /// Value given.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
}

fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    reason: &'static str,
) -> Result<f64, WaveError> {
    if value.is_finite() && ok {
        Ok(value)
    } else {
        Err(WaveError::InvalidParameter {
            field,
            value,
            reason,
        })
    }
}

pub use hydro_coeffs::waves::{deep_water_wavenumber, encounter_frequency, WaveFrequency};

/// How the amplitude of a regular wave is specified.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum WaveAmplitude {
    /// Wave amplitude ζa \[m\] (half the wave height). Zero is allowed (still water).
    Amplitude(f64),
    /// Steepness H/λ = 2ζa/λ [–]. The paper's value is 1/40 (docs/theory.md §8, the default).
    Steepness(f64),
}

impl Default for WaveAmplitude {
    /// The paper's steepness H/λ = 1/40.
    fn default() -> Self {
        WaveAmplitude::Steepness(1.0 / 40.0)
    }
}

impl WaveAmplitude {
    /// Amplitude ζa \[m\] for a wave of length `wavelength` \[m\].
    pub fn amplitude(&self, wavelength: f64) -> Result<f64, WaveError> {
        match *self {
            WaveAmplitude::Amplitude(a) => {
                check("amplitude", a, a >= 0.0, "must be finite and ≥ 0")
            }
            WaveAmplitude::Steepness(s) => {
                check("steepness", s, s >= 0.0, "must be finite and ≥ 0")?;
                Ok(0.5 * s * wavelength)
            }
        }
    }
}

/// One harmonic wave component in the ship frame: `ζ = amplitude · cos(k x + ω_e t + phase)`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WaveComponent {
    /// Amplitude a \[m\].
    pub amplitude: f64,
    /// Earth-frame wave frequency ω0 [rad/s].
    pub omega0: f64,
    /// Wavenumber k [1/m].
    pub wavenumber: f64,
    /// Encounter frequency ω_e [rad/s].
    pub omega_e: f64,
    /// Phase ε \[rad\] at O, t = 0 (0: crest at O at t = 0).
    pub phase: f64,
}

impl WaveComponent {
    /// Elevation \[m\] of this component at `x` [m from O] and `t` \[s\].
    #[inline]
    pub fn elevation(&self, x: f64, t: f64) -> f64 {
        self.amplitude * (self.wavenumber * x + self.omega_e * t + self.phase).cos()
    }
}

/// A regular head wave `ζ(x, t) = ζa cos(k x + ω_e t)` (crest at O at t = 0).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RegularWave {
    /// The single component (phase 0).
    pub component: WaveComponent,
    /// Forward speed U [m/s] used for the encounter frequency.
    pub speed: f64,
    /// Gravitational acceleration g [m/s²].
    pub g: f64,
}

impl RegularWave {
    /// Wave of earth-frame frequency `omega0` [rad/s] met at forward speed `speed` [m/s].
    pub fn from_frequency(
        omega0: f64,
        speed: f64,
        g: f64,
        amplitude: WaveAmplitude,
    ) -> Result<Self, WaveError> {
        check("omega0", omega0, omega0 > 0.0, "must be finite and > 0")?;
        check("speed", speed, true, "must be finite")?;
        check("g", g, g > 0.0, "must be finite and > 0")?;
        let k = deep_water_wavenumber(omega0, g);
        let a = amplitude.amplitude(2.0 * PI / k)?;
        let omega_e = encounter_frequency(omega0, speed, g);
        check(
            "omega_e",
            omega_e,
            omega_e > 0.0,
            "encounter frequency must be > 0 (following-sea speeds are not supported)",
        )?;
        Ok(RegularWave {
            component: WaveComponent {
                amplitude: a,
                omega0,
                wavenumber: k,
                omega_e,
                phase: 0.0,
            },
            speed,
            g,
        })
    }

    /// Wave of length `λ = lambda_over_l · lpp` \[m\] met at forward speed `speed` [m/s].
    pub fn from_length_ratio(
        lambda_over_l: f64,
        lpp: f64,
        speed: f64,
        g: f64,
        amplitude: WaveAmplitude,
    ) -> Result<Self, WaveError> {
        check(
            "lambda_over_l",
            lambda_over_l,
            lambda_over_l > 0.0,
            "must be finite and > 0",
        )?;
        check("lpp", lpp, lpp > 0.0, "must be finite and > 0")?;
        check("g", g, g > 0.0, "must be finite and > 0")?;
        Self::from_frequency(
            WaveFrequency::LengthRatio(lambda_over_l).omega0(lpp, g),
            speed,
            g,
            amplitude,
        )
    }

    /// Amplitude ζa \[m\].
    pub fn amplitude(&self) -> f64 {
        self.component.amplitude
    }
    /// Earth-frame frequency ω0 [rad/s].
    pub fn omega0(&self) -> f64 {
        self.component.omega0
    }
    /// Wavenumber k [1/m].
    pub fn wavenumber(&self) -> f64 {
        self.component.wavenumber
    }
    /// Wavelength λ = 2π/k \[m\].
    pub fn wavelength(&self) -> f64 {
        2.0 * PI / self.component.wavenumber
    }
    /// Encounter frequency ω_e [rad/s].
    pub fn encounter_frequency(&self) -> f64 {
        self.component.omega_e
    }
    /// Encounter period T_e = 2π/ω_e \[s\].
    pub fn encounter_period(&self) -> f64 {
        2.0 * PI / self.component.omega_e
    }
}

impl WaveField for RegularWave {
    #[inline]
    fn elevation(&self, x: f64, t: f64) -> f64 {
        self.component.elevation(x, t)
    }
    fn harmonic(&self, _t: f64) -> Option<HarmonicSum<'_>> {
        Some(HarmonicSum {
            components: std::slice::from_ref(&self.component),
            factor: 1.0,
        })
    }
}

/// Standard JONSWAP peak width below the peak, σ_a [–].
pub const JONSWAP_SIGMA_A: f64 = 0.07;
/// Standard JONSWAP peak width above the peak, σ_b [–].
pub const JONSWAP_SIGMA_B: f64 = 0.09;
/// Largest accepted JONSWAP peak width σ_a, σ_b [–] (measured seas: 0.03–0.2).
pub const JONSWAP_SIGMA_MAX: f64 = 0.5;

fn default_sigma_a() -> f64 {
    JONSWAP_SIGMA_A
}

fn default_sigma_b() -> f64 {
    JONSWAP_SIGMA_B
}

/// One-sided wave spectra S(ω) [m²·s/rad] over the earth-frame wave frequency ω [rad/s] (docs/theory.md §9).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Spectrum {
    /// Pierson–Moskowitz, modal form: `S = 5/16 Hs² ωp⁴ ω⁻⁵ exp(−5/4 (ωp/ω)⁴)`, ωp = 2π/Tp.
    PiersonMoskowitz {
        /// Significant wave height Hs \[m\].
        hs: f64,
        /// Peak period Tp \[s\].
        tp: f64,
    },
    /// JONSWAP: `A_γ S_PM γ^r`, r = exp(−(ω−ωp)²/(2σ²ωp²)), σ = σ_a (ω ≤ ωp) / σ_b (ω > ωp),
    /// A_γ = 1 − 0.287 ln γ (Goda's normalisation, fitted for σ_a = 0.07, σ_b = 0.09: with other
    /// widths m0 departs from Hs²/16 by the change of the peak's area).
    Jonswap {
        /// Significant wave height Hs \[m\].
        hs: f64,
        /// Peak period Tp \[s\].
        tp: f64,
        /// Peak enhancement γ [–] (3.3 typical).
        gamma: f64,
        /// Peak width σ_a below the peak, ω ≤ ωp [–] (standard 0.07, [`JONSWAP_SIGMA_A`]).
        #[serde(default = "default_sigma_a")]
        sigma_a: f64,
        /// Peak width σ_b above the peak, ω > ωp [–] (standard 0.09, [`JONSWAP_SIGMA_B`]).
        #[serde(default = "default_sigma_b")]
        sigma_b: f64,
    },
    /// ITTC / Bretschneider with mean period T1: `S = 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴)`.
    Ittc {
        /// Significant wave height Hs \[m\].
        hs: f64,
        /// Mean period T1 \[s\] (T1 = 0.772 Tp).
        t1: f64,
    },
}

impl Spectrum {
    fn validate(&self) -> Result<(), WaveError> {
        match *self {
            Spectrum::PiersonMoskowitz { hs, tp } => {
                check("hs", hs, hs >= 0.0, "must be finite and ≥ 0")?;
                check("tp", tp, tp > 0.0, "must be finite and > 0")?;
            }
            Spectrum::Jonswap { hs, tp, gamma, .. } => {
                check("hs", hs, hs >= 0.0, "must be finite and ≥ 0")?;
                check("tp", tp, tp > 0.0, "must be finite and > 0")?;
                check("gamma", gamma, gamma >= 1.0, "must be finite and ≥ 1")?;
                let (a, b) = self.jonswap_widths().unwrap_or_default();
                for (field, v) in [("sigma_a", a), ("sigma_b", b)] {
                    check(
                        field,
                        v,
                        v > 0.0 && v <= JONSWAP_SIGMA_MAX,
                        "must be finite, > 0 and ≤ 0.5",
                    )?;
                }
            }
            Spectrum::Ittc { hs, t1 } => {
                check("hs", hs, hs >= 0.0, "must be finite and ≥ 0")?;
                check("t1", t1, t1 > 0.0, "must be finite and > 0")?;
            }
        }
        Ok(())
    }

    /// JONSWAP with the standard peak widths σ_a = 0.07, σ_b = 0.09.
    pub const fn jonswap(hs: f64, tp: f64, gamma: f64) -> Self {
        Spectrum::Jonswap {
            hs,
            tp,
            gamma,
            sigma_a: JONSWAP_SIGMA_A,
            sigma_b: JONSWAP_SIGMA_B,
        }
    }

    /// The JONSWAP peak widths (σ_a, σ_b) [–]; `None` for the other spectra.
    pub fn jonswap_widths(&self) -> Option<(f64, f64)> {
        match *self {
            Spectrum::Jonswap {
                sigma_a, sigma_b, ..
            } => Some((sigma_a, sigma_b)),
            _ => None,
        }
    }

    /// Checks the parameters (finite, positive; γ ≥ 1; 0 < σ_a, σ_b ≤ 0.5); the error names the
    /// field and value.
    pub fn check(&self) -> Result<(), WaveError> {
        self.validate()
    }

    /// Peak (modal) frequency ωp [rad/s].
    pub fn peak_frequency(&self) -> f64 {
        match *self {
            Spectrum::PiersonMoskowitz { tp, .. } | Spectrum::Jonswap { tp, .. } => 2.0 * PI / tp,
            // dS/dω = 0 at ω⁴ = 4B/5 for S = A ω⁻⁵ e^{−Bω⁻⁴}.
            Spectrum::Ittc { t1, .. } => (4.0 * 691.0 / (5.0 * t1.powi(4))).powf(0.25),
        }
    }

    /// Significant wave height Hs \[m\].
    pub fn significant_height(&self) -> f64 {
        match *self {
            Spectrum::PiersonMoskowitz { hs, .. }
            | Spectrum::Jonswap { hs, .. }
            | Spectrum::Ittc { hs, .. } => hs,
        }
    }

    /// Spectral density S(ω) [m²·s/rad] at wave frequency `omega` [rad/s]; 0 for ω ≤ 0.
    pub fn density(&self, omega: f64) -> f64 {
        if omega <= 0.0 {
            return 0.0;
        }
        let pm = |hs: f64, wp: f64| {
            5.0 / 16.0 * hs * hs * wp.powi(4) / omega.powi(5) * (-1.25 * (wp / omega).powi(4)).exp()
        };
        match *self {
            Spectrum::PiersonMoskowitz { hs, tp } => pm(hs, 2.0 * PI / tp),
            Spectrum::Jonswap { hs, tp, gamma, .. } => {
                let (sigma_a, sigma_b) = self.jonswap_widths().unwrap_or_default();
                let wp = 2.0 * PI / tp;
                let sigma = if omega <= wp { sigma_a } else { sigma_b };
                let r = (-(omega - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp();
                (1.0 - 0.287 * gamma.ln()) * pm(hs, wp) * gamma.powf(r)
            }
            Spectrum::Ittc { hs, t1 } => {
                let a = 173.0 * hs * hs / t1.powi(4);
                let b = 691.0 / t1.powi(4);
                a / omega.powi(5) * (-b / omega.powi(4)).exp()
            }
        }
    }
}

/// Options of the random-phase realisation of an irregular sea.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IrregularOptions {
    /// Number of components N_w (≥ 200 recommended, docs/theory.md §9).
    pub components: usize,
    /// Seed of the phase and frequency generator (same seed → same sea).
    pub seed: u64,
    /// Lower frequency bound as a multiple of ωp (default 0.5).
    pub omega_min_factor: f64,
    /// Upper frequency bound as a multiple of ωp (default 3.0).
    pub omega_max_factor: f64,
}

impl Default for IrregularOptions {
    fn default() -> Self {
        IrregularOptions {
            components: 200,
            seed: 1,
            omega_min_factor: 0.5,
            omega_max_factor: 3.0,
        }
    }
}

/// SplitMix64: a tiny, well-mixed, seeded generator (Steele, Lea & Flood 2014); deterministic on
/// every platform, so a seed identifies a sea.
#[derive(Debug, Clone)]
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// A long-crested irregular head sea: `ζ(x,t) = Σ a_n cos(k_n x + ω_{e,n} t + ε_n)` (docs/theory.md §9).
///
/// The band `[f_min ωp, f_max ωp]` is cut into `N` bins whose boundaries are randomly perturbed
/// (unequal widths Δω_n, so the record does not repeat within any practical run length); each
/// component sits at a random frequency inside its bin, `a_n = sqrt(2 S(ω_n) Δω_n)`, and
/// `ε_n ~ U[0, 2π)`; all drawn from the seeded generator.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IrregularWave {
    /// The spectrum realised.
    pub spectrum: Spectrum,
    /// Forward speed U [m/s].
    pub speed: f64,
    /// Gravitational acceleration g [m/s²].
    pub g: f64,
    /// Options used (seed, band, count).
    pub options: IrregularOptions,
    /// The components, ascending in frequency.
    pub components: Vec<WaveComponent>,
    /// Bin widths Δω_n [rad/s] of the components.
    pub bin_widths: Vec<f64>,
}

impl IrregularWave {
    /// Realise `spectrum` at forward speed `speed` [m/s].
    pub fn new(
        spectrum: Spectrum,
        speed: f64,
        g: f64,
        options: IrregularOptions,
    ) -> Result<Self, WaveError> {
        spectrum.validate()?;
        check(
            "speed",
            speed,
            speed >= 0.0,
            "must be finite and ≥ 0 (head seas)",
        )?;
        check("g", g, g > 0.0, "must be finite and > 0")?;
        if options.components == 0 {
            return Err(WaveError::InvalidParameter {
                field: "components",
                value: 0.0,
                reason: "at least one component is needed",
            });
        }
        check(
            "omega_min_factor",
            options.omega_min_factor,
            options.omega_min_factor > 0.0,
            "must be finite and > 0",
        )?;
        check(
            "omega_max_factor",
            options.omega_max_factor,
            options.omega_max_factor > options.omega_min_factor,
            "must be finite and > omega_min_factor",
        )?;
        let wp = spectrum.peak_frequency();
        let (lo, hi) = (options.omega_min_factor * wp, options.omega_max_factor * wp);
        let n = options.components;
        let mut rng = SplitMix64(options.seed ^ 0x5348_4950_5349_4D00);
        let h = (hi - lo) / n as f64;
        // Bin edges: interior edges jittered by ±0.3 of a nominal width (keeps every width > 0.4h).
        let mut edges = Vec::with_capacity(n + 1);
        edges.push(lo);
        for i in 1..n {
            edges.push(lo + h * (i as f64 + 0.6 * (rng.next_f64() - 0.5)));
        }
        edges.push(hi);
        let mut components = Vec::with_capacity(n);
        let mut bin_widths = Vec::with_capacity(n);
        for i in 0..n {
            let width = edges[i + 1] - edges[i];
            let omega0 = edges[i] + width * rng.next_f64();
            let phase = 2.0 * PI * rng.next_f64();
            let amplitude = (2.0 * spectrum.density(omega0) * width).sqrt();
            components.push(WaveComponent {
                amplitude,
                omega0,
                wavenumber: deep_water_wavenumber(omega0, g),
                omega_e: encounter_frequency(omega0, speed, g),
                phase,
            });
            bin_widths.push(width);
        }
        Ok(IrregularWave {
            spectrum,
            speed,
            g,
            options,
            components,
            bin_widths,
        })
    }

    /// Variance of the realised elevation, `Σ a_n²/2` \[m²\] (→ m0 = Hs²/16 of the spectrum, less the
    /// energy outside the band).
    pub fn variance(&self) -> f64 {
        self.components
            .iter()
            .map(|c| 0.5 * c.amplitude * c.amplitude)
            .sum()
    }
}

impl WaveField for IrregularWave {
    fn elevation(&self, x: f64, t: f64) -> f64 {
        self.components.iter().map(|c| c.elevation(x, t)).sum()
    }
    fn harmonic(&self, _t: f64) -> Option<HarmonicSum<'_>> {
        Some(HarmonicSum {
            components: &self.components,
            factor: 1.0,
        })
    }
}

/// Either kind of incident wave, as a simulation takes it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Wave {
    /// A regular wave (started from the frequency-domain history, no ramp).
    Regular(RegularWave),
    /// An irregular sea (started from rest with a tanh ramp on excitation and elevation).
    Irregular(IrregularWave),
}

impl Wave {
    /// The harmonic components of the wave.
    pub fn components(&self) -> &[WaveComponent] {
        match self {
            Wave::Regular(w) => std::slice::from_ref(&w.component),
            Wave::Irregular(w) => &w.components,
        }
    }

    /// The characteristic encounter frequency [rad/s]: that of the regular wave, or of the spectral
    /// peak of an irregular sea.
    pub fn characteristic_encounter_frequency(&self) -> f64 {
        match self {
            Wave::Regular(w) => w.encounter_frequency(),
            Wave::Irregular(w) => encounter_frequency(w.spectrum.peak_frequency(), w.speed, w.g),
        }
    }
}

impl WaveField for Wave {
    fn elevation(&self, x: f64, t: f64) -> f64 {
        match self {
            Wave::Regular(w) => w.elevation(x, t),
            Wave::Irregular(w) => w.elevation(x, t),
        }
    }
    fn harmonic(&self, t: f64) -> Option<HarmonicSum<'_>> {
        match self {
            Wave::Regular(w) => w.harmonic(t),
            Wave::Irregular(w) => w.harmonic(t),
        }
    }
}

/// A wave field multiplied by a start-up ramp `tanh(t / T_r)` (t ≥ 0; zero before), docs/theory.md §8.
#[derive(Clone, Copy)]
pub struct RampedWave<'a> {
    /// The underlying field.
    pub wave: &'a dyn WaveField,
    /// Ramp time T_r \[s\]; `0` disables the ramp.
    pub ramp_time: f64,
}

impl RampedWave<'_> {
    /// Ramp factor at time `t` \[s\]: `tanh(t/T_r)` for t > 0, 0 for t ≤ 0, 1 if the ramp is disabled.
    #[inline]
    pub fn factor(&self, t: f64) -> f64 {
        ramp_factor(self.ramp_time, t)
    }
}

/// `tanh(t/T_r)` for t > 0, 0 for t ≤ 0, and 1 when `ramp_time` ≤ 0 (no ramp).
#[inline]
pub fn ramp_factor(ramp_time: f64, t: f64) -> f64 {
    if ramp_time <= 0.0 {
        1.0
    } else if t <= 0.0 {
        0.0
    } else {
        (t / ramp_time).tanh()
    }
}

impl WaveField for RampedWave<'_> {
    #[inline]
    fn elevation(&self, x: f64, t: f64) -> f64 {
        let f = self.factor(t);
        if f == 0.0 {
            0.0
        } else {
            f * self.wave.elevation(x, t)
        }
    }
    fn harmonic(&self, t: f64) -> Option<HarmonicSum<'_>> {
        let f = self.factor(t);
        self.wave.harmonic(t).map(|h| HarmonicSum {
            components: h.components,
            factor: h.factor * f,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_wave_kinematics() {
        // Table of docs/theory.md §11: tanker λ/L = 2.4 at 7.202 m/s: ω0 = 0.390, ω_e = 0.502 rad/s
        // (printed to 3 decimals, so compare within 0.0006).
        let w = RegularWave::from_length_ratio(2.4, 168.56, 7.202, 9.81, WaveAmplitude::default())
            .unwrap();
        println!(
            "tanker λ/L 2.4: ω0 {:.4} ω_e {:.4}",
            w.omega0(),
            w.encounter_frequency()
        );
        assert!((w.omega0() - 0.390).abs() < 6e-4);
        assert!((w.encounter_frequency() - 0.502).abs() < 6e-4);
        // Steepness 1/40: ζa = λ/80 exactly.
        assert!((w.amplitude() - 2.4 * 168.56 / 80.0).abs() < 1e-12);
        assert!((w.elevation(0.0, 0.0) - w.amplitude()).abs() < 1e-12);
        // Head sea: the crest at O at t = 0 is at x = −λ/... after a quarter encounter period the
        // elevation at O is zero.
        assert!(w.elevation(0.0, 0.25 * w.encounter_period()).abs() < 1e-9);
        assert!(
            RegularWave::from_length_ratio(-1.0, 100.0, 0.0, 9.81, WaveAmplitude::default())
                .is_err()
        );
        assert!(RegularWave::from_length_ratio(
            1.0,
            100.0,
            0.0,
            9.81,
            WaveAmplitude::Amplitude(f64::NAN)
        )
        .is_err());
    }

    #[test]
    fn spectra_integrate_to_hs() {
        // m0 = Hs²/16 for PM by construction; ITTC's rounded constants give m0 = 173/(4·691) Hs²
        // = 1.0014 Hs²/16 (so 2e-3); JONSWAP with A_γ = 1 − 0.287 ln γ within ~1% (the
        // normalisation is itself an approximation, Goda's fit). Fine trapezoid on [0.05, 20].
        for (spec, tol) in [
            (Spectrum::PiersonMoskowitz { hs: 4.0, tp: 10.0 }, 1e-4),
            (Spectrum::Ittc { hs: 4.0, t1: 7.72 }, 2e-3),
            (Spectrum::jonswap(4.0, 10.0, 3.3), 0.015),
        ] {
            let n = 200_000;
            let (a, b) = (0.05, 20.0);
            let h = (b - a) / n as f64;
            let m0: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n { 0.5 } else { 1.0 };
                    w * spec.density(a + i as f64 * h)
                })
                .sum::<f64>()
                * h;
            let rel = m0 / (16.0f64 / 16.0) - 1.0;
            println!("{spec:?}: m0 {m0:.6} vs Hs²/16 = 1, rel {rel:.2e}");
            assert!(rel.abs() < tol);
        }
        // ITTC peak: T1 = 0.772 Tp ⇒ ωp ≈ 2π/Tp.
        let wp = Spectrum::Ittc { hs: 1.0, t1: 7.72 }.peak_frequency();
        assert!((wp - 2.0 * PI / 10.0).abs() / wp < 2e-3);
    }

    #[test]
    fn irregular_realisation() {
        let spec = Spectrum::PiersonMoskowitz { hs: 4.0, tp: 10.0 };
        let w = IrregularWave::new(spec, 5.0, 9.81, IrregularOptions::default()).unwrap();
        assert_eq!(w.components.len(), 200);
        // Unequal spacing.
        let (min, max) = w
            .bin_widths
            .iter()
            .fold((f64::MAX, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        assert!(max / min > 1.2);
        // Band [0.5, 3] ωp of PM holds 1 − 5/(4·81)·… ≈ 98.5% of m0 (the ω⁻⁵ tail above 3ωp carries
        // 5/324 = 1.5%); the random-frequency sampling adds a few per cent scatter.
        let rel = w.variance() / (4.0 * 4.0 / 16.0) - 1.0;
        println!("irregular variance rel. error {rel:.4}");
        assert!(rel.abs() < 0.05);
        // Same seed → same sea; other seed → other sea.
        let w2 = IrregularWave::new(spec, 5.0, 9.81, IrregularOptions::default()).unwrap();
        assert_eq!(w, w2);
        let w3 = IrregularWave::new(
            spec,
            5.0,
            9.81,
            IrregularOptions {
                seed: 2,
                ..Default::default()
            },
        )
        .unwrap();
        assert_ne!(w.components[0].phase, w3.components[0].phase);
        // Time-average variance over a long record at O vs Σa²/2 (the components are incommensurate;
        // 3 h ≈ 1000 peak periods → sampling error ~ a few %).
        let dt = 0.5;
        let n = (3.0 * 3600.0 / dt) as usize;
        let var: f64 = (0..n)
            .map(|i| w.elevation(0.0, i as f64 * dt).powi(2))
            .sum::<f64>()
            / n as f64;
        let rel_t = var / w.variance() - 1.0;
        println!("time-average variance rel. error {rel_t:.4}");
        assert!(rel_t.abs() < 0.05);
    }

    #[test]
    fn ramp() {
        let w = RegularWave::from_frequency(0.5, 0.0, 9.81, WaveAmplitude::Amplitude(1.0)).unwrap();
        let r = RampedWave {
            wave: &w,
            ramp_time: 10.0,
        };
        assert_eq!(r.elevation(0.0, -1.0), 0.0);
        assert!((r.elevation(0.0, 1000.0 * PI / 0.5) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn jonswap_sigmas_act_on_their_side_of_the_peak() {
        // σ_a only shapes ω ≤ ωp, σ_b only ω > ωp; at the peak γ^1 whatever σ; the standard pair
        // reproduces `jonswap`. Exact equalities: the same expression is evaluated.
        let std = Spectrum::jonswap(5.0, 12.0, 3.3);
        let wp = std.peak_frequency();
        let with = |a: f64, b: f64| Spectrum::Jonswap {
            hs: 5.0,
            tp: 12.0,
            gamma: 3.3,
            sigma_a: a,
            sigma_b: b,
        };
        let wide_a = with(0.14, JONSWAP_SIGMA_B);
        let wide_b = with(JONSWAP_SIGMA_A, 0.18);
        assert_eq!(with(0.07, 0.09), std);
        for f in [0.7, 0.9, 0.97] {
            assert!(wide_a.density(f * wp) > std.density(f * wp));
            assert_eq!(wide_b.density(f * wp), std.density(f * wp));
        }
        for f in [1.03, 1.1, 1.4] {
            assert_eq!(wide_a.density(f * wp), std.density(f * wp));
            assert!(wide_b.density(f * wp) > std.density(f * wp));
        }
        assert_eq!(wide_a.density(wp), std.density(wp));
        for bad in [0.0, -0.1, 0.6, f64::NAN] {
            let e = with(bad, 0.09).check().unwrap_err().to_string();
            assert!(e.contains("sigma_a"), "{e}");
            let e = with(0.07, bad).check().unwrap_err().to_string();
            assert!(e.contains("sigma_b"), "{e}");
        }
    }
}
