//! One panel mesh of a section (hull and interior-lid panels) and its frequency-independent
//! influence integrals: the logarithmic parts of the Green function and of its normal derivative,
//! the `atan2` part of `∂H/∂y`, and the `ω = ∞` solution (THEORY §2.2–2.4).

use super::kernel::{
    atan2_many, imaged, log_from_parts, mirrored, seg_atan_nodes, seg_log_nodes, seg_log_t,
    NodeLog, PairFoot, PairGeometry, Panel,
};
use super::linalg::lu_solve_real;
use crate::C64;
use faer::Mat;
use std::sync::{Arc, Mutex};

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
    pub(super) pairs: Vec<[PairFoot; 2]>,
    /// `a33∞/ρ` [m²] for this mesh.
    pub(super) a33_inf_per_rho: f64,
    /// ψ∞ at the hull midpoints [m].
    pub(super) psi_inf: Vec<f64>,
    /// Row-major `(N+M) × (nodes)`: `ln w` of (midpoint i, node q) direct and mirrored, the
    /// frequency-independent part of the wave part's `ln Z` ([`Mesh::node_logs`]).
    node_logs: Mutex<Option<Arc<Vec<[C64; 2]>>>>,
    /// Whether this mesh keeps [`Mesh::midpoint_logs`]: the base level's meshes, which serve
    /// most of a table's (low) frequencies, where the one-point rule's series branch needs
    /// `ln Z`; a refined mesh serves a few high frequencies, where that branch is rare.
    keep_midpoint_logs: bool,
    /// Row-major like `pairs`: `ln w` of (midpoint i, midpoint of segment j) direct and
    /// mirrored ([`Mesh::midpoint_logs`]).
    midpoint_logs: Mutex<Option<Arc<Vec<[C64; 2]>>>>,
}

impl Mesh {
    /// The wave-part geometry of row `i`'s collocation point and segment `j` (`side` 0) or its
    /// mirror image (`side` 1), rebuilt from the stored per-pair part.
    #[inline(always)]
    pub(super) fn pair(&self, i: usize, j: usize, side: usize) -> PairGeometry {
        let n = self.hull.len();
        let panel = |k: usize| {
            if k < n {
                &self.hull[k]
            } else {
                &self.lid[k - n]
            }
        };
        let (p, s) = (panel(i).mid, panel(j));
        let foot = self.pairs[i * self.ncols() + j][side];
        if side == 0 {
            PairGeometry::from_foot(p, [s.a, s.b], (s.t, s.len), foot)
        } else {
            let (ma, mb) = (mirrored(s.a), mirrored(s.b));
            PairGeometry::from_foot(p, [ma, mb], ([-s.t[0], s.t[1]], s.len), foot)
        }
    }

    pub(super) fn ncols(&self) -> usize {
        self.hull.len() + self.lid.len()
    }

    /// The mesh nodes: hull `0..=N`, then the lid's `0..=M` (none without lid panels); segment
    /// `j` runs from node `j` (hull) or `j + 1` (lid) to the next one.
    pub(super) fn nodes(&self) -> Vec<[f64; 2]> {
        let mut nodes = Vec::with_capacity(self.ncols() + 2);
        for chain in [&self.hull[..], &self.lid[..]] {
            if let Some(last) = chain.last() {
                nodes.extend(chain.iter().map(|p| p.a));
                nodes.push(last.b);
            }
        }
        nodes
    }

    /// `ln w` for every (row midpoint, node, side) pair, row stride `nodes().len()`, shared by
    /// all the frequencies this mesh serves. Every mesh (built on the first solve that needs it)
    /// has them from [`Mesh::new`], formed from the image-node logarithms and angles it computes
    /// anyway ([`NodeLog::wave_log`]); after [`Mesh::release_node_logs`] the next solve computes
    /// them the same way (so to the same bits) again.
    pub(super) fn node_logs(&self) -> Arc<Vec<[C64; 2]>> {
        let mut slot = self.node_logs.lock().unwrap_or_else(|e| e.into_inner());
        let logs = slot.get_or_insert_with(|| {
            let nodes = self.nodes();
            let mut v = Vec::with_capacity(self.ncols() * nodes.len());
            for row in self.hull.iter().chain(&self.lid) {
                let p = row.mid;
                v.extend(nodes.iter().map(|&q| {
                    let m = mirrored(q);
                    [
                        NodeLog::new(p, imaged(q)).wave_log(p, q),
                        NodeLog::new(p, imaged(m)).wave_log(p, m),
                    ]
                }));
            }
            Arc::new(v)
        });
        logs.clone()
    }

    /// `ln w` of every (row midpoint, segment midpoint, side) pair of the one-point rule, in
    /// `pairs`' order, computed on the first finite-frequency solve of a base-level mesh and
    /// shared by the frequencies it serves (`0` for the near pairs, which never use the rule,
    /// [`PairGeometry::far`]); `None` for refined meshes.
    pub(super) fn midpoint_logs(&self) -> Option<Arc<Vec<[C64; 2]>>> {
        if !self.keep_midpoint_logs {
            return None;
        }
        let mut slot = self.midpoint_logs.lock().unwrap_or_else(|e| e.into_inner());
        let logs = slot.get_or_insert_with(|| {
            let nc = self.ncols();
            let mut v = Vec::with_capacity(nc * nc);
            // Per row: `w = z_P + z_Q + i|y_P − y_Q|` of the far pairs (0 elsewhere), then
            // `ln w = ln|w|² / 2 + i·arg w` with the arguments as one batch ([`atan2_many`];
            // [`log_from_parts`]).
            let (mut re, mut im, mut arg) =
                (vec![0.0; 2 * nc], vec![0.0; 2 * nc], vec![0.0; 2 * nc]);
            for (i, row) in self.hull.iter().chain(&self.lid).enumerate() {
                let p = row.mid;
                for j in 0..nc {
                    for side in 0..2 {
                        let s = self.pair(i, j, side);
                        let (a, b) = if s.far() {
                            let q = s.midpoint();
                            (p[1] + q[1], (p[0] - q[0]).abs())
                        } else {
                            (0.0, 0.0)
                        };
                        re[2 * j + side] = a;
                        im[2 * j + side] = b;
                    }
                }
                atan2_many(&im, &re, &mut arg);
                v.extend((0..nc).map(|j| {
                    [0, 1].map(|side| {
                        let x = 2 * j + side;
                        log_from_parts(re[x], im[x], arg[x])
                    })
                }));
            }
            Arc::new(v)
        });
        Some(logs.clone())
    }

    /// Drop the cached `ln w` (memory; recomputed by the next solve that needs them).
    pub(super) fn release_node_logs(&self) {
        *self.node_logs.lock().unwrap_or_else(|e| e.into_inner()) = None;
        *self.midpoint_logs.lock().unwrap_or_else(|e| e.into_inner()) = None;
    }

    /// The mesh of hull nodes `nodes` (keel → waterline) and lid nodes `lid_nodes`; `infinite`
    /// for a base-level mesh (also solves ω = ∞, and keeps [`Mesh::midpoint_logs`]).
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
        // Mesh nodes (hull 0..=n, then the lid's); segment j runs from node start(j) to the next.
        let chain_nodes: Vec<[f64; 2]> = [nodes, lid_nodes]
            .into_iter()
            .filter(|c| c.len() >= 2)
            .flatten()
            .copied()
            .collect();
        let start = |j: usize| if j < n { j } else { j + 1 };
        // Per row: ln r² and direction to every node, its mirror (y → −y), image (z → −z) and
        // mirrored image, shared by the two segments meeting at the node.
        let mut logs: Vec<[NodeLog; 4]> = Vec::with_capacity(chain_nodes.len());
        // The wave part's frequency-independent `ln w` from the image-node values (see
        // `Mesh::node_logs`): every mesh's first finite-frequency solve follows its build.
        let mut wave_logs: Vec<[C64; 2]> = Vec::with_capacity(nc * chain_nodes.len());
        // Per row: the differences P − Q of every node's four images (direct, mirrored, image,
        // mirrored image) and their directions, as one batch ([`atan2_many`]).
        let four = 4 * chain_nodes.len();
        let (mut dys, mut dzs, mut phis) = (vec![0.0; four], vec![0.0; four], vec![0.0; four]);
        for i in 0..nc {
            let p = all[i].mid;
            logs.clear();
            let quads = dys.chunks_exact_mut(4).zip(dzs.chunks_exact_mut(4));
            for (&q, (y4, z4)) in chain_nodes.iter().zip(quads) {
                let m = mirrored(q);
                for (v, r) in [q, m, imaged(q), imaged(m)].into_iter().enumerate() {
                    y4[v] = p[0] - r[0];
                    z4[v] = p[1] - r[1];
                }
            }
            atan2_many(&dzs, &dys, &mut phis);
            let node_at = |c: usize, v: usize| {
                let x = 4 * c + v;
                NodeLog::from_parts(dys[x], dzs[x], phis[x])
            };
            // A lid row's point is on z = +0, where P − image(Q) is P − Q reflected in z: the
            // image values follow from the direct ones ([`NodeLog::reflected`]).
            // Likewise for a node on z = 0 and P below it (`p_z ≠ 0`): `p_z − (−0) = p_z − 0`,
            // the image node's differences are the node's own.
            let on_surface = i >= n && p[1].to_bits() == 0;
            logs.extend(chain_nodes.iter().enumerate().map(|(c, &q)| {
                let (d, dm) = (node_at(c, 0), node_at(c, 1));
                if on_surface {
                    [d, dm, d.reflected(q[1]), dm.reflected(q[1])]
                } else if q[1] == 0.0 && p[1] != 0.0 {
                    [d, dm, d, dm]
                } else {
                    [d, dm, node_at(c, 2), node_at(c, 3)]
                }
            }));
            wave_logs.extend(
                chain_nodes
                    .iter()
                    .zip(&logs)
                    .map(|(&q, l)| [l[2].wave_log(p, q), l[3].wave_log(p, mirrored(q))]),
            );
            for j in 0..nc {
                let s = &all[j];
                let (na, nb) = (&logs[start(j)], &logs[start(j) + 1]);
                // The segment, its mirror (y → −y), image (z → −z) and mirrored image share the
                // length; their tangents follow by sign changes.
                let (t, len) = (s.t, s.len);
                let (ma, mb) = (mirrored(s.a), mirrored(s.b));
                let tm = [-t[0], t[1]];
                pairs.push([
                    PairGeometry::with_tangent(p, s.a, s.b, t, len).foot(),
                    PairGeometry::with_tangent(p, ma, mb, tm, len).foot(),
                ]);
                let (l0, g0) = if i == j && i < n {
                    seg_log_t(p, s.a, t, len, true)
                } else {
                    seg_log_nodes(p, (s.a, t, len), [&na[0], &nb[0]])
                };
                let (l1, g1) = seg_log_nodes(p, (ma, tm, len), [&na[1], &nb[1]]);
                let image = (imaged(s.a), [t[0], -t[1]], len);
                let (m0, h0) = seg_log_nodes(p, image, [&na[2], &nb[2]]);
                let mirrored_image = (imaged(ma), [-t[0], -t[1]], len);
                let (m1, h1) = seg_log_nodes(p, mirrored_image, [&na[3], &nb[3]]);
                lr[i * nc + j] = l0 + l1;
                li[i * nc + j] = m0 + m1;
                if i < n {
                    let nn = all[i].n;
                    dr[i * nc + j] = nn[0] * (g0[0] + g1[0]) + nn[1] * (g0[1] + g1[1]);
                    di[i * nc + j] = nn[0] * (h0[0] + h1[0]) + nn[1] * (h0[1] + h1[1]);
                    at[i * nc + j] = seg_atan_nodes(p, t, [(s.a, &na[2]), (s.b, &nb[2])])
                        + seg_atan_nodes(p, tm, [(ma, &na[3]), (mb, &nb[3])]);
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
            node_logs: Mutex::new(Some(Arc::new(wave_logs))),
            keep_midpoint_logs: infinite,
            midpoint_logs: Mutex::new(None),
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
