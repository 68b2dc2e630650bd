//! Transformation of a real hull's lines to new main particulars ([`TransformParameters`] →
//! [`Hull`], [`transform`]): the S-175's offsets to the paper's Table 1 containership.
//!
//! 1. **Scale** x by L/L₀ (from midship), y by B/B₀ (B₀ the source's largest waterline beam),
//!    z by T/T₀ (the whole section, above water too: bulb, transom and flare keep their shape).
//! 2. **Shift the sectional-area curve** (a Lackenby-type transformation): every station keeps its
//!    section and moves along the hull, in the fore body to u' = u + c_f·u(1 − u) and in the aft
//!    body to u' = u − c_a·|u|(1 − |u|), with u = 2x/L ∈ [−1, 1]; stations beyond the
//!    perpendiculars (|u| > 1, e.g. a transom overhang) do not move. Midship and both
//!    perpendiculars stay fixed, so L and the midship section are unchanged; c > 0 moves stations
//!    towards the end and fills that body (raises C_P there), c < 0 fines it. Lackenby's (1950)
//!    shift δu = c(1 − u) leaves the area curve's shape near the ends as it is and creates a
//!    parallel middle body; the shape function u(1 − u) used here needs no parallel body, keeps
//!    the curve continuous at midship and the mapping monotone (|c| < 1). c_f and c_a are
//!    **solved** by a 2-D Newton iteration on the transformed hull's own hydrostatics (the
//!    library's exact polygon areas and Simpson's rule) so that ∇ and LCB equal the targets to
//!    1e-10.
//! 3. **Deck**: the source offsets end at their highest point; each station is continued above it
//!    along the slope of its last segment (the local flare), capped at B/2, then vertically up to
//!    `depth`.
//!
//! Mass = ρ∇ of the result; LCG = `lcg` or the LCB.

use super::design::{design_err, hull_parameters};
use super::matching::{Newton2, Target};
use super::{Hull, HullError, Station};

hull_parameters! {
    /// Parameters of [`transform`] (the `--params` file of `shipsim hull transform`; TOML with these
    /// field names, unknown fields rejected). Lengths in metres, x from midship positive forward.
    pub struct TransformParameters {
        /// Name of the transformed hull.
        pub name: String,
        /// Target length between perpendiculars L \[m\] (x scaled by L/L₀).
        pub lpp: f64,
        /// Target largest waterline beam B \[m\] (y scaled by B/B₀).
        pub beam: f64,
        /// Target design draft T \[m\], even keel (z scaled by T/T₀).
        pub draft: f64,
        /// Target displaced volume ∇ at the design draft \[m³\] (reached by the area-curve shift).
        pub volume: f64,
        /// Target LCB [m from midship, + forward] (reached by the area-curve shift).
        pub lcb: f64,
        /// Deck height above the baseline after scaling \[m\] (≥ the scaled source's highest point).
        pub depth: f64,
    }
}

impl TransformParameters {
    /// Parse transformation parameters from TOML text (e.g. `hulls/design/containership-real.toml`);
    /// `file` names the source in errors.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, HullError> {
        super::file::parse_toml(text, file)
    }

    fn check(&self) -> Result<(), HullError> {
        for (field, v) in [
            ("lpp", self.lpp),
            ("beam", self.beam),
            ("draft", self.draft),
            ("depth", self.depth),
            ("volume", self.volume),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(design_err(field, v, "must be a finite number > 0"));
            }
        }
        if !self.lcb.is_finite() {
            return Err(design_err("lcb", self.lcb, "must be a finite number"));
        }
        self.check_loading()
    }
}

/// Station position after the area-curve shift with coefficients `c = [c_f, c_a]` (module doc).
fn shifted_x(x: f64, half: f64, c: [f64; 2]) -> f64 {
    let u = x / half;
    let a = u.abs();
    if a >= 1.0 {
        return x;
    }
    let du = if u > 0.0 { c[0] } else { -c[1] } * a * (1.0 - a);
    (u + du) * half
}

/// The source scaled to the target L, B, T and continued up to the deck (steps 1 and 3).
fn scaled_stations(source: &Hull, p: &TransformParameters) -> Result<Vec<Station>, HullError> {
    let b0 = source.hydrostatics().beam;
    if b0.is_nan() || b0 <= 0.0 {
        return Err(design_err(
            "beam",
            b0,
            "the source hull has no waterline beam at its design draft",
        ));
    }
    let (sx, sy, sz) = (p.lpp / source.lpp, p.beam / b0, p.draft / source.draft);
    let y_cap = 0.5 * p.beam;
    let mut out = Vec::with_capacity(source.stations.len());
    for st in &source.stations {
        let mut pts: Vec<[f64; 2]> = st.points.iter().map(|q| [q[0] * sy, q[1] * sz]).collect();
        let top = pts[pts.len() - 1];
        if top[1] > p.depth + 1e-9 {
            return Err(design_err(
                "depth",
                p.depth,
                &format!(
                    "below the scaled source's highest offset {:.4} m (station x = {} m)",
                    top[1], st.x
                ),
            ));
        }
        if top[1] < p.depth {
            let prev = pts[pts.len() - 2];
            let dz = top[1] - prev[1];
            let slope = if dz > 0.0 {
                ((top[0] - prev[0]) / dz).max(0.0)
            } else {
                0.0
            };
            let y_deck = top[0] + slope * (p.depth - top[1]);
            if y_deck > y_cap && top[0] < y_cap {
                pts.push([y_cap, top[1] + (y_cap - top[0]) / slope]);
            }
            pts.push([y_deck.min(y_cap.max(top[0])), p.depth]);
        }
        pts.dedup();
        out.push(Station {
            x: st.x * sx,
            points: pts,
        });
    }
    Ok(out)
}

/// Transforms `source` (a hull with real lines, e.g. the S-175) to the particulars in `p` (module
/// doc): L, B, T exact by scaling, ∇ and LCB matched to 1e-10 relative by the area-curve shift,
/// mass = ρ∇, LCG = `p.lcg` or the LCB. Fails with [`HullError::Design`] on bad parameters or if
/// the shift cannot reach the targets with a monotone station mapping (|c| < 0.9).
pub fn transform(source: &Hull, p: &TransformParameters) -> Result<Hull, HullError> {
    p.check()?;
    let scaled = scaled_stations(source, p)?;
    let half = 0.5 * p.lpp;
    let build = |c: [f64; 2], lcg: Option<f64>| {
        let stations = scaled
            .iter()
            .map(|st| Station {
                x: shifted_x(st.x, half, c),
                points: st.points.clone(),
            })
            .collect();
        p.finish(lcg, stations)
    };
    let target = Target::new(p.volume, p.lcb, p.lpp);
    let solve = Newton2::new(1e-7, 0.2, (-0.9, 0.9));
    match solve.run([0.0, 0.0], |c| target.residual(&build(c, Some(0.0))?))? {
        Ok(c) => build(c, p.lcg),
        Err(c) => Err(design_err(
            "volume",
            p.volume,
            &format!(
                "the area-curve shift did not reach volume {} m3 and lcb {} m with |c| < 0.9 (last c_f = {:.4}, c_a = {:.4})",
                p.volume, p.lcb, c[0], c[1]
            ),
        )),
    }
}

/// The shift coefficients `[c_f, c_a]` that map the stations of the scaled `source` onto those of
/// `hull` (the fore and aft station nearest u = ±½), for reporting; `None` if the station counts
/// differ.
pub fn shift_coefficients(source: &Hull, hull: &Hull) -> Option<[f64; 2]> {
    if source.stations.len() != hull.stations.len() {
        return None;
    }
    let sx = hull.lpp / source.lpp;
    let half = 0.5 * hull.lpp;
    let mut best = [(f64::INFINITY, f64::NAN); 2];
    for (a, b) in source.stations.iter().zip(&hull.stations) {
        let u = a.x * sx / half;
        let v = b.x / half;
        let w = u.abs() * (1.0 - u.abs());
        if u.abs() >= 1.0 || w <= 0.0 {
            continue;
        }
        let k = usize::from(u < 0.0);
        let d = (u.abs() - 0.5).abs();
        if d < best[k].0 {
            best[k] = (d, (v.abs() - u.abs()) / w);
        }
    }
    Some([best[0].1, best[1].1])
}
