//! The `shipsim` command-line program as a library: a thin shell over `hydro-coeffs` and
//! `timesim`. Raw arguments are parsed by clap ([`cli`]), validated into ready configurations
//! ([`config`]), run by one module per command ([`commands`]), and their text returned to
//! `main`, which prints it. Exit codes: 0 success, 2 bad input (malformed file, SPEC or number;
//! also clap usage errors), 1 runtime failure.

pub mod cache;
pub mod cli;
pub mod commands;
pub mod config;
pub mod csv;
pub mod error;
pub mod figures;
pub mod files;
pub mod hull_bounds;
pub mod input;
pub mod limits;
pub mod mcap_out;
mod mcap_writer;
pub mod output;
pub mod plot;
pub mod provenance;
pub mod signals;
pub mod spec;
pub mod ui;

use crate::cli::{Cli, Command};
use crate::error::CliResult;

/// Program version with the git revision it was built from (`0.1.0 (git 1a2b3c4d5e6f)`, or
/// `(git revision unknown)` when built outside a git checkout).
pub const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (",
    env!("SHIPSIM_GIT_REVISION"),
    ")"
);

/// Runs one parsed command line; returns the text for standard output.
pub fn run(cli: Cli) -> CliResult<String> {
    ui::set_quiet(cli.quiet);
    commands::hull::set_allow_unstable(cli.allow_unstable_hull);
    match cli.command {
        Command::Merge(args) => commands::merge::run(&args.files),
        Command::Section(a) => commands::section::run(&a),
        Command::Hull(c) => commands::hull::run(&c),
        Command::Coeffs(a) => commands::coeffs::run(&a),
        Command::Rao(a) => commands::rao::run(&a),
        Command::Kernels(a) => commands::kernels::run(&a),
        Command::Simulate(a) => commands::simulate::run(&a),
        Command::Sweep(a) => commands::sweep::run(&a),
        Command::Plot(a) => commands::plot_mcap::run(&a),
    }
}
