//! Vector fitting of one scalar transfer function by a strictly proper rational model with real
//! coefficients and the exact constraint `K̂(0) = 0` (docs/theory.md §6.3, item 6): pole
//! relocation, residues by constrained least squares, automatic order.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64 as C64;

use super::StateSpaceError;

/// One block of a real modal realisation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Pole {
    /// A real pole p \[1/s\] (one state).
    Real(f64),
    /// A complex pair `re ± i·im` (im > 0) \[1/s\] (two states).
    Pair {
        /// Real part σ.
        re: f64,
        /// Imaginary part β > 0.
        im: f64,
    },
}

impl Pole {
    pub(super) fn states(&self) -> usize {
        match self {
            Pole::Real(_) => 1,
            Pole::Pair { .. } => 2,
        }
    }
    fn magnitude(&self) -> f64 {
        match *self {
            Pole::Real(p) => p.abs(),
            Pole::Pair { re, im } => re.hypot(im),
        }
    }
    fn real_part(&self) -> f64 {
        match *self {
            Pole::Real(p) => p,
            Pole::Pair { re, .. } => re,
        }
    }
}

/// Real basis functions of `poles` at `s`: `1/(s−p)` for a real pole; for a pair
/// `φ1 = 2(s−σ)/((s−σ)²+β²)`, `φ2 = −2β/((s−σ)²+β²)` (the realisation's `(sI − A)⁻¹b`).
fn basis(poles: &[Pole], s: C64, out: &mut Vec<C64>) {
    out.clear();
    for p in poles {
        match *p {
            Pole::Real(a) => out.push(1.0 / (s - a)),
            Pole::Pair { re, im } => {
                let d = (s - re) * (s - re) + im * im;
                out.push(2.0 * (s - re) / d);
                out.push(C64::new(-2.0 * im, 0.0) / d);
            }
        }
    }
}

/// A strictly proper rational model `K̂(s) = Σ_j c_j φ_j(s)` in real modal form, with the output
/// weights of `K̂(s)/s` as well (valid because `K̂(0) = 0`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RationalFit {
    /// Poles \[1/s\].
    pub poles: Vec<Pole>,
    /// Output weights of K̂ (one per state).
    pub kernel_weights: Vec<f64>,
    /// Output weights of K̂(s)/s (Λ̂ for m = 0).
    pub integral_weights: Vec<f64>,
    /// Order (number of states).
    pub order: usize,
    /// Relative RMS error over the fit band.
    pub error: f64,
    /// Largest |K̂_fit − K̂| over the band relative to max |K̂|.
    pub max_error: f64,
}

impl RationalFit {
    /// `K̂_fit(s)`.
    pub fn eval(&self, s: C64) -> C64 {
        self.combine(&self.kernel_weights, s)
    }

    /// `K̂_fit(s)/s` (the transform of ∫₀ᵗ K).
    pub fn eval_integral(&self, s: C64) -> C64 {
        self.combine(&self.integral_weights, s)
    }

    /// The pole basis at `s` weighted by `weights`.
    fn combine(&self, weights: &[f64], s: C64) -> C64 {
        let mut phi = Vec::with_capacity(self.order);
        basis(&self.poles, s, &mut phi);
        phi.iter().zip(weights).map(|(p, c)| p * c).sum()
    }

    /// Impulse response `K_fit(t)` at `t ≥ 0` \[s\] (sum of the modal exponentials).
    pub fn impulse(&self, t: f64) -> f64 {
        let mut k = 0.0;
        let mut j = 0;
        for p in &self.poles {
            match *p {
                Pole::Real(a) => {
                    k += self.kernel_weights[j] * (a * t).exp();
                    j += 1;
                }
                Pole::Pair { re, im } => {
                    // (sI − A)⁻¹b ↔ e^{At}b = 2e^{σt}[cos βt, −sin βt].
                    let e = 2.0 * (re * t).exp();
                    let (s, c) = (im * t).sin_cos();
                    k += e * (self.kernel_weights[j] * c - self.kernel_weights[j + 1] * s);
                    j += 2;
                }
            }
        }
        k
    }

    /// Largest real part of the poles \[1/s\] (< 0: stable).
    pub fn max_real_part(&self) -> f64 {
        self.poles
            .iter()
            .map(Pole::real_part)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Largest pole magnitude \[1/s\].
    pub fn max_pole_magnitude(&self) -> f64 {
        self.poles.iter().map(Pole::magnitude).fold(0.0, f64::max)
    }

    /// Output weights of `K̂(s)/s` from those of K̂: per pole `r/p` on the complex residue
    /// `r = c1 + i c2` of a pair (and `c/p` for a real pole).
    fn integral_from_kernel(poles: &[Pole], c: &[f64]) -> Vec<f64> {
        let mut out = Vec::with_capacity(c.len());
        let mut j = 0;
        for p in poles {
            match *p {
                Pole::Real(a) => {
                    out.push(c[j] / a);
                    j += 1;
                }
                Pole::Pair { re, im } => {
                    let r = C64::new(c[j], c[j + 1]) / C64::new(re, im);
                    out.push(r.re);
                    out.push(r.im);
                    j += 2;
                }
            }
        }
        out
    }
}

/// Weighted linear least squares `min ‖M x − b‖` with column scaling, by SVD.
/// Complex equation i of a least-squares system as two real rows: `m[2i, col] = Re v`,
/// `m[2i+1, col] = Im v`.
fn put_complex(m: &mut DMatrix<f64>, i: usize, col: usize, v: C64) {
    m[(2 * i, col)] = v.re;
    m[(2 * i + 1, col)] = v.im;
}

fn least_squares(m: DMatrix<f64>, b: DVector<f64>) -> Option<DVector<f64>> {
    let mut m = m;
    let scale: Vec<f64> = (0..m.ncols())
        .map(|j| {
            let n = m.column(j).norm();
            if n > 0.0 {
                1.0 / n
            } else {
                1.0
            }
        })
        .collect();
    for (j, s) in scale.iter().enumerate() {
        m.column_mut(j).scale_mut(*s);
    }
    let svd = m.svd(true, true);
    let x = svd.solve(&b, 1e-14).ok()?;
    let x = DVector::from_iterator(x.len(), x.iter().zip(&scale).map(|(v, s)| v * s));
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Starting poles of order `n` (even): n/2 lightly damped pairs spread over the band.
fn starting_poles(n: usize, omega_max: f64) -> Vec<Pole> {
    let pairs = n / 2;
    (0..pairs)
        .map(|k| {
            let im = omega_max * (k as f64 + 0.5) / pairs as f64;
            Pole::Pair {
                re: -im / 100.0,
                im,
            }
        })
        .collect()
}

/// One pole relocation: solve `Σ c_j φ_j − f Σ c̃_j φ_j ≈ f`, new poles = eig(A − b c̃ᵀ),
/// unstable ones reflected.
fn relocate(
    poles: &[Pole],
    s: &[C64],
    f: &[C64],
    moment: usize,
) -> Result<Vec<Pole>, StateSpaceError> {
    let n: usize = poles.iter().map(Pole::states).sum();
    let k = s.len();
    let mut m = DMatrix::<f64>::zeros(2 * k, 2 * n);
    let mut rhs = DVector::<f64>::zeros(2 * k);
    let mut phi = Vec::with_capacity(n);
    for (i, (&si, &fi)) in s.iter().zip(f).enumerate() {
        basis(poles, si, &mut phi);
        for (j, &p) in phi.iter().enumerate() {
            put_complex(&mut m, i, j, p);
            put_complex(&mut m, i, n + j, -fi * p);
        }
        (rhs[2 * i], rhs[2 * i + 1]) = (fi.re, fi.im);
    }
    let x = least_squares(m, rhs).ok_or(StateSpaceError::Numerical {
        moment,
        reason: "pole-relocation least squares",
    })?;
    let ct = x.rows(n, n);
    // A − b c̃ᵀ in the real modal form.
    let mut a = DMatrix::<f64>::zeros(n, n);
    let mut b = DVector::<f64>::zeros(n);
    let mut j = 0;
    for p in poles {
        match *p {
            Pole::Real(r) => {
                a[(j, j)] = r;
                b[j] = 1.0;
                j += 1;
            }
            Pole::Pair { re, im } => {
                a[(j, j)] = re;
                a[(j, j + 1)] = im;
                a[(j + 1, j)] = -im;
                a[(j + 1, j + 1)] = re;
                b[j] = 2.0;
                j += 2;
            }
        }
    }
    let h = a - &b * ct.transpose();
    let eig = h.complex_eigenvalues();
    if eig.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        return Err(StateSpaceError::Numerical {
            moment,
            reason: "pole-relocation eigenvalues",
        });
    }
    let mut out = Vec::with_capacity(n);
    for z in eig.iter() {
        // Reflect unstable (and marginal) poles into the left half-plane.
        let re = if z.re >= 0.0 {
            -z.re.max(1e-6 * z.norm()).max(1e-12)
        } else {
            z.re
        };
        if z.im == 0.0 {
            out.push(Pole::Real(re));
        } else if z.im > 0.0 {
            out.push(Pole::Pair { re, im: z.im });
        }
    }
    Ok(out)
}

/// Residues with fixed poles and the constraint `K̂(0) = 0`, then the errors.
fn residues(
    poles: Vec<Pole>,
    s: &[C64],
    f: &[C64],
    moment: usize,
) -> Result<RationalFit, StateSpaceError> {
    let n: usize = poles.iter().map(Pole::states).sum();
    let mut g = Vec::with_capacity(n);
    basis(&poles, C64::new(0.0, 0.0), &mut g);
    let g: Vec<f64> = g.iter().map(|z| z.re).collect();
    // Eliminate the coefficient with the largest |φ_j(0)|: c_p = −Σ_{j≠p} g_j c_j / g_p.
    let p = (0..n)
        .max_by(|&a, &b| g[a].abs().total_cmp(&g[b].abs()))
        .unwrap_or(0);
    let k = s.len();
    let mut m = DMatrix::<f64>::zeros(2 * k, n - 1);
    let mut rhs = DVector::<f64>::zeros(2 * k);
    let mut phi = Vec::with_capacity(n);
    for (i, (&si, &fi)) in s.iter().zip(f).enumerate() {
        basis(&poles, si, &mut phi);
        let mut col = 0;
        for j in 0..n {
            if j == p {
                continue;
            }
            let v = phi[j] - phi[p] * (g[j] / g[p]);
            put_complex(&mut m, i, col, v);
            col += 1;
        }
        (rhs[2 * i], rhs[2 * i + 1]) = (fi.re, fi.im);
    }
    let x = least_squares(m, rhs).ok_or(StateSpaceError::Numerical {
        moment,
        reason: "residue least squares",
    })?;
    let mut c = Vec::with_capacity(n);
    let mut col = 0;
    for j in 0..n {
        if j == p {
            c.push(0.0);
        } else {
            c.push(x[col]);
            col += 1;
        }
    }
    c[p] = -(0..n).filter(|&j| j != p).map(|j| g[j] * c[j]).sum::<f64>() / g[p];
    let integral_weights = RationalFit::integral_from_kernel(&poles, &c);
    let mut fit = RationalFit {
        poles,
        kernel_weights: c,
        integral_weights,
        order: n,
        error: 0.0,
        max_error: 0.0,
    };
    let (mut num, mut den, mut emax, mut fmax) = (0.0, 0.0, 0.0f64, 0.0f64);
    for (&si, &fi) in s.iter().zip(f) {
        let e = (fit.eval(si) - fi).norm();
        num += e * e;
        den += fi.norm_sqr();
        emax = emax.max(e);
        fmax = fmax.max(fi.norm());
    }
    fit.error = if den > 0.0 { (num / den).sqrt() } else { 0.0 };
    fit.max_error = if fmax > 0.0 { emax / fmax } else { 0.0 };
    Ok(fit)
}

/// Fit `data[k] ≈ K̂(i·omegas[k])` with a model of fixed even order `order` (vector fitting,
/// `iterations` relocations, then residues with `K̂(0) = 0`). `moment` only labels errors.
pub fn fit_order(
    omegas: &[f64],
    data: &[C64],
    order: usize,
    iterations: usize,
    moment: usize,
) -> Result<RationalFit, StateSpaceError> {
    let omega_max = omegas.iter().copied().fold(0.0, f64::max);
    let s: Vec<C64> = omegas.iter().map(|&w| C64::new(0.0, w)).collect();
    let mut poles = starting_poles(order.max(2), omega_max);
    for _ in 0..iterations {
        poles = relocate(&poles, &s, data, moment)?;
    }
    residues(poles, &s, data, moment)
}

/// Fit with the lowest even order (2, 4, …, `max_order`) whose error is at most `tolerance` and
/// whose poles satisfy `|p| ≤ pole_limit`; `Err(ToleranceNotMet)` with the best one tried otherwise.
pub fn fit_auto(
    omegas: &[f64],
    data: &[C64],
    tolerance: f64,
    max_order: usize,
    iterations: usize,
    pole_limit: f64,
    moment: usize,
) -> Result<RationalFit, StateSpaceError> {
    let mut best: Option<RationalFit> = None;
    for order in (2..=max_order).step_by(2) {
        let fit = match fit_order(omegas, data, order, iterations, moment) {
            Ok(f) => f,
            Err(_) => continue,
        };
        let usable = fit.max_pole_magnitude() <= pole_limit && fit.max_real_part() < 0.0;
        if usable && fit.error <= tolerance {
            return Ok(fit);
        }
        if usable && best.as_ref().is_none_or(|b| fit.error < b.error) {
            best = Some(fit);
        }
    }
    Err(match best {
        Some(b) => StateSpaceError::ToleranceNotMet {
            moment,
            order: b.order,
            error: b.error,
            tolerance,
        },
        None => StateSpaceError::Numerical {
            moment,
            reason: "no order gave a stable fit within the pole limit",
        },
    })
}
