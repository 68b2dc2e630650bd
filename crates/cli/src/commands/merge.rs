//! `shipsim merge A.csv B.csv …`: the shards of a sweep joined into the CSV of one unsharded run.
//!
//! A sweep writes its rows sorted by λ/L (ascending, stable), so the merge checks each file's
//! header, parses every row (reporting file and line on error), sorts all rows by λ/L and prints
//! them verbatim — the bytes are those an unsharded run prints.

use std::path::Path;

use crate::commands::sweep::SWEEP_COLUMNS;
use crate::error::{Classify, CliError, CliResult};

/// One data row kept verbatim with its λ/L key.
struct Row {
    lambda_over_l: f64,
    text: String,
}

/// Runs `shipsim merge`; returns the merged CSV text.
pub fn run(files: &[impl AsRef<Path>]) -> CliResult<String> {
    let header = SWEEP_COLUMNS.join(",");
    let mut rows = Vec::new();
    for file in files {
        let file = file.as_ref();
        let text = std::fs::read_to_string(file)
            .input_err(|| format!("{}: cannot read sweep CSV", file.display()))?;
        read_rows(file, &text, &header, &mut rows)?;
    }
    rows.sort_by(|a, b| a.lambda_over_l.total_cmp(&b.lambda_over_l));
    let mut out = header;
    out.push('\n');
    for row in rows {
        out.push_str(&row.text);
        out.push('\n');
    }
    Ok(out)
}

fn read_rows(file: &Path, text: &str, header: &str, rows: &mut Vec<Row>) -> CliResult<()> {
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, first)) if first.trim_end_matches('\r') == header => {}
        Some((_, first)) => {
            return Err(CliError::input(format!(
                "{}: line 1: header `{first}` is not the sweep header `{header}`",
                file.display()
            )))
        }
        None => {
            return Err(CliError::input(format!(
                "{}: empty file (expected the sweep header `{header}`)",
                file.display()
            )))
        }
    }
    for (i, line) in lines {
        let line = line.trim_end_matches('\r');
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != SWEEP_COLUMNS.len() {
            return Err(CliError::input(format!(
                "{}: line {}: {} fields, expected {} ({header})",
                file.display(),
                i + 1,
                fields.len(),
                SWEEP_COLUMNS.len()
            )));
        }
        for (field, column) in fields.iter().zip(SWEEP_COLUMNS) {
            match field.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => {}
                _ => {
                    return Err(CliError::input(format!(
                        "{}: line {}: field `{column}`: `{field}` is not a finite number",
                        file.display(),
                        i + 1
                    )))
                }
            }
        }
        let lambda_over_l: f64 = fields[0].trim().parse().unwrap_or(f64::NAN);
        rows.push(Row {
            lambda_over_l,
            text: line.to_string(),
        });
    }
    Ok(())
}
