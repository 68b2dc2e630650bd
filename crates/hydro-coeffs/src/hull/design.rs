//! Hull generators: Journée's Wigley hulls from their formula, the S-175 from the ShipX section
//! table, and the form generator ([`FormParameters`] → [`Hull`], [`design`]) for the paper's
//! tanker and containership, whose offsets are not published.
//!
//! Every hull file in `hulls/` is produced by one of these functions; the integration test
//! `tests/hull_files.rs` regenerates them and checks the committed files are identical.

use super::{Hull, HullError, MassProperties, Station, KNOT};

/// Journée's (1992) Wigley hull formula, half-breadth over B/2:
/// `η = (1 − ζ²)(1 − ξ²)(1 + 0.2ξ²) + α ζ²(1 − ζ⁸)(1 − ξ²)⁴` with ξ = 2x/L and ζ = z/T, z ≤ 0
/// measured down from the waterline (ζ ∈ [−1, 0]). α = 1: Wigley I/II; α = 0: Wigley III/IV.
pub fn wigley_eta(alpha: f64, xi: f64, zeta: f64) -> f64 {
    let a = 1.0 - xi * xi;
    let z2 = zeta * zeta;
    (1.0 - z2) * a * (1.0 + 0.2 * xi * xi) + alpha * z2 * (1.0 - z2.powi(4)) * a.powi(4)
}

/// Parameters of a Wigley hull file (see [`wigley`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WigleyParameters {
    /// Hull name.
    pub name: String,
    /// α of the formula (1: Wigley I/II, 0: Wigley III/IV).
    pub alpha: f64,
    /// Length L [m].
    pub lpp: f64,
    /// Beam B [m].
    pub beam: f64,
    /// Draft T [m].
    pub draft: f64,
    /// Number of stations (uniform from −L/2 to L/2); odd so that Simpson's rule applies evenly.
    pub stations: usize,
    /// Number of intervals of the offsets below the waterline (uniform in z).
    pub intervals_below: usize,
    /// Height of the deck above the baseline as a multiple of T (sides wall-sided above z = T).
    pub depth_over_draft: f64,
    /// Number of intervals above the waterline.
    pub intervals_above: usize,
    /// Water density [kg/m³] (fresh water 1000 for the Delft tank).
    pub rho: f64,
    /// KG [m above baseline] (not published; taken as T).
    pub vcg: f64,
    /// Pitch radius of gyration [m].
    pub kyy: f64,
    /// Default speed [kn].
    pub speed_knots: f64,
}

impl WigleyParameters {
    /// Journée's Wigley model (L = 3 m, B = 0.3 m, T = 0.1875 m, k_yy = 0.25 L, fresh water,
    /// LCG midship) with the given α; KG = T (not published, README §1a: it changes C55 by ~0.1%);
    /// default speed Fn = 0.3; 31 stations, 48 intervals below and 4 above the waterline, deck
    /// at 1.5 T.
    pub fn journee(name: &str, alpha: f64) -> Self {
        let lpp = 3.0;
        let g = super::DEFAULT_G;
        WigleyParameters {
            name: name.to_string(),
            alpha,
            lpp,
            beam: 0.3,
            draft: 0.1875,
            stations: 31,
            intervals_below: 48,
            depth_over_draft: 1.5,
            intervals_above: 4,
            rho: 1000.0,
            vcg: 0.1875,
            kyy: 0.75,
            speed_knots: 0.3 * (g * lpp).sqrt() / KNOT,
        }
    }
}

fn design_err(field: &str, value: f64, reason: &str) -> HullError {
    HullError::Design {
        file: "<design>".into(),
        field: field.into(),
        value,
        reason: reason.into(),
    }
}

/// A Wigley hull sampled from [`wigley_eta`]: stations uniform in x, offsets uniform in z from the
/// keel to the waterline, then wall-sided (the waterline half-breadth) up to the deck. Mass = ρ∇
/// of the sampled offsets, LCG = LCB (midship by symmetry).
pub fn wigley(p: &WigleyParameters) -> Result<Hull, HullError> {
    if p.stations < 3 || p.intervals_below < 1 {
        return Err(design_err(
            "stations",
            p.stations as f64,
            "need >= 3 stations and >= 1 interval below the waterline",
        ));
    }
    if p.depth_over_draft.is_nan() || p.depth_over_draft < 1.0 {
        return Err(design_err(
            "depth_over_draft",
            p.depth_over_draft,
            "deck must be at or above the waterline",
        ));
    }
    let (l, b, t) = (p.lpp, p.beam, p.draft);
    let mut stations = Vec::with_capacity(p.stations);
    for i in 0..p.stations {
        let xi = -1.0 + 2.0 * i as f64 / (p.stations - 1) as f64;
        let x = 0.5 * l * xi;
        let mut points = Vec::new();
        for k in 0..=p.intervals_below {
            let zeta = -1.0 + k as f64 / p.intervals_below as f64;
            let y = 0.5 * b * wigley_eta(p.alpha, xi, zeta).max(0.0);
            points.push([if k == 0 { 0.0 } else { y }, t * (1.0 + zeta)]);
        }
        let y_wl = points[points.len() - 1][0];
        if p.depth_over_draft > 1.0 {
            for k in 1..=p.intervals_above.max(1) {
                let z =
                    t + (p.depth_over_draft - 1.0) * t * k as f64 / p.intervals_above.max(1) as f64;
                points.push([y_wl, z]);
            }
        }
        stations.push(Station { x, points });
    }
    finish_hull(
        &p.name,
        l,
        t,
        p.rho,
        super::DEFAULT_G,
        p.vcg,
        p.kyy,
        None,
        p.speed_knots,
        stations,
    )
}

/// Build a hull with mass = ρ∇ at the design draft and LCG = `lcg` or the LCB, then validate it.
#[allow(clippy::too_many_arguments)]
fn finish_hull(
    name: &str,
    lpp: f64,
    draft: f64,
    rho: f64,
    g: f64,
    vcg: f64,
    kyy: f64,
    lcg: Option<f64>,
    speed_knots: f64,
    stations: Vec<Station>,
) -> Result<Hull, HullError> {
    let mut hull = Hull {
        name: name.to_string(),
        lpp,
        draft,
        rho,
        g,
        mass: MassProperties {
            mass: 1.0,
            lcg: 0.0,
            vcg,
            kyy,
        },
        speed: speed_knots * KNOT,
        stations,
    };
    hull.validate("<design>")?;
    let h = hull.hydrostatics();
    if h.volume <= 0.0 {
        return Err(HullError::NoDisplacement {
            file: "<design>".into(),
            draft,
        });
    }
    hull.mass.mass = h.displacement;
    hull.mass.lcg = lcg.unwrap_or(if h.lcb.abs() < 1e-12 * lpp {
        0.0
    } else {
        h.lcb
    });
    Ok(hull)
}

/// Particulars of the S-175 used with its ShipX offsets (validation README §2b).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionTableParameters {
    /// Hull name.
    pub name: String,
    /// Lpp [m].
    pub lpp: f64,
    /// Design draft [m].
    pub draft: f64,
    /// Water density [kg/m³].
    pub rho: f64,
    /// LCG [m from midship, + fwd]; `None`: the LCB of the offsets.
    pub lcg: Option<f64>,
    /// KG [m above baseline].
    pub vcg: f64,
    /// Pitch radius of gyration [m].
    pub kyy: f64,
    /// Default speed [kn].
    pub speed_knots: f64,
}

impl SectionTableParameters {
    /// The S-175 particulars of the VERES run: Lpp 175 m, T 9.5 m, ρ 1025, KG 9.55 m, k_yy 42 m,
    /// LCG 2.55 m aft of midship, default speed 20 kn.
    pub fn s175() -> Self {
        SectionTableParameters {
            name: "S-175 containership (ShipX offsets)".into(),
            lpp: 175.0,
            draft: 9.5,
            rho: 1025.0,
            lcg: Some(-2.55),
            vcg: 9.55,
            kyy: 42.0,
            speed_knots: 20.0,
        }
    }
}

/// Hull from a section table CSV with the columns of `s175_offsets_shipx_mgf.csv`
/// (`section_id, x_from_midship, x_from_AP, point_index, y, z`; z above baseline, any point
/// order within a section). Points are sorted keel → deck by z (ties: by point index, reversed
/// if the file runs deck → keel) and stations by x. `file` names the source in errors.
pub fn hull_from_section_table(
    text: &str,
    file: &str,
    p: &SectionTableParameters,
) -> Result<Hull, HullError> {
    let mut rows: Vec<(String, f64, usize, f64, f64)> = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let c: Vec<&str> = line.split(',').map(str::trim).collect();
        let err = |field: &str, value: &str, reason: &str| HullError::Csv {
            file: file.into(),
            line: i + 1,
            field: field.into(),
            value: value.into(),
            reason: reason.into(),
        };
        if c.len() != 6 {
            return Err(err("row", line, "expected 6 columns"));
        }
        let num = |k: usize, name: &str| -> Result<f64, HullError> {
            c[k].parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| err(name, c[k], "not a finite number"))
        };
        let x = num(1, "x_from_midship")?;
        let idx = c[3]
            .parse::<usize>()
            .map_err(|_| err("point_index", c[3], "not an integer"))?;
        rows.push((c[0].to_string(), x, idx, num(4, "y")?, num(5, "z")?));
    }
    let mut ids: Vec<(String, f64)> = Vec::new();
    for r in &rows {
        if !ids.iter().any(|(id, _)| *id == r.0) {
            ids.push((r.0.clone(), r.1));
        }
    }
    ids.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut stations = Vec::new();
    for (id, x) in ids {
        let mut pts: Vec<(usize, f64, f64)> = rows
            .iter()
            .filter(|r| r.0 == id)
            .map(|r| (r.2, r.3, r.4))
            .collect();
        pts.sort_by_key(|q| q.0);
        if pts.first().map(|q| q.2) > pts.last().map(|q| q.2) {
            pts.reverse();
        }
        let points = pts.into_iter().map(|(_, y, z)| [y, z]).collect();
        stations.push(Station {
            x: if x == 0.0 { 0.0 } else { x },
            points,
        });
    }
    finish_hull(
        &p.name,
        p.lpp,
        p.draft,
        p.rho,
        super::DEFAULT_G,
        p.vcg,
        p.kyy,
        p.lcg,
        p.speed_knots,
        stations,
    )
}
