//! The `shipsim` command-line program: a thin shell over hydro-coeffs and timesim.
fn main() {}
