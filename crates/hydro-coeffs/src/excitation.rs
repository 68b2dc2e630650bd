//! Head-wave exciting forces: Froude–Krylov plus diffraction by Haskind–Newman with the STF speed
//! correction (docs/theory.md §4).
//!
//! Per unit wave amplitude, head waves `ζ = ζa cos(kx + ω_e t)` (crest at O at t = 0),
//! `k = ω0²/g`, time factor `e^{+iω_e t}`:
//!
//! * Froude–Krylov, sectional: `f3(x) = −ρg e^{ikx} ∮ e^{kz} n3 ds`, the segment integral of
//!   `e^{kz}` in closed form over the straight segments of the wetted contour (docs/theory.md §4.1);
//!   totals `X3 = ∫ f3 dx`, `X5 = −∫ x f3 dx`. No speed term.
//! * Diffraction (Haskind, STF), sectional: `h3(x) = ρ ω_e ω0 e^{ikx} ∮ ψ3(ω_e) n3 e^{kz} ds`
//!   with ψ3 the unit-heave-velocity potential of the section solved at ω_e; totals
//!   `X3 = ∫ h3 dx [+ U/(iω_e) h3(x_A)]`,
//!   `X5 = −∫ x h3 dx − U/(iω_e) ∫ h3 dx [− U/(iω_e) x_A h3(x_A)]` (docs/theory.md §4.2; bracketed transom
//!   terms only with [`crate::strip::StripOptions::end_terms`]).
//!
//! Units: heave force per unit wave amplitude [N/m], pitch moment [N·m/m]; pitch moment positive
//! bow down, index 0 = heave, 1 = pitch.

use crate::strip::{SectionSweep, StripModel};
use crate::C64;

/// Exciting force and moment split into their Froude–Krylov and diffraction parts, per unit wave
/// amplitude (`[heave N/m, pitch N·m/m]`, complex amplitudes for `e^{+iω_e t}`, phase relative to
/// the wave crest at O).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excitation {
    /// Froude–Krylov part `[X3^FK, X5^FK]`.
    pub froude_krylov: [C64; 2],
    /// Diffraction part `[X3^D, X5^D]` (Haskind–Newman with the STF speed correction).
    pub diffraction: [C64; 2],
}

impl Excitation {
    /// Total exciting force and moment `X = X^FK + X^D`.
    pub fn total(&self) -> [C64; 2] {
        [
            self.froude_krylov[0] + self.diffraction[0],
            self.froude_krylov[1] + self.diffraction[1],
        ]
    }
}

/// `∫ e^{kz} ds` per unit length along a straight segment from `za` to `zb` (z ≤ 0), i.e. the
/// mean of `e^{kz}` over the segment: `(e^{k zb} − e^{k za}) / (k (zb − za))`, evaluated without
/// cancellation (`expm1`) and exactly `e^{k za}` for a horizontal segment.
pub fn mean_exp_kz(k: f64, za: f64, zb: f64) -> f64 {
    // Factored about the upper end, e^{k z_max} (1 − e^{−d})/d with d = k|z_b − z_a| ≥ 0, so that
    // short waves (k|z| of thousands) underflow to 0 instead of forming 0·∞.
    let z_max = za.max(zb);
    let d = k * (zb - za).abs();
    if d < 1e-12 {
        (k * z_max).exp() * (1.0 - 0.5 * d)
    } else {
        (k * z_max).exp() * -(-d).exp_m1() / d
    }
}

/// Sectional Froude–Krylov integral without the `ρg e^{ikx}` factor:
/// `−∮ e^{kz} n3 ds` over the full contour = `2 Σ (y_b − y_a) · mean(e^{kz})` over the half
/// contour's segments \[m\]. Tends to the waterline beam as `k → 0`.
pub fn froude_krylov_section(contour: &[[f64; 2]], k: f64) -> f64 {
    // With the normal into the fluid n = (t_z, −t_y), n3 ds = −dy along the half contour.
    let mut sum = 0.0;
    for s in contour.windows(2) {
        let ([ya, za], [yb, zb]) = (s[0], s[1]);
        sum += (yb - ya) * mean_exp_kz(k, za, zb);
    }
    2.0 * sum
}

impl StripModel {
    /// Froude–Krylov force and moment per unit wave amplitude in head waves of wave number `k`
    /// [rad/m] (docs/theory.md §4.1), `[X3 N/m, X5 N·m/m]`. Independent of speed.
    pub fn froude_krylov(&self, k: f64) -> [C64; 2] {
        let rho_g = self.hull().rho * self.hull().g;
        let mut x3 = C64::new(0.0, 0.0);
        let mut x5 = C64::new(0.0, 0.0);
        for s in self.strips() {
            if s.solver.is_none() {
                continue;
            }
            let f = rho_g * froude_krylov_section(&s.contour, k);
            let phase = C64::from_polar(1.0, k * s.x);
            let f3 = phase * (s.weight * f);
            x3 += f3;
            x5 -= f3 * s.x;
        }
        [x3, x5]
    }

    /// Diffraction force and moment from a sweep of section solutions at ω_e (docs/theory.md §4.2).
    pub(crate) fn diffraction(&self, sweep: &SectionSweep, omega0: f64, speed: f64) -> [C64; 2] {
        let rho = self.hull().rho;
        let k = crate::waves::deep_water_wavenumber(omega0, self.hull().g);
        let omega_e = sweep.omega_e;
        let mut int_h = C64::new(0.0, 0.0);
        let mut int_xh = C64::new(0.0, 0.0);
        let mut h_aft = C64::new(0.0, 0.0);
        for (i, s) in self.strips().iter().enumerate() {
            if s.solver.is_none() {
                continue;
            }
            let integral = sweep.diffraction[i];
            let h = C64::from_polar(rho * omega_e * omega0, k * s.x) * integral;
            if i == 0 {
                h_aft = h;
            }
            int_h += h * s.weight;
            int_xh += h * (s.weight * s.x);
        }
        // U/(iω_e) = −iU/ω_e.
        let u_over_iw = C64::new(0.0, -speed / omega_e);
        let mut x3 = int_h;
        let mut x5 = -int_xh - u_over_iw * int_h;
        if self.end_terms() {
            let xa = self.strips()[0].x;
            x3 += u_over_iw * h_aft;
            x5 -= u_over_iw * h_aft * xa;
        }
        [x3, x5]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_exp_kz_matches_closed_form_and_limits() {
        // Against the direct formula where no cancellation occurs.
        let (k, za, zb): (f64, f64, f64) = (0.7, -3.0, -1.0);
        let direct = ((k * zb).exp() - (k * za).exp()) / (k * (zb - za));
        assert!((mean_exp_kz(k, za, zb) - direct).abs() < 1e-15);
        // k → 0: mean → 1; horizontal segment: e^{k za}.
        assert!((mean_exp_kz(1e-14, -2.0, 0.0) - 1.0).abs() < 1e-12);
        assert!((mean_exp_kz(0.5, -2.0, -2.0) - (-1.0f64).exp()).abs() < 1e-15);
        // Either orientation of the segment.
        assert!((mean_exp_kz(k, zb, za) - direct).abs() < 1e-15);
        // Short waves: e^{k za} underflows while e^{k(zb − za)} overflows; the mean stays the
        // exact (1 − e^{−k·10})/(k·10) ≈ 1/(k·10) for a segment reaching the waterline.
        let k = 400.0;
        let m = mean_exp_kz(k, -10.0, 0.0);
        assert!((m - 1.0 / (k * 10.0)).abs() < 1e-15, "{m}");
    }

    #[test]
    fn froude_krylov_section_of_a_rectangle_is_exact() {
        // Rectangle beam b, draft T: −∮e^{kz} n3 ds = b e^{−kT} (bottom only; vertical sides
        // have n3 = 0).
        let (b, t, k): (f64, f64, f64) = (4.0, 1.5, 0.3);
        let c = [[0.0, -t], [b / 2.0, -t], [b / 2.0, 0.0]];
        let f = froude_krylov_section(&c, k);
        assert!((f - b * (-k * t).exp()).abs() < 1e-14);
        // Long-wave limit: the waterline beam.
        assert!((froude_krylov_section(&c, 0.0) - b).abs() < 1e-14);
    }

    #[test]
    fn froude_krylov_section_of_a_wedge_is_exact() {
        // V section y = (b/2)(1 + z/T): ∫_{-b/2}^{b/2} e^{k z_h(y)} dy = b (1 − e^{−kT})/(kT).
        let (b, t, k): (f64, f64, f64) = (3.0, 2.0, 0.8);
        let c = [[0.0, -t], [b / 2.0, 0.0]];
        let exact = b * (1.0 - (-k * t).exp()) / (k * t);
        assert!((froude_krylov_section(&c, k) - exact).abs() < 1e-14);
    }
}
