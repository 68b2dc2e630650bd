//! One module per command; each returns its standard-output text or a classified error.

pub mod merge;
pub mod sweep;
