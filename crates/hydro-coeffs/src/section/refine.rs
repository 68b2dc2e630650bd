//! Mesh levels of a wetted section: the base Richardson pair and the high-frequency refinements
//! towards the waterline corner (see the module docs of `section`, "High frequency").

use super::geometry;
use super::mesh::Mesh;
use std::sync::{Arc, Mutex};

/// A Richardson pair of meshes (`coarse` = every other node of `fine`), or `fine` alone.
#[derive(Debug)]
pub(super) struct Level {
    pub(super) fine: Arc<Mesh>,
    pub(super) coarse: Option<Arc<Mesh>>,
}

/// Maximum number of high-frequency refinement levels.
pub(super) const MAX_LEVEL: usize = 7;
/// Required `K·ℓ` of the coarse panels at the waterline corner (hull and lid).
const KL_CORNER: f64 = 0.25;
/// Growth rate of the waterline grading: panel length ≤ max(h, β·distance from the corner).
const GRADING_BETA: f64 = 0.5;

#[derive(Debug)]
pub(super) struct Wetted {
    pub(super) contour: geometry::CleanContour,
    pub(super) arc: Vec<f64>,
    /// Coarse-mesh node parameters: hull arc lengths and lid y values.
    pub(super) hull_params: Vec<f64>,
    pub(super) lid_params: Vec<f64>,
    /// Reference corner panel length of the base coarse mesh [m].
    pub(super) corner_len: f64,
    /// Level 0 (no high-frequency refinement), built eagerly.
    pub(super) base: Arc<Level>,
    /// Levels 1..=MAX_LEVEL, built on first use.
    pub(super) refined: Vec<Mutex<Option<Arc<Level>>>>,
}

impl Wetted {
    pub(super) fn build_level(&self, level: usize, richardson: bool, infinite: bool) -> Level {
        let (hp, lp) = if level == 0 {
            (self.hull_params.clone(), self.lid_params.clone())
        } else {
            let h = self.corner_len / (1u64 << level) as f64;
            // Highest wavenumber this level serves; the lid (where the lid sources radiate with
            // full amplitude e^{KV} = 1) is resolved everywhere at K·ℓ ≤ 1.
            let k_max = KL_CORNER / h;
            let graded =
                geometry::refine_towards_end(&self.hull_params, h, GRADING_BETA, f64::INFINITY);
            // Hull panels within 3/K of the free surface (where e^{2KV} > e^{−6}, e.g. the
            // whole bottom of a very shallow section) are also resolved to K·ℓ ≤ 1.
            let mut hull = vec![graded[0]];
            for w in graded.windows(2) {
                let (a, b) = (w[0], w[1]);
                let za = self.contour.point_at(&self.arc, a)[1];
                let zb = self.contour.point_at(&self.arc, b)[1];
                let mut parts = 1usize;
                if za.max(zb) > -3.0 / k_max {
                    while (b - a) / parts as f64 > 1.0 / k_max && parts < 1 << 10 {
                        parts *= 2;
                    }
                }
                for q in 1..=parts {
                    hull.push(a + (b - a) * q as f64 / parts as f64);
                }
            }
            (
                hull,
                geometry::refine_towards_end(&self.lid_params, h, GRADING_BETA, 1.0 / k_max),
            )
        };
        let to_hull = |v: &[f64]| -> Vec<[f64; 2]> {
            v.iter()
                .map(|&x| self.contour.point_at(&self.arc, x))
                .collect()
        };
        let to_lid = |v: &[f64]| -> Vec<[f64; 2]> { v.iter().map(|&y| [y, 0.0]).collect() };
        let fh = geometry::bisect(&hp);
        let fl = geometry::bisect(&lp);
        let fine = Arc::new(Mesh::new(&to_hull(&fh), &to_lid(&fl), infinite));
        let coarse = if richardson {
            Some(Arc::new(Mesh::new(&to_hull(&hp), &to_lid(&lp), infinite)))
        } else {
            None
        };
        Level { fine, coarse }
    }

    /// Refinement level for wavenumber k.
    pub(super) fn level_for(&self, k: f64) -> usize {
        let mut j = 0;
        while j < MAX_LEVEL && k * self.corner_len / (1u64 << j) as f64 > KL_CORNER {
            j += 1;
        }
        j
    }

    pub(super) fn level(&self, j: usize, richardson: bool) -> Arc<Level> {
        if j == 0 {
            return self.base.clone();
        }
        let mut slot = self.refined[j - 1]
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        slot.get_or_insert_with(|| Arc::new(self.build_level(j, richardson, false)))
            .clone()
    }

    /// Drop the cached refined levels (they are rebuilt on demand) and the base level's `ln w`.
    pub(super) fn release_refined(&self) {
        self.base.fine.release_node_logs();
        if let Some(c) = &self.base.coarse {
            c.release_node_logs();
        }
        for slot in &self.refined {
            *slot.lock().unwrap_or_else(|e| e.into_inner()) = None;
        }
    }
}
