//! `shipsim plot RUN.mcap --out FILE.png`: heave and pitch time histories of a recorded run (the
//! `/state` channel written by `simulate --out`), titled from its `shipsim` metadata record.

use std::collections::BTreeMap;

use timesim::StepSample;

use crate::cli::PlotArgs;
use crate::error::{CliError, CliResult};
use crate::figures::{time_history_figure, History};
use crate::plot::{colors, ImageFormat};

/// Largest MCAP file read for plotting \[bytes\] (1 GiB: about 7·10⁶ recorded steps).
pub const MAX_MCAP_BYTES: u64 = 1 << 30;

/// Runs `shipsim plot`; returns a one-line report.
pub fn run(args: &PlotArgs) -> CliResult<String> {
    crate::files::check_output("out", &args.out, &[&args.mcap])?;
    ImageFormat::from_path("out", &args.out)?;
    if let Some(w) = args.window {
        crate::config::positive("window", w)?;
    }
    let shown = args.mcap.display().to_string();
    let len = std::fs::metadata(&args.mcap)
        .map_err(|e| CliError::input(format!("{shown}: {e}")))?
        .len();
    if len > MAX_MCAP_BYTES {
        return Err(CliError::input(format!(
            "{shown}: {len} bytes; the limit for plotting is {MAX_MCAP_BYTES} bytes"
        )));
    }
    let bytes = std::fs::read(&args.mcap).map_err(|e| CliError::input(format!("{shown}: {e}")))?;
    let bad = |why: String| CliError::input(format!("{shown}: not a shipsim MCAP run: {why}"));
    let mut meta = BTreeMap::new();
    for record in mcap::read::LinearReader::new(&bytes).map_err(|e| bad(e.to_string()))? {
        if let mcap::records::Record::Metadata(m) = record.map_err(|e| bad(e.to_string()))? {
            if m.name == "shipsim" {
                meta = m.metadata;
            }
        }
    }
    let mut samples = Vec::new();
    for message in mcap::MessageStream::new(&bytes).map_err(|e| bad(e.to_string()))? {
        let m = message.map_err(|e| bad(e.to_string()))?;
        if m.channel.topic != "/state" {
            continue;
        }
        let v: serde_json::Value =
            serde_json::from_slice(&m.data).map_err(|e| bad(format!("/state message: {e}")))?;
        let field = |k: &str| {
            v[k].as_f64()
                .ok_or_else(|| bad(format!("/state message without a number `{k}`")))
        };
        samples.push(StepSample {
            step: samples.len() + 1,
            time: field("time")?,
            heave: field("heave")?,
            pitch: field("pitch")?,
            heave_velocity: field("heave_velocity")?,
            pitch_velocity: field("pitch_velocity")?,
            wetted_volume: field("wetted_volume")?,
            wave_elevation_at_origin: field("wave_elevation")?,
            restoring_heave: 0.0,
            restoring_pitch: 0.0,
            emerged_sections: 0,
            deck_immersed_sections: 0,
        });
    }
    let end = samples
        .last()
        .map(|s| s.time)
        .ok_or_else(|| bad("no /state messages".into()))?;
    let start = args.window.map_or(0.0, |w| (end - w).max(0.0));
    let get = |k: &str| meta.get(k).map_or("?", String::as_str);
    let knots: f64 = get("speed_knots").parse().unwrap_or(f64::NAN);
    let wave = if get("wave") == "regular head wave" {
        format!(
            "λ/L = {}, ζa = {:.3} m",
            get("lambda_over_l"),
            get("wave_amplitude_m").parse::<f64>().unwrap_or(f64::NAN)
        )
    } else {
        get("wave").to_string()
    };
    let caption = format!(
        "{}, U = {knots:.1} kn, {wave}, {} hydrostatics (pressure {})",
        get("hull"),
        get("hydrostatics"),
        get("pressure")
    );
    let runs = [History {
        label: format!("{} hydrostatics ({shown})", get("hydrostatics")),
        color: colors::NONLINEAR,
        samples: &samples,
    }];
    let fig = time_history_figure(&caption, &runs, (start, end), true);
    crate::plot::save(&fig, "out", &args.out)?;
    Ok(format!(
        "{shown}: {} samples, plotted {start:.1}–{end:.1} s to {}\n",
        samples.len(),
        args.out.display()
    ))
}
