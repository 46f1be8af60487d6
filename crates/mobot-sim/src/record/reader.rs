//! Reading a recording back: every record framed by hand (so a cut-off file is read up to its
//! last complete record and says where it stopped), chunks checked against their CRCs, messages
//! decoded from JSON; and comparing two recordings message by message.

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

use mcap::records::Record;
use serde_json::Value;

use super::{LIBRARY, METADATA_NAME, RecordError, RecordingMeta, io_error};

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
    /// The file's size.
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

/// Reads the recording at `path`.
pub fn read(path: &Path) -> Result<Recording, RecordError> {
    let bytes = std::fs::read(path).map_err(|e| io_error(path, e))?;
    read_named(&path.display().to_string(), &bytes)
}

/// Reads a recording held in memory.
pub fn read_bytes(bytes: &[u8]) -> Result<Recording, RecordError> {
    read_named("<bytes>", bytes)
}

struct ChannelInfo {
    topic: String,
    schema_id: u16,
    encoding: String,
}

struct Decoder<'f> {
    file: &'f str,
    schemas: BTreeMap<u16, String>,
    channels: BTreeMap<u16, ChannelInfo>,
    messages: Vec<RecordedMessage>,
}

impl Decoder<'_> {
    fn corrupt(&self, reason: String) -> RecordError {
        RecordError::Corrupt {
            file: self.file.to_string(),
            reason,
        }
    }

    /// Takes in a schema, channel or message record (others are ignored).
    fn take(&mut self, record: Record<'_>) -> Result<(), RecordError> {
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
                    return Err(self.corrupt(format!(
                        "a message at {} ns on unknown channel {}",
                        header.log_time, header.channel_id
                    )));
                };
                if ch.encoding != "json" {
                    return Err(self.corrupt(format!(
                        "channel {} is `{}`-encoded, not json",
                        ch.topic, ch.encoding
                    )));
                }
                let value: Value = serde_json::from_slice(&data).map_err(|e| {
                    self.corrupt(format!(
                        "message on {} at {} ns is not JSON: {e}",
                        ch.topic, header.log_time
                    ))
                })?;
                let schema = self.schemas.get(&ch.schema_id).cloned().unwrap_or_default();
                self.messages.push(RecordedMessage {
                    topic: ch.topic.clone(),
                    schema,
                    log_time: header.log_time,
                    data: value,
                });
            }
            _ => {}
        }
        Ok(())
    }
}

fn read_named(file: &str, bytes: &[u8]) -> Result<Recording, RecordError> {
    let total = bytes.len() as u64;
    let magic = mcap::MAGIC;
    if bytes.len() < magic.len() {
        return Err(if bytes.is_empty() {
            RecordError::NotMcap {
                file: file.into(),
                reason: "the file is empty".into(),
            }
        } else if magic.starts_with(bytes) {
            RecordError::Truncated {
                file: file.into(),
                valid_bytes: 0,
                reason: "cut inside the MCAP magic".into(),
            }
        } else {
            RecordError::NotMcap {
                file: file.into(),
                reason: "it does not start with the MCAP magic".into(),
            }
        });
    }
    if &bytes[..magic.len()] != magic {
        return Err(RecordError::NotMcap {
            file: file.into(),
            reason: "it does not start with the MCAP magic".into(),
        });
    }
    let mut d = Decoder {
        file,
        schemas: BTreeMap::new(),
        channels: BTreeMap::new(),
        messages: Vec::new(),
    };
    let mut library: Option<String> = None;
    let mut meta: Option<BTreeMap<String, String>> = None;
    let mut truncated = None;
    let mut at = magic.len();
    let mut footer = false;
    // Records: opcode (1 byte), length (u64 LE), body; after the footer, the magic again.
    while at < bytes.len() {
        let rest = &bytes[at..];
        if footer {
            if rest != magic {
                let reason = if magic.starts_with(rest) {
                    "cut inside the closing magic"
                } else {
                    "bytes after the footer are not the closing magic"
                };
                truncated = Some(reason.to_string());
            }
            at = bytes.len();
            break;
        }
        if rest.len() < 9 {
            truncated = Some(format!("cut inside a record header at byte {at}"));
            break;
        }
        let op = rest[0];
        let len = u64::from_le_bytes(rest[1..9].try_into().unwrap_or([0; 8]));
        if len > (rest.len() - 9) as u64 {
            truncated = Some(format!(
                "a record (opcode {op:#04x}) at byte {at} needs {len} bytes, {} remain",
                rest.len() - 9
            ));
            break;
        }
        let body = &rest[9..9 + len as usize];
        let record = mcap::parse_record(op, body).map_err(|e| RecordError::Corrupt {
            file: file.into(),
            reason: format!("record (opcode {op:#04x}) at byte {at}: {e}"),
        })?;
        match record {
            Record::Header(h) => library = Some(h.library),
            Record::Metadata(m) if m.name == METADATA_NAME => meta = Some(m.metadata),
            Record::Chunk { header, data } => {
                // Schema, channel and message records inside; the reader checks the CRC.
                let reader = mcap::read::ChunkReader::new(header, &data).map_err(|e| {
                    RecordError::Corrupt {
                        file: file.into(),
                        reason: format!("chunk at byte {at}: {e}"),
                    }
                })?;
                for r in reader {
                    let r = r.map_err(|e| RecordError::Corrupt {
                        file: file.into(),
                        reason: format!("chunk at byte {at}: {e}"),
                    })?;
                    d.take(r)?;
                }
            }
            Record::Footer(_) => footer = true,
            r @ (Record::Schema { .. } | Record::Channel(_) | Record::Message { .. }) => {
                d.take(r)?
            }
            _ => {}
        }
        at += 9 + len as usize;
    }
    if truncated.is_none() && !footer {
        truncated = Some("no footer: the file ends after a complete record".into());
    }
    let library = library.unwrap_or_default();
    let Some(meta) = meta else {
        let ours = library == LIBRARY || library.starts_with("mobot-sim/");
        return Err(match &truncated {
            Some(reason) if ours || library.is_empty() => RecordError::Truncated {
                file: file.into(),
                valid_bytes: at as u64,
                reason: reason.clone(),
            },
            _ => RecordError::ForeignMcap {
                file: file.into(),
                library,
            },
        });
    };
    let get = |key: &str| {
        meta.get(key).cloned().ok_or_else(|| RecordError::Corrupt {
            file: file.into(),
            reason: format!("the mobot metadata has no `{key}`"),
        })
    };
    let seed_text = get("seed")?;
    let seed = seed_text.parse().map_err(|_| RecordError::Corrupt {
        file: file.into(),
        reason: format!("the mobot metadata's seed `{seed_text}` is not a number"),
    })?;
    Ok(Recording {
        meta: RecordingMeta {
            scenario_name: get("scenario_name")?,
            scenario_toml: get("scenario_toml")?,
            seed,
            mobot_version: get("mobot_version")?,
        },
        library,
        messages: d.messages,
        truncated: truncated.map(|reason| Truncation {
            valid_bytes: at as u64,
            total_bytes: total,
            reason,
        }),
    })
}

/// Where two recordings first differ.
#[derive(Clone, Debug, PartialEq)]
pub struct Divergence {
    /// Index of the first differing message.
    pub index: usize,
    /// Its topic (the first recording's, or the second's if the first has ended).
    pub topic: String,
    /// Its log time, simulated nanoseconds.
    pub log_time: u64,
    /// The first differing field inside the message (`transforms[1].translation.x`), empty when
    /// the topics, times or counts differ.
    pub field: String,
    /// The first recording's value there (`<none>` past its end).
    pub a: String,
    /// The second recording's value there.
    pub b: String,
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "recordings diverge at message {} on {} at t = {:.6} s",
            self.index,
            self.topic,
            self.log_time as f64 * 1e-9
        )?;
        if !self.field.is_empty() {
            write!(f, ", field {}", self.field)?;
        }
        write!(f, ": {} vs {}", self.a, self.b)
    }
}

/// `s` cut to a readable length for a message.
fn clip(s: String) -> String {
    const MAX: usize = 240;
    if s.len() <= MAX {
        return s;
    }
    let mut end = MAX;
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}...", &s[..end])
}

/// The first differing leaf of two JSON values: (path, a, b).
fn first_difference(a: &Value, b: &Value, path: &mut String) -> Option<(String, String, String)> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, va) in x {
                let n = path.len();
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
                let found = match y.get(k) {
                    Some(vb) => first_difference(va, vb, path),
                    None => Some((path.clone(), va.to_string(), "<missing>".into())),
                };
                path.truncate(n);
                if found.is_some() {
                    return found;
                }
            }
            y.iter()
                .find(|(k, _)| !x.contains_key(*k))
                .map(|(k, vb)| (format!("{path}.{k}"), "<missing>".into(), vb.to_string()))
        }
        (Value::Array(x), Value::Array(y)) => {
            for (i, (va, vb)) in x.iter().zip(y).enumerate() {
                let n = path.len();
                path.push_str(&format!("[{i}]"));
                let found = first_difference(va, vb, path);
                path.truncate(n);
                if found.is_some() {
                    return found;
                }
            }
            (x.len() != y.len()).then(|| {
                (
                    format!("{path}.len"),
                    x.len().to_string(),
                    y.len().to_string(),
                )
            })
        }
        _ => (a != b).then(|| (path.clone(), a.to_string(), b.to_string())),
    }
}

/// The first message at which `a` and `b` differ (topic, log time or content), or `None` when
/// their message streams are identical. Metadata is not compared: a replay under another
/// mobot version that reproduces every message is a match.
pub fn first_divergence(a: &Recording, b: &Recording) -> Option<Divergence> {
    let n = a.messages.len().max(b.messages.len());
    for i in 0..n {
        match (a.messages.get(i), b.messages.get(i)) {
            (Some(x), Some(y)) => {
                if x.topic != y.topic || x.log_time != y.log_time {
                    return Some(Divergence {
                        index: i,
                        topic: x.topic.clone(),
                        log_time: x.log_time,
                        field: String::new(),
                        a: format!("{} at {} ns", x.topic, x.log_time),
                        b: format!("{} at {} ns", y.topic, y.log_time),
                    });
                }
                if x.data != y.data {
                    let (field, va, vb) =
                        first_difference(&x.data, &y.data, &mut String::new()).unwrap_or_default();
                    return Some(Divergence {
                        index: i,
                        topic: x.topic.clone(),
                        log_time: x.log_time,
                        field,
                        a: clip(va),
                        b: clip(vb),
                    });
                }
            }
            (Some(x), None) => {
                return Some(Divergence {
                    index: i,
                    topic: x.topic.clone(),
                    log_time: x.log_time,
                    field: String::new(),
                    a: clip(x.data.to_string()),
                    b: "<none: the second recording ends here>".into(),
                });
            }
            (None, Some(y)) => {
                return Some(Divergence {
                    index: i,
                    topic: y.topic.clone(),
                    log_time: y.log_time,
                    field: String::new(),
                    a: "<none: the first recording ends here>".into(),
                    b: clip(y.data.to_string()),
                });
            }
            (None, None) => break,
        }
    }
    None
}
