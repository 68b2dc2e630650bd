//! Hull generators: Journée's Wigley hulls from their formula, the S-175 from the ShipX section
//! table, and the form generator ([`FormParameters`] → [`Hull`], [`design`]) for the paper's
//! tanker and containership, whose offsets are not published.
//!
//! Every hull file in `hulls/` is produced by one of these functions; the integration test
//! `tests/suite/hull_files.rs` regenerates them and checks the committed files are identical.

use super::matching::{Newton2, Target};
use super::{Hull, HullError, HullParts, MassProperties, Station, KNOT};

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
    /// Length L \[m\].
    pub lpp: f64,
    /// Beam B \[m\].
    pub beam: f64,
    /// Draft T \[m\].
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
    /// Pitch radius of gyration \[m\].
    pub kyy: f64,
    /// Default speed \[kn\].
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

pub(super) fn design_err(field: &str, value: f64, reason: &str) -> HullError {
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
pub(super) fn finish_hull(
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
    let parts = HullParts {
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
    let hull = Hull::new(parts, "<design>")?;
    let h = hull.hydrostatics();
    if h.volume <= 0.0 {
        return Err(HullError::NoDisplacement {
            file: "<design>".into(),
            draft,
        });
    }
    let mut parts = hull.into_parts();
    parts.mass.mass = h.displacement;
    parts.mass.lcg = lcg.unwrap_or(if h.lcb.abs() < 1e-12 * lpp {
        0.0
    } else {
        h.lcb
    });
    Hull::new(parts, "<design>")
}

/// Declares the parameter struct of a hull generator (a TOML file with these field names,
/// unknown fields rejected): its own fields, then the ones every generated hull shares (ρ, g, KG,
/// k_yy, LCG, speed). It also writes `check_loading`, the check of the shared fields, and `finish`,
/// which turns stations into the hull (mass = ρ∇, LCG = the given one or the LCB).
macro_rules! hull_parameters {
    ($(#[$meta:meta])* pub struct $name:ident { $($(#[$fmeta:meta])* pub $field:ident: $ty:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            $($(#[$fmeta])* pub $field: $ty,)*
            /// Water density [kg/m³] (default 1025).
            #[serde(default = "crate::hull::design::default_rho")]
            pub rho: f64,
            /// Gravitational acceleration [m/s²] (default 9.81).
            #[serde(default = "crate::hull::design::default_g")]
            pub g: f64,
            /// KG [m above baseline].
            pub vcg: f64,
            /// Pitch radius of gyration about G \[m\].
            pub kyy: f64,
            /// LCG [m from midship, + forward]; absent: the LCB of the resulting hull.
            #[serde(default)]
            pub lcg: Option<f64>,
            /// Default speed \[kn\].
            #[serde(default)]
            pub speed_knots: f64,
        }

        impl $name {
            /// Checks the shared fields: ρ, g, k_yy > 0; KG, LCG and speed finite.
            fn check_loading(&self) -> Result<(), $crate::hull::HullError> {
                for (field, v) in [("rho", self.rho), ("g", self.g), ("kyy", self.kyy)] {
                    if !(v.is_finite() && v > 0.0) {
                        return Err($crate::hull::design::design_err(field, v, "must be a finite number > 0"));
                    }
                }
                for (field, v) in [
                    ("vcg", self.vcg),
                    ("lcg", self.lcg.unwrap_or(0.0)),
                    ("speed_knots", self.speed_knots),
                ] {
                    if !v.is_finite() {
                        return Err($crate::hull::design::design_err(field, v, "must be a finite number"));
                    }
                }
                Ok(())
            }

            /// The hull of `stations` with these particulars, LCG `lcg` (`None`: the LCB).
            fn finish(
                &self,
                lcg: Option<f64>,
                stations: Vec<$crate::hull::Station>,
            ) -> Result<$crate::hull::Hull, $crate::hull::HullError> {
                $crate::hull::design::finish_hull(
                    &self.name,
                    self.lpp,
                    self.draft,
                    self.rho,
                    self.g,
                    self.vcg,
                    self.kyy,
                    lcg,
                    self.speed_knots,
                    stations,
                )
            }
        }
    };
}
pub(super) use hull_parameters;

/// Particulars of the S-175 used with its ShipX offsets (validation README §2b).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionTableParameters {
    /// Hull name.
    pub name: String,
    /// Lpp \[m\].
    pub lpp: f64,
    /// Design draft \[m\].
    pub draft: f64,
    /// Water density [kg/m³].
    pub rho: f64,
    /// LCG [m from midship, + fwd]; `None`: the LCB of the offsets.
    pub lcg: Option<f64>,
    /// KG [m above baseline].
    pub vcg: f64,
    /// Pitch radius of gyration \[m\].
    pub kyy: f64,
    /// Default speed \[kn\].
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

// ---------------------------------------------------------------------------------------------
// Form generator for the paper's ships
// ---------------------------------------------------------------------------------------------

pub(crate) fn default_rho() -> f64 {
    super::DEFAULT_RHO
}
pub(crate) fn default_g() -> f64 {
    super::DEFAULT_G
}
fn default_end_sigma() -> f64 {
    0.6
}
fn default_flare_extent() -> f64 {
    0.3
}
fn default_stations() -> usize {
    41
}
fn default_points_below() -> usize {
    32
}
fn default_points_above() -> usize {
    8
}

hull_parameters! {
    /// Form parameters of a generated hull (the `--params` file of `shipsim hull design`, TOML with
    /// these field names; unknown fields are rejected).
    ///
    /// The generator ([`design`]) builds, for ξ = 2x/Lpp ∈ [−1, 1]:
    /// * a **sectional-area curve** s(ξ) = a(x)/A_M: 1 over the parallel middle body |ξ| ≤ p_m, and
    ///   `1 − t^{p}` beyond it, t = (|ξ| − p_m)/(1 − p_m), with separate exponents p_f (fore body) and
    ///   p_a (aft body). p_f and p_a are **solved** (2-D Newton on the discretised hull's own
    ///   hydrostatics) so that ∇ and LCB hit `volume` and `lcb`;
    /// * a **section area coefficient** σ(s) = σ_e + (C_M − σ_e)·s (σ_e = `end_section_coefficient`),
    ///   which fixes the waterline half-breadth y_w = (B/2)·s·C_M/σ(s) ≤ B/2 (so the waterplane is
    ///   fuller than the area curve, and the beam is B wherever s = 1);
    /// * **sections** below the waterline as quarter superellipses `((T − z)/T)^n + (y/y_w)^n = 1`
    ///   (flat bottom at the keel, vertical side at the waterline), n solved per station so that the
    ///   polygon of the offsets has exactly the area s·C_M·B·T (n = 2: semicircle-like; n → ∞: box;
    ///   n = 1: V section);
    /// * **sides above the waterline** flared outward by φ(x) from the vertical up to the deck
    ///   (`depth`): φ = φ_end·√(1 − d/(extent·Lpp)) within `extent·Lpp` of each end (d the distance
    ///   from the end perpendicular), vertical elsewhere; the half-breadth is capped at B/2.
    ///
    /// Lengths in metres, x from midship positive forward, angles in degrees.
    pub struct FormParameters {
        /// Ship name.
        pub name: String,
        /// Length between perpendiculars \[m\]; stations run from −Lpp/2 (AP) to +Lpp/2 (FP).
        pub lpp: f64,
        /// Moulded beam B \[m\].
        pub beam: f64,
        /// Design draft T \[m\] (even keel, flat keel at z = 0).
        pub draft: f64,
        /// Deck height above the baseline \[m\] (> T).
        pub depth: f64,
        /// Target displaced volume ∇ at the design draft \[m³\].
        pub volume: f64,
        /// Target LCB [m from midship, + forward].
        pub lcb: f64,
        /// Midship section coefficient C_M (0.5 < C_M < 1).
        pub midship_coefficient: f64,
        /// Length of the parallel middle body as a fraction of Lpp (centred on midship; default 0).
        #[serde(default)]
        pub parallel_midbody: f64,
        /// Section area coefficient σ_e at the ends (0.5 < σ_e ≤ C_M; default 0.6).
        #[serde(default = "default_end_sigma")]
        pub end_section_coefficient: f64,
        /// Flare angle from the vertical at the forward perpendicular \[deg\] (default 0).
        #[serde(default)]
        pub bow_flare_deg: f64,
        /// Flare angle from the vertical at the aft perpendicular \[deg\] (default 0).
        #[serde(default)]
        pub stern_flare_deg: f64,
        /// Length over which the flare acts at each end, fraction of Lpp (default 0.3).
        #[serde(default = "default_flare_extent")]
        pub flare_extent: f64,
        /// Height above the design waterline over which the side turns smoothly (tangent-continuous,
        /// quadratic) from vertical into the flare angle, as a fraction of the freeboard `depth − T`
        /// (default 0: the flare starts with a knuckle at the waterline). A knuckle makes the
        /// wetted-surface restoring force contain a `z|z|` term that is first order in the wave
        /// amplitude; a smooth onset keeps the small-amplitude limit linear, as on a real flared bow.
        #[serde(default)]
        pub flare_onset: f64,
        /// Number of stations, uniform from AP to FP (default 41; odd for Simpson's rule).
        #[serde(default = "default_stations")]
        pub stations: usize,
        /// Offset points per station below the waterline (default 32).
        #[serde(default = "default_points_below")]
        pub points_below: usize,
        /// Offset points per station above the waterline (default 8).
        #[serde(default = "default_points_above")]
        pub points_above: usize,
    }
}

impl FormParameters {
    /// Parse form parameters from TOML text; `file` names the source in errors.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, HullError> {
        super::file::parse_toml(text, file)
    }

    /// Read form parameters from a TOML file.
    pub fn from_toml_file(path: &std::path::Path) -> Result<Self, HullError> {
        let (text, file) = super::file::read_text(path)?;
        Self::from_toml_str(&text, &file)
    }

    /// Serialise to TOML (the parameter-file format).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    fn check(&self) -> Result<(), HullError> {
        let pos = |field: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(design_err(field, v, "must be a finite number > 0"))
            }
        };
        pos("lpp", self.lpp)?;
        pos("beam", self.beam)?;
        pos("draft", self.draft)?;
        pos("volume", self.volume)?;
        self.check_loading()?;
        if !(self.depth.is_finite() && self.depth > self.draft) {
            return Err(design_err("depth", self.depth, "must exceed the draft"));
        }
        let cm = self.midship_coefficient;
        if !(cm > 0.5 && cm < 1.0) {
            return Err(design_err(
                "midship_coefficient",
                cm,
                "must lie in (0.5, 1)",
            ));
        }
        let se = self.end_section_coefficient;
        if !(se > 0.5 && se <= cm) {
            return Err(design_err(
                "end_section_coefficient",
                se,
                "must lie in (0.5, midship_coefficient]",
            ));
        }
        if !(self.parallel_midbody >= 0.0 && self.parallel_midbody < 0.9) {
            return Err(design_err(
                "parallel_midbody",
                self.parallel_midbody,
                "must lie in [0, 0.9)",
            ));
        }
        for (f, v) in [
            ("bow_flare_deg", self.bow_flare_deg),
            ("stern_flare_deg", self.stern_flare_deg),
        ] {
            if !(0.0..60.0).contains(&v) {
                return Err(design_err(f, v, "must lie in [0, 60) degrees"));
            }
        }
        if !(0.0..=1.0).contains(&self.flare_onset) {
            return Err(design_err(
                "flare_onset",
                self.flare_onset,
                "must lie in [0, 1] (fraction of the freeboard)",
            ));
        }
        if !(self.flare_extent > 0.0 && self.flare_extent <= 0.5) {
            return Err(design_err(
                "flare_extent",
                self.flare_extent,
                "must lie in (0, 0.5]",
            ));
        }
        for (field, count, least) in [
            ("stations", self.stations, 5),
            ("points_below", self.points_below, 4),
            ("points_above", self.points_above, 1),
        ] {
            if count < least {
                return Err(design_err(
                    field,
                    count as f64,
                    &format!("at least {least}"),
                ));
            }
        }
        if !self.lcb.is_finite() {
            return Err(design_err("lcb", self.lcb, "must be a finite number"));
        }
        let cb = self.volume / (self.lpp * self.beam * self.draft);
        let cp = cb / cm;
        if !(cp > self.parallel_midbody + 0.3 * (1.0 - self.parallel_midbody) && cp < 0.99) {
            return Err(design_err(
                "volume",
                self.volume,
                &format!("prismatic coefficient {cp:.4} = volume/(C_M·Lpp·B·T) not reachable with this parallel_midbody"),
            ));
        }
        Ok(())
    }
}

/// Quarter-superellipse section points (keel → waterline, `count` points) for half-breadth `yw`,
/// draft `t`, exponent `n`.
fn superellipse_points(yw: f64, t: f64, n: f64, count: usize, out: &mut Vec<[f64; 2]>) {
    out.clear();
    for k in 0..count {
        // θ from 0 (keel) to π/2 (waterline), clustered at both ends where the shape turns.
        let u = k as f64 / (count - 1) as f64;
        let theta = std::f64::consts::FRAC_PI_2 * (0.5 - 0.5 * (std::f64::consts::PI * u).cos());
        let (s, c) = theta.sin_cos();
        let y = if k == 0 {
            0.0
        } else {
            yw * s.max(0.0).powf(2.0 / n)
        };
        let z = if k == count - 1 {
            t
        } else {
            t * (1.0 - c.max(0.0).powf(2.0 / n))
        };
        out.push([y, z]);
    }
}

/// Polygon area of a half section closed along the waterline and the centreline (×2 for both sides).
fn section_area(points: &[[f64; 2]]) -> f64 {
    let top = points[points.len() - 1][1];
    let mut a2 = 0.0;
    for w in points.windows(2) {
        a2 += w[0][0] * w[1][1] - w[1][0] * w[0][1];
    }
    let last = points[points.len() - 1];
    a2 += last[0] * top; // to (0, top)
    a2 // full section area (2 × half = 2 × a2/2)
}

/// Sectional-area ratio s(ξ) of the form generator.
fn area_ratio(xi: f64, pm: f64, pf: f64, pa: f64) -> f64 {
    let a = xi.abs();
    if a <= pm {
        return 1.0;
    }
    let t = ((a - pm) / (1.0 - pm)).min(1.0);
    let p = if xi > 0.0 { pf } else { pa };
    (1.0 - t.powf(p)).max(0.0)
}

/// Build the stations for given area-curve exponents.
fn build_stations(fp: &FormParameters, pf: f64, pa: f64) -> Vec<Station> {
    let (l, b, t, d) = (fp.lpp, fp.beam, fp.draft, fp.depth);
    let cm = fp.midship_coefficient;
    let se = fp.end_section_coefficient;
    let mut stations = Vec::with_capacity(fp.stations);
    let mut buf = Vec::new();
    for i in 0..fp.stations {
        let xi = -1.0 + 2.0 * i as f64 / (fp.stations - 1) as f64;
        let x = 0.5 * l * xi;
        let s = area_ratio(xi, fp.parallel_midbody, pf, pa);
        let sigma = se + (cm - se) * s;
        let yw = (0.5 * b * s * cm / sigma).min(0.5 * b);
        let target = s * cm * b * t;
        let mut points = if yw <= 0.0 || target <= 0.0 {
            (0..fp.points_below)
                .map(|k| [0.0, t * k as f64 / (fp.points_below - 1) as f64])
                .collect()
        } else {
            // Bisection on ln n: the polygon area grows monotonically with n.
            let (mut lo, mut hi) = (0.0f64, 8.0f64); // n from 1 to e^8
            superellipse_points(yw, t, hi.exp(), fp.points_below, &mut buf);
            if section_area(&buf) < target {
                lo = hi; // fullest shape available
            }
            for _ in 0..80 {
                if hi - lo < 1e-13 {
                    break;
                }
                let mid = 0.5 * (lo + hi);
                superellipse_points(yw, t, mid.exp(), fp.points_below, &mut buf);
                if section_area(&buf) < target {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            superellipse_points(yw, t, (0.5 * (lo + hi)).exp(), fp.points_below, &mut buf);
            buf.clone()
        };
        // Flare above the waterline.
        let dist_fp = 0.5 * l - x;
        let dist_ap = x + 0.5 * l;
        let zone = fp.flare_extent * l;
        let phi_deg = if dist_fp < zone && x > 0.0 {
            fp.bow_flare_deg * (1.0 - dist_fp / zone).max(0.0).sqrt()
        } else if dist_ap < zone && x < 0.0 {
            fp.stern_flare_deg * (1.0 - dist_ap / zone).max(0.0).sqrt()
        } else {
            0.0
        };
        let tan_phi = phi_deg.to_radians().tan();
        let y_wl = points[points.len() - 1][0];
        // Height above the waterline over which the side turns from vertical into the flare
        // angle (tangent-continuous quadratic onset); 0 = a knuckle at the waterline.
        let onset = fp.flare_onset * (d - t);
        for k in 1..=fp.points_above {
            // With a smooth onset the points are graded quadratically towards the waterline so
            // that the polygon follows the vertical tangent there (no slope jump at z = T).
            let s = k as f64 / fp.points_above as f64;
            let dz = if onset > 0.0 {
                (d - t) * s * s
            } else {
                (d - t) * s
            };
            let z = t + dz;
            let out = if dz < onset {
                tan_phi * dz * dz / (2.0 * onset)
            } else {
                tan_phi * (dz - 0.5 * onset)
            };
            let y = (y_wl + out).min(0.5 * b).max(y_wl);
            points.push([y, z]);
        }
        // Remove accidental duplicates (e.g. a zero-width station's coincident points).
        points.dedup();
        stations.push(Station { x, points });
    }
    stations
}

/// Generate a hull from form parameters (see [`FormParameters`] for the construction): Lpp, B, T
/// exact by construction; ∇ and LCB matched to 1e-10 relative by a damped 2-D Newton iteration
/// on the area-curve exponents; mass = ρ∇ of the result, LCG = `lcg` or the LCB.
pub fn design(fp: &FormParameters) -> Result<Hull, HullError> {
    fp.check()?;
    let build =
        |u: [f64; 2], lcg: Option<f64>| fp.finish(lcg, build_stations(fp, u[0].exp(), u[1].exp()));
    let cp = fp.volume / (fp.midship_coefficient * fp.lpp * fp.beam * fp.draft);
    let q = ((cp - fp.parallel_midbody) / (1.0 - fp.parallel_midbody)).clamp(0.3, 0.98);
    // Continuous estimate p/(p+1) = q for both ends; iterate in u = ln p.
    let start = [(q / (1.0 - q)).ln(); 2];
    let target = Target::new(fp.volume, fp.lcb, fp.lpp);
    let solve = Newton2::new(1e-6, 0.5, (-3.0, 4.0));
    match solve.run(start, |u| target.residual(&build(u, Some(0.0))?))? {
        Ok(u) => build(u, fp.lcg),
        Err(u) => Err(design_err(
            "volume",
            fp.volume,
            &format!(
                "area-curve exponents did not converge to volume {} m3 and lcb {} m (last p_f = {:.4}, p_a = {:.4})",
                fp.volume,
                fp.lcb,
                u[0].exp(),
                u[1].exp()
            ),
        )),
    }
}
