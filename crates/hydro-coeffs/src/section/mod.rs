//! Two-dimensional sectional hydrodynamics by Frank's close-fit pulsating-source method (THEORY §2).
//!
//! OWNER: section helper.

use thiserror::Error;

/// Errors of the sectional solver.
#[derive(Debug, Error)]
pub enum SectionError {
    /// Placeholder until the solver lands.
    #[error("invalid section: {0}")]
    Invalid(String),
}
