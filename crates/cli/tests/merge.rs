//! `shipsim merge`: joining sweep shards, and its input errors.

mod common;
use common::*;

const HEADER: &str = "lambda_over_l,heave_pos,heave_neg,pitch_pos,pitch_neg,heave_rao,pitch_rao";

#[test]
fn merge_sorts_rows_and_keeps_them_verbatim() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    std::fs::write(&a, format!("{HEADER}\n0.5,1,1,1,1,1,1\n1.5,3,3,3,3,3,3\n")).unwrap();
    std::fs::write(&b, format!("{HEADER}\n1,2,2,2,2,2,2.25\n")).unwrap();
    let run = shipsim(&["merge", a.to_str().unwrap(), b.to_str().unwrap()]).ok();
    assert_eq!(
        run.stdout,
        format!("{HEADER}\n0.5,1,1,1,1,1,1\n1,2,2,2,2,2,2.25\n1.5,3,3,3,3,3,3\n")
    );
}

#[test]
fn merge_rejects_bad_header_and_rows() {
    let dir = tempfile::tempdir().unwrap();
    let bad_header = dir.path().join("h.csv");
    std::fs::write(&bad_header, "lambda,heave\n1,2\n").unwrap();
    shipsim(&["merge", bad_header.to_str().unwrap()]).fails_with(2, &["h.csv:1", "header"]);
    let bad_row = dir.path().join("r.csv");
    std::fs::write(
        &bad_row,
        format!("{HEADER}\n1,2,2,2,2,2,2\n1.2,2,x,2,2,2,2\n"),
    )
    .unwrap();
    shipsim(&["merge", bad_row.to_str().unwrap()]).fails_with(2, &["r.csv:3", "heave_neg", "`x`"]);
    let short = dir.path().join("s.csv");
    std::fs::write(&short, format!("{HEADER}\n1,2,2\n")).unwrap();
    shipsim(&["merge", short.to_str().unwrap()]).fails_with(2, &["s.csv:2", "3 fields"]);
    shipsim(&["merge", "/nonexistent/x.csv"]).fails_with(2, &["/nonexistent/x.csv"]);
}
