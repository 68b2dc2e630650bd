//! The `shipsim` binary: parses the command line, runs it (see the `shipsim_cli` library), prints
//! the output, and maps failures to exit codes (2 bad input, 1 runtime failure, 128 + N stopped
//! by signal N).

use std::io::Write as _;
use std::process::ExitCode;

use clap::Parser as _;

fn main() -> ExitCode {
    let cli = shipsim_cli::cli::Cli::parse();
    match shipsim_cli::run(cli) {
        Ok(text) => write_stdout(&text),
        Err(e) => {
            if let Some(text) = &e.output {
                // Results computed before the failure: printed, then the failure is reported.
                let _ = write_stdout(text);
            }
            eprintln!(
                "error: {}",
                shipsim_cli::error::compact_numbers(&message_chain(&e.error))
            );
            ExitCode::from(e.kind.exit_code())
        }
    }
}

/// Writes the command's output; a closed pipe (`shipsim … | head`) is not an error.
fn write_stdout(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: writing standard output: {e}");
            ExitCode::from(1)
        }
    }
}

/// The error and its causes joined by `: `, skipping causes whose text an outer message already
/// contains (many library errors quote their source in their own message).
fn message_chain(error: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in error.chain() {
        let part = cause.to_string();
        if text.contains(&part) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&part);
    }
    text
}
