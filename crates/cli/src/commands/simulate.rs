//! `shipsim simulate`: one time-domain run in regular head waves, with a steady-state summary and
//! optional streaming MCAP output.

use std::path::Path;

use hydro_coeffs::hull::Hull;
use timesim::hydrostatics::{HydrostaticsMode, PressureVariant};
use timesim::{RadiationModel, ShipModel, Simulation, Summary, WaveAmplitude, WaveFrequency};

use crate::cli::{RunArgs, ShipArgs, SimulateArgs, WaveArgs};
use crate::commands::hull::load_hull;
use crate::config::{self, WaveHeight};
use crate::error::{Classify, CliError, CliResult};
use crate::figures::{ship_title, time_history_figure, wave_title, History, PlotRecorder};
use crate::input::HullSource;
use crate::mcap_out::{InterruptedFile, McapObserver};
use crate::output::json_text;
use crate::plot::colors;
use crate::{files, limits, signals};

/// A hull prepared for time-domain runs (strip model, radiation moments, wetted-surface tables).
pub struct TimeDomainShip {
    /// The prepared model.
    pub model: ShipModel,
    /// Forward speed U [m/s] (from `--speed-knots` or the hull file).
    pub speed: f64,
    /// Where the hull came from and its text (attached to MCAP files).
    pub source: HullSource,
}

impl TimeDomainShip {
    /// Loads the hull (bad input on any file problem) and prepares it.
    pub fn load(args: &ShipArgs) -> CliResult<Self> {
        let (hull, source, speed) = Self::load_hull(args)?;
        Self::prepare(&hull, source, speed, args)
    }

    /// Loads the hull and resolves the speed (cheap: no model yet), for checks before the work.
    pub fn load_hull(args: &ShipArgs) -> CliResult<(Hull, HullSource, f64)> {
        let (hull, source) = load_hull("hull", &args.hull)?;
        let speed = config::speed(args.speed_knots, hull.speed)?;
        Ok((hull, source, speed))
    }

    /// Prepares the time-domain model of a loaded hull (the expensive part; the section solves
    /// come from the model cache when `args` allow it, see [`crate::cache`]).
    pub fn prepare(
        hull: &Hull,
        source: HullSource,
        speed: f64,
        args: &ShipArgs,
    ) -> CliResult<Self> {
        let label = || format!("{}: preparing the time-domain model", source.label());
        let strip =
            crate::cache::cached_strip_model(hull, &source, args, None).runtime_err(label)?;
        let model = ShipModel::from_strip(strip).runtime_err(label)?;
        Ok(TimeDomainShip {
            model,
            speed,
            source,
        })
    }
}

/// Runs longer than this many steps get an estimate of time and file size on standard error.
pub const BIG_RUN_STEPS: u64 = 200_000;

/// MCAP bytes per step (six `ros1` messages: 282 B of records in zstd chunks, ≈ 75–95 B
/// compressed, plus 96 B of message indexes), measured: 168 B (Wigley hull) and 173 B (tanker)
/// in a regular wave, 193 B in a JONSWAP sea; the estimate of a long run's file.
pub const MCAP_BYTES_PER_STEP: f64 = 185.0;

/// Validated settings shared by `simulate` and `sweep`.
pub struct RunSettings {
    /// Wave height selection.
    pub height: WaveHeight,
    /// Hydrostatics model and pressure variant.
    pub hydrostatics: Hydrostatics,
    /// Duration override \[s\].
    pub duration: Option<f64>,
    /// Time step override \[s\].
    pub dt: Option<f64>,
    /// Memory model of the radiation force (default: the convolution).
    pub radiation: RadiationModel,
}

/// The hydrostatics of a run: the model and its pressure variant, which acts only in nonlinear
/// mode (docs/theory.md §7.3).
#[derive(Debug, Clone, Copy)]
pub struct Hydrostatics {
    /// Hydrostatics model.
    pub mode: HydrostaticsMode,
    /// Pressure variant of the nonlinear hydrostatics.
    pub variant: PressureVariant,
}

impl Hydrostatics {
    /// `--hydrostatics` and `--pressure`, validated by [`pressure_variant`] (exit 2).
    pub fn from_args(mode: HydrostaticsMode, pressure: Option<PressureVariant>) -> CliResult<Self> {
        Ok(Hydrostatics {
            mode,
            variant: pressure_variant(mode, pressure)?,
        })
    }

    /// The pressure variant in effect: `Some` in nonlinear mode, `None` in linear mode.
    pub fn pressure(&self) -> Option<PressureVariant> {
        match self.mode {
            HydrostaticsMode::Nonlinear => Some(self.variant),
            HydrostaticsMode::Linear => None,
        }
    }
}

/// The pressure variant of a run: `--pressure` (default Variant F), refused with
/// `--hydrostatics linear`, where no pressure split exists (exit 2).
pub fn pressure_variant(
    hydrostatics: HydrostaticsMode,
    pressure: Option<PressureVariant>,
) -> CliResult<PressureVariant> {
    if let (HydrostaticsMode::Linear, Some(p)) = (hydrostatics, pressure) {
        return Err(CliError::input(format!(
            "--pressure {p}: the pressure variant only exists with nonlinear hydrostatics \
             (drop it or use --hydrostatics nonlinear)"
        )));
    }
    Ok(pressure.unwrap_or_default())
}

impl RunSettings {
    /// Validates the raw arguments.
    pub fn from_args(wave: &WaveArgs, run: &RunArgs) -> CliResult<Self> {
        Ok(RunSettings {
            height: WaveHeight::from_args(wave.steepness.as_deref(), wave.amplitude)?,
            hydrostatics: Hydrostatics::from_args(run.hydrostatics, run.pressure)?,
            duration: run
                .duration
                .map(|d| config::positive("duration", d))
                .transpose()?,
            dt: run.dt.map(|d| config::positive("dt", d)).transpose()?,
            radiation: run.radiation.model(),
        })
    }

    /// Checks the run at λ/L `lambda_over_l` on `hull` at `speed` [m/s] against the limits
    /// ([`crate::limits`]) before any work: wave length, step, duration, step count, amplitude.
    pub fn check(&self, hull: &Hull, speed: f64, lambda_over_l: f64) -> CliResult<limits::RunPlan> {
        limits::wavelengths("lambda", hull, speed, &[lambda_over_l])?;
        let wave = limits::WaveCase::new(hull, speed, lambda_over_l);
        let amplitude = match self.height {
            WaveHeight::Amplitude(a) => Some(a),
            WaveHeight::Steepness(_) => None,
        };
        limits::run_plan(hull, &wave, self.dt, self.duration, amplitude)
    }

    /// The simulation request at speed `speed` [m/s] and λ/L.
    pub fn simulation(&self, speed: f64, lambda_over_l: f64) -> Simulation {
        let amplitude = match self.height {
            WaveHeight::Steepness(s) => WaveAmplitude::Steepness(s),
            WaveHeight::Amplitude(a) => WaveAmplitude::Amplitude(a),
        };
        let mut sim = Simulation::regular(WaveFrequency::LengthRatio(lambda_over_l))
            .with_speed(speed)
            .with_amplitude(amplitude)
            .with_hydrostatics(self.hydrostatics.mode)
            .with_variant(self.hydrostatics.variant)
            .with_radiation(self.radiation);
        if let Some(dt) = self.dt {
            sim = sim.with_dt(dt);
        }
        if let Some(d) = self.duration {
            sim = sim.with_duration(d);
        }
        sim
    }
}

/// The pressure variant as recorded in outputs: its name in nonlinear mode, `none` in linear mode.
pub fn pressure_name(settings: &RunSettings) -> String {
    settings
        .hydrostatics
        .pressure()
        .map_or_else(|| "none".to_string(), |v| v.to_string())
}

/// Runs `shipsim simulate`; returns the summary text or JSON.
pub fn run(args: &SimulateArgs) -> CliResult<String> {
    crate::commands::sea::refuse_without_sea(&args.sea.spectrum)?;
    if args.sea.spectrum.sea.is_some() {
        return crate::commands::sea::run(args);
    }
    let lambda = config::positive("lambda", args.lambda.unwrap_or(f64::NAN))?;
    let settings = RunSettings::from_args(&args.wave, &args.run)?;
    if let Some(out) = &args.out {
        files::check_output("out", out, &[&args.ship.hull])?;
    }
    check_plot_args(args)?;
    let (hull, source, speed) = TimeDomainShip::load_hull(&args.ship)?;
    let plan = settings.check(&hull, speed, lambda)?;
    if plan.steps > BIG_RUN_STEPS {
        // Computing time from a 1.06·10⁶-step run of the test box: 10–35 s.
        let mcap = match &args.out {
            Some(_) => format!(
                ", an MCAP file of about {} MB",
                (plan.steps as f64 * MCAP_BYTES_PER_STEP / 1e6).round()
            ),
            None => String::new(),
        };
        crate::ui::warn(format!(
            "a long run: {} steps (about {}–{} s of computing{mcap}; memory stays flat)",
            plan.steps,
            (plan.steps as f64 * 1e-5).round().max(1.0),
            (plan.steps as f64 * 4e-5).round().max(1.0)
        ));
    }
    let ship = TimeDomainShip::prepare(&hull, source, speed, &args.ship)?;
    let sim = settings.simulation(ship.speed, lambda);
    let hull = ship.model.hull();
    let prepared = sim
        .prepare(&ship.model)
        .runtime_err(|| "preparing the simulation".to_string())?;
    let mut recorder = PlotRecorder::new(args.plot.is_some());
    let summary = match &args.out {
        None => prepared
            .run(&mut [&mut recorder])
            .runtime_err(|| "simulation".to_string())?,
        Some(out) => {
            let bow = timesim::sea_stats::BowPoint::of_hull(hull);
            let mut observer = McapObserver::new(out, &hull.name, &ship.source, lambda, hull.g)
                .with_pressure(&pressure_name(&settings))
                .with_wave_probes(
                    prepared.wave.clone(),
                    prepared.options.ramp_time,
                    bow.midship_x,
                    bow.x,
                );
            signals::install();
            let result = prepared.run(&mut [&mut observer, &mut recorder]);
            if let Some(i) = observer.interrupted() {
                return Err(interrupted_error(i, out));
            }
            let summary = result.runtime_err(|| "simulation".to_string())?;
            observer
                .finish()
                .runtime_err(|| "completing the MCAP file".to_string())?;
            summary
        }
    };
    if let Some(p) = &args.plot {
        plot_regular(args, &settings, &ship, lambda, &recorder, p)?;
    }
    warn_broken_assumptions(&summary);
    let mut value = summary_json(
        &summary,
        lambda,
        ship.speed,
        &hull.name,
        args.out.as_deref(),
    )?;
    value["radiation"] = radiation_json(&settings.radiation, prepared.state_space());
    // The pressure split only acts in nonlinear mode (docs/theory.md §7.3).
    value["pressure"] = settings
        .hydrostatics
        .pressure()
        .map_or(serde_json::Value::Null, |v| {
            serde_json::Value::from(v.to_string())
        });
    if args.json {
        Ok(json_text(&value))
    } else {
        Ok(summary_text(
            &summary,
            lambda,
            ship.speed,
            &hull.name,
            args.out.as_deref(),
        )
        .replacen(
            &format!("hydrostatics {},", summary.hydrostatics),
            &format!(
                "hydrostatics {} (pressure {}),",
                summary.hydrostatics,
                pressure_name(&settings)
            ),
            1,
        ))
    }
}

/// `--plot` / `--plot-window` checked before any work (bad input: exit 2).
pub fn check_plot_args(args: &SimulateArgs) -> CliResult<()> {
    if let Some(p) = &args.plot {
        files::check_output("plot", p, &[&args.ship.hull])?;
        crate::plot::ImageFormat::from_path("plot", p)?;
    }
    if let Some(w) = args.plot_window {
        config::positive("plot-window", w)?;
    }
    Ok(())
}

/// Draws the time histories of a regular-wave run (`recorder`), with the linear run of the same
/// settings overlaid when the run was nonlinear (the paper's Figs 6–13).
fn plot_regular(
    args: &SimulateArgs,
    settings: &RunSettings,
    ship: &TimeDomainShip,
    lambda: f64,
    recorder: &PlotRecorder,
    path: &Path,
) -> CliResult<()> {
    let mut linear = PlotRecorder::new(settings.hydrostatics.pressure().is_some());
    if linear.0.is_some() {
        settings
            .simulation(ship.speed, lambda)
            .with_hydrostatics(HydrostaticsMode::Linear)
            .prepare(&ship.model)
            .runtime_err(|| "preparing the linear run of the plot".to_string())?
            .run(&mut [&mut linear])
            .runtime_err(|| "linear run of the plot".to_string())?;
    }
    let mut runs = Vec::new();
    if let Some(variant) = settings.hydrostatics.pressure() {
        runs.push(History {
            label: format!("nonlinear hydrostatics (variant {variant})"),
            color: colors::NONLINEAR,
            samples: recorder.samples(),
        });
    }
    runs.push(History {
        label: "linear hydrostatics (= frequency domain after the transient)".into(),
        color: colors::LINEAR,
        samples: if linear.0.is_some() {
            linear.samples()
        } else {
            recorder.samples()
        },
    });
    let end = recorder.samples().last().map_or(0.0, |s| s.time);
    let start = args.plot_window.map_or(0.0, |w| (end - w).max(0.0));
    let variant = match settings.hydrostatics.pressure() {
        Some(v) => format!("pressure {v}"),
        None => "linear hydrostatics".into(),
    };
    let caption = format!(
        "{}, {}, {variant}",
        ship_title(&ship.model.hull().name, ship.speed),
        wave_title(lambda, settings.height)
    );
    let fig = time_history_figure(&caption, &runs, (start, end), false);
    crate::plot::save(&fig, "plot", path)
}

/// The emergence and deck-immersion counts with the fraction of the time each lasted.
fn events_text(s: &Summary) -> String {
    format!(
        "keel emergence events: {} ({:.1}% of the time), deck immersion events: {} ({:.1}% of the \
         time)",
        s.emergence_events,
        100.0 * s.emergence_fraction(),
        s.deck_immersion_events,
        100.0 * s.deck_immersion_fraction()
    )
}

/// One line on the relative motion at an end station: largest emergence against the local draft,
/// largest immersion against the local freeboard.
fn end_motion_text(name: &str, e: &timesim::validity::EndMotion) -> String {
    format!(
        "{name} (x = {:.2} m from O): largest relative emergence {:.3} m against draft {:.3} m, \
         largest relative immersion {:.3} m against freeboard {:.3} m",
        e.x, e.max_emergence, e.draft, e.max_immersion, e.freeboard
    )
}

/// Warns on standard error (not in the summary; silenced by `--quiet`) when the run broke the
/// model's assumptions: sections emerged or decks went under, or the bow/stern relative motion
/// went beyond the local draft or freeboard (docs/cli.md, "Validity").
pub fn warn_broken_assumptions(s: &Summary) {
    if !s.assumptions_broken() {
        return;
    }
    let mut why = events_text(s);
    for (name, end) in [("bow", s.bow), ("stern", s.stern)] {
        if let Some(e) = end.filter(|e| e.beyond_limits()) {
            why.push_str(&format!("; {}", end_motion_text(name, &e)));
        }
    }
    crate::ui::warn(format!(
        "the model's assumptions are broken in this run (ends out of the water or decks under; \
         the restoring is clipped there): {why}"
    ));
}

/// The radiation model and, for the state-space model, its fit (orders, errors, stability,
/// passivity) as JSON.
pub fn radiation_json(
    model: &RadiationModel,
    fit: Option<&timesim::FitReport>,
) -> serde_json::Value {
    serde_json::json!({
        "model": model.name(),
        "fit": fit.map(|f| serde_json::to_value(f).unwrap_or(serde_json::Value::Null)),
    })
}

/// The report of a run stopped by a signal (exit code 128 + signal).
pub fn interrupted_error(i: &InterruptedFile, out: &Path) -> CliError {
    let name = signals::name(i.signal);
    let message = match &i.result {
        Ok(path) => format!(
            "interrupted by {name} after {} of {} steps; {} is a complete MCAP file with the \
             {} steps simulated (metadata record `shipsim_status`: status = interrupted)",
            i.samples,
            i.steps_planned,
            path.display(),
            i.samples
        ),
        Err(why) => format!(
            "interrupted by {name}; {}: {why} (no file left)",
            out.display()
        ),
    };
    CliError::signal(i.signal, message)
}

/// The JSON summary: the keys of the issue plus the full library summary.
pub fn summary_json(
    s: &Summary,
    lambda_over_l: f64,
    speed: f64,
    hull_name: &str,
    out: Option<&Path>,
) -> CliResult<serde_json::Value> {
    let mut v = serde_json::json!({
        "hull": hull_name,
        "lambda_over_l": lambda_over_l,
        "speed": speed,
        "speed_knots": speed / config::KNOT,
        "heave_pos": s.heave.positive_peak,
        "heave_neg": s.heave.negative_peak,
        "pitch_pos": s.pitch.positive_peak,
        "pitch_neg": s.pitch.negative_peak,
        "heave_mean": s.heave.mean,
        "pitch_mean": s.pitch.mean,
        "heave_fd": s.heave_fd,
        "pitch_fd": s.pitch_fd,
        "wave_amplitude": s.wave_amplitude,
        "wavenumber": s.wavenumber,
        "omega_e": s.omega_e,
        "dt": s.dt,
        "steps": s.steps,
        "duration": s.duration,
        "hydrostatics": s.hydrostatics,
        "periods_analysed": s.periods_analysed,
        "periods_discarded": s.periods_discarded,
        "emergence_events": s.emergence_events,
        "deck_immersion_events": s.deck_immersion_events,
        "emergence_fraction": s.emergence_fraction(),
        "deck_immersion_fraction": s.deck_immersion_fraction(),
        "assumptions_broken": s.assumptions_broken(),
    });
    if let Some(p) = out {
        v["mcap"] = serde_json::Value::String(p.display().to_string());
    }
    v["summary"] =
        serde_json::to_value(s).map_err(|e| CliError::runtime(format!("summary to JSON: {e}")))?;
    for key in [
        "heave_pos",
        "heave_neg",
        "pitch_pos",
        "pitch_neg",
        "heave_fd",
        "pitch_fd",
    ] {
        if !v[key].is_number() {
            return Err(CliError::runtime(format!(
                "the run produced a non-finite `{key}` (see --json summary)"
            )));
        }
    }
    Ok(v)
}

fn summary_text(
    s: &Summary,
    lambda_over_l: f64,
    speed: f64,
    hull_name: &str,
    out: Option<&Path>,
) -> String {
    let k = s.wavenumber;
    let mut t = String::new();
    t.push_str(&format!(
        "{hull_name}: regular head waves λ/L = {lambda_over_l} (λ = {:.2} m), ζa = {:.4} m, \
         U = {:.3} m/s ({:.2} kn)\n",
        2.0 * std::f64::consts::PI / k,
        s.wave_amplitude,
        speed,
        speed / config::KNOT
    ));
    t.push_str(&format!(
        "ω_e = {:.4} rad/s, dt = {:.5} s, {} steps ({:.1} s), hydrostatics {}, \
         {} periods analysed after {} discarded\n\n",
        s.omega_e,
        s.dt,
        s.steps,
        s.duration,
        s.hydrostatics,
        s.periods_analysed,
        s.periods_discarded
    ));
    t.push_str("steady state       + peak        − peak        mean          FD amplitude\n");
    t.push_str(&format!(
        "heave [m]     {:>12.5} {:>13.5} {:>13.5} {:>13.5}\n",
        s.heave.positive_peak, s.heave.negative_peak, s.heave.mean, s.heave_fd
    ));
    t.push_str(&format!(
        "pitch [deg]   {:>12.5} {:>13.5} {:>13.5} {:>13.5}\n",
        s.pitch.positive_peak.to_degrees(),
        s.pitch.negative_peak.to_degrees(),
        s.pitch.mean.to_degrees(),
        s.pitch_fd.to_degrees()
    ));
    if s.wave_amplitude > 0.0 {
        let za = s.wave_amplitude;
        t.push_str(&format!(
            "\nover ζa / kζa:  heave +{:.4} −{:.4} (RAO {:.4}),  pitch +{:.4} −{:.4} (RAO {:.4})\n",
            s.heave.positive_peak / za,
            s.heave.negative_peak / za,
            s.heave_fd / za,
            s.pitch.positive_peak / (k * za),
            s.pitch.negative_peak / (k * za),
            s.pitch_fd / (k * za)
        ));
    }
    t.push_str(&format!("{}\n", events_text(s)));
    for (name, end) in [("bow", s.bow), ("stern", s.stern)] {
        if let Some(e) = end {
            t.push_str(&format!("{}\n", end_motion_text(name, &e)));
        }
    }
    if let Some(p) = out {
        t.push_str(&format!("time series written to {}\n", p.display()));
    }
    t
}
