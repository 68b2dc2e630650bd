//! Deep-water head waves: the one home of the dispersion and encounter relations
//! (docs/theory.md §1).
//!
//! * Dispersion (deep water): `k = ω0²/g` [1/m], `λ = 2π/k` \[m\], `ω0 = √(g k)` [rad/s].
//! * Encounter in head seas at forward speed U [m/s]: `ω_e = ω0 + k U = ω0 + ω0² U/g` [rad/s].
//!
//! A user names a wave by the quantity they think in — ω0, wavelength, λ/L or period — through
//! [`WaveFrequency`]; the ship length (for λ/L) and g come from the hull.

use std::f64::consts::PI;
use std::fmt;

/// Deep-water wavenumber `k = ω0²/g` [1/m] of a wave of earth-frame frequency `omega0` [rad/s].
#[inline]
pub fn deep_water_wavenumber(omega0: f64, g: f64) -> f64 {
    omega0 * omega0 / g
}

/// Earth-frame frequency `ω0 = √(g k)` [rad/s] of a deep-water wave of wavenumber `k` [1/m].
#[inline]
pub fn deep_water_frequency(wavenumber: f64, g: f64) -> f64 {
    (g * wavenumber).sqrt()
}

/// Head-sea encounter frequency `ω_e = ω0 + k U` [rad/s], `k = ω0²/g`, for wave frequency
/// `omega0` [rad/s] and forward speed `speed` [m/s].
#[inline]
pub fn encounter_frequency(omega0: f64, speed: f64, g: f64) -> f64 {
    omega0 + deep_water_wavenumber(omega0, g) * speed
}

/// The frequency of a regular deep-water wave, in the unit the user gives it.
///
/// ```
/// use hydro_coeffs::waves::WaveFrequency;
/// // λ/L = 2.4 on a 100 m ship is a 240 m wave, ω0 = √(2πg/λ) ≈ 0.507 rad/s.
/// let w = WaveFrequency::LengthRatio(2.4);
/// assert!((w.wavelength(100.0, 9.81) - 240.0).abs() < 1e-9);
/// assert!((w.omega0(100.0, 9.81) - 0.5067).abs() < 1e-4);
/// let p = WaveFrequency::Period(12.0);
/// assert!((p.omega0(100.0, 9.81) - 2.0 * std::f64::consts::PI / 12.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum WaveFrequency {
    /// Earth-frame circular frequency ω0 [rad/s].
    Omega(f64),
    /// Wavelength λ \[m\].
    Wavelength(f64),
    /// Wavelength over the ship's length between perpendiculars, λ/L [–].
    LengthRatio(f64),
    /// Wave period T = 2π/ω0 \[s\] (earth frame).
    Period(f64),
}

impl WaveFrequency {
    /// The given number, whatever its unit (for error messages).
    pub fn value(self) -> f64 {
        match self {
            WaveFrequency::Omega(v)
            | WaveFrequency::Wavelength(v)
            | WaveFrequency::LengthRatio(v)
            | WaveFrequency::Period(v) => v,
        }
    }

    /// The name of the quantity given (`omega0`, `wavelength`, `lambda_over_l`, `period`).
    pub fn field(self) -> &'static str {
        match self {
            WaveFrequency::Omega(_) => "omega0",
            WaveFrequency::Wavelength(_) => "wavelength",
            WaveFrequency::LengthRatio(_) => "lambda_over_l",
            WaveFrequency::Period(_) => "period",
        }
    }

    /// Earth-frame frequency ω0 [rad/s] on a ship of length `lpp` \[m\] under gravity `g` [m/s²].
    /// Not checked: a non-positive or non-finite input gives a non-positive or NaN result.
    pub fn omega0(self, lpp: f64, g: f64) -> f64 {
        match self {
            WaveFrequency::Omega(w) => w,
            WaveFrequency::Wavelength(l) => deep_water_frequency(2.0 * PI / l, g),
            WaveFrequency::LengthRatio(r) => deep_water_frequency(2.0 * PI / (r * lpp), g),
            WaveFrequency::Period(t) => 2.0 * PI / t,
        }
    }

    /// Wavenumber k [1/m] (see [`WaveFrequency::omega0`] for the arguments).
    pub fn wavenumber(self, lpp: f64, g: f64) -> f64 {
        match self {
            WaveFrequency::Wavelength(l) => 2.0 * PI / l,
            WaveFrequency::LengthRatio(r) => 2.0 * PI / (r * lpp),
            _ => deep_water_wavenumber(self.omega0(lpp, g), g),
        }
    }

    /// Wavelength λ \[m\].
    pub fn wavelength(self, lpp: f64, g: f64) -> f64 {
        match self {
            WaveFrequency::Wavelength(l) => l,
            WaveFrequency::LengthRatio(r) => r * lpp,
            _ => 2.0 * PI / self.wavenumber(lpp, g),
        }
    }

    /// λ/L [–].
    pub fn length_ratio(self, lpp: f64, g: f64) -> f64 {
        match self {
            WaveFrequency::LengthRatio(r) => r,
            _ => self.wavelength(lpp, g) / lpp,
        }
    }

    /// Head-sea encounter frequency ω_e [rad/s] at forward speed `speed` [m/s].
    pub fn encounter_frequency(self, lpp: f64, g: f64, speed: f64) -> f64 {
        encounter_frequency(self.omega0(lpp, g), speed, g)
    }
}

impl fmt::Display for WaveFrequency {
    /// `ω0 = 0.5 rad/s`, `λ = 240 m`, `λ/L = 2.4`, `T = 12 s`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            WaveFrequency::Omega(w) => write!(f, "ω0 = {w} rad/s"),
            WaveFrequency::Wavelength(l) => write!(f, "λ = {l} m"),
            WaveFrequency::LengthRatio(r) => write!(f, "λ/L = {r}"),
            WaveFrequency::Period(t) => write!(f, "T = {t} s"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_four_forms_agree() {
        // A 9.81 m/s², 100 m ship: λ = 156.13 m has k = 2π/λ and ω0 = √(gk), T = 2π/ω0; every
        // form of the same wave must give the same ω0 to round-off.
        let (lpp, g) = (100.0, 9.81);
        let lambda = 156.13;
        let w0 = (g * 2.0 * PI / lambda).sqrt();
        for w in [
            WaveFrequency::Omega(w0),
            WaveFrequency::Wavelength(lambda),
            WaveFrequency::LengthRatio(lambda / lpp),
            WaveFrequency::Period(2.0 * PI / w0),
        ] {
            assert!((w.omega0(lpp, g) - w0).abs() < 1e-13, "{w}");
            assert!((w.wavelength(lpp, g) - lambda).abs() < 1e-9, "{w}");
        }
        // Encounter at 10 m/s: ω_e = ω0 + ω0²U/g.
        let we = WaveFrequency::Omega(w0).encounter_frequency(lpp, g, 10.0);
        assert!((we - (w0 + w0 * w0 * 10.0 / g)).abs() < 1e-14);
    }
}
