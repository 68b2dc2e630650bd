//! Reading user files with bounds, and the hulls built into the binary.
//!
//! Every input file (hull TOML, offsets CSV, form parameters, sweep CSVs to merge) is read
//! through [`read_text`]: it must be a regular file (not a directory, device or FIFO: `/dev/zero`
//! is refused before a byte is read), at most [`MAX_INPUT_BYTES`] long, and UTF-8. Text from a
//! file that is echoed in a message is cut to [`MAX_ECHO_CHARS`] characters and its control
//! characters escaped ([`echo`]), so a 50 MB one-line file gives a one-line message and an ANSI
//! escape in a hull name never reaches the terminal raw.
//!
//! `--hull NAME` resolves, in this order: a file `NAME` on disk (a file always wins); else, when
//! `NAME` has no directory part, a shipped hull `NAME` or `NAME.toml` from [`SHIPPED`] (the files
//! of the repository's `hulls/`, compiled in), so `shipsim simulate --hull tanker.toml` works
//! in any directory. `shipsim hull list` prints them.

use std::io::Read as _;
use std::path::{Path, PathBuf};

use crate::error::{CliError, CliResult};

/// Largest input file accepted \[bytes\] (16 MiB; the largest shipped hull is about 30 kB).
pub const MAX_INPUT_BYTES: u64 = 16 * 1024 * 1024;

/// Longest piece of file text quoted in a message \[characters\].
pub const MAX_ECHO_CHARS: usize = 120;

/// The shipped hulls: (name, file name, TOML text), compiled in from `hulls/`.
pub const SHIPPED: [(&str, &str, &str); 6] = [
    (
        "tanker",
        "tanker.toml",
        include_str!("../../../hulls/tanker.toml"),
    ),
    (
        "containership",
        "containership.toml",
        include_str!("../../../hulls/containership.toml"),
    ),
    (
        "containership-real",
        "containership-real.toml",
        include_str!("../../../hulls/containership-real.toml"),
    ),
    (
        "s175",
        "s175.toml",
        include_str!("../../../hulls/s175.toml"),
    ),
    (
        "wigley1",
        "wigley1.toml",
        include_str!("../../../hulls/wigley1.toml"),
    ),
    (
        "wigley3",
        "wigley3.toml",
        include_str!("../../../hulls/wigley3.toml"),
    ),
];

/// `text` made safe to quote in a one-line message: control characters (including ANSI escape
/// sequences' ESC) escaped as `\u{..}`, newlines as `\n`, cut to [`MAX_ECHO_CHARS`] characters
/// with `…` and the full length when longer.
pub fn echo(text: &str) -> String {
    echo_n(text, MAX_ECHO_CHARS)
}

/// Longest library message passed through [`echo_message`] \[characters\] (it may quote a value
/// and still name file, line and field).
pub const MAX_MESSAGE_CHARS: usize = 400;

/// A whole message from a lower layer (which may quote file text), made safe like [`echo`] with
/// the longer bound [`MAX_MESSAGE_CHARS`].
pub fn echo_message(text: &str) -> String {
    echo_n(text, MAX_MESSAGE_CHARS)
}

fn echo_n(text: &str, max: usize) -> String {
    let total = text.chars().count();
    let mut out = String::new();
    for c in text.chars().take(max) {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    if total > max {
        out.push_str(&format!("… ({total} characters)"));
    }
    out
}

/// Reads the text file `path` given to `what` (an option such as `--hull`, or `merge input`),
/// within the bounds of the module docs. Every failure is bad input (exit code 2) naming the
/// option, the file and the limit.
pub fn read_text(what: &str, path: &Path) -> CliResult<String> {
    let option = what;
    let shown = echo(&path.display().to_string());
    let meta = std::fs::metadata(path).map_err(|e| {
        CliError::input(format!(
            "{option}: cannot read `{shown}`: {}",
            io_reason(&e)
        ))
    })?;
    if !meta.is_file() {
        let kind = if meta.is_dir() {
            "a directory"
        } else {
            "not a regular file (device, FIFO or socket)"
        };
        return Err(CliError::input(format!(
            "{option}: `{shown}` is {kind}; give a regular file"
        )));
    }
    if meta.len() > MAX_INPUT_BYTES {
        return Err(too_big(option, &shown, meta.len()));
    }
    let file = std::fs::File::open(path).map_err(|e| {
        CliError::input(format!(
            "{option}: cannot open `{shown}`: {}",
            io_reason(&e)
        ))
    })?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| {
            CliError::input(format!(
                "{option}: cannot read `{shown}`: {}",
                io_reason(&e)
            ))
        })?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(too_big(option, &shown, bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|e| {
        CliError::input(format!(
            "{option}: `{shown}` is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

fn too_big(option: &str, shown: &str, len: u64) -> CliError {
    CliError::input(format!(
        "{option}: `{shown}` has {len} bytes; the limit is {MAX_INPUT_BYTES} bytes (16 MiB)"
    ))
}

/// An I/O error's reason without the `(os error N)` noise where the kind says it.
pub fn io_reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file or directory".to_string(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        _ => e.to_string(),
    }
}

/// Where a hull's text came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum HullOrigin {
    /// A file on disk (the path as given).
    File(PathBuf),
    /// A hull built into the binary (its name, e.g. `tanker`).
    Shipped(&'static str),
}

/// A hull file's text and origin.
#[derive(Debug, Clone)]
pub struct HullSource {
    /// Where it came from.
    pub origin: HullOrigin,
    /// The TOML text.
    pub text: String,
}

impl HullSource {
    /// The name used in messages: the path as given, or `tanker.toml (built in)`.
    pub fn label(&self) -> String {
        match &self.origin {
            HullOrigin::File(p) => echo(&p.display().to_string()),
            HullOrigin::Shipped(name) => format!("{name}.toml (built in)"),
        }
    }

    /// The file name for attachments and metadata (`tanker.toml` for a shipped hull).
    pub fn file_name(&self) -> String {
        match &self.origin {
            HullOrigin::File(p) => p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| "hull.toml".to_string()),
            HullOrigin::Shipped(name) => format!("{name}.toml"),
        }
    }

    /// The file on disk, if any.
    pub fn path(&self) -> Option<&Path> {
        match &self.origin {
            HullOrigin::File(p) => Some(p),
            HullOrigin::Shipped(_) => None,
        }
    }
}

/// The shipped hull called `name` (`tanker` or `tanker.toml`), if any.
pub fn shipped(name: &str) -> Option<(&'static str, &'static str)> {
    let stem = name.strip_suffix(".toml").unwrap_or(name);
    SHIPPED
        .iter()
        .find(|(n, _, _)| *n == stem)
        .map(|(n, _, text)| (*n, *text))
}

/// Resolves `--{option} PATH` to a hull text (module docs: a file on disk wins, then a shipped
/// hull when `PATH` is a bare name).
pub fn hull_source(option: &str, path: &Path) -> CliResult<HullSource> {
    // `symlink_metadata` so that a dangling symlink counts as "a file is there".
    if std::fs::symlink_metadata(path).is_ok() {
        return Ok(HullSource {
            origin: HullOrigin::File(path.to_path_buf()),
            text: read_text(&format!("--{option}"), path)?,
        });
    }
    let bare = path.components().count() == 1 && path.parent() == Some(Path::new(""));
    if bare {
        if let Some((name, text)) = path.to_str().and_then(shipped) {
            return Ok(HullSource {
                origin: HullOrigin::Shipped(name),
                text: text.to_string(),
            });
        }
    }
    let names: Vec<&str> = SHIPPED.iter().map(|s| s.0).collect();
    Err(CliError::input(format!(
        "--{option}: `{}`: no such file, and not one of the built-in hulls ({}; see `shipsim hull list`)",
        echo(&path.display().to_string()),
        names.join(", ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn echo_escapes_and_cuts() {
        assert_eq!(echo("a\u{1b}[31mb"), "a\\u{1b}[31mb");
        let long = "x".repeat(500);
        let e = echo(&long);
        assert!(e.starts_with(&"x".repeat(MAX_ECHO_CHARS)));
        assert!(e.ends_with("(500 characters)"), "{e}");
    }

    #[test]
    fn shipped_names() {
        assert!(shipped("tanker").is_some());
        assert!(shipped("tanker.toml").is_some());
        assert!(shipped("tank").is_none());
        for (name, file, text) in SHIPPED {
            assert_eq!(file, format!("{name}.toml"));
            assert!(text.contains("[[station]]"), "{name}");
        }
    }
}
