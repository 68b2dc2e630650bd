//! The 2×2 complex equations of motion and heave/pitch transfer functions (docs/theory.md §5).
//!
//! `[−ω_e²(M + A(ω_e)) + iω_e B(ω_e) + C] ξ̂ = X(ω_e)` per unit wave amplitude, solved by
//! Cramer's rule, with `M = diag(m, m·kyy²)` about O (on the waterline above the LCG, `x_G = 0`),
//! A and B the STF coefficients at the encounter frequency, C the linear hydrostatic restoring and X
//! the Froude–Krylov plus diffraction excitation.
//!
//! # Conventions
//! * Reference point: O, on the still waterline directly above the LCG. Pitch x5 is a rotation
//!   about the transverse axis through O, positive **bow down**; a hull point at x (from O,
//!   positive forward) moves vertically by `x3 − x·x5`.
//! * Phase reference: the incident wave crest at O at t = 0, `ζ(0, t) = ζa cos ω_e t`. A motion is
//!   `x_j(t) = |ξ̂_j| ζa cos(ω_e t + ε_j)`, `ε_j = arg ξ̂_j`; a positive phase is a lead.
//! * Long waves: heave → 1 with phase 0, pitch → ~1 with phase −90° (bow-down pitch lags the crest
//!   by a quarter period: the ship follows the wave slope).
//! * Another reference point at `x0` from O (e.g. midship at `x0 = −LCG`): heave there is
//!   `ξ̂3 − x0·ξ̂5`, pitch unchanged; to refer phases to a crest at `x0` instead of O multiply by
//!   `e^{−ik x0}` (the wave at `x0` is `ζa e^{ik x0}` relative to O). Bow-up-positive codes (e.g.
//!   VERES) have `−ξ̂5`.

use crate::excitation::Excitation;
use crate::linalg;
use crate::strip::{check_frequency, check_speed, StripError, StripModel};
use crate::waves::{deep_water_wavenumber, encounter_frequency};
use crate::C64;
use nalgebra::Matrix2;
use rayon::prelude::*;

/// Frequency-domain response of the ship in regular head waves of unit amplitude at one wave
/// frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// Wave frequency in the earth frame ω0 [rad/s].
    pub omega0: f64,
    /// Encounter frequency `ω_e = ω0 + ω0²U/g` [rad/s].
    pub omega_e: f64,
    /// Deep-water wave number `k = ω0²/g` [rad/m].
    pub wavenumber: f64,
    /// STF added mass at ω_e `[[A33, A35], [A53, A55]]` [kg, kg·m, kg·m, kg·m²].
    pub added_mass: Matrix2<f64>,
    /// STF damping at ω_e `[[B33, B35], [B53, B55]]` [kg/s, kg·m/s, kg·m/s, kg·m²/s].
    pub damping: Matrix2<f64>,
    /// Total exciting force/moment per unit ζa `[X3 N/m, X5 N·m/m]` (FK + diffraction).
    pub excitation: [C64; 2],
    /// Froude–Krylov part of the excitation `[N/m, N·m/m]`.
    pub froude_krylov: [C64; 2],
    /// Complex motion amplitudes per unit ζa: `[ξ̂3/ζa m/m, ξ̂5/ζa rad/m]` (pitch bow down).
    pub motion: [C64; 2],
}

impl FrequencyResponse {
    /// Heave RAO `|ξ̂3|/ζa` [m/m].
    pub fn heave_rao(&self) -> f64 {
        self.motion[0].norm()
    }

    /// Pitch RAO `|ξ̂5|/(k ζa)` [–].
    pub fn pitch_rao(&self) -> f64 {
        self.motion[1].norm() / self.wavenumber
    }

    /// Heave phase `arg ξ̂3` \[rad\] relative to the wave crest at O (positive = lead).
    pub fn heave_phase(&self) -> f64 {
        self.motion[0].arg()
    }

    /// Pitch (bow down) phase `arg ξ̂5` \[rad\] relative to the wave crest at O (positive = lead).
    pub fn pitch_phase(&self) -> f64 {
        self.motion[1].arg()
    }

    /// Wave length `λ = 2π/k` \[m\].
    pub fn wavelength(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.wavenumber
    }

    /// Diffraction part of the excitation (`excitation − froude_krylov`) [N/m, N·m/m].
    pub fn diffraction(&self) -> [C64; 2] {
        [
            self.excitation[0] - self.froude_krylov[0],
            self.excitation[1] - self.froude_krylov[1],
        ]
    }
}

/// Solve `[−ω²(M + A) + iωB + C] ξ = X` (complex 2×2, Cramer's rule, [`crate::linalg`]).
/// Returns `None` when the determinant is zero or not finite.
pub fn solve_motion(
    omega_e: f64,
    mass: &Matrix2<f64>,
    added_mass: &Matrix2<f64>,
    damping: &Matrix2<f64>,
    restoring: &Matrix2<f64>,
    excitation: &[C64; 2],
) -> Option<[C64; 2]> {
    let equations = linalg::Coefficients {
        mass: mass + added_mass,
        damping: *damping,
        stiffness: *restoring,
    };
    linalg::solve(&equations.impedance(omega_e), excitation)
}

impl StripModel {
    /// Excitation (FK and diffraction separately) at wave frequency `omega0` [rad/s] and speed
    /// `speed` [m/s] in head waves, per unit wave amplitude.
    ///
    /// # Errors
    /// Invalid frequency or speed, or a section failure.
    pub fn excitation(&self, omega0: f64, speed: f64) -> Result<Excitation, StripError> {
        check_frequency("omega0", 0, omega0)?;
        check_speed(speed)?;
        let g = self.hull().g;
        let k = deep_water_wavenumber(omega0, g);
        let omega_e = encounter_frequency(omega0, speed, g);
        self.prepare_tables()?;
        let sweep = self.solve_sections(omega_e, Some(k), true)?;
        Ok(Excitation {
            froude_krylov: self.froude_krylov(k),
            diffraction: self.diffraction(&sweep, omega0, speed),
        })
    }

    fn response_at(
        &self,
        omega0: f64,
        speed: f64,
        parallel_sections: bool,
    ) -> Result<FrequencyResponse, StripError> {
        let g = self.hull().g;
        let k = deep_water_wavenumber(omega0, g);
        let omega_e = encounter_frequency(omega0, speed, g);
        check_frequency("omega_e", 0, omega_e)?;
        let sweep = self.solve_sections(omega_e, Some(k), parallel_sections)?;
        let (added_mass, damping) = self.stf_matrices(&sweep, speed);
        let exc = Excitation {
            froude_krylov: self.froude_krylov(k),
            diffraction: self.diffraction(&sweep, omega0, speed),
        };
        let excitation = exc.total();
        check_finite(
            ["heave excitation", "pitch excitation"],
            &excitation,
            omega0,
        )?;
        let mass = self.mass_matrix();
        let restoring = self.restoring();
        let z = linalg::Coefficients {
            mass: mass + added_mass,
            damping,
            stiffness: restoring,
        }
        .impedance(omega_e);
        let motion =
            linalg::solve(&z, &excitation).ok_or_else(|| StripError::SingularEquations {
                omega0,
                determinant: linalg::determinant(&z).norm(),
            })?;
        check_finite(["heave motion", "pitch motion"], &motion, omega0)?;
        Ok(FrequencyResponse {
            omega0,
            omega_e,
            wavenumber: k,
            added_mass,
            damping,
            excitation,
            froude_krylov: exc.froude_krylov,
            motion,
        })
    }

    /// Coefficients, excitation and motions in regular head waves at each wave frequency of
    /// `omega0` [rad/s, finite, > 0, any order] and forward speed `speed` [m/s, ≥ 0]. Frequencies
    /// run in parallel on the rayon pool; at each the sections are solved once at ω_e and shared
    /// by the coefficients and the diffraction force. Output in the order of `omega0`.
    ///
    /// # Errors
    /// [`StripError::InvalidFrequency`], [`StripError::InvalidSpeed`],
    /// [`StripError::SingularEquations`], or a section failure.
    pub fn frequency_response(
        &self,
        omega0: &[f64],
        speed: f64,
    ) -> Result<Vec<FrequencyResponse>, StripError> {
        check_speed(speed)?;
        for (i, &w) in omega0.iter().enumerate() {
            check_frequency("omega0", i, w)?;
        }
        self.prepare_tables()?;
        if omega0.len() == 1 {
            return Ok(vec![self.response_at(omega0[0], speed, true)?]);
        }
        omega0
            .par_iter()
            .map(|&w| self.response_at(w, speed, false))
            .collect()
    }
}

/// [`StripError::NonFinite`] for the first of the two complex amplitudes `v` (named `quantities`)
/// that is not finite, at wave frequency `omega0` [rad/s].
fn check_finite(
    quantities: [&'static str; 2],
    v: &[C64; 2],
    omega0: f64,
) -> Result<(), StripError> {
    for (quantity, value) in quantities.into_iter().zip([v[0].norm(), v[1].norm()]) {
        if !value.is_finite() {
            return Err(StripError::NonFinite {
                quantity,
                omega: omega0,
                value,
            });
        }
    }
    Ok(())
}
