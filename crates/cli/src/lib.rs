//! The `shipsim` command-line program as a library: a thin shell over `hydro-coeffs` and
//! `timesim`. Raw arguments are parsed by clap ([`cli`]), validated into ready configurations
//! ([`config`]), run by one module per command ([`commands`]), and their text returned to
//! `main`, which prints it. Exit codes: 0 success, 2 bad input (malformed file, SPEC or number;
//! also clap usage errors), 1 runtime failure.

pub mod cli;
pub mod commands;
pub mod config;
pub mod error;
pub mod mcap_out;
pub mod output;
pub mod plot;

use crate::cli::{Cli, Command};
use crate::error::CliResult;

/// Runs one parsed command line; returns the text for standard output.
pub fn run(cli: Cli) -> CliResult<String> {
    match cli.command {
        Command::Merge(args) => commands::merge::run(&args.files),
        Command::Section(a) => commands::section::run(&a),
        Command::Hull(c) => commands::hull::run(&c),
        Command::Coeffs(a) => commands::coeffs::run(&a),
        Command::Rao(a) => commands::rao::run(&a),
        Command::Kernels(a) => commands::kernels::run(&a),
        Command::Simulate(a) => commands::simulate::run(&a),
        Command::Sweep(a) => commands::sweep::run(&a),
    }
}
