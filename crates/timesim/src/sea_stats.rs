//! Sea-state statistics of a time record and their frequency-domain predictions (docs/theory.md §9).
//!
//! * From a record `x_i = x(i·Δt)` (ramp discarded): mean, standard deviation, significant
//!   amplitude `2σ`, the mean of the one-third highest crests and of the one-third deepest troughs
//!   (separately: the nonlinear asymmetry), the extremes, the mean zero-upcrossing period, and the
//!   spectral moments `m0` (the variance) and `m2` (the variance of the derivative, by central
//!   differences, which bias it by `−(ωΔt)²/3`, < 0.1% at ω = 1 rad/s, Δt = 0.05 s). Cycles are
//!   delimited by the up-crossings of the record's mean; crests and troughs are the largest and
//!   smallest value of each cycle, measured from the equilibrium 0 (not from the mean), so a mean
//!   offset shows in them as it does in docs/theory.md §10's H±.
//! * From the frequency domain: `m_n = ∫ ω_e^n |H(ω)|² S(ω) dω` over the wave frequency (docs/theory.md §9:
//!   the variance does not depend on the variable), the significant amplitude `2√m0`,
//!   `T_z = 2π√(m0/m2)` and, for a narrow-banded Gaussian response (Rayleigh peaks), the mean of
//!   the one-third highest crests `2.0034√m0` (Longuet-Higgins 1952: H1/3 = 4.0068√m0 for
//!   the exact Rayleigh third) and the expected number of up-crossings of a level `h` in a time T,
//!   `T/T_z · exp(−h²/(2m0))` (Rice).
//! * The sampling scatter of the variance of a Gaussian record of length T:
//!   `std(σ̂²) = √(2π ∫S_R² dω / T)` (from `Var σ̂² = (2/T)∫R(τ)²dτ` and Parseval), so the
//!   relative standard error of `2σ̂` is half of `std(σ̂²)/m0`.
//! * The Welch spectrum (Hann window, 50% overlap) of a record, one-sided, in units²·s/rad over the
//!   encounter frequency ω_e \[rad/s\].

use std::f64::consts::PI;

use rustfft::{num_complex::Complex64 as C64, FftPlanner};
use thiserror::Error;

/// Errors of the statistics.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SeaStatsError {
    /// The record is too short for the statistic asked for.
    #[error("record of {len} samples is too short for {what} (needs at least {needed})")]
    TooShort {
        /// What was asked.
        what: &'static str,
        /// Samples available.
        len: usize,
        /// Samples needed.
        needed: usize,
    },
    /// A value of the record or an argument is not finite or out of range.
    #[error("invalid `{field}` = {value}")]
    Invalid {
        /// Name.
        field: &'static str,
        /// Value.
        value: f64,
    },
}

/// Statistics of one record (units of the record: m, rad, …).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct RecordStatistics {
    /// Mean.
    pub mean: f64,
    /// Standard deviation σ.
    pub std: f64,
    /// Significant amplitude `2σ` (= 2√m0 of the record).
    pub significant_amplitude: f64,
    /// Mean of the one-third highest cycle maxima (from 0).
    pub crest_third_mean: f64,
    /// Mean of the one-third deepest cycle minima, as a positive depth below 0.
    pub trough_third_mean: f64,
    /// Largest value.
    pub max: f64,
    /// Smallest value.
    pub min: f64,
    /// Mean zero-upcrossing period \[s\] (record length over the number of up-crossings of the mean).
    pub zero_upcrossing_period: f64,
    /// Number of zero-upcrossing cycles.
    pub cycles: usize,
    /// m0 = variance of the record.
    pub m0: f64,
    /// m2 = variance of the time derivative \[units²/s²\].
    pub m2: f64,
}

impl RecordStatistics {
    /// Crest/trough asymmetry `crest_third_mean / trough_third_mean` (1 for a linear response).
    pub fn asymmetry(&self) -> f64 {
        self.crest_third_mean / self.trough_third_mean
    }
}

/// Statistics of the record `x` sampled at `dt` \[s\] (module docs).
pub fn record_statistics(x: &[f64], dt: f64) -> Result<RecordStatistics, SeaStatsError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(SeaStatsError::Invalid {
            field: "dt",
            value: dt,
        });
    }
    let n = x.len();
    if n < 16 {
        return Err(SeaStatsError::TooShort {
            what: "record statistics",
            len: n,
            needed: 16,
        });
    }
    if let Some(v) = x.iter().find(|v| !v.is_finite()) {
        return Err(SeaStatsError::Invalid {
            field: "record",
            value: *v,
        });
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let m0 = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
    let m2 = x
        .windows(3)
        .map(|w| ((w[2] - w[0]) / (2.0 * dt)).powi(2))
        .sum::<f64>()
        / (n - 2) as f64;
    let (mut crests, mut troughs) = (Vec::new(), Vec::new());
    let mut start: Option<usize> = None;
    let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 1..n {
        if x[i - 1] < mean && x[i] >= mean {
            if start.is_some() {
                crests.push(hi);
                troughs.push(-lo);
            }
            start = Some(i);
            (hi, lo) = (f64::NEG_INFINITY, f64::INFINITY);
        }
        hi = hi.max(x[i]);
        lo = lo.min(x[i]);
    }
    let cycles = crests.len();
    let third = |v: &mut Vec<f64>| {
        v.sort_by(|a, b| b.total_cmp(a));
        let k = (v.len() / 3).max(1).min(v.len());
        if v.is_empty() {
            f64::NAN
        } else {
            v[..k].iter().sum::<f64>() / k as f64
        }
    };
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    Ok(RecordStatistics {
        mean,
        std: m0.sqrt(),
        significant_amplitude: 2.0 * m0.sqrt(),
        crest_third_mean: third(&mut crests),
        trough_third_mean: third(&mut troughs),
        max,
        min,
        zero_upcrossing_period: if cycles > 0 {
            n as f64 * dt / (cycles as f64 + 1.0)
        } else {
            f64::NAN
        },
        cycles,
        m0,
        m2,
    })
}

/// Number of up-crossings of `level` by the record `x` (e.g. relative motion above the freeboard).
pub fn upcrossings(x: &[f64], level: f64) -> usize {
    x.windows(2)
        .filter(|w| w[0] < level && w[1] >= level)
        .count()
}

/// Frequency-domain prediction of a linear response in a sea state.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct SpectralPrediction {
    /// m0 = ∫|H|²S dω \[units²\].
    pub m0: f64,
    /// m2 = ∫ω_e²|H|²S dω \[units²/s²\].
    pub m2: f64,
    /// Significant amplitude 2√m0.
    pub significant_amplitude: f64,
    /// Rayleigh mean of the one-third highest peaks, 2.0034√m0.
    pub third_highest_rayleigh: f64,
    /// Mean zero-upcrossing period 2π√(m0/m2) \[s\].
    pub zero_upcrossing_period: f64,
    /// ∫S_R(ω_e)² dω_e \[units⁴·s/rad\] (for the sampling scatter).
    pub spectrum_square_integral: f64,
}

impl SpectralPrediction {
    /// From the response spectrum on wave frequencies: `omega0[k]` \[rad/s\] ascending,
    /// `omega_e[k]` the encounter frequencies, `density[k] = |H(ω0_k)|² S(ω0_k)` \[units²·s/rad\];
    /// trapezoid rule over ω0. `S_R(ω_e) = density/(dω_e/dω0)` for the square integral.
    pub fn from_response_spectrum(omega0: &[f64], omega_e: &[f64], density: &[f64]) -> Self {
        let (mut m0, mut m2, mut sq) = (0.0, 0.0, 0.0);
        for k in 1..omega0.len() {
            let h = omega0[k] - omega0[k - 1];
            let jac = |i: usize| {
                let (a, b) = if i == 0 { (0, 1) } else { (i - 1, i) };
                (omega_e[b] - omega_e[a]) / (omega0[b] - omega0[a])
            };
            m0 += 0.5 * h * (density[k] + density[k - 1]);
            m2 += 0.5
                * h
                * (density[k] * omega_e[k].powi(2) + density[k - 1] * omega_e[k - 1].powi(2));
            // ∫S_R² dω_e = ∫ (ρ/J)² J dω0 = ∫ ρ²/J dω0.
            sq += 0.5 * h * (density[k].powi(2) / jac(k) + density[k - 1].powi(2) / jac(k - 1));
        }
        SpectralPrediction {
            m0,
            m2,
            significant_amplitude: 2.0 * m0.sqrt(),
            third_highest_rayleigh: 2.0034 * m0.sqrt(),
            zero_upcrossing_period: 2.0 * PI * (m0 / m2).sqrt(),
            spectrum_square_integral: sq,
        }
    }

    /// Relative standard error of the significant amplitude `2σ̂` of a Gaussian record of length
    /// `duration` \[s\]: `½ √(2π∫S_R²/T) / m0` (module docs).
    pub fn significant_amplitude_relative_scatter(&self, duration: f64) -> f64 {
        0.5 * (2.0 * PI * self.spectrum_square_integral / duration).sqrt() / self.m0
    }

    /// Expected number of up-crossings of `level` in `duration` \[s\] (Rice, Gaussian response).
    pub fn expected_upcrossings(&self, level: f64, duration: f64) -> f64 {
        duration / self.zero_upcrossing_period * (-level * level / (2.0 * self.m0)).exp()
    }
}

/// Welch power spectral density of `x` sampled at `dt`: Hann window, segments of `segment` samples,
/// 50% overlap, mean removed per segment. Returns `(ω [rad/s], S [units²·s/rad])`, one-sided,
/// normalised so that `Σ S Δω` equals the variance.
pub fn welch(x: &[f64], dt: f64, segment: usize) -> Result<(Vec<f64>, Vec<f64>), SeaStatsError> {
    if segment < 8 || x.len() < segment {
        return Err(SeaStatsError::TooShort {
            what: "a Welch spectrum",
            len: x.len(),
            needed: segment.max(8),
        });
    }
    let window: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos())
        .collect();
    let u: f64 = window.iter().map(|w| w * w).sum::<f64>() / segment as f64;
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let half = segment / 2;
    let mut psd = vec![0.0; half + 1];
    let mut buf = vec![C64::new(0.0, 0.0); segment];
    let step = segment / 2;
    let mut count = 0usize;
    let mut start = 0;
    while start + segment <= x.len() {
        let seg = &x[start..start + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for ((b, v), w) in buf.iter_mut().zip(seg).zip(&window) {
            *b = C64::new((v - mean) * w, 0.0);
        }
        fft.process(&mut buf);
        for (k, p) in psd.iter_mut().enumerate() {
            *p += buf[k].norm_sqr();
        }
        count += 1;
        start += step;
    }
    let d_omega = 2.0 * PI / (segment as f64 * dt);
    // Two-sided |X|²/(N U) per bin of Δf = 1/(NΔt) → one-sided per rad/s: × 2 Δt /(2π) ... with
    // Σ_k S_k Δω = variance (DC and Nyquist bins counted once).
    let scale = dt / (segment as f64 * u * count as f64 * PI);
    for (k, p) in psd.iter_mut().enumerate() {
        *p *= if k == 0 || k == half {
            0.5 * scale
        } else {
            scale
        };
    }
    let omegas = (0..=half).map(|k| k as f64 * d_omega).collect();
    Ok((omegas, psd))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sine_record_statistics() {
        // x = 1 + 2 sin(ωt): mean 1, σ = √2, crests 3, troughs −(−1) = 1, Tz = 2π/ω, m2 = 2ω²
        // (central-difference bias (ωΔt)²/3 = 3e-4 here, so 1e-3).
        let (w, dt) = (0.6, 0.05);
        let x: Vec<f64> = (0..200_000)
            .map(|i| 1.0 + 2.0 * (w * i as f64 * dt + 0.3).sin())
            .collect();
        let s = record_statistics(&x, dt).unwrap();
        println!("{s:?}");
        assert!((s.mean - 1.0).abs() < 1e-3);
        assert!((s.std - 2f64.sqrt()).abs() < 1e-3);
        assert!((s.crest_third_mean - 3.0).abs() < 1e-3);
        assert!((s.trough_third_mean - 1.0).abs() < 1e-3);
        assert!((s.zero_upcrossing_period / (2.0 * PI / w) - 1.0).abs() < 1e-3);
        assert!((s.m2 / (2.0 * w * w) - 1.0).abs() < 1e-3);
        let up = upcrossings(&x, 2.9);
        println!("up-crossings of 2.9: {up}, cycles {}", s.cycles);
        // One per cycle, plus the partial cycles before the first and after the last up-crossing.
        assert!(up.abs_diff(s.cycles) <= 2);
    }

    #[test]
    fn welch_of_a_sine_integrates_to_its_variance() {
        // Σ S Δω = σ² = a²/2 (Hann leakage stays within the bins around the line).
        let dt = 0.1;
        let x: Vec<f64> = (0..20_000)
            .map(|i| 3.0 * (0.8 * i as f64 * dt).cos())
            .collect();
        let (w, s) = welch(&x, dt, 1024).unwrap();
        let dw = w[1] - w[0];
        let var: f64 = s.iter().sum::<f64>() * dw;
        let peak = w[s
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0];
        println!("Welch: variance {var:.4} (exact 4.5), peak at {peak:.3} rad/s");
        assert!((var / 4.5 - 1.0).abs() < 0.01);
        assert!((peak - 0.8).abs() < dw);
    }

    #[test]
    fn prediction_of_a_flat_band() {
        // |H|²S = 1 on ω0 ∈ [1, 2], U = 0 (ω_e = ω0): m0 = 1, m2 = 7/3, ∫S_R² = 1.
        let w: Vec<f64> = (0..=1000).map(|i| 1.0 + i as f64 / 1000.0).collect();
        let d = vec![1.0; w.len()];
        let p = SpectralPrediction::from_response_spectrum(&w, &w, &d);
        assert!((p.m0 - 1.0).abs() < 1e-12);
        assert!((p.m2 - 7.0 / 3.0).abs() < 1e-6);
        assert!((p.spectrum_square_integral - 1.0).abs() < 1e-9);
        // 3 h record: ½√(2π/10800) = 1.2%.
        let r = p.significant_amplitude_relative_scatter(10_800.0);
        assert!((r - 0.5 * (2.0 * PI / 10_800.0f64).sqrt()).abs() < 1e-12);
    }
}
