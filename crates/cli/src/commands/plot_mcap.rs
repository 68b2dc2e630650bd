//! `shipsim plot RUN.mcap --out FILE.png`: heave and pitch time histories of a recorded run (the
//! `/state` channel written by `simulate --out`: `ros1` messages of `float64` fields, decoded by
//! their `ros1msg` schema; the JSON messages of earlier versions are read too), titled from its
//! `shipsim` metadata record.

use std::collections::BTreeMap;

use timesim::StepSample;

use crate::cli::PlotArgs;
use crate::error::{CliError, CliResult};
use crate::figures::{time_history_figure, History};
use crate::plot::{colors, ImageFormat};

/// Largest MCAP file read for plotting \[bytes\] (1 GiB: about 7·10⁶ recorded steps).
pub const MAX_MCAP_BYTES: u64 = 1 << 30;

/// The /state fields read, in [`StepSample`] order.
const STATE_FIELDS: [&str; 7] = [
    "time",
    "heave",
    "pitch",
    "heave_velocity",
    "pitch_velocity",
    "wetted_volume",
    "wave_elevation",
];

/// Index of each of [`STATE_FIELDS`] among the `float64` fields of a `ros1` /state channel's
/// `ros1msg` schema.
fn ros1_layout(channel: &mcap::Channel) -> Result<[usize; 7], String> {
    let schema = channel
        .schema
        .as_ref()
        .filter(|s| s.encoding == crate::mcap_out::SCHEMA_ENCODING)
        .ok_or("/state channel without a ros1msg schema")?;
    let text = std::str::from_utf8(&schema.data).map_err(|e| format!("/state schema: {e}"))?;
    let names = crate::mcap_out::float64_fields(text)
        .ok_or("/state schema is not made of float64 fields")?;
    let mut at = [0; 7];
    for (slot, k) in at.iter_mut().zip(STATE_FIELDS) {
        *slot = names
            .iter()
            .position(|n| *n == k)
            .ok_or_else(|| format!("/state schema without `float64 {k}`"))?;
    }
    Ok(at)
}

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
    // Where each /state field sits in a `ros1` message, once per channel.
    let mut layout: Option<(u16, [usize; 7])> = None;
    for message in mcap::MessageStream::new(&bytes).map_err(|e| bad(e.to_string()))? {
        let m = message.map_err(|e| bad(e.to_string()))?;
        if m.channel.topic != "/state" {
            continue;
        }
        let v = match m.channel.message_encoding.as_str() {
            "ros1" => {
                let at = match layout {
                    Some((id, at)) if id == m.channel.id => at,
                    _ => {
                        let at = ros1_layout(&m.channel).map_err(&bad)?;
                        layout = Some((m.channel.id, at));
                        at
                    }
                };
                let value = |i: usize| {
                    m.data
                        .get(8 * i..8 * i + 8)
                        .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
                        .ok_or_else(|| bad(format!("/state message of {} bytes", m.data.len())))
                };
                let mut v = [0.0; 7];
                for (slot, &i) in v.iter_mut().zip(&at) {
                    *slot = value(i)?;
                }
                v
            }
            // Files written by earlier builds of shipsim: JSON objects.
            "json" => {
                let v: serde_json::Value = serde_json::from_slice(&m.data)
                    .map_err(|e| bad(format!("/state message: {e}")))?;
                let mut out = [0.0; 7];
                for (slot, k) in out.iter_mut().zip(STATE_FIELDS) {
                    *slot = v[k]
                        .as_f64()
                        .ok_or_else(|| bad(format!("/state message without a number `{k}`")))?;
                }
                out
            }
            other => return Err(bad(format!("/state message encoding `{other}`"))),
        };
        samples.push(StepSample {
            step: samples.len() + 1,
            time: v[0],
            heave: v[1],
            pitch: v[2],
            heave_velocity: v[3],
            pitch_velocity: v[4],
            wetted_volume: v[5],
            wave_elevation_at_origin: v[6],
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
