//! `shipsim merge A.csv B.csv …`: the shards of a sweep joined into the CSV of one unsharded run
//! (rows sorted by λ/L, as a sweep prints them; [`crate::csv`] checks headers, fields and duplicate
//! cases).

use std::path::Path;

use crate::error::{Classify, CliResult};

/// Runs `shipsim merge`; returns the merged CSV text. Unreadable or malformed files are bad input.
pub fn run(files: &[impl AsRef<Path>]) -> CliResult<String> {
    let mut parts = Vec::with_capacity(files.len());
    for file in files {
        let file = file.as_ref();
        let text = crate::input::read_text("merge input", file)?;
        parts.push((file.display().to_string(), text));
    }
    crate::csv::merge_sweep_csv(&parts).input_err(|| "merge".to_string())
}
