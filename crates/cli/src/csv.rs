//! The CSV formats of the program (the libraries return plain records and know no file format):
//! sweep tables (write, parse, merge of shards) and the rows of the kernel table.
//!
//! Numbers are written in Rust's shortest round-trip form, so a parse and re-print reproduces a
//! sweep table byte for byte (what makes `shipsim merge` of shards equal an unsharded run).

use thiserror::Error;
use timesim::kernels::RadiationKernels;
use timesim::nalgebra::Matrix2;
use timesim::sweep::{merge, SweepError, SweepPoint};

/// Columns of a sweep table, exactly: heave ± peaks over ζa [m/m], pitch ± peaks over kζa [–]
/// (peaks as positive magnitudes), beside the linear strip-theory RAOs; then the mean heave over
/// ζa and mean pitch over kζa (signed) and the run's keel-emergence and deck-immersion event
/// counts (non-zero: the restoring was clipped, docs/cli.md "Validity").
pub const SWEEP_COLUMNS: [&str; 11] = [
    "lambda_over_l",
    "heave_pos",
    "heave_neg",
    "pitch_pos",
    "pitch_neg",
    "heave_rao",
    "pitch_rao",
    "heave_mean",
    "pitch_mean",
    "emergence_events",
    "deck_immersion_events",
];

/// Index in [`SWEEP_COLUMNS`] of the first event-count column (integer-valued from here on).
const FIRST_COUNT_COLUMN: usize = 9;

/// Columns of `shipsim kernels`: time \[s\], velocity kernels K^v, then displacement kernels K^d.
pub const KERNEL_COLUMNS: [&str; 9] = [
    "t", "K33", "K35", "K53", "K55", "Kd33", "Kd35", "Kd53", "Kd55",
];

/// A malformed sweep CSV file, or shards that do not merge.
#[derive(Debug, Error)]
pub enum CsvError {
    /// A line of a file is malformed.
    #[error("{file}:{line}: {reason}")]
    Malformed {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong (names the field and value).
        reason: String,
    },
    /// The shards overlap.
    #[error(transparent)]
    Merge(#[from] SweepError),
}

/// A sweep point's values in [`SWEEP_COLUMNS`] order.
pub fn sweep_values(p: &SweepPoint) -> [f64; 11] {
    [
        p.lambda_over_l,
        p.heave_pos,
        p.heave_neg,
        p.pitch_pos,
        p.pitch_neg,
        p.heave_rao,
        p.pitch_rao,
        p.heave_mean,
        p.pitch_mean,
        p.emergence_events as f64,
        p.deck_immersion_events as f64,
    ]
}

/// CSV text of `points` (header + rows, newline-terminated).
pub fn sweep_csv(points: &[SweepPoint]) -> String {
    let mut s = String::with_capacity(64 * (points.len() + 1));
    s.push_str(&SWEEP_COLUMNS.join(","));
    s.push('\n');
    for p in points {
        let row: Vec<String> = sweep_values(p).iter().map(f64::to_string).collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}

/// Parse a sweep CSV (`file` names it in errors).
pub fn parse_sweep_csv(text: &str, file: &str) -> Result<Vec<SweepPoint>, CsvError> {
    let malformed = |line: usize, reason: String| CsvError::Malformed {
        file: file.into(),
        line,
        reason,
    };
    let expected = SWEEP_COLUMNS.join(",");
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, l)| l.trim()).unwrap_or("");
    if header != expected {
        return Err(malformed(
            1,
            format!("header `{header}` is not `{expected}`"),
        ));
    }
    let mut out = Vec::new();
    for (i, line) in lines {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != SWEEP_COLUMNS.len() {
            return Err(malformed(
                i + 1,
                format!("{} fields, expected {}", fields.len(), SWEEP_COLUMNS.len()),
            ));
        }
        let mut v = [0.0; 11];
        for (k, f) in fields.iter().enumerate() {
            v[k] = f.trim().parse::<f64>().map_err(|_| {
                malformed(
                    i + 1,
                    format!("field `{}` = `{f}` is not a number", SWEEP_COLUMNS[k]),
                )
            })?;
            if k >= FIRST_COUNT_COLUMN && !(v[k] >= 0.0 && v[k].fract() == 0.0 && v[k] < 1e15) {
                return Err(malformed(
                    i + 1,
                    format!("field `{}` = `{f}` is not a count", SWEEP_COLUMNS[k]),
                ));
            }
        }
        out.push(SweepPoint {
            lambda_over_l: v[0],
            heave_pos: v[1],
            heave_neg: v[2],
            pitch_pos: v[3],
            pitch_neg: v[4],
            heave_rao: v[5],
            pitch_rao: v[6],
            heave_mean: v[7],
            pitch_mean: v[8],
            emergence_events: v[9] as usize,
            deck_immersion_events: v[10] as usize,
        });
    }
    Ok(out)
}

/// Merge shard CSV texts (`(file name, text)`) into the CSV of one unsharded run.
pub fn merge_sweep_csv(files: &[(String, String)]) -> Result<String, CsvError> {
    let mut parts = Vec::with_capacity(files.len());
    for (name, text) in files {
        parts.push((name.clone(), parse_sweep_csv(text, name)?));
    }
    Ok(sweep_csv(&merge(&parts)?))
}

/// Row j of the kernel table in [`KERNEL_COLUMNS`] order (None if j is out of range).
pub fn kernel_row(k: &RadiationKernels, j: usize) -> Option<[f64; 9]> {
    let v = entries(k.velocity().get(j)?);
    let d = entries(k.displacement().get(j)?);
    Some([
        j as f64 * k.dt,
        v[0],
        v[1],
        v[2],
        v[3],
        d[0],
        d[1],
        d[2],
        d[3],
    ])
}

/// The entries of a 2×2 (heave, pitch) matrix in the tables' column order: 33, 35, 53, 55.
pub fn entries(m: &Matrix2<f64>) -> [f64; 4] {
    [m[(0, 0)], m[(0, 1)], m[(1, 0)], m[(1, 1)]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use timesim::sweep::{shard_indices, Shard};

    #[test]
    fn sweep_csv_round_trip_and_merge() {
        // Values chosen to need all 17 significant digits (l/3, 1/l, √l) and extreme exponents:
        // the shortest round-trip form must come back bit for bit.
        let pts: Vec<SweepPoint> = (0..5)
            .map(|i| {
                let l = 0.5 + 0.1 * i as f64;
                SweepPoint {
                    lambda_over_l: l,
                    heave_pos: l / 3.0,
                    heave_neg: 1.0 / l,
                    pitch_pos: l.sqrt(),
                    pitch_neg: 0.1,
                    heave_rao: 1e-17,
                    pitch_rao: 12345.678,
                    heave_mean: -l / 7.0,
                    pitch_mean: 1e-300,
                    emergence_events: i,
                    deck_immersion_events: 31 * i,
                }
            })
            .collect();
        let csv = sweep_csv(&pts);
        assert!(csv.starts_with(
            "lambda_over_l,heave_pos,heave_neg,pitch_pos,pitch_neg,heave_rao,pitch_rao,\
             heave_mean,pitch_mean,emergence_events,deck_immersion_events\n"
        ));
        assert_eq!(parse_sweep_csv(&csv, "a").unwrap(), pts);
        let shards: Vec<(String, String)> = (0..2)
            .map(|k| {
                let s = Shard { index: k, count: 2 };
                let sel: Vec<SweepPoint> =
                    shard_indices(5, Some(s)).iter().map(|&i| pts[i]).collect();
                (format!("s{k}"), sweep_csv(&sel))
            })
            .collect();
        assert_eq!(merge_sweep_csv(&shards).unwrap(), csv);
        let dup = vec![shards[0].clone(), shards[0].clone()];
        assert!(matches!(
            merge_sweep_csv(&dup),
            Err(CsvError::Merge(SweepError::Duplicate { .. }))
        ));
        let e = parse_sweep_csv("x,y\n", "f").unwrap_err();
        println!("{e}");
        assert!(e.to_string().starts_with("f:1: header `x,y`"));
        for (row, expected) in [
            (
                "1,2,x,4,5,6,7,8,9,10,11",
                "g:2: field `heave_neg` = `x` is not a number",
            ),
            (
                "1,2,3,4,5,6,7,8,9,1.5,0",
                "g:2: field `emergence_events` = `1.5` is not a count",
            ),
        ] {
            let text = format!("{}\n{row}\n", SWEEP_COLUMNS.join(","));
            assert_eq!(
                parse_sweep_csv(&text, "g").unwrap_err().to_string(),
                expected
            );
        }
    }

    #[test]
    fn kernel_rows_follow_the_columns() {
        // Rows built by hand: K^v_j = j·[[1, 2], [3, 4]], K^d_j = −K^v_j.
        let kv: Vec<Matrix2<f64>> = (0..4)
            .map(|j| Matrix2::new(1.0, 2.0, 3.0, 4.0) * j as f64)
            .collect();
        let k = RadiationKernels::new(
            0.25,
            0.0,
            Matrix2::zeros(),
            Matrix2::zeros(),
            Matrix2::zeros(),
            kv.clone(),
            kv.iter().map(|m| -m).collect(),
        )
        .unwrap();
        assert_eq!(
            kernel_row(&k, 3).unwrap(),
            [0.75, 3.0, 6.0, 9.0, 12.0, -3.0, -6.0, -9.0, -12.0]
        );
        assert!(kernel_row(&k, 4).is_none());
        assert_eq!(KERNEL_COLUMNS.len(), 9);
    }
}
