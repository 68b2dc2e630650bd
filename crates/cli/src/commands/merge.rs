//! `shipsim merge A.csv B.csv …`: the shards of a sweep joined into the CSV of one unsharded run
//! (rows sorted by λ/L, as a sweep prints them), after [`crate::provenance`] checked that they are
//! all the shards of one sweep, complete, without repeats, and with valid values.

use std::path::Path;

use crate::error::CliResult;

/// Runs `shipsim merge`; returns the merged CSV text. Unreadable or malformed files are bad input.
pub fn run(files: &[impl AsRef<Path>]) -> CliResult<String> {
    let mut texts = Vec::with_capacity(files.len());
    for file in files {
        let file = file.as_ref();
        let text = crate::input::read_text("merge input", file)?;
        texts.push((crate::input::echo(&file.display().to_string()), text));
    }
    // Seed batches of `sweep --sea` have their own table (commands::sea_sweep).
    if texts
        .iter()
        .any(|(_, t)| crate::commands::sea_sweep::is_sea_sweep(t))
    {
        return crate::commands::sea_sweep::merge(&texts);
    }
    let mut parts = Vec::with_capacity(texts.len());
    for (name, text) in &texts {
        parts.push(crate::provenance::parse(text, name)?);
    }
    crate::provenance::merge(&parts)
}
