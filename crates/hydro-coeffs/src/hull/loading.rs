//! The loading check of a hull: a ship the heave/pitch model cannot float is refused at load
//! (docs/cli.md, "Loading check"): statically unstable in pitch (GM_L ≤ 0 at the design
//! draft), heavier than its closed volume can carry (mass > ρ · volume up to the deck), or with
//! its centre of gravity outside the hull (LCG outside the stations' x extent, KG below the keel
//! or above the deck).
//!
//! GM_T is not checked: the model has no roll, so a ship unstable in roll still has meaningful
//! heave and pitch equations (it would capsize in reality). Note that a high KG makes GM_T
//! negative long before GM_L: the tanker with KG = 50 m keeps GM_L = +132 m (BM_L = 176 m) and is
//! refused because G is above its deck.

use std::fmt;

use super::Hull;

/// One reason the loading check refuses a hull; the figures are those of the file.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum LoadingProblem {
    /// GM_L = KB + BM_L − KG ≤ 0 at the design draft, even keel \[m\].
    Unstable {
        /// Longitudinal metacentric height \[m\].
        gml: f64,
        /// Height of the centre of buoyancy above the baseline \[m\].
        kb: f64,
        /// Longitudinal metacentric radius \[m\].
        bml: f64,
        /// Height of the centre of gravity above the baseline (`mass.vcg`) \[m\].
        kg: f64,
    },
    /// The mass exceeds ρ times the volume closed by the deck.
    Overweight {
        /// Mass \[kg\].
        mass: f64,
        /// Closed volume up to the deck \[m³\].
        volume: f64,
        /// ρ · volume \[kg\].
        capacity: f64,
    },
    /// LCG outside the stations' x range.
    LcgOutside {
        /// `mass.lcg` \[m from midship, + forward\].
        lcg: f64,
        /// Aftmost station x \[m\].
        aft: f64,
        /// Foremost station x \[m\].
        fwd: f64,
    },
    /// KG below the keel or above the deck.
    KgOutside {
        /// `mass.vcg` \[m above baseline\].
        kg: f64,
        /// Lowest keel point \[m\].
        keel: f64,
        /// Highest deck edge \[m\].
        deck: f64,
    },
}

impl fmt::Display for LoadingProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unstable { gml, kb, bml, kg } => write!(
                f,
                "statically unstable in pitch: GM_L = KB + BM_L − KG = {kb:.3} + {bml:.3} − {kg:.3} \
                 = {gml:.3} m ≤ 0 at the design draft (field `mass.vcg`)"
            ),
            Self::Overweight {
                mass,
                volume,
                capacity,
            } => write!(
                f,
                "heavier than its closed volume can carry: field `mass.mass` = {mass:.6e} kg > ρ · \
                 volume up to the deck = {capacity:.6e} kg ({volume:.6e} m³)"
            ),
            Self::LcgOutside { lcg, aft, fwd } => write!(
                f,
                "centre of gravity outside the hull: field `mass.lcg` = {lcg} m is outside the \
                 stations' extent x = {aft} … {fwd} m"
            ),
            Self::KgOutside { kg, keel, deck } => write!(
                f,
                "centre of gravity outside the hull: field `mass.vcg` = {kg} m is outside keel … \
                 deck z = {keel} … {deck} m"
            ),
        }
    }
}

impl Hull {
    /// The lowest keel point and the highest deck edge over all stations \[m above baseline\].
    pub fn vertical_extent(&self) -> (f64, f64) {
        self.stations
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(k, d), s| {
                (k.min(s.keel_z()), d.max(s.deck_z()))
            })
    }

    /// Every reason the loading check refuses this hull (module docs); empty for a hull the
    /// model can float.
    pub fn loading_problems(&self) -> Vec<LoadingProblem> {
        let mut out = Vec::new();
        let xs = self.stations.iter().map(|s| s.x);
        let (aft, fwd) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
        let lcg = self.mass.lcg;
        if !(aft..=fwd).contains(&lcg) {
            out.push(LoadingProblem::LcgOutside { lcg, aft, fwd });
        }
        let (keel, deck) = self.vertical_extent();
        let kg = self.mass.vcg;
        if !(keel..=deck).contains(&kg) {
            out.push(LoadingProblem::KgOutside { kg, keel, deck });
        }
        // The immersion is clamped at each station's deck, so this is the closed volume.
        let volume = self.hydrostatics_at(deck, 0.0).volume;
        let capacity = self.rho * volume;
        if self.mass.mass > capacity {
            out.push(LoadingProblem::Overweight {
                mass: self.mass.mass,
                volume,
                capacity,
            });
        }
        let h = self.hydrostatics();
        if h.gml <= 0.0 {
            out.push(LoadingProblem::Unstable {
                gml: h.gml,
                kb: h.kb,
                bml: h.bml,
                kg,
            });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::{HullParts, MassProperties, Station};

    /// A box barge 10 m × 2 m beam, 1 m deep, draft 0.5 m: volume to the deck 20 m³, KB 0.25 m,
    /// BM_L = L²/(12 T) = 16.67 m.
    fn barge(mass: f64, lcg: f64, vcg: f64) -> Hull {
        let stations = (0..=4)
            .map(|i| Station {
                x: -5.0 + 2.5 * i as f64,
                points: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]],
            })
            .collect();
        let parts = HullParts {
            name: "barge".into(),
            lpp: 10.0,
            draft: 0.5,
            rho: 1000.0,
            g: 9.81,
            mass: MassProperties {
                mass,
                lcg,
                vcg,
                kyy: 2.5,
            },
            speed: 0.0,
            stations,
        };
        Hull::new(parts, "barge").expect("the barge is a valid hull")
    }

    #[test]
    fn box_barge_figures() {
        assert!(barge(10_000.0, 0.0, 0.5).loading_problems().is_empty());
        // Closed volume exactly 20 m³ (Simpson is exact for a constant section).
        let p = barge(20_001.0, 0.0, 0.5).loading_problems();
        assert!(matches!(p[..], [LoadingProblem::Overweight { volume, .. }]
            if (volume - 20.0).abs() < 1e-12));
        let p = barge(10_000.0, 5.5, 0.5).loading_problems();
        assert!(
            matches!(p[..], [LoadingProblem::LcgOutside { aft, fwd, .. }]
            if aft == -5.0 && fwd == 5.0)
        );
        // KG above the deck and GM_L = 0.25 + 16.667 − 20 < 0: both reported.
        let p = barge(10_000.0, 0.0, 20.0).loading_problems();
        assert_eq!(p.len(), 2, "{p:?}");
        let LoadingProblem::Unstable { gml, .. } = p[1] else {
            panic!("{p:?}")
        };
        assert!((gml - (0.25 + 100.0 / 6.0 - 20.0)).abs() < 1e-9);
        assert!(p[1].to_string().contains("GM_L"));
    }
}
