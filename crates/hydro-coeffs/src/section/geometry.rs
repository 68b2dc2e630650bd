//! Input validation and re-panelling of a half contour (keel → waterline).

use super::SectionError;

/// Turning angle above which an input vertex is kept as a corner (chine) node [rad] (25°).
const CORNER_ANGLE: f64 = 0.436;

/// A validated, cleaned half contour.
#[derive(Debug, Clone)]
pub(crate) struct CleanContour {
    /// Points keel (y = 0) → waterline (z = 0), consecutive duplicates removed.
    pub points: Vec<[f64; 2]>,
}

/// Outcome of validation: a usable contour or a section without hydrodynamic effect.
pub(crate) enum Validated {
    /// Zero draft, zero beam or empty: all coefficients are zero.
    Degenerate {
        /// Waterline half-breadth (may be > 0 for a zero-draft section) [m].
        half_beam: f64,
    },
    /// A proper wetted contour.
    Contour(CleanContour),
}

/// Validate and clean the input contour (see `SectionSolver::new` for the rules).
pub(crate) fn validate(contour: &[[f64; 2]]) -> Result<Validated, SectionError> {
    if contour.is_empty() {
        return Ok(Validated::Degenerate { half_beam: 0.0 });
    }
    for (i, p) in contour.iter().enumerate() {
        for (c, name) in [(p[0], "y"), (p[1], "z")] {
            if !c.is_finite() {
                return Err(SectionError::NonFinite {
                    index: i,
                    field: name,
                    value: c,
                });
            }
        }
    }
    let scale = contour
        .iter()
        .map(|p| p[0].abs().max(p[1].abs()))
        .fold(0.0f64, f64::max);
    if scale == 0.0 {
        return Ok(Validated::Degenerate { half_beam: 0.0 });
    }
    let tol = 1e-9 * scale;
    let mut pts: Vec<[f64; 2]> = Vec::with_capacity(contour.len() + 2);
    for (i, p) in contour.iter().enumerate() {
        let mut y = p[0];
        if y < 0.0 {
            if y < -tol {
                return Err(SectionError::NegativeHalfBreadth { index: i, value: y });
            }
            y = 0.0;
        }
        let z = if p[1].abs() <= tol { 0.0 } else { p[1] };
        pts.push([y, z]);
    }
    // Clip at the first arrival at (or crossing of) the waterline after the deepest start.
    let mut clipped: Vec<[f64; 2]> = Vec::with_capacity(pts.len());
    let mut reached = false;
    for (i, p) in pts.iter().enumerate() {
        if p[1] >= 0.0 {
            if i == 0 {
                // The contour starts on or above the waterline: a dry keel point. Skip leading
                // dry points.
                continue;
            }
            if clipped.is_empty() {
                continue;
            }
            let q = *clipped.last().unwrap();
            if p[1] == 0.0 {
                clipped.push(*p);
            } else {
                let t = -q[1] / (p[1] - q[1]);
                clipped.push([q[0] + t * (p[0] - q[0]), 0.0]);
            }
            reached = true;
            break;
        }
        clipped.push(*p);
    }
    if clipped.is_empty() || clipped.iter().all(|p| p[1] >= 0.0) {
        // Dry or zero draft.
        let hb = pts
            .iter()
            .filter(|p| p[1] <= 0.0)
            .map(|p| p[0])
            .fold(0.0, f64::max);
        return Ok(Validated::Degenerate { half_beam: hb });
    }
    if !reached {
        let last = *clipped.last().unwrap();
        return Err(SectionError::OpenContour {
            last_y: last[0],
            last_z: last[1],
        });
    }
    // Leading points on the centreline: keep only the last of them (a zero-thickness fin along
    // y = 0 carries no source distribution of its own in a symmetric heave problem).
    let mut start = 0;
    while start + 1 < clipped.len() && clipped[start + 1][0] <= tol {
        start += 1;
    }
    let mut clean: Vec<[f64; 2]> = Vec::with_capacity(clipped.len() + 1);
    if clipped[start][0] > tol {
        // Tolerant: the contour does not start on the centreline; close it horizontally.
        clean.push([0.0, clipped[start][1]]);
    }
    for p in &clipped[start..] {
        if let Some(q) = clean.last() {
            if (p[0] - q[0]).hypot(p[1] - q[1]) <= tol {
                continue;
            }
        }
        clean.push(*p);
    }
    clean[0][0] = 0.0;
    let half_beam = clean.last().unwrap()[0];
    let draft = -clean.iter().map(|p| p[1]).fold(0.0, f64::min);
    if clean.len() < 2 || half_beam <= tol || draft <= tol {
        return Ok(Validated::Degenerate { half_beam });
    }
    Ok(Validated::Contour(CleanContour { points: clean }))
}

/// Samples between fresh `exp` evaluations in [`add_gaussian`]: the ratio's rounding adds up in
/// the ratio and again in the product, so the error grows like (samples since restart)²·ulp; 32
/// keeps every sample within ~4e-14 of the Gaussian's peak (measured 3.5e-14).
const GAUSSIAN_ANCHOR: usize = 32;

/// `acc[j] += weight · exp(−(j·ds − centre)²/two_s2)` for every sample `j`, by the exact
/// recurrence `g_{j+1} = g_j ρ_j`, `ρ_{j+1} = ρ_j e^{−2ds²/two_s2}` (the ratio of successive
/// Gaussians), restarted from `exp` every [`GAUSSIAN_ANCHOR`] samples: two multiplications per
/// sample instead of an `exp` (tested against the direct form).
fn add_gaussian(acc: &mut [f64], ds: f64, centre: f64, two_s2: f64, weight: f64) {
    let step = (-2.0 * ds * ds / two_s2).exp();
    for (block, chunk) in acc.chunks_mut(GAUSSIAN_ANCHOR).enumerate() {
        let d = (block * GAUSSIAN_ANCHOR) as f64 * ds - centre;
        let mut g = (-(d * d) / two_s2).exp();
        let mut ratio = (-(2.0 * d * ds + ds * ds) / two_s2).exp();
        for a in chunk {
            *a += weight * g;
            g *= ratio;
            ratio *= step;
        }
    }
}

/// Re-panel: `n` (even) panels along the cleaned contour, nodes keel → waterline.
///
/// Corners (turning angle > 25°) are kept as nodes; each corner-delimited piece receives an even
/// number of panels so that the half-resolution mesh used by Richardson extrapolation (every other
/// node) keeps the corners too. Inside a piece the node density follows
/// `w(s) = 1 + min(1.5, curvature·girth/π + waterline bump + corner bump)`, which clusters nodes
/// towards the bilge, chines and the waterline while keeping neighbouring panel lengths within a
/// factor 2.5.
pub(crate) fn repanel(c: &CleanContour, n: usize) -> Vec<f64> {
    let p = &c.points;
    let m = p.len();
    // Arc length at the input vertices.
    let mut s = vec![0.0; m];
    for k in 1..m {
        s[k] = s[k - 1] + (p[k][0] - p[k - 1][0]).hypot(p[k][1] - p[k - 1][1]);
    }
    let girth = s[m - 1];
    // Turning angles at interior vertices.
    let mut turn = vec![0.0; m];
    for k in 1..m - 1 {
        let a = (p[k][1] - p[k - 1][1]).atan2(p[k][0] - p[k - 1][0]);
        let b = (p[k + 1][1] - p[k][1]).atan2(p[k + 1][0] - p[k][0]);
        let mut d = b - a;
        while d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        while d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        turn[k] = d.abs();
    }
    // Corner candidates, largest first; limit to what `n` can host (2 panels per piece).
    let mut corners: Vec<usize> = (1..m - 1).filter(|&k| turn[k] > CORNER_ANGLE).collect();
    corners.sort_by(|&a, &b| turn[b].partial_cmp(&turn[a]).unwrap());
    corners.truncate((n / 2).saturating_sub(1));
    corners.sort_unstable();
    // Density function on a fine sample grid.
    let sigma = 0.06 * girth;
    let ns = 4000;
    let ds = girth / ns as f64;
    // The Gaussian sums of the density on the sample grid x_j = j·ds, vertex by vertex
    // ([`add_gaussian`]: a product recurrence instead of one `exp` per sample and vertex).
    let two_s2 = 2.0 * sigma * sigma;
    let norm = sigma * (2.0 * std::f64::consts::PI).sqrt();
    let mut curv = vec![0.0; ns + 1];
    let mut bump = vec![0.0; ns + 1];
    for k in 1..m - 1 {
        if turn[k] > CORNER_ANGLE {
            add_gaussian(&mut bump, ds, s[k], two_s2, 1.5);
        } else {
            add_gaussian(&mut curv, ds, s[k], two_s2, turn[k] / norm);
        }
    }
    let density = |j: usize| -> f64 {
        let x = j as f64 * ds;
        let wl = (-(girth - x) / (0.12 * girth)).exp();
        1.0 + (curv[j] * girth / std::f64::consts::PI + wl + bump[j]).min(1.5)
    };
    let mut cum = vec![0.0; ns + 1];
    let mut prev = density(0);
    for k in 1..=ns {
        let cur = density(k);
        cum[k] = cum[k - 1] + 0.5 * (prev + cur) * ds;
        prev = cur;
    }
    let cum_at = |x: f64| -> f64 {
        let f = (x / ds).clamp(0.0, ns as f64);
        let k = (f as usize).min(ns - 1);
        let t = f - k as f64;
        cum[k] + t * (cum[k + 1] - cum[k])
    };
    let inv_cum = |w: f64| -> f64 {
        // binary search
        let mut lo = 0usize;
        let mut hi = ns;
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if cum[mid] <= w {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let dw = cum[hi] - cum[lo];
        let t = if dw > 0.0 { (w - cum[lo]) / dw } else { 0.0 };
        (lo as f64 + t) * ds
    };
    // Pieces between corners.
    let mut bounds = vec![0.0];
    for &k in &corners {
        bounds.push(s[k]);
    }
    bounds.push(girth);
    let npieces = bounds.len() - 1;
    let wts: Vec<f64> = (0..npieces)
        .map(|q| cum_at(bounds[q + 1]) - cum_at(bounds[q]))
        .collect();
    let wtot: f64 = wts.iter().sum();
    let half = n / 2;
    // Allocate pairs of panels: at least one pair per piece.
    let mut pairs: Vec<usize> = wts
        .iter()
        .map(|w| ((w / wtot) * half as f64).round().max(1.0) as usize)
        .collect();
    loop {
        let tot: usize = pairs.iter().sum();
        if tot == half {
            break;
        }
        // Adjust the piece whose share deviates most.
        let mut best = 0;
        let mut best_score = f64::NEG_INFINITY;
        for q in 0..npieces {
            let ideal = wts[q] / wtot * half as f64;
            let score = if tot > half {
                if pairs[q] <= 1 {
                    continue;
                }
                pairs[q] as f64 - ideal
            } else {
                ideal - pairs[q] as f64
            };
            if score > best_score {
                best_score = score;
                best = q;
            }
        }
        if tot > half {
            pairs[best] -= 1;
        } else {
            pairs[best] += 1;
        }
    }
    // Place nodes (as arc-length parameters; exact corner/end parameters).
    let mut nodes = Vec::with_capacity(n + 1);
    nodes.push(0.0);
    for q in 0..npieces {
        let w0 = cum_at(bounds[q]);
        let w1 = cum_at(bounds[q + 1]);
        let np = 2 * pairs[q];
        for k in 1..np {
            let w = w0 + (w1 - w0) * k as f64 / np as f64;
            nodes.push(inv_cum(w).clamp(bounds[q], bounds[q + 1]));
        }
        nodes.push(bounds[q + 1]);
    }
    nodes
}

impl CleanContour {
    /// Arc length at each input vertex.
    pub(crate) fn arc(&self) -> Vec<f64> {
        let p = &self.points;
        let mut s = vec![0.0; p.len()];
        for k in 1..p.len() {
            s[k] = s[k - 1] + (p[k][0] - p[k - 1][0]).hypot(p[k][1] - p[k - 1][1]);
        }
        s
    }

    /// The point at arc length `x` along the polyline (`arc` from [`CleanContour::arc`]); vertices
    /// are returned exactly.
    pub(crate) fn point_at(&self, arc: &[f64], x: f64) -> [f64; 2] {
        let p = &self.points;
        let m = p.len();
        let mut k = match arc.binary_search_by(|v| v.partial_cmp(&x).unwrap()) {
            Ok(k) => return p[k],
            Err(k) => k.saturating_sub(1),
        };
        if k >= m - 1 {
            k = m - 2;
        }
        let len = arc[k + 1] - arc[k];
        let t = if len > 0.0 {
            ((x - arc[k]) / len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        [
            p[k][0] + t * (p[k + 1][0] - p[k][0]),
            p[k][1] + t * (p[k + 1][1] - p[k][1]),
        ]
    }
}

/// Refine a node parameter list towards its END (`params.last()`): every panel is bisected
/// until its length is at most `min(hmax, max(h, beta·d))`, d = distance of the panel's far end from the
/// end point. Nested: the result contains every input node.
pub(crate) fn refine_towards_end(params: &[f64], h: f64, beta: f64, hmax: f64) -> Vec<f64> {
    let end = *params.last().unwrap();
    let mut out = Vec::with_capacity(params.len() * 2);
    out.push(params[0]);
    for w in params.windows(2) {
        let (a, b) = (w[0], w[1]);
        let d = (end - b).max(0.0);
        let target = h.max(beta * d).min(hmax);
        let mut parts = 1usize;
        while (b - a) / parts as f64 > target && parts < 1 << 12 {
            parts *= 2;
        }
        // Grade inside the split panel too: recursive halving towards b.
        if parts == 1 {
            out.push(b);
            continue;
        }
        let mut sub = vec![a, b];
        loop {
            let mut next = vec![sub[0]];
            let mut changed = false;
            for v in sub.windows(2) {
                let (x, y) = (v[0], v[1]);
                let t = h.max(beta * (end - y).max(0.0)).min(hmax);
                if y - x > t * (1.0 + 1e-12) {
                    next.push(0.5 * (x + y));
                    changed = true;
                }
                next.push(y);
            }
            sub = next;
            if !changed || sub.len() > 1 << 12 {
                break;
            }
        }
        out.extend_from_slice(&sub[1..]);
    }
    out
}

/// Bisect every panel (the fine mesh of a Richardson pair).
pub(crate) fn bisect(params: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(2 * params.len());
    out.push(params[0]);
    for w in params.windows(2) {
        out.push(0.5 * (w[0] + w[1]));
        out.push(w[1]);
    }
    out
}

/// Signed full-section area from the half contour (shoelace, closed along the waterline) [m²].
pub(crate) fn full_area(points: &[[f64; 2]]) -> f64 {
    // Half area = ∮ over the closed polygon keel → waterline → (0,0) → keel.
    let mut a = 0.0;
    let m = points.len();
    for k in 0..m {
        let p = points[k];
        let q = if k + 1 < m { points[k + 1] } else { [0.0, 0.0] };
        a += p[0] * q[1] - q[0] * p[1];
    }
    // close (0,0) → keel
    let q = points[0];
    a += 0.0 * q[1] - q[0] * 0.0;
    (a).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaussian_recurrence_matches_direct_exp() {
        // The re-panelling density's grid (4000 samples, σ = 0.06·girth) with centres at, before
        // and beyond the ends: the recurrence must stay within 1e-13 of the direct `exp` per
        // sample, relative to the Gaussian's peak. With 32 samples between restarts the error
        // grows to ~32²/2 ulp at worst (measured 3.5e-14); 1e-13 leaves ~3× for other contours,
        // and is far below what moves the meshes (node positions shift by the same relative
        // amount, the coefficients by ~1e-13).
        let (girth, ns) = (23.7, 4000);
        let ds = girth / ns as f64;
        let sigma = 0.06 * girth;
        let two_s2 = 2.0 * sigma * sigma;
        let mut worst = 0.0f64;
        for centre in [
            0.0,
            0.37 * girth,
            0.5 * girth,
            girth,
            1.3 * girth,
            -0.2 * girth,
        ] {
            let mut acc = vec![0.0; ns + 1];
            add_gaussian(&mut acc, ds, centre, two_s2, 2.5);
            for (j, a) in acc.iter().enumerate() {
                let d = j as f64 * ds - centre;
                let direct = 2.5 * (-(d * d) / two_s2).exp();
                worst = worst.max((a - direct).abs() / 2.5);
            }
        }
        println!("Gaussian recurrence vs exp: worst {worst:.1e} of the peak");
        assert!(worst < 1e-13, "{worst:e}");
    }
}
