//! `shipsim merge`: joining sweep shards only when their provenance proves they are the complete,
//! non-overlapping shards of one sweep, with valid values; input errors name file, line, field.

use crate::common::*;

const HEADER: &str = "lambda_over_l,heave_pos,heave_neg,pitch_pos,pitch_neg,heave_rao,pitch_rao,\
                      heave_mean,pitch_mean,emergence_events,deck_immersion_events";

/// Provenance lines of shard `shard` of a sweep over `spec` with `cases` cases.
fn provenance(
    spec: &str,
    cases: usize,
    shard: &str,
    shard_cases: usize,
    hash: &str,
    steep: &str,
) -> String {
    format!(
        "# format = shipsim-sweep 1\n# program = shipsim test\n# hull = test\n# hull_file = t.toml\n\
         # hull_fnv1a64 = {hash}\n# speed_m_per_s = 5\n# wave_height = steepness {steep}\n\
         # hydrostatics = nonlinear\n# pressure = paper\n# dt_s = default\n# duration_s = default\n\
         # lambda_spec = {spec}\n# cases = {cases}\n# shard = {shard}\n# shard_cases = {shard_cases}\n"
    )
}

/// Shards K/3 of the sweep `0.5,1,1.5` (cases 0, 1, 2 → one per shard).
fn shards(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let rows = [
        "0.5,1,1,1,1,1,1,-0.5,0.25,3,0",
        "1,2,2,2,2,2,2.25,-0.5,0.25,3,0",
        "1.5,3,3,3,3,3,3,-0.5,0.25,3,0",
    ];
    (0..3)
        .map(|k| {
            let p = dir.join(format!("s{k}.csv"));
            let text = format!(
                "{}{HEADER}\n{}\n",
                provenance("0.5,1,1.5", 3, &format!("{k}/3"), 1, "00ff", "0.025"),
                rows[k]
            );
            std::fs::write(&p, text).unwrap();
            p
        })
        .collect()
}

fn merge(files: &[&std::path::Path]) -> Run {
    let mut args = vec!["merge".to_string()];
    args.extend(files.iter().map(|p| p.to_string_lossy().into_owned()));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    shipsim(&args)
}

#[test]
fn merge_sorts_rows_and_carries_the_unsharded_provenance() {
    let dir = tempfile::tempdir().unwrap();
    let s = shards(dir.path());
    let run = merge(&[&s[2], &s[0], &s[1]]).ok();
    assert_eq!(
        run.stdout,
        format!(
            "{}{HEADER}\n0.5,1,1,1,1,1,1,-0.5,0.25,3,0\n1,2,2,2,2,2,2.25,-0.5,0.25,3,0\n1.5,3,3,3,3,3,3,-0.5,0.25,3,0\n",
            provenance("0.5,1,1.5", 3, "0/1", 3, "00ff", "0.025")
        )
    );
}

#[test]
fn merge_refuses_incomplete_repeated_or_foreign_shards() {
    let dir = tempfile::tempdir().unwrap();
    let s = shards(dir.path());
    merge(&[&s[0], &s[1]]).fails_with(2, &["shard(s) 2/3 missing"]);
    merge(&[&s[0], &s[1], &s[2], &s[1]]).fails_with(2, &["s1.csv", "given twice"]);
    let write = |name: &str, text: String| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    // Another hull (hash), another steepness: not shards of one sweep.
    let other_hull = write(
        "h.csv",
        format!(
            "{}{HEADER}\n1.5,3,3,3,3,3,3,-0.5,0.25,3,0\n",
            provenance("0.5,1,1.5", 3, "2/3", 1, "abcd", "0.025")
        ),
    );
    merge(&[&s[0], &s[1], &other_hull])
        .fails_with(2, &["h.csv", "hull_fnv1a64", "`abcd`", "`00ff`"]);
    let other_steep = write(
        "w.csv",
        format!(
            "{}{HEADER}\n1.5,3,3,3,3,3,3,-0.5,0.25,3,0\n",
            provenance("0.5,1,1.5", 3, "2/3", 1, "00ff", "0.02")
        ),
    );
    merge(&[&s[0], &s[1], &other_steep]).fails_with(2, &["w.csv", "wave_height"]);
    // A repeated row, a missing row, a row of another shard.
    let repeated = write(
        "r.csv",
        format!(
            "{}{HEADER}\n1.5,3,3,3,3,3,3,-0.5,0.25,3,0\n1.5,3,3,3,3,3,3,-0.5,0.25,3,0\n",
            provenance("0.5,1,1.5", 3, "2/3", 1, "00ff", "0.025")
        ),
    );
    merge(&[&s[0], &s[1], &repeated]).fails_with(2, &["r.csv:18", "repeated"]);
    let empty = write(
        "e.csv",
        format!(
            "{}{HEADER}\n",
            provenance("0.5,1,1.5", 3, "2/3", 1, "00ff", "0.025")
        ),
    );
    merge(&[&s[0], &s[1], &empty]).fails_with(2, &["e.csv", "λ/L = 1.5", "missing"]);
    let foreign = write(
        "f.csv",
        format!(
            "{}{HEADER}\n1,2,2,2,2,2,2.25,-0.5,0.25,3,0\n",
            provenance("0.5,1,1.5", 3, "2/3", 1, "00ff", "0.025")
        ),
    );
    merge(&[&s[0], &s[1], &foreign])
        .fails_with(2, &["f.csv:17", "λ/L = 1", "not a case of shard 2/3"]);
    // No provenance at all.
    let bare = write("b.csv", format!("{HEADER}\n1,2,2,2,2,2,2,-0.5,0.25,3,0\n"));
    merge(&[&bare]).fails_with(2, &["b.csv", "no sweep provenance"]);
}

#[test]
fn merge_refuses_invalid_values() {
    let dir = tempfile::tempdir().unwrap();
    for (name, row, needle) in [
        ("nan.csv", "1,NaN,2,2,2,2,2,-0.5,0.25,3,0", "heave_pos"),
        ("inf.csv", "1,2,inf,2,2,2,2,-0.5,0.25,3,0", "heave_neg"),
        ("neg.csv", "-1,2,2,2,2,2,2,-0.5,0.25,3,0", "lambda_over_l"),
        ("negpeak.csv", "1,2,2,-2,2,2,2,-0.5,0.25,3,0", "pitch_pos"),
    ] {
        let p = dir.path().join(name);
        std::fs::write(
            &p,
            format!(
                "{}{HEADER}\n{row}\n",
                provenance("1", 1, "0/1", 1, "00ff", "0.025")
            ),
        )
        .unwrap();
        merge(&[&p]).fails_with(2, &[name, needle, "not a valid result"]);
    }
}

#[test]
fn merge_rejects_bad_header_and_rows() {
    let dir = tempfile::tempdir().unwrap();
    let p = provenance("1,1.2", 2, "0/1", 2, "00ff", "0.025");
    let bad_header = dir.path().join("h.csv");
    std::fs::write(&bad_header, format!("{p}lambda,heave\n1,2\n")).unwrap();
    shipsim(&["merge", bad_header.to_str().unwrap()]).fails_with(2, &["h.csv:16", "header"]);
    let bad_row = dir.path().join("r.csv");
    std::fs::write(
        &bad_row,
        format!("{p}{HEADER}\n1,2,2,2,2,2,2,-0.5,0.25,3,0\n1.2,2,x,2,2,2,2,-0.5,0.25,3,0\n"),
    )
    .unwrap();
    shipsim(&["merge", bad_row.to_str().unwrap()]).fails_with(2, &["r.csv:18", "heave_neg", "`x`"]);
    let short = dir.path().join("s.csv");
    std::fs::write(&short, format!("{p}{HEADER}\n1,2,2\n")).unwrap();
    shipsim(&["merge", short.to_str().unwrap()]).fails_with(2, &["s.csv:17", "3 fields"]);
    shipsim(&["merge", "/nonexistent/x.csv"]).fails_with(2, &["/nonexistent/x.csv"]);
}
