//! Raw command-line arguments (clap derive). Nothing here is validated beyond clap's own number
//! parsing; [`crate::config`] turns these into ready, checked configurations.
// The doc comments below are clap's `--help` text, which prints them verbatim: unit brackets such
// as `[s]` stay unescaped there, so rustdoc must not read them as links.
#![allow(rustdoc::broken_intra_doc_links)]

use std::path::PathBuf;
use std::str::FromStr;

use clap::{Args, Parser, Subcommand, ValueEnum};

use timesim::hydrostatics::{HydrostaticsMode, PressureVariant};

use crate::output::Format;

/// shipsim — time-domain seakeeping: heave and pitch of a ship in head waves
/// (strip theory, Cummins equations, nonlinear hydrostatics over the wetted surface).
#[derive(Debug, Parser)]
#[command(
    name = "shipsim",
    version = crate::VERSION,
    about = "shipsim — time-domain seakeeping: heave and pitch of a ship in head waves",
    long_about = None
)]
pub struct Cli {
    /// No progress bars or warnings on standard error (errors are still reported).
    #[arg(long, short = 'q', global = true)]
    pub quiet: bool,
    /// Expert override: run a hull the loading check refuses (GM_L ≤ 0, mass above what the
    /// closed volume can carry, or G outside the hull); see docs/cli.md, "Loading check".
    #[arg(long, global = true)]
    pub allow_unstable_hull: bool,
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands of shipsim.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// 2-D heave added mass, damping and wave-amplitude ratio of one section (Frank close-fit).
    Section(SectionArgs),
    /// Hull files: hydrostatics, body plan, form generator.
    #[command(subcommand)]
    Hull(HullCommand),
    /// Strip-theory heave/pitch added mass and damping at encounter frequencies.
    Coeffs(CoeffsArgs),
    /// Frequency-domain heave and pitch transfer functions (RAOs) in head waves.
    Rao(RaoArgs),
    /// Retardation kernels and constant matrices of the time-domain radiation model.
    Kernels(KernelsArgs),
    /// One time-domain simulation in regular head waves; prints a steady-state summary.
    Simulate(SimulateArgs),
    /// Pseudo-transfer functions from time-domain runs over a range of λ/L, or (`--sea …
    /// --seeds A:B`) sea-state statistics of many seeds; parallel, shardable.
    Sweep(SweepArgs),
    /// Merge sharded `shipsim sweep --format csv` outputs (λ sweeps or seed batches) into the CSV
    /// of one unsharded run.
    Merge(MergeArgs),
    /// Draw heave and pitch time histories of a recorded run (`simulate --out RUN.mcap`).
    Plot(PlotArgs),
}

/// `shipsim plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// MCAP file written by `shipsim simulate --out`.
    #[arg(value_name = "RUN.mcap")]
    pub mcap: PathBuf,
    /// Output image; the extension (.png or .svg) selects the format.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Plot only the last S seconds of the run (default: all of it).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub window: Option<f64>,
}

/// `shipsim section`.
#[derive(Debug, Args)]
pub struct SectionArgs {
    /// Offsets CSV with header `y,z`: half-breadth and height (waterline z = 0), keel → waterline;
    /// points above z = 0 are clipped.
    #[arg(long, value_name = "FILE")]
    pub offsets: PathBuf,
    /// Frequencies ω [rad/s]: `A:B:N`, a comma-separated list, or `inf`.
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub omega: String,
    /// Water density ρ [kg/m³].
    #[arg(long, default_value_t = 1025.0, allow_negative_numbers = true)]
    pub rho: f64,
    /// Gravitational acceleration g [m/s²].
    #[arg(long, default_value_t = 9.81, allow_negative_numbers = true)]
    pub g: f64,
    /// Panels per half contour.
    #[arg(long, default_value_t = 32)]
    pub segments: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
}

/// `shipsim hull …`.
#[derive(Debug, Subcommand)]
pub enum HullCommand {
    /// List the hulls built into the program (usable as `--hull NAME` in any directory).
    List,
    /// Hydrostatics at the design draft, even keel (SI; lcb, lcf from midship, + forward).
    Info(HullInfoArgs),
    /// Draw the body plan (fore body right, aft body left, design waterline) as PNG or SVG.
    Plot(HullPlotArgs),
    /// Generate a hull file from form parameters (tanker / containership generator).
    Design(HullDesignArgs),
    /// Transform a hull's real lines to new main particulars (scale to L, B, T; shift the
    /// sectional-area curve to ∇ and LCB; docs/hull-format.md).
    Transform(HullTransformArgs),
}

/// `shipsim hull info`.
#[derive(Debug, Args)]
pub struct HullInfoArgs {
    /// Hull TOML file, or the name of a built-in hull (`shipsim hull list`).
    #[arg(long, value_name = "FILE")]
    pub hull: PathBuf,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `shipsim hull plot`.
#[derive(Debug, Args)]
pub struct HullPlotArgs {
    /// Hull TOML file, or the name of a built-in hull (`shipsim hull list`).
    #[arg(long, value_name = "FILE")]
    pub hull: PathBuf,
    /// Output image; the extension (.png or .svg) selects the format.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// `shipsim hull design`.
#[derive(Debug, Args)]
pub struct HullDesignArgs {
    /// Form-parameter TOML file.
    #[arg(long, value_name = "FILE")]
    pub params: PathBuf,
    /// Hull TOML file to write.
    #[arg(long, value_name = "HULL.toml")]
    pub out: PathBuf,
}

/// `shipsim hull transform`.
#[derive(Debug, Args)]
pub struct HullTransformArgs {
    /// Source hull TOML file with real lines (or a built-in hull name, e.g. `s175`).
    #[arg(long, value_name = "FILE")]
    pub from: PathBuf,
    /// Transformation-parameter TOML file (target L, B, T, depth, ∇, LCB, mass properties).
    #[arg(long, value_name = "FILE")]
    pub params: PathBuf,
    /// Hull TOML file to write.
    #[arg(long, value_name = "HULL.toml")]
    pub out: PathBuf,
}

/// Hull and speed selection shared by the hull-based commands.
#[derive(Debug, Args)]
pub struct ShipArgs {
    /// Hull TOML file, or the name of a built-in hull (`tanker`, `tanker.toml`, …; a file on
    /// disk of that name wins; see `shipsim hull list`).
    #[arg(long, value_name = "FILE")]
    pub hull: PathBuf,
    /// Forward speed [knots]; defaults to the hull file's speed. 0 is allowed.
    #[arg(long, value_name = "U", allow_negative_numbers = true)]
    pub speed_knots: Option<f64>,
    /// Directory of the model cache (default `$SHIPSIM_CACHE_DIR`, else
    /// `$XDG_CACHE_HOME/shipsim`, else `~/.cache/shipsim`). The cache keeps every section solve
    /// of a hull, keyed by the hull file's content, the model options and the program version;
    /// `rao` and `coeffs` tabulate only the band of their encounter frequencies, one entry per
    /// band.
    #[arg(long, value_name = "DIR")]
    pub cache_dir: Option<PathBuf>,
    /// Build the model without reading or writing the cache (also `SHIPSIM_NO_CACHE=1`).
    #[arg(long)]
    pub no_cache: bool,
}

/// `shipsim coeffs`: the table over encounter frequencies.
pub type CoeffsArgs = TableArgs<EncounterFrequencies>;

/// `shipsim rao`: the table over wave lengths.
pub type RaoArgs = TableArgs<WaveLengths>;

/// The sweep axis of a [`TableArgs`] command: its option, default and help texts.
pub trait TableAxis {
    /// Long option naming the axis values, e.g. `omega` for `--omega`.
    const LONG: &'static str;
    /// Default value of the option (an `A:B:N` spec).
    const DEFAULT: &'static str;
    /// Help of the axis option.
    const HELP: &'static str;
    /// Help of `--plot`: what the figure shows.
    const PLOT_HELP: &'static str;
}

/// The axis of `shipsim coeffs`: encounter frequencies ω_e \[rad/s\].
#[derive(Debug, Clone, Copy)]
pub struct EncounterFrequencies;

/// The axis of `shipsim rao`: wave lengths λ/Lpp.
#[derive(Debug, Clone, Copy)]
pub struct WaveLengths;

impl TableAxis for EncounterFrequencies {
    const LONG: &'static str = "omega";
    const DEFAULT: &'static str = "0.2:2.0:37";
    const HELP: &'static str = "Encounter frequencies ω_e [rad/s]: `A:B:N` or a list";
    const PLOT_HELP: &'static str = "Also draw the non-dimensional damping B33/(M√(g/L)), \
        B55/(M L²√(g/L)), B35, B53/(M L√(g/L)) against ω_e (the paper's Figs 2–3; PNG or SVG by \
        extension)";
}

impl TableAxis for WaveLengths {
    const LONG: &'static str = "lambda";
    const DEFAULT: &'static str = "0.5:3.0:26";
    const HELP: &'static str = "Wave lengths λ/Lpp: `A:B:N` or a list";
    const PLOT_HELP: &'static str =
        "Also draw heave and pitch RAOs against λ/L (PNG or SVG by extension)";
}

/// A frequency-domain table over one sweep axis `A` (`shipsim coeffs`, `shipsim rao`).
#[derive(Debug, Args)]
pub struct TableArgs<A: TableAxis> {
    /// Hull and speed.
    #[command(flatten)]
    pub ship: ShipArgs,
    /// The axis values (`--omega` or `--lambda`): `A:B:N` or a list.
    #[arg(
        long = A::LONG,
        value_name = "SPEC",
        default_value = A::DEFAULT,
        allow_hyphen_values = true,
        help = A::HELP
    )]
    pub axis: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Also draw the table (PNG or SVG by extension).
    #[arg(long, value_name = "FILE", help = A::PLOT_HELP)]
    pub plot: Option<PathBuf>,
    /// The axis type (no option of its own).
    #[arg(skip)]
    axis_type: std::marker::PhantomData<A>,
}

/// `shipsim kernels`.
#[derive(Debug, Args)]
pub struct KernelsArgs {
    /// Hull and speed.
    #[command(flatten)]
    pub ship: ShipArgs,
    /// Kernel sampling step [s]; default 0.1 s · min(1, √(Lpp/100 m)).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Output format (JSON also carries A∞, B∞ and C^R).
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Also draw the retardation functions K33/(M g/L), K55/(M g L), K35, K53/(M g) over the
    /// first 40 s (the paper's Figs 4–5; PNG or SVG by extension).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

/// Wave height selection shared by `simulate` and `sweep`.
#[derive(Debug, Args)]
pub struct WaveArgs {
    /// Wave steepness H/λ, as a fraction `1/40` or a number `0.025` (default 1/40).
    #[arg(
        long,
        value_name = "H/λ",
        conflicts_with = "amplitude",
        allow_hyphen_values = true
    )]
    pub steepness: Option<String>,
    /// Wave amplitude ζa [m] (instead of the steepness); 0 = still water.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub amplitude: Option<f64>,
}

/// How a run is modelled and stepped, shared by `simulate` and `sweep` (a sweep applies it to
/// each of its runs).
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Hydrostatics model: `linear` (restoring C·x) or `nonlinear` (hydrostatic pressure over
    /// the instantaneous wetted surface, the paper's model).
    #[arg(long, value_name = "MODE", default_value_t = HydrostaticsMode::Nonlinear,
          value_parser = HydrostaticsMode::from_str)]
    pub hydrostatics: HydrostaticsMode,
    /// Pressure split of the nonlinear hydrostatics (docs/theory.md §7.3–7.4) [default:
    /// froude-krylov]: `froude-krylov` (Variant F: the Wheeler-stretched incident pressure over
    /// the wetted hull up to the wave profile, excitation = linear diffraction only), `buoyancy`
    /// (Variant B: buoyancy under the profile, Froude–Krylov reduced by its long-wave part) or
    /// `paper` (Variant P: pressure up to the wave profile with the lid term, full Froude–Krylov +
    /// diffraction excitation). An input error with `--hydrostatics linear`.
    #[arg(long, value_name = "VARIANT", value_parser = PressureVariant::from_str)]
    pub pressure: Option<PressureVariant>,
    /// Memory model of the radiation force (docs/theory.md §6.3).
    #[arg(long, value_enum, default_value_t = RadiationArg::Convolution)]
    pub radiation: RadiationArg,
    /// Simulated duration [s] (of each run, in a sweep); default 30 encounter periods (regular)
    /// or 3 h (sea state).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Time step [s] (of each run, in a sweep); default from the encounter period.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub dt: Option<f64>,
}

/// `shipsim simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Hull and speed.
    #[command(flatten)]
    pub ship: ShipArgs,
    /// Wave length over ship length λ/Lpp of a regular wave (or give `--sea`).
    #[arg(
        long,
        value_name = "λ/L",
        allow_negative_numbers = true,
        required_unless_present = "sea",
        conflicts_with = "sea"
    )]
    pub lambda: Option<f64>,
    /// Wave height.
    #[command(flatten)]
    pub wave: WaveArgs,
    /// Write the time series to an MCAP file while running (channels /heave, /pitch,
    /// /wetted_volume, /state, /wave_elevation_midship, /wave_elevation_bow: `ros1` messages of
    /// float64 fields with `ros1msg` schemas, which Foxglove plots; layout in docs/cli.md).
    #[arg(long, value_name = "FILE.mcap")]
    pub out: Option<PathBuf>,
    /// Irregular head sea instead of a regular wave.
    #[command(flatten)]
    pub sea: SeaArgs,
    /// Print the summary as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Hydrostatics, radiation model, duration and step.
    #[command(flatten)]
    pub run: RunArgs,
    /// Draw heave and pitch time histories (PNG or SVG by extension). Regular waves with
    /// nonlinear hydrostatics: the linear run with the same settings is computed too and overlaid
    /// (the paper's Figs 6–13); irregular seas: the run with the wave elevation at O.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Length of the plotted stretch [s]: regular waves the last S seconds (default: the whole
    /// run), irregular seas S seconds from the end of the discarded ramp (default 300).
    #[arg(
        requires = "plot",
        long,
        value_name = "S",
        allow_negative_numbers = true
    )]
    pub plot_window: Option<f64>,
}

/// Spectrum of an irregular sea (docs/theory.md §9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SeaKind {
    /// JONSWAP (Hs, Tp, γ, σ_a, σ_b; defaults 3.3, 0.07, 0.09).
    Jonswap,
    /// Pierson–Moskowitz (Hs, Tp).
    Pm,
    /// ITTC / Bretschneider (Hs, T1).
    Ittc,
}

/// Declares [`SpectrumArgs`] with its numeric spectrum parameters written once, one line each
/// (flag field, value name, help), and [`SpectrumArgs::parameters`] listing them, so the checks
/// that refuse a parameter (without `--sea`, or not of the chosen spectrum) walk one table.
macro_rules! spectrum_args {
    ($($(#[$doc:meta])* $field:ident: $flag:literal, $value:literal;)*) => {
        /// Spectrum of an irregular sea, shared by `simulate --sea` and `sweep --sea`.
        /// Every spectrum parameter requires `--sea`.
        #[derive(Debug, Args)]
        #[group(requires = "sea", multiple = true)]
        pub struct SpectrumArgs {
            /// Irregular long-crested head sea with this spectrum (instead of `--lambda`); started
            /// from rest with a tanh ramp of 3 peak encounter periods, statistics after 3 ramp
            /// times.
            #[arg(long, value_enum, value_name = "SPECTRUM",
                  conflicts_with_all = ["steepness", "amplitude", "lambda"])]
            pub sea: Option<SeaKind>,
            $($(#[$doc])* #[arg(long = $flag, value_name = $value, allow_negative_numbers = true)]
            pub $field: Option<f64>,)*
            /// Number of wave components (random frequencies within unequal bins over
            /// [0.5, 3]·ωp; 200 keep the record from repeating within 3 h and resolve the RAOs,
            /// docs/theory.md §9).
            #[arg(long, value_name = "N", default_value_t = 200, requires = "sea")]
            pub components: usize,
        }

        impl SpectrumArgs {
            /// The numeric spectrum parameters as (flag without `--`, value given), in flag order.
            pub fn parameters(&self) -> impl Iterator<Item = (&'static str, Option<f64>)> + '_ {
                [$(($flag, self.$field)),*].into_iter()
            }
        }
    };
}

spectrum_args! {
    /// Significant wave height Hs [m] (with `--sea`).
    hs: "hs", "M";
    /// Peak period Tp [s] (jonswap, pm).
    tp: "tp", "S";
    /// Mean period T1 [s] (ittc).
    t1: "t1", "S";
    /// JONSWAP peak enhancement γ, 1 ≤ γ ≤ 20 (default 3.3).
    gamma: "gamma", "γ";
    /// JONSWAP peak width σ_a below the peak (ω ≤ ωp), 0 < σ_a ≤ 0.5 (default 0.07).
    sigma_a: "sigma-a", "σ_a";
    /// JONSWAP peak width σ_b above the peak (ω > ωp), 0 < σ_b ≤ 0.5 (default 0.09).
    sigma_b: "sigma-b", "σ_b";
}

/// Irregular-sea selection of `simulate`.
#[derive(Debug, Args)]
pub struct SeaArgs {
    /// Spectrum and components.
    #[command(flatten)]
    pub spectrum: SpectrumArgs,
    /// Seed of the random phases and frequencies (same seed → bit-identical run).
    #[arg(long, value_name = "N", default_value_t = 1, requires = "sea")]
    pub seed: u64,
    /// Draw the Welch spectra of the record (wave at midship, heave, pitch, after the ramp)
    /// against RAO²·S over the encounter frequency (PNG or SVG by extension).
    #[arg(long, value_name = "FILE", requires = "sea")]
    pub plot_spectra: Option<PathBuf>,
}

/// Memory model of the radiation force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RadiationArg {
    /// Trapezoid convolution over the sampled retardation kernels.
    Convolution,
    /// Fitted stable, passive state-space model (order chosen for a 1% fit error).
    StateSpace,
}

impl RadiationArg {
    /// The library's memory model.
    pub fn model(self) -> timesim::RadiationModel {
        match self {
            RadiationArg::Convolution => timesim::RadiationModel::Convolution,
            RadiationArg::StateSpace => {
                timesim::RadiationModel::StateSpace(timesim::FitOptions::default())
            }
        }
    }
}

/// `shipsim sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Wave lengths λ/Lpp: `A:B:N` or a list (or give `--sea` and `--seeds`).
    #[arg(
        long,
        value_name = "SPEC",
        allow_hyphen_values = true,
        required_unless_present = "sea"
    )]
    pub lambda: Option<String>,
    /// Hull and speed.
    #[command(flatten)]
    pub ship: ShipArgs,
    /// Wave height.
    #[command(flatten)]
    pub wave: WaveArgs,
    /// Seeds of a sea-state batch: `A:B` (all integers from A to B), a list `1,4,9`, or both
    /// `1:10,20`; each seed once.
    #[arg(long, value_name = "SPEC", requires = "sea")]
    pub seeds: Option<String>,
    /// Irregular sea of a seed batch (`--sea … --seeds SPEC`: one row of statistics per seed).
    #[command(flatten)]
    pub sea: SpectrumArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Hydrostatics, radiation model, duration and step.
    #[command(flatten)]
    pub run: RunArgs,
    /// Draw the paper's Fig. 14–15 layout (PNG or SVG by extension).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Worker threads (default: all cores). Output does not depend on it.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Run only the cases i (0-based, in SPEC order: λ/L or seeds) with i mod N = K, 0 ≤ K < N;
    /// join the shard outputs with `shipsim merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
}

/// `shipsim merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Sweep CSV files (shards) to merge.
    #[arg(value_name = "CSV", required = true)]
    pub files: Vec<PathBuf>,
}
