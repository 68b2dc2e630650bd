//! The exact cosine/sine transforms of a piecewise-linear interpolant (Filon-type quadrature, see
//! the [`super`] module docs).

use std::f64::consts::PI;

use rayon::prelude::*;

/// One segment of the piecewise-linear interpolant: centre, half width, and for each of the four
/// transformed functions (B0, B1, B2 for cosine; B0/ω for sine) its mean value and slope·half-width.
#[derive(Clone, Copy)]
pub(super) struct Segment {
    pub(super) mid: f64,
    pub(super) half: f64,
    pub(super) mean: [f64; 4],
    pub(super) slope_half: [f64; 4],
}

/// sin(x)/x, accurate near 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 0.1 {
        let x2 = x * x;
        1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)))
    } else {
        x.sin() / x
    }
}

/// Spherical Bessel j₁(x) = (sin x − x cos x)/x², accurate near 0.
fn bessel_j1(x: f64) -> f64 {
    if x.abs() < 0.1 {
        let x2 = x * x;
        x / 3.0 * (1.0 - x2 / 10.0 * (1.0 - x2 / 28.0 * (1.0 - x2 / 54.0)))
    } else {
        let (s, c) = x.sin_cos();
        (s / x - c) / x
    }
}

/// `[K0, K1, K2, Λ](t_j)`, t_j = j·dt: exact transforms of the piecewise-linear interpolants,
/// times 2/π. Segments are processed in parallel chunks; along t the phases `e^{iω̄t_j}` and
/// `e^{iht_j}` advance by complex rotation, recomputed exactly every 64 samples (drift ≤ 64 ulp).
pub(super) fn transforms(segments: &[Segment], dt: f64, samples: usize) -> Vec<[f64; 4]> {
    const RESYNC: usize = 64;
    let zero = || vec![[0.0f64; 4]; samples];
    let mut out = segments
        .par_chunks(32)
        .fold(zero, |mut acc, chunk| {
            for s in chunk {
                let w = 2.0 * s.half;
                let (rot_ms, rot_mc) = (s.mid * dt).sin_cos();
                let (rot_hs, rot_hc) = (s.half * dt).sin_cos();
                let (mut sin_m, mut cos_m, mut sin_h, mut cos_h) = (0.0, 1.0, 0.0, 1.0);
                for (j, a) in acc.iter_mut().enumerate() {
                    let t = j as f64 * dt;
                    if j % RESYNC == 0 && j > 0 {
                        (sin_m, cos_m) = (s.mid * t).sin_cos();
                        (sin_h, cos_h) = (s.half * t).sin_cos();
                    }
                    let x = s.half * t;
                    let (sc, j1) = if x.abs() < 0.1 {
                        (sinc(x), bessel_j1(x))
                    } else {
                        let sc = sin_h / x;
                        (sc, (sc - cos_h) / x)
                    };
                    let (cs, sj) = (w * cos_m * sc, w * sin_m * j1);
                    a[0] += s.mean[0] * cs - s.slope_half[0] * sj;
                    a[1] += s.mean[1] * cs - s.slope_half[1] * sj;
                    a[2] += s.mean[2] * cs - s.slope_half[2] * sj;
                    a[3] += w * (s.mean[3] * sin_m * sc + s.slope_half[3] * cos_m * j1);
                    (sin_m, cos_m) = (
                        sin_m * rot_mc + cos_m * rot_ms,
                        cos_m * rot_mc - sin_m * rot_ms,
                    );
                    (sin_h, cos_h) = (
                        sin_h * rot_hc + cos_h * rot_hs,
                        cos_h * rot_hc - sin_h * rot_hs,
                    );
                }
            }
            acc
        })
        .reduce(zero, |mut a, b| {
            for (x, y) in a.iter_mut().zip(&b) {
                for k in 0..4 {
                    x[k] += y[k];
                }
            }
            a
        });
    for a in out.iter_mut() {
        *a = a.map(|v| v * (2.0 / PI));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        // Both branches at x = 0.1 ± ε must agree to round-off of the closed form (~1e-15/x²).
        for x in [0.0999999, 0.1, 0.1000001] {
            let (s, c) = f64::sin_cos(x);
            let sc = s / x;
            let j1 = (s / x - c) / x;
            assert!((sinc(x) - sc).abs() < 1e-14, "sinc {x}");
            assert!((bessel_j1(x) - j1).abs() < 1e-13, "j1 {x}");
        }
    }

    #[test]
    fn segment_transform_matches_fine_quadrature() {
        // One linear segment f = 2 + 3(ω − 1) on [0.5, 1.5]: exact Filon formula against composite
        // Simpson with 20,000 panels (error ~1e-13 for these t) — an independent check.
        let seg = Segment {
            mid: 1.0,
            half: 0.5,
            mean: [2.0, 0.0, 0.0, 2.0],
            slope_half: [1.5, 0.0, 0.0, 1.5],
        };
        let dt = 0.37;
        let out = transforms(&[seg], dt, 200);
        for (j, o) in out.iter().enumerate() {
            let t = j as f64 * dt;
            let n = 20_000;
            let h = 1.0 / n as f64;
            let (mut c, mut s) = (0.0, 0.0);
            for i in 0..=n {
                let w = 0.5 + i as f64 * h;
                let f = 2.0 + 3.0 * (w - 1.0);
                let wt = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                c += wt * f * (w * t).cos();
                s += wt * f * (w * t).sin();
            }
            let (c, s) = (c * h / 3.0 * 2.0 / PI, s * h / 3.0 * 2.0 / PI);
            assert!((o[0] - c).abs() < 1e-10, "cos t = {t}: {} vs {c}", o[0]);
            assert!((o[3] - s).abs() < 1e-10, "sin t = {t}: {} vs {s}", o[3]);
        }
    }
}
