//! The 2×2 complex equations of motion and heave/pitch transfer functions (THEORY §5).
//! OWNER: strip helper.
