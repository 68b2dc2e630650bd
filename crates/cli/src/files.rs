//! Output files: checks made before a run starts, so a typo or a dangerous target fails in
//! milliseconds as bad input (exit code 2) and never after minutes of computing.
//!
//! An output path (`--out`, `--plot`) must
//! * lie in an existing directory;
//! * not be an existing non-regular file or a symbolic link (a device node, FIFO, directory or
//!   link is never replaced);
//! * not be one of the command's input files (the same file by device and inode, whatever the
//!   spelling of the path);
//! * have a file name of at most 255 bytes (the file-system limit).
//!
//! Files are created with mode 0666 masked by the process umask, as `touch` or a shell
//! redirection would.

use std::os::unix::fs::MetadataExt as _;
use std::path::Path;

use crate::error::{CliError, CliResult};
use crate::input::echo;

/// Longest file name accepted \[bytes\] (the limit of common Unix file systems).
pub const MAX_NAME_BYTES: usize = 255;

/// The directory an output path lies in (`.` for a bare name).
pub fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Checks output path `path` of option `--{option}` against the rules of the module docs;
/// `inputs` are the command's input files (paths as given; a non-existing one is skipped).
pub fn check_output(option: &str, path: &Path, inputs: &[&Path]) -> CliResult<()> {
    let shown = echo(&path.display().to_string());
    let name = path
        .file_name()
        .ok_or_else(|| CliError::input(format!("--{option}: `{shown}` does not name a file")))?;
    if name.len() > MAX_NAME_BYTES {
        return Err(CliError::input(format!(
            "--{option}: the file name of `{shown}` has {} bytes; the limit is {MAX_NAME_BYTES}",
            name.len()
        )));
    }
    let dir = parent_dir(path);
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => {
            return Err(CliError::input(format!(
                "--{option}: `{}` (the directory of `{shown}`) is not a directory",
                echo(&dir.display().to_string())
            )))
        }
        Err(_) => {
            return Err(CliError::input(format!(
                "--{option}: directory `{}` of `{shown}` does not exist",
                echo(&dir.display().to_string())
            )))
        }
    }
    let Ok(meta) = std::fs::symlink_metadata(path) else {
        return Ok(()); // a new file
    };
    if meta.file_type().is_symlink() {
        return Err(CliError::input(format!(
            "--{option}: `{shown}` is a symbolic link; refusing to replace it (give the target \
             path itself)"
        )));
    }
    if !meta.is_file() {
        return Err(CliError::input(format!(
            "--{option}: `{shown}` exists and is not a regular file (directory, device, FIFO or \
             socket); refusing to replace it"
        )));
    }
    for input in inputs {
        if let Ok(m) = std::fs::metadata(input) {
            if m.dev() == meta.dev() && m.ino() == meta.ino() {
                return Err(CliError::input(format!(
                    "--{option}: `{shown}` is the input file `{}`; refusing to overwrite an input",
                    echo(&input.display().to_string())
                )));
            }
        }
    }
    Ok(())
}

/// Permissions for a new output file: 0666, which `open(2)` masks with the umask.
pub fn new_file_permissions() -> std::fs::Permissions {
    use std::os::unix::fs::PermissionsExt as _;
    std::fs::Permissions::from_mode(0o666)
}
