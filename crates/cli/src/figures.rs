//! The paper's figures (docs/paper.md): non-dimensional damping against ω (Figs 2–3, `coeffs
//! --plot`), retardation functions (Figs 4–5, `kernels --plot`) and linear and nonlinear time
//! histories (Figs 6–13, `simulate --plot`). The pseudo-transfer functions (Figs 14–15) are
//! `sweep --plot` ([`crate::commands::sweep::sweep_figure`]).

use std::ops::ControlFlow;

use timesim::kernels::RadiationKernels;
use timesim::{MemoryRecorder, Observer, ObserverError, RunInfo, StepSample, Summary};

use crate::config::{WaveHeight, KNOT};
use crate::plot::{colors, Curve, Marker, Panel, Stacked};

/// Most points drawn per curve (longer series are decimated evenly; the PNG stays readable).
pub const MAX_POINTS: usize = 4000;

/// The wave part of a figure title: `λ/L = 1.4, H/λ = 1/40` or `λ/L = 1.4, ζa = 2 m`.
pub fn wave_title(lambda_over_l: f64, height: WaveHeight) -> String {
    format!("λ/L = {lambda_over_l}, {}", height_title(height))
}

/// The wave height of a figure title: `H/λ = 1/40` or `ζa = 2 m`.
pub fn height_title(height: WaveHeight) -> String {
    match height {
        WaveHeight::Steepness(s) => {
            let inv = 1.0 / s;
            if (inv - inv.round()).abs() < 1e-9 * inv {
                format!("H/λ = 1/{}", inv.round())
            } else {
                format!("H/λ = {s}")
            }
        }
        WaveHeight::Amplitude(a) => format!("ζa = {a} m"),
    }
}

/// `ship, U = 24.5 kn` for figure titles (speed in m/s converted to knots).
pub fn ship_title(name: &str, speed: f64) -> String {
    format!("{name}, U = {:.1} kn", speed / KNOT)
}

fn panel(title: &str, x_label: &str, y_label: &str, curves: Vec<Curve>) -> Panel {
    Panel {
        title: title.into(),
        x_label: x_label.into(),
        y_label: y_label.into(),
        curves,
    }
}

fn curve(label: &str, points: Vec<(f64, f64)>, color: plotters::style::RGBColor) -> Curve {
    Curve {
        label: label.to_string(),
        points,
        color,
        marker: Marker::None,
    }
}

/// Figs 2–3: heave B33/(M√(g/L)), pitch B55/(M L²√(g/L)) and coupling B35, B53/(M L√(g/L))
/// against the encounter frequency (the paper's normalisation). `rows`: (ω_e [rad/s], B [2×2,
/// row = force, column = motion, SI]).
pub fn damping_figure(
    title: &str,
    mass: f64,
    lpp: f64,
    g: f64,
    rows: &[(f64, [[f64; 2]; 2])],
) -> Stacked {
    let n = mass * (g / lpp).sqrt();
    let pick = |i: usize, j: usize, scale: f64| -> Vec<(f64, f64)> {
        rows.iter().map(|(w, b)| (*w, b[i][j] / scale)).collect()
    };
    let caption = format!("{title}: non-dimensional damping (paper Figs 2–3)");
    let labels = [
        "B33 / (M √(g/L))",
        "B55 / (M L² √(g/L))",
        "B35, B53 / (M L √(g/L))",
    ];
    let scales = [n, n * lpp * lpp, n * lpp];
    matrix_figure(caption, "ω_e [rad/s]", "B", labels, scales, pick)
}

/// Three stacked panels of a (heave, pitch) coefficient matrix `symbol`: heave (33), pitch (55)
/// and the couplings (35, 53), each curve `pick(row, column, scale)` with the panels' y labels
/// `labels` and scales `scales` (33, 55, couplings).
fn matrix_figure(
    caption: String,
    x_label: &str,
    symbol: &str,
    labels: [&str; 3],
    scales: [f64; 3],
    pick: impl Fn(usize, usize, f64) -> Vec<(f64, f64)>,
) -> Stacked {
    let panel = |title: &str, y: &str, curves| panel(title, x_label, y, curves);
    let entry = |i: usize, j: usize, scale: f64, color| {
        curve(
            &format!("{symbol}{}{}", 2 * i + 3, 2 * j + 3),
            pick(i, j, scale),
            color,
        )
    };
    Stacked {
        caption,
        panels: vec![
            panel(
                "Heave",
                labels[0],
                vec![entry(0, 0, scales[0], colors::LINEAR)],
            ),
            panel(
                "Pitch",
                labels[1],
                vec![entry(1, 1, scales[1], colors::LINEAR)],
            ),
            panel(
                "Coupling",
                labels[2],
                vec![
                    entry(0, 1, scales[2], colors::NONLINEAR),
                    entry(1, 0, scales[2], colors::NEGATIVE),
                ],
            ),
        ],
        panel_size: (1200, 330),
    }
}

/// Longest time drawn in the kernel figure \[s\] (the paper's axes end at 40 s).
pub const KERNEL_PLOT_SECONDS: f64 = 40.0;

/// Figs 4–5: the velocity retardation functions K33/(M g/L), K55/(M g L) and K35, K53/(M g)
/// against time \[s\], up to [`KERNEL_PLOT_SECONDS`] or the memory length.
pub fn kernel_figure(
    title: &str,
    mass: f64,
    lpp: f64,
    g: f64,
    kernels: &RadiationKernels,
) -> Stacked {
    let pick = |i: usize, j: usize, scale: f64| -> Vec<(f64, f64)> {
        kernels
            .velocity()
            .iter()
            .enumerate()
            .map(|(n, k)| (n as f64 * kernels.dt, k[(i, j)] / scale))
            .take_while(|p| p.0 <= KERNEL_PLOT_SECONDS)
            .collect()
    };
    let mg = mass * g;
    let caption = format!("{title}: retardation functions (paper Figs 4–5)");
    let labels = ["K33 / (M g/L)", "K55 / (M g L)", "K35, K53 / (M g)"];
    matrix_figure(
        caption,
        "time t [s]",
        "K",
        labels,
        [mg / lpp, mg * lpp, mg],
        pick,
    )
}

/// One recorded run of a time-history figure.
pub struct History<'a> {
    /// Legend label.
    pub label: String,
    /// Line colour.
    pub color: plotters::style::RGBColor,
    /// The samples.
    pub samples: &'a [StepSample],
}

/// Figs 6–13: heave \[m\] and pitch \[deg\] against time \[s\] for the runs in `runs` (drawn in
/// order, the last on top), within `[t0, t1]`; `wave`: also draw the incident-wave elevation at O
/// in the heave panel (irregular seas).
pub fn time_history_figure(
    caption: &str,
    runs: &[History],
    window: (f64, f64),
    wave: bool,
) -> Stacked {
    let pick = |samples: &[StepSample], f: fn(&StepSample) -> f64| -> Vec<(f64, f64)> {
        let inside: Vec<&StepSample> = samples
            .iter()
            .filter(|s| s.time >= window.0 && s.time <= window.1)
            .collect();
        let every = inside.len().div_ceil(MAX_POINTS).max(1);
        inside
            .iter()
            .step_by(every)
            .map(|s| (s.time, f(s)))
            .collect()
    };
    let mut heave: Vec<Curve> = Vec::new();
    if let (true, Some(first)) = (wave, runs.first()) {
        heave.push(curve(
            "wave elevation at O [m]",
            pick(first.samples, |s| s.wave_elevation_at_origin),
            colors::REFERENCE,
        ));
    }
    let mut pitch = Vec::new();
    for r in runs {
        heave.push(curve(&r.label, pick(r.samples, |s| s.heave), r.color));
        pitch.push(curve(
            &r.label,
            pick(r.samples, |s| s.pitch.to_degrees()),
            r.color,
        ));
    }
    let panel = |title: &str, y: &str, curves| panel(title, "time t [s]", y, curves);
    Stacked {
        caption: caption.to_string(),
        panels: vec![
            panel("Heave (up)", "heave x3 [m]", heave),
            panel("Pitch (bow down)", "pitch x5 [deg]", pitch),
        ],
        panel_size: (1200, 380),
    }
}

/// Keeps every sample of a run when a plot was asked for, nothing otherwise (so it can always sit
/// in a run's observer list).
#[derive(Debug, Default)]
pub struct PlotRecorder(pub Option<MemoryRecorder>);

impl PlotRecorder {
    /// Recording if `on`.
    pub fn new(on: bool) -> Self {
        PlotRecorder(on.then(MemoryRecorder::default))
    }

    /// The recorded samples (empty when not recording).
    pub fn samples(&self) -> &[StepSample] {
        self.0.as_ref().map_or(&[], |r| r.samples.as_slice())
    }
}

impl Observer for PlotRecorder {
    fn begin(&mut self, info: &RunInfo) -> Result<(), ObserverError> {
        self.0.as_mut().map_or(Ok(()), |r| r.begin(info))
    }
    fn observe(&mut self, sample: &StepSample) -> Result<ControlFlow<()>, ObserverError> {
        self.0
            .as_mut()
            .map_or(Ok(ControlFlow::Continue(())), |r| r.observe(sample))
    }
    fn end(&mut self, summary: &Summary) -> Result<(), ObserverError> {
        self.0.as_mut().map_or(Ok(()), |r| r.end(summary))
    }
}
