//! Head-wave exciting forces: Froude–Krylov plus diffraction by Haskind–Newman with the STF speed
//! correction (THEORY §4). OWNER: strip helper.
