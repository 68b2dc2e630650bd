//! Shared helpers of the hydro-coeffs integration tests.

use std::path::{Path, PathBuf};

/// Path of `name` in the repository's validation data directory (`validation/`, sources and
/// confidence of every file in its README.md).
pub fn validation(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../validation")
        .join(name)
}

/// The strip model of `hull` solving every section at every frequency
/// (`StripOptions::direct_solves`): the reference the frequency tables are checked against.
pub fn direct_solve_model(hull: &hydro_coeffs::hull::Hull) -> hydro_coeffs::strip::StripModel {
    let options = hydro_coeffs::strip::StripOptions {
        direct_solves: true,
        ..Default::default()
    };
    hydro_coeffs::strip::StripModel::new(hull, &options).expect("strip model")
}
