//! Bounded mutation fuzzer for the two user file formats, driving the same functions the
//! `shipsim` program uses: the hull TOML (`parse_hull`: range checks, the hull parser, the name
//! check, then hydrostatics and the frequency limit of an accepted hull) and the section offsets
//! CSV (`section_from_text`: CSV parser, waterline clipping, contour validation, then one section
//! solve inside the validity range). A stable-toolchain equivalent of a cargo-fuzz target (no
//! nightly compiler is needed): seeds are the shipped hulls and the test data; mutations are
//! byte edits, number tokens replaced by extremes (`1e308`, `nan`, `-0`, huge integers, …),
//! line deletion/duplication/swaps, splices between seeds and truncation.
//!
//! Findings: a panic, an accepted input whose results are not finite, or an input taking more
//! than 2 s. Each is saved under `fuzz-findings/` (in the current directory) and the program
//! exits with status 1; otherwise 0.
//!
//! ```sh
//! cargo run --release -p shipsim-cli --example fuzz_inputs -- --seconds 300 --seed 1
//! ```

use std::panic::AssertUnwindSafe;
use std::path::Path;
use std::time::{Duration, Instant};

use shipsim_cli::commands::hull::parse_hull;
use shipsim_cli::commands::section::section_from_text;
use shipsim_cli::input::{HullOrigin, HullSource, SHIPPED};

const HULL_SEEDS: [&str; 4] = [
    include_str!("../tests/data/box.toml"),
    include_str!("../tests/data/wigley5.toml"),
    include_str!("../tests/data/bad_station.toml"),
    include_str!("../tests/data/missing_draft.toml"),
];

const CSV_SEEDS: [&str; 4] = [
    include_str!("../tests/data/semicircle.csv"),
    include_str!("../tests/data/box_above_waterline.csv"),
    include_str!("../tests/data/bad_offsets_field.csv"),
    "y,z\n0,-3\n2,-3.5\n4,-1\n5,0\n",
];

/// Replacement tokens for numbers.
const EXTREMES: [&str; 24] = [
    "0",
    "-0",
    "0.0",
    "-0.0",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "nan",
    "inf",
    "-inf",
    "1e15",
    "-1",
    "1",
    "2",
    "3.0e2",
    "9223372036854775807",
    "-9223372036854775808",
    "1e999",
    "[0, 1, 2]",
    "\"x\"",
    "[]",
    "0x10",
    "1_000",
];

thread_local! {
    static IN_CASE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Byte ranges of number-like tokens in `text`.
fn number_tokens(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() || (b[i] == b'-' && i + 1 < b.len() && b[i + 1].is_ascii_digit()) {
            let start = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b"._+-".contains(&b[i])) {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

fn mutate(rng: &mut Rng, input: &str, seeds: &[&str]) -> String {
    let mut text = input.to_string();
    for _ in 0..1 + rng.below(4) {
        match rng.below(8) {
            0 | 1 => {
                let toks = number_tokens(&text);
                if !toks.is_empty() {
                    let (a, b) = toks[rng.below(toks.len())];
                    let rep = EXTREMES[rng.below(EXTREMES.len())];
                    text.replace_range(a..b, rep);
                }
            }
            2 => {
                let mut lines: Vec<&str> = text.lines().collect();
                if !lines.is_empty() {
                    let i = rng.below(lines.len());
                    if rng.below(2) == 0 {
                        lines.remove(i);
                    } else {
                        let l = lines[i];
                        lines.insert(i, l);
                    }
                }
                text = lines.join("\n");
            }
            3 => {
                let mut lines: Vec<&str> = text.lines().collect();
                if lines.len() > 1 {
                    let (i, j) = (rng.below(lines.len()), rng.below(lines.len()));
                    lines.swap(i, j);
                }
                text = lines.join("\n");
            }
            4 => {
                let mut bytes = text.into_bytes();
                if !bytes.is_empty() {
                    let i = rng.below(bytes.len());
                    match rng.below(3) {
                        0 => bytes[i] = rng.next() as u8,
                        1 => {
                            bytes.remove(i);
                        }
                        _ => {
                            const SYMBOLS: &[u8] = b"[],=.-e\n\"#0 ";
                            bytes.insert(i, SYMBOLS[rng.below(SYMBOLS.len())])
                        }
                    }
                }
                text = String::from_utf8_lossy(&bytes).into_owned();
            }
            5 => {
                let other = seeds[rng.below(seeds.len())];
                let cut = |s: &str, r: &mut Rng| {
                    let mut k = r.below(s.len() + 1);
                    while !s.is_char_boundary(k) {
                        k -= 1;
                    }
                    k
                };
                let a = cut(&text, rng);
                let b = cut(other, rng);
                text = format!("{}{}", &text[..a], &other[b..]);
            }
            6 => {
                let mut k = rng.below(text.len() + 1);
                while !text.is_char_boundary(k) {
                    k -= 1;
                }
                text.truncate(k);
            }
            _ => {
                // Grow a point list or a station.
                if let Some(p) = text.find("[[station]]") {
                    let end = text[p + 1..]
                        .find("[[station]]")
                        .map_or(text.len(), |e| e + p + 1);
                    let block = text[p..end].to_string();
                    text.insert_str(p, &block);
                } else if let Some(l) = text.lines().nth(1) {
                    let l = format!("{l}\n");
                    text.push_str(&l);
                }
            }
        }
    }
    text
}

/// What one input did: `Ok(accepted)` or a finding.
fn hull_case(text: &str) -> Result<bool, String> {
    let source = HullSource {
        origin: HullOrigin::File("fuzz.toml".into()),
        text: text.to_string(),
    };
    let Ok(hull) = parse_hull(&source) else {
        return Ok(false);
    };
    let h = hull.hydrostatics();
    let v = serde_json::to_value(&h).map_err(|e| e.to_string())?;
    if let serde_json::Value::Object(map) = &v {
        if let Some((k, x)) = map.iter().find(|(_, x)| x.is_null()) {
            return Err(format!(
                "accepted hull: hydrostatic `{k}` = {x} is not finite"
            ));
        }
    }
    let b = shipsim_cli::limits::section_size(&hull);
    let w = shipsim_cli::limits::max_section_omega(b, hull.g);
    if !(w.is_finite() && w > 0.0) {
        return Err(format!("accepted hull: frequency limit {w} (b = {b})"));
    }
    Ok(true)
}

fn csv_case(text: &str) -> Result<bool, String> {
    let Ok((contour, solver)) = section_from_text(text, Path::new("fuzz.csv"), 32) else {
        return Ok(false);
    };
    let b = contour
        .iter()
        .map(|p| p[0].abs().max(p[1].abs()))
        .fold(0.0, f64::max);
    if b == 0.0 {
        return Ok(true);
    }
    // K·b = 1: well inside the validity range.
    let omega = (9.81 / b).sqrt();
    if let Ok(s) = solver.solve(omega, 1025.0, 9.81) {
        for (name, v) in [
            ("a33", s.added_mass),
            ("b33", s.damping),
            ("wave_amplitude_ratio", s.wave_amplitude_ratio),
        ] {
            if !v.is_finite() {
                return Err(format!("accepted contour: {name} = {v} at ω = {omega}"));
            }
        }
    }
    let a_inf = solver.added_mass_inf(1025.0);
    if !a_inf.is_finite() {
        return Err(format!("accepted contour: a33(∞) = {a_inf}"));
    }
    Ok(true)
}

fn main() {
    let mut seconds = 60.0;
    let mut seed = 1u64;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--seconds" => seconds = args.next().and_then(|v| v.parse().ok()).unwrap_or(60.0),
            "--seed" => seed = args.next().and_then(|v| v.parse().ok()).unwrap_or(1),
            other => {
                eprintln!("usage: fuzz_inputs [--seconds S] [--seed N] (unknown `{other}`)");
                std::process::exit(2);
            }
        }
    }
    // Panics inside a case are caught and reported as findings; elsewhere (the harness itself)
    // the default hook prints them.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !IN_CASE.with(|c| c.get()) {
            default_hook(info);
        }
    }));
    let mut hull_seeds: Vec<&str> = SHIPPED.iter().map(|s| s.2).collect();
    hull_seeds.extend(HULL_SEEDS);
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let deadline = Instant::now() + Duration::from_secs_f64(seconds);
    let (mut runs, mut accepted, mut findings) = (0u64, 0u64, 0u64);
    let mut slowest = Duration::ZERO;
    let mut corpus_hull: Vec<String> = hull_seeds.iter().map(|s| s.to_string()).collect();
    let mut corpus_csv: Vec<String> = CSV_SEEDS.iter().map(|s| s.to_string()).collect();
    while Instant::now() < deadline {
        let is_hull = rng.below(2) == 0;
        let (pool, seeds): (&mut Vec<String>, &[&str]) = if is_hull {
            (&mut corpus_hull, &hull_seeds)
        } else {
            (&mut corpus_csv, &CSV_SEEDS)
        };
        let base = pool[rng.below(pool.len())].clone();
        let input = mutate(&mut rng, &base, seeds);
        let start = Instant::now();
        IN_CASE.with(|c| c.set(true));
        let outcome = std::panic::catch_unwind(AssertUnwindSafe(|| {
            if is_hull {
                hull_case(&input)
            } else {
                csv_case(&input)
            }
        }));
        IN_CASE.with(|c| c.set(false));
        let took = start.elapsed();
        slowest = slowest.max(took);
        runs += 1;
        let finding = match outcome {
            Err(p) => Some(format!(
                "panic: {}",
                p.downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| p.downcast_ref::<String>().cloned())
                    .unwrap_or_default()
            )),
            Ok(Err(e)) => Some(e),
            Ok(Ok(_)) if took > Duration::from_secs(2) => Some(format!("slow: {took:?}")),
            Ok(Ok(ok)) => {
                if ok {
                    accepted += 1;
                    // Keep accepted variants (bounded) so mutations go deeper.
                    if pool.len() < 200 {
                        pool.push(input.clone());
                    }
                }
                None
            }
        };
        if let Some(what) = finding {
            findings += 1;
            let _ = std::fs::create_dir_all("fuzz-findings");
            let ext = if is_hull { "toml" } else { "csv" };
            let file = format!("fuzz-findings/finding-{seed}-{runs}.{ext}");
            let _ = std::fs::write(&file, &input);
            println!("FINDING ({what}) saved to {file}");
        }
    }
    println!(
        "fuzz_inputs: {runs} inputs in {seconds} s (seed {seed}), {accepted} accepted, \
         {findings} findings, slowest input {slowest:?}"
    );
    std::process::exit(if findings > 0 { 1 } else { 0 });
}
