//! The recorder: a run as an MCAP file that opens in Foxglove and that mobot reads back, compares
//! and draws (section 6.1's "software logic analyzer", kept as a file).
//!
//! # What a recording holds
//!
//! Every message is JSON (`message_encoding = "json"`) with its JSON Schema embedded
//! (`schema encoding = "jsonschema"`, [`schema`]): Foxglove's scene, transforms and log, and
//! mobot's typed events, sensors, motions, bus counts and object poses. The channels, their
//! schemas and rates: docs/recording.md. A metadata record named [`METADATA_NAME`] carries the
//! scenario file's text, the seed and the mobot version, so a recording can be replayed. Log
//! times never decrease in file order.
//!
//! # Pinned format
//!
//! The header's library string is [`LIBRARY`] (the `mcap` crate's version is pinned exactly in
//! the workspace). Chunks are **not compressed**: the `mcap` crate's zstd and lz4 both build C
//! code, and the project builds without a C toolchain in its dependency tree where it can; JSON
//! samples are small, and the size per simulated second is measured (see the tests).
//! Determinism is asserted on decoded messages ([`first_divergence`]), not on file bytes.
//!
//! # Nothing lost
//!
//! [`Recorder::finish`] ends the file (summary, footer); dropping a recorder without it (an error
//! returned with `?`, a panic unwinding) finishes it too, after a warning in `/log`. A file cut off
//! mid-write reads back up to its last complete chunk ([`read_bytes`] reports where it stopped),
//! and chunks are kept small so that little is lost.
//!
//! # Reading, comparing, drawing
//!
//! [`MessageStream`] reads a recording one record at a time (memory does not grow with its
//! length; chunk CRCs checked; a bad opcode, length or chunk size is corruption naming the byte);
//! [`read`] / [`read_bytes`] collect it; [`compare`] compares two streams one log time at a time,
//! whatever the order within one, and [`first_divergence`] two recordings in memory, naming the
//! first message at which they differ (topic, time, field, both values); [`render_file`] draws a
//! recording as SVG, or PNG with the crate's `png` feature, as a stream too.
//!
//! # Cost
//!
//! The messages written every tick write their JSON by hand, and the scene's text is made once
//! (what that saves, and a recording's size and time: BENCHMARKS.md, "Recording").

mod compare;
mod decimate;
mod draw;
mod frame;
mod json;
mod messages;
mod reader;
mod render;
mod scene;
pub mod schema;
mod writer;

use std::fmt;
use std::path::Path;

pub use compare::{Compared, Divergence, OutOfOrder, Side, compare, first_divergence};
pub use frame::MAX_RECORD_BYTES;
pub use reader::{FORMAT, MessageStream, RecordedMessage, Recording, Truncation, read, read_bytes};
pub use render::{
    MAX_EVENTS, MAX_SAMPLES, RenderOptions, render, render_file, render_stream, render_svg,
    render_with,
};
pub use writer::{RecordOptions, RecordStats, Recorder};

use crate::error::SimError;

/// The name of the metadata record that makes an MCAP file a mobot recording.
pub const METADATA_NAME: &str = "mobot";

/// The MCAP header's library string: mobot's version and the pinned `mcap` crate's.
pub const LIBRARY: &str = concat!(
    "mobot-sim/",
    env!("CARGO_PKG_VERSION"),
    "; ",
    "mcap-rust/0.26.0"
);

/// The MCAP header's profile (empty: JSON messages follow no ROS profile).
pub const PROFILE: &str = "";

/// What a recording needs to be replayed: the scenario and how it was run.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct RecordingMeta {
    /// The scenario's name.
    pub scenario_name: String,
    /// The scenario file's text (empty for a world built in code).
    pub scenario_toml: String,
    /// The seed the run used.
    pub seed: u64,
    /// The mobot version that recorded it.
    pub mobot_version: String,
}

/// What went wrong recording, reading or drawing; [`fmt::Display`] names the file.
#[derive(Debug)]
pub enum RecordError {
    /// The file does not exist.
    Missing {
        /// The file.
        file: String,
    },
    /// Reading or writing the file failed.
    Io {
        /// The file.
        file: String,
        /// What failed.
        source: std::io::Error,
    },
    /// The file is not MCAP at all.
    NotMcap {
        /// The file.
        file: String,
        /// What was found instead.
        reason: String,
    },
    /// An MCAP file, but not a mobot recording (no `mobot` metadata record).
    ForeignMcap {
        /// The file.
        file: String,
        /// The header's library string: the tool that wrote it.
        library: String,
    },
    /// The file ends before the recording's metadata: nothing of it can be read.
    Truncated {
        /// The file.
        file: String,
        /// Bytes of intact records at its start.
        valid_bytes: u64,
        /// What is cut off.
        reason: String,
    },
    /// An MCAP record or a message is malformed.
    Corrupt {
        /// The file.
        file: String,
        /// What and where.
        reason: String,
    },
    /// The MCAP writer failed.
    Mcap {
        /// The file.
        file: String,
        /// The writer's error.
        source: mcap::McapError,
    },
    /// Reading the world to record it failed.
    Sim(SimError),
    /// The renderer cannot write this kind of file.
    UnsupportedFormat {
        /// The output file.
        file: String,
        /// Why.
        reason: String,
    },
}

impl fmt::Display for RecordError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RecordError::Missing { file } => write!(f, "{file}: no such file"),
            RecordError::Io { file, source } => write!(f, "{file}: {source}"),
            RecordError::NotMcap { file, reason } => {
                write!(f, "{file}: not an MCAP file ({reason})")
            }
            RecordError::ForeignMcap { file, library } => write!(
                f,
                "{file}: an MCAP file without mobot metadata, not a mobot recording (written by `{library}`)"
            ),
            RecordError::Truncated {
                file,
                valid_bytes,
                reason,
            } => write!(
                f,
                "{file}: truncated after {valid_bytes} bytes, before the recording's metadata ({reason})"
            ),
            RecordError::Corrupt { file, reason } => {
                write!(f, "{file}: corrupt recording: {reason}")
            }
            RecordError::Mcap { file, source } => write!(f, "{file}: MCAP writer: {source}"),
            RecordError::Sim(e) => write!(f, "recording the world: {e}"),
            RecordError::UnsupportedFormat { file, reason } => write!(f, "{file}: {reason}"),
        }
    }
}

impl std::error::Error for RecordError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RecordError::Io { source, .. } => Some(source),
            RecordError::Mcap { source, .. } => Some(source),
            RecordError::Sim(e) => Some(e),
            _ => None,
        }
    }
}

impl From<SimError> for RecordError {
    fn from(e: SimError) -> Self {
        RecordError::Sim(e)
    }
}

fn io_error(path: &Path, source: std::io::Error) -> RecordError {
    let file = path.display().to_string();
    if source.kind() == std::io::ErrorKind::NotFound {
        RecordError::Missing { file }
    } else {
        RecordError::Io { file, source }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_library_string_names_the_pinned_mcap_crate() {
        // A bump of the `mcap` crate must update LIBRARY (and be a conscious format change).
        assert!(LIBRARY.ends_with(mcap::LIBRARY_IDENTIFIER), "{LIBRARY}");
        assert!(LIBRARY.starts_with(concat!("mobot-sim/", env!("CARGO_PKG_VERSION"))));
    }

    #[test]
    fn every_schema_is_json_with_its_name_as_title() {
        for (name, text) in schema::all() {
            let v: serde_json::Value = serde_json::from_str(text).unwrap();
            assert_eq!(v["title"], *name);
            assert_eq!(v["type"], "object");
        }
    }
}
