//! The documented limits of every size a user controls (docs/cli.md, "Limits"), checked before
//! any work starts. A violation is bad input (exit code 2) naming the option, the value and the
//! limit. The validity limits of the physics (frequency range of the section solver, steps per
//! encounter period, wave breaking) are here too, computed from the hull alone (cheap), so a run
//! that would never end or give meaningless numbers is refused in milliseconds.

use std::f64::consts::PI;

use hydro_coeffs::hull::Hull;

use crate::error::{CliError, CliResult};

/// Values in one SPEC of `section`, `coeffs`, `rao` and `sweep`.
pub const MAX_SPEC_VALUES: usize = 1000;

/// Points in a section offsets CSV (the self-intersection check costs O(N²)).
pub const MAX_OFFSET_POINTS: usize = 10_000;

/// `section --segments` range (panels per half contour; the solve costs O(N²) per frequency).
pub const SEGMENTS: (usize, usize) = (4, 1024);

/// `sweep --jobs` upper limit (worker threads).
pub const MAX_JOBS: usize = 64;

/// Time steps of one run (`--duration / --dt`). The step loop streams (memory stays flat), but
/// an MCAP file grows by about 0.2 kB per step and the run by tens of µs per step.
pub const MAX_STEPS: u64 = 2_000_000;

/// Samples of the retardation kernels (memory length t_m = 30√(L/g) over `--dt`); the memory
/// convolution costs this many multiply-adds per step and kernel.
pub const MAX_KERNEL_SAMPLES: u64 = 50_000;

/// Fewest time steps per encounter period (RK4 phase error below 0.01% at 20 steps).
pub const MIN_STEPS_PER_PERIOD: f64 = 20.0;

/// Fewest encounter periods in a run: the steady-state statistics discard 5 and analyse ≥ 5.
pub const MIN_PERIODS: f64 = 10.0;

/// Highest non-dimensional frequency K·b = ω²·b/g accepted by the section solver, with b the
/// larger of the section's half-beam and draft. On the semicircle the added mass at K·R = 16 agrees
/// between 32 and 256 panels to 0.03%, at K·R = 32 to 0.5%, while at K·R = 64 the 256-panel result
/// exceeds the exact ω → ∞ limit πρR²/2 by 3% (the wave-part quadrature fails, not the panels);
/// 25 keeps the solver inside the range where it is converged.
pub const MAX_KB: f64 = 25.0;

/// Largest λ/L accepted (beyond, the wave is a quasi-static swell with periods of minutes).
pub const MAX_LAMBDA_OVER_L: f64 = 100.0;

/// Largest wave steepness H/λ (Stokes' breaking limit ≈ 1/7), for `--steepness` and `--amplitude`.
pub use crate::config::MAX_STEEPNESS;

/// A number printed compactly for messages (4 significant digits, scientific when large/small).
pub fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{v:.3e}")
    }
}

/// The number of values of a SPEC given to `--{option}` must not exceed [`MAX_SPEC_VALUES`].
pub fn spec_count(option: &str, count: usize) -> CliResult<()> {
    if count > MAX_SPEC_VALUES {
        return Err(CliError::input(format!(
            "--{option}: {count} values; the limit is {MAX_SPEC_VALUES} per command"
        )));
    }
    Ok(())
}

/// `section --segments N` within [`SEGMENTS`].
pub fn segments(n: usize) -> CliResult<usize> {
    let (lo, hi) = SEGMENTS;
    if n < lo || n > hi {
        return Err(CliError::input(format!(
            "--segments: {n} is outside the accepted range {lo}..={hi}"
        )));
    }
    Ok(n)
}

/// `sweep --shard K/N` and `--jobs N` (the λ sweep and the seed batch).
pub fn shard_and_jobs(
    shard: Option<&str>,
    jobs_arg: Option<usize>,
) -> CliResult<(Option<timesim::Shard>, Option<usize>)> {
    use crate::error::Classify as _;
    let shard = shard
        .map(|s| s.parse::<timesim::Shard>())
        .transpose()
        .input_err(|| "--shard".to_string())?;
    Ok((shard, jobs(jobs_arg)?))
}

/// `sweep --jobs N`: 1 ≤ N ≤ [`MAX_JOBS`].
pub fn jobs(n: Option<usize>) -> CliResult<Option<usize>> {
    match n {
        Some(0) => Err(CliError::input("--jobs: 0 must be at least 1")),
        Some(j) if j > MAX_JOBS => Err(CliError::input(format!(
            "--jobs: {j} exceeds the limit of {MAX_JOBS} worker threads"
        ))),
        other => Ok(other),
    }
}

/// Size `b` \[m\] of the hull's sections for the frequency limit: the larger of half-beam and draft.
pub fn section_size(hull: &Hull) -> f64 {
    let h = hull.hydrostatics();
    (0.5 * h.beam).max(h.draft)
}

/// Largest radiation frequency [rad/s] the section solver is trusted at for size `b` \[m\]
/// and gravity `g` [m/s²]: ω = √([`MAX_KB`]·g/b).
pub fn max_section_omega(b: f64, g: f64) -> f64 {
    (MAX_KB * g / b).sqrt()
}

/// A regular head wave on a hull, computed from the hull's data alone.
#[derive(Debug, Clone, Copy)]
pub struct WaveCase {
    /// λ/L.
    pub lambda_over_l: f64,
    /// Wave length λ \[m\].
    pub wavelength: f64,
    /// Wave frequency ω0 [rad/s].
    pub omega0: f64,
    /// Encounter frequency ω_e = ω0 + k U [rad/s].
    pub omega_e: f64,
}

impl WaveCase {
    /// The wave of λ/L `lambda_over_l` on `hull` at speed `speed` [m/s] (deep water).
    pub fn new(hull: &Hull, speed: f64, lambda_over_l: f64) -> Self {
        let wavelength = lambda_over_l * hull.lpp;
        let k = 2.0 * PI / wavelength;
        let omega0 = (hull.g * k).sqrt();
        WaveCase {
            lambda_over_l,
            wavelength,
            omega0,
            omega_e: omega0 + k * speed,
        }
    }

    /// Encounter period T_e \[s\].
    pub fn encounter_period(&self) -> f64 {
        2.0 * PI / self.omega_e
    }
}

/// `--{option}` λ/L values: each ≤ [`MAX_LAMBDA_OVER_L`], and long enough that the strip theory's
/// sections are solved at encounter frequencies inside the solver's validity (K·b ≤ [`MAX_KB`]).
pub fn wavelengths(option: &str, hull: &Hull, speed: f64, lambdas: &[f64]) -> CliResult<()> {
    spec_count(option, lambdas.len())?;
    let b = section_size(hull);
    let omega_max = max_section_omega(b, hull.g);
    for &l in lambdas {
        if l > MAX_LAMBDA_OVER_L {
            return Err(CliError::input(format!(
                "--{option}: λ/L = {} exceeds the limit {MAX_LAMBDA_OVER_L}",
                num(l)
            )));
        }
        let w = WaveCase::new(hull, speed, l);
        if w.omega_e.is_nan() || w.omega_e > omega_max {
            return Err(CliError::input(format!(
                "--{option}: λ/L = {} is too short a wave for this hull: its encounter frequency \
                 ω_e = {} rad/s exceeds the section solver's validity limit {} rad/s \
                 (K·b = ω_e²·b/g ≤ {MAX_KB} with b = {} m); the shortest valid λ/L at {} m/s is \
                 about {}",
                num(l),
                num(w.omega_e),
                num(omega_max),
                num(b),
                num(speed),
                num(shortest_lambda(hull, speed, omega_max))
            )));
        }
    }
    Ok(())
}

/// Highest `ξ = ω²(B/2)/g` (B the waterline beam of the widest section) at which every section of
/// a hull is still solved rather than taken from the high-frequency asymptotic branch of its
/// frequency table ([`hydro_coeffs::section::MAX_XI`]; docs/theory.md §2.8).
pub const ASYMPTOTIC_XI: f64 = hydro_coeffs::section::MAX_XI;

/// Encounter frequency [rad/s] above which the widest section of `hull` is in the asymptotic
/// branch: ω = √([`ASYMPTOTIC_XI`]·g/(B/2)).
pub fn asymptotic_omega(hull: &Hull) -> f64 {
    (ASYMPTOTIC_XI * hull.g / (0.5 * hull.hydrostatics().beam)).sqrt()
}

/// `--{option}` λ/L values of the frequency-domain commands (`rao`): each ≤
/// [`MAX_LAMBDA_OVER_L`]; any short wave is accepted (bounded time and memory: nothing is solved
/// above [`ASYMPTOTIC_XI`]), and the waves whose encounter frequency lies beyond
/// [`asymptotic_omega`] are named in a warning on standard error.
pub fn frequency_domain_wavelengths(
    option: &str,
    hull: &Hull,
    speed: f64,
    lambdas: &[f64],
) -> CliResult<()> {
    spec_count(option, lambdas.len())?;
    if let Some(&l) = lambdas.iter().find(|&&l| l > MAX_LAMBDA_OVER_L) {
        return Err(CliError::input(format!(
            "--{option}: λ/L = {} exceeds the limit {MAX_LAMBDA_OVER_L}",
            num(l)
        )));
    }
    let omega_a = asymptotic_omega(hull);
    let beyond: Vec<f64> = lambdas
        .iter()
        .copied()
        .filter(|&l| WaveCase::new(hull, speed, l).omega_e > omega_a)
        .collect();
    asymptotic_warning(option, "λ/L", &beyond, lambdas.len(), omega_a);
    Ok(())
}

/// The warning for values of `--{option}` served by the high-frequency asymptotic branch.
pub fn asymptotic_warning(option: &str, what: &str, beyond: &[f64], of: usize, omega_a: f64) {
    if beyond.is_empty() {
        return;
    }
    let list: Vec<String> = beyond.iter().take(5).map(|v| num(*v)).collect();
    crate::ui::warn(format!(
        "--{option}: {} of {of} values ({what} {}{}) meet the hull at encounter frequencies above \
         {} rad/s (ξ = ω_e²·(B/2)/g > {ASYMPTOTIC_XI} for the widest section): their sectional \
         coefficients come from the high-frequency asymptotic branch (a33 → a33∞, b33 and the \
         diffraction decaying; docs/theory.md §2.8), where the motions are close to zero",
        beyond.len(),
        list.join(", "),
        if beyond.len() > 5 { ", …" } else { "" },
        num(omega_a)
    ));
}

/// Shortest λ/L whose encounter frequency is `omega_e_max` (solves ω0 + ω0²U/g = ω_e).
fn shortest_lambda(hull: &Hull, speed: f64, omega_e_max: f64) -> f64 {
    let g = hull.g;
    let omega0 = if speed > 0.0 {
        let a = speed / g;
        ((1.0 + 4.0 * a * omega_e_max).sqrt() - 1.0) / (2.0 * a)
    } else {
        omega_e_max
    };
    2.0 * PI * g / (omega0 * omega0) / hull.lpp
}

/// `--{option}` radiation (encounter) frequencies on a section of size `b` \[m\]: each within the
/// solver's validity (K·b ≤ [`MAX_KB`]). Returns the indices of the values beyond it.
pub fn frequencies_beyond(b: f64, g: f64, omegas: &[f64]) -> Vec<usize> {
    let omega_max = max_section_omega(b, g);
    omegas
        .iter()
        .enumerate()
        .filter(|(_, w)| w.is_finite() && **w > omega_max)
        .map(|(i, _)| i)
        .collect()
}

/// Step, duration and step count of one regular-wave run, as the library will choose them.
#[derive(Debug, Clone, Copy)]
pub struct RunPlan {
    /// Time step \[s\].
    pub dt: f64,
    /// Duration \[s\].
    pub duration: f64,
    /// Steps.
    pub steps: u64,
}

/// Checks `--dt`, `--duration` (either may be the default) and the wave height against the
/// limits for `wave` on `hull`; `amplitude` is ζa \[m\] when given by `--amplitude`.
pub fn run_plan(
    hull: &Hull,
    wave: &WaveCase,
    dt: Option<f64>,
    duration: Option<f64>,
    amplitude: Option<f64>,
) -> CliResult<RunPlan> {
    let te = wave.encounter_period();
    let l = num(wave.lambda_over_l);
    if let Some(a) = amplitude {
        let limit = 0.5 * MAX_STEEPNESS * wave.wavelength;
        if a > limit {
            return Err(CliError::input(format!(
                "--amplitude: {} m at λ/L = {l} (λ = {} m) is a steepness H/λ = {} beyond the \
                 breaking limit 1/7; the limit is ζa ≤ λ/14 = {} m",
                num(a),
                num(wave.wavelength),
                num(2.0 * a / wave.wavelength),
                num(limit)
            )));
        }
    }
    let time_scale = (hull.lpp / hull.g).sqrt();
    let memory = timesim::kernels::MEMORY_LENGTH_NONDIM * time_scale;
    let dt_max = (te / MIN_STEPS_PER_PERIOD).min(time_scale);
    let dt_value = match dt {
        Some(dt) => {
            if dt > dt_max {
                let why = if te / MIN_STEPS_PER_PERIOD <= time_scale {
                    format!(
                        "at least {MIN_STEPS_PER_PERIOD} steps per encounter period T_e = {} s at \
                         λ/L = {l}",
                        num(te)
                    )
                } else {
                    format!(
                        "at least 30 kernel samples over the memory t_m = 30·√(L/g) = {} s",
                        num(memory)
                    )
                };
                return Err(CliError::input(format!(
                    "--dt: {} s is too large; the limit is {} s ({why})",
                    num(dt),
                    num(dt_max)
                )));
            }
            let samples = memory / dt;
            if samples > MAX_KERNEL_SAMPLES as f64 {
                return Err(CliError::input(format!(
                    "--dt: {} s is too small; the limit is {} s (the kernels' memory \
                     t_m = {} s would need {} samples, at most {MAX_KERNEL_SAMPLES})",
                    num(dt),
                    num(memory / MAX_KERNEL_SAMPLES as f64),
                    num(memory),
                    num(samples)
                )));
            }
            dt
        }
        None => timesim::default_time_step(te, hull.lpp),
    };
    let duration_value = duration.unwrap_or(30.0 * te);
    if duration_value < MIN_PERIODS * te {
        return Err(CliError::input(format!(
            "--duration: {} s is too short; the limit is {} s ({MIN_PERIODS} encounter periods of \
             T_e = {} s at λ/L = {l}: 5 are discarded as transient, at least 5 analysed)",
            num(duration_value),
            num(MIN_PERIODS * te),
            num(te)
        )));
    }
    let steps = (duration_value / dt_value).floor();
    if steps > MAX_STEPS as f64 {
        let (option, what) = match (duration, dt) {
            (Some(_), _) => ("duration", format!("{} s", num(duration_value))),
            (None, Some(_)) => ("dt", format!("{} s", num(dt_value))),
            (None, None) => ("lambda", l.clone()),
        };
        return Err(CliError::input(format!(
            "--{option}: {what} needs {} time steps ({} s at dt = {} s); the limit is \
             {MAX_STEPS} steps",
            num(steps),
            num(duration_value),
            num(dt_value)
        )));
    }
    Ok(RunPlan {
        dt: dt_value,
        duration: duration_value,
        steps: steps as u64,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compact_numbers() {
        assert_eq!(num(0.1), "0.1");
        assert_eq!(num(1e308), "1.000e308");
        assert_eq!(num(12.34567), "12.3457");
        assert_eq!(num(2e-9), "2.000e-9");
    }

    #[test]
    fn counts_and_jobs() {
        assert!(spec_count("omega", MAX_SPEC_VALUES).is_ok());
        assert!(spec_count("omega", MAX_SPEC_VALUES + 1).is_err());
        assert!(jobs(Some(10000)).is_err());
        assert!(jobs(Some(0)).is_err());
        assert_eq!(jobs(Some(3)).unwrap(), Some(3));
        assert!(segments(2).is_err());
        assert!(segments(32).is_ok());
    }
}
