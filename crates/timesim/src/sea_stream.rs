//! Streaming forms of the sea-state statistics and of the Welch spectrum (docs/theory.md §9), so
//! that a long run keeps neither its records nor anything that grows with them beyond the cycle
//! extremes.
//!
//! * [`RecordAccumulator`] takes a record sample by sample and returns the same
//!   [`RecordStatistics`] as [`crate::sea_stats::record_statistics`] on the whole record:
//!   - the mean (the same sum in the same order), m2 (the same central differences in the same
//!     order), the extremes, the cycle count, the zero-upcrossing period and the crest and trough
//!     means are bit-identical: cycles are delimited by up-crossings of the mean, which is only
//!     known at the end, so the accumulator keeps the record's *turning points* (the values where
//!     it changes direction, plus its first and last sample). Between two turning points the
//!     record is monotone, so it up-crosses a level m there exactly when the first point is < m and
//!     the second ≥ m, and the largest (smallest) value of a cycle is one of its turning points:
//!     the cycle algorithm run on the turning points yields the same cycles, crests and troughs.
//!     A sea-state record has a few turning points per wave cycle (thousands in 3 h instead of
//!     the ~2·10⁵ samples);
//!   - m0 (the variance) is accumulated by Welford's update instead of the two-pass sum about the
//!     mean: the two differ by rounding only, bounded by ~n·ε relative for n samples (ε = 2.2e-16:
//!     < 5e-11 for 2·10⁵ samples; ~1e-14 in practice, the errors being random).
//! * [`WelchAccumulator`] forms the Welch spectrum of [`crate::sea_stats::welch`] with a ring buffer
//!   of one segment: the same segments, in the same order, with the same arithmetic
//!   (bit-identical; `welch` itself is computed by it).

use std::f64::consts::PI;
use std::sync::Arc;

use num_complex::Complex64 as C64;
use rustfft::{Fft, FftPlanner};

use crate::sea_stats::{assemble, RecordStatistics, SeaStatsError};

/// Streaming statistics of one record sampled at a fixed step (module docs).
#[derive(Debug, Clone)]
pub struct RecordAccumulator {
    dt: f64,
    n: usize,
    sum: f64,
    welford_mean: f64,
    welford_m2: f64,
    derivative_squares: f64,
    last: [f64; 2],
    max: f64,
    min: f64,
    turning: Vec<f64>,
    rising: Option<bool>,
    bad: Option<f64>,
}

impl RecordAccumulator {
    /// An empty accumulator for samples `dt` \[s\] apart, with room reserved for `turning_points`
    /// turning points (more are taken, with an allocation).
    pub fn new(dt: f64, turning_points: usize) -> Self {
        RecordAccumulator {
            dt,
            n: 0,
            sum: -0.0,
            welford_mean: 0.0,
            welford_m2: 0.0,
            derivative_squares: -0.0,
            last: [0.0; 2],
            max: f64::NEG_INFINITY,
            min: f64::INFINITY,
            turning: Vec::with_capacity(turning_points),
            rising: None,
            bad: None,
        }
    }

    /// Takes the next sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        if !x.is_finite() && self.bad.is_none() {
            self.bad = Some(x);
        }
        self.n += 1;
        self.sum += x;
        let d = x - self.welford_mean;
        self.welford_mean += d / self.n as f64;
        self.welford_m2 += d * (x - self.welford_mean);
        if self.n >= 3 {
            self.derivative_squares += ((x - self.last[0]) / (2.0 * self.dt)).powi(2);
        }
        let prev = self.last[1];
        self.last = [prev, x];
        self.max = self.max.max(x);
        self.min = self.min.min(x);
        if self.n == 1 {
            self.turning.push(x);
        } else if x > prev {
            if self.rising == Some(false) {
                self.turning.push(prev);
            }
            self.rising = Some(true);
        } else if x < prev {
            if self.rising == Some(true) {
                self.turning.push(prev);
            }
            self.rising = Some(false);
        }
    }

    /// Samples taken.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether no sample was taken.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Turning points kept so far (the memory the accumulator needs beyond its fixed part).
    pub fn turning_points(&self) -> usize {
        self.turning.len()
    }

    /// The statistics of the samples taken (the errors of
    /// [`crate::sea_stats::record_statistics`]).
    pub fn statistics(&self) -> Result<RecordStatistics, SeaStatsError> {
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(SeaStatsError::Invalid {
                field: "dt",
                value: self.dt,
            });
        }
        if self.n < 16 {
            return Err(SeaStatsError::TooShort {
                what: "record statistics",
                len: self.n,
                needed: 16,
            });
        }
        if let Some(v) = self.bad {
            return Err(SeaStatsError::Invalid {
                field: "record",
                value: v,
            });
        }
        let mut points = self.turning.clone();
        points.push(self.last[1]);
        let n = self.n as f64;
        Ok(assemble(
            &points,
            self.n,
            self.dt,
            [
                self.sum / n,
                self.welford_m2 / n,
                self.derivative_squares / (self.n - 2) as f64,
                self.max,
                self.min,
            ],
        ))
    }
}

/// Streaming Welch spectrum: Hann window, segments of `segment` samples, 50% overlap, mean
/// removed per segment (module docs; [`crate::sea_stats::welch`] for the normalisation).
#[derive(Clone)]
pub struct WelchAccumulator {
    dt: f64,
    segment: usize,
    window: Vec<f64>,
    ring: Vec<f64>,
    taken: usize,
    fft: Arc<dyn Fft<f64>>,
    buf: Vec<C64>,
    scratch: Vec<C64>,
    psd: Vec<f64>,
    count: usize,
}

impl std::fmt::Debug for WelchAccumulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // The settings and the progress; the window, ring, FFT plan and buffers are left out.
        let Self {
            dt,
            segment,
            taken,
            count,
            ..
        } = self;
        f.debug_struct("WelchAccumulator")
            .field("dt", dt)
            .field("segment", segment)
            .field("taken", taken)
            .field("segments", count)
            .finish_non_exhaustive()
    }
}

impl WelchAccumulator {
    /// An accumulator for samples `dt` \[s\] apart and segments of `segment` (≥ 8) samples.
    pub fn new(dt: f64, segment: usize) -> Result<Self, SeaStatsError> {
        if segment < 8 {
            return Err(SeaStatsError::TooShort {
                what: "a Welch spectrum",
                len: segment,
                needed: 8,
            });
        }
        let fft = FftPlanner::new().plan_fft_forward(segment);
        let scratch = vec![C64::new(0.0, 0.0); fft.get_inplace_scratch_len()];
        Ok(WelchAccumulator {
            dt,
            segment,
            window: (0..segment)
                .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos())
                .collect(),
            ring: vec![0.0; segment],
            taken: 0,
            fft,
            buf: vec![C64::new(0.0, 0.0); segment],
            scratch,
            psd: vec![0.0; segment / 2 + 1],
            count: 0,
        })
    }

    /// Takes the next sample; every half segment (once a segment is full) transforms the last
    /// `segment` samples. Allocation-free.
    pub fn push(&mut self, x: f64) {
        let n = self.segment;
        self.ring[self.taken % n] = x;
        self.taken += 1;
        if self.taken < n || !(self.taken - n).is_multiple_of(n / 2) {
            return;
        }
        // Oldest sample of the segment first.
        let start = self.taken % n;
        let ordered = || self.ring[start..].iter().chain(&self.ring[..start]);
        let mean = ordered().sum::<f64>() / n as f64;
        for ((b, v), w) in self.buf.iter_mut().zip(ordered()).zip(&self.window) {
            *b = C64::new((v - mean) * w, 0.0);
        }
        self.fft
            .process_with_scratch(&mut self.buf, &mut self.scratch);
        for (p, b) in self.psd.iter_mut().zip(&self.buf) {
            *p += b.norm_sqr();
        }
        self.count += 1;
    }

    /// Segments transformed so far.
    pub fn segments(&self) -> usize {
        self.count
    }

    /// `(ω [rad/s], S [units²·s/rad])`, one-sided, `Σ S Δω` = the variance; an error before the
    /// first full segment.
    pub fn spectrum(&self) -> Result<(Vec<f64>, Vec<f64>), SeaStatsError> {
        if self.count == 0 {
            return Err(SeaStatsError::TooShort {
                what: "a Welch spectrum",
                len: self.taken,
                needed: self.segment,
            });
        }
        let segment = self.segment as f64;
        let u: f64 = self.window.iter().map(|w| w * w).sum::<f64>() / segment;
        let half = self.segment / 2;
        let d_omega = 2.0 * PI / (segment * self.dt);
        // Two-sided |X|²/(N U) per bin of Δf = 1/(NΔt) → one-sided per rad/s, with
        // Σ_k S_k Δω = variance (DC and Nyquist bins counted once).
        let scale = self.dt / (segment * u * self.count as f64 * PI);
        let psd = self
            .psd
            .iter()
            .enumerate()
            .map(|(k, p)| {
                p * if k == 0 || k == half {
                    0.5 * scale
                } else {
                    scale
                }
            })
            .collect();
        let omegas = (0..=half).map(|k| k as f64 * d_omega).collect();
        Ok((omegas, psd))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sea_stats::{record_statistics, welch};

    /// A narrow-banded irregular record with a mean offset, a slow drift, sampling plateaus
    /// (values rounded to 1e-3, so equal neighbours occur) and a constant stretch.
    fn record(n: usize, dt: f64) -> Vec<f64> {
        let comps: Vec<(f64, f64, f64)> = (0..40)
            .map(|i| {
                let f = i as f64 / 40.0;
                (
                    0.3 * (-8.0 * (f - 0.4).powi(2)).exp(),
                    0.4 + 0.6 * f,
                    7.3 * f * f,
                )
            })
            .collect();
        (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                if (5000..5200).contains(&i) {
                    return 0.25;
                }
                let v: f64 = comps.iter().map(|(a, w, p)| a * (w * t + p).cos()).sum();
                (1000.0 * (0.2 + v + 1e-5 * t)).round() / 1000.0
            })
            .collect()
    }

    #[test]
    fn streaming_statistics_equal_the_record_statistics() {
        let dt = 0.05;
        for n in [16, 17, 1000, 200_000] {
            let x = record(n, dt);
            let batch = record_statistics(&x, dt).unwrap();
            let mut acc = RecordAccumulator::new(dt, 16);
            for &v in &x {
                acc.push(v);
            }
            let s = acc.statistics().unwrap();
            println!(
                "n = {n}: {} turning points, {} cycles; m0 {:e} vs {:e}",
                acc.turning_points(),
                s.cycles,
                s.m0,
                batch.m0
            );
            // Bit-identical: the same sums and the same cycles (module docs).
            let bits = |v: f64| v.to_bits();
            assert_eq!(bits(s.mean), bits(batch.mean));
            assert_eq!(bits(s.m2), bits(batch.m2));
            assert_eq!(s.cycles, batch.cycles);
            for (a, b) in [
                (s.crest_third_mean, batch.crest_third_mean),
                (s.trough_third_mean, batch.trough_third_mean),
                (s.max, batch.max),
                (s.min, batch.min),
                (s.zero_upcrossing_period, batch.zero_upcrossing_period),
            ] {
                assert!(
                    bits(a) == bits(b) || (a.is_nan() && b.is_nan()),
                    "{a} vs {b}"
                );
            }
            // Welford against two passes: rounding only, < n·ε (module docs).
            assert!((s.m0 / batch.m0 - 1.0).abs() < n as f64 * f64::EPSILON);
            assert!((s.std / batch.std - 1.0).abs() < n as f64 * f64::EPSILON);
        }
        // A 2·10⁵-sample record keeps a few turning points per cycle.
        let mut acc = RecordAccumulator::new(dt, 0);
        for v in record(200_000, dt) {
            acc.push(v);
        }
        assert!(
            acc.turning_points() < 200_000 / 20,
            "{}",
            acc.turning_points()
        );
    }

    #[test]
    fn streaming_errors_match_the_record_errors() {
        let dt = 0.1;
        let mut x = record(100, dt);
        let mut acc = RecordAccumulator::new(dt, 0);
        for &v in &x[..10] {
            acc.push(v);
        }
        assert_eq!(
            acc.statistics().unwrap_err(),
            record_statistics(&x[..10], dt).unwrap_err()
        );
        x[40] = f64::INFINITY;
        x[50] = f64::NAN;
        let mut acc = RecordAccumulator::new(dt, 0);
        for &v in &x {
            acc.push(v);
        }
        assert_eq!(
            acc.statistics().unwrap_err(),
            record_statistics(&x, dt).unwrap_err()
        );
    }

    #[test]
    fn streaming_welch_is_the_direct_welch() {
        // `welch` is computed by the accumulator; here against the Welch definition evaluated
        // directly: segments starting at 0, seg/2, … with the DFT by its sum (no FFT), which
        // checks the ring buffer's segment order and the normalisation.
        let (dt, seg) = (0.1, 64);
        let x = record(1000, dt);
        let (w, s) = welch(&x, dt, seg).unwrap();
        let win = |i: usize| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos();
        let u = (0..seg).map(|i| win(i).powi(2)).sum::<f64>() / seg as f64;
        let starts: Vec<usize> = (0..)
            .map(|j| j * seg / 2)
            .take_while(|s| s + seg <= 1000)
            .collect();
        for k in [1, 5, 17] {
            let total: f64 = starts
                .iter()
                .map(|&s0| {
                    let part = &x[s0..s0 + seg];
                    let mean = part.iter().sum::<f64>() / seg as f64;
                    let xk: C64 = (0..seg)
                        .map(|i| {
                            (part[i] - mean)
                                * win(i)
                                * C64::from_polar(1.0, -2.0 * PI * (k * i) as f64 / seg as f64)
                        })
                        .sum();
                    xk.norm_sqr()
                })
                .sum();
            let direct = total * dt / (seg as f64 * u * starts.len() as f64 * PI);
            // FFT vs direct DFT summation: rounding, 1e-10 relative.
            assert!(
                (s[k] / direct - 1.0).abs() < 1e-10,
                "{k}: {} vs {direct}",
                s[k]
            );
        }
        assert!((w[1] - 2.0 * PI / (seg as f64 * dt)).abs() < 1e-15);
    }
}
