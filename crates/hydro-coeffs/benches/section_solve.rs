//! Placeholder; the section helper writes the real benchmark.
fn main() {}
