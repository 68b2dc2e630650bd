//! Preparation of the frequency data for the transforms: validation, passivity, irregular-frequency
//! spike rejection and the high-frequency tail regression (see the [`super`] module docs).

use hydro_coeffs::strip::RadiationMoments;

use super::KernelError;

/// `Ok` for a finite `value`, else [`KernelError::NonFinite`] naming `field` and `index`.
fn finite(field: &'static str, index: usize, value: f64) -> Result<(), KernelError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(KernelError::NonFinite {
            field,
            index,
            value,
        })
    }
}

/// Validate moments; returns the nodes (ω = 0 prepended) and node values of B0, B1, B2.
pub(super) fn checked_nodes(
    m: &RadiationMoments,
) -> Result<(Vec<f64>, [Vec<f64>; 3]), KernelError> {
    let n = m.omega.len();
    if n < 4 {
        return Err(KernelError::BadGrid {
            index: n,
            value: m.omega.last().copied().unwrap_or(f64::NAN),
            reason: "at least 4 frequencies are needed",
        });
    }
    if m.damping.len() != n {
        return Err(KernelError::LengthMismatch {
            field: "damping",
            len: m.damping.len(),
            expected: n,
        });
    }
    if m.added_mass.len() != n {
        return Err(KernelError::LengthMismatch {
            field: "added_mass",
            len: m.added_mass.len(),
            expected: n,
        });
    }
    let mut prev = 0.0;
    for (i, &w) in m.omega.iter().enumerate() {
        finite("omega", i, w)?;
        if w <= prev {
            return Err(KernelError::BadGrid {
                index: i,
                value: w,
                reason: if i == 0 {
                    "frequencies must be positive"
                } else {
                    "frequencies must be strictly ascending"
                },
            });
        }
        prev = w;
    }
    const B_FIELDS: [&str; 3] = ["damping[B^(0)]", "damping[B^(1)]", "damping[B^(2)]"];
    const A_FIELDS: [&str; 3] = [
        "added_mass[A^(0)]",
        "added_mass[A^(1)]",
        "added_mass[A^(2)]",
    ];
    for (i, (b, a)) in m.damping.iter().zip(&m.added_mass).enumerate() {
        for k in 0..3 {
            finite(B_FIELDS[k], i, b[k])?;
            finite(A_FIELDS[k], i, a[k])?;
        }
    }
    for (k, &a) in m.added_mass_inf.iter().enumerate() {
        finite("added_mass_inf", k, a)?;
    }
    let mut nodes = Vec::with_capacity(n + 1);
    nodes.push(0.0);
    nodes.extend_from_slice(&m.omega);
    let column = |k: usize| {
        let mut v = Vec::with_capacity(n + 1);
        v.push(0.0);
        v.extend(m.damping.iter().map(|b| b[k]));
        v
    };
    Ok((nodes, [column(0), column(1), column(2)]))
}

/// Passivity of the even moments (nodes include ω = 0 at index 0). A relative tolerance of 1e-6
/// of the peak admits round-off of the sectional solver at high frequency, where B is many orders
/// below its peak.
pub(super) fn check_passivity(nodes: &[f64], values: &[Vec<f64>; 3]) -> Result<(), KernelError> {
    for k in [0usize, 2] {
        let peak = values[k].iter().map(|b| b.abs()).fold(0.0, f64::max);
        for (i, &b) in values[k].iter().enumerate() {
            if b < -1e-6 * peak {
                return Err(KernelError::NegativeDamping {
                    moment: k,
                    omega: nodes[i],
                    value: b,
                });
            }
        }
    }
    Ok(())
}

/// Theil–Sen line through `(x, y)` evaluated at `x0`: median pairwise slope, median intercept.
fn theil_sen_at(x: &[f64], y: &[f64], x0: f64, scratch: &mut Vec<f64>) -> f64 {
    let median = |v: &mut Vec<f64>| {
        v.sort_by(|a, b| a.total_cmp(b));
        let n = v.len();
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    };
    scratch.clear();
    for a in 0..x.len() {
        for b in a + 1..x.len() {
            scratch.push((y[b] - y[a]) / (x[b] - x[a]));
        }
    }
    let slope = median(scratch);
    scratch.clear();
    scratch.extend(x.iter().zip(y).map(|(xi, yi)| yi - slope * (xi - x0)));
    median(scratch)
}

/// Irregular-frequency spike rejection (see the module documentation). `values[k][0]` is the
/// ω = 0 node and is never flagged. Returns the flagged node indices (ascending); their values
/// are replaced in place.
pub(super) fn reject_spikes(
    nodes: &[f64],
    values: &mut [Vec<f64>; 3],
    threshold: f64,
) -> Vec<usize> {
    const HALF: usize = 6;
    let n = nodes.len();
    let mut flagged = vec![false; n];
    let mut scratch = Vec::with_capacity(2 * HALF * HALF * 2);
    let (mut wx, mut wy, mut wa) = (Vec::new(), Vec::new(), Vec::new());
    // Prediction of node i of moment k from up to 2·HALF unflagged data neighbours.
    let mut predict = |i: usize, k: usize, flagged: &[bool], values: &[Vec<f64>; 3]| {
        wx.clear();
        wy.clear();
        wa.clear();
        let (mut lo, mut hi) = (i, i);
        while wx.len() < 2 * HALF && (lo > 0 || hi + 1 < n) {
            // Alternate sides so the window stays centred where possible.
            for side in [0, 1] {
                let j = if side == 0 {
                    if lo > 0 {
                        lo -= 1;
                        lo
                    } else {
                        continue;
                    }
                } else if hi + 1 < n {
                    hi += 1;
                    hi
                } else {
                    continue;
                };
                if !flagged[j] && wx.len() < 2 * HALF {
                    wx.push(nodes[j]);
                    wy.push(values[k][j]);
                    wa.push(values[k][j].abs());
                }
            }
            if hi - lo > 6 * HALF {
                break;
            }
        }
        if wx.len() < 4 {
            return None;
        }
        let p = theil_sen_at(&wx, &wy, nodes[i], &mut scratch);
        let level = wa.iter().fold(p.abs(), |m, &v| m.max(v));
        Some((p, level))
    };
    let max_passes = n / 4;
    for _ in 0..max_passes {
        let mut worst: Option<(usize, f64)> = None;
        for i in 1..n {
            if flagged[i] {
                continue;
            }
            // Detection on the even (positive) moments only: the odd B^(1) can be near zero and
            // change sign, which makes its relative deviation meaningless; an irregular frequency
            // of any station spikes B^(0) and B^(2) alike.
            for k in [0usize, 2] {
                if let Some((p, level)) = predict(i, k, &flagged, values) {
                    if level <= 0.0 {
                        continue;
                    }
                    let rel = (values[k][i] - p).abs() / level;
                    if rel > threshold && worst.is_none_or(|(_, w)| rel > w) {
                        worst = Some((i, rel));
                    }
                }
            }
        }
        match worst {
            Some((i, _)) => flagged[i] = true,
            None => break,
        }
    }
    // Irregular-frequency spikes are narrow: a run of more than MAX_RUN flagged neighbours is a
    // feature of the data (or a wide defect that must be reported, not hidden), so unflag it.
    const MAX_RUN: usize = 6;
    let mut i = 1;
    while i < n {
        if flagged[i] {
            let start = i;
            while i < n && flagged[i] {
                i += 1;
            }
            if i - start > MAX_RUN {
                flagged[start..i].iter_mut().for_each(|f| *f = false);
            }
        } else {
            i += 1;
        }
    }
    let out: Vec<usize> = (1..n).filter(|&i| flagged[i]).collect();
    for &i in &out {
        for k in 0..3 {
            if let Some((p, _)) = predict(i, k, &flagged, values) {
                values[k][i] = p;
            }
        }
    }
    out
}

/// Log–log regression of |B| on ω over the fit window; `None` if the window changes sign or has zeros.
pub(super) fn fit_exponent(omega: &[f64], values: &[f64]) -> Option<f64> {
    let sign = values[0].signum();
    if values.iter().any(|v| *v == 0.0 || v.signum() != sign) {
        return None;
    }
    let npts = omega.len() as f64;
    let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
    for (w, v) in omega.iter().zip(values) {
        let x = w.ln();
        let y = v.abs().ln();
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    let denom = npts * sxx - sx * sx;
    if denom <= 0.0 {
        return None;
    }
    Some(-(npts * sxy - sx * sy) / denom)
}
