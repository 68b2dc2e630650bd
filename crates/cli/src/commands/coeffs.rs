//! `shipsim coeffs`: strip-theory heave/pitch added mass and damping at encounter frequencies.

use crate::cli::CoeffsArgs;
use crate::commands::ship::Ship;
use crate::config;
use crate::csv::entries;
use crate::error::{Classify, CliResult};
use crate::limits;
use crate::output::Table;

/// CSV columns of `shipsim coeffs`, exactly.
pub const COEFFS_COLUMNS: [&str; 9] = [
    "omega_e", "A33", "A35", "A53", "A55", "B33", "B35", "B53", "B55",
];

/// Runs `shipsim coeffs`; returns the table text.
pub fn run(args: &CoeffsArgs) -> CliResult<String> {
    if let Some(p) = &args.plot {
        crate::files::check_output("plot", p, &[&args.ship.hull])?;
        crate::plot::ImageFormat::from_path("plot", p)?;
    }
    let omegas = config::positive_values("omega", &args.axis, false)?;
    limits::spec_count("omega", omegas.len())?;
    let ship = Ship::load_checked(&args.ship, |hull, _| {
        let omega_a = limits::asymptotic_omega(hull);
        let beyond: Vec<f64> = omegas.iter().copied().filter(|&w| w > omega_a).collect();
        limits::asymptotic_warning("omega", "ω_e", &beyond, omegas.len(), omega_a);
        // Band-limited tables over exactly the asked encounter frequencies.
        Ship::encounter_band(hull, &omegas)
    })?;
    let mut table = Table::new(&COEFFS_COLUMNS);
    let mut damping = Vec::with_capacity(omegas.len());
    for &w in &omegas {
        let (a, b) = ship
            .strip
            .coefficients(w, ship.speed)
            .runtime_err(|| format!("strip-theory coefficients at ω_e = {w} rad/s"))?;
        let (ea, eb) = (entries(&a), entries(&b));
        table.push(vec![
            w, ea[0], ea[1], ea[2], ea[3], eb[0], eb[1], eb[2], eb[3],
        ])?;
        damping.push((w, [[b[(0, 0)], b[(0, 1)]], [b[(1, 0)], b[(1, 1)]]]));
    }
    let text = table.render(args.format);
    if let Some(p) = &args.plot {
        let hull = ship.hull();
        let title = crate::figures::ship_title(&hull.name, ship.speed);
        let fig =
            crate::figures::damping_figure(&title, hull.mass.mass, hull.lpp, hull.g, &damping);
        crate::plot::save(&fig, "plot", p).map_err(|e| e.with_output(text.clone()))?;
    }
    Ok(text)
}
