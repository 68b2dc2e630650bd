//! Integration tests of `timesim`, one test binary with themed modules: hydrostatics over the
//! instantaneous wetted surface (box, waves, linearisation, hulls, allocation-free evaluation) and
//! the retardation kernels against analytic cases. The counting global allocator of
//! `hydrostatics_alloc` is installed for the whole binary but counts only on the thread that
//! switches it on, so the other tests running in parallel do not disturb it.

mod hydrostatics_support;

mod hydrostatics_alloc;
mod hydrostatics_box;
mod hydrostatics_froude_krylov;
mod hydrostatics_hermite;
mod hydrostatics_hulls;
mod hydrostatics_linearisation;
mod hydrostatics_waves;
mod kernels_analytic;
