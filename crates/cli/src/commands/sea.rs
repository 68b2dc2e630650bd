//! `shipsim simulate --sea …`: one time-domain run in an irregular head sea (docs/theory.md §9),
//! with sea-state statistics of heave, pitch and the relative motion at the bow beside their
//! frequency-domain predictions (RAO and encounter spectrum).

use std::sync::Arc;

use timesim::hydrostatics::{HydrostaticsMode, PressureVariant};
use timesim::response_table::{ResponseTable, DEFAULT_POINTS};
use timesim::sea_stats::{
    predict, BowPoint, RecordSpectra, SeaStatePrediction, SeaStateRecorder, SeaStateStatistics,
};
use timesim::wave::{JONSWAP_SIGMA_A, JONSWAP_SIGMA_B, JONSWAP_SIGMA_MAX};
use timesim::{
    IrregularOptions, Observer, PreparedRun, RadiationModel, Simulation, Spectrum, WaveSpec,
};

use crate::cli::{RunArgs, SeaKind, SimulateArgs, SpectrumArgs};
use crate::commands::simulate::{radiation_json, TimeDomainShip};
use crate::config;
use crate::error::{Classify, CliError, CliResult};
use crate::mcap_out::McapObserver;
use crate::output::json_text;
use crate::{files, signals};

/// Refuses a spectrum parameter given without `--sea` (exit 2 naming it): clap's group
/// requirement does not see them, and a regular-wave run would otherwise ignore them silently.
pub fn refuse_without_sea(args: &SpectrumArgs) -> CliResult<()> {
    if args.sea.is_some() {
        return Ok(());
    }
    match args.parameters().find(|(_, v)| v.is_some()) {
        Some((flag, _)) => Err(CliError::input(format!(
            "--{flag}: a sea-state parameter, only with --sea (a regular wave is set by --lambda)"
        ))),
        None => Ok(()),
    }
}

/// The spectrum from the raw arguments (exit 2 naming the option on a bad or missing value).
pub fn spectrum(args: &SpectrumArgs) -> CliResult<Spectrum> {
    let kind = args
        .sea
        .ok_or_else(|| CliError::input("--sea: a spectrum is required".to_string()))?;
    let need = |flag: &str, v: Option<f64>| -> CliResult<f64> {
        match v {
            Some(v) => config::positive(flag, v),
            None => Err(CliError::input(format!(
                "--{flag}: required with --sea {}",
                kind_name(kind)
            ))),
        }
    };
    let hs = need("hs", args.hs)?;
    let refuse = |flag: &str, v: Option<f64>| -> CliResult<()> {
        match v {
            Some(_) => Err(CliError::input(format!(
                "--{flag}: not a parameter of --sea {}",
                kind_name(kind)
            ))),
            None => Ok(()),
        }
    };
    if kind != SeaKind::Jonswap {
        for (flag, v) in [
            ("gamma", args.gamma),
            ("sigma-a", args.sigma_a),
            ("sigma-b", args.sigma_b),
        ] {
            refuse(flag, v)?;
        }
    }
    Ok(match kind {
        SeaKind::Jonswap => {
            refuse("t1", args.t1)?;
            let gamma = args.gamma.unwrap_or(3.3);
            if !(gamma.is_finite() && (1.0..=20.0).contains(&gamma)) {
                return Err(CliError::input(format!(
                    "--gamma: {gamma} is outside 1 ≤ γ ≤ 20"
                )));
            }
            let sigma = |flag: &str, v: Option<f64>, default: f64| -> CliResult<f64> {
                let v = v.unwrap_or(default);
                if v.is_finite() && v > 0.0 && v <= JONSWAP_SIGMA_MAX {
                    Ok(v)
                } else {
                    Err(CliError::input(format!(
                        "--{flag}: {v} is outside 0 < σ ≤ {JONSWAP_SIGMA_MAX}"
                    )))
                }
            };
            Spectrum::Jonswap {
                hs,
                tp: need("tp", args.tp)?,
                gamma,
                sigma_a: sigma("sigma-a", args.sigma_a, JONSWAP_SIGMA_A)?,
                sigma_b: sigma("sigma-b", args.sigma_b, JONSWAP_SIGMA_B)?,
            }
        }
        SeaKind::Pm => {
            refuse("t1", args.t1)?;
            Spectrum::PiersonMoskowitz {
                hs,
                tp: need("tp", args.tp)?,
            }
        }
        SeaKind::Ittc => {
            refuse("tp", args.tp)?;
            Spectrum::Ittc {
                hs,
                t1: need("t1", args.t1)?,
            }
        }
    })
}

/// The `--sea` value of a spectrum kind.
pub fn kind_name(kind: SeaKind) -> &'static str {
    match kind {
        SeaKind::Jonswap => "jonswap",
        SeaKind::Pm => "pm",
        SeaKind::Ittc => "ittc",
    }
}

/// A validated sea-state run, all but the seed (shared by `simulate --sea` and `sweep --sea`).
#[derive(Debug, Clone)]
pub struct SeaSetup {
    /// The spectrum.
    pub spectrum: Spectrum,
    /// Number of wave components.
    pub components: usize,
    /// Simulated duration \[s\].
    pub duration: f64,
    /// Time step override \[s\].
    pub dt: Option<f64>,
    /// Hydrostatics model.
    pub hydrostatics: HydrostaticsMode,
    /// Pressure variant.
    pub variant: PressureVariant,
    /// Radiation model.
    pub radiation: RadiationModel,
}

impl SeaSetup {
    /// Validates the options (exit 2 naming the flag and value).
    pub fn from_args(spectrum_args: &SpectrumArgs, run: &RunArgs) -> CliResult<Self> {
        let hydrostatics = run.hydrostatics;
        let variant = super::simulate::pressure_variant(hydrostatics, run.pressure)?;
        let spectrum = spectrum(spectrum_args)?;
        let components = spectrum_args.components;
        if !(1..=5000).contains(&components) {
            return Err(CliError::input(format!(
                "--components: {components} is outside 1..=5000"
            )));
        }
        let duration = run
            .duration
            .map(|d| config::positive("duration", d))
            .transpose()?
            .unwrap_or(3.0 * 3600.0);
        if duration > 48.0 * 3600.0 {
            return Err(CliError::input(format!(
                "--duration: {duration} s is longer than the limit of 48 h"
            )));
        }
        let dt = run.dt.map(|d| config::positive("dt", d)).transpose()?;
        Ok(SeaSetup {
            spectrum,
            components,
            duration,
            dt,
            hydrostatics,
            variant,
            radiation: run.radiation.model(),
        })
    }

    /// The realisation options of `seed`.
    pub fn options(&self, seed: u64) -> IrregularOptions {
        IrregularOptions {
            components: self.components,
            seed,
            ..IrregularOptions::default()
        }
    }

    /// The frequency-domain responses over the realisation's band (shared by all seeds).
    pub fn table(&self, ship: &TimeDomainShip) -> CliResult<Arc<ResponseTable>> {
        let options = self.options(0);
        let wp = self.spectrum.peak_frequency();
        ResponseTable::new(
            &ship.model,
            ship.speed,
            options.omega_min_factor * wp,
            options.omega_max_factor * wp,
            DEFAULT_POINTS,
        )
        .runtime_err(|| "frequency-domain responses of the sea state".to_string())
    }

    /// The prepared run of `seed` and the time the statistics start \[s\] (3 ramp times); an input
    /// error if too little of the run is left after it.
    pub fn prepare(
        &self,
        ship: &TimeDomainShip,
        table: &Arc<ResponseTable>,
        seed: u64,
    ) -> CliResult<(PreparedRun, f64)> {
        let mut sim = Simulation::new(WaveSpec::Irregular {
            spectrum: self.spectrum,
            options: self.options(seed),
        })
        .with_speed(ship.speed)
        .with_hydrostatics(self.hydrostatics)
        .with_variant(self.variant)
        .with_duration(self.duration)
        .with_radiation(self.radiation);
        sim.response_table = Some(table.clone());
        if let Some(dt) = self.dt {
            sim = sim.with_dt(dt);
        }
        let prepared = sim
            .prepare(&ship.model)
            .runtime_err(|| "preparing the simulation".to_string())?;
        let skip = 3.0 * prepared.options.ramp_time;
        let least = skip + 60.0 * 2.0 * std::f64::consts::PI / self.spectrum.peak_frequency();
        if least > self.duration {
            return Err(CliError::input(format!(
                "--duration: {} s leaves too little after the ramp ({skip:.0} s discarded); \
                 give at least {least:.0} s",
                self.duration
            )));
        }
        Ok((prepared, skip))
    }

    /// The pressure variant's name in outputs (`none` in linear mode).
    pub fn pressure_name(&self) -> String {
        match self.hydrostatics {
            HydrostaticsMode::Nonlinear => self.variant.to_string(),
            HydrostaticsMode::Linear => "none".to_string(),
        }
    }

    /// The sea as `(key, value)` pairs (MCAP metadata, batch provenance).
    pub fn describe(&self) -> Vec<(String, String)> {
        let mut v: Vec<(String, String)> = Vec::new();
        let mut put = |k: &str, x: String| v.push((k.to_string(), x));
        match self.spectrum {
            Spectrum::Jonswap { hs, tp, gamma, .. } => {
                let (a, b) = self.spectrum.jonswap_widths().unwrap_or_default();
                put("spectrum", "jonswap".into());
                put("hs_m", hs.to_string());
                put("tp_s", tp.to_string());
                put("gamma", gamma.to_string());
                put("sigma_a", a.to_string());
                put("sigma_b", b.to_string());
            }
            Spectrum::PiersonMoskowitz { hs, tp } => {
                put("spectrum", "pm".into());
                put("hs_m", hs.to_string());
                put("tp_s", tp.to_string());
            }
            Spectrum::Ittc { hs, t1 } => {
                put("spectrum", "ittc".into());
                put("hs_m", hs.to_string());
                put("t1_s", t1.to_string());
            }
        }
        put("components", self.components.to_string());
        v
    }
}

/// The statistics of one seed's run (after the ramp) and the run's summary.
pub struct SeedResult {
    /// Record statistics.
    pub statistics: SeaStateStatistics,
    /// The run's summary (step, counts).
    pub summary: timesim::Summary,
}

/// Runs `seed` of `setup` without output files: the statistics of the record.
pub fn run_seed(
    setup: &SeaSetup,
    ship: &TimeDomainShip,
    table: &Arc<ResponseTable>,
    seed: u64,
) -> CliResult<SeedResult> {
    let (prepared, skip) = setup.prepare(ship, table, seed)?;
    let bow = BowPoint::of_hull(ship.model.hull());
    let mut recorder =
        SeaStateRecorder::new(prepared.wave.clone(), prepared.options.ramp_time, bow, skip);
    let summary = prepared
        .run(&mut [&mut recorder as &mut dyn Observer])
        .runtime_err(|| format!("seed {seed}: simulation"))?;
    let statistics = recorder
        .statistics()
        .runtime_err(|| format!("seed {seed}: sea-state statistics"))?;
    Ok(SeedResult {
        statistics,
        summary,
    })
}

/// Segment of the Welch spectra drawn by `--plot-spectra` for a record of `samples`: the largest
/// power of two ≤ samples/8 (≥ 8 segments with the overlap: ~15 averages), within 256..=16384.
fn spectrum_segment(samples: usize) -> usize {
    let mut seg = 256;
    while seg * 2 <= samples / 8 && seg < 16_384 {
        seg *= 2;
    }
    seg
}

/// Runs `shipsim simulate --sea …`; returns the summary text or JSON.
pub fn run(args: &SimulateArgs) -> CliResult<String> {
    let setup = SeaSetup::from_args(&args.sea.spectrum, &args.run)?;
    if let Some(out) = &args.out {
        files::check_output("out", out, &[&args.ship.hull])?;
    }
    if let Some(p) = &args.sea.plot_spectra {
        files::check_output("plot-spectra", p, &[&args.ship.hull])?;
        crate::plot::ImageFormat::from_path("plot-spectra", p)?;
    }
    let ship = TimeDomainShip::load(&args.ship)?;
    let hull = ship.model.hull();
    let seed = args.sea.seed;
    let options = setup.options(seed);
    let table = setup.table(&ship)?;
    let (prepared, skip) = setup.prepare(&ship, &table, seed)?;
    let ramp = prepared.options.ramp_time;
    let bow = BowPoint::of_hull(hull);
    let mut recorder = SeaStateRecorder::new(prepared.wave.clone(), ramp, bow, skip);
    let samples = ((setup.duration - skip) / prepared.options.dt) as usize;
    if args.sea.plot_spectra.is_some() {
        recorder = recorder.with_spectra(spectrum_segment(samples));
    }
    crate::commands::simulate::check_plot_args(args)?;
    let mut history = crate::figures::PlotRecorder::new(args.plot.is_some());
    let summary = match &args.out {
        None => prepared
            .run(&mut [&mut recorder as &mut dyn Observer, &mut history])
            .runtime_err(|| "simulation".to_string())?,
        Some(out) => {
            let mut sea = setup.describe();
            sea.push(("seed".to_string(), seed.to_string()));
            let mut observer = McapObserver::new(out, &hull.name, &ship.source, f64::NAN, hull.g)
                .with_pressure(&setup.pressure_name())
                .with_sea(sea)
                .with_wave_probes(prepared.wave.clone(), ramp, bow.midship_x, bow.x);
            signals::install();
            let result = prepared.run(&mut [
                &mut recorder as &mut dyn Observer,
                &mut observer,
                &mut history,
            ]);
            if let Some(i) = observer.interrupted() {
                return Err(crate::commands::simulate::interrupted_error(i, out));
            }
            let summary = result.runtime_err(|| "simulation".to_string())?;
            observer
                .finish()
                .runtime_err(|| "completing the MCAP file".to_string())?;
            summary
        }
    };
    let stats = recorder
        .statistics()
        .runtime_err(|| "sea-state statistics".to_string())?;
    let spectrum = setup.spectrum;
    if let Some(p) = &args.plot {
        let window = args.plot_window.unwrap_or(300.0);
        let sea = match spectrum {
            Spectrum::Jonswap { hs, tp, gamma, .. } => {
                format!("JONSWAP Hs {hs} m, Tp {tp} s, γ {gamma}")
            }
            Spectrum::PiersonMoskowitz { hs, tp } => format!("PM Hs {hs} m, Tp {tp} s"),
            Spectrum::Ittc { hs, t1 } => format!("ITTC Hs {hs} m, T1 {t1} s"),
        };
        let caption = format!(
            "{}, {sea}, {} hydrostatics (pressure {})",
            crate::figures::ship_title(&hull.name, ship.speed),
            summary.hydrostatics,
            setup.pressure_name()
        );
        let runs = [crate::figures::History {
            label: format!("{} hydrostatics", summary.hydrostatics),
            color: crate::plot::colors::NONLINEAR,
            samples: history.samples(),
        }];
        let fig = crate::figures::time_history_figure(&caption, &runs, (skip, skip + window), true);
        crate::plot::save(&fig, "plot", p)?;
    }
    let prediction = predict(&table, bow, &spectrum, 2000, stats.duration);
    let wp = spectrum.peak_frequency();
    let value = serde_json::json!({
        "hull": hull.name,
        "speed": ship.speed,
        "speed_knots": ship.speed / config::KNOT,
        "sea": {
            "spectrum": spectrum,
            "seed": options.seed,
            "components": options.components,
            "band_rad_s": [options.omega_min_factor * wp, options.omega_max_factor * wp],
        },
        "hydrostatics": summary.hydrostatics,
        "pressure": match args.run.hydrostatics {
            HydrostaticsMode::Nonlinear => serde_json::Value::from(setup.variant.to_string()),
            _ => serde_json::Value::Null,
        },
        "radiation": radiation_json(&setup.radiation, prepared.state_space()),
        "dt": summary.dt,
        "steps": summary.steps,
        "duration": summary.duration,
        "ramp_time": ramp,
        "analysed_from": skip,
        "statistics": stats,
        "prediction": prediction,
        "emergence_events": summary.emergence_events,
        "deck_immersion_events": summary.deck_immersion_events,
        "mcap": args.out.as_ref().map(|p| p.display().to_string()),
        "plot_spectra": args.sea.plot_spectra.as_ref().map(|p| p.display().to_string()),
    });
    let text = if args.json {
        json_text(&value)
    } else {
        text(
            &hull.name,
            ship.speed,
            &spectrum,
            &options,
            &stats,
            &prediction,
            &summary,
        )
    };
    if let (Some(path), Some(spectra)) = (&args.sea.plot_spectra, recorder.spectra()) {
        // A plot that fails after the run must not lose the computed summary.
        let spectra = spectra
            .runtime_err(|| "--plot-spectra: Welch spectra of the record".to_string())
            .map_err(|e| e.with_output(text.clone()))?;
        let fig = spectra_figure(&hull.name, &spectrum, ship.speed, hull.g, &table, &spectra);
        crate::plot::save(&fig, "plot-spectra", path).map_err(|e| e.with_output(text.clone()))?;
    }
    Ok(text)
}

/// The figure of `--plot-spectra`: Welch spectra of the record beside the frequency-domain
/// spectra `|H|²S(ω0)/(dω_e/dω0)` over the encounter frequency ω_e (dω_e/dω0 = 1 + 2ω0U/g).
fn spectra_figure(
    hull_name: &str,
    spectrum: &Spectrum,
    speed: f64,
    g: f64,
    table: &ResponseTable,
    spectra: &RecordSpectra,
) -> crate::plot::Panels {
    let n = 800;
    let (lo, hi) = table.band;
    let fd = |h: &dyn Fn(&hydro_coeffs::response::FrequencyResponse) -> f64| -> Vec<(f64, f64)> {
        (0..n)
            .map(|i| {
                let w0 = lo + (hi - lo) * i as f64 / (n - 1) as f64;
                let r = table.at(w0);
                (
                    r.omega_e,
                    h(&r) * spectrum.density(w0) / (1.0 + 2.0 * w0 * speed / g),
                )
            })
            .collect()
    };
    let we_max = table.at(hi).omega_e;
    let welch = |s: &[f64]| -> Vec<(f64, f64)> {
        spectra
            .omega
            .iter()
            .zip(s)
            .filter(|(w, _)| **w <= we_max)
            .map(|(w, v)| (*w, *v))
            .collect()
    };
    crate::plot::spectra_figure(
        &format!(
            "{hull_name}: record spectra (Welch, {} segments of {} samples) and RAO²·S",
            spectra.segments, spectra.segment
        ),
        vec![
            (
                "Wave elevation at midship",
                "S_ζ(ω_e) [m²·s/rad]",
                welch(&spectra.wave_midship),
                fd(&|_| 1.0),
            ),
            (
                "Heave",
                "S_x3(ω_e) [m²·s/rad]",
                welch(&spectra.heave),
                fd(&|r| r.motion[0].norm_sqr()),
            ),
            (
                "Pitch",
                "S_x5(ω_e) [rad²·s/rad]",
                welch(&spectra.pitch),
                fd(&|r| r.motion[1].norm_sqr()),
            ),
        ],
    )
}

fn text(
    name: &str,
    speed: f64,
    spectrum: &Spectrum,
    options: &IrregularOptions,
    s: &SeaStateStatistics,
    p: &SeaStatePrediction,
    summary: &timesim::Summary,
) -> String {
    let mut t = format!(
        "{name}: irregular head sea {spectrum:?}, seed {}, {} components, U = {speed:.3} m/s ({:.2} kn)\n\
         dt = {:.5} s, {} steps ({:.0} s), hydrostatics {}, statistics over the last {:.0} s\n\n",
        options.seed,
        options.components,
        speed / config::KNOT,
        summary.dt,
        summary.steps,
        summary.duration,
        summary.hydrostatics,
        s.duration
    );
    t.push_str("                 mean       σ      2σ (FD 2√m0)      1/3 crest  1/3 trough (Rayleigh FD)   max      min     Tz (FD) [s]\n");
    let row = |t: &mut String,
               label: &str,
               r: &timesim::sea_stats::RecordStatistics,
               f: &timesim::sea_stats::SpectralPrediction,
               scale: f64| {
        t.push_str(&format!(
            "{label:<14} {:>7.3} {:>7.3} {:>7.3} ({:>7.3}) {:>9.3} {:>9.3} ({:>7.3}) {:>8.3} {:>8.3} {:>6.2} ({:.2})\n",
            r.mean * scale,
            r.std * scale,
            r.significant_amplitude * scale,
            f.significant_amplitude * scale,
            r.crest_third_mean * scale,
            r.trough_third_mean * scale,
            f.third_highest_rayleigh * scale,
            r.max * scale,
            r.min * scale,
            r.zero_upcrossing_period,
            f.zero_upcrossing_period
        ));
    };
    row(&mut t, "heave [m]", &s.heave, &p.heave, 1.0);
    row(
        &mut t,
        "pitch [deg]",
        &s.pitch,
        &p.pitch,
        180.0 / std::f64::consts::PI,
    );
    row(
        &mut t,
        "rel. bow [m]",
        &s.relative_bow,
        &p.relative_bow,
        1.0,
    );
    row(&mut t, "wave mid [m]", &s.wave_midship, &p.wave, 1.0);
    t.push_str(&format!(
        "\nbow (x = {:.2} m from O, freeboard {:.2} m, draught {:.2} m): deck immersions {} (Rice FD {:.1}), bow emergences {} (FD {:.1})\n\
         section counts of the run: keel emergence events {}, deck immersion events {}\n",
        s.bow.x,
        s.bow.freeboard,
        s.bow.draught,
        s.deck_immersions,
        p.deck_immersions,
        s.bow_emergences,
        p.bow_emergences,
        summary.emergence_events,
        summary.deck_immersion_events
    ));
    t
}
