//! Parsing of value lists used on the command line and in sweeps: `A:B:N` (N values from A to B
//! inclusive), a comma-separated list, or `inf`. OWNER: cli helper.
