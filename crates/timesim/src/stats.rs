//! Steady-state statistics of a regular-wave run (docs/theory.md §10): per-period peaks refined by
//! a parabola, their means, and the first harmonic at the encounter frequency.

use std::f64::consts::PI;
use std::ops::ControlFlow;

use thiserror::Error;

use crate::observe::{Observer, ObserverError, RunInfo, StepSample};

/// Steady-state statistics of one mode (heave or pitch) of a regular-wave run (docs/theory.md §10).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, Default)]
pub struct MotionStatistics {
    /// Mean of the per-period maxima [m or rad] (signed).
    pub max_mean: f64,
    /// Mean of the per-period minima [m or rad] (signed).
    pub min_mean: f64,
    /// Positive peak magnitude |x⁺| [m or rad] (= `max_mean.abs()`, docs/theory.md §10's H⁺ numerator).
    pub positive_peak: f64,
    /// Negative peak magnitude |x⁻| [m or rad] (= `min_mean.abs()`).
    pub negative_peak: f64,
    /// Mean value over the analysed periods [m or rad].
    pub mean: f64,
    /// First-harmonic amplitude |x̂| at ω_e over the analysed periods [m or rad].
    pub harmonic_amplitude: f64,
    /// First-harmonic phase arg x̂ \[rad\] with x ≈ |x̂| cos(ω_e t + phase) (wave crest at O at t = 0).
    pub harmonic_phase: f64,
    /// Largest relative difference of successive per-period maxima (settling indicator, docs/theory.md §10
    /// asks < 0.5%).
    pub peak_spread: f64,
}

/// Per-mode accumulator of [`PeakStatistics`].
#[derive(Debug, Clone, Default)]
struct ModePeaks {
    /// Last three samples (time, value) for local-extremum detection.
    prev: [(f64, f64); 3],
    count: usize,
    /// Per-period window: largest refined local maximum / smallest minimum found in it.
    window_max: Vec<f64>,
    window_min: Vec<f64>,
    /// Raw sample extremes per window (fallback if no interior extremum was detected).
    raw_max: Vec<f64>,
    raw_min: Vec<f64>,
    /// Trapezoid sums over the analysed interval: ∫x, ∫x cos ω t, ∫x sin ω t.
    sum: f64,
    sum_cos: f64,
    sum_sin: f64,
}

/// Vertex of the parabola through three equally spaced samples (t0 − h, y0), (t0, y1), (t0 + h, y2):
/// returns (t, y) of the extremum; the refined peak is accurate to O((ωh)⁴) instead of O((ωh)²).
fn parabolic_vertex(h: f64, t1: f64, y0: f64, y1: f64, y2: f64) -> (f64, f64) {
    let denom = y0 - 2.0 * y1 + y2;
    if denom == 0.0 {
        return (t1, y1);
    }
    let s = 0.5 * (y0 - y2) / denom;
    let s = s.clamp(-1.0, 1.0);
    (t1 + s * h, y1 - 0.25 * (y0 - y2) * s)
}

/// Steady-state positive/negative peaks and first harmonics of heave and pitch (docs/theory.md §10).
///
/// The run is cut into whole encounter periods counted back from its end. The leading periods are
/// discarded (at least `discard_periods`, default 5); on each remaining period the maximum and the
/// minimum are found (local extrema refined by a parabola through three samples) and averaged over
/// the periods. The first harmonic at ω_e over the same interval gives amplitude and phase.
/// All storage is allocated in `begin`; `observe` does not allocate.
#[derive(Debug, Clone)]
pub struct PeakStatistics {
    /// Minimum number of leading periods discarded.
    pub discard_periods: usize,
    /// Minimum number of periods that must remain for analysis.
    pub min_periods: usize,
    period: f64,
    omega: f64,
    t_end: f64,
    t_start: f64,
    windows: usize,
    dt: f64,
    heave: ModePeaks,
    pitch: ModePeaks,
    started: bool,
}

impl Default for PeakStatistics {
    fn default() -> Self {
        Self::new(5, 5)
    }
}

/// Error of the statistics when the run is too short for the requested analysis.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StatisticsError {
    /// Fewer whole periods than discard + analysis needs.
    #[error("run of {duration} s holds {periods} encounter periods of {period} s; need ≥ {needed} ({discard} discarded + {analyse} analysed)")]
    TooShort {
        /// Run duration \[s\].
        duration: f64,
        /// Encounter period \[s\].
        period: f64,
        /// Whole periods in the run.
        periods: usize,
        /// Periods needed.
        needed: usize,
        /// Periods discarded.
        discard: usize,
        /// Periods analysed.
        analyse: usize,
    },
    /// `begin` was not called, or the period is invalid.
    #[error("peak statistics not initialised with a valid encounter period ({period} s)")]
    NotInitialised {
        /// Period given \[s\].
        period: f64,
    },
}

impl PeakStatistics {
    /// Discard at least `discard_periods` leading periods; require `min_periods` analysed periods.
    pub fn new(discard_periods: usize, min_periods: usize) -> Self {
        PeakStatistics {
            discard_periods,
            min_periods,
            period: 0.0,
            omega: 0.0,
            t_end: 0.0,
            t_start: 0.0,
            windows: 0,
            dt: 0.0,
            heave: ModePeaks::default(),
            pitch: ModePeaks::default(),
            started: false,
        }
    }

    /// Number of whole periods a run of `duration` \[s\] and `period` \[s\] holds, with the tolerance
    /// of a tiny round-off.
    pub fn whole_periods(duration: f64, period: f64) -> usize {
        ((duration / period) * (1.0 + 1e-9)).floor() as usize
    }

    fn setup(&mut self, info: &RunInfo) {
        self.period = info.encounter_period;
        self.omega = info.omega_e;
        self.dt = info.dt;
        self.t_end = info.duration;
        let periods = if self.period > 0.0 && self.period.is_finite() {
            Self::whole_periods(info.duration, self.period)
        } else {
            0
        };
        self.windows = periods.saturating_sub(self.discard_periods);
        self.t_start = self.t_end - self.windows as f64 * self.period;
        for m in [&mut self.heave, &mut self.pitch] {
            *m = ModePeaks::default();
            m.window_max = vec![f64::NEG_INFINITY; self.windows];
            m.window_min = vec![f64::INFINITY; self.windows];
            m.raw_max = vec![f64::NEG_INFINITY; self.windows];
            m.raw_min = vec![f64::INFINITY; self.windows];
        }
        self.started = true;
    }

    /// Window index of time `t` (0 = first analysed period), or None outside the analysed part.
    #[inline]
    fn window(&self, t: f64) -> Option<usize> {
        if self.windows == 0 || t < self.t_start - 1e-9 * self.period {
            return None;
        }
        let i = ((t - self.t_start) / self.period).floor();
        if i < 0.0 {
            Some(0)
        } else {
            Some((i as usize).min(self.windows - 1))
        }
    }

    /// Window index of a refined extremum at time `tv`, if it lies in the analysed interval.
    #[inline]
    fn extremum_window(&self, tv: f64) -> Option<usize> {
        if self.windows == 0 || tv < self.t_start || tv > self.t_end {
            return None;
        }
        let i = ((tv - self.t_start) / self.period).floor().max(0.0) as usize;
        Some(i.min(self.windows - 1))
    }

    pub(crate) fn push(&mut self, t: f64, heave: f64, pitch: f64) {
        let h = self.dt;
        // Trapezoid weights over [t_start, t_end]: a sample's weight is the overlap of
        // [t − h/2, t + h/2] with the interval (the end samples get h/2).
        let lo = (t - 0.5 * h).max(self.t_start);
        let hi = (t + 0.5 * h).min(self.t_end);
        let weight = (hi - lo).max(0.0);
        let (c, s) = if weight > 0.0 {
            ((self.omega * t).cos(), (self.omega * t).sin())
        } else {
            (0.0, 0.0)
        };
        let w_raw = self.window(t);
        for mode in 0..2 {
            let x = if mode == 0 { heave } else { pitch };
            let m = if mode == 0 { &self.heave } else { &self.pitch };
            // Local extremum at the middle of the last three samples (previous two + this one).
            let mut found: Option<(bool, f64, f64)> = None;
            if m.count >= 2 {
                let (_, y0) = m.prev[1];
                let (t1, y1) = m.prev[2];
                let y2 = x;
                let is_max = y1 >= y0 && y1 > y2;
                let is_min = y1 <= y0 && y1 < y2;
                if is_max || is_min {
                    let (tv, yv) = parabolic_vertex(h, t1, y0, y1, y2);
                    found = Some((is_max, tv, yv));
                }
            }
            let ext_window = found.and_then(|(_, tv, _)| self.extremum_window(tv));
            let m = if mode == 0 {
                &mut self.heave
            } else {
                &mut self.pitch
            };
            if weight > 0.0 {
                m.sum += weight * x;
                m.sum_cos += weight * x * c;
                m.sum_sin += weight * x * s;
            }
            if let Some(w) = w_raw {
                m.raw_max[w] = m.raw_max[w].max(x);
                m.raw_min[w] = m.raw_min[w].min(x);
            }
            if let (Some((is_max, _, yv)), Some(w)) = (found, ext_window) {
                if is_max {
                    m.window_max[w] = m.window_max[w].max(yv);
                } else {
                    m.window_min[w] = m.window_min[w].min(yv);
                }
            }
            m.prev = [m.prev[1], m.prev[2], (t, x)];
            m.count += 1;
        }
    }

    fn mode_result(&self, m: &ModePeaks) -> MotionStatistics {
        let n = self.windows;
        let mut max_sum = 0.0;
        let mut min_sum = 0.0;
        let mut spread: f64 = 0.0;
        let mut last_max: Option<f64> = None;
        for w in 0..n {
            let mx = if m.window_max[w].is_finite() {
                m.window_max[w]
            } else {
                m.raw_max[w]
            };
            let mn = if m.window_min[w].is_finite() {
                m.window_min[w]
            } else {
                m.raw_min[w]
            };
            max_sum += mx;
            min_sum += mn;
            if let Some(lm) = last_max {
                let scale = mx.abs().max(lm.abs());
                if scale > 0.0 {
                    spread = spread.max((mx - lm).abs() / scale);
                }
            }
            last_max = Some(mx);
        }
        let len = n as f64 * self.period;
        let (max_mean, min_mean) = (max_sum / n as f64, min_sum / n as f64);
        // First harmonic: x̂ = (2/T_total) ∫ x e^{−iωt} dt, x ≈ Re[x̂ e^{iωt}].
        let re = 2.0 * m.sum_cos / len;
        let im = -2.0 * m.sum_sin / len;
        MotionStatistics {
            max_mean,
            min_mean,
            positive_peak: max_mean.abs(),
            negative_peak: min_mean.abs(),
            mean: m.sum / len,
            harmonic_amplitude: re.hypot(im),
            harmonic_phase: im.atan2(re),
            peak_spread: spread,
        }
    }

    /// The statistics of heave and pitch, `(heave, pitch, periods analysed, periods discarded)`.
    pub fn result(
        &self,
    ) -> Result<(MotionStatistics, MotionStatistics, usize, usize), StatisticsError> {
        if !self.started || self.period <= 0.0 || !self.period.is_finite() {
            return Err(StatisticsError::NotInitialised {
                period: self.period,
            });
        }
        let periods = Self::whole_periods(self.t_end, self.period);
        if self.windows < self.min_periods {
            return Err(StatisticsError::TooShort {
                duration: self.t_end,
                period: self.period,
                periods,
                needed: self.discard_periods + self.min_periods,
                discard: self.discard_periods,
                analyse: self.min_periods,
            });
        }
        Ok((
            self.mode_result(&self.heave),
            self.mode_result(&self.pitch),
            self.windows,
            periods - self.windows,
        ))
    }

    /// Minimum run duration \[s\] for `period` \[s\] with the default 5 + 5 periods plus `extra`.
    pub fn minimum_duration(period: f64, discard: usize, analyse: usize) -> f64 {
        (discard + analyse) as f64 * period
    }
}

impl Observer for PeakStatistics {
    fn begin(&mut self, info: &RunInfo) -> Result<(), ObserverError> {
        self.setup(info);
        Ok(())
    }
    fn observe(&mut self, s: &StepSample) -> Result<ControlFlow<()>, ObserverError> {
        self.push(s.time, s.heave, s.pitch);
        Ok(ControlFlow::Continue(()))
    }
}

/// Phase difference a − b wrapped into (−π, π] \[rad\].
pub fn wrap_phase(d: f64) -> f64 {
    let mut x = d % (2.0 * PI);
    if x > PI {
        x -= 2.0 * PI;
    } else if x <= -PI {
        x += 2.0 * PI;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(dt: f64, steps: usize, omega: f64) -> RunInfo {
        RunInfo {
            dt,
            steps,
            duration: dt * steps as f64,
            speed: 0.0,
            omega_e: omega,
            encounter_period: 2.0 * PI / omega,
            wave_amplitude: 1.0,
            wavenumber: 0.01,
            hydrostatics: "linear".into(),
            initial_heave: 0.0,
            initial_pitch: 0.0,
        }
    }

    fn sample(step: usize, t: f64, h: f64, p: f64) -> StepSample {
        StepSample::at_rest_except(step, t, h, p)
    }

    #[test]
    fn peaks_of_an_asymmetric_signal() {
        // x = 0.3 + 2 cos(ωt + 0.7) + 0.5 cos(2ωt + 0.2): exact extremes from a dense search; with
        // only 40 samples per period the parabolic refinement must recover them to ~(ωdt)⁴ ≈ 1e-4.
        let omega = 0.6;
        let period = 2.0 * PI / omega;
        let dt = period / 40.0;
        let steps = 40 * 15;
        let f = |t: f64| 0.3 + 2.0 * (omega * t + 0.7).cos() + 0.5 * (2.0 * omega * t + 0.2).cos();
        let (mut exact_max, mut exact_min) = (f64::MIN, f64::MAX);
        for i in 0..200_000 {
            let v = f(i as f64 * period / 200_000.0);
            exact_max = exact_max.max(v);
            exact_min = exact_min.min(v);
        }
        let mut ps = PeakStatistics::default();
        ps.begin(&info(dt, steps, omega)).unwrap();
        for s in 1..=steps {
            let t = s as f64 * dt;
            assert!(ps
                .observe(&sample(s, t, f(t), -f(t)))
                .unwrap()
                .is_continue());
        }
        let (h, p, n, d) = ps.result().unwrap();
        println!(
            "max {} vs {exact_max}, min {} vs {exact_min}, mean {}, |x̂| {} phase {}",
            h.max_mean, h.min_mean, h.mean, h.harmonic_amplitude, h.harmonic_phase
        );
        assert_eq!((n, d), (10, 5));
        // Parabolic refinement error ~ (ωdt)⁴/… ≈ 3e-3 relative for a 2nd harmonic at 40 pts/period.
        assert!((h.max_mean - exact_max).abs() < 3e-3 * exact_max.abs());
        assert!((h.min_mean - exact_min).abs() < 3e-3 * exact_min.abs());
        assert!((p.max_mean + exact_min).abs() < 3e-3 * exact_min.abs());
        // Trapezoid over whole periods of a band-limited periodic signal is exact to round-off.
        assert!((h.mean - 0.3).abs() < 1e-9);
        assert!((h.harmonic_amplitude - 2.0).abs() < 1e-9);
        assert!((h.harmonic_phase - 0.7).abs() < 1e-9);
        assert!(h.peak_spread < 1e-3);
    }

    #[test]
    fn too_short_is_an_error() {
        let mut ps = PeakStatistics::default();
        ps.begin(&info(0.1, 50, 1.0)).unwrap();
        assert!(matches!(ps.result(), Err(StatisticsError::TooShort { .. })));
        assert!((wrap_phase(3.0 * PI) - PI).abs() < 1e-12);
    }
}
