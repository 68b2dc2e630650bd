//! `shipsim sweep --sea … --seeds SPEC`: the same sea state realised with many seeds, in
//! parallel, one row of record statistics per seed (docs/theory.md §9), with the shard and merge
//! contract of the λ sweep.
//!
//! * Each seed's run is deterministic and independent of the others and of the thread running
//!   it, and the rows are written sorted by seed, so the output does not depend on `--jobs`.
//! * `--shard K/N` runs the seeds i (0-based, in SPEC order) with i mod N = K. A CSV starts with
//!   provenance lines (`# format = shipsim-sea-sweep 1`, hull, speed, sea, hydrostatics,
//!   radiation, step, duration, `seeds_spec`, `cases`, `shard`, `shard_cases`, and the
//!   frequency-domain predictions, which are the same for every seed), then the table.
//!   `shipsim merge` checks that the shards are all the shards of one batch, each holding exactly
//!   its seeds, and writes the file of the unsharded run byte for byte.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use timesim::sea_stats::{predict, BowPoint, RecordStatistics};

use crate::cli::SweepArgs;
use crate::commands::sea::{run_seed, SeaSetup, SeedResult};
use crate::commands::simulate::TimeDomainShip;
use crate::error::{CliError, CliResult};
use crate::output::{Format, Table};
use crate::provenance::{fnv1a64, Provenance};

/// Value of the `format` provenance key of a seed batch.
pub const FORMAT: &str = "shipsim-sea-sweep 1";

/// Most seeds in one batch.
pub const MAX_SEEDS: usize = 100_000;

/// Columns of a seed batch (SI: m, rad, s; counts).
pub const COLUMNS: [&str; 25] = [
    "seed",
    "heave_mean",
    "heave_std",
    "heave_significant",
    "heave_crest_third",
    "heave_trough_third",
    "heave_max",
    "heave_min",
    "heave_tz",
    "pitch_mean",
    "pitch_std",
    "pitch_significant",
    "pitch_crest_third",
    "pitch_trough_third",
    "pitch_max",
    "pitch_min",
    "pitch_tz",
    "relative_bow_significant",
    "relative_bow_crest_third",
    "relative_bow_trough_third",
    "wave_significant",
    "deck_immersions",
    "bow_emergences",
    "emergence_events",
    "deck_immersion_events",
];

/// Parses `--seeds`: `A:B` (A ≤ B, all integers between), a comma list, or both; each seed once.
pub fn parse_seeds(text: &str) -> CliResult<Vec<u64>> {
    let bad = |why: String| CliError::input(format!("--seeds: `{}`: {why}", text.trim()));
    let int = |s: &str| -> CliResult<u64> {
        s.trim()
            .parse::<u64>()
            .map_err(|_| bad(format!("`{}` is not a non-negative integer", s.trim())))
    };
    let mut seeds = Vec::new();
    for part in text.split(',') {
        match part.split_once(':') {
            Some((a, b)) => {
                let (a, b) = (int(a)?, int(b)?);
                if a > b {
                    return Err(bad(format!("range {a}:{b} is empty (A > B)")));
                }
                if b - a >= MAX_SEEDS as u64 {
                    return Err(bad(format!("more than {MAX_SEEDS} seeds")));
                }
                seeds.extend(a..=b);
            }
            None => seeds.push(int(part)?),
        }
        if seeds.len() > MAX_SEEDS {
            return Err(bad(format!("more than {MAX_SEEDS} seeds")));
        }
    }
    let mut sorted = seeds.clone();
    sorted.sort_unstable();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(format!("seed {} is given twice", w[0])));
    }
    Ok(seeds)
}

/// One row of the table.
fn row(seed: u64, r: &SeedResult) -> Vec<f64> {
    let s = &r.statistics;
    let motion = |m: &RecordStatistics| {
        [
            m.mean,
            m.std,
            m.significant_amplitude,
            m.crest_third_mean,
            m.trough_third_mean,
            m.max,
            m.min,
            m.zero_upcrossing_period,
        ]
    };
    let mut v = vec![seed as f64];
    v.extend(motion(&s.heave));
    v.extend(motion(&s.pitch));
    v.extend([
        s.relative_bow.significant_amplitude,
        s.relative_bow.crest_third_mean,
        s.relative_bow.trough_third_mean,
        s.wave_midship.significant_amplitude,
        s.deck_immersions as f64,
        s.bow_emergences as f64,
        r.summary.emergence_events as f64,
        r.summary.deck_immersion_events as f64,
    ]);
    v
}

/// Runs `f(i)` for every index of `indices` on `jobs` threads (all cores if `None`); results in
/// the order of `indices`. `progress` is called after each.
fn parallel<T: Send>(
    indices: &[usize],
    jobs: Option<usize>,
    f: &(dyn Fn(usize) -> T + Sync),
    progress: &(dyn Fn() + Sync),
) -> Vec<T> {
    let threads = jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, indices.len().max(1));
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<(usize, T)>> = Mutex::new(Vec::with_capacity(indices.len()));
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some(&i) = indices.get(k) else { break };
                let r = f(i);
                progress();
                if let Ok(mut v) = results.lock() {
                    v.push((k, r));
                }
            });
        }
    });
    let mut v = results.into_inner().unwrap_or_else(|e| e.into_inner());
    v.sort_by_key(|(k, _)| *k);
    v.into_iter().map(|(_, r)| r).collect()
}

/// Runs `shipsim sweep --sea …`; returns the CSV (with provenance) or JSON text.
pub fn run(args: &SweepArgs) -> CliResult<String> {
    if args.plot.is_some() {
        return Err(CliError::input(
            "--plot: not available for a seed batch (draw one seed's spectra with \
             `simulate --sea … --plot-spectra FILE`)",
        ));
    }
    let setup = SeaSetup::from_args(&args.sea, &args.run)?;
    let spec = args
        .seeds
        .as_deref()
        .ok_or_else(|| CliError::input("--seeds: required with --sea in `sweep` (e.g. 1:20)"))?;
    let seeds = parse_seeds(spec)?;
    let (shard, jobs) = crate::limits::shard_and_jobs(args.shard.as_deref(), args.jobs)?;
    let ship = TimeDomainShip::load(&args.ship)?;
    let table = setup.table(&ship)?;
    // Input errors (duration too short for the ramp) before any run.
    let (prepared, skip) = setup.prepare(&ship, &table, seeds[0])?;
    let analysed = setup.duration - skip;
    let fit = prepared.state_space().cloned();
    drop(prepared);
    let selected = timesim::sweep::shard_indices(seeds.len(), shard);
    let bar = if crate::ui::quiet() {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(selected.len() as u64)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} seeds, {elapsed} elapsed, ETA {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let results = parallel(
        &selected,
        jobs,
        &|i| run_seed(&setup, &ship, &table, seeds[i]),
        &|| bar.inc(1),
    );
    bar.finish_and_clear();
    let mut rows: Vec<(u64, Vec<f64>)> = Vec::with_capacity(results.len());
    for (&i, r) in selected.iter().zip(results) {
        rows.push((seeds[i], row(seeds[i], &r?)));
    }
    rows.sort_by_key(|(seed, _)| *seed);
    let mut out = Table::new(&COLUMNS);
    for (_, r) in rows {
        out.push(r)?;
    }
    Ok(match args.format {
        Format::Json => out.render(Format::Json),
        Format::Csv => {
            let mut p = Provenance::default();
            let hull = ship.model.hull();
            p.push("format", FORMAT);
            p.push("program", format!("shipsim {}", crate::VERSION));
            p.push("hull", &hull.name);
            p.push("hull_file", ship.source.label());
            p.push("hull_fnv1a64", fnv1a64(ship.source.text.as_bytes()));
            p.push("speed_m_per_s", ship.speed);
            for (k, v) in setup.describe() {
                p.push(&k, v);
            }
            p.push("hydrostatics", setup.hydrostatics);
            p.push("pressure", setup.pressure_name());
            p.push("radiation", setup.radiation.name());
            if let Some(f) = &fit {
                p.push(
                    "radiation_fit",
                    serde_json::to_string(f).unwrap_or_default(),
                );
            }
            p.push(
                "dt_s",
                setup.dt.map_or("default".to_string(), |d| d.to_string()),
            );
            p.push("duration_s", setup.duration);
            p.push("analysed_from_s", skip);
            let fd = predict(
                &table,
                BowPoint::of_hull(hull),
                &setup.spectrum,
                2000,
                analysed,
            );
            p.push("fd_heave_significant_m", fd.heave.significant_amplitude);
            p.push("fd_pitch_significant_rad", fd.pitch.significant_amplitude);
            p.push(
                "fd_relative_bow_significant_m",
                fd.relative_bow.significant_amplitude,
            );
            p.push("fd_wave_significant_m", fd.wave.significant_amplitude);
            p.push("fd_heave_tz_s", fd.heave.zero_upcrossing_period);
            p.push("fd_pitch_tz_s", fd.pitch.zero_upcrossing_period);
            p.push(
                "fd_heave_significant_relative_scatter",
                fd.heave.significant_amplitude_relative_scatter(analysed),
            );
            p.push(
                "fd_pitch_significant_relative_scatter",
                fd.pitch.significant_amplitude_relative_scatter(analysed),
            );
            p.push("fd_deck_immersions", fd.deck_immersions);
            p.push("fd_bow_emergences", fd.bow_emergences);
            p.push("seeds_spec", spec.trim());
            p.push("cases", seeds.len());
            let (k, n) = shard.map_or((0, 1), |s| (s.index, s.count));
            p.push("shard", format!("{k}/{n}"));
            p.push("shard_cases", selected.len());
            p.to_lines() + &out.to_csv()
        }
    })
}

/// Whether `text` is a seed-batch CSV (its provenance names [`FORMAT`]).
pub fn is_sea_sweep(text: &str) -> bool {
    text.lines()
        .take_while(|l| l.trim_start().starts_with('#'))
        .any(|l| l.trim_start_matches('#').trim() == format!("format = {FORMAT}"))
}

/// `shipsim merge` of seed-batch shards `(name, text)`: checks as in [`crate::provenance`]
/// (same batch, shards 0/N … N−1/N once each, each holding exactly its seeds of `seeds_spec`,
/// the header and every value valid) and returns the unsharded run's CSV.
pub fn merge(files: &[(String, String)]) -> CliResult<String> {
    let mut parts = Vec::with_capacity(files.len());
    for (name, text) in files {
        let (p, start, body) = crate::provenance::split(text, name)?;
        if p.get("format") != Some(FORMAT) {
            return Err(CliError::input(format!(
                "{name}: not a seed-batch CSV (`# format = {FORMAT}`): a λ sweep and a seed \
                 batch cannot be merged"
            )));
        }
        parts.push((name.as_str(), p, start, body));
    }
    let named: Vec<(&str, &Provenance)> = parts.iter().map(|(n, p, _, _)| (*n, p)).collect();
    crate::provenance::agree(&named)?;
    let shards = crate::provenance::shards(&named)?;
    let (first_name, first, _, _) = &parts[0];
    let seeds = parse_seeds(first.get("seeds_spec").unwrap_or("")).map_err(|e| {
        CliError::input(format!(
            "{first_name}: provenance `seeds_spec`: {}",
            e.error
        ))
    })?;
    let header = COLUMNS.join(",");
    let mut rows: Vec<(u64, &str)> = Vec::new();
    for ((name, p, start, body), shard) in parts.iter().zip(shards) {
        let mut lines = body
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        match lines.next() {
            Some((_, h)) if h.trim() == header => {}
            _ => {
                return Err(CliError::input(format!(
                    "{name}:{}: the header is not the seed-batch header `{header}`",
                    start + 1
                )))
            }
        }
        let mut expected: Vec<u64> = timesim::sweep::shard_indices(seeds.len(), Some(shard))
            .into_iter()
            .map(|i| seeds[i])
            .collect();
        if p.get("shard_cases") != Some(expected.len().to_string().as_str()) {
            return Err(CliError::input(format!(
                "{name}: provenance `shard_cases` does not match the {} seeds of shard {}/{}",
                expected.len(),
                shard.index,
                shard.count
            )));
        }
        let mut got = Vec::new();
        for (i, line) in lines {
            let at = format!("{name}:{}", start + i + 1);
            let fields: Vec<&str> = line.trim().split(',').collect();
            if fields.len() != COLUMNS.len() {
                return Err(CliError::input(format!(
                    "{at}: {} fields, expected {}",
                    fields.len(),
                    COLUMNS.len()
                )));
            }
            let seed: u64 = fields[0].parse().map_err(|_| {
                CliError::input(format!(
                    "{at}: seed `{}` is not an integer",
                    crate::input::echo(fields[0])
                ))
            })?;
            for (f, c) in fields.iter().zip(COLUMNS).skip(1) {
                if !f.parse::<f64>().is_ok_and(f64::is_finite) {
                    return Err(CliError::input(format!(
                        "{at}: field `{c}` = `{}` is not a finite number",
                        crate::input::echo(f)
                    )));
                }
            }
            got.push(seed);
            rows.push((seed, line.trim()));
        }
        got.sort_unstable();
        expected.sort_unstable();
        if got != expected {
            return Err(CliError::input(format!(
                "{name}: holds seeds {got:?}, but shard {}/{} of `seeds_spec` has {expected:?}",
                shard.index, shard.count
            )));
        }
    }
    rows.sort_by_key(|(seed, _)| *seed);
    let mut provenance = first.clone();
    provenance.set("shard", "0/1");
    provenance.set("shard_cases", rows.len());
    let mut text = provenance.to_lines() + &header + "\n";
    for (_, r) in rows {
        text.push_str(r);
        text.push('\n');
    }
    Ok(text)
}
