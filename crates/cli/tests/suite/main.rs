//! Integration tests of the `shipsim` command-line program, one test binary with a module per
//! command; `common` runs the built binary and checks its output. Input files are in `tests/data/`.
//! The hostile-input corpus (`tests/hostile.rs`) stays a binary of its own: its peak-memory check
//! reads `getrusage(RUSAGE_CHILDREN)`, which must see only that test's child processes.

mod common;

mod cache;
mod figures;
mod frequency_domain;
mod hull;
mod kernels;
mod merge;
mod sea;
mod section;
mod simulate;
mod sweep;
