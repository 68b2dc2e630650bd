//! `shipsim kernels`: retardation kernels and constant matrices of the time-domain radiation model.

use crate::cli::KernelsArgs;
use crate::commands::simulate::TimeDomainShip;
use crate::csv::{kernel_row, KERNEL_COLUMNS};
use crate::error::{Classify, CliError, CliResult};
use crate::output::{json_text, Format, Table};
use timesim::kernels::RadiationKernels;
use timesim::nalgebra::Matrix2;

/// Default kernel sampling step \[s\]: 0.1 s · min(1, √(Lpp/100 m)) (the simulation's upper bound on
/// the time step at full scale, scaled down for models).
pub fn default_kernel_dt(lpp: f64) -> f64 {
    0.1 * (lpp / 100.0).sqrt().min(1.0)
}

/// Runs `shipsim kernels`; returns the table text (CSV) or the JSON object.
pub fn run(args: &KernelsArgs) -> CliResult<String> {
    if let Some(p) = &args.plot {
        crate::files::check_output("plot", p, &[&args.ship.hull])?;
        crate::plot::ImageFormat::from_path("plot", p)?;
    }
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
    let ship = TimeDomainShip::prepare(&hull, source, speed, &args.ship)?;
    // The prepared model's moments are cleaned of unphysical negative high-frequency damping
    // (timesim::ship::trim_unreliable_damping) before the transforms.
    let kernels = ship
        .model
        .kernels(ship.speed, dt, None)
        .runtime_err(|| "retardation kernels".to_string())?;
    if let Some(p) = &args.plot {
        let title = crate::figures::ship_title(&hull.name, ship.speed);
        let fig = crate::figures::kernel_figure(&title, hull.mass.mass, hull.lpp, hull.g, &kernels);
        crate::plot::save(&fig, "plot", p)?;
    }
    let mut table = Table::new(&KERNEL_COLUMNS);
    for j in 0..kernels.velocity().len() {
        let row = kernel_row(&kernels, j)
            .ok_or_else(|| CliError::runtime(format!("kernel row {j} missing")))?;
        table.push(row.to_vec())?;
    }
    match args.format {
        Format::Csv => Ok(table.to_csv()),
        Format::Json => {
            let mut obj = serde_json::to_value(KernelSummary::of(&kernels))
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

/// The constant matrices of the kernels as `shipsim kernels --format json` prints them.
///
/// Matrices are nested arrays `[[m33, m35], [m53, m55]]` (row = force/moment, column = motion).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct KernelSummary {
    /// Sampling step \[s\].
    pub dt: f64,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Memory length `(samples − 1)·dt` \[s\].
    pub memory_length: f64,
    /// Number of kernel samples.
    pub samples: usize,
    /// A∞ [kg, kg·m; kg·m, kg·m²].
    pub added_mass_inf: [[f64; 2]; 2],
    /// B∞ [kg/s …], antisymmetric.
    pub damping_inf: [[f64; 2]; 2],
    /// C^R [N/m …].
    pub restoring: [[f64; 2]; 2],
}

impl KernelSummary {
    /// The summary of `k`.
    pub fn of(k: &RadiationKernels) -> Self {
        let nested = |m: &Matrix2<f64>| [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]];
        KernelSummary {
            dt: k.dt,
            speed: k.speed,
            memory_length: k.memory_length(),
            samples: k.len(),
            added_mass_inf: nested(&k.added_mass_inf),
            damping_inf: nested(&k.damping_inf),
            restoring: nested(&k.restoring),
        }
    }
}
