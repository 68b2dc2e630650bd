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
    /// Stopped by the signal with this number: exit code 128 + signal (the shell convention).
    Signal(i32),
}

impl ErrorKind {
    /// The process exit code of this kind of failure.
    pub fn exit_code(self) -> u8 {
        match self {
            ErrorKind::Input => 2,
            ErrorKind::Runtime => 1,
            ErrorKind::Signal(s) => (128 + s.clamp(1, 127)) as u8,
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
    /// Results computed before the failure, printed on standard output before the error is
    /// reported (so a late failure never loses what was promised on stdout).
    pub output: Option<String>,
}

impl CliError {
    /// A bad-input error (exit code 2) with the given message.
    pub fn input(message: impl Display) -> Self {
        CliError {
            kind: ErrorKind::Input,
            error: anyhow::anyhow!("{message}"),
            output: None,
        }
    }

    /// A runtime error (exit code 1) with the given message.
    pub fn runtime(message: impl Display) -> Self {
        CliError {
            kind: ErrorKind::Runtime,
            error: anyhow::anyhow!("{message}"),
            output: None,
        }
    }

    /// A run stopped by signal `signal` (exit code 128 + signal).
    pub fn signal(signal: i32, message: impl Display) -> Self {
        CliError {
            kind: ErrorKind::Signal(signal),
            error: anyhow::anyhow!("{message}"),
            output: None,
        }
    }

    /// The same error, carrying `text` for standard output (results computed before it).
    pub fn with_output(mut self, text: String) -> Self {
        self.output = Some(text);
        self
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
            output: None,
        })
    }

    fn runtime_err(self, context: impl FnOnce() -> String) -> CliResult<T> {
        self.map_err(|e| CliError {
            kind: ErrorKind::Runtime,
            error: anyhow::Error::new(e).context(context()),
            output: None,
        })
    }
}

/// Rewrites every decimal number with more than 17 digits in `text` (what `{}` prints for, e.g.,
/// 1e308) in compact scientific form, so messages stay short and readable.
pub fn compact_numbers(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        let starts_number = bytes[i].is_ascii_digit()
            && (i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_'));
        if !starts_number {
            let c = text[i..].chars().next().unwrap_or(' ');
            out.push(c);
            i += c.len_utf8();
            continue;
        }
        let mut j = i;
        while j < bytes.len() && (bytes[j].is_ascii_digit() || bytes[j] == b'.') {
            j += 1;
        }
        let token = &text[i..j];
        let digits = token.bytes().filter(u8::is_ascii_digit).count();
        match token.parse::<f64>() {
            Ok(v) if digits > 17 => out.push_str(&format!("{v:e}")),
            _ => out.push_str(token),
        }
        i = j;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_become_scientific() {
        let big = format!("value {} and -{} ok 12.5", 1e308, 2.5e40);
        assert_eq!(compact_numbers(&big), "value 1e308 and -2.5e40 ok 12.5");
        assert_eq!(
            compact_numbers("x1234567890123456789y"),
            "x1234567890123456789y"
        );
        assert_eq!(compact_numbers("t = 0.000000000000000000001"), "t = 1e-21");
    }
}
