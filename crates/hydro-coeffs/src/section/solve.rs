//! The finite-frequency solve on one mesh: assembly of the complex influence matrix (wave part
//! by quadrature, logarithmic parts from the mesh), LU solution, the radiated far-field amplitude
//! and the reciprocal-condition estimate (THEORY §2.2–2.7).

use super::kernel::{
    mirrored, seg_wave_midpoint, seg_wave_reference, NodeValue, Panel, Quadrature,
};
use super::linalg::lu_solve_complex;
use super::mesh::Mesh;
use crate::C64;
use faer::Mat;

impl Mesh {
    /// Finite-frequency solve on this mesh. Returns (ψ on hull midpoints, Σψ n3 ℓ (half), C (far
    /// field), reciprocal condition estimate).
    pub(super) fn solve(&self, k: f64, with_lid: bool, quad: Quadrature) -> MeshSolution {
        let n = self.hull.len();
        let nc_all = self.ncols();
        let m = if with_lid { self.lid.len() } else { 0 };
        let dim = n + m;
        let ln_k = k.ln();
        let all = |j: usize| -> &Panel {
            if j < n {
                &self.hull[j]
            } else {
                &self.lid[j - n]
            }
        };
        let mut a = Mat::<C64>::zeros(dim, dim);
        // Potential influence at hull midpoints: needed afterwards for ψ.
        let mut spot = Mat::<C64>::zeros(n, dim);
        // Mesh nodes: hull 0..=n, then the lid's; segment j runs from node start(j) to start(j)+1.
        // (Without the lid only the hull nodes, the first n + 1, are used.)
        let nodes = self.nodes();
        let logs = self.node_logs();
        let mid_logs = self.midpoint_logs();
        let stride = nodes.len();
        let start = |j: usize| if j < n { j } else { j + 1 };
        // Per row: node values of the closed-form wave integrals (direct, mirrored), on first use.
        let mut cache: Vec<[Option<NodeValue>; 2]> = vec![[None, None]; nodes.len()];
        for i in 0..dim {
            let pi_panel = all(i);
            let p = pi_panel.mid;
            let hull_row = i < n;
            cache.fill([None, None]);
            let mut node = |q_index: usize, side: usize| -> NodeValue {
                *cache[q_index][side].get_or_insert_with(|| {
                    let x = nodes[q_index];
                    let q = if side == 0 { x } else { mirrored(x) };
                    NodeValue::with_log(k, ln_k, p, q, logs[i * stride + q_index][side])
                })
            };
            for j in 0..dim {
                let idx = i * nc_all + j;
                let geos = &self.pairs[idx];
                let mut wave = |side: usize| -> (C64, C64) {
                    let geo = &geos[side];
                    match quad {
                        Quadrature::Reference => seg_wave_reference(k, ln_k, p, geo, hull_row),
                        Quadrature::Standard => seg_wave_midpoint(
                            k,
                            ln_k,
                            p,
                            geo,
                            hull_row,
                            mid_logs.as_ref().map(|l| l[idx][side]),
                        )
                        .unwrap_or_else(|| {
                            let (na, nb) = (node(start(j), side), node(start(j) + 1, side));
                            geo.closed(k, ln_k, p, &na, &nb, hull_row)
                        }),
                    }
                };
                let (h0, r0) = wave(0);
                let (h1, r1) = wave(1);
                let hi = h0 + h1;
                let pot = C64::new(self.lr[idx] + self.li[idx], 0.0) + hi;
                if hull_row {
                    let nn = pi_panel.n;
                    let ry = r0 + r1;
                    let d = C64::new(self.dr[idx] + self.di[idx], 0.0)
                        + (C64::new(2.0 * k * self.at[idx], 0.0) + ry) * nn[0]
                        + (hi * k + 2.0 * k * self.li[idx]) * nn[1];
                    a[(i, j)] = d;
                    spot[(i, j)] = pot;
                } else {
                    // Lid row: ∂ψ/∂z = 0 from below at the lid midpoint, which on z = 0 reads
                    // K·ψ − 2π σ_lid = 0 (G satisfies ∂G/∂z = K G there; the own panel adds the
                    // −2π jump of the double-strength surface source).
                    a[(i, j)] = pot * k;
                    if i == j {
                        a[(i, j)] -= C64::new(2.0 * std::f64::consts::PI, 0.0);
                    }
                }
            }
        }
        let mut rhs = Mat::<C64>::zeros(dim, 1);
        for i in 0..n {
            rhs[(i, 0)] = C64::new(self.hull[i].n[1], 0.0);
        }
        let frob = a.norm_l2();
        let rcond = lu_solve_complex(&mut a, &mut rhs, frob);
        let mut psi = vec![C64::new(0.0, 0.0); n];
        let mut sum = C64::new(0.0, 0.0);
        for i in 0..n {
            let mut s = C64::new(0.0, 0.0);
            for j in 0..dim {
                s += spot[(i, j)] * rhs[(j, 0)];
            }
            psi[i] = s;
            sum += s * (self.hull[i].n[1] * self.hull[i].len);
        }
        // Far-field amplitude from Green's theorem between ψ and φ0 = e^{Kz + iKy} over the hull
        // (the lid is outside the fluid and does not enter):
        // ψ → A e^{Kz − iK|y|}, A = −i ∮_C φ0 [Kψ (n_z + i n_y) − n3] ds, both halves; φ0 is
        // integrated exactly over each straight panel with ψ constant on it.
        let mut amp = C64::new(0.0, 0.0);
        for (i, pnl) in self.hull.iter().enumerate() {
            let e = seg_exp(k, pnl);
            let nz_iny = C64::new(pnl.n[1], pnl.n[0]);
            amp += 2.0 * (psi[i] * k * (nz_iny * e).re - pnl.n[1] * e.re);
        }
        let far = C64::new(0.0, -1.0) * amp;
        MeshSolution {
            psi,
            half_sum: sum,
            far,
            rcond,
        }
    }
}

/// `∫_S e^{K(ζ + iη)} ds` in closed form.
fn seg_exp(k: f64, s: &Panel) -> C64 {
    // exponent a + b·u along the panel, b = K(t_z + i t_y)
    let a0 = C64::new(k * s.a[1], k * s.a[0]);
    let b = C64::new(k * s.t[1], k * s.t[0]);
    let bl = b * s.len;
    if bl.norm() < 1e-4 {
        // (e^{bl} − 1)/b ≈ ℓ(1 + bl/2 + (bl)²/6 + (bl)³/24)
        a0.exp() * s.len * (1.0 + bl / 2.0 + bl * bl / 6.0 + bl * bl * bl / 24.0)
    } else {
        a0.exp() * (bl.exp() - 1.0) / b
    }
}

pub(super) struct MeshSolution {
    pub(super) psi: Vec<C64>,
    pub(super) half_sum: C64,
    pub(super) far: C64,
    pub(super) rcond: f64,
}
