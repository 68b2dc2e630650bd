//! Streaming MCAP output of a time-domain run.
//!
//! The file is written while the simulation runs (one chunked, zstd-compressed message per channel
//! and step), to a temporary file `.<name>.<random>.partial` in the target directory that is
//! renamed to the requested name only after the summary section has been written and the data
//! synced; on any error, or if the recorder is dropped unfinished, the temporary file is removed,
//! so a half-written file is never presented as complete.
//!
//! Layout:
//! * a metadata record `shipsim` (hull, speed, wave, hydrostatics mode, dt, program version): for
//!   a regular wave λ/L, λ, ζa, ω0, ω_e; for a sea state (`wave = irregular head sea`) the sea's
//!   parameters instead (`spectrum`, `hs_m`, `tp_s` or `t1_s`, `gamma`, `sigma_a`, `sigma_b`,
//!   `components`, `seed`) and the peak's ω0, ω_e;
//! * the hull file as an attachment (`application/toml`);
//! * channels ([`CHANNELS`]), all with message encoding `ros1` and `ros1msg` schemas made of
//!   `float64` fields (Foxglove decodes and plots them; a message is its fields' little-endian
//!   IEEE-754 doubles back to back, so a one-field message is 8 bytes):
//!   - `/heave` (`shipsim/Heave`: `float64 heave`) — heave x3 \[m\], positive up;
//!   - `/pitch` (`shipsim/Pitch`: `float64 pitch`) — pitch x5 \[rad\], positive bow down;
//!   - `/wetted_volume` (`shipsim/WettedVolume`: `float64 wetted_volume`) — instantaneous
//!     immersed volume \[m³\];
//!   - `/state` (`shipsim/State`: `time`, `heave`, `pitch`, `heave_velocity`, `pitch_velocity`,
//!     `wetted_volume`, `wave_elevation`, 56 bytes) — all of the above plus velocities, wave
//!     elevation at O and time;
//!   - `/wave_elevation_midship` (`float64 wave_elevation_midship`) and `/wave_elevation_bow`
//!     (`float64 wave_elevation_bow`) — the incident-wave elevation \[m\] (ramped as in the run)
//!     at midship and at the forward perpendicular, when the run gives its wave
//!     ([`McapObserver::with_wave_probes`]: every `simulate` run does);
//! * `log_time` = `publish_time` = simulated time in nanoseconds;
//! * the summary section: schemas, channels, statistics, chunk, attachment and metadata indexes,
//!   summary offsets; message indexes after every chunk; chunk, attachment, data and summary
//!   CRCs.
//!
//! Each step copies six messages (four without the wave probes), each a 31-byte record header
//! plus 8 bytes (56 for `/state`), 282 bytes in all, into a reused 1 MiB chunk buffer (no
//! allocation per step once the first chunk is written); a full chunk is compressed in one zstd
//! (level 1) call on the calling thread. The file is written by a
//! small writer of this crate, not the `mcap` crate's, whose per-message bookkeeping cost more than
//! a simulation step.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use crate::mcap_writer::ChunkedMcapWriter;

/// Errors of the MCAP recorder.
#[derive(Debug, thiserror::Error)]
pub enum McapOutError {
    /// File-system error on the temporary or final file.
    #[error("{path}: {source}")]
    Io {
        /// File concerned.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
    /// A sample carried a non-finite value (never written to the file).
    #[error("sample at t = {time} s: `{field}` is not finite ({value})")]
    NonFinite {
        /// Simulated time \[s\].
        time: f64,
        /// Field name.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// Samples must have non-decreasing, non-negative times.
    #[error("sample time {time} s is negative or earlier than the previous sample ({previous} s)")]
    Time {
        /// Offending time \[s\].
        time: f64,
        /// Previous time \[s\].
        previous: f64,
    },
}

/// Description of the run, written as the MCAP metadata record `shipsim`.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMetadata {
    /// Hull name from the hull file.
    pub hull_name: String,
    /// Path of the hull file as given.
    pub hull_file: String,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Wave description: λ/L, λ \[m\], ζa \[m\], ω0, ω_e [rad/s].
    pub lambda_over_l: f64,
    /// Wave length λ \[m\].
    pub wavelength: f64,
    /// Wave amplitude ζa \[m\].
    pub wave_amplitude: f64,
    /// Absolute wave frequency ω0 [rad/s].
    pub omega0: f64,
    /// Encounter frequency ω_e [rad/s].
    pub omega_e: f64,
    /// `linear` or `nonlinear`.
    pub hydrostatics: String,
    /// Pressure variant of the nonlinear hydrostatics (`froude-krylov`, `buoyancy`, `paper`;
    /// `none` in linear mode).
    pub pressure: String,
    /// Time step \[s\].
    pub dt: f64,
    /// Simulated duration \[s\].
    pub duration: f64,
    /// Sea-state parameters `(key, value)`; empty for a regular wave. When given, the metadata
    /// holds them instead of λ/L, λ and ζa.
    pub sea: Vec<(String, String)>,
    /// x of the wave probes (midship, bow) from O \[m\]: adds the two wave-elevation channels.
    pub probes: Option<[f64; 2]>,
}

impl RunMetadata {
    fn to_map(&self) -> BTreeMap<String, String> {
        let mut m = BTreeMap::new();
        let mut put = |k: &str, v: String| {
            m.insert(k.to_string(), v);
        };
        put("program", "shipsim".into());
        put("program_version", env!("CARGO_PKG_VERSION").into());
        put("hull", self.hull_name.clone());
        put("hull_file", self.hull_file.clone());
        put("speed_m_per_s", self.speed.to_string());
        put(
            "speed_knots",
            (self.speed / crate::config::KNOT).to_string(),
        );
        if self.sea.is_empty() {
            put("wave", "regular head wave".into());
            put("lambda_over_l", self.lambda_over_l.to_string());
            put("wavelength_m", self.wavelength.to_string());
            put("wave_amplitude_m", self.wave_amplitude.to_string());
            put("omega0_rad_per_s", self.omega0.to_string());
            put("omega_e_rad_per_s", self.omega_e.to_string());
        } else {
            put("wave", "irregular head sea".into());
            for (k, v) in &self.sea {
                put(k, v.clone());
            }
            put("peak_omega0_rad_per_s", self.omega0.to_string());
            put("peak_omega_e_rad_per_s", self.omega_e.to_string());
        }
        if let Some([xm, xb]) = self.probes {
            put("wave_probe_midship_x_m", xm.to_string());
            put("wave_probe_bow_x_m", xb.to_string());
        }
        put("hydrostatics", self.hydrostatics.clone());
        put("pressure", self.pressure.clone());
        put("dt_s", self.dt.to_string());
        put("duration_s", self.duration.to_string());
        m
    }
}

/// How a recording ended, written as the metadata record `shipsim_status`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunStatus {
    /// `complete` or `interrupted`.
    pub status: &'static str,
    /// The signal that interrupted the run (`SIGINT`, `SIGTERM`, `SIGHUP`), if any.
    pub signal: Option<&'static str>,
    /// Steps the run was going to take.
    pub steps_planned: usize,
}

/// One step of the run as recorded: the run's state after the step plus the wave probes (SI;
/// pitch positive bow down).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// The state after the step; recorded are its time (≥ 0, non-decreasing), heave, pitch,
    /// their velocities, the wetted volume and the wave elevation at O.
    pub step: timesim::StepSample,
    /// Incident-wave elevation at midship \[m\] (recorded with the wave probes).
    pub wave_midship: f64,
    /// Incident-wave elevation at the bow \[m\] (recorded with the wave probes).
    pub wave_bow: f64,
}

/// One `float64` field of a message: name and description with the unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field {
    /// Field name in the schema.
    pub name: &'static str,
    /// What it is, with its unit in brackets (the schema's comment).
    pub description: &'static str,
}

/// One recorded channel: topic, `ros1msg` schema name and the message's `float64` fields in
/// order (the message is their little-endian values, 8 bytes each).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChannelSpec {
    /// Topic.
    pub topic: &'static str,
    /// Schema (message type) name.
    pub schema_name: &'static str,
    /// The message's fields.
    pub fields: &'static [Field],
}

const fn field(name: &'static str, description: &'static str) -> Field {
    Field { name, description }
}

/// Fields of `/state`, in order.
const STATE_FIELDS: [Field; 7] = [
    field("time", "simulated time [s]"),
    field("heave", "heave x3, positive up [m]"),
    field("pitch", "pitch x5, positive bow down [rad]"),
    field("heave_velocity", "heave velocity [m/s]"),
    field("pitch_velocity", "pitch velocity [rad/s]"),
    field("wetted_volume", "instantaneous immersed volume [m^3]"),
    field(
        "wave_elevation",
        "incident wave elevation at the origin O [m]",
    ),
];

/// The channels, in channel order (the last two with the wave probes only).
pub const CHANNELS: [ChannelSpec; 6] = [
    ChannelSpec {
        topic: "/heave",
        schema_name: "shipsim/Heave",
        fields: &[STATE_FIELDS[1]],
    },
    ChannelSpec {
        topic: "/pitch",
        schema_name: "shipsim/Pitch",
        fields: &[STATE_FIELDS[2]],
    },
    ChannelSpec {
        topic: "/wetted_volume",
        schema_name: "shipsim/WettedVolume",
        fields: &[STATE_FIELDS[5]],
    },
    ChannelSpec {
        topic: "/state",
        schema_name: "shipsim/State",
        fields: &STATE_FIELDS,
    },
    ChannelSpec {
        topic: "/wave_elevation_midship",
        schema_name: "shipsim/WaveElevationMidship",
        fields: &[field(
            "wave_elevation_midship",
            "incident wave elevation at midship [m]",
        )],
    },
    ChannelSpec {
        topic: "/wave_elevation_bow",
        schema_name: "shipsim/WaveElevationBow",
        fields: &[field(
            "wave_elevation_bow",
            "incident wave elevation at the forward perpendicular [m]",
        )],
    },
];

/// Message encoding of every channel.
pub const MESSAGE_ENCODING: &str = "ros1";

/// Schema encoding of every channel.
pub const SCHEMA_ENCODING: &str = "ros1msg";

impl ChannelSpec {
    /// The `ros1msg` schema text: one `float64 NAME  # description [unit]` line per field.
    pub fn schema(&self) -> String {
        let mut text = String::new();
        for f in self.fields {
            text.push_str(&format!("float64 {}  # {}\n", f.name, f.description));
        }
        text
    }
}

/// The `float64` field names of a `ros1msg` schema text made only of `float64 NAME` lines
/// (comments after `#` and blank lines ignored), in order; `None` for any other schema.
pub fn float64_fields(schema: &str) -> Option<Vec<&str>> {
    let mut names = Vec::new();
    for line in schema.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut words = line.split_whitespace();
        match (words.next(), words.next(), words.next()) {
            (Some("float64"), Some(name), None) => names.push(name),
            _ => return None,
        }
    }
    Some(names)
}

/// Uncompressed bytes at which a chunk is compressed and written (1 MiB: about 3,700 steps with
/// the six channels).
const CHUNK_SIZE: usize = 1 << 20;

/// A streaming MCAP writer for one run; see the module docs.
pub struct McapRecorder {
    writer: Option<ChunkedMcapWriter<BufWriter<File>>>,
    temp: Option<tempfile::TempPath>,
    path: PathBuf,
    channels: Vec<u16>,
    sequence: u32,
    last_time: f64,
    messages_per_channel: u64,
}

impl McapRecorder {
    /// Creates the temporary file next to `path`, writes metadata, the hull attachment
    /// (`hull_bytes`, named `hull_attachment_name`) and the channel definitions.
    pub fn create(
        path: &Path,
        metadata: &RunMetadata,
        hull_attachment_name: &str,
        hull_bytes: &[u8],
    ) -> Result<Self, McapOutError> {
        let io = |source| McapOutError::Io {
            path: path.to_path_buf(),
            source,
        };
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        // The temporary name must fit the 255-byte file-name limit whatever the final name's
        // length: at most 64 characters of the final name go into it.
        let name: String = path
            .file_name()
            .map(|n| n.to_string_lossy().chars().take(64).collect())
            .unwrap_or_else(|| "out.mcap".to_string());
        let temp = tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".partial")
            .permissions(crate::files::new_file_permissions())
            .tempfile_in(&dir)
            .map_err(io)?;
        let (file, temp_path) = temp.into_parts();
        let mut recorder = McapRecorder {
            writer: None,
            temp: Some(temp_path),
            path: path.to_path_buf(),
            channels: Vec::with_capacity(CHANNELS.len()),
            sequence: 0,
            last_time: 0.0,
            messages_per_channel: 0,
        };
        // zstd level 1: level 3 compresses the binary samples hardly better at twice the cost.
        let mut writer = ChunkedMcapWriter::new(
            BufWriter::with_capacity(1 << 16, file),
            "",
            concat!("shipsim ", env!("CARGO_PKG_VERSION")),
            CHUNK_SIZE,
            1,
        )
        .map_err(io)?;
        writer
            .write_metadata("shipsim", &metadata.to_map())
            .map_err(io)?;
        writer
            .attach(hull_attachment_name, "application/toml", 0, 0, hull_bytes)
            .map_err(io)?;
        let count = if metadata.probes.is_some() { 6 } else { 4 };
        for spec in CHANNELS.iter().take(count) {
            let schema_id = writer
                .add_schema(spec.schema_name, SCHEMA_ENCODING, spec.schema().as_bytes())
                .map_err(io)?;
            let channel = writer
                .add_channel(schema_id, spec.topic, MESSAGE_ENCODING)
                .map_err(io)?;
            recorder.channels.push(channel);
        }
        recorder.writer = Some(writer);
        Ok(recorder)
    }

    /// The final file name.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Messages written so far on each channel (= samples recorded).
    pub fn samples(&self) -> u64 {
        self.messages_per_channel
    }

    /// Records one sample: one message on each channel. Allocation-free once the first chunk is
    /// written.
    pub fn record(&mut self, sample: &Sample) -> Result<(), McapOutError> {
        let s = &sample.step;
        // In the order of the /state fields, then the two probes.
        let values = [
            s.time,
            s.heave,
            s.pitch,
            s.heave_velocity,
            s.pitch_velocity,
            s.wetted_volume,
            s.wave_elevation_at_origin,
            sample.wave_midship,
            sample.wave_bow,
        ];
        let used = if self.channels.len() > 4 { 9 } else { 7 };
        for (i, &value) in values.iter().enumerate().take(used) {
            if !value.is_finite() {
                let field = match i {
                    7 => "wave_elevation_midship",
                    8 => "wave_elevation_bow",
                    _ => STATE_FIELDS[i].name,
                };
                return Err(McapOutError::NonFinite {
                    time: s.time,
                    field,
                    value,
                });
            }
        }
        if s.time < 0.0 || s.time < self.last_time {
            return Err(McapOutError::Time {
                time: s.time,
                previous: self.last_time,
            });
        }
        self.last_time = s.time;
        let log_time = (s.time * 1e9).round() as u64;
        let path = &self.path;
        let Some(writer) = self.writer.as_mut() else {
            return Err(McapOutError::Io {
                path: path.clone(),
                source: std::io::Error::other("recorder already finished"),
            });
        };
        // ros1 serialisation of `float64` fields: their little-endian bytes, back to back.
        let mut bytes = [0u8; 7 * 8];
        for (chunk, v) in bytes.chunks_exact_mut(8).zip(&values) {
            chunk.copy_from_slice(&v.to_le_bytes());
        }
        let scalar = |v: f64| v.to_le_bytes();
        for (channel, &id) in self.channels.iter().enumerate() {
            let probe;
            let payload: &[u8] = match channel {
                0 => &bytes[8..16],
                1 => &bytes[16..24],
                2 => &bytes[40..48],
                3 => &bytes[..],
                4 => {
                    probe = scalar(sample.wave_midship);
                    &probe
                }
                _ => {
                    probe = scalar(sample.wave_bow);
                    &probe
                }
            };
            writer
                .write_message(id, self.sequence, log_time, log_time, payload)
                .map_err(|source| McapOutError::Io {
                    path: path.clone(),
                    source,
                })?;
        }
        self.sequence = self.sequence.wrapping_add(1);
        self.messages_per_channel += 1;
        Ok(())
    }

    /// Writes the status metadata record `shipsim_status` (`status` = `complete` or
    /// `interrupted`, samples, simulated time, signal), the summary section, syncs, and renames
    /// the temporary file to the final name.
    pub fn finish(mut self, status: &RunStatus) -> Result<PathBuf, McapOutError> {
        let path = self.path.clone();
        let io = |source| McapOutError::Io {
            path: path.clone(),
            source,
        };
        let mut writer = self
            .writer
            .take()
            .ok_or_else(|| io(std::io::Error::other("recorder already finished")))?;
        let mut m = BTreeMap::new();
        m.insert("status".to_string(), status.status.to_string());
        m.insert("samples".to_string(), self.messages_per_channel.to_string());
        m.insert("simulated_time_s".to_string(), self.last_time.to_string());
        m.insert(
            "steps_planned".to_string(),
            status.steps_planned.to_string(),
        );
        if let Some(sig) = status.signal {
            m.insert("signal".to_string(), sig.to_string());
        }
        writer.write_metadata("shipsim_status", &m).map_err(io)?;
        let file = writer
            .finish()
            .map_err(io)?
            .into_inner()
            .map_err(|e| io(e.into_error()))?;
        file.sync_all().map_err(io)?;
        drop(file);
        let temp = self
            .temp
            .take()
            .ok_or_else(|| io(std::io::Error::other("temporary file missing")))?;
        temp.persist(&path).map_err(|e| io(e.error))?;
        Ok(path)
    }
}

impl Drop for McapRecorder {
    fn drop(&mut self) {
        // Unfinished: drop the writer (its buffer may still go to the temporary file), then the
        // TempPath removes the temporary file.
        self.writer.take();
        self.temp.take();
    }
}

/// The MCAP recorder as a simulation [`timesim::Observer`]: creates the file in `begin` (from the
/// run description), records every step in `observe`; [`McapObserver::finish`] completes and
/// renames the file after a successful run. Dropped unfinished (run failed), nothing is left.
pub struct McapObserver {
    path: PathBuf,
    hull_name: String,
    hull_file: String,
    hull_attachment: String,
    hull_bytes: Vec<u8>,
    lambda_over_l: f64,
    g: f64,
    steps_planned: usize,
    pressure: String,
    sea: Vec<(String, String)>,
    probes: Option<WaveProbes>,
    recorder: Option<McapRecorder>,
    interrupted: Option<InterruptedFile>,
}

/// The run's incident wave and where its elevation is recorded.
struct WaveProbes {
    wave: timesim::Wave,
    ramp_time: f64,
    x: [f64; 2],
    /// The elevations at `x` by rotation (built in `begin`, once the step is known).
    points: Option<timesim::phasor::PointWaves<2>>,
}

/// What an interrupted run left: the completed file and how far it got.
#[derive(Debug, Clone, PartialEq)]
pub struct InterruptedFile {
    /// The signal number.
    pub signal: i32,
    /// The final MCAP path, or the error that prevented completing it (then nothing is left).
    pub result: Result<PathBuf, String>,
    /// Samples in the file.
    pub samples: u64,
    /// Steps the run was going to take.
    pub steps_planned: usize,
}

impl McapObserver {
    /// An observer that will write `path`, describing the hull (`hull_name`, and its source:
    /// label for the metadata, text for the attachment), the wave's λ/L and gravity `g` [m/s²]
    /// (for ω0 from k).
    pub fn new(
        path: &Path,
        hull_name: &str,
        hull: &crate::input::HullSource,
        lambda_over_l: f64,
        g: f64,
    ) -> Self {
        McapObserver {
            path: path.to_path_buf(),
            hull_name: hull_name.to_string(),
            hull_file: hull.label(),
            hull_attachment: hull.file_name(),
            hull_bytes: hull.text.as_bytes().to_vec(),
            lambda_over_l,
            g,
            steps_planned: 0,
            pressure: "none".to_string(),
            sea: Vec::new(),
            probes: None,
            recorder: None,
            interrupted: None,
        }
    }

    /// After a failed run: what a signal left, if the run was interrupted by one.
    pub fn interrupted(&self) -> Option<&InterruptedFile> {
        self.interrupted.as_ref()
    }

    /// Records the pressure variant `name` in the metadata (default `none`, for linear runs).
    pub fn with_pressure(mut self, name: &str) -> Self {
        self.pressure = name.to_string();
        self
    }

    /// Describes a sea-state run: its parameters `(key, value)` go into the metadata instead of
    /// λ/L, λ and ζa.
    pub fn with_sea(mut self, sea: Vec<(String, String)>) -> Self {
        self.sea = sea;
        self
    }

    /// Records the elevation of `wave` (the run's wave, ramped by `tanh(t/ramp_time)` as in the
    /// run; no ramp for `ramp_time` ≤ 0) at midship and at the bow, x = `midship_x`, `bow_x` \[m\]
    /// from O, on the channels `/wave_elevation_midship` and `/wave_elevation_bow`.
    pub fn with_wave_probes(
        mut self,
        wave: timesim::Wave,
        ramp_time: f64,
        midship_x: f64,
        bow_x: f64,
    ) -> Self {
        self.probes = Some(WaveProbes {
            wave,
            ramp_time,
            x: [midship_x, bow_x],
            points: None,
        });
        self
    }

    /// Completes the file (summary section, sync, rename); returns its path.
    pub fn finish(mut self) -> Result<PathBuf, McapOutError> {
        let status = RunStatus {
            status: "complete",
            signal: None,
            steps_planned: self.steps_planned,
        };
        match self.recorder.take() {
            Some(r) => r.finish(&status),
            None => Err(McapOutError::Io {
                path: self.path.clone(),
                source: std::io::Error::other("the run never started"),
            }),
        }
    }

    fn observer_error(&self, e: McapOutError) -> timesim::ObserverError {
        // The whole cause chain, so that e.g. "No space left on device (os error 28)" under the
        // MCAP writer's "I/O error from writing" reaches the user.
        let resource = self.path.display().to_string();
        let mut message = e.to_string();
        let mut cause = std::error::Error::source(&e);
        while let Some(c) = cause {
            let text = c.to_string();
            if !message.contains(&text) {
                message.push_str(": ");
                message.push_str(&text);
            }
            cause = c.source();
        }
        let message = message
            .strip_prefix(&format!("{resource}: "))
            .map(str::to_string)
            .unwrap_or(message);
        timesim::ObserverError::Io { resource, message }
    }
}

impl timesim::Observer for McapObserver {
    fn begin(&mut self, info: &timesim::RunInfo) -> Result<(), timesim::ObserverError> {
        self.steps_planned = info.steps;
        if let Some(p) = self.probes.as_mut() {
            let points = timesim::phasor::PointWaves::new(p.wave.components(), p.x, info.dt);
            p.points = Some(points);
        }
        if let Some(signal) = crate::signals::received() {
            self.interrupted = Some(InterruptedFile {
                signal,
                result: Err("interrupted before the first step; no file written".to_string()),
                samples: 0,
                steps_planned: info.steps,
            });
            return Err(interrupt_error(signal));
        }
        let k = info.wavenumber;
        let metadata = RunMetadata {
            hull_name: self.hull_name.clone(),
            hull_file: self.hull_file.clone(),
            speed: info.speed,
            lambda_over_l: self.lambda_over_l,
            wavelength: if k > 0.0 {
                2.0 * std::f64::consts::PI / k
            } else {
                0.0
            },
            wave_amplitude: info.wave_amplitude,
            omega0: hydro_coeffs::waves::deep_water_frequency(k, self.g),
            omega_e: info.omega_e,
            hydrostatics: info.hydrostatics.clone(),
            pressure: self.pressure.clone(),
            dt: info.dt,
            duration: info.duration,
            sea: self.sea.clone(),
            probes: self.probes.as_ref().map(|p| p.x),
        };
        let recorder = McapRecorder::create(
            &self.path,
            &metadata,
            &self.hull_attachment,
            &self.hull_bytes,
        )
        .map_err(|e| self.observer_error(e))?;
        self.recorder = Some(recorder);
        Ok(())
    }

    fn observe(
        &mut self,
        s: &timesim::StepSample,
    ) -> Result<std::ops::ControlFlow<()>, timesim::ObserverError> {
        if let Some(signal) = crate::signals::received() {
            return Err(self.complete_interrupted(signal));
        }
        let [wave_midship, wave_bow] = match &mut self.probes {
            Some(p) => {
                use timesim::WaveField as _;
                let f = timesim::wave::ramp_factor(p.ramp_time, s.time);
                match p.points.as_mut() {
                    Some(points) => points.elevations(s.step, s.time).map(|z| f * z),
                    None => p.x.map(|x| f * p.wave.elevation(x, s.time)),
                }
            }
            None => [0.0; 2],
        };
        let sample = Sample {
            step: *s,
            wave_midship,
            wave_bow,
        };
        let result = match self.recorder.as_mut() {
            Some(r) => r.record(&sample),
            None => Err(McapOutError::Io {
                path: self.path.clone(),
                source: std::io::Error::other("observe before begin"),
            }),
        };
        result.map_err(|e| self.observer_error(e))?;
        Ok(std::ops::ControlFlow::Continue(()))
    }
}

impl McapObserver {
    /// Completes the file with the samples so far, marked interrupted; returns the error that
    /// stops the run.
    fn complete_interrupted(&mut self, signal: i32) -> timesim::ObserverError {
        let status = RunStatus {
            status: "interrupted",
            signal: Some(crate::signals::name(signal)),
            steps_planned: self.steps_planned,
        };
        let (samples, result) = match self.recorder.take() {
            Some(r) => {
                let n = r.samples();
                (n, r.finish(&status).map_err(|e| e.to_string()))
            }
            None => (0, Err("no file was started".to_string())),
        };
        self.interrupted = Some(InterruptedFile {
            signal,
            result,
            samples,
            steps_planned: self.steps_planned,
        });
        interrupt_error(signal)
    }
}

fn interrupt_error(signal: i32) -> timesim::ObserverError {
    timesim::ObserverError::Other {
        observer: "MCAP".to_string(),
        message: format!("interrupted by {}", crate::signals::name(signal)),
    }
}

#[cfg(test)]
#[path = "mcap_out_tests.rs"]
mod tests;
