//! `shipsim sweep`: pseudo-transfer functions from time-domain runs over λ/L (docs/theory.md §10).
//!
//! Rows are written sorted by λ/L (ascending, stable), whatever the order of the SPEC, so that
//! shards merged by `shipsim merge` reproduce the unsharded output byte for byte.

use crate::cli::SweepArgs;
use crate::commands::simulate::{RunSettings, TimeDomainShip};
use crate::config::{self, WaveHeight};
use crate::csv::{sweep_values, SWEEP_COLUMNS};
use crate::error::{Classify, CliError, CliResult};
use crate::output::{Format, Table};
use crate::plot::{self, colors, Curve, ImageFormat, Marker, Panel, Panels};
use crate::provenance::{fnv1a64, Provenance};
use timesim::sweep::SweepPoint;

/// Runs `shipsim sweep`; returns the CSV or JSON text (and writes the plot if asked).
pub fn run(args: &SweepArgs) -> CliResult<String> {
    crate::commands::sea::refuse_without_sea(&args.sea)?;
    if args.sea.sea.is_some() {
        return crate::commands::sea_sweep::run(args);
    }
    let lambda_spec = args.lambda.as_deref().unwrap_or_default();
    let lambdas = config::positive_values("lambda", lambda_spec, false)?;
    let settings = RunSettings::from_args(&args.wave, &args.run)?;
    if settings.height == WaveHeight::Amplitude(0.0) {
        return Err(CliError::input(
            "--amplitude 0: a sweep divides the peaks by the wave amplitude, which must be > 0",
        ));
    }
    let (shard, jobs) = crate::limits::shard_and_jobs(args.shard.as_deref(), args.jobs)?;
    if let Some(p) = &args.plot {
        crate::files::check_output("plot", p, &[&args.ship.hull])?;
        ImageFormat::from_path("plot", p)?;
    }
    let (hull, source, speed) = TimeDomainShip::load_hull(&args.ship)?;
    crate::limits::wavelengths("lambda", &hull, speed, &lambdas)?;
    for &l in &lambdas {
        settings.check(&hull, speed, l)?;
    }
    let ship = TimeDomainShip::prepare(&hull, source, speed, &args.ship)?;
    let template = settings.simulation(ship.speed, 1.0);
    let selected = timesim::sweep::shard_indices(lambdas.len(), shard).len();
    let bar = if crate::ui::quiet() {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(selected as u64)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let progress = || bar.inc(1);
    let result = timesim::sweep_ship(&ship.model, &template, &lambdas, shard, jobs, &progress);
    bar.finish_and_clear();
    let mut points = result.runtime_err(|| "sweep".to_string())?;
    points.sort_by(|a, b| a.lambda_over_l.total_cmp(&b.lambda_over_l));
    let mut table = Table::new(&SWEEP_COLUMNS);
    for p in &points {
        table.push(sweep_values(p).to_vec())?;
    }
    let text = match args.format {
        Format::Csv => {
            let provenance =
                sweep_provenance(args, &settings, &ship, lambdas.len(), shard, points.len());
            crate::provenance::sweep_file(&provenance, &points)
        }
        Format::Json => table.render(Format::Json),
    };
    if let Some(p) = &args.plot {
        // Title: ship, speed, wave steepness and pressure variant (issue 9, item 5).
        let title = format!(
            "{}, {}, pressure {}",
            crate::figures::ship_title(&ship.model.hull().name, ship.speed),
            crate::figures::height_title(settings.height),
            crate::commands::simulate::pressure_name(&settings)
        );
        let fig = sweep_figure(&title, &args.run.hydrostatics.to_string(), &points);
        // A plot that fails after the runs must not lose the computed table.
        plot::save(&fig, "plot", p).map_err(|e| e.with_output(text.clone()))?;
    }
    Ok(text)
}

/// The provenance lines of a sweep CSV ([`crate::provenance`]).
fn sweep_provenance(
    args: &SweepArgs,
    settings: &RunSettings,
    ship: &TimeDomainShip,
    cases: usize,
    shard: Option<timesim::Shard>,
    shard_cases: usize,
) -> Provenance {
    let mut p = Provenance::default();
    let hull = ship.model.hull();
    p.push("format", crate::provenance::FORMAT);
    p.push("program", format!("shipsim {}", crate::VERSION));
    p.push("hull", &hull.name);
    p.push("hull_file", ship.source.label());
    p.push("hull_fnv1a64", fnv1a64(ship.source.text.as_bytes()));
    p.push("speed_m_per_s", ship.speed);
    p.push(
        "wave_height",
        match settings.height {
            WaveHeight::Steepness(s) => format!("steepness {s}"),
            WaveHeight::Amplitude(a) => format!("amplitude {a}"),
        },
    );
    p.push("hydrostatics", settings.hydrostatics.mode);
    p.push("pressure", settings.hydrostatics.variant);
    let or_default = |v: Option<f64>| v.map_or("default".to_string(), |x| x.to_string());
    p.push("dt_s", or_default(settings.dt));
    p.push("duration_s", or_default(settings.duration));
    p.push(
        "lambda_spec",
        args.lambda.as_deref().unwrap_or_default().trim(),
    );
    p.push("cases", cases);
    let (k, n) = shard.map_or((0, 1), |s| (s.index, s.count));
    p.push("shard", format!("{k}/{n}"));
    p.push("shard_cases", shard_cases);
    p
}

/// The paper's Fig. 14–15 layout: heave (left) and pitch (right) against λ/L, linear RAO line,
/// nonlinear positive peaks (▲) and negative peaks (▼); a circle around the + peak of every point
/// whose run clipped its restoring (keel emergence or deck immersion, docs/cli.md "Validity").
pub fn sweep_figure(hull_name: &str, hydrostatics: &str, rows: &[SweepPoint]) -> Panels {
    let pick = |f: fn(&SweepPoint) -> f64| rows.iter().map(|r| (r.lambda_over_l, f(r))).collect();
    let clipped = |f: fn(&SweepPoint) -> f64| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| r.clipped())
            .map(|r| (r.lambda_over_l, f(r)))
            .collect()
    };
    // One panel from the columns of its linear RAO, + peaks and − peaks.
    let panel = |title: &str, y: &str, [lin, pos, neg]: [fn(&SweepPoint) -> f64; 3]| Panel {
        title: title.to_string(),
        x_label: "λ/L".to_string(),
        y_label: y.to_string(),
        curves: vec![
            Curve {
                label: "linear (frequency domain)".into(),
                points: pick(lin),
                color: colors::LINEAR,
                marker: Marker::None,
            },
            Curve {
                label: format!("{hydrostatics} + peaks"),
                points: pick(pos),
                color: colors::POSITIVE,
                marker: Marker::Up,
            },
            Curve {
                label: format!("{hydrostatics} − peaks"),
                points: pick(neg),
                color: colors::NEGATIVE,
                marker: Marker::Down,
            },
            Curve {
                label: "○ clipped: keel emerged or deck under".into(),
                points: clipped(pos),
                color: colors::CLIPPED,
                marker: Marker::Ring,
            },
        ],
    };
    Panels {
        caption: format!("{hull_name}: pseudo-transfer functions in head waves"),
        panels: vec![
            panel(
                "Heave",
                "x3 / ζa",
                [|r| r.heave_rao, |r| r.heave_pos, |r| r.heave_neg],
            ),
            panel(
                "Pitch",
                "x5 / (k ζa)",
                [|r| r.pitch_rao, |r| r.pitch_pos, |r| r.pitch_neg],
            ),
        ],
    }
}
