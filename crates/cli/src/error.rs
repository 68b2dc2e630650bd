//! Error classification for the command line: bad input (exit code 2) versus runtime failure
//! (exit code 1). Messages are built with `anyhow` context chains and name the file, line or
//! station, field and value wherever the failing layer knows them.

use std::fmt::Display;

/// How a failure maps to the process exit code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The user's input is wrong (malformed file, bad SPEC, bad number): exit code 2.
    Input,
    /// Valid input, but the computation or I/O failed: exit code 1.
    Runtime,
}

impl ErrorKind {
    /// The process exit code of this kind of failure.
    pub fn exit_code(self) -> u8 {
        match self {
            ErrorKind::Input => 2,
            ErrorKind::Runtime => 1,
        }
    }
}

/// A classified failure of one command.
#[derive(Debug)]
pub struct CliError {
    /// Input or runtime failure.
    pub kind: ErrorKind,
    /// The message chain (outermost context first).
    pub error: anyhow::Error,
}

impl CliError {
    /// A bad-input error (exit code 2) with the given message.
    pub fn input(message: impl Display) -> Self {
        CliError {
            kind: ErrorKind::Input,
            error: anyhow::anyhow!("{message}"),
        }
    }

    /// A runtime error (exit code 1) with the given message.
    pub fn runtime(message: impl Display) -> Self {
        CliError {
            kind: ErrorKind::Runtime,
            error: anyhow::anyhow!("{message}"),
        }
    }
}

/// Result of a command.
pub type CliResult<T> = Result<T, CliError>;

/// Classifies any error as bad input or runtime failure, adding a context line.
pub trait Classify<T> {
    /// The error is the user's input: exit code 2; `context` is prepended to the message.
    fn input_err(self, context: impl FnOnce() -> String) -> CliResult<T>;
    /// The error is a runtime failure: exit code 1; `context` is prepended to the message.
    fn runtime_err(self, context: impl FnOnce() -> String) -> CliResult<T>;
}

impl<T, E> Classify<T> for Result<T, E>
where
    E: std::error::Error + Send + Sync + 'static,
{
    fn input_err(self, context: impl FnOnce() -> String) -> CliResult<T> {
        self.map_err(|e| CliError {
            kind: ErrorKind::Input,
            error: anyhow::Error::new(e).context(context()),
        })
    }

    fn runtime_err(self, context: impl FnOnce() -> String) -> CliResult<T> {
        self.map_err(|e| CliError {
            kind: ErrorKind::Runtime,
            error: anyhow::Error::new(e).context(context()),
        })
    }
}
