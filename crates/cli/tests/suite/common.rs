//! Shared harness of the CLI integration tests: runs the built `shipsim` binary and checks output.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Result of one run of the binary.
pub struct Run {
    /// Exit code (-1 if killed by a signal).
    pub code: i32,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

impl Run {
    /// Panics with the full output unless the run succeeded.
    pub fn ok(self) -> Self {
        assert_eq!(
            self.code, 0,
            "expected success\nstdout:\n{}\nstderr:\n{}",
            self.stdout, self.stderr
        );
        self
    }

    /// Asserts exit code `code` and that stderr contains every needle (case-sensitive).
    pub fn fails_with(self, code: i32, needles: &[&str]) -> Self {
        assert_eq!(
            self.code, code,
            "exit code\nstdout:\n{}\nstderr:\n{}",
            self.stdout, self.stderr
        );
        for n in needles {
            assert!(
                self.stderr.contains(n),
                "stderr lacks `{n}`:\n{}",
                self.stderr
            );
        }
        assert!(!self.stderr.contains("panicked"), "panic:\n{}", self.stderr);
        println!("exit {} with message: {}", self.code, self.stderr.trim());
        self
    }
}

/// The model cache of this test process: under the target directory, never the user's cache.
pub fn test_cache_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("model-cache-{}", std::process::id()))
}

/// Runs `shipsim` with `args` from the workspace root.
pub fn shipsim(args: &[&str]) -> Run {
    shipsim_in(&workspace_root(), args)
}

/// Runs `shipsim` with `args` in directory `dir`.
pub fn shipsim_in(dir: &Path, args: &[&str]) -> Run {
    let out: Output = Command::new(env!("CARGO_BIN_EXE_shipsim"))
        .args(args)
        .env("SHIPSIM_CACHE_DIR", test_cache_dir())
        .current_dir(dir)
        .output()
        .expect("start shipsim");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The workspace root (two levels above this crate).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("root")
}

/// Runs the official Python MCAP reader (`tests/data/check_mcap.py`; `pip install mcap`) on
/// `path` with the script's further `args`, and fails the test if it rejects the file. Its
/// standard output, or `None` (with a note) when `mcap` is not importable.
pub fn python_mcap_check(path: &Path, args: &[&str]) -> Option<String> {
    let probe = Command::new("python3").args(["-c", "import mcap"]).status();
    if !matches!(probe, Ok(s) if s.success()) {
        println!("python mcap reader not importable; Rust reader checks only");
        return None;
    }
    let script = data("check_mcap.py");
    let out = Command::new("python3")
        .arg(script)
        .arg(path)
        .args(args)
        .output();
    let out = out.expect("python3 runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "python mcap check failed: {stderr}");
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The `float64` fields of a shipsim MCAP message (`ros1` encoding: little-endian doubles back
/// to back, in schema order).
pub fn float64s(data: &[u8]) -> Vec<f64> {
    assert_eq!(data.len() % 8, 0, "a ros1 message of float64 fields");
    data.chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect()
}

/// A file under `crates/cli/tests/data/`, as an absolute path string.
pub fn data(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// A file under the workspace's `hulls/`, as an absolute path string.
pub fn hull(name: &str) -> String {
    workspace_root()
        .join("hulls")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// Parses a CSV text into its header and rows of numbers (after any `#` provenance lines);
/// asserts every field is a number.
pub fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    // `#` lines before the header are provenance (sweep CSVs), not data.
    let mut lines = text.lines().skip_while(|l| l.starts_with('#'));
    let header: Vec<String> = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .filter(|l| !l.is_empty())
        .map(|l| {
            let row: Vec<f64> = l
                .split(',')
                .map(|f| {
                    f.parse::<f64>()
                        .unwrap_or_else(|_| panic!("field `{f}` in `{l}`"))
                })
                .collect();
            assert_eq!(row.len(), header.len(), "row `{l}`");
            row
        })
        .collect();
    (header, rows)
}

/// The column names of a CSV header line.
pub fn header(line: &str) -> Vec<&str> {
    line.split(',').collect()
}

/// Asserts the CSV header is exactly `columns`.
pub fn assert_columns(text: &str, columns: &[&str]) -> Vec<Vec<f64>> {
    let (header, rows) = parse_csv(text);
    assert_eq!(header, columns, "CSV header");
    rows
}
