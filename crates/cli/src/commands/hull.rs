//! `shipsim hull info | plot | design`.

use hydro_coeffs::hull::design::FormParameters;
use hydro_coeffs::hull::{Hull, HullError};

use crate::cli::{HullCommand, HullDesignArgs, HullInfoArgs, HullPlotArgs};
use crate::error::{Classify, CliError, CliResult};
use crate::output::json_text;
use crate::plot::{self, BodyPlan, ImageFormat};

/// Loads a hull file; every failure is bad input (exit code 2) naming file, station and field.
/// A TOML syntax or type error also quotes the offending line, so the field is named.
pub fn load_hull(path: &std::path::Path) -> CliResult<Hull> {
    let err = match Hull::from_toml_file(path) {
        Ok(hull) => return Ok(hull),
        Err(e) => e,
    };
    let quoted = match &err {
        HullError::Toml { line, .. } if *line > 0 => {
            std::fs::read_to_string(path).ok().and_then(|t| {
                t.lines()
                    .nth(line - 1)
                    .map(|l| format!(" (line {line}: `{}`)", l.trim()))
            })
        }
        _ => None,
    };
    Err(err).input_err(|| format!("hull file{}", quoted.unwrap_or_default()))
}

/// Units of the hydrostatic particulars printed by `hull info`.
fn unit(key: &str) -> &'static str {
    match key {
        "lpp" | "beam" | "draft" | "lcb" | "kb" | "lcf" | "bml" | "gml" | "origin_x" => "m",
        "volume" => "m³",
        "displacement" => "kg",
        "awp" => "m²",
        "i_long" => "m⁴",
        "trim" => "rad",
        "c33" => "N/m",
        "c35" => "N",
        "c55" => "N·m/rad",
        _ => "",
    }
}

/// Runs a `shipsim hull` subcommand; returns the text for standard output.
pub fn run(command: &HullCommand) -> CliResult<String> {
    match command {
        HullCommand::Info(a) => info(a),
        HullCommand::Plot(a) => plot_body(a),
        HullCommand::Design(a) => design(a),
    }
}

fn info(args: &HullInfoArgs) -> CliResult<String> {
    let hull = load_hull(&args.hull)?;
    let hydro = hull.hydrostatics();
    let value = serde_json::to_value(&hydro)
        .map_err(|e| CliError::runtime(format!("hydrostatics to JSON: {e}")))?;
    let serde_json::Value::Object(map) = &value else {
        return Err(CliError::runtime(
            "hydrostatics did not serialise to an object",
        ));
    };
    if let Some((k, _)) = map
        .iter()
        .find(|(_, v)| v.is_null() || v.as_f64().is_some_and(|x| !x.is_finite()))
    {
        return Err(CliError::runtime(format!(
            "{}: hydrostatic particular `{k}` is not a finite number",
            args.hull.display()
        )));
    }
    if args.json {
        let mut obj = map.clone();
        obj.insert("name".into(), serde_json::Value::String(hull.name.clone()));
        return Ok(json_text(&serde_json::Value::Object(obj)));
    }
    let mut out = format!(
        "{} — hydrostatics at the design draft, even keel (SI; lcb, lcf from midship, + forward)\n",
        hull.name
    );
    for (k, v) in map {
        out.push_str(&format!("{k:>14} = {v} {}\n", unit(k)));
    }
    Ok(out)
}

fn plot_body(args: &HullPlotArgs) -> CliResult<String> {
    ImageFormat::from_path("out", &args.out)?;
    let hull = load_hull(&args.hull)?;
    plot::save(&BodyPlan { hull: &hull }, "out", &args.out)?;
    Ok(String::new())
}

fn design(args: &HullDesignArgs) -> CliResult<String> {
    let params =
        FormParameters::from_toml_file(&args.params).input_err(|| "form parameters".to_string())?;
    let hull = hydro_coeffs::hull::design::design(&params)
        .input_err(|| format!("{}: hull design", args.params.display()))?;
    std::fs::write(&args.out, hull.to_toml_string())
        .runtime_err(|| format!("{}: cannot write hull file", args.out.display()))?;
    let h = hull.hydrostatics();
    Ok(format!(
        "{}: wrote {} ({} stations): Lpp {} m, B {:.3} m, T {} m, volume {:.1} m³, Cb {:.4}, LCB {:.3} m\n",
        args.params.display(),
        args.out.display(),
        hull.stations.len(),
        h.lpp,
        h.beam,
        h.draft,
        h.volume,
        h.cb,
        h.lcb
    ))
}
