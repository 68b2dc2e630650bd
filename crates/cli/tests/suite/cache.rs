//! The model cache (`--cache-dir`, `--no-cache`): a hit reproduces the output, one edited byte of
//! the hull gives a new entry (rebuild), a corrupt or truncated entry is rebuilt and replaced,
//! two concurrent runs on an empty cache both succeed with identical output. Every run uses a
//! temporary cache directory, never the user's.

use crate::common::*;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

fn entries(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .map(|r| r.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.sort();
    v
}

fn coeffs(hull: &Path, cache: &Path) -> Run {
    shipsim(&[
        "coeffs",
        "--hull",
        hull.to_str().unwrap(),
        "--omega",
        "0.3:1.5:5",
        "--cache-dir",
        cache.to_str().unwrap(),
    ])
    .ok()
}

fn setup(name: &str) -> (tempfile::TempDir, PathBuf, PathBuf) {
    let tmp = tempfile::tempdir().unwrap();
    let hull = tmp.path().join(format!("{name}.toml"));
    fs::copy(workspace_root().join("hulls/s175.toml"), &hull).unwrap();
    let cache = tmp.path().join("cache");
    (tmp, hull, cache)
}

#[test]
fn hit_reproduces_and_one_edited_byte_rebuilds() {
    let (_tmp, hull, cache) = setup("edit");
    let first = coeffs(&hull, &cache);
    let e1 = entries(&cache);
    assert_eq!(e1.len(), 1, "one entry after the first run: {e1:?}");
    let stored = fs::read(&e1[0]).unwrap();
    let second = coeffs(&hull, &cache);
    assert_eq!(
        first.stdout, second.stdout,
        "a cache hit changes the output"
    );
    assert_eq!(fs::read(&e1[0]).unwrap(), stored, "a hit rewrote the entry");
    // One byte of the hull file: a trailing space on the first line (the model is unchanged,
    // but the key is the file's content, so this is a new entry).
    let mut text = fs::read(&hull).unwrap();
    let nl = text.iter().position(|&b| b == b'\n').unwrap();
    text.insert(nl, b' ');
    fs::write(&hull, &text).unwrap();
    let third = coeffs(&hull, &cache);
    assert_eq!(entries(&cache).len(), 2, "an edited byte did not rebuild");
    assert_eq!(first.stdout, third.stdout);
    println!("cache entry {} bytes; edit → second entry", stored.len());
}

#[test]
fn corrupt_or_truncated_entry_is_rebuilt() {
    let (_tmp, hull, cache) = setup("corrupt");
    let first = coeffs(&hull, &cache);
    let entry = entries(&cache).remove(0);
    let good = fs::read(&entry).unwrap();
    // One flipped byte in the payload, then a truncated file, then garbage.
    let mut flipped = good.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x01;
    let bad: [Vec<u8>; 3] = [
        flipped,
        good[..good.len() / 3].to_vec(),
        b"not a cache".to_vec(),
    ];
    for b in bad {
        fs::write(&entry, &b).unwrap();
        let again = coeffs(&hull, &cache);
        assert_eq!(again.stdout, first.stdout, "output from a corrupt entry");
        assert_eq!(
            fs::read(&entry).unwrap(),
            good,
            "the corrupt entry was not rebuilt and replaced"
        );
    }
}

#[test]
fn no_cache_writes_nothing() {
    let (_tmp, hull, cache) = setup("nocache");
    let run = shipsim(&[
        "coeffs",
        "--hull",
        hull.to_str().unwrap(),
        "--omega",
        "0.5",
        "--cache-dir",
        cache.to_str().unwrap(),
        "--no-cache",
    ])
    .ok();
    assert!(!run.stdout.is_empty());
    assert!(entries(&cache).is_empty());
}

#[test]
fn concurrent_runs_on_an_empty_cache() {
    let (_tmp, hull, cache) = setup("concurrent");
    let spawn = || {
        Command::new(env!("CARGO_BIN_EXE_shipsim"))
            .args([
                "rao",
                "--hull",
                hull.to_str().unwrap(),
                "--lambda",
                "0.5:2.5:5",
                "--cache-dir",
                cache.to_str().unwrap(),
            ])
            .env("RAYON_NUM_THREADS", "1")
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("start shipsim")
    };
    let (a, b) = (spawn(), spawn());
    let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
    for o in [&a, &b] {
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert_eq!(a.stdout, b.stdout, "concurrent runs differ");
    let e = entries(&cache);
    assert_eq!(
        e.len(),
        1,
        "one complete entry, no temporary files left: {e:?}"
    );
    // And the entry they left is valid: a third run reproduces the output from it.
    let c = shipsim(&[
        "rao",
        "--hull",
        hull.to_str().unwrap(),
        "--lambda",
        "0.5:2.5:5",
        "--cache-dir",
        cache.to_str().unwrap(),
    ])
    .ok();
    assert_eq!(c.stdout.as_bytes(), a.stdout.as_slice());
}

#[test]
fn frequency_domain_and_time_domain_runs_keep_separate_entries() {
    // `rao` builds band-limited tables over its encounter frequencies, `kernels` (time domain)
    // full-range ones: two entries, neither read by the other command; each command's second
    // run is a hit that reproduces its output and adds no entry.
    let (_tmp, hull, cache) = setup("band");
    let run = |cmd: &[&str]| {
        let mut args = cmd.to_vec();
        args.extend(["--hull", hull.to_str().unwrap()]);
        args.extend(["--cache-dir", cache.to_str().unwrap()]);
        shipsim(&args).ok().stdout
    };
    let rao = ["rao", "--lambda", "0.5:2.5:5"];
    let kernels = ["kernels"];
    let first_rao = run(&rao);
    assert_eq!(entries(&cache).len(), 1);
    let first_kernels = run(&kernels);
    assert_eq!(
        entries(&cache).len(),
        2,
        "kernels reused the rao (band) entry"
    );
    assert_eq!(run(&rao), first_rao);
    assert_eq!(run(&kernels), first_kernels);
    assert_eq!(entries(&cache).len(), 2);
    // Another wavelength range (another band) is another entry.
    run(&["rao", "--lambda", "0.3:1.0:3"]);
    assert_eq!(entries(&cache).len(), 3);
}
