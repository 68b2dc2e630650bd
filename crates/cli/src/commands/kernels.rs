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
    let (hull, source, speed) = TimeDomainShip::load_hull(&args.ship)?;
    let dt = match args.dt {
        Some(dt) => {
            let dt = crate::config::positive("dt", dt)?;
            let time_scale = (hull.lpp / hull.g).sqrt();
            let memory = timesim::kernels::MEMORY_LENGTH_NONDIM * time_scale;
            let samples = memory / dt;
            if dt > time_scale || samples > crate::limits::MAX_KERNEL_SAMPLES as f64 {
                return Err(crate::error::CliError::input(format!(
                    "--dt: {} s is outside the accepted range {}..={} s (between 30 and {} \
                     samples over the memory t_m = 30·√(L/g) = {} s)",
                    crate::limits::num(dt),
                    crate::limits::num(memory / crate::limits::MAX_KERNEL_SAMPLES as f64),
                    crate::limits::num(time_scale),
                    crate::limits::MAX_KERNEL_SAMPLES,
                    crate::limits::num(memory)
                )));
            }
            dt
        }
        None => default_kernel_dt(hull.lpp),
    };
    let ship = TimeDomainShip::prepare(&hull, source, speed)?;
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
