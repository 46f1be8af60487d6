//! Reading a recording back as a stream: one record in memory at a time ([`frame`] checks the
//! framing), chunks checked against their CRCs, messages decoded from JSON one by one. A file cut
//! off is read up to its last whole record and says where it stopped; a damaged one is an error
//! naming the byte. [`read`] collects a whole recording for code that wants it in memory.
//!
//! The metadata is checked when the stream opens: its `format` must be one this reader knows
//! ([`FORMAT`]), and its `scenario_name` must be the embedded scenario's.
//!
//! [`frame`]: super::frame

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::Path;

use mcap::records::Record;
use serde_json::Value;

use super::frame::{self, Frames, Next, Raw, op};
use super::{LIBRARY, METADATA_NAME, RecordError, RecordingMeta, io_error};

/// The recording format this mobot writes and reads (the metadata's `format`).
pub const FORMAT: &str = "1";

/// One decoded message.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordedMessage {
    /// Its channel's topic (`/tf`, `/robot/lily/sensors`, ...).
    pub topic: String,
    /// Its schema's name (`foxglove.FrameTransforms`, `mobot.Sensors`, ...).
    pub schema: String,
    /// Log time: simulated nanoseconds.
    pub log_time: u64,
    /// The message.
    pub data: Value,
}

/// Where a cut-off file stops.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Truncation {
    /// Bytes of complete records at the file's start (what was read).
    pub valid_bytes: u64,
    /// The file's size (as far as it was read, for a stream of unknown size).
    pub total_bytes: u64,
    /// What was cut.
    pub reason: String,
}

/// A recording, decoded.
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    /// What was run.
    pub meta: RecordingMeta,
    /// The MCAP header's library string.
    pub library: String,
    /// Every message, in file order.
    pub messages: Vec<RecordedMessage>,
    /// `Some` if the file was cut off (the messages are those of its complete chunks).
    pub truncated: Option<Truncation>,
}

impl Recording {
    /// The messages on `topic`, in order.
    pub fn on<'a>(&'a self, topic: &'a str) -> impl Iterator<Item = &'a RecordedMessage> + 'a {
        self.messages.iter().filter(move |m| m.topic == topic)
    }

    /// The topics, in order of first appearance.
    pub fn topics(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for m in &self.messages {
            if !out.contains(&m.topic.as_str()) {
                out.push(&m.topic);
            }
        }
        out
    }

    /// Simulated time of the last message, seconds.
    pub fn end_time_s(&self) -> f64 {
        self.messages.iter().map(|m| m.log_time).max().unwrap_or(0) as f64 * 1e-9
    }
}

/// Reads the recording at `path` into memory.
pub fn read(path: &Path) -> Result<Recording, RecordError> {
    MessageStream::open(path)?.collect()
}

/// Reads a recording held in memory.
pub fn read_bytes(bytes: &[u8]) -> Result<Recording, RecordError> {
    MessageStream::from_bytes("<bytes>", bytes)?.collect()
}

struct ChannelInfo {
    topic: String,
    schema_id: u16,
    encoding: String,
}

/// The records of the chunk being read.
struct Chunk {
    at: u64,
    body: Vec<u8>,
    records: std::vec::IntoIter<(u64, u8, std::ops::Range<usize>)>,
}

/// A recording's messages, one at a time, in file order.
pub struct MessageStream<'r> {
    frames: Frames<Box<dyn Read + 'r>>,
    meta: RecordingMeta,
    library: String,
    schemas: BTreeMap<u16, String>,
    channels: BTreeMap<u16, ChannelInfo>,
    chunk: Option<Chunk>,
    /// Records read while opening, before the metadata (schemas, channels, messages).
    early: std::vec::IntoIter<Raw>,
    truncated: Option<Truncation>,
    done: bool,
    /// The offset of the record (or chunk) that holds the last message given.
    last_at: u64,
}

impl MessageStream<'static> {
    /// Opens the recording at `path` and reads its metadata.
    pub fn open(path: &Path) -> Result<Self, RecordError> {
        let mut f = File::open(path).map_err(|e| io_error(path, e))?;
        let file = path.display().to_string();
        let footer = finished_file(&mut f).map_err(|e| io_error(path, e))?;
        let src: Box<dyn Read> = Box::new(BufReader::with_capacity(1 << 16, f));
        MessageStream::start(src, &file, footer)
    }
}

impl<'r> MessageStream<'r> {
    /// Opens a recording held in memory, named `file` in errors.
    pub fn from_bytes(file: &str, bytes: &'r [u8]) -> Result<Self, RecordError> {
        let tail = &bytes[bytes.len().saturating_sub(37)..];
        let footer = frame::footer_at(bytes.len() as u64, tail);
        MessageStream::start(Box::new(bytes), file, footer)
    }

    /// Opens a recording read from `src` (a stream of unknown length: a record cut off at its
    /// end is a cut), named `file` in errors.
    pub fn from_reader(file: &str, src: Box<dyn Read + 'r>) -> Result<Self, RecordError> {
        MessageStream::start(src, file, None)
    }

    fn start(
        src: Box<dyn Read + 'r>,
        file: &str,
        footer: Option<u64>,
    ) -> Result<Self, RecordError> {
        let frames = Frames::start(src, file, footer)?;
        let mut s = MessageStream {
            frames,
            meta: RecordingMeta::default(),
            library: String::new(),
            schemas: BTreeMap::new(),
            channels: BTreeMap::new(),
            chunk: None,
            early: Vec::new().into_iter(),
            truncated: None,
            done: false,
            last_at: 0,
        };
        // Up to the mobot metadata (mobot writes it right after the header): what comes before
        // it is kept; a file without it is another tool's, or cut before it.
        let mut early = Vec::new();
        let mut dropped = false;
        let meta = loop {
            match s.frames.next()? {
                Next::Record(r) => match r.op {
                    op::HEADER => {
                        if let Record::Header(h) = s.parse(&r)? {
                            s.library = h.library;
                        }
                    }
                    op::FOOTER => early.push(r),
                    op::METADATA => {
                        if let Record::Metadata(m) = s.parse(&r)? {
                            if m.name == METADATA_NAME {
                                break (r.at, m.metadata);
                            }
                        }
                    }
                    op::SCHEMA | op::CHANNEL | op::MESSAGE | op::CHUNK => {
                        if early.len() > 64 {
                            // Another tool's file (mobot writes its metadata first): skim it
                            // for the metadata, without holding it.
                            early.clear();
                            dropped = true;
                        }
                        early.push(r);
                    }
                    _ => {}
                },
                Next::Cut { at, reason } if s.library_is_ours() || s.library.is_empty() => {
                    return Err(RecordError::Truncated {
                        file: file.into(),
                        valid_bytes: at,
                        reason,
                    });
                }
                Next::End | Next::Cut { .. } => {
                    return Err(RecordError::ForeignMcap {
                        file: file.into(),
                        library: s.library.clone(),
                    });
                }
            }
        };
        if dropped {
            return Err(s.frames.corrupt(format!(
                "the mobot metadata at byte {} comes after the messages (mobot writes it first)",
                meta.0
            )));
        }
        s.meta = check_meta(file, meta.0, &meta.1)?;
        s.early = early.into_iter();
        Ok(s)
    }

    fn library_is_ours(&self) -> bool {
        self.library == LIBRARY || self.library.starts_with("mobot-sim/")
    }

    fn parse<'a>(&self, r: &'a Raw) -> Result<Record<'a>, RecordError> {
        mcap::parse_record(r.op, &r.body).map_err(|e| {
            self.frames.corrupt(format!(
                "record (opcode {:#04x}) at byte {}: {e}",
                r.op, r.at
            ))
        })
    }

    /// What was run.
    pub fn meta(&self) -> &RecordingMeta {
        &self.meta
    }

    /// The MCAP header's library string.
    pub fn library(&self) -> &str {
        &self.library
    }

    /// `Some` once the stream has ended at a cut.
    pub fn truncated(&self) -> Option<&Truncation> {
        self.truncated.as_ref()
    }

    /// A corruption error naming this stream's file (for what a reader of its messages finds).
    pub fn corrupt(&self, reason: String) -> RecordError {
        self.frames.corrupt(reason)
    }

    /// The byte offset of the record, or the chunk, that held the last message given.
    pub fn last_offset(&self) -> u64 {
        self.last_at
    }

    /// The next message, or `None` at the end of the file (or at a cut: see
    /// [`truncated`](Self::truncated)).
    pub fn next_message(&mut self) -> Result<Option<RecordedMessage>, RecordError> {
        loop {
            if let Some(c) = &mut self.chunk {
                match c.records.next() {
                    Some((at, opcode, range)) => {
                        let chunk_at = c.at;
                        let body = std::mem::take(&mut c.body);
                        let result = mcap::parse_record(opcode, &body[range])
                            .map_err(|e| {
                                self.frames.corrupt(format!(
                                    "record (opcode {opcode:#04x}) at byte {at}: {e}"
                                ))
                            })
                            .and_then(|rec| self.take(rec, at));
                        if let Some(c) = &mut self.chunk {
                            c.body = body;
                        }
                        if let Some(m) = result? {
                            self.last_at = chunk_at;
                            return Ok(Some(m));
                        }
                        continue;
                    }
                    None => self.chunk = None,
                }
            }
            if self.done {
                return Ok(None);
            }
            let raw = match self.early.next() {
                Some(r) => r,
                None => match self.frames.next()? {
                    Next::Record(r) => r,
                    Next::End => {
                        self.done = true;
                        continue;
                    }
                    Next::Cut { at, reason } => {
                        self.done = true;
                        self.truncated = Some(Truncation {
                            valid_bytes: at,
                            total_bytes: self.frames.bytes_read(),
                            reason,
                        });
                        continue;
                    }
                },
            };
            match raw.op {
                op::CHUNK => {
                    let records = frame::chunk_records(raw.at, &raw.body).map_err(|reason| {
                        self.frames
                            .corrupt(format!("chunk at byte {}: {reason}", raw.at))
                    })?;
                    self.chunk = Some(Chunk {
                        at: raw.at,
                        body: raw.body,
                        records: records.into_iter(),
                    });
                }
                op::SCHEMA | op::CHANNEL | op::MESSAGE => {
                    let rec = self.parse(&raw)?;
                    if let Some(m) = self.take(rec, raw.at)? {
                        self.last_at = raw.at;
                        return Ok(Some(m));
                    }
                }
                _ => {}
            }
        }
    }

    /// Takes in a schema, channel or message record at byte `at`.
    fn take(
        &mut self,
        record: Record<'_>,
        at: u64,
    ) -> Result<Option<RecordedMessage>, RecordError> {
        match record {
            Record::Schema { header, .. } => {
                self.schemas.insert(header.id, header.name);
            }
            Record::Channel(c) => {
                self.channels.insert(
                    c.id,
                    ChannelInfo {
                        topic: c.topic,
                        schema_id: c.schema_id,
                        encoding: c.message_encoding,
                    },
                );
            }
            Record::Message { header, data } => {
                let Some(ch) = self.channels.get(&header.channel_id) else {
                    return Err(self.frames.corrupt(format!(
                        "the message at byte {at} is on unknown channel {}",
                        header.channel_id
                    )));
                };
                if ch.encoding != "json" {
                    return Err(self.frames.corrupt(format!(
                        "channel {} is `{}`-encoded, not json",
                        ch.topic, ch.encoding
                    )));
                }
                let value: Value = serde_json::from_slice(&data).map_err(|e| {
                    self.frames.corrupt(format!(
                        "the message on {} at byte {at} is not JSON: {e}",
                        ch.topic
                    ))
                })?;
                let schema = self.schemas.get(&ch.schema_id).cloned().unwrap_or_default();
                return Ok(Some(RecordedMessage {
                    topic: ch.topic.clone(),
                    schema,
                    log_time: header.log_time,
                    data: value,
                }));
            }
            _ => {}
        }
        Ok(None)
    }

    /// Reads every message into memory.
    pub fn collect(mut self) -> Result<Recording, RecordError> {
        let mut messages = Vec::new();
        while let Some(m) = self.next_message()? {
            messages.push(m);
        }
        Ok(Recording {
            meta: self.meta,
            library: self.library,
            messages,
            truncated: self.truncated,
        })
    }
}

/// Where the footer of the finished file `f` starts (`None`: not a regular file, or not
/// finished); leaves `f` at its start.
fn finished_file(f: &mut File) -> std::io::Result<Option<u64>> {
    let m = f.metadata()?;
    if !m.is_file() || m.len() < 45 {
        return Ok(None);
    }
    let mut tail = [0u8; 37];
    f.seek(SeekFrom::End(-37))?;
    f.read_exact(&mut tail)?;
    f.seek(SeekFrom::Start(0))?;
    Ok(frame::footer_at(m.len(), &tail))
}

/// The mobot metadata (the record at byte `at`), checked: every key there, a format this reader
/// knows, a seed, and the scenario name the embedded scenario has.
fn check_meta(
    file: &str,
    at: u64,
    meta: &BTreeMap<String, String>,
) -> Result<RecordingMeta, RecordError> {
    let corrupt = |reason: String| RecordError::Corrupt {
        file: file.into(),
        reason: format!("the mobot metadata at byte {at}: {reason}"),
    };
    let get = |key: &str| {
        meta.get(key)
            .cloned()
            .ok_or_else(|| corrupt(format!("it has no `{key}`")))
    };
    let format = get("format")?;
    if format != FORMAT {
        return Err(RecordError::UnsupportedFormat {
            file: file.into(),
            reason: format!(
                "the recording's format is `{}`, and this mobot reads format {FORMAT}",
                format.escape_debug()
            ),
        });
    }
    let seed_text = get("seed")?;
    let seed = seed_text.parse().map_err(|_| {
        corrupt(format!(
            "its seed `{}` is not a number",
            seed_text.escape_debug()
        ))
    })?;
    let meta = RecordingMeta {
        scenario_name: get("scenario_name")?,
        scenario_toml: get("scenario_toml")?,
        seed,
        mobot_version: get("mobot_version")?,
    };
    if !meta.scenario_toml.trim().is_empty() {
        // A scenario this version cannot parse is left to --verify to report.
        if let Ok(s) = crate::scenario::parse(file, &meta.scenario_toml) {
            if s.name != meta.scenario_name {
                return Err(corrupt(format!(
                    "its scenario_name `{}` is not the embedded scenario's name `{}`",
                    meta.scenario_name.escape_debug(),
                    s.name.escape_debug()
                )));
            }
        }
    }
    Ok(meta)
}
