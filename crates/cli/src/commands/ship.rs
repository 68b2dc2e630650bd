//! Shared set-up of the hull-based commands: load the hull, resolve the speed, build the strip model.

use hydro_coeffs::hull::Hull;
use hydro_coeffs::section::FrequencyBand;
use hydro_coeffs::strip::StripModel;
use hydro_coeffs::waves::WaveFrequency;

use crate::cli::ShipArgs;
use crate::commands::hull::load_hull;
use crate::config;
use crate::error::{Classify, CliResult};
use crate::input::HullSource;

/// A loaded hull with its strip-theory model and the resolved forward speed.
pub struct Ship {
    /// Where the hull came from (file or built in) and its text.
    pub source: HullSource,
    /// Strip-theory model (owns the hull).
    pub strip: StripModel,
    /// Forward speed U [m/s] (from `--speed-knots` or the hull file).
    pub speed: f64,
}

impl Ship {
    /// Loads the hull (bad input on any file problem) and builds the full-range strip model.
    pub fn load(args: &ShipArgs) -> CliResult<Ship> {
        Self::load_checked(args, |_, _| Ok(None))
    }

    /// As [`Ship::load`], running `check(hull, speed)` before the model is built (so that a
    /// rejected request costs no section solve). `check` returns the encounter-frequency band
    /// the command will ask for, if it knows it: the model is then band-limited (cheaper
    /// tables; a frequency outside the band is solved directly, see
    /// [`StripOptions::band`](hydro_coeffs::strip::StripOptions::band)).
    pub fn load_checked(
        args: &ShipArgs,
        check: impl FnOnce(&Hull, f64) -> CliResult<Option<FrequencyBand>>,
    ) -> CliResult<Ship> {
        let (hull, source) = load_hull("hull", &args.hull)?;
        let speed = config::speed(args.speed_knots, hull.speed)?;
        let band = check(&hull, speed)?;
        let strip = crate::cache::cached_strip_model(&hull, &source, args, band)
            .input_err(|| format!("{}: strip-theory model of the hull", source.label()))?;
        Ok(Ship {
            source,
            strip,
            speed,
        })
    }

    /// The band-limited model's band for a command on `hull` that will ask for exactly the
    /// encounter frequencies `omega_e` [rad/s]:
    /// [`StripOptions::band_for`](hydro_coeffs::strip::StripOptions::band_for) (`None`, the
    /// full-range model, when the band reaches the asymptotic branch).
    pub fn encounter_band(hull: &Hull, omega_e: &[f64]) -> CliResult<Option<FrequencyBand>> {
        hydro_coeffs::strip::StripOptions::band_for(hull, omega_e)
            .input_err(|| "encounter frequencies".to_string())
    }

    /// The hull.
    pub fn hull(&self) -> &Hull {
        self.strip.hull()
    }

    /// Wave frequency ω0 [rad/s] of a deep-water wave of length `lambda_over_l`·Lpp.
    pub fn omega0(&self, lambda_over_l: f64) -> f64 {
        let hull = self.hull();
        WaveFrequency::LengthRatio(lambda_over_l).omega0(hull.lpp, hull.g)
    }
}
