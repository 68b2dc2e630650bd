//! `shipsim kernels`: retardation kernels and constant matrices of the time-domain radiation model.

use crate::cli::KernelsArgs;
use crate::commands::simulate::TimeDomainShip;
use crate::error::{Classify, CliError, CliResult};
use crate::output::{json_text, Format, Table};

/// CSV columns of `shipsim kernels`: velocity kernels, then displacement kernels.
pub const KERNEL_COLUMNS: [&str; 9] = [
    "t", "K33", "K35", "K53", "K55", "Kd33", "Kd35", "Kd53", "Kd55",
];

/// Default kernel sampling step [s]: 0.1 s · min(1, √(Lpp/100 m)) (the simulation's upper bound on
/// the time step at full scale, scaled down for models).
pub fn default_kernel_dt(lpp: f64) -> f64 {
    0.1 * (lpp / 100.0).sqrt().min(1.0)
}

/// Runs `shipsim kernels`; returns the table text (CSV) or the JSON object.
pub fn run(args: &KernelsArgs) -> CliResult<String> {
    let ship = TimeDomainShip::load(&args.ship)?;
    let dt = match args.dt {
        Some(dt) => crate::config::positive("dt", dt)?,
        None => default_kernel_dt(ship.model.hull().lpp),
    };
    // The prepared model's moments are cleaned of unphysical negative high-frequency damping
    // (timesim::ship::trim_unreliable_damping) before the transforms.
    let kernels = ship
        .model
        .kernels(ship.speed, dt, None)
        .runtime_err(|| "retardation kernels".to_string())?;
    let mut table = Table::new(&KERNEL_COLUMNS);
    for j in 0..kernels.velocity.len() {
        let row = kernels
            .csv_row(j)
            .ok_or_else(|| CliError::runtime(format!("kernel row {j} missing")))?;
        table.push(row.to_vec())?;
    }
    match args.format {
        Format::Csv => Ok(table.to_csv()),
        Format::Json => {
            let mut obj = serde_json::to_value(kernels.summary())
                .map_err(|e| CliError::runtime(format!("kernel summary to JSON: {e}")))?;
            let mut columns = serde_json::Map::new();
            for (c, name) in KERNEL_COLUMNS.iter().enumerate() {
                columns.insert(
                    name.to_string(),
                    table.rows.iter().map(|r| r[c]).collect::<Vec<f64>>().into(),
                );
            }
            obj["kernels"] = serde_json::Value::Object(columns);
            Ok(json_text(&obj))
        }
    }
}
