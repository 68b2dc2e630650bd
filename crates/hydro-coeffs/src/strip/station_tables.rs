//! The per-station frequency tables of a [`StripModel`](super::StripModel) as a set: stations
//! with the same wetted contour share one solver and table, the distinct tables are built
//! costliest first on the rayon pool, and cached tables are checked against the stations before
//! use (docs/theory.md §3).

use super::{Strip, StripError};
use crate::hull::Hull;
use crate::section::{FrequencyBand, FrequencyTable};

/// Point every strip whose wetted contour equals (bit for bit) an earlier strip's at that strip:
/// same solver (so its meshes are built once) and `twin` = the earlier strip's index. The
/// section results depend only on the contour and the solver options, which all strips share.
pub(super) fn share_identical_sections(strips: &mut [Strip]) {
    let bits = |c: &[[f64; 2]]| -> Vec<[u64; 2]> {
        c.iter().map(|p| [p[0].to_bits(), p[1].to_bits()]).collect()
    };
    let mut seen: std::collections::HashMap<Vec<[u64; 2]>, usize> =
        std::collections::HashMap::new();
    for i in 0..strips.len() {
        if strips[i].solver.is_none() {
            continue;
        }
        let first = *seen.entry(bits(&strips[i].contour)).or_insert(i);
        if first != i {
            strips[i].solver = strips[first].solver.clone();
            strips[i].twin = first;
        }
    }
}

/// Ordering key of a section's table cost for [`largest_first`]: the immersed area (on the
/// shipped hulls the full midship sections' tables take the most solves; a rough proxy, it only
/// has to put the long jobs early).
pub(super) fn table_cost_rank(s: &Strip) -> f64 {
    s.area
}

/// `f` over `jobs` on the rayon pool, each worker taking the next job in order (so with the jobs
/// sorted costliest first, the long ones do not end up last on one core); results in `jobs`'s
/// order.
pub(super) fn largest_first<T: Sync, R: Send>(jobs: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<R>>> =
        jobs.iter().map(|_| std::sync::Mutex::new(None)).collect();
    let workers = rayon::current_num_threads().min(jobs.len()).max(1);
    rayon::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|_| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(job) = jobs.get(i) else { break };
                let r = f(job);
                *slots[i].lock().unwrap_or_else(|e| e.into_inner()) = Some(r);
            });
        }
    });
    slots
        .into_iter()
        .map(|m| {
            m.into_inner()
                .unwrap_or_else(|e| e.into_inner())
                .expect("every job ran")
        })
        .collect()
}

/// Whether cached frequency tables fit the model's stations (count, dry stations, waterline
/// beams) and its band (`None`: full-range tables); [`StripError::NoWettedHull`] naming the
/// first misfit otherwise.
pub(super) fn check_tables_fit(
    hull: &Hull,
    strips: &[Strip],
    tables: &[Option<FrequencyTable>],
    band: Option<FrequencyBand>,
) -> Result<(), StripError> {
    let mismatch = |message: String| StripError::NoWettedHull {
        hull: hull.name.clone(),
        message: format!("frequency tables do not fit the hull: {message}"),
    };
    if tables.len() != strips.len() {
        return Err(mismatch(format!(
            "{} tables for {} stations",
            tables.len(),
            strips.len()
        )));
    }
    if let Some(i) = tables
        .iter()
        .position(|t| t.as_ref().is_some_and(|t| t.band() != band))
    {
        return Err(mismatch(format!(
            "station {i}: table band {:?}, model band {band:?}",
            tables[i].as_ref().and_then(FrequencyTable::band)
        )));
    }
    for (s, t) in strips.iter().zip(tables) {
        let fits = match (&s.solver, t) {
            (None, None) => true,
            (Some(solver), Some(t)) => {
                (t.half_beam() - 0.5 * solver.beam()).abs() <= 1e-12 * solver.beam()
            }
            (Some(solver), None) => solver.beam() <= 0.0 || solver.draft() <= 0.0,
            (None, Some(_)) => false,
        };
        if !fits {
            return Err(mismatch(format!("station {}", s.index)));
        }
    }
    Ok(())
}
