//! Matching a generated or transformed hull to its target displaced volume and LCB: the
//! residuals ([`Target`]) and the damped 2-D Newton iteration ([`Newton2`]) on two shape
//! parameters (the form generator's area-curve exponents, the transformation's station shifts).

use super::{Hull, HullError};

/// Target displaced volume and LCB of a generated or transformed hull.
pub(super) struct Target {
    /// ∇ \[m³\].
    pub volume: f64,
    /// LCB [m from midship, + forward].
    pub lcb: f64,
    /// Length scale of the LCB residual (Lpp) \[m\].
    pub length: f64,
}

impl Target {
    /// ∇ \[m³\], LCB \[m\] and length scale \[m\].
    pub fn new(volume: f64, lcb: f64, length: f64) -> Self {
        Target {
            volume,
            lcb,
            length,
        }
    }

    /// Residuals ((∇ − ∇₀)/∇₀, (LCB − LCB₀)/L) of `hull` at its design draft.
    pub fn residual(&self, hull: &Hull) -> Result<[f64; 2], HullError> {
        let h = hull.hydrostatics();
        Ok([
            (h.volume - self.volume) / self.volume,
            (h.lcb - self.lcb) / self.length,
        ])
    }
}

/// Damped 2-D Newton iteration with a forward-difference Jacobian (residuals to 1e-10).
pub(super) struct Newton2 {
    /// Forward-difference step of the unknowns.
    pub step: f64,
    /// Largest change of an unknown per iteration (the step is scaled down to it).
    pub max_step: f64,
    /// Bounds of both unknowns.
    pub bounds: (f64, f64),
}

impl Newton2 {
    /// Difference step, largest step per iteration and bounds of the unknowns.
    pub fn new(step: f64, max_step: f64, bounds: (f64, f64)) -> Self {
        Newton2 {
            step,
            max_step,
            bounds,
        }
    }

    /// Solves `residual(u) = 0` from `start`: `Ok(Ok(u))` converged (both residuals below 1e-10),
    /// `Ok(Err(u))` no convergence in 60 iterations or a singular Jacobian (the last iterate).
    #[allow(clippy::type_complexity)]
    pub fn run(
        &self,
        start: [f64; 2],
        mut residual: impl FnMut([f64; 2]) -> Result<[f64; 2], HullError>,
    ) -> Result<Result<[f64; 2], [f64; 2]>, HullError> {
        let mut u = start;
        for _ in 0..60 {
            let r = residual(u)?;
            if r[0].abs() < 1e-10 && r[1].abs() < 1e-10 {
                return Ok(Ok(u));
            }
            let h = self.step;
            let mut jac = [[0.0; 2]; 2];
            for k in 0..2 {
                let mut up = u;
                up[k] += h;
                let rp = residual(up)?;
                jac[0][k] = (rp[0] - r[0]) / h;
                jac[1][k] = (rp[1] - r[1]) / h;
            }
            let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
            if !det.is_finite() || det.abs() < 1e-300 {
                break;
            }
            let mut du = [
                -(jac[1][1] * r[0] - jac[0][1] * r[1]) / det,
                -(-jac[1][0] * r[0] + jac[0][0] * r[1]) / det,
            ];
            let m = du[0].abs().max(du[1].abs());
            if m > self.max_step {
                du = [du[0] * self.max_step / m, du[1] * self.max_step / m];
            }
            let (lo, hi) = self.bounds;
            u = [(u[0] + du[0]).clamp(lo, hi), (u[1] + du[1]).clamp(lo, hi)];
        }
        Ok(Err(u))
    }
}
