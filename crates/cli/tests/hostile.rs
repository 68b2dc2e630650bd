//! Hostile and careless input (issue 11): every case runs the built binary in a fresh directory
//! holding only the files it needs, and asserts the exit code, that standard error names the
//! option or field (and the value or limit), that nothing panicked, that no file was left behind
//! (the directory holds exactly what it held before), and that it took under 10 s. The peak
//! memory of the largest case is checked once at the end (getrusage of the children, < 200 MB).
//!
//! The run that is interrupted by SIGINT and by SIGTERM is checked here too: what is left is a
//! complete MCAP file marked interrupted, read to the end by the official Python reader when it
//! is importable (CI installs it), and always by the Rust reader.

// The harness shared with the suite binary (`tests/suite/common.rs`).
#[path = "suite/common.rs"]
mod common;
use common::*;

use std::collections::BTreeSet;
use std::path::Path;
use std::time::{Duration, Instant};

/// One hostile case.
struct Case {
    /// What it tries.
    what: &'static str,
    /// Files to create first: (name, content).
    files: Vec<(String, Vec<u8>)>,
    /// Arguments (`{box}` = a valid small hull file in the directory, `{semi}` = a valid
    /// semicircle offsets CSV).
    args: Vec<String>,
    /// Expected exit code.
    code: i32,
    /// Substrings standard error must contain.
    needles: Vec<&'static str>,
    /// Substrings standard error must not contain.
    absent: Vec<&'static str>,
}

fn box_hull() -> String {
    std::fs::read_to_string(data("box.toml")).unwrap()
}

fn semicircle() -> String {
    std::fs::read_to_string(data("semicircle.csv")).unwrap()
}

/// A case with the valid box hull `box.toml` and `semi.csv` present.
fn case(what: &'static str, args: &str, code: i32, needles: &[&'static str]) -> Case {
    Case {
        what,
        files: vec![
            ("box.toml".into(), box_hull().into_bytes()),
            ("semi.csv".into(), semicircle().into_bytes()),
        ],
        args: args.split_whitespace().map(str::to_string).collect(),
        code,
        needles: needles.to_vec(),
        absent: vec![],
    }
}

/// A case whose hull file `h.toml` is the box with `from` replaced by `to`.
fn hull_case(what: &'static str, from: &str, to: &str, needles: &[&'static str]) -> Case {
    let text = box_hull();
    assert!(text.contains(from), "{what}: `{from}` not in box.toml");
    let mut c = case(what, "hull info --hull h.toml", 2, needles);
    c.files
        .push(("h.toml".into(), text.replacen(from, to, 1).into_bytes()));
    c
}

/// A run (`simulate`) on `h.toml` = `text` with `from` replaced by `to`, refused by the loading
/// check before any work (exit 2).
fn loading_case(
    what: &'static str,
    text: &str,
    from: &str,
    to: &str,
    needles: &[&'static str],
) -> Case {
    assert!(text.contains(from), "{what}: `{from}` not in the hull");
    let mut c = case(what, "simulate --hull h.toml --lambda 1", 2, needles);
    c.files
        .push(("h.toml".into(), text.replacen(from, to, 1).into_bytes()));
    c
}

/// A case whose offsets file `o.csv` has the given content.
fn offsets_case(what: &'static str, content: &str, needles: &[&'static str]) -> Case {
    let mut c = case(what, "section --offsets o.csv --omega 1", 2, needles);
    c.files.push(("o.csv".into(), content.as_bytes().to_vec()));
    c
}

fn with_file(mut c: Case, name: &str, content: &[u8]) -> Case {
    c.files.push((name.to_string(), content.to_vec()));
    c
}

fn absent(mut c: Case, what: &[&'static str]) -> Case {
    c.absent.extend_from_slice(what);
    c
}

fn corpus() -> Vec<Case> {
    let sim = "simulate --hull box.toml --lambda 1";
    let long_line = format!("name = \"x\"\n{}\n", "y".repeat(1_000_000));
    let stations: String = (0..1001)
        .map(|i| format!("[[station]]\nx = {i}.0\noffsets = [[0.0, 0.0], [1.0, 1.0]]\n"))
        .collect();
    let many_stations = box_hull().split("[[station]]").next().unwrap().to_string() + &stations;
    let bad_merge = "lambda_over_l,heave\n1,2\n";
    let tanker = std::fs::read_to_string(hull("tanker.toml")).unwrap();
    let refused = ["refused by the loading check", "--allow-unstable-hull"];
    vec![
        // --- hulls the model cannot float: refused at load, with the figures ---
        loading_case(
            "tanker with KG 50 m",
            &tanker,
            "vcg = 8.956",
            "vcg = 50.0",
            // G above the deck (19.62 m); GM_L stays +132 m (BM_L 176 m): only GM_T is negative.
            &[
                refused[0],
                refused[1],
                "h.toml",
                "mass.vcg",
                "50 m",
                "0 … 19.62 m",
            ],
        ),
        loading_case(
            "overweight barge",
            &box_hull(),
            "mass = 10250000.0",
            "mass = 30000000.0",
            // ρ · 100 m · 20 m · 10 m = 2.05e7 kg can be carried.
            &[
                refused[0],
                "mass.mass",
                "3.000000e7",
                "2.050000e7",
                "heavier than",
            ],
        ),
        loading_case(
            "LCG outside the hull",
            &box_hull(),
            "lcg = 0.0",
            "lcg = 60.0",
            &[refused[0], "mass.lcg", "60 m", "-50 … 50 m"],
        ),
        // --- bounded work: sizes and runs that would never end ---
        case(
            "duration 1e12",
            &format!("{sim} --duration 1e12"),
            2,
            &["--duration", "limit is 2000000 steps"],
        ),
        case(
            "duration 1e9",
            &format!("{sim} --duration 1e9"),
            2,
            &["--duration", "steps"],
        ),
        case(
            "dt 1e-9",
            &format!("{sim} --dt 1e-9"),
            2,
            &["--dt", "too small", "limit"],
        ),
        absent(
            case(
                "dt 50",
                &format!("{sim} --dt 50"),
                2,
                &["--dt", "50 s", "limit", "steps per encounter period"],
            ),
            &["memory_length", "frequency spacing"],
        ),
        absent(
            case(
                "dt 100",
                &format!("{sim} --dt 100"),
                2,
                &["--dt", "100 s", "limit"],
            ),
            &["memory_length"],
        ),
        case(
            "duration shorter than 10 periods",
            &format!("{sim} --duration 5"),
            2,
            &["--duration", "10 encounter periods"],
        ),
        case(
            "lambda 1e9",
            "simulate --hull box.toml --lambda 1e9",
            2,
            &["--lambda", "1.000e9", "limit 100"],
        ),
        case(
            "lambda 1e-9 simulate",
            "simulate --hull box.toml --lambda 1e-9",
            2,
            &["--lambda", "validity limit"],
        ),
        // Issue 12: the frequency domain serves any short wave (bounded time and memory) from the
        // high-frequency asymptotic branch, and says so on standard error.
        case(
            "rao lambda 1e-9 (asymptotic branch)",
            "rao --hull box.toml --lambda 1e-9",
            0,
            &["--lambda", "1.000e-9", "asymptotic branch"],
        ),
        case(
            "rao s175 lambda 0.02 (built-in hull, asymptotic branch)",
            "rao --hull s175.toml --lambda 0.02",
            0,
            &["--lambda", "0.02", "asymptotic branch"],
        ),
        case(
            "rao lambda 1000 (beyond the λ/L limit)",
            "rao --hull box.toml --lambda 1000",
            2,
            &["--lambda", "1000", "limit 100"],
        ),
        case(
            "section omega 1e5",
            "section --offsets semi.csv --omega 1e5",
            2,
            &["--omega", "100000", "validity limit"],
        ),
        case(
            "section too many omegas",
            "section --offsets semi.csv --omega 0.1:10:100000",
            2,
            &["--omega", "100000 values", "limit is 1000"],
        ),
        case(
            "section segments 2",
            "section --offsets semi.csv --omega 1 --segments 2",
            2,
            &["--segments", "2", "4..=1024"],
        ),
        case(
            "section segments 1e6",
            "section --offsets semi.csv --omega 1 --segments 1000000",
            2,
            &["--segments", "1000000"],
        ),
        case(
            "coeffs too many omegas",
            "coeffs --hull box.toml --omega 0.1:1:5000",
            2,
            &["--omega", "5000 values"],
        ),
        case(
            "coeffs omega 100 (asymptotic branch)",
            "coeffs --hull box.toml --omega 0.5,100",
            0,
            &["--omega", "ω_e 100", "asymptotic branch"],
        ),
        case(
            "sweep too many cases",
            "sweep --hull box.toml --lambda 0.5:3:2000",
            2,
            &["--lambda", "2000 values"],
        ),
        case(
            "sweep jobs 10000",
            "sweep --hull box.toml --lambda 1 --jobs 10000",
            2,
            &["--jobs", "10000", "64"],
        ),
        case(
            "sweep jobs 0",
            "sweep --hull box.toml --lambda 1 --jobs 0",
            2,
            &["--jobs", "0"],
        ),
        case(
            "kernels dt 1e-9",
            "kernels --hull box.toml --dt 1e-9",
            2,
            &["--dt", "accepted range"],
        ),
        case(
            "kernels dt 100",
            "kernels --hull box.toml --dt 100",
            2,
            &["--dt", "100 s", "accepted range"],
        ),
        case(
            "hull from /dev/zero",
            "hull info --hull /dev/zero",
            2,
            &["--hull", "/dev/zero", "not a regular file"],
        ),
        case(
            "hull is a directory",
            "hull info --hull .",
            2,
            &["--hull", "directory"],
        ),
        with_file(
            case(
                "one-line 1 MB hull",
                "hull info --hull big.toml",
                2,
                &["big.toml", "characters)"],
            ),
            "big.toml",
            long_line.as_bytes(),
        ),
        with_file(
            case(
                "1001 stations",
                "hull info --hull many.toml",
                2,
                &["1001 stations", "limit is 1000"],
            ),
            "many.toml",
            many_stations.as_bytes(),
        ),
        case(
            "offsets from /dev/zero",
            "section --offsets /dev/zero --omega 1",
            2,
            &["--offsets", "not a regular file"],
        ),
        case(
            "merge /dev/zero",
            "merge /dev/zero",
            2,
            &["merge input", "not a regular file"],
        ),
        // --- numbers the user can fix: exit 2 in the user's words ---
        case(
            "amplitude beyond breaking",
            &format!("{sim} --amplitude 100"),
            2,
            &["--amplitude", "100 m", "breaking limit 1/7"],
        ),
        case(
            "sweep amplitude beyond breaking",
            "sweep --hull box.toml --lambda 1 --amplitude 1000",
            2,
            &["--amplitude", "breaking"],
        ),
        case(
            "steepness 1/2",
            &format!("{sim} --steepness 1/2"),
            2,
            &["--steepness", "1/2"],
        ),
        case(
            "steepness 1/0",
            &format!("{sim} --steepness 1/0"),
            2,
            &["--steepness", "divides by zero"],
        ),
        case(
            "lambda nan",
            "simulate --hull box.toml --lambda nan",
            2,
            &["--lambda", "NaN"],
        ),
        case(
            "lambda inf",
            "simulate --hull box.toml --lambda inf",
            2,
            &["--lambda", "inf"],
        ),
        case(
            "speed -1 kn",
            &format!("{sim} --speed-knots -1"),
            2,
            &["--speed-knots", "-1"],
        ),
        case(
            "speed 1e308 kn",
            &format!("{sim} --speed-knots 1e308"),
            2,
            &["--speed-knots", "limit of 100 kn"],
        ),
        case("dt 0", &format!("{sim} --dt 0"), 2, &["--dt", "0"]),
        case(
            "duration -5",
            &format!("{sim} --duration -5"),
            2,
            &["--duration", "-5"],
        ),
        case(
            "omega SPEC with zero count",
            "section --offsets semi.csv --omega 1:2:0",
            2,
            &["--omega", "1:2:0"],
        ),
        case(
            "omega SPEC not a number",
            "section --offsets semi.csv --omega 1,abc",
            2,
            &["--omega", "abc"],
        ),
        case(
            "lambda SPEC negative",
            "rao --hull box.toml --lambda -1",
            2,
            &["--lambda", "-1"],
        ),
        case(
            "shard 3/2",
            "sweep --hull box.toml --lambda 1 --shard 3/2",
            2,
            &["--shard", "3/2"],
        ),
        case(
            "shard garbage",
            "sweep --hull box.toml --lambda 1 --shard x",
            2,
            &["--shard", "x"],
        ),
        case(
            "rho 0",
            "section --offsets semi.csv --omega 1 --rho 0",
            2,
            &["--rho", "0"],
        ),
        case(
            "missing hull, no such built-in",
            "hull info --hull nope.toml",
            2,
            &["--hull", "nope.toml", "built-in hulls"],
        ),
        // --- hull file values ---
        hull_case(
            "lpp 1e308",
            "lpp = 100.0",
            "lpp = 1e308",
            &["h.toml", "`lpp`", "1.000e308", "out of range"],
        ),
        hull_case(
            "draft 1e308",
            "draft = 5.0",
            "draft = 1e308",
            &["`draft`", "out of range"],
        ),
        hull_case(
            "displacement 1e308 named as displacement",
            "mass = 10250000.0",
            "displacement = 1e308",
            &["`mass.displacement`", "1.000e308"],
        ),
        hull_case(
            "kyy 1e308",
            "kyy = 25.0",
            "kyy = 1e308",
            &["`mass.kyy`", "out of range"],
        ),
        hull_case(
            "offset z 1e308",
            "[10.0, 10.0]]",
            "[10.0, 1e308]]",
            &["station[0].offsets[2].z", "out of range"],
        ),
        hull_case(
            "offset point with 3 values",
            "[10.0, 10.0]]",
            "[10.0, 10.0, 3.0]]",
            &["station[0].offsets[2]", "3 value(s)", "[y, z]"],
        ),
        hull_case(
            "offset point with 1 value",
            "[10.0, 10.0]]",
            "[10.0]]",
            &["station[0].offsets[2]", "1 value(s)"],
        ),
        hull_case(
            "speed_knots 1e308",
            "speed_knots = 10.0",
            "speed_knots = 1e308",
            &["`speed_knots`", "out of range"],
        ),
        hull_case("rho 0", "rho = 1025.0", "rho = 0.0", &["`rho`", "0"]),
        hull_case("g negative", "g = 9.81", "g = -9.81", &["`g`", "-9.81"]),
        hull_case("lcg nan", "lcg = 0.0", "lcg = nan", &["mass.lcg", "NaN"]),
        hull_case(
            "station x inf",
            "x = -50.0",
            "x = inf",
            &["station 0", "`x`"],
        ),
        absent(
            hull_case(
                "ANSI escape in name",
                "name = \"test box\"",
                "name = \"red \\u001b[31m box\"",
                &["field `name`", "control character U+001B"],
            ),
            &["\u{1b}"],
        ),
        hull_case(
            "name of 1000 characters",
            "name = \"test box\"",
            &format!("name = \"{}\"", "n".repeat(1000)),
            &["field `name`", "1000 characters", "limit is 200"],
        ),
        hull_case(
            "syntax error",
            "lpp = 100.0",
            "lpp = = 100.0",
            &["h.toml", "line"],
        ),
        hull_case(
            "unknown field",
            "lpp = 100.0",
            "lpp = 100.0\nlength = 3",
            &["length"],
        ),
        hull_case(
            "missing draft",
            "draft = 5.0\n",
            "",
            &["missing field `draft`"],
        ),
        hull_case(
            "negative half-breadth",
            "[10.0, 0.0], [10.0, 10.0]]",
            "[-10.0, 0.0], [10.0, 10.0]]",
            &["station 0", "`y`", "-10"],
        ),
        with_file(
            case(
                "hull not UTF-8",
                "hull info --hull bin.toml",
                2,
                &["--hull", "not UTF-8"],
            ),
            "bin.toml",
            &[0xff, 0xfe, 0x00, 0x41],
        ),
        with_file(
            case(
                "empty hull file",
                "hull info --hull empty.toml",
                2,
                &["missing field"],
            ),
            "empty.toml",
            b"",
        ),
        // --- offsets CSV ---
        offsets_case(
            "offsets with 3 columns",
            "y,z\n0,-1,5\n1,0\n",
            &["o.csv", "3"],
        ),
        offsets_case(
            "offsets bad header",
            "a,b\n0,-1\n1,0\n",
            &["o.csv", "header"],
        ),
        offsets_case("offsets 1e999", "y,z\n0,-1e999\n1,0\n", &["o.csv", "`z`"]),
        offsets_case(
            "offsets never reach the waterline",
            "y,z\n0,-2\n1,-1\n",
            &["o.csv", "z = 0"],
        ),
        offsets_case(
            "self-intersecting contour",
            "y,z\n0,-2\n2,-1\n2,-2\n0.5,-0.5\n1,0\n",
            &[
                "o.csv",
                "self-intersecting",
                "line 2 → line 3",
                "line 4 → line 5",
            ],
        ),
        offsets_case(
            "contour folding back on itself",
            "y,z\n0,-2\n1,-1\n0.5,-1.5\n2,0\n",
            &["o.csv", "folds back"],
        ),
        // --- output files ---
        case(
            "out is the hull",
            &format!("{sim} --out box.toml"),
            2,
            &["--out", "input file"],
        ),
        case(
            "out is a device",
            &format!("{sim} --out /dev/null"),
            2,
            &["--out", "/dev/null", "not a regular file"],
        ),
        case(
            "out in a missing directory",
            &format!("{sim} --out nodir/x.mcap"),
            2,
            &["--out", "nodir", "does not exist"],
        ),
        case(
            "out is a directory",
            &format!("{sim} --out ."),
            2,
            &["--out"],
        ),
        case(
            "out name over 255 bytes",
            &format!("{sim} --out {}.mcap", "n".repeat(300)),
            2,
            &["--out", "305 bytes", "limit is 255"],
        ),
        case(
            "sweep plot in a missing directory",
            "sweep --hull box.toml --lambda 1 --plot nodir/x.png",
            2,
            &["--plot", "nodir", "does not exist"],
        ),
        case(
            "rao plot in a missing directory",
            "rao --hull box.toml --lambda 1 --plot nodir/x.png",
            2,
            &["--plot", "nodir"],
        ),
        case(
            "rao plot with a bad extension",
            "rao --hull box.toml --lambda 1 --plot x.txt",
            2,
            &["--plot", "x.txt"],
        ),
        case(
            "hull plot onto the hull",
            "hull plot --hull box.toml --out box.toml",
            2,
            &["--out", "input file"],
        ),
        case(
            "hull plot in a missing directory",
            "hull plot --hull box.toml --out nodir/b.png",
            2,
            &["--out", "nodir"],
        ),
        case(
            "design onto its own parameters",
            "hull design --params box.toml --out box.toml",
            2,
            &["--out", "input file"],
        ),
        // --- merge ---
        case(
            "merge a missing file",
            "merge none.csv",
            2,
            &["none.csv", "no such file"],
        ),
        with_file(
            case("merge a malformed CSV", "merge m.csv", 2, &["m.csv"]),
            "m.csv",
            bad_merge.as_bytes(),
        ),
    ]
}

fn listing(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

#[test]
fn hostile_corpus() {
    let cases = corpus();
    assert!(cases.len() >= 60, "corpus has {} cases", cases.len());
    let mut slowest = (Duration::ZERO, "");
    for c in &cases {
        let dir = tempfile::tempdir().unwrap();
        for (name, content) in &c.files {
            std::fs::write(dir.path().join(name), content).unwrap();
        }
        // The symlink and special-file cases are made here (not as plain files).
        let before = listing(dir.path());
        let args: Vec<&str> = c.args.iter().map(String::as_str).collect();
        let start = Instant::now();
        let run = shipsim_in(dir.path(), &args);
        let took = start.elapsed();
        assert_eq!(
            run.code, c.code,
            "{}: exit code\nstdout:\n{}\nstderr:\n{}",
            c.what, run.stdout, run.stderr
        );
        for n in &c.needles {
            assert!(
                run.stderr.contains(n),
                "{}: stderr lacks `{n}`:\n{}",
                c.what,
                run.stderr
            );
        }
        for n in &c.absent {
            assert!(
                !run.stderr.contains(n),
                "{}: stderr contains `{n:?}`:\n{}",
                c.what,
                run.stderr
            );
        }
        assert!(
            !run.stderr.contains("panicked") && !run.stderr.contains("RUST_BACKTRACE"),
            "{}: panic\n{}",
            c.what,
            run.stderr
        );
        assert!(
            run.stderr.len() < 2000,
            "{}: message of {} bytes",
            c.what,
            run.stderr.len()
        );
        assert_eq!(listing(dir.path()), before, "{}: files left behind", c.what);
        assert!(took < Duration::from_secs(10), "{}: took {took:?}", c.what);
        if took > slowest.0 {
            slowest = (took, c.what);
        }
        println!(
            "[{:>5} ms] exit {} {}: {}",
            took.as_millis(),
            run.code,
            c.what,
            run.stderr.trim()
        );
    }
    let peak_kb = children_peak_rss_kb();
    println!(
        "{} hostile cases; slowest {:?} ({}); peak RSS of a child {} kB",
        cases.len(),
        slowest.0,
        slowest.1,
        peak_kb
    );
    assert!(peak_kb < 200 * 1024, "a case used {peak_kb} kB");
}

/// Largest resident set of any waited-for child process [kB] (Linux reports kB).
fn children_peak_rss_kb() -> i64 {
    // SAFETY: getrusage fills the zeroed struct; RUSAGE_CHILDREN is always valid.
    unsafe {
        let mut usage: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage);
        usage.ru_maxrss
    }
}

#[test]
fn outputs_never_replace_links_or_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let hull = dir.path().join("box.toml");
    std::fs::write(&hull, box_hull()).unwrap();
    let target = dir.path().join("target.mcap");
    std::fs::write(&target, b"keep me").unwrap();
    let link = dir.path().join("link.mcap");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let hard = dir.path().join("hard.mcap");
    std::fs::hard_link(&hull, &hard).unwrap();
    for (out, needle) in [("link.mcap", "symbolic link"), ("hard.mcap", "input file")] {
        shipsim_in(
            dir.path(),
            &[
                "simulate", "--hull", "box.toml", "--lambda", "1", "--out", out,
            ],
        )
        .fails_with(2, &["--out", needle]);
    }
    assert_eq!(std::fs::read(&target).unwrap(), b"keep me");
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert_eq!(std::fs::read_to_string(&hull).unwrap(), box_hull());
}

/// `section` with one frequency beyond the validity range: the others are printed, the bad one
/// is named, exit 2.
#[test]
fn one_bad_frequency_keeps_the_other_rows() {
    let run = shipsim(&[
        "section",
        "--offsets",
        &data("semicircle.csv"),
        "--omega",
        "1,1e5,2",
    ]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    let rows = assert_columns(
        &run.stdout,
        &["omega", "a33", "b33", "wave_amplitude_ratio"],
    );
    let omegas: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(omegas, vec![1.0, 2.0], "{}", run.stdout);
    assert!(run.stderr.contains("100000") && run.stderr.contains("--omega"));
    println!("stderr: {}", run.stderr.trim());
}

/// SIGINT and SIGTERM during `simulate --out`: a complete MCAP file marked interrupted is left
/// under the requested (long, 240-character) name, no temporary, exit 128 + signal.
#[test]
fn interrupted_run_leaves_a_complete_marked_file() {
    for (signal, code, name) in [
        (libc::SIGINT, 130, "SIGINT"),
        (libc::SIGTERM, 143, "SIGTERM"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("box.toml"), box_hull()).unwrap();
        let out = format!("{}.mcap", "r".repeat(235));
        let child = std::process::Command::new(env!("CARGO_BIN_EXE_shipsim"))
            .env("SHIPSIM_CACHE_DIR", common::test_cache_dir())
            .args([
                "simulate",
                "--hull",
                "box.toml",
                "--lambda",
                "1",
                "--duration",
                "150000",
                "--out",
                &out,
            ])
            .current_dir(dir.path())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Wait until the run writes (its temporary file exists), then let it take some steps.
        let start = Instant::now();
        while !listing(dir.path()).iter().any(|f| f.ends_with(".partial")) {
            assert!(
                start.elapsed() < Duration::from_secs(120),
                "run never started"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
        std::thread::sleep(Duration::from_millis(300));
        // SAFETY: sending a signal to our own child process.
        unsafe {
            libc::kill(child.id() as i32, signal);
        }
        let result = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&result.stderr);
        println!("{name}: exit {:?}: {}", result.status.code(), stderr.trim());
        assert_eq!(result.status.code(), Some(code), "{stderr}");
        assert!(
            stderr.contains(name) && stderr.contains("interrupted"),
            "{stderr}"
        );
        assert!(
            result.stdout.is_empty(),
            "no summary for an interrupted run"
        );
        assert_eq!(
            listing(dir.path()),
            BTreeSet::from(["box.toml".to_string(), out.clone()]),
            "only the hull and the completed file"
        );
        let path = dir.path().join(&out);
        let bytes = std::fs::read(&path).unwrap();
        let summary = mcap::Summary::read(&bytes)
            .unwrap()
            .expect("summary section");
        let stats = summary.stats.expect("statistics");
        let mut status = None;
        for m in mcap::read::LinearReader::new(&bytes).unwrap() {
            if let mcap::records::Record::Metadata(meta) = m.unwrap() {
                if meta.name == "shipsim_status" {
                    status = Some(meta.metadata);
                }
            }
        }
        let status = status.expect("shipsim_status record");
        assert_eq!(status["status"], "interrupted");
        assert_eq!(status["signal"], name);
        let samples: u64 = status["samples"].parse().unwrap();
        let planned: u64 = status["steps_planned"].parse().unwrap();
        assert!(samples > 0 && samples < planned, "{samples} of {planned}");
        // Six channels a step: /heave, /pitch, /wetted_volume, /state and the wave elevation at
        // midship and at the bow.
        assert_eq!(stats.message_count, 6 * samples);
        let read = mcap::MessageStream::new(&bytes).unwrap().count() as u64;
        assert_eq!(
            read,
            6 * samples,
            "Rust reader reads every message to the end"
        );
        println!(
            "{name}: {samples} of {planned} steps kept, {} bytes",
            bytes.len()
        );
        python_check(&path);
    }
}

/// The official Python reader (`pip install mcap`), when importable.
fn python_check(path: &Path) {
    if let Some(text) = python_mcap_check(path, &["any", "interrupted"]) {
        println!("python mcap reader: {}", &text[..text.len().min(300)]);
    }
}
