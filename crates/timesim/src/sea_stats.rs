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
use std::ops::ControlFlow;

use hydro_coeffs::hull::Hull;
use hydro_coeffs::response::FrequencyResponse;
use num_complex::Complex64 as C64;
use thiserror::Error;

use crate::observe::{Observer, ObserverError, RunInfo, StepSample};
use crate::phasor::PointWaves;
use crate::response_table::ResponseTable;
use crate::sea_stream::{RecordAccumulator, WelchAccumulator};
use crate::wave::{ramp_factor, Spectrum, Wave, WaveField};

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
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    Ok(assemble(x, n, dt, [mean, m0, m2, max, min]))
}

/// The statistics from the moments `[mean, m0, m2, max, min]` of a record of `n` samples at `dt`
/// and the cycle extremes of `points`: the record itself, or the record's turning points (the
/// values where it changes direction, with its first and last sample), which delimit the same
/// cycles and hold the same crests and troughs ([`crate::sea_stream`]).
pub(crate) fn assemble(points: &[f64], n: usize, dt: f64, moments: [f64; 5]) -> RecordStatistics {
    let [mean, m0, m2, max, min] = moments;
    let (mut crests, mut troughs) = (Vec::new(), Vec::new());
    let mut start: Option<usize> = None;
    let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 1..points.len() {
        if points[i - 1] < mean && points[i] >= mean {
            if start.is_some() {
                crests.push(hi);
                troughs.push(-lo);
            }
            start = Some(i);
            (hi, lo) = (f64::NEG_INFINITY, f64::INFINITY);
        }
        hi = hi.max(points[i]);
        lo = lo.min(points[i]);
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
    RecordStatistics {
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
    }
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
    let mut acc = WelchAccumulator::new(dt, segment)?;
    for &v in x {
        acc.push(v);
    }
    acc.spectrum()
}

/// Spectral window of [`welch`]: the expected Welch estimate at bin frequency ω_k of a record with
/// one-sided density S(ω) is `∫ S(ω') F(ω_k − ω') dω'` with
/// `F(Δ) = Δt |W(Δ)|² / (2π N U)`, `W` the Hann window's transform (closed form from three
/// Dirichlet kernels), `U = Σw²/N`; `∫F dΔ = 1` (Parseval). Returns F(Δ) \[s/rad\] for a segment
/// of `segment` samples at `dt`.
pub fn hann_spectral_window(delta: f64, dt: f64, segment: usize) -> f64 {
    let n = segment as f64;
    let dirichlet = |theta: f64| {
        let h = 0.5 * theta * dt;
        let mag = if h.sin().abs() < 1e-12 {
            n
        } else {
            (n * h).sin() / h.sin()
        };
        C64::from_polar(mag, -theta * (n - 1.0) * dt / 2.0)
    };
    let d = 2.0 * PI / (n * dt);
    let w = dirichlet(delta) * 0.5 - (dirichlet(delta - d) + dirichlet(delta + d)) * 0.25;
    let u = 0.375; // mean of the squared Hann window
    dt * w.norm_sqr() / (2.0 * PI * n * u)
}

/// Where the relative motion is taken and which levels count as events.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BowPoint {
    /// x of the bow point relative to the origin O \[m, forward\] (the forward perpendicular).
    pub x: f64,
    /// x of midship relative to O \[m\] (where the midship wave elevation is taken).
    pub midship_x: f64,
    /// Freeboard at the bow \[m\] (deck edge above the still waterline): deck immersion when the
    /// relative motion exceeds it.
    pub freeboard: f64,
    /// Draught at the bow \[m\] (still waterline above the keel): emergence when the relative
    /// motion falls below minus it.
    pub draught: f64,
}

impl BowPoint {
    /// The forward perpendicular (x = Lpp/2 from midship) of `hull`, its nearest station's
    /// freeboard and draught.
    pub fn of_hull(hull: &Hull) -> Self {
        let x_fp = 0.5 * hull.lpp;
        let st = hull
            .stations
            .iter()
            .min_by(|a, b| (a.x - x_fp).abs().total_cmp(&(b.x - x_fp).abs()));
        let (keel, deck) = st.map_or((0.0, hull.draft), |s| (s.keel_z(), s.deck_z()));
        BowPoint {
            x: x_fp - hull.origin_x(),
            midship_x: -hull.origin_x(),
            freeboard: deck - hull.draft,
            draught: hull.draft - keel,
        }
    }

    /// Relative motion transfer function `ζ(x_b)/ζa − (ξ3 − x_b ξ5)/ζa` for a component of
    /// wavenumber `k` with motion RAOs `motion` (crest at O at t = 0).
    pub fn relative_transfer(&self, k: f64, motion: [C64; 2]) -> C64 {
        C64::from_polar(1.0, k * self.x) - (motion[0] - motion[1] * self.x)
    }
}

/// Takes heave, pitch, the relative motion at the bow and the wave elevation at midship and at
/// the bow after `skip` seconds (the ramp) into streaming statistics ([`crate::sea_stream`]), for
/// [`SeaStateRecorder::statistics`]; memory stays bounded by the records' turning points whatever
/// the run's length. Relative motion `r = ζ(x_b, t) − (x3 − x_b x5)` \[m\], positive when the water
/// rises up the bow. [`SeaStateRecorder::with_records`] also keeps the records themselves,
/// [`SeaStateRecorder::with_spectra`] their Welch spectra. Reserves its buffers in `begin`, so
/// `observe` does not allocate (but for turning points beyond the reserve).
#[derive(Debug, Clone)]
pub struct SeaStateRecorder {
    wave: Wave,
    ramp_time: f64,
    bow: BowPoint,
    skip: f64,
    /// The wave at the bow and midship by rotation (built in `begin`, once the step is known).
    points: Option<PointWaves<2>>,
    dt: f64,
    keep_records: bool,
    spectrum_segment: Option<usize>,
    /// Streaming statistics: heave, pitch, relative bow motion, wave at midship, wave at the bow.
    streams: Vec<RecordAccumulator>,
    /// Welch spectra: wave at midship, heave, pitch.
    spectra: Vec<WelchAccumulator>,
    last_relative: Option<f64>,
    deck_immersions: usize,
    bow_emergences: usize,
    /// Heave \[m\] after the ramp (only with [`SeaStateRecorder::with_records`]).
    pub heave: Vec<f64>,
    /// Pitch \[rad\] (only with records).
    pub pitch: Vec<f64>,
    /// Relative motion at the bow \[m\] (only with records).
    pub relative_bow: Vec<f64>,
    /// Incident-wave elevation at midship \[m\] (only with records).
    pub wave_midship: Vec<f64>,
    /// Incident-wave elevation at the bow \[m\] (only with records).
    pub wave_bow: Vec<f64>,
}

/// Welch spectra of a sea-state run (after the ramp) over the encounter frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordSpectra {
    /// Encounter frequencies ω_e \[rad/s\] of the bins.
    pub omega: Vec<f64>,
    /// Wave elevation at midship \[m²·s/rad\].
    pub wave_midship: Vec<f64>,
    /// Heave \[m²·s/rad\].
    pub heave: Vec<f64>,
    /// Pitch \[rad²·s/rad\].
    pub pitch: Vec<f64>,
    /// Segment length \[samples\] and number of segments averaged.
    pub segment: usize,
    /// Segments averaged.
    pub segments: usize,
}

impl SeaStateRecorder {
    /// A recorder for a run in `wave` with ramp time `ramp_time` \[s\] (the elevation is ramped as
    /// in the run), skipping the first `skip` \[s\].
    pub fn new(wave: Wave, ramp_time: f64, bow: BowPoint, skip: f64) -> Self {
        SeaStateRecorder {
            wave,
            ramp_time,
            bow,
            skip,
            points: None,
            dt: 0.0,
            keep_records: false,
            spectrum_segment: None,
            streams: Vec::new(),
            spectra: Vec::new(),
            last_relative: None,
            deck_immersions: 0,
            bow_emergences: 0,
            heave: Vec::new(),
            pitch: Vec::new(),
            relative_bow: Vec::new(),
            wave_midship: Vec::new(),
            wave_bow: Vec::new(),
        }
    }

    /// Also keep the five records (8 bytes per sample and record) in the public fields.
    pub fn with_records(mut self) -> Self {
        self.keep_records = true;
        self
    }

    /// Also form the Welch spectra of the wave at midship, heave and pitch with segments of
    /// `segment` (≥ 8) samples ([`welch`]); see [`SeaStateRecorder::spectra`].
    pub fn with_spectra(mut self, segment: usize) -> Self {
        self.spectrum_segment = Some(segment);
        self
    }

    /// Statistics of the records, with event counts (module docs); an error before `begin` or
    /// with fewer than 16 samples.
    pub fn statistics(&self) -> Result<SeaStateStatistics, SeaStatsError> {
        let [heave, pitch, relative_bow, wave_midship, wave_bow] = match self.streams.as_slice() {
            [a, b, c, d, e] => [a, b, c, d, e].map(RecordAccumulator::statistics),
            _ => {
                return Err(SeaStatsError::TooShort {
                    what: "record statistics",
                    len: 0,
                    needed: 16,
                })
            }
        };
        Ok(SeaStateStatistics {
            duration: self.samples() as f64 * self.dt,
            heave: heave?,
            pitch: pitch?,
            relative_bow: relative_bow?,
            wave_midship: wave_midship?,
            wave_bow: wave_bow?,
            deck_immersions: self.deck_immersions,
            bow_emergences: self.bow_emergences,
            bow: self.bow,
        })
    }

    /// The Welch spectra (with [`SeaStateRecorder::with_spectra`]; `None` without, an error if
    /// the record is shorter than one segment).
    pub fn spectra(&self) -> Option<Result<RecordSpectra, SeaStatsError>> {
        let [w, h, p] = self.spectra.as_slice() else {
            return None;
        };
        let run = || -> Result<RecordSpectra, SeaStatsError> {
            let (omega, wave_midship) = w.spectrum()?;
            Ok(RecordSpectra {
                omega,
                wave_midship,
                heave: h.spectrum()?.1,
                pitch: p.spectrum()?.1,
                segment: self.spectrum_segment.unwrap_or(0),
                segments: w.segments(),
            })
        };
        Some(run())
    }

    /// Samples taken (after the ramp).
    pub fn samples(&self) -> usize {
        self.streams.first().map_or(0, RecordAccumulator::len)
    }

    /// Time step of the records \[s\] (known after `begin`).
    pub fn dt(&self) -> f64 {
        self.dt
    }
}

impl Observer for SeaStateRecorder {
    fn begin(&mut self, info: &RunInfo) -> Result<(), ObserverError> {
        self.dt = info.dt;
        let points = [self.bow.x, self.bow.midship_x];
        self.points = Some(PointWaves::new(self.wave.components(), points, info.dt));
        let n = ((info.duration - self.skip) / info.dt).max(0.0) as usize + 1;
        // A few turning points per cycle of ≥ 2 s at the sampling step (more are taken).
        let turning = (n as f64 * info.dt.min(1.0) / 0.5) as usize + 64;
        self.streams = (0..5)
            .map(|_| RecordAccumulator::new(info.dt, turning))
            .collect();
        self.spectra = match self.spectrum_segment {
            Some(seg) => (0..3)
                .map(|_| WelchAccumulator::new(info.dt, seg))
                .collect::<Result<_, _>>()
                .map_err(|e| ObserverError::custom("sea-state recorder", e))?,
            None => Vec::new(),
        };
        (
            self.last_relative,
            self.deck_immersions,
            self.bow_emergences,
        ) = (None, 0, 0);
        let keep = if self.keep_records { n } else { 0 };
        for v in [
            &mut self.heave,
            &mut self.pitch,
            &mut self.relative_bow,
            &mut self.wave_midship,
            &mut self.wave_bow,
        ] {
            v.clear();
            v.reserve(keep);
        }
        Ok(())
    }

    fn observe(&mut self, s: &StepSample) -> Result<ControlFlow<()>, ObserverError> {
        if s.time > self.skip {
            let f = ramp_factor(self.ramp_time, s.time);
            let [zb, zm] = match self.points.as_mut() {
                Some(points) => points.elevations(s.step, s.time).map(|z| f * z),
                None => {
                    [self.bow.x, self.bow.midship_x].map(|x| f * self.wave.elevation(x, s.time))
                }
            };
            let r = zb - (s.heave - self.bow.x * s.pitch);
            let values = [s.heave, s.pitch, r, zm, zb];
            for (acc, v) in self.streams.iter_mut().zip(values) {
                acc.push(v);
            }
            for (acc, v) in self.spectra.iter_mut().zip([zm, s.heave, s.pitch]) {
                acc.push(v);
            }
            // Up-crossings of the freeboard by r and of the draught by −r (as [`upcrossings`]).
            if let Some(p) = self.last_relative {
                let (fb, d) = (self.bow.freeboard, self.bow.draught);
                self.deck_immersions += usize::from(p < fb && r >= fb);
                self.bow_emergences += usize::from(-p < d && -r >= d);
            }
            self.last_relative = Some(r);
            if self.keep_records {
                let records = [
                    &mut self.heave,
                    &mut self.pitch,
                    &mut self.relative_bow,
                    &mut self.wave_midship,
                    &mut self.wave_bow,
                ];
                for (rec, v) in records.into_iter().zip(values) {
                    rec.push(v);
                }
            }
        }
        Ok(ControlFlow::Continue(()))
    }
}

/// Statistics of a sea-state run (after the ramp).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SeaStateStatistics {
    /// Analysed duration \[s\].
    pub duration: f64,
    /// Heave \[m\].
    pub heave: RecordStatistics,
    /// Pitch \[rad\].
    pub pitch: RecordStatistics,
    /// Relative motion at the bow \[m\].
    pub relative_bow: RecordStatistics,
    /// Wave elevation at midship \[m\].
    pub wave_midship: RecordStatistics,
    /// Wave elevation at the bow \[m\].
    pub wave_bow: RecordStatistics,
    /// Up-crossings of the bow freeboard by the relative motion (deck immersions).
    pub deck_immersions: usize,
    /// Down-crossings of minus the bow draught (bow emergences).
    pub bow_emergences: usize,
    /// The bow point used.
    pub bow: BowPoint,
}

/// Frequency-domain predictions of a sea state (module docs).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SeaStatePrediction {
    /// Heave \[m\].
    pub heave: SpectralPrediction,
    /// Pitch \[rad\].
    pub pitch: SpectralPrediction,
    /// Relative motion at the bow \[m\].
    pub relative_bow: SpectralPrediction,
    /// Wave elevation (at any point) \[m\].
    pub wave: SpectralPrediction,
    /// Expected deck immersions in `duration` (Rice formula on the relative motion).
    pub deck_immersions: f64,
    /// Expected bow emergences in `duration`.
    pub bow_emergences: f64,
    /// Duration the expected counts are for \[s\].
    pub duration: f64,
}

/// Predict heave, pitch, relative bow motion and wave statistics in `spectrum` from the
/// strip-theory RAOs of `table` (its speed), integrated by the trapezoid rule on `points` wave
/// frequencies uniform over the table's band (interpolated; use the realisation's band to compare
/// with a run), for a record of `duration` \[s\] and the bow point `bow`. Independent of the
/// time-domain code (kernels, memory, integrator).
pub fn predict(
    table: &ResponseTable,
    bow: BowPoint,
    spectrum: &Spectrum,
    points: usize,
    duration: f64,
) -> SeaStatePrediction {
    let n = points.max(8);
    let (lo, hi) = table.band;
    let fr: Vec<FrequencyResponse> = (0..n)
        .map(|i| table.at(lo + (hi - lo) * i as f64 / (n - 1) as f64))
        .collect();
    let omega0: Vec<f64> = fr.iter().map(|r| r.omega0).collect();
    let omega_e: Vec<f64> = fr.iter().map(|r| r.omega_e).collect();
    let p = |h: &dyn Fn(&FrequencyResponse) -> f64| {
        let density: Vec<f64> = fr
            .iter()
            .map(|r| h(r) * spectrum.density(r.omega0))
            .collect();
        SpectralPrediction::from_response_spectrum(&omega0, &omega_e, &density)
    };
    let relative_bow = p(&|r| bow.relative_transfer(r.wavenumber, r.motion).norm_sqr());
    SeaStatePrediction {
        heave: p(&|r| r.motion[0].norm_sqr()),
        pitch: p(&|r| r.motion[1].norm_sqr()),
        wave: p(&|_| 1.0),
        deck_immersions: relative_bow.expected_upcrossings(bow.freeboard, duration),
        bow_emergences: relative_bow.expected_upcrossings(bow.draught, duration),
        relative_bow,
        duration,
    }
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

    #[test]
    fn hann_window_integrates_to_one() {
        // Parseval: ∫F dΔ = 1 over (−π/Δt, π/Δt); the main lobe is ±2 bins wide.
        let (dt, n) = (0.05, 1024);
        let m = 200_000;
        let h = 2.0 * PI / dt / m as f64;
        let total: f64 = (0..m)
            .map(|i| hann_spectral_window(-PI / dt + (i as f64 + 0.5) * h, dt, n) * h)
            .sum();
        println!("∫F = {total:.6}");
        assert!((total - 1.0).abs() < 1e-3);
        let bin = 2.0 * PI / (n as f64 * dt);
        assert!(hann_spectral_window(2.0 * bin, dt, n) < 1e-12 * hann_spectral_window(0.0, dt, n));
    }
}
