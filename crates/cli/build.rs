//! Records the git revision the program is built from as `SHIPSIM_GIT_REVISION` (shown by
//! `shipsim --version` and written into output provenance). Without git or outside a checkout
//! (a source tarball) the value is `git revision unknown`; the build never fails because of it.

use std::path::PathBuf;
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let s = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (!s.is_empty()).then_some(s)
}

fn main() {
    let revision = git(&["rev-parse", "--short=12", "HEAD"]);
    // Rebuild when HEAD moves: HEAD itself (branch switch) and the ref it points at.
    if let Some(dir) = git(&["rev-parse", "--absolute-git-dir"]) {
        let dir = PathBuf::from(dir);
        println!("cargo:rerun-if-changed={}", dir.join("HEAD").display());
        if let Some(r) = git(&["symbolic-ref", "-q", "HEAD"]) {
            let common = git(&["rev-parse", "--git-common-dir"])
                .map(PathBuf::from)
                .map(|c| {
                    if c.is_absolute() {
                        c
                    } else {
                        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(c)
                    }
                })
                .unwrap_or(dir.clone());
            // A path that does not exist would make cargo rerun this script on every build.
            for p in [common.join(&r), common.join("packed-refs")] {
                if p.exists() {
                    println!("cargo:rerun-if-changed={}", p.display());
                }
            }
        }
    }
    println!("cargo:rerun-if-changed=build.rs");
    let value = match revision {
        Some(r) => format!("git {r}"),
        None => "git revision unknown".to_string(),
    };
    println!("cargo:rustc-env=SHIPSIM_GIT_REVISION={value}");
}
