//! One module per command; each returns its standard-output text or a classified error.

pub mod hull;
pub mod merge;
pub mod section;
pub mod sweep;
