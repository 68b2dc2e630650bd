//! Integration tests of `hydro-coeffs`, one test binary with themed modules: the `e^Z E1(Z)`
//! function, the close-fit section solver (semicircle, other forms, input handling), the hull
//! (files, design, sections, hydrostatics, errors) and property tests on random hulls. Reference data are read from the repository's
//! `validation/` directory (see its README.md).

mod support;

mod hull_design;
mod hull_errors;
mod hull_files;
mod hull_hydrostatics;
mod hull_sections;
mod properties;
mod section_band;
mod section_e1;
mod section_forms;
mod section_input;
mod section_semicircle;
mod section_table;
