//! `shipsim sweep`: pseudo-transfer functions from time-domain runs over λ/L (THEORY §10).
//!
//! Rows are written sorted by λ/L (ascending, stable), whatever the order of the SPEC, so that
//! shards merged by `shipsim merge` reproduce the unsharded output byte for byte.

use crate::plot::{colors, Curve, Marker, Panel, Panels};

/// CSV columns of a sweep, exactly.
pub const SWEEP_COLUMNS: [&str; 7] = [
    "lambda_over_l",
    "heave_pos",
    "heave_neg",
    "pitch_pos",
    "pitch_neg",
    "heave_rao",
    "pitch_rao",
];

/// One sweep result row (all dimensionless; pitch over kζa).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepRow {
    /// λ/Lpp.
    pub lambda_over_l: f64,
    /// Positive heave peak / ζa.
    pub heave_pos: f64,
    /// Negative heave peak magnitude / ζa.
    pub heave_neg: f64,
    /// Positive pitch peak / (kζa).
    pub pitch_pos: f64,
    /// Negative pitch peak magnitude / (kζa).
    pub pitch_neg: f64,
    /// Linear (frequency-domain) heave RAO.
    pub heave_rao: f64,
    /// Linear (frequency-domain) pitch RAO / k.
    pub pitch_rao: f64,
}

impl SweepRow {
    /// The row in [`SWEEP_COLUMNS`] order.
    pub fn values(&self) -> Vec<f64> {
        vec![
            self.lambda_over_l,
            self.heave_pos,
            self.heave_neg,
            self.pitch_pos,
            self.pitch_neg,
            self.heave_rao,
            self.pitch_rao,
        ]
    }
}

/// The paper's Fig. 14–15 layout: heave (left) and pitch (right) against λ/L, linear RAO line,
/// nonlinear positive peaks (▲) and negative peaks (▼).
pub fn sweep_figure(hull_name: &str, hydrostatics: &str, rows: &[SweepRow]) -> Panels {
    let pick = |f: fn(&SweepRow) -> f64| rows.iter().map(|r| (r.lambda_over_l, f(r))).collect();
    let panel = |title: &str, y: &str, lin: Vec<(f64, f64)>, pos, neg| Panel {
        title: title.to_string(),
        x_label: "λ/L".to_string(),
        y_label: y.to_string(),
        curves: vec![
            Curve {
                label: "linear (frequency domain)".into(),
                points: lin,
                color: colors::LINEAR,
                marker: Marker::None,
            },
            Curve {
                label: format!("{hydrostatics} + peaks"),
                points: pos,
                color: colors::POSITIVE,
                marker: Marker::Up,
            },
            Curve {
                label: format!("{hydrostatics} − peaks"),
                points: neg,
                color: colors::NEGATIVE,
                marker: Marker::Down,
            },
        ],
    };
    Panels {
        caption: format!("{hull_name}: pseudo-transfer functions in head waves"),
        panels: vec![
            panel(
                "Heave",
                "x3 / ζa",
                pick(|r| r.heave_rao),
                pick(|r| r.heave_pos),
                pick(|r| r.heave_neg),
            ),
            panel(
                "Pitch",
                "x5 / (k ζa)",
                pick(|r| r.pitch_rao),
                pick(|r| r.pitch_pos),
                pick(|r| r.pitch_neg),
            ),
        ],
    }
}
