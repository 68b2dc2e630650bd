//! `shipsim rao`: frequency-domain heave and pitch transfer functions in head waves.

use crate::cli::RaoArgs;
use crate::commands::ship::Ship;
use crate::config;
use crate::error::{Classify, CliResult};
use crate::output::Table;
use crate::plot::{self, colors, Curve, ImageFormat, Marker, Panel, Panels};
use hydro_coeffs::waves::{encounter_frequency, WaveFrequency};

/// CSV columns of `shipsim rao`, exactly.
pub const RAO_COLUMNS: [&str; 7] = [
    "lambda_over_l",
    "omega",
    "omega_e",
    "heave_amp",
    "heave_phase_deg",
    "pitch_amp",
    "pitch_phase_deg",
];

/// Runs `shipsim rao`; returns the table text (and writes the plot if asked).
pub fn run(args: &RaoArgs) -> CliResult<String> {
    let lambdas = config::positive_values("lambda", &args.axis, false)?;
    if let Some(p) = &args.plot {
        crate::files::check_output("plot", p, &[&args.ship.hull])?;
        ImageFormat::from_path("plot", p)?;
    }
    // Band-limited tables over exactly the encounter frequencies of this run (docs/theory.md
    // §2.8): ω_e = ω0 + ω0²U/g, as `frequency_response` computes them.
    let ship = Ship::load_checked(&args.ship, |hull, speed| {
        crate::limits::frequency_domain_wavelengths("lambda", hull, speed, &lambdas)?;
        let omega_e: Vec<f64> = lambdas
            .iter()
            .map(|&l| {
                let w0 = WaveFrequency::LengthRatio(l).omega0(hull.lpp, hull.g);
                encounter_frequency(w0, speed, hull.g)
            })
            .collect();
        Ship::encounter_band(hull, &omega_e)
    })?;
    let omega0: Vec<f64> = lambdas.iter().map(|&l| ship.omega0(l)).collect();
    let responses = ship
        .strip
        .frequency_response(&omega0, ship.speed)
        .runtime_err(|| "frequency response".to_string())?;
    let mut table = Table::new(&RAO_COLUMNS);
    for (l, r) in lambdas.iter().zip(&responses) {
        table.push(vec![
            *l,
            r.omega0,
            r.omega_e,
            r.heave_rao(),
            r.heave_phase().to_degrees(),
            r.pitch_rao(),
            r.pitch_phase().to_degrees(),
        ])?;
    }
    if let Some(p) = &args.plot {
        let pts =
            |col: usize| -> Vec<(f64, f64)> { table.rows.iter().map(|r| (r[0], r[col])).collect() };
        let panel = |title: &str, y: &str, col| Panel {
            title: title.to_string(),
            x_label: "λ/L".into(),
            y_label: y.to_string(),
            curves: vec![Curve {
                label: format!("strip theory, U = {:.2} m/s", ship.speed),
                points: pts(col),
                color: colors::LINEAR,
                marker: Marker::Circle,
            }],
        };
        let fig = Panels {
            caption: format!("{}: heave and pitch RAOs in head waves", ship.hull().name),
            panels: vec![
                panel("Heave", "|x3| / ζa", 3),
                panel("Pitch", "|x5| / (k ζa)", 5),
            ],
        };
        plot::save(&fig, "plot", p)?;
    }
    Ok(table.render(args.format))
}
