//! `shipsim simulate --sea …`: one time-domain run in an irregular head sea (docs/theory.md §9),
//! with sea-state statistics of heave, pitch and the relative motion at the bow beside their
//! frequency-domain predictions (RAO and encounter spectrum).

use timesim::response_table::{ResponseTable, DEFAULT_POINTS};
use timesim::sea_stats::{
    predict, BowPoint, SeaStatePrediction, SeaStateRecorder, SeaStateStatistics,
};
use timesim::{IrregularOptions, Observer, Simulation, Spectrum, WaveSpec};

use crate::cli::{SeaKind, SimulateArgs};
use crate::commands::simulate::{radiation_json, TimeDomainShip};
use crate::config;
use crate::error::{Classify, CliError, CliResult};
use crate::mcap_out::McapObserver;
use crate::output::json_text;
use crate::{files, signals};

/// The spectrum from the raw arguments (exit 2 naming the option on a bad or missing value).
pub fn spectrum(args: &crate::cli::SeaArgs) -> CliResult<Spectrum> {
    let kind = args
        .sea
        .ok_or_else(|| CliError::input("--sea: a spectrum is required".to_string()))?;
    let need = |flag: &str, v: Option<f64>| -> CliResult<f64> {
        match v {
            Some(v) => config::positive(flag, v),
            None => Err(CliError::input(format!(
                "--{flag}: required with --sea {}",
                match kind {
                    SeaKind::Jonswap => "jonswap",
                    SeaKind::Pm => "pm",
                    SeaKind::Ittc => "ittc",
                }
            ))),
        }
    };
    let hs = need("hs", args.hs)?;
    let refuse = |flag: &str, v: Option<f64>| -> CliResult<()> {
        match v {
            Some(_) => Err(CliError::input(format!(
                "--{flag}: not a parameter of this spectrum"
            ))),
            None => Ok(()),
        }
    };
    Ok(match kind {
        SeaKind::Jonswap => {
            refuse("t1", args.t1)?;
            let gamma = args.gamma.unwrap_or(3.3);
            if !(gamma.is_finite() && (1.0..=20.0).contains(&gamma)) {
                return Err(CliError::input(format!(
                    "--gamma: {gamma} is outside 1 ≤ γ ≤ 20"
                )));
            }
            Spectrum::Jonswap {
                hs,
                tp: need("tp", args.tp)?,
                gamma,
            }
        }
        SeaKind::Pm => {
            refuse("t1", args.t1)?;
            refuse("gamma", args.gamma)?;
            Spectrum::PiersonMoskowitz {
                hs,
                tp: need("tp", args.tp)?,
            }
        }
        SeaKind::Ittc => {
            refuse("tp", args.tp)?;
            refuse("gamma", args.gamma)?;
            Spectrum::Ittc {
                hs,
                t1: need("t1", args.t1)?,
            }
        }
    })
}

/// Runs `shipsim simulate --sea …`; returns the summary text or JSON.
pub fn run(args: &SimulateArgs) -> CliResult<String> {
    let variant = super::simulate::pressure_variant(args.hydrostatics, args.pressure)?;
    let spectrum = spectrum(&args.sea)?;
    if !(1..=5000).contains(&args.sea.components) {
        return Err(CliError::input(format!(
            "--components: {} is outside 1..=5000",
            args.sea.components
        )));
    }
    let duration = args
        .duration
        .map(|d| config::positive("duration", d))
        .transpose()?
        .unwrap_or(3.0 * 3600.0);
    if duration > 48.0 * 3600.0 {
        return Err(CliError::input(format!(
            "--duration: {duration} s is longer than the limit of 48 h"
        )));
    }
    let dt = args.dt.map(|d| config::positive("dt", d)).transpose()?;
    if let Some(out) = &args.out {
        files::check_output("out", out, &[&args.ship.hull])?;
    }
    let ship = TimeDomainShip::load(&args.ship)?;
    let model = &ship.model;
    let hull = model.hull();
    let options = IrregularOptions {
        components: args.sea.components,
        seed: args.sea.seed,
        ..IrregularOptions::default()
    };
    let wp = spectrum.peak_frequency();
    let table = ResponseTable::new(
        model,
        ship.speed,
        options.omega_min_factor * wp,
        options.omega_max_factor * wp,
        DEFAULT_POINTS,
    )
    .runtime_err(|| "frequency-domain responses of the sea state".to_string())?;
    let mut sim = Simulation::new(WaveSpec::Irregular { spectrum, options })
        .with_speed(ship.speed)
        .with_hydrostatics(args.hydrostatics)
        .with_variant(variant)
        .with_duration(duration)
        .with_radiation(args.radiation.model());
    sim.response_table = Some(table.clone());
    if let Some(dt) = dt {
        sim = sim.with_dt(dt);
    }
    let prepared = sim
        .prepare(model)
        .runtime_err(|| "preparing the simulation".to_string())?;
    let ramp = prepared.options.ramp_time;
    let skip = 3.0 * ramp;
    if skip + 60.0 * 2.0 * std::f64::consts::PI / wp > duration {
        return Err(CliError::input(format!(
            "--duration: {duration} s leaves too little after the ramp ({skip:.0} s discarded); \
             give at least {:.0} s",
            skip + 60.0 * 2.0 * std::f64::consts::PI / wp
        )));
    }
    let bow = BowPoint::of_hull(hull);
    let mut recorder = SeaStateRecorder::new(prepared.wave.clone(), ramp, bow, skip);
    crate::commands::simulate::check_plot_args(args)?;
    let mut history = crate::figures::PlotRecorder::new(args.plot.is_some());
    let summary = match &args.out {
        None => prepared
            .run(&mut [&mut recorder as &mut dyn Observer, &mut history])
            .runtime_err(|| "simulation".to_string())?,
        Some(out) => {
            let mut observer = McapObserver::new(out, &hull.name, &ship.source, f64::NAN, hull.g);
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
    if let Some(p) = &args.plot {
        let window = args.plot_window.unwrap_or(300.0);
        let sea = match spectrum {
            Spectrum::Jonswap { hs, tp, gamma } => {
                format!("JONSWAP Hs {hs} m, Tp {tp} s, γ {gamma}")
            }
            Spectrum::PiersonMoskowitz { hs, tp } => format!("PM Hs {hs} m, Tp {tp} s"),
            Spectrum::Ittc { hs, t1 } => format!("ITTC Hs {hs} m, T1 {t1} s"),
        };
        let caption = format!(
            "{}, {sea}, {} hydrostatics (pressure {variant})",
            crate::figures::ship_title(&hull.name, ship.speed),
            summary.hydrostatics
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
        "pressure": match args.hydrostatics {
            timesim::hydrostatics::HydrostaticsMode::Nonlinear => serde_json::Value::from(variant.to_string()),
            _ => serde_json::Value::Null,
        },
        "radiation": radiation_json(&sim.radiation, prepared.state_space.as_ref()),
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
    });
    if args.json {
        Ok(json_text(&value))
    } else {
        Ok(text(
            &hull.name,
            ship.speed,
            &spectrum,
            &options,
            &stats,
            &prediction,
            &summary,
        ))
    }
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
