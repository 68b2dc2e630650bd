//! One panel mesh of a section (hull and interior-lid panels) and its frequency-independent
//! influence integrals: the logarithmic parts of the Green function and of its normal derivative,
//! the `atan2` part of `∂H/∂y`, and the `ω = ∞` solution (THEORY §2.2–2.4).

use super::kernel::{imaged, mirrored, seg_atan, seg_log, PairGeometry, Panel};
use super::linalg::lu_solve_real;
use faer::Mat;

/// Panel geometry and frequency-independent influence parts of one mesh resolution.
#[derive(Debug)]
pub(super) struct Mesh {
    pub(super) hull: Vec<Panel>,
    pub(super) lid: Vec<Panel>,
    /// Row-major `(N+M) × (N+M)`: potential log parts `∫ ln r` over segment + mirror.
    pub(super) lr: Vec<f64>,
    /// Same with `ln r1` (image segments).
    pub(super) li: Vec<f64>,
    /// Hull rows `N × (N+M)`: `n_i·∇∫ln r` (self term +π).
    pub(super) dr: Vec<f64>,
    /// `n_i·∇∫ln r1`.
    pub(super) di: Vec<f64>,
    /// `∫ atan2(y−η, −(z+ζ)) ds` over segment + mirror (for the analytic part of ∂H/∂y).
    pub(super) at: Vec<f64>,
    /// Row-major `(N+M) × (N+M)`: wave-part quadrature geometry of (midpoint i, segment j) and
    /// (midpoint i, mirrored segment j).
    pub(super) pairs: Vec<[PairGeometry; 2]>,
    /// `a33∞/ρ` [m²] for this mesh.
    pub(super) a33_inf_per_rho: f64,
    /// ψ∞ at the hull midpoints [m].
    pub(super) psi_inf: Vec<f64>,
}

impl Mesh {
    pub(super) fn ncols(&self) -> usize {
        self.hull.len() + self.lid.len()
    }

    pub(super) fn new(nodes: &[[f64; 2]], lid_nodes: &[[f64; 2]], infinite: bool) -> Mesh {
        let hull: Vec<Panel> = nodes.windows(2).map(|w| Panel::new(w[0], w[1])).collect();
        let lid: Vec<Panel> = lid_nodes
            .windows(2)
            .map(|w| Panel::new(w[0], w[1]))
            .collect();
        let n = hull.len();
        let nc = n + lid.len();
        let all: Vec<Panel> = hull.iter().chain(lid.iter()).copied().collect();
        let mut lr = vec![0.0; nc * nc];
        let mut li = vec![0.0; nc * nc];
        let mut dr = vec![0.0; n * nc];
        let mut di = vec![0.0; n * nc];
        let mut at = vec![0.0; n * nc];
        let mut pairs = Vec::with_capacity(nc * nc);
        for i in 0..nc {
            let p = all[i].mid;
            for j in 0..nc {
                let s = &all[j];
                pairs.push([
                    PairGeometry::new(p, s.a, s.b),
                    PairGeometry::new(p, mirrored(s.a), mirrored(s.b)),
                ]);
                let self_term = i == j && i < n;
                let (l0, g0) = seg_log(p, s.a, s.b, self_term);
                let (l1, g1) = seg_log(p, mirrored(s.a), mirrored(s.b), false);
                let (m0, h0) = seg_log(p, imaged(s.a), imaged(s.b), false);
                let (m1, h1) = seg_log(p, imaged(mirrored(s.a)), imaged(mirrored(s.b)), false);
                lr[i * nc + j] = l0 + l1;
                li[i * nc + j] = m0 + m1;
                if i < n {
                    let nn = all[i].n;
                    dr[i * nc + j] = nn[0] * (g0[0] + g1[0]) + nn[1] * (g0[1] + g1[1]);
                    di[i * nc + j] = nn[0] * (h0[0] + h1[0]) + nn[1] * (h0[1] + h1[1]);
                    at[i * nc + j] =
                        seg_atan(p, s.a, s.b) + seg_atan(p, mirrored(s.a), mirrored(s.b));
                }
            }
        }
        let mut mesh = Mesh {
            hull,
            lid,
            lr,
            li,
            dr,
            di,
            at,
            pairs,
            a33_inf_per_rho: 0.0,
            psi_inf: Vec::new(),
        };
        if infinite {
            mesh.solve_infinite();
        }
        mesh
    }

    /// ω = ∞: G∞ = ln r − ln r1, hull panels only, real system.
    #[allow(clippy::needless_range_loop)]
    fn solve_infinite(&mut self) {
        let n = self.hull.len();
        let nc = self.ncols();
        let mut a = Mat::<f64>::zeros(n, n);
        let mut rhs = Mat::<f64>::zeros(n, 1);
        for i in 0..n {
            for j in 0..n {
                a[(i, j)] = self.dr[i * nc + j] - self.di[i * nc + j];
            }
            rhs[(i, 0)] = self.hull[i].n[1];
        }
        lu_solve_real(&mut a, &mut rhs);
        let mut psi = vec![0.0; n];
        let mut acc = 0.0;
        for i in 0..n {
            let mut s = 0.0;
            for j in 0..n {
                s += (self.lr[i * nc + j] - self.li[i * nc + j]) * rhs[(j, 0)];
            }
            psi[i] = s;
            acc += s * self.hull[i].n[1] * self.hull[i].len;
        }
        self.psi_inf = psi;
        self.a33_inf_per_rho = -2.0 * acc;
    }
}
