//! Top-level error of the frequency-domain crate. Each module has its own typed error that carries
//! the offending values (file, station, point, field, value); this enum layers them.

/// Declares a layered error enum: every variant wraps one typed error, displayed transparently
/// and converted with `From` (`#[error(transparent)]` + `#[from]`), so the offending file, field
/// or value stays reachable by matching. The invoking crate must depend on `thiserror`.
///
/// Used for [`HydroError`] here and for the facade error of the `shipsim` crate.
#[doc(hidden)]
#[macro_export]
macro_rules! layered_error {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $( #[doc = $doc:expr] $variant:ident($ty:ty) ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, thiserror::Error)]
        $vis enum $name {
            $(
                #[doc = $doc]
                #[error(transparent)]
                $variant(#[from] $ty),
            )*
        }
    };
}

layered_error! {
    /// Any error of the frequency-domain pipeline.
    pub enum HydroError {
        /// Hull geometry or hull-file problem.
        Hull(crate::hull::HullError),
        /// Sectional (2-D) solver problem.
        Section(crate::section::SectionError),
        /// Strip-theory / response problem.
        Strip(crate::strip::StripError),
    }
}
