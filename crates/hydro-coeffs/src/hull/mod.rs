//! Hull geometry: stations of offsets, the TOML hull file, offsets CSV, hydrostatics at any draft and
//! trim, and the form generator for the paper's ships.
//!
//! Coordinates in a hull file: `x` in metres from midship (Lpp/2), positive forward; offsets are
//! `(y, z)` with `y` the half-breadth (≥ 0) and `z` the height above the baseline (keel), ordered
//! along the girth from the keel (or the lowest point) up to the deck. The design waterline is at
//! `z = draft`.
//!
//! The file format is described in `docs/hull-format.md`. Submodules:
//! * [`hydrostatics`]: [`Hydrostatics`] at any draft and trim, the equilibrium solver and the
//!   quadrature rules used along the hull;
//! * [`design`]: the Wigley formula hulls and the form generator ([`design::FormParameters`] →
//!   [`Hull`]) for the paper's tanker and containership;
//! * [`transform`]: real lines (the S-175's) scaled and their area curve shifted to new main
//!   particulars ([`transform::TransformParameters`] → [`Hull`]).
//!

pub mod design;
mod file;
pub mod hydrostatics;
pub mod loading;
mod matching;
mod offsets;
pub mod transform;

use std::fmt;

use thiserror::Error;

pub use hydrostatics::{
    simpson_uneven, simpson_weights, Equilibrium, Hydrostatics, SectionProperties,
};
pub use loading::LoadingProblem;
pub use offsets::{parse_offsets_csv, read_offsets_csv};

/// Metres per second in one knot (exact, 1852 m / 3600 s).
pub const KNOT: f64 = 1852.0 / 3600.0;

/// Default water density [kg/m³] (sea water) used when a hull file gives no `rho`.
pub const DEFAULT_RHO: f64 = 1025.0;

/// Default gravitational acceleration [m/s²] used when a hull file gives no `g`.
pub const DEFAULT_G: f64 = 9.81;

/// What is wrong with one station of a hull (the station itself is named by [`HullError::Station`]).
#[derive(Debug, Clone, PartialEq)]
pub enum StationProblem {
    /// The station's `x` is NaN or infinite.
    NonFiniteX,
    /// Stations must be strictly ascending in x; this one is not greater than its predecessor.
    NotAscending {
        /// x of the previous station \[m\].
        previous_x: f64,
    },
    /// Fewer than two offset points.
    TooFewPoints {
        /// Number of points given.
        count: usize,
    },
    /// An offset coordinate is NaN or infinite.
    NonFinite {
        /// Point index (0 = keel).
        point: usize,
        /// `"y"` or `"z"`.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// A half-breadth is negative.
    NegativeHalfBreadth {
        /// Point index (0 = keel).
        point: usize,
        /// The value found \[m\].
        value: f64,
    },
    /// The first point (the keel) is not on the centreline `y = 0`.
    KeelOffCentreline {
        /// The half-breadth of point 0 \[m\].
        y: f64,
    },
    /// z decreases along the girth (points must run keel → deck with z non-decreasing).
    ZDecreasing {
        /// Index of the point whose z is below its predecessor's.
        point: usize,
        /// Its z \[m\].
        z: f64,
        /// The predecessor's z \[m\].
        previous_z: f64,
    },
    /// Two consecutive points coincide.
    DuplicatePoint {
        /// Index of the second of the two equal points.
        point: usize,
        /// The repeated `[y, z]`.
        value: [f64; 2],
    },
}

impl fmt::Display for StationProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteX => write!(f, "field `x` is not a finite number"),
            Self::NotAscending { previous_x } => write!(
                f,
                "field `x` is not greater than the previous station's x = {previous_x} m (stations must be strictly ascending)"
            ),
            Self::TooFewPoints { count } => {
                write!(f, "field `offsets` has {count} point(s), at least 2 needed")
            }
            Self::NonFinite { point, field, value } => {
                write!(f, "point {point}: field `{field}` = {value} is not a finite number")
            }
            Self::NegativeHalfBreadth { point, value } => {
                write!(f, "point {point}: field `y` = {value} is negative (half-breadths must be >= 0)")
            }
            Self::KeelOffCentreline { y } => write!(
                f,
                "point 0: field `y` = {y}: the first point (keel) must lie on the centreline y = 0"
            ),
            Self::ZDecreasing { point, z, previous_z } => write!(
                f,
                "point {point}: field `z` = {z} is below the previous point's z = {previous_z} (points must run keel -> deck)"
            ),
            Self::DuplicatePoint { point, value } => write!(
                f,
                "point {point}: [{}, {}] repeats the previous point",
                value[0], value[1]
            ),
        }
    }
}

/// Errors of hull loading, validation and design; every variant names the file (or `"<string>"`,
/// `"<design>"`) and the offending item.
#[derive(Debug, Error)]
pub enum HullError {
    /// The file could not be read.
    #[error("{file}: cannot read file: {source}")]
    Io {
        /// Path of the file.
        file: String,
        /// Underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// TOML syntax error, wrong type or unknown field (reported by the TOML parser with its span).
    #[error("{file}:{line}:{column}: {message}")]
    Toml {
        /// File the text came from.
        file: String,
        /// 1-based line of the error (0 if the parser gave no position).
        line: usize,
        /// 1-based column of the error (0 if unknown).
        column: usize,
        /// The parser's message (names the unknown or mistyped field).
        message: String,
    },
    /// A required field is absent.
    #[error("{file}: missing field `{field}`")]
    MissingField {
        /// File the hull came from.
        file: String,
        /// Dotted path of the field, e.g. `mass.kyy` or `station[3].offsets`.
        field: String,
    },
    /// A scalar field has an invalid value (non-finite, non-positive, …).
    #[error("{file}: field `{field}` = {value}: {reason}")]
    InvalidValue {
        /// File the hull came from.
        file: String,
        /// Dotted path of the field, e.g. `lpp` or `mass.kyy`.
        field: String,
        /// The value found.
        value: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// Two fields that exclude each other are both given.
    #[error("{file}: fields `{first}` and `{second}` are mutually exclusive; give one")]
    ConflictingFields {
        /// File the hull came from.
        file: String,
        /// First field.
        first: String,
        /// Second field.
        second: String,
    },
    /// Not enough stations.
    #[error("{file}: {count} station(s) given, at least 3 needed")]
    TooFewStations {
        /// File the hull came from.
        file: String,
        /// Number of stations found.
        count: usize,
    },
    /// A station is invalid; `problem` names the point and field.
    #[error("{file}: station {station} (x = {x} m): {problem}")]
    Station {
        /// File the hull came from.
        file: String,
        /// 0-based station index in file order.
        station: usize,
        /// The station's x [m from midship].
        x: f64,
        /// What is wrong.
        problem: StationProblem,
    },
    /// Hull without any immersed volume at its design draft (so mass = ρ∇ or LCG = LCB is undefined).
    #[error("{file}: no immersed volume at the design draft {draft} m")]
    NoDisplacement {
        /// File the hull came from.
        file: String,
        /// The design draft \[m\].
        draft: f64,
    },
    /// Offsets CSV problem.
    #[error("{file}:{line}: field `{field}` = `{value}`: {reason}")]
    Csv {
        /// Path of the CSV file.
        file: String,
        /// 1-based line number (1 = header).
        line: usize,
        /// Column name (`y`, `z`) or `header`.
        field: String,
        /// The offending text.
        value: String,
        /// Why it is rejected.
        reason: String,
    },
    /// Invalid form parameter or a design iteration that did not converge.
    #[error("{file}: design parameter `{field}` = {value}: {reason}")]
    Design {
        /// Parameter file (or `"<design>"`).
        file: String,
        /// Parameter name.
        field: String,
        /// Its value.
        value: f64,
        /// Why the design failed.
        reason: String,
    },
    /// The equilibrium (free-floating) iteration did not converge.
    #[error("{name}: equilibrium iteration did not converge: {reason}")]
    NoEquilibrium {
        /// Hull name.
        name: String,
        /// Last state and residual.
        reason: String,
    },
}

/// Mass properties of the ship.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MassProperties {
    /// Ship mass \[kg\].
    pub mass: f64,
    /// Longitudinal centre of gravity [m from midship, positive forward].
    pub lcg: f64,
    /// Vertical centre of gravity KG [m above baseline].
    pub vcg: f64,
    /// Pitch radius of gyration about G \[m\].
    pub kyy: f64,
}

/// One cross-section (station) of the hull.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Station {
    /// Station position [m from midship, positive forward].
    pub x: f64,
    /// Offset points `[y, z]`: half-breadth \[m\] and height above baseline \[m\], keel → deck.
    pub points: Vec<[f64; 2]>,
}

/// The parts of a ship hull, not yet checked: what a hull file, a generator or a program supplies.
/// [`Hull::new`] validates them into a [`Hull`]; a [`Hull`] reads them back through `Deref`
/// (`hull.lpp`, `hull.stations`, …) and [`Hull::into_parts`] returns them for editing.
#[derive(Debug, Clone, PartialEq)]
pub struct HullParts {
    /// Ship name.
    pub name: String,
    /// Length between perpendiculars \[m\].
    pub lpp: f64,
    /// Design draft T (even keel) [m above baseline].
    pub draft: f64,
    /// Water density [kg/m³].
    pub rho: f64,
    /// Gravitational acceleration [m/s²].
    pub g: f64,
    /// Mass properties.
    pub mass: MassProperties,
    /// Default forward speed [m/s].
    pub speed: f64,
    /// Stations, strictly ascending in x.
    pub stations: Vec<Station>,
}

/// A validated ship hull with its mass properties.
///
/// The only way to a `Hull` is [`Hull::new`] (which the TOML loader, the offsets readers, the
/// form generator and the transformation all call), so every `Hull` satisfies the rules of
/// `docs/hull-format.md`: positive Lpp, draft, ρ, g, mass and k_yy, finite LCG, KG and speed, at
/// least three stations strictly ascending in x, each with at least two finite offset points that
/// start on the centreline and run keel → deck. Code that reads a `Hull` (the strip model, the
/// wetted-surface tables) relies on that and checks the geometry no further.
///
/// The parts are read through `Deref` to [`HullParts`] (`hull.lpp`, `hull.stations[0].x`, …)
/// and cannot be changed in place: to change one, take [`Hull::into_parts`], edit, and build
/// again with [`Hull::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct Hull {
    parts: HullParts,
}

impl std::ops::Deref for Hull {
    type Target = HullParts;

    fn deref(&self) -> &HullParts {
        &self.parts
    }
}

impl Hull {
    /// Validates `parts` (the rules of `docs/hull-format.md`, see [`Hull`]) into a hull; `file`
    /// names the source in the error (a path, or e.g. `"<design>"`).
    ///
    /// # Errors
    /// [`HullError::InvalidValue`] naming the field and value of a bad scalar,
    /// [`HullError::TooFewStations`], or [`HullError::Station`] naming the station, point and field.
    pub fn new(parts: HullParts, file: &str) -> Result<Hull, HullError> {
        parts.check(file)?;
        Ok(Hull { parts })
    }

    /// The parts of this hull, for editing and building again with [`Hull::new`].
    pub fn into_parts(self) -> HullParts {
        self.parts
    }
}

// ---------------------------------------------------------------------------------------------
// Station geometry
// ---------------------------------------------------------------------------------------------

impl Station {
    /// Index of the first point above `z` (all points `< idx` have `z ≤ z_cut`) — points are ordered
    /// with z non-decreasing.
    fn first_above(&self, z_cut: f64) -> usize {
        self.points.partition_point(|p| p[1] <= z_cut)
    }

    /// The half contour below the local waterline `waterline_z` (height above the baseline \[m\]),
    /// as `[y, z - waterline_z]` (so every z ≤ 0), ordered keel (on the centreline) → waterline and
    /// clipped exactly at the waterline by linear interpolation along the girth.
    ///
    /// Empty when the station is dry (waterline at or below the keel, so also for a flat bottom
    /// exactly at the waterline) or has no width below the
    /// waterline (all immersed half-breadths zero, e.g. the ends of a Wigley hull): such a section
    /// has no area, no beam and no hydrodynamic coefficients. If the waterline is above the highest
    /// point (deck immersed), the contour is continued vertically from the deck edge up to the
    /// waterline (a wall-sided extension, so that the section still pierces the free surface as a
    /// section solver requires); [`Station::immersed`] instead clamps the area at the deck.
    pub fn wetted_contour(&self, waterline_z: f64) -> Vec<[f64; 2]> {
        let mut pts = self.clipped(waterline_z);
        if pts.len() < 2 || pts.iter().all(|p| p[0] == 0.0) || pts[0][1] >= waterline_z {
            return Vec::new();
        }
        let last = pts[pts.len() - 1];
        if last[1] < waterline_z {
            pts.push([last[0], waterline_z]);
        }
        pts.into_iter()
            .map(|p| [p[0], p[1] - waterline_z])
            .collect()
    }

    /// Offset points at or below `z_cut` plus the exact crossing point (baseline heights).
    fn clipped(&self, z_cut: f64) -> Vec<[f64; 2]> {
        let mut out = Vec::with_capacity(self.points.len() + 1);
        let n = self.first_above(z_cut);
        if n == 0 {
            return out;
        }
        out.extend_from_slice(&self.points[..n]);
        if n < self.points.len() {
            let a = self.points[n - 1];
            let b = self.points[n];
            if a[1] < z_cut {
                let t = (z_cut - a[1]) / (b[1] - a[1]);
                out.push([a[0] + t * (b[0] - a[0]), z_cut]);
            }
        }
        out
    }

    /// Half-breadth \[m\] at height `z` above the baseline: the outermost crossing of the offset
    /// polyline with the horizontal line at `z` (linear interpolation between points). Zero below
    /// the keel and above the highest point.
    pub fn half_breadth_at(&self, z: f64) -> f64 {
        let pts = &self.points;
        let mut best: Option<f64> = None;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            if z < a[1] || z > b[1] {
                continue;
            }
            let y = if b[1] > a[1] {
                a[0] + (z - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
            } else {
                a[0].max(b[0])
            };
            best = Some(best.map_or(y, |m: f64| m.max(y)));
        }
        match best {
            Some(y) => y,
            None if pts.len() == 1 && pts[0][1] == z => pts[0][0],
            None => 0.0,
        }
    }

    /// Lowest point (keel) height above baseline \[m\].
    pub fn keel_z(&self) -> f64 {
        self.points.first().map_or(0.0, |p| p[1])
    }

    /// Highest point (deck edge) height above baseline \[m\].
    pub fn deck_z(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p[1])
    }

    /// Immersed properties of the full section (both sides) below the waterline `waterline_z`
    /// (height above baseline \[m\]): area \[m²\], its first moment about the baseline ∫z dA \[m³\]
    /// and the waterline half-breadth \[m\]. Exact for the polygon of the offsets; a waterline above
    /// the deck clamps the area at the deck (no green water), and gives zero half-breadth.
    pub fn immersed(&self, waterline_z: f64) -> SectionProperties {
        let pts = self.clipped(waterline_z);
        if pts.len() < 2 {
            return SectionProperties::default();
        }
        // Closed polygon: keel → … → top (waterline or deck) → centreline at the top → keel.
        let top_z = pts[pts.len() - 1][1];
        let mut area2 = 0.0; // twice the half-section area (shoelace)
        let mut mz6 = 0.0; // six times ∫ z dA of the half section
        let mut prev = pts[0];
        for &p in pts[1..].iter().chain(std::iter::once(&[0.0, top_z])) {
            let cross = prev[0] * p[1] - p[0] * prev[1];
            area2 += cross;
            mz6 += (prev[1] + p[1]) * cross;
            prev = p;
        }
        // Close back to the keel point (on the centreline: y = 0, so the cross term vanishes).
        let p0 = pts[0];
        let cross = prev[0] * p0[1] - p0[0] * prev[1];
        area2 += cross;
        mz6 += (prev[1] + p0[1]) * cross;
        let half_breadth = if waterline_z <= self.deck_z() {
            self.half_breadth_at(waterline_z)
        } else {
            0.0
        };
        SectionProperties {
            area: area2, // full section = 2 × half = 2 × area2/2
            moment_z: mz6 / 3.0,
            half_breadth,
        }
    }

    /// Check one station's points; `x_prev` is the previous station's x.
    fn check(&self, x_prev: Option<f64>) -> Result<(), StationProblem> {
        if !self.x.is_finite() {
            return Err(StationProblem::NonFiniteX);
        }
        if let Some(px) = x_prev {
            if self.x <= px {
                return Err(StationProblem::NotAscending { previous_x: px });
            }
        }
        if self.points.len() < 2 {
            return Err(StationProblem::TooFewPoints {
                count: self.points.len(),
            });
        }
        for (i, p) in self.points.iter().enumerate() {
            for (k, field) in ["y", "z"].into_iter().enumerate() {
                if !p[k].is_finite() {
                    return Err(StationProblem::NonFinite {
                        point: i,
                        field,
                        value: p[k],
                    });
                }
            }
            if p[0] < 0.0 {
                return Err(StationProblem::NegativeHalfBreadth {
                    point: i,
                    value: p[0],
                });
            }
            if i == 0 && p[0] != 0.0 {
                return Err(StationProblem::KeelOffCentreline { y: p[0] });
            }
            if i > 0 {
                let q = self.points[i - 1];
                if p[1] < q[1] {
                    return Err(StationProblem::ZDecreasing {
                        point: i,
                        z: p[1],
                        previous_z: q[1],
                    });
                }
                if p == &q {
                    return Err(StationProblem::DuplicatePoint {
                        point: i,
                        value: *p,
                    });
                }
            }
        }
        Ok(())
    }
}
