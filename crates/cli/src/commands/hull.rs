//! `shipsim hull info | plot | design`.

use std::sync::atomic::{AtomicBool, Ordering};

use hydro_coeffs::hull::design::FormParameters;
use hydro_coeffs::hull::transform::TransformParameters;
use hydro_coeffs::hull::{Hull, HullError};

use crate::cli::{HullCommand, HullDesignArgs, HullInfoArgs, HullPlotArgs, HullTransformArgs};
use crate::error::{Classify, CliError, CliResult};
use crate::input::{self, HullSource};
use crate::output::json_text;
use crate::plot::{self, BodyPlan, ImageFormat};

/// Longest accepted hull `name` \[characters\].
pub const MAX_NAME_CHARS: usize = 200;

/// Loads the hull given to `--{option}` (a file, or a built-in hull: [`crate::input`]); every
/// failure is bad input (exit code 2) naming file, station and field. A TOML syntax or type error
/// also quotes the offending line (cut to a safe length), so the field is named.
pub fn load_hull(option: &str, path: &std::path::Path) -> CliResult<(Hull, HullSource)> {
    let (hull, source) = load_hull_geometry(option, path)?;
    let problems = hull.loading_problems();
    if !problems.is_empty() {
        let text = problems
            .iter()
            .map(|p| p.to_string())
            .collect::<Vec<_>>()
            .join("; ");
        if !ALLOW_UNSTABLE.load(Ordering::Relaxed) {
            return Err(CliError::input(format!(
                "{}: refused by the loading check: {text} (docs/cli.md, \"Loading check\"; an \
                 expert can run it anyway with --allow-unstable-hull)",
                source.label()
            )));
        }
        crate::ui::warn(format!(
            "{}: --allow-unstable-hull: running a hull the loading check refuses: {text}",
            source.label()
        ));
    }
    Ok((hull, source))
}

/// `--allow-unstable-hull`: the loading check of [`load_hull`] warns instead of refusing.
static ALLOW_UNSTABLE: AtomicBool = AtomicBool::new(false);

/// Sets the `--allow-unstable-hull` override for the rest of the process.
pub fn set_allow_unstable(allow: bool) {
    ALLOW_UNSTABLE.store(allow, Ordering::Relaxed);
}

/// Reads and parses a hull without the loading check (for `hull info` and `hull plot`, which
/// inspect a hull rather than run it).
pub fn load_hull_geometry(option: &str, path: &std::path::Path) -> CliResult<(Hull, HullSource)> {
    let source = input::hull_source(option, path)?;
    let hull = parse_hull(&source)?;
    Ok((hull, source))
}

/// Parses and checks a hull's text (ranges, the hull parser, the name); the messages name
/// `source.label()`. The part of [`load_hull`] after reading, also driven by the fuzz harness.
pub fn parse_hull(source: &HullSource) -> CliResult<Hull> {
    let label = source.label();
    crate::hull_bounds::check(&source.text, &label)?;
    let err = match Hull::from_toml_str(&source.text, &label) {
        Ok(hull) => {
            check_name(&hull.name, &label)?;
            return Ok(hull);
        }
        Err(e) => e,
    };
    let quoted = match &err {
        HullError::Toml { line, .. } if *line > 0 => source
            .text
            .lines()
            .nth(line - 1)
            .map(|l| format!(" (line {line}: `{}`)", input::echo(l.trim()))),
        _ => None,
    };
    // The TOML parser's own message may quote the line too: cut it to a safe length.
    let message = input::echo_message(&err.to_string());
    Err(CliError::input(format!(
        "hull file{}: {message}",
        quoted.unwrap_or_default()
    )))
}

/// A hull name is printed on terminals and in files: no control characters, bounded length.
fn check_name(name: &str, label: &str) -> CliResult<()> {
    if let Some((i, c)) = name.chars().enumerate().find(|(_, c)| c.is_control()) {
        return Err(CliError::input(format!(
            "{label}: field `name` = \"{}\": character {} is the control character U+{:04X}; \
             names must be printable text",
            input::echo(name),
            i + 1,
            c as u32
        )));
    }
    let n = name.chars().count();
    if n > MAX_NAME_CHARS {
        return Err(CliError::input(format!(
            "{label}: field `name` has {n} characters; the limit is {MAX_NAME_CHARS}"
        )));
    }
    Ok(())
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
        HullCommand::List => list(),
        HullCommand::Info(a) => info(a),
        HullCommand::Plot(a) => plot_body(a),
        HullCommand::Design(a) => design(a),
        HullCommand::Transform(a) => transform(a),
    }
}

/// `shipsim hull list`: the built-in hulls with their particulars.
fn list() -> CliResult<String> {
    let mut out = String::from(
        "built-in hulls (use as `--hull NAME` or `--hull NAME.toml`; a file of that name on disk wins):\n",
    );
    for (name, file, text) in input::SHIPPED {
        let hull =
            Hull::from_toml_str(text, file).runtime_err(|| format!("built-in hull `{name}`"))?;
        out.push_str(&format!(
            "  {name:<14} Lpp {:>7} m  T {:>6} m  {:>5.2} kn  {}\n",
            hull.lpp,
            hull.draft,
            hull.speed_knots(),
            hull.name
        ));
    }
    Ok(out)
}

fn info(args: &HullInfoArgs) -> CliResult<String> {
    let (hull, source) = load_hull_geometry("hull", &args.hull)?;
    for p in hull.loading_problems() {
        crate::ui::warn(format!(
            "{}: the loading check refuses this hull for runs: {p}",
            source.label()
        ));
    }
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
            source.label()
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
    crate::files::check_output("out", &args.out, &[&args.hull])?;
    ImageFormat::from_path("out", &args.out)?;
    let (hull, _) = load_hull_geometry("hull", &args.hull)?;
    plot::save(&BodyPlan { hull: &hull }, "out", &args.out)?;
    Ok(String::new())
}

/// Reads a generator's parameter file with `parse` (errors: bad input naming the file).
fn read_params<T>(
    path: &std::path::Path,
    parse: impl Fn(&str, &str) -> Result<T, HullError>,
) -> CliResult<T> {
    let text = input::read_text("--params", path)?;
    let label = input::echo(&path.display().to_string());
    parse(&text, &label).map_err(|e| {
        CliError::input(format!(
            "generator parameters: {}",
            input::echo_message(&e.to_string())
        ))
    })
}

/// Writes a generated hull to `out` and returns the one-line report of its particulars.
fn write_generated(
    params: &std::path::Path,
    out: &std::path::Path,
    hull: &Hull,
) -> CliResult<String> {
    std::fs::write(out, hull.to_toml_string())
        .runtime_err(|| format!("{}: cannot write hull file", out.display()))?;
    let h = hull.hydrostatics();
    Ok(format!(
        "{}: wrote {} ({} stations): Lpp {} m, B {:.3} m, T {} m, volume {:.1} m³, Cb {:.4}, LCB {:.3} m\n",
        params.display(),
        out.display(),
        hull.stations.len(),
        h.lpp,
        h.beam,
        h.draft,
        h.volume,
        h.cb,
        h.lcb
    ))
}

fn design(args: &HullDesignArgs) -> CliResult<String> {
    crate::files::check_output("out", &args.out, &[&args.params])?;
    let params = read_params(&args.params, FormParameters::from_toml_str)?;
    let hull = hydro_coeffs::hull::design::design(&params)
        .input_err(|| format!("{}: hull design", args.params.display()))?;
    write_generated(&args.params, &args.out, &hull)
}

fn transform(args: &HullTransformArgs) -> CliResult<String> {
    crate::files::check_output("out", &args.out, &[&args.params, &args.from])?;
    let params = read_params(&args.params, TransformParameters::from_toml_str)?;
    let (source, _) = load_hull("from", &args.from)?;
    let hull = hydro_coeffs::hull::transform::transform(&source, &params)
        .input_err(|| format!("{}: hull transform", args.params.display()))?;
    let mut report = write_generated(&args.params, &args.out, &hull)?;
    if let Some([cf, ca]) = hydro_coeffs::hull::transform::shift_coefficients(&source, &hull) {
        report.push_str(&format!(
            "area-curve shift: c_f = {cf:.5}, c_a = {ca:.5} (u' = u ± c·|u|(1 − |u|))\n"
        ));
    }
    Ok(report)
}
