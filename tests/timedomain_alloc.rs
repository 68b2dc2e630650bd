//! Proof that the time-step loop allocates nothing: a counting global allocator wraps the system
//! allocator in this test binary, and an observer reads the counter at every step. Between the
//! first and the last observed step (the whole loop: RK4 stages, restoring force, excitation,
//! memory convolution over a 2,000-sample history, ring-buffer push, peak statistics, the growth
//! guard with the bow/stern relative-motion record (`timesim::validity`) and the
//! in-memory recorder, which reserves its storage in `begin`) the count must not change. The count
//! is kept per thread: the test harness's own threads allocate now and then while the run goes on
//! (seen as 4 stray allocations in about half the runs), and those are not the loop's.

use std::alloc::{GlobalAlloc, Layout, System};

use num_complex::Complex64 as C64;
use shipsim::timesim::model::{CumminsModel, ExcitationComponent, LinearRestoring, MemoryKernels};
use shipsim::timesim::nalgebra::Matrix2;
use std::ops::ControlFlow;

use shipsim::timesim::observe::{MemoryRecorder, Observer, ObserverError, StepSample};
use shipsim::timesim::validity::{EndMotion, MotionBounds, RunGuard};
use shipsim::timesim::wave::{RegularWave, Wave, WaveAmplitude};
use shipsim::timesim::{simulate, RunOptions};

struct Counting;
thread_local! {
    /// Allocations made by the current thread (const-initialised: reading it allocates nothing).
    static THREAD_ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        THREAD_ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        THREAD_ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[derive(Default)]
struct AllocProbe {
    first: Option<usize>,
    last: usize,
    steps: usize,
}

impl Observer for AllocProbe {
    fn observe(&mut self, _s: &StepSample) -> Result<ControlFlow<()>, ObserverError> {
        let n = THREAD_ALLOCATIONS.with(|c| c.get());
        if self.first.is_none() {
            self.first = Some(n);
        }
        self.last = n;
        self.steps += 1;
        Ok(ControlFlow::Continue(()))
    }
}

#[test]
fn time_step_loop_does_not_allocate() {
    let dt = 0.05;
    let n = 2000; // 100 s memory at 0.05 s
    let kv: Vec<Matrix2<f64>> = (0..n)
        .map(|j| Matrix2::new(0.6, -0.1, -0.1, 0.9) * (-0.05 * j as f64 * dt).exp())
        .collect();
    let kd: Vec<Matrix2<f64>> = (0..n)
        .map(|j| Matrix2::new(0.0, 0.3, -0.3, -0.05) * (-0.05 * j as f64 * dt).exp())
        .collect();
    let model = CumminsModel::new(
        Matrix2::new(1.0, 0.1, 0.1, 2.0),
        Matrix2::new(0.8, -0.05, -0.05, 1.5),
        Matrix2::new(0.0, 0.2, -0.2, 0.0),
        Matrix2::new(0.0, 0.0, 0.0, -0.2),
        MemoryKernels::from_samples(dt, &kv, &kd).unwrap(),
        Box::new(LinearRestoring {
            stiffness: Matrix2::new(4.0, 0.3, 0.3, 6.0),
            displaced_volume: 1.0,
            rho_g: 1.0,
        }),
        vec![ExcitationComponent {
            omega_e: 1.2,
            force: [C64::new(1.0, 0.3), C64::new(-0.4, 0.8)],
        }],
    )
    .unwrap();
    let wave = Wave::Regular(
        RegularWave::from_frequency(1.2, 0.0, 9.81, WaveAmplitude::Amplitude(1.0)).unwrap(),
    );
    let steps = 5000;
    let mut probe = AllocProbe::default();
    let mut rec = MemoryRecorder::default();
    let mut options = RunOptions::new(dt, steps);
    // Bounds far above this synthetic model's motion (order 1 m and rad, beyond the physical 30°
    // pitch cap): the check runs every step and never trips.
    options.guard = Some(RunGuard {
        bounds: MotionBounds {
            heave: 1e3,
            pitch: 1e3,
        },
        bow: EndMotion::new(10.0, 1.0, 1.0),
        stern: EndMotion::new(-10.0, 1.0, 1.0),
    });
    simulate(
        &model,
        &wave,
        &options,
        &mut [&mut rec as &mut dyn Observer, &mut probe],
    )
    .unwrap();
    let during = probe.last - probe.first.unwrap();
    println!(
        "allocations during {} observed steps (history {} samples): {during}",
        probe.steps,
        n - 1
    );
    assert_eq!(probe.steps, steps);
    assert_eq!(rec.samples.len(), steps);
    assert_eq!(during, 0);
    let summary = rec.summary.unwrap();
    assert!(
        summary.bow.unwrap().max_immersion.is_finite(),
        "the record ran"
    );
}
