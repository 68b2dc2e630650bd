//! The 2×2 (heave, pitch) impedance of the equations of motion and its solve, written once for
//! the frequency domain ([`crate::response`]) and the time-domain model (`timesim`).
//!
//! For harmonic motion `x = Re[ξ e^{iωt}]` the equations `M ẍ + B ẋ + C x = F` become `Z(ω) ξ = F̂`
//! with `Z(ω) = −ω² M + iω B + C`; at a complex frequency s (`x ∝ e^{st}`), `Z(s) = s² M + s B + C`.

use nalgebra::Matrix2;

use crate::C64;

/// The coefficient matrices of `M ẍ + B ẋ + C x = F`, all 2×2 in the (3, 5) order: the inertia
/// (rigid-body plus added mass), the damping and the stiffness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Inertia M [kg, kg·m, kg·m²].
    pub mass: Matrix2<f64>,
    /// Damping B [kg/s, kg·m/s, kg·m²/s].
    pub damping: Matrix2<f64>,
    /// Stiffness C [N/m, N, N·m/rad].
    pub stiffness: Matrix2<f64>,
}

impl Coefficients {
    /// `Z(ω) = −ω² M + iω B + C` at a real frequency `omega` [rad/s].
    #[inline]
    pub fn impedance(&self, omega: f64) -> Matrix2<C64> {
        let (mass, damping, stiffness) = (&self.mass, &self.damping, &self.stiffness);
        let w2 = omega * omega;
        Matrix2::from_fn(|i, j| {
            C64::new(
                -w2 * mass[(i, j)] + stiffness[(i, j)],
                omega * damping[(i, j)],
            )
        })
    }

    /// `Z(s) = s² M + s B + C` at a complex frequency `s` [1/s] (Laplace variable, `x ∝ e^{st}`).
    #[inline]
    pub fn impedance_laplace(&self, s: C64) -> Matrix2<C64> {
        let (mass, damping, stiffness) = (&self.mass, &self.damping, &self.stiffness);
        Matrix2::from_fn(|i, j| s * s * mass[(i, j)] + s * damping[(i, j)] + stiffness[(i, j)])
    }
}

/// Determinant `z11 z22 − z12 z21` of a complex 2×2 matrix.
#[inline]
pub fn determinant(z: &Matrix2<C64>) -> C64 {
    z[(0, 0)] * z[(1, 1)] - z[(0, 1)] * z[(1, 0)]
}

/// Solve `Z ξ = f` by Cramer's rule. `None` when the determinant is zero or not finite.
#[inline]
pub fn solve(z: &Matrix2<C64>, f: &[C64; 2]) -> Option<[C64; 2]> {
    let det = determinant(z);
    if !(det.norm().is_finite() && det.norm() > 0.0) {
        return None;
    }
    let x3 = (f[0] * z[(1, 1)] - z[(0, 1)] * f[1]) / det;
    let x5 = (z[(0, 0)] * f[1] - z[(1, 0)] * f[0]) / det;
    Some([x3, x5])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cramer_solution_satisfies_the_system() {
        // Residual of the complex 2×2 system must vanish to round-off (|Z|·|ξ| ~ 10, so 1e-12).
        let m = Matrix2::new(3.0, 0.3, -0.2, 9.0);
        let b = Matrix2::new(0.5, 0.1, 0.2, 0.7);
        let c = Matrix2::new(10.0, -1.0, -1.0, 30.0);
        let f = [C64::new(1.0, 0.5), C64::new(-0.3, 2.0)];
        let eq = Coefficients {
            mass: m,
            damping: b,
            stiffness: c,
        };
        let z = eq.impedance(1.3);
        let xi = solve(&z, &f).expect("regular system");
        for i in 0..2 {
            let r = z[(i, 0)] * xi[0] + z[(i, 1)] * xi[1] - f[i];
            assert!(r.norm() < 1e-12, "residual {r}");
        }
        // Z(s = iω) is Z(ω) (the two forms are the same operator).
        let zl = eq.impedance_laplace(C64::new(0.0, 1.3));
        assert!((zl - z).norm() < 1e-12);
    }

    #[test]
    fn singular_system_is_reported() {
        let z = Matrix2::zeros();
        assert!(solve(&z, &[C64::new(1.0, 0.0); 2]).is_none());
    }
}
