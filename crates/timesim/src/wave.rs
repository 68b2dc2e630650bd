//! Incident head waves in the ship frame: regular and irregular (THEORY §1, §9). OWNER: simulation helper.

/// An incident wave elevation field in the ship-fixed frame moving with the ship.
pub trait WaveField: Send + Sync {
    /// Elevation ζ [m] at longitudinal position `x` [m, relative to O, positive forward] and time `t` [s].
    fn elevation(&self, x: f64, t: f64) -> f64;
}
