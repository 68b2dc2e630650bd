//! Shared helpers of the hydro-coeffs integration tests.

use std::path::{Path, PathBuf};

/// Path of `name` in the repository's validation data directory (`validation/`, sources and
/// confidence of every file in its README.md).
pub fn validation(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../validation")
        .join(name)
}
