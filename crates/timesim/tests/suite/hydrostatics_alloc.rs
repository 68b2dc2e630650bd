//! `restoring_force` allocates nothing per call (CONTRACT: hot paths allocation-free), checked with a
//! counting global allocator; also prints the time per call.

use crate::hydrostatics_support as support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use support::*;
use timesim::hydrostatics::{Lookup, Pose, PressureVariant, WettedSurface};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Count only on the thread under test (the harness's other threads allocate on their own).
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNTING.with(|c| c.get()) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn restoring_force_allocates_nothing_and_is_fast() {
    // 41 stations, 37 offset points each (flared Wigley, full scale).
    let hull = wigley_flared(175.0, 25.4, 9.5, 19.0, 0.8, 41, 24, 12);
    let ws = WettedSurface::new(&hull, 0.0).unwrap();
    let wave = Regular {
        amplitude: 3.0,
        k: 2.0 * std::f64::consts::PI / 175.0,
        omega_e: 0.6,
    };
    let sea = Components(vec![
        component(2.0, wave.k, 0.6, 0.0),
        component(1.0, 2.0 * wave.k, 0.9, 1.0),
    ]);
    let tables = ws
        .incident_pressure_tables(&[sea.0[0].wavenumber, sea.0[1].wavenumber])
        .unwrap();
    let n = 150_000;
    let mut acc = 0.0;
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    let start = Instant::now();
    for i in 0..n {
        let t = i as f64 * 0.01;
        let variant = match i % 3 {
            0 => PressureVariant::Paper,
            1 => PressureVariant::Buoyancy,
            _ => PressureVariant::FroudeKrylov,
        };
        // Motions large enough to emerge the ends and immerse the deck now and then.
        let (x3, x5) = (4.0 * (0.6 * t).sin(), 0.06 * (0.6 * t + 1.0).cos());
        let f = match variant {
            // Variant F with its per-run tables, in a two-component sea.
            PressureVariant::FroudeKrylov => {
                ws.restoring_force_at(Pose::new(x3, x5, &sea, t), variant, Lookup::Tables(&tables))
            }
            _ => ws.restoring_force(x3, x5, &wave, t, variant),
        };
        acc += f.heave + f.pitch + f.wetted_volume + f.emerged_sections as f64;
    }
    let elapsed = start.elapsed();
    COUNTING.with(|c| c.set(false));
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    println!(
        "restoring_force (P, B, F with 2 components, in turn): {} calls, 41 stations: {:.1} ns per call ({:.2} ns per station); allocations during the loop: {}; checksum {acc:.3e}",
        n,
        elapsed.as_nanos() as f64 / n as f64,
        elapsed.as_nanos() as f64 / n as f64 / 41.0,
        after - before
    );
    assert!(acc.is_finite());
    assert_eq!(after - before, 0);
    // The counter itself works: building the tables allocates.
    COUNTING.with(|c| c.set(true));
    let other = WettedSurface::new(&hull, 1.0).unwrap();
    COUNTING.with(|c| c.set(false));
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > after && other.station_count() == 41);
}
