//! `shipsim section`: 2-D heave coefficients of one section by Frank's close-fit method.

use std::path::Path;

use hydro_coeffs::hull::parse_offsets_csv;
use hydro_coeffs::section::{SectionSolver, SolverOptions};

use crate::cli::SectionArgs;
use crate::config;
use crate::error::{Classify, CliError, CliResult};
use crate::limits;
use crate::output::Table;

/// CSV columns of `shipsim section`, exactly.
pub const SECTION_COLUMNS: [&str; 4] = ["omega", "a33", "b33", "wave_amplitude_ratio"];

/// The half contour below the waterline: points keel → waterline, cut at the first upward crossing
/// of z = 0 (interpolated there); points above z = 0 are dropped. The contour must reach z = 0.
pub fn clip_at_waterline(file: &Path, points: &[[f64; 2]]) -> CliResult<Vec<[f64; 2]>> {
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        if p[1] <= 0.0 {
            out.push(*p);
            if p[1] == 0.0 && i > 0 {
                return Ok(out);
            }
            continue;
        }
        // p is above the waterline: interpolate on the segment from the previous point.
        match out.last() {
            Some(q) => {
                let s = (0.0 - q[1]) / (p[1] - q[1]);
                out.push([q[0] + s * (p[0] - q[0]), 0.0]);
                return Ok(out);
            }
            None => {
                return Err(CliError::input(format!(
                    "{}: the first offset point (y = {}, z = {}) is above the waterline z = 0; \
                     the contour must start at the keel, below the waterline",
                    file.display(),
                    p[0],
                    p[1]
                )))
            }
        }
    }
    match out.last() {
        Some(last) if out.len() == 1 => Err(CliError::input(format!(
            "{}: a single point (y = {}, z = {}) is not a section contour",
            file.display(),
            last[0],
            last[1]
        ))),
        Some(last) => Err(CliError::input(format!(
            "{}: the contour ends at z = {} below the waterline; the last point must reach z = 0 \
             (points above it are clipped)",
            file.display(),
            last[1]
        ))),
        None => Err(CliError::input(format!(
            "{}: no offset points",
            file.display()
        ))),
    }
}

/// The offsets CSV `text` (from `file`) as a clipped half contour and its solver with `segments`
/// panels; every failure is bad input naming the file. Also driven by the fuzz harness.
pub fn section_from_text(
    text: &str,
    file: &Path,
    segments: usize,
) -> CliResult<(Vec<[f64; 2]>, SectionSolver)> {
    let label = crate::input::echo(&file.display().to_string());
    let points = parse_offsets_csv(text, &label).map_err(|e| {
        CliError::input(format!(
            "offsets CSV: {}",
            crate::input::echo_message(&e.to_string())
        ))
    })?;
    let contour = clip_at_waterline(file, &points)?;
    let options = SolverOptions {
        segments,
        ..SolverOptions::default()
    };
    let solver =
        SectionSolver::new(&contour, &options).input_err(|| format!("{label}: section contour"))?;
    Ok((contour, solver))
}

/// Runs `shipsim section`; returns the table text.
///
/// Each frequency is solved on its own: a frequency beyond the solver's validity range
/// (K·b > [`limits::MAX_KB`], b the larger of half-beam and draft) or one whose solve fails is
/// left out of the table and reported on standard error; the other rows are printed, and the exit
/// code is then 2 (a frequency out of range) or 1 (a solve failed).
pub fn run(args: &SectionArgs) -> CliResult<String> {
    let omegas = config::positive_values("omega", &args.omega, true)?;
    limits::spec_count("omega", omegas.len())?;
    let rho = config::positive("rho", args.rho)?;
    let g = config::positive("g", args.g)?;
    let segments = limits::segments(args.segments)?;
    let text = crate::input::read_text("--offsets", &args.offsets)?;
    let (contour, solver) = section_from_text(&text, &args.offsets, segments)?;
    let b = contour
        .iter()
        .map(|p| p[0].abs().max(p[1].abs()))
        .fold(0.0, f64::max);
    let omega_max = limits::max_section_omega(b, g);
    let mut table = Table::new(&SECTION_COLUMNS);
    let mut out_of_range = Vec::new();
    let mut failed = Vec::new();
    for &omega in &omegas {
        if omega == f64::INFINITY {
            table.push(vec![omega, solver.added_mass_inf(rho), 0.0, 0.0])?;
        } else if omega > omega_max {
            out_of_range.push(omega);
        } else {
            match solver.solve(omega, rho, g) {
                Ok(s) => {
                    table.push(vec![omega, s.added_mass, s.damping, s.wave_amplitude_ratio])?
                }
                Err(e) => failed.push(format!("ω = {} rad/s: {e}", limits::num(omega))),
            }
        }
    }
    let text = table.render(args.format);
    if out_of_range.is_empty() && failed.is_empty() {
        return Ok(text);
    }
    let mut message = String::new();
    if !out_of_range.is_empty() {
        let list: Vec<String> = out_of_range
            .iter()
            .take(5)
            .map(|w| limits::num(*w))
            .collect();
        message.push_str(&format!(
            "--omega: {} of {} frequencies ({}{}) rad/s exceed the section solver's validity \
             limit {} rad/s (K·b = ω²·b/g ≤ {} with b = {} m, the larger of half-beam and \
             draft); their rows are left out, the other rows are printed",
            out_of_range.len(),
            omegas.len(),
            list.join(", "),
            if out_of_range.len() > 5 { ", …" } else { "" },
            limits::num(omega_max),
            limits::MAX_KB,
            limits::num(b)
        ));
    }
    if !failed.is_empty() {
        if !message.is_empty() {
            message.push_str("; ");
        }
        message.push_str(&format!(
            "{} solve(s) failed, rows left out: {}",
            failed.len(),
            failed.join("; ")
        ));
    }
    let error = if out_of_range.is_empty() {
        CliError::runtime(message)
    } else {
        CliError::input(message)
    };
    Err(error.with_output(text))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_interpolates_the_waterline_point() {
        let f = Path::new("f.csv");
        let c = clip_at_waterline(f, &[[0.0, -2.0], [1.0, -2.0], [1.0, 0.5]]).unwrap();
        assert_eq!(c, vec![[0.0, -2.0], [1.0, -2.0], [1.0, 0.0]]);
        let c = clip_at_waterline(f, &[[0.0, -1.0], [1.0, -1.0], [2.0, 1.0], [3.0, 2.0]]).unwrap();
        assert_eq!(c, vec![[0.0, -1.0], [1.0, -1.0], [1.5, 0.0]]);
        let c = clip_at_waterline(f, &[[0.0, -1.0], [1.0, 0.0], [1.2, 1.0]]).unwrap();
        assert_eq!(c, vec![[0.0, -1.0], [1.0, 0.0]]);
        assert!(clip_at_waterline(f, &[[0.0, -1.0], [1.0, -0.5]]).is_err());
        assert!(clip_at_waterline(f, &[[0.0, 1.0], [1.0, 2.0]]).is_err());
    }
}
