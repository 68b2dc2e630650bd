//! Section offsets CSV files (`y,z` per line).

use std::path::Path;

use super::HullError;

/// Read a section offsets CSV: header `y,z`, then one `y,z` pair per line (half-breadth \[m\] and
/// height \[m\] with the waterline at z = 0, z up), ordered along the contour from the keel on the
/// centreline (y = 0) to the waterline (z may rise and fall on the way). Blank lines and lines starting with `#` are skipped. Points above z = 0 are
/// returned as given (the consumer clips them).
///
/// Errors name the file, the 1-based line number, the field and the value: unreadable file, bad
/// header, wrong number of columns, unparsable or non-finite numbers, negative y, first point off
/// the centreline, a repeated point, fewer than two points. z need not increase monotonically.
pub fn read_offsets_csv(path: &Path) -> Result<Vec<[f64; 2]>, HullError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| HullError::Io {
        file: file.clone(),
        source,
    })?;
    parse_offsets_csv(&text, &file)
}

/// Parse offsets CSV text (see [`read_offsets_csv`]); `file` names the source in errors.
pub fn parse_offsets_csv(text: &str, file: &str) -> Result<Vec<[f64; 2]>, HullError> {
    let err = |line: usize, field: &str, value: &str, reason: &str| HullError::Csv {
        file: file.to_string(),
        line,
        field: field.to_string(),
        value: value.to_string(),
        reason: reason.to_string(),
    };
    let mut header_seen = false;
    let mut points: Vec<[f64; 2]> = Vec::new();
    let mut last_line = 0;
    for (i, raw_line) in text.lines().enumerate() {
        let line_no = i + 1;
        last_line = line_no;
        let line = raw_line.trim().trim_start_matches('\u{feff}');
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = line.split(',').map(str::trim).collect();
        if !header_seen {
            if cols != ["y", "z"] {
                return Err(err(line_no, "header", line, "expected the header `y,z`"));
            }
            header_seen = true;
            continue;
        }
        if cols.len() != 2 {
            return Err(err(
                line_no,
                "row",
                line,
                &format!("expected 2 columns `y,z`, found {}", cols.len()),
            ));
        }
        let mut v = [0.0; 2];
        for (k, name) in ["y", "z"].into_iter().enumerate() {
            let val: f64 = cols[k]
                .parse()
                .map_err(|_| err(line_no, name, cols[k], "not a number"))?;
            if !val.is_finite() {
                return Err(err(line_no, name, cols[k], "not a finite number"));
            }
            v[k] = val;
        }
        if v[0] < 0.0 {
            return Err(err(line_no, "y", cols[0], "half-breadth must be >= 0"));
        }
        if points.is_empty() && v[0] != 0.0 {
            return Err(err(
                line_no,
                "y",
                cols[0],
                "the first point (keel) must lie on the centreline y = 0",
            ));
        }
        // z may go down as well as up along the contour (a twin-skeg or tunnel stern, a Lewis
        // form with its lowest point off the centreline): Frank's method needs a contour, not a
        // monotone one. Whether the contour is simple (not self-intersecting) is the consumer's
        // check, on the part below the waterline.
        if let Some(prev) = points.last() {
            if v == *prev {
                return Err(err(line_no, "row", line, "repeats the previous point"));
            }
        }
        points.push(v);
    }
    if !header_seen {
        return Err(err(last_line.max(1), "header", "", "missing header `y,z`"));
    }
    if points.len() < 2 {
        return Err(err(
            last_line.max(1),
            "row",
            &points.len().to_string(),
            "at least 2 points needed",
        ));
    }
    Ok(points)
}
