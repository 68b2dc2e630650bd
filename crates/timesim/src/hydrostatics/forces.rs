//! Restoring force of the three pressure variants over the instantaneous wetted surface and the
//! matching linear excitation (docs/theory.md §7.2–7.4).

use hydro_coeffs::C64;

use super::incident::decay_integral_untabulated;
use super::phases::elevation;
use super::sea::Eval;
use super::tables::SectionTable;
use super::{
    HydrostaticForce, HydrostaticsError, IncidentPressureTables, PressureVariant, StationPhases,
    WettedSurface,
};
use crate::phasor::WavePhase;
use crate::wave::{WaveComponent, WaveField};

/// The ship's pose and the incident wave of one force evaluation.
#[derive(Clone, Copy)]
pub struct Pose<'a> {
    /// Heave x3 \[m\], positive up.
    pub heave: f64,
    /// Pitch x5 \[rad\], positive bow down.
    pub pitch: f64,
    /// The incident wave (elevation ζ(x, t) \[m\], x \[m\] from O).
    pub wave: &'a dyn WaveField,
    /// Time \[s\].
    pub t: f64,
}

/// How a force evaluation obtains Variant F's incident-pressure integrals and the wave
/// elevations at the stations. Every choice gives the same force to rounding (or, for Hermite
/// tables, to their [error bound](IncidentPressureTables::error_bound)); only the speed differs.
#[derive(Clone, Copy)]
pub enum Lookup<'a> {
    /// Integrals computed on the fly (exact, but O(segments) per station and component), the
    /// elevation by evaluating the wave field.
    Direct,
    /// Variant F's tables, built once per run by [`WettedSurface::incident_pressure_tables`] for
    /// the wave's components. Tables that do not [match](IncidentPressureTables::matches) the
    /// wave's components are not used (the integrals are then computed on the fly).
    Tables(&'a IncidentPressureTables),
    /// As `Tables` (optional), with the incident wave given as rotating phasors (`phase`,
    /// [`crate::phasor`]) and the stations' spatial phases `phases` (built for
    /// `phase.components` by [`WettedSurface::station_phases`]): no trigonometry per station.
    /// Equal to the direct evaluation to rounding (the phasors' drift bound is in
    /// [`crate::phasor`]). Phases that do not [match](StationPhases::matches) the components are
    /// not used (the wave field is evaluated instead).
    Phased {
        /// Variant F's tables, if any.
        tables: Option<&'a IncidentPressureTables>,
        /// The stations' spatial phases.
        phases: &'a StationPhases,
        /// The wave's rotors and ramp factor at the evaluation time.
        phase: &'a WavePhase<'a>,
    },
}

impl<'a> Pose<'a> {
    /// The pose heave \[m\], pitch \[rad\] in the wave `wave` at time `t` \[s\].
    pub fn new(heave: f64, pitch: f64, wave: &'a dyn WaveField, t: f64) -> Self {
        Pose {
            heave,
            pitch,
            wave,
            t,
        }
    }
}

impl WettedSurface {
    /// Hydrostatic force and moment on the hull, including the weight, for heave `heave` \[m, up\],
    /// pitch `pitch` \[rad, bow down\] and the incident wave `wave` at time `t` \[s\] with the
    /// pressure `variant` (docs/theory.md §7.2–7.4), Variant F's integrals computed on the fly
    /// (a run uses [`WettedSurface::restoring_force_at`] with tables).
    ///
    /// Allocation-free. Never returns NaN: sections with a non-finite immersion contribute nothing and
    /// are counted in [`HydrostaticForce::non_finite_sections`].
    pub fn restoring_force(
        &self,
        heave: f64,
        pitch: f64,
        wave: &dyn WaveField,
        t: f64,
        variant: PressureVariant,
    ) -> HydrostaticForce {
        self.restoring_force_at(Pose::new(heave, pitch, wave, t), variant, Lookup::Direct)
    }

    /// As [`WettedSurface::restoring_force`] at `pose`, with the integrals and elevations
    /// obtained as `lookup` says.
    pub fn restoring_force_at(
        &self,
        pose: Pose<'_>,
        variant: PressureVariant,
        lookup: Lookup<'_>,
    ) -> HydrostaticForce {
        let Pose {
            heave,
            pitch,
            wave,
            t,
        } = pose;
        let (tables, phased) = match lookup {
            Lookup::Direct => (None, None),
            Lookup::Tables(tables) => (Some(tables), None),
            Lookup::Phased {
                tables,
                phases,
                phase,
            } => (
                tables,
                phases.matches(phase.components).then_some((phases, phase)),
            ),
        };
        let dynamic = variant == PressureVariant::FroudeKrylov;
        if let Some((phases, phase)) = phased {
            let (rotors, factor) = (phase.rotors, phase.factor);
            // One regular wave in Variant F: the per-station pieces (module `single`).
            let single = tables
                .and_then(IncidentPressureTables::single)
                .filter(|_| dynamic && tables.is_some_and(|tb| tb.matches(phase.components)));
            if let Some(single) = single {
                let q = |slot: usize| phases.station(slot)[0];
                return single.force(self, (heave, pitch), q, rotors[0], factor);
            }
            // Several components in Variant F on shared Hermite grids (module `sea`).
            let sea = tables
                .filter(|tb| dynamic && tb.matches(phase.components))
                .and_then(|tb| tb.sea.as_ref());
            if let Some(sea) = sea {
                return sea.force(Eval {
                    surface: self,
                    pose: (heave, pitch),
                    q: |slot: usize| phases.station(slot),
                    rotors,
                    factor,
                });
            }
            let components = if dynamic { phase.components } else { &[] };
            return self.force_with(
                (heave, pitch, variant),
                components,
                tables,
                |slot, _| factor * elevation(phases.station(slot), rotors),
                |n, slot, _| {
                    let (q, r) = (phases.station(slot)[n], rotors[n]);
                    factor * (q.re * r.re - q.im * r.im)
                },
            );
        }
        // Variant F: the components whose dynamic pressure acts.
        let harmonic = if dynamic { wave.harmonic(t) } else { None };
        let (components, factor) = harmonic.map_or((&[][..], 0.0), |h| (h.components, h.factor));
        self.force_with(
            (heave, pitch, variant),
            components,
            tables,
            |_, s| wave.elevation(s.x, t),
            |n, _, s| factor * components[n].elevation(s.x, t),
        )
    }

    /// The force sums over the stations at `(heave, pitch, variant)` for the elevation
    /// `zeta(slot, station)` and, in Variant F, the elevations `zeta_n(n, slot, station)` of
    /// `components` (empty: no dynamic pressure).
    #[inline]
    fn force_with(
        &self,
        (heave, pitch, variant): (f64, f64, PressureVariant),
        components: &[WaveComponent],
        tables: Option<&IncidentPressureTables>,
        zeta: impl Fn(usize, &SectionTable) -> f64,
        zeta_n: impl Fn(usize, usize, &SectionTable) -> f64,
    ) -> HydrostaticForce {
        let tables = tables.filter(|tb| tb.matches(components));
        let mut sum_f = 0.0;
        let mut sum_xf = 0.0;
        let mut sum_q = 0.0;
        let mut volume = 0.0;
        let mut emerged = 0u32;
        let mut deck = 0u32;
        let mut non_finite = 0u32;
        for (slot, s) in self.sections.iter().enumerate() {
            let w = heave - s.x * pitch;
            let z_star = zeta(slot, s) - w;
            if !z_star.is_finite() {
                non_finite += 1;
                continue;
            }
            if z_star <= s.z_keel {
                if s.still.0 > 0.0 {
                    emerged += 1;
                }
                continue;
            }
            let z = if z_star > s.z_deck {
                if s.has_area {
                    deck += 1;
                }
                s.z_deck
            } else {
                z_star
            };
            let j = s.segment_at(z);
            let (a, q, b) = s.evaluate_in(j, z);
            let f = match variant {
                // Paper: f = a_s − ζ b_w with the lid at the (clamped) water level z + w.
                PressureVariant::Paper => a - (z + w) * b,
                PressureVariant::Buoyancy => a,
                // F: f = a_s − Σ k_n ζ_n E_n, the unclamped z* in the decay (docs/theory.md §7.4).
                PressureVariant::FroudeKrylov => {
                    let mut dynamic = 0.0;
                    for (n, c) in components.iter().enumerate() {
                        let k = c.wavenumber;
                        let e = match tables {
                            Some(tb) => tb.decay(n, (slot, j), s, z, z_star),
                            None => decay_integral_untabulated(s, j, z, z_star, k),
                        };
                        dynamic += k * zeta_n(n, slot, s) * e;
                    }
                    a - dynamic
                }
            };
            sum_f += s.weight * f;
            sum_xf += s.weight * s.x * f;
            sum_q += s.weight * q;
            volume += s.weight * a;
        }
        self.total(
            pitch,
            [sum_f, sum_xf, sum_q, volume],
            [emerged, deck, non_finite],
        )
    }

    /// The force from the station sums `[∫f, ∫x f, ∫q_s, ∫a_s]` (quadrature-weighted) at pitch
    /// `pitch` and the counts `[emerged, deck immersed, non-finite]`.
    #[inline]
    pub(super) fn total(&self, pitch: f64, sums: [f64; 4], counts: [u32; 3]) -> HydrostaticForce {
        let [sum_f, sum_xf, sum_q, volume] = sums;
        let rg = self.rho * self.g;
        let mg = self.mass * self.g;
        let pitch_term = if pitch.is_finite() { pitch } else { 0.0 };
        // The moment keeps −ρg x5 ∫q_s dx (the hydrostatic part of the longitudinal pressure's
        // moment, which gives ρg∇z_B in C55) in every variant. Variant F drops its dynamic
        // counterpart, second order and smaller by kζ, together with the first-order moment of the
        // longitudinal FK force that §4.1 drops too: keeping either in F alone would break F's
        // linear limit (docs/theory.md §7.4).
        let (x_g, z_g) = self.gravity_centre;
        HydrostaticForce {
            heave: rg * sum_f - mg,
            pitch: -rg * sum_xf - rg * pitch_term * sum_q + mg * (x_g + z_g * pitch_term),
            wetted_volume: volume,
            emerged_sections: counts[0],
            deck_immersed_sections: counts[1],
            non_finite_sections: counts[2],
        }
    }

    /// As [`WettedSurface::restoring_force`] at `pose`, but a non-finite immersion anywhere is an error.
    ///
    /// # Errors
    /// [`HydrostaticsError::NonFiniteInput`] naming the first offending station, the motion, the
    /// elevation and the time.
    pub fn try_restoring_force(
        &self,
        pose: Pose<'_>,
        variant: PressureVariant,
    ) -> Result<HydrostaticForce, HydrostaticsError> {
        let Pose {
            heave,
            pitch,
            wave,
            t,
        } = pose;
        let force = self.restoring_force_at(pose, variant, Lookup::Direct);
        if force.non_finite_sections > 0 {
            for s in &self.sections {
                let elevation = wave.elevation(s.x, t);
                if !(elevation - (heave - s.x * pitch)).is_finite() {
                    return Err(HydrostaticsError::NonFiniteInput {
                        station: s.index,
                        x: s.x,
                        heave,
                        pitch,
                        elevation,
                        time: t,
                    });
                }
            }
        }
        Ok(force)
    }

    /// The long-wave ("hydrostatic") part of the linear Froude–Krylov excitation per unit wave
    /// amplitude, `[ρg ∫ b e^{ikx} dx, −ρg ∫ x b e^{ikx} dx]` \[N/m, N·m/m\], `b` the still-water
    /// waterline breadth, `x` from O, `k` the wave number \[rad/m\] of `ζ = Re[ζa e^{i(kx + ω_e t)}]`.
    /// This is what Variant B's buoyancy contains at first order; subtract it from the linear
    /// Froude–Krylov excitation when running [`PressureVariant::Buoyancy`] (docs/theory.md §7.3).
    pub fn long_wave_froude_krylov(&self, wavenumber: f64) -> [C64; 2] {
        let rg = self.rho * self.g;
        let mut heave = C64::new(0.0, 0.0);
        let mut pitch = C64::new(0.0, 0.0);
        for s in &self.sections {
            let e = C64::from_polar(1.0, wavenumber * s.x) * (s.weight * s.still.2);
            heave += e;
            pitch -= e * s.x;
        }
        [heave * rg, pitch * rg]
    }

    /// The first-order Froude–Krylov force that Variant F's pressure contains, per unit wave
    /// amplitude: `[ρg ∫ (b − k E_k(0)) e^{ikx} dx, −ρg ∫ x (b − k E_k(0)) e^{ikx} dx]` \[N/m, N·m/m\]
    /// on these tables and weights (docs/theory.md §7.4, linear limit). By parts it is the contour integral
    /// `−ρg ∮ e^{kz} n3 ds` of §4.1 on the same polygons, i.e. strip theory's `X^FK`.
    pub fn incident_froude_krylov(&self, wavenumber: f64) -> [C64; 2] {
        let rg = self.rho * self.g;
        let mut heave = C64::new(0.0, 0.0);
        let mut pitch = C64::new(0.0, 0.0);
        for s in &self.sections {
            if s.z_keel >= 0.0 {
                continue;
            }
            let z = 0.0f64.min(s.z_deck);
            let e = decay_integral_untabulated(s, s.segment_at(z), z, 0.0, wavenumber);
            let f =
                C64::from_polar(1.0, wavenumber * s.x) * (s.weight * (s.still.2 - wavenumber * e));
            heave += f;
            pitch -= f * s.x;
        }
        [heave * rg, pitch * rg]
    }

    /// The linear wave excitation \[N/m, N·m/m per unit wave amplitude\] to run with `variant` for
    /// one wave component of wavenumber `wavenumber` \[rad/m\], from its strip-theory total
    /// `excitation = X^FK + X^D` and Froude–Krylov part `froude_krylov` (docs/theory.md §7.3–7.4):
    /// * [`PressureVariant::Paper`]: the full `X^FK + X^D`;
    /// * [`PressureVariant::Buoyancy`]: reduced by [`WettedSurface::long_wave_froude_krylov`] (the
    ///   dynamic, Smith-type remainder of Froude–Krylov plus the unchanged diffraction);
    /// * [`PressureVariant::FroudeKrylov`]: the linear diffraction `X^D` only (the whole incident
    ///   pressure acts in the restoring force).
    ///
    /// For an irregular sea apply it per component.
    pub fn excitation_for(
        &self,
        variant: PressureVariant,
        excitation: [C64; 2],
        froude_krylov: [C64; 2],
        wavenumber: f64,
    ) -> [C64; 2] {
        let reduce = |by: [C64; 2]| [excitation[0] - by[0], excitation[1] - by[1]];
        match variant {
            PressureVariant::Paper => excitation,
            PressureVariant::Buoyancy => reduce(self.long_wave_froude_krylov(wavenumber)),
            PressureVariant::FroudeKrylov => reduce(froude_krylov),
        }
    }
}
