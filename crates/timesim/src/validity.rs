//! The growth guard of a run (docs/theory.md §8.1): a run whose motion leaves a physical bound is
//! stopped with [`SimError::Diverged`] naming the time, the quantity, its value and the bound,
//! instead of streaming numbers that mean nothing.
//!
//! With `D` the hull depth (highest deck edge above the lowest keel point \[m\]), `ζa` the wave
//! amplitude (Hs/2 for an irregular sea) \[m\], `L/2` half the length between perpendiculars \[m\]
//! and `|ξ3|`, `|ξ5|` the frequency-domain (strip-theory) amplitudes of a regular wave:
//!
//! * heave: `|x3| ≤ B3 = min(2(ζa + D), max(10|ξ3|, ζa + D))`;
//! * pitch: `|x5| ≤ B5 = min(30°, 2(ζa + D)/(L/2), max(10|ξ5|, (ζa + D)/(L/2)))`.
//!
//! `ζa + D` is the largest vertical excursion at which some part of the hull can still touch a
//! wave of amplitude ζa (beyond it the ship has left the water or gone under entirely and the
//! restoring is no longer a restoring); the factor 2 leaves room for the short transients of a
//! valid run. Ten times the linear amplitude is the growth criterion (no regular-wave response
//! of the model comes near it, docs/theory.md §8.1); it only tightens the bound where the linear
//! amplitude is small against `ζa + D`. Without a frequency-domain amplitude (irregular seas) the
//! bounds are `2(ζa + D)` and `2(ζa + D)/(L/2)`. 30° is where the model's small-angle kinematics
//! (`w = x3 − x x5`, vertical sections) err by 10%.
//!
//! The check is two comparisons per step and allocates nothing.
//!
//! The same per-step pass records the relative motion at the bow and the stern ([`EndMotion`]):
//! `r = ζ(x, t) − (x3 − x x5)` at the foremost and aftmost stations, against the local draft
//! (keel emerges when `−r` exceeds it) and freeboard (deck immersed when `r` exceeds it), so that
//! a run whose assumptions broke says so (docs/theory.md §8.1).

use crate::error::SimError;
use crate::observe::StepSample;
use crate::wave::WaveField;

/// Relative motion record at one end station of the hull.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EndMotion {
    /// Station position relative to O [m, + forward].
    pub x: f64,
    /// Local draft at rest: design waterline above the station's keel \[m\] (≤ 0: keel above it).
    pub draft: f64,
    /// Local freeboard at rest: station's deck edge above the design waterline \[m\].
    pub freeboard: f64,
    /// Largest relative immersion `max r = max(ζ − w)` over the run \[m\] (water up the side).
    pub max_immersion: f64,
    /// Largest relative emergence `max(−r)` over the run \[m\] (hull out of the water).
    pub max_emergence: f64,
}

impl EndMotion {
    /// An end station at `x` \[m from O\] with local `draft` and `freeboard` \[m\], nothing recorded.
    pub fn new(x: f64, draft: f64, freeboard: f64) -> Self {
        EndMotion {
            x,
            draft,
            freeboard,
            max_immersion: f64::NEG_INFINITY,
            max_emergence: f64::NEG_INFINITY,
        }
    }

    #[inline]
    fn record(&mut self, heave: f64, pitch: f64, zeta: f64) {
        let r = zeta - (heave - self.x * pitch);
        self.max_immersion = self.max_immersion.max(r);
        self.max_emergence = self.max_emergence.max(-r);
    }

    /// Whether the relative motion went beyond the local draft or freeboard (the keel left the
    /// water or the deck went under at this station).
    pub fn beyond_limits(&self) -> bool {
        self.max_emergence > self.draft || self.max_immersion > self.freeboard
    }
}

/// The per-step validity pass of a run: the growth guard and the bow/stern relative motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunGuard {
    /// Growth-guard bounds.
    pub bounds: MotionBounds,
    /// Foremost station.
    pub bow: EndMotion,
    /// Aftmost station.
    pub stern: EndMotion,
}

impl RunGuard {
    /// The guard of a run of `hull` in a wave of amplitude `wave_amplitude` \[m\] with the
    /// frequency-domain amplitudes `linear` (|ξ3| \[m\], |ξ5| \[rad\]) if known.
    pub fn for_hull(
        hull: &hydro_coeffs::hull::Hull,
        wave_amplitude: f64,
        linear: Option<[f64; 2]>,
    ) -> Self {
        let end = |s: Option<&hydro_coeffs::hull::Station>| match s {
            Some(s) => EndMotion::new(
                s.x - hull.mass.lcg,
                hull.draft - s.keel_z(),
                s.deck_z() - hull.draft,
            ),
            None => EndMotion::new(0.0, 0.0, 0.0),
        };
        RunGuard {
            bounds: MotionBounds::new(hull_depth(hull), hull.lpp, wave_amplitude, linear),
            bow: end(hull.stations.last()),
            stern: end(hull.stations.first()),
        }
    }

    /// Checks step `s` against the bounds and records the end motions; `ramp` is the start-up
    /// factor on the wave at `s.time`. Allocation-free.
    #[inline]
    pub fn step(
        &mut self,
        s: &StepSample,
        wave: &dyn WaveField,
        ramp: f64,
    ) -> Result<(), SimError> {
        let zeta = [self.bow.x, self.stern.x].map(|x| {
            if ramp == 0.0 {
                0.0
            } else {
                ramp * wave.elevation(x, s.time)
            }
        });
        self.step_with(s, zeta)
    }

    /// As [`RunGuard::step`] with the (ramped) wave elevations `[bow, stern]` \[m\] at the end
    /// stations given (e.g. by rotation, [`crate::phasor::PointWaves`]).
    #[inline]
    pub fn step_with(&mut self, s: &StepSample, zeta: [f64; 2]) -> Result<(), SimError> {
        self.bounds.check(s)?;
        for (end, zeta) in [&mut self.bow, &mut self.stern].into_iter().zip(zeta) {
            end.record(s.heave, s.pitch, zeta);
        }
        Ok(())
    }
}

/// Largest pitch angle \[rad\] the guard accepts whatever the hull (30°, module docs).
pub const PITCH_ANGLE_LIMIT: f64 = std::f64::consts::PI / 6.0;

/// Factor on the linear (frequency-domain) amplitude beyond which a response counts as growth.
pub const LINEAR_AMPLITUDE_FACTOR: f64 = 10.0;

/// The bounds a run's heave and pitch must stay within (module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MotionBounds {
    /// Heave bound B3 \[m\].
    pub heave: f64,
    /// Pitch bound B5 \[rad\].
    pub pitch: f64,
}

impl MotionBounds {
    /// The bounds for a hull of depth `depth` \[m\] and length `lpp` \[m\] in a wave of amplitude
    /// `wave_amplitude` \[m\], with the frequency-domain amplitudes `linear` = (|ξ3| \[m\],
    /// |ξ5| \[rad\]) of a regular wave if known (module docs).
    pub fn new(depth: f64, lpp: f64, wave_amplitude: f64, linear: Option<[f64; 2]>) -> Self {
        let reach = wave_amplitude.abs() + depth;
        let arm = 0.5 * lpp;
        let (heave, pitch) = match linear {
            Some([h, p]) => (
                (2.0 * reach).min((LINEAR_AMPLITUDE_FACTOR * h).max(reach)),
                (2.0 * reach / arm).min((LINEAR_AMPLITUDE_FACTOR * p).max(reach / arm)),
            ),
            None => (2.0 * reach, 2.0 * reach / arm),
        };
        MotionBounds {
            heave,
            pitch: pitch.min(PITCH_ANGLE_LIMIT),
        }
    }

    /// `Err(SimError::Diverged)` if the sample's heave or pitch is beyond its bound.
    #[inline]
    pub fn check(&self, s: &StepSample) -> Result<(), SimError> {
        let over = |quantity: &'static str, value: f64, bound: f64, unit: &'static str| {
            Err(SimError::Diverged {
                step: s.step,
                time: s.time,
                quantity,
                value,
                bound,
                unit,
            })
        };
        if s.heave.abs() > self.heave {
            return over("heave", s.heave, self.heave, "m");
        }
        if s.pitch.abs() > self.pitch {
            return over("pitch", s.pitch, self.pitch, "rad");
        }
        Ok(())
    }
}

/// Depth of a hull \[m\]: the highest deck edge above the lowest keel point over all stations.
pub fn hull_depth(hull: &hydro_coeffs::hull::Hull) -> f64 {
    let (keel, deck) = hull.vertical_extent();
    (deck - keel).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(heave: f64, pitch: f64) -> StepSample {
        StepSample::at_rest_except(7, 0.7, heave, pitch)
    }

    #[test]
    fn bounds_follow_the_documented_formulas() {
        // D = 11 m, L = 175 m, ζa = 2.625 m (S-175, λ/L 1.2, H/λ 1/40): ζa + D = 13.625 m.
        let b = MotionBounds::new(11.0, 175.0, 2.625, Some([1.43, 0.047]));
        assert_eq!(b.heave, 10.0 * 1.43); // 10|ξ3| lies between ζa + D and 2(ζa + D)
        assert_eq!(b.pitch, 2.0 * 13.625 / 87.5); // 10|ξ5| = 0.47 rad > 2(ζa + D)/(L/2)
        let small = MotionBounds::new(11.0, 175.0, 2.625, Some([0.01, 0.001]));
        assert_eq!((small.heave, small.pitch), (13.625, 13.625 / 87.5));
        let sea = MotionBounds::new(2.0, 10.0, 50.0, None);
        assert_eq!((sea.heave, sea.pitch), (104.0, PITCH_ANGLE_LIMIT));
    }

    #[test]
    fn check_names_quantity_value_and_bound() {
        let b = MotionBounds {
            heave: 1.0,
            pitch: 0.1,
        };
        assert!(b.check(&sample(-1.0, 0.1)).is_ok());
        let e = b.check(&sample(0.5, -0.2)).unwrap_err();
        let text = e.to_string();
        assert!(matches!(
            e,
            SimError::Diverged { quantity: "pitch", value, bound, .. } if value == -0.2 && bound == 0.1
        ));
        assert!(text.contains("t = 0.70 s") && text.contains("pitch") && text.contains("0.1"));
        assert!(b.check(&sample(f64::INFINITY, 0.0)).is_err());
    }
}
