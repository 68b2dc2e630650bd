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
    if points.len() > limits::MAX_OFFSET_POINTS {
        return Err(CliError::input(format!(
            "--offsets: `{label}` has {} points; the limit is {}",
            points.len(),
            limits::MAX_OFFSET_POINTS
        )));
    }
    let contour = clip_at_waterline(file, &points)?;
    check_simple(&label, &contour, &data_lines(text))?;
    let options = SolverOptions {
        segments,
        ..SolverOptions::default()
    };
    let solver =
        SectionSolver::new(&contour, &options).input_err(|| format!("{label}: section contour"))?;
    Ok((contour, solver))
}

/// 1-based line numbers of the data rows of an offsets CSV (after the header; blank lines and
/// `#` comments skipped), in order: point i of the contour is on line `lines[i]`.
fn data_lines(text: &str) -> Vec<usize> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| {
            let l = l.trim().trim_start_matches('\u{feff}');
            !l.is_empty() && !l.starts_with('#')
        })
        .skip(1)
        .map(|(i, _)| i + 1)
        .collect()
}

/// Where two segments a→b and c→d meet, if they do (endpoints included).
fn intersection(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<[f64; 2]> {
    let cross = |o: [f64; 2], p: [f64; 2], q: [f64; 2]| {
        (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])
    };
    let (d1, d2) = (cross(c, d, a), cross(c, d, b));
    let (d3, d4) = (cross(a, b, c), cross(a, b, d));
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        let t = d1 / (d1 - d2);
        return Some([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
    }
    for (v, p, q, r) in [(d1, c, d, a), (d2, c, d, b), (d3, a, b, c), (d4, a, b, d)] {
        if v == 0.0 && on(p, q, r) {
            return Some(r);
        }
    }
    None
}

/// The wetted half contour must be simple: no two of its segments may cross or touch, except
/// consecutive ones at their shared point (and those must not fold back onto each other). A
/// self-intersecting contour gives meaningless coefficients (a negative added mass was seen), so it
/// is bad input naming both segments by their CSV lines. `lines[i]` is the line of point i; the
/// last contour point may be the interpolated waterline crossing of the segment to the next line.
pub fn check_simple(label: &str, contour: &[[f64; 2]], lines: &[usize]) -> CliResult<()> {
    let n = contour.len();
    if n < 3 {
        return Ok(());
    }
    let line = |i: usize| match lines.get(i) {
        Some(l) => format!("line {l}"),
        None => "the waterline crossing".to_string(),
    };
    let segment = |i: usize| format!("segment {} → {}", line(i), line(i + 1));
    for i in 0..n - 1 {
        let (a, b) = (contour[i], contour[i + 1]);
        // Consecutive segment: folds back if it runs the opposite way along the same line.
        if i + 2 < n {
            let c = contour[i + 2];
            let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - b[0], c[1] - b[1]]);
            let cross = u[0] * v[1] - u[1] * v[0];
            let dot = u[0] * v[0] + u[1] * v[1];
            if cross == 0.0 && dot < 0.0 {
                return Err(CliError::input(format!(
                    "{label}: the section contour is self-intersecting: {} folds back onto {}",
                    segment(i + 1),
                    segment(i)
                )));
            }
        }
        for j in i + 2..n - 1 {
            if let Some(p) = intersection(a, b, contour[j], contour[j + 1]) {
                return Err(CliError::input(format!(
                    "{label}: the section contour is self-intersecting: {} and {} meet at \
                     (y = {}, z = {}); a contour keel → waterline must not cross itself",
                    segment(i),
                    segment(j),
                    limits::num(p[0]),
                    limits::num(p[1])
                )));
            }
        }
    }
    Ok(())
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
    fn simple_and_self_intersecting_contours() {
        // A twin-skeg-like contour: z goes down, then up (simple).
        let twin = [[0.0, -1.0], [1.0, -1.5], [2.0, -1.0], [2.5, 0.0]];
        assert!(check_simple("t", &twin, &[2, 3, 4, 5]).is_ok());
        // A figure-of-eight: segment 0→1 and segment 2→3 cross.
        let eight = [
            [0.0, -2.0],
            [2.0, -1.0],
            [2.0, -2.0],
            [0.5, -0.5],
            [1.0, 0.0],
        ];
        let e = check_simple("e", &eight, &[2, 3, 4, 5, 6]).unwrap_err();
        let m = e.error.to_string();
        assert!(
            m.contains("segment line 2 → line 3") && m.contains("segment line 4 → line 5"),
            "{m}"
        );
        // Folding back along itself.
        let fold = [[0.0, -2.0], [1.0, -1.0], [0.5, -1.5], [2.0, 0.0]];
        assert!(check_simple("f", &fold, &[2, 3, 4, 5]).is_err());
    }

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
