//! The finite-frequency solve on one mesh: assembly of the complex influence matrix (wave part
//! by quadrature, logarithmic parts from the mesh), LU solution, the radiated far-field amplitude
//! and the reciprocal-condition estimate (THEORY §2.2–2.7).

use super::kernel::{
    exp_factor, mirrored, pair_exp, point_value, seg_wave_reference, NodeValue, Panel, Quadrature,
};
use super::linalg::lu_solve_complex;
use super::mesh::Mesh;
use crate::C64;
use faer::Mat;

/// How the assembly obtains the wave part's `e^Z` for each (point, node) pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum ExpSource {
    /// From per-point factors `e^{K(z + iy)}` ([`exp_factor`]), computed once per frequency for
    /// the collocation points, the mesh nodes and the segment midpoints: one complex product per
    /// pair instead of `exp` and `sincos`.
    Separable,
    /// `Z.exp()` per pair (as before the separable form; for tests).
    #[cfg(test)]
    PerPair,
    /// Per pair with the argument `Z` carried in double-double (the accuracy reference for
    /// tests).
    #[cfg(test)]
    Accurate,
}

impl Mesh {
    /// Finite-frequency solve on this mesh. Returns (ψ on hull midpoints, Σψ n3 ℓ (half), C (far
    /// field), reciprocal condition estimate).
    pub(super) fn solve(&self, k: f64, with_lid: bool, quad: Quadrature) -> MeshSolution {
        let (a, spot) = self.assemble(k, with_lid, quad, ExpSource::Separable);
        self.solve_assembled(k, a, spot)
    }

    /// The influence matrix (collocation rows: hull then lid, columns: hull then lid panels)
    /// and the potential influence at the hull midpoints (`n × dim`), at wavenumber `k`.
    pub(super) fn assemble(
        &self,
        k: f64,
        with_lid: bool,
        quad: Quadrature,
        exp: ExpSource,
    ) -> (Mat<C64>, Mat<C64>) {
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
        // Per-point factors e^{K(z + iy)} of e^Z: rows (collocation points, which are also the
        // segment midpoints, the one-point rule's source points) and nodes; a mirrored point has
        // the conjugate.
        let e_rows: Vec<C64> = (0..dim).map(|i| exp_factor(k, all(i).mid)).collect();
        let e_nodes: Vec<C64> = nodes.iter().map(|&q| exp_factor(k, q)).collect();
        let side_factor = |e: C64, side: usize| if side == 0 { e } else { e.conj() };
        // e^Z of row i's point p and source point q, whose (side-adjusted) factor is `eq`.
        let pair_e = |i: usize, p: [f64; 2], q: [f64; 2], eq: C64| -> Option<C64> {
            match exp {
                ExpSource::Separable => Some(pair_exp(e_rows[i], eq, p[0] - q[0])),
                #[cfg(test)]
                ExpSource::PerPair => None,
                #[cfg(test)]
                ExpSource::Accurate => Some(super::kernel::accurate_exp(k, p, q)),
            }
        };
        // Per row: node values of the closed-form wave integrals (direct, mirrored).
        let mut cache: Vec<[Option<NodeValue>; 2]> = vec![[None, None]; nodes.len()];
        let mut needed: Vec<[bool; 2]> = vec![[false, false]; nodes.len()];
        // Per row: the one-point-rule integrals of (segment, side) where the rule applies.
        let mut points: Vec<[Option<(C64, C64)>; 2]> = vec![[None, None]; dim];
        // The rule's integrands `(H, R_y)` of row i and segment j > i, evaluated in row i and
        // taken by row j for segment i where the rule applies there too ([`point_value`]:
        // the same bits, `R_y` of the direct side negated); the pairs i < j packed row by row
        // (`upper(i, j)`; `None` where the rule did not apply in row i).
        let n_upper = if quad == Quadrature::Standard {
            dim * dim.saturating_sub(1) / 2
        } else {
            0
        };
        let upper = |i: usize, j: usize| i * (2 * dim - i - 1) / 2 + (j - i - 1);
        let mut shared: Vec<[Option<(C64, C64)>; 2]> = vec![[None, None]; n_upper];
        for i in 0..dim {
            let pi_panel = all(i);
            let p = pi_panel.mid;
            let hull_row = i < n;
            let value = |q_index: usize, side: usize| -> NodeValue {
                let x = nodes[q_index];
                let q = if side == 0 { x } else { mirrored(x) };
                let ez = pair_e(i, p, q, side_factor(e_nodes[q_index], side));
                let ln_w = logs[i * stride + q_index][side];
                let ln_z = C64::new(ln_w.re + ln_k, ln_w.im);
                NodeValue::with_log(k, p, q, ln_z, ez)
            };
            cache.fill([None, None]);
            points.fill([None, None]);
            if quad == Quadrature::Standard {
                // The row's one-point-rule integrals, then its node values (those of the pairs
                // the rule does not take), each stage all together before the pairs' closed
                // forms: independent evaluations (a series or a table look-up, then a
                // polynomial) that the processor overlaps, where one at a time inside the pair
                // loop it waits for each.
                needed.fill([false, false]);
                for (j, point) in points.iter_mut().enumerate() {
                    for (side, slot) in point.iter_mut().enumerate() {
                        let geo = &self.pair(i, j, side);
                        *slot = None;
                        if geo.point_rule(k) {
                            let q = geo.midpoint();
                            let yy = p[0] - q[0];
                            let earlier = if j < i && (side == 1 || yy != 0.0) {
                                shared[upper(j, i)][side]
                            } else {
                                None
                            };
                            let (h, ry) = match earlier {
                                Some((h, ry)) if side == 0 => (h, -ry),
                                Some(v) => v,
                                None => {
                                    let ln_w = mid_logs.as_ref().map(|l| l[i * nc_all + j][side]);
                                    let ez = pair_e(i, p, q, side_factor(e_rows[j], side));
                                    let v = point_value(k, ln_k, p, q, ln_w, ez);
                                    if j > i {
                                        shared[upper(i, j)][side] = Some(v);
                                    }
                                    v
                                }
                            };
                            let len = geo.len();
                            let ry = if hull_row {
                                ry * len
                            } else {
                                C64::new(0.0, 0.0)
                            };
                            *slot = Some((h * len, ry));
                        }
                        if slot.is_none() {
                            needed[start(j)][side] = true;
                            needed[start(j) + 1][side] = true;
                        }
                    }
                }
                for (q_index, (slot, need)) in cache.iter_mut().zip(&needed).enumerate() {
                    for (side, (s, &wanted)) in slot.iter_mut().zip(need).enumerate() {
                        if wanted {
                            *s = Some(value(q_index, side));
                        }
                    }
                }
            }
            let mut node = |q_index: usize, side: usize| -> NodeValue {
                *cache[q_index][side].get_or_insert_with(|| value(q_index, side))
            };
            for j in 0..dim {
                let idx = i * nc_all + j;
                let mut wave = |side: usize| -> (C64, C64) {
                    match quad {
                        Quadrature::Reference => {
                            seg_wave_reference(k, ln_k, p, &self.pair(i, j, side), hull_row)
                        }
                        Quadrature::Standard => points[j][side].unwrap_or_else(|| {
                            let (na, nb) = (node(start(j), side), node(start(j) + 1, side));
                            self.pair(i, j, side).closed(k, ln_k, p, &na, &nb, hull_row)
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
        (a, spot)
    }

    /// Solve the assembled system ([`Mesh::assemble`]) and form the results.
    fn solve_assembled(&self, k: f64, mut a: Mat<C64>, spot: Mat<C64>) -> MeshSolution {
        let n = self.hull.len();
        let dim = a.nrows();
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::section::{Kind, SectionSolver, SolverOptions, MAX_XI, MIN_XI};

    /// Largest difference `|a_ij − b_ij| / max_j |b_ij|` of two matrices (relative to the row's
    /// scale: single entries of far pairs are small differences of larger terms).
    fn max_rel(a: &Mat<C64>, b: &Mat<C64>) -> f64 {
        let mut worst = 0.0f64;
        for i in 0..b.nrows() {
            let scale = (0..b.ncols()).map(|j| b[(i, j)].norm()).fold(0.0, f64::max);
            for j in 0..b.ncols() {
                worst = worst.max((a[(i, j)] - b[(i, j)]).norm() / scale);
            }
        }
        worst
    }

    /// Relative differences of two assemblies and their solutions: (matrix, potential rows,
    /// `Σψ n3 ℓ`, far-field amplitude).
    fn compare(mesh: &Mesh, k: f64, lid: bool, x: ExpSource, y: ExpSource) -> [f64; 4] {
        let q = Quadrature::Standard;
        let (a, s) = mesh.assemble(k, lid, q, x);
        let (ar, sr) = mesh.assemble(k, lid, q, y);
        let (ea, es) = (max_rel(&a, &ar), max_rel(&s, &sr));
        let sol = mesh.solve_assembled(k, a, s);
        let sol_ref = mesh.solve_assembled(k, ar, sr);
        let rel = |u: C64, v: C64| (u - v).norm() / v.norm();
        [
            ea,
            es,
            rel(sol.half_sum, sol_ref.half_sum),
            rel(sol.far, sol_ref.far),
        ]
    }

    fn show(v: [f64; 4]) -> String {
        format!("[{:.1e}, {:.1e}, {:.1e}, {:.1e}]", v[0], v[1], v[2], v[3])
    }

    /// Points `q = lo..=hi` of a quarter circle of radius `r` about `centre`, `n` steps from
    /// the bottom (`θ = 0`) to the side (`θ = π/2`).
    fn quarter_arc(centre: [f64; 2], r: f64, n: usize, lo: usize, hi: usize) -> Vec<[f64; 2]> {
        let at = |q: usize| std::f64::consts::FRAC_PI_2 * q as f64 / n as f64;
        (lo..=hi)
            .map(|q| [centre[0] + r * at(q).sin(), centre[1] - r * at(q).cos()])
            .collect()
    }

    /// A full midship-like section: flat bottom, bilge radius 3 m, vertical side (half beam
    /// 24 m, draft 11 m), the corners of the form kept as nodes.
    fn midship() -> Vec<[f64; 2]> {
        let mut c = vec![[0.0, -11.0]];
        c.extend(quarter_arc([21.0, -8.0], 3.0, 8, 0, 8));
        c.push([24.0, 0.0]);
        c
    }

    #[test]
    fn separable_exp_assembly_matches_per_pair_exp() {
        // Three ways of forming e^Z in the same assembly: the separable product (production),
        // one exp per pair (before), and one exp per pair of the double-double argument
        // (accuracy reference). Observed (release, this machine), worst over the cases below:
        // * matrix rows: separable vs reference 1.4e-15, per pair vs reference 2.6e-13 (the
        //   per-pair exp rounds K(z_P + z_Q) and K|y_P − y_Q|, phases up to ~5000 rad at the
        //   refined lid; see `separable_exp_is_as_accurate_as_per_pair_exp`);
        // * potential rows at ξ = 1e-3: separable vs per pair 1.3e-12. e^Z ≈ 1 there and both
        //   forms carry ~1 ulp of it; the closed-form integrals divide the difference of e^Z at a
        //   panel's ends by K (K·ℓ down to ~4e-5), which the module docs put at ~1e-12;
        // * Σψ n3 ℓ (a33): 1.5e-14;
        // * far field within the tables' range ξ ≤ MAX_XI: 4.6e-12 (semicircle at ξ = 30, refined
        //   level 4, with the lid: the lid system's reciprocal condition falls with frequency).
        //   Beyond it (refined level 6, ξ up to 420) it is a small residual amplitude of a
        //   system whose reciprocal condition is ~1e-4: a 1e-15 change of the matrix moves it by
        //   ~1e-11 (the per-pair form is as far from the reference), so it is not checked there.
        // Tolerances: a factor 2–5 above these.
        let sections = [
            (quarter_arc([0.0, 0.0], 1.0, 40, 0, 40), 32),
            (vec![[0.0, -0.6], [1.0, -0.6], [1.0, 0.0]], 24),
            (midship(), 48),
        ];
        let (mut worst_ref, mut worst_old) = ([0.0f64; 4], [0.0f64; 4]);
        for (contour, segments) in sections {
            let options = SolverOptions {
                segments,
                ..SolverOptions::default()
            };
            let solver = SectionSolver::new(&contour, &options).unwrap();
            let Kind::Wetted(lazy) = &solver.kind else {
                panic!("wetted section expected");
            };
            let wet = lazy.get();
            let b2 = solver.beam() / 2.0;
            // ξ = K·b/2 at the lowest and highest table points (the low end: series branch,
            // one-point rule), mid, and the top of refined levels 1, 3 and 6.
            let mut ks = vec![MIN_XI / b2, 0.4 / b2, 3.0 / b2, MAX_XI / b2];
            for level in [1, 3, 6] {
                ks.push(0.9 * 0.25 * (1u64 << level) as f64 / wet.corner_len);
            }
            for k in ks {
                let level = wet.level_for(k);
                let lvl = wet.level(level, true);
                for mesh in [Some(&lvl.fine), lvl.coarse.as_ref()].into_iter().flatten() {
                    for lid in [true, false] {
                        let sep = ExpSource::Separable;
                        let vs_ref = compare(mesh, k, lid, sep, ExpSource::Accurate);
                        let vs_old = compare(mesh, k, lid, sep, ExpSource::PerPair);
                        println!(
                            "N={} K={k:.3e} level {level} lid {lid}: separable vs reference {}, \
                             vs per pair {}",
                            mesh.hull.len(),
                            show(vs_ref),
                            show(vs_old)
                        );
                        let checked = if k * b2 <= MAX_XI { 4 } else { 3 };
                        for q in 0..checked {
                            worst_ref[q] = worst_ref[q].max(vs_ref[q]);
                            worst_old[q] = worst_old[q].max(vs_old[q]);
                        }
                    }
                }
            }
        }
        println!(
            "worst (matrix, potential, Σψn3ℓ, far field): separable vs reference {}, vs per pair {}",
            show(worst_ref),
            show(worst_old)
        );
        assert!(
            worst_ref[0] < 1e-14,
            "matrix vs reference {}",
            show(worst_ref)
        );
        for (e, tol) in worst_old.into_iter().zip([1e-12, 5e-12, 1e-13, 2e-11]) {
            assert!(e < tol, "vs per pair {}", show(worst_old));
        }
    }
}
