//! Top-level error of the frequency-domain crate. Each module has its own typed error that carries
//! the offending values (file, station, point, field, value); this enum layers them.

use thiserror::Error;

/// Any error of the frequency-domain pipeline.
#[derive(Debug, Error)]
pub enum HydroError {
    /// Hull geometry or hull-file problem.
    #[error(transparent)]
    Hull(#[from] crate::hull::HullError),
    /// Sectional (2-D) solver problem.
    #[error(transparent)]
    Section(#[from] crate::section::SectionError),
    /// Strip-theory / response problem.
    #[error(transparent)]
    Strip(#[from] crate::strip::StripError),
}
