//! Workspace-level validation tests of the `shipsim` package, one test binary with themed
//! modules: strip-theory coefficients and RAOs against published and computed references, the
//! retardation kernels of the ships and their state-space fits, time-domain runs (synthetic models with exact solutions and
//! the ships) and λ/L sweeps. Reference data are read from the repository's `validation/`
//! directory (see its README.md). The allocation-counting test stays a binary of its own
//! (`tests/timedomain_alloc.rs`): its counting global allocator must not see other tests' threads.

mod strip_common;

mod irregular_seas;
mod kernels_s175;
mod kernels_ships;
mod paper_claims;
mod rao_limits;
mod rao_s175_veres;
mod rao_wigley_journee;
mod state_space_ships;
mod strip_coefficients;
mod sweep_ships;
mod sweep_synthetic;
mod timedomain_irregular;
mod timedomain_ships;
mod timedomain_synthetic;
