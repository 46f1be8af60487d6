//! The per-tick messages written as JSON by hand: byte for byte the text `serde_json` writes
//! for them (same key order, numbers formatted by the same routines), without its generic
//! path. Profiling a recorded `couch-reorient` showed serde's per-key and per-string work
//! dominating the recorder's cost; these messages are most of a recording.

use serde_json::ser::{CompactFormatter, Formatter};
use serde_json::{Value, json};

/// A message that writes its own JSON text, equal to `serde_json::to_vec` of it.
pub(crate) trait WriteJson {
    /// Appends the message's JSON to `out`.
    fn write_json(&self, out: &mut Out<'_>);
}

/// Where a message's JSON goes: a byte buffer that is reused from message to message.
pub(crate) struct Out<'b>(pub(crate) &'b mut Vec<u8>);

impl Out<'_> {
    /// Punctuation and keys: text that needs no escaping.
    pub(crate) fn raw(&mut self, s: &str) {
        self.0.extend_from_slice(s.as_bytes());
    }

    /// A string value, quoted and escaped as serde_json escapes it.
    pub(crate) fn str(&mut self, s: &str) {
        // serde_json escapes `"`, `\` and control characters; names rarely have any.
        if s.bytes().any(|b| b == b'"' || b == b'\\' || b < 0x20) {
            // Writing into a Vec cannot fail.
            let _ = serde_json::to_writer(&mut *self.0, s);
        } else {
            self.0.push(b'"');
            self.0.extend_from_slice(s.as_bytes());
            self.0.push(b'"');
        }
    }

    /// An f32 (`null` if not finite, as serde_json writes it).
    pub(crate) fn f32(&mut self, v: f32) {
        if v.is_finite() {
            let _ = CompactFormatter.write_f32(self.0, v);
        } else {
            self.raw("null");
        }
    }

    /// An f64 (`null` if not finite).
    pub(crate) fn f64(&mut self, v: f64) {
        if v.is_finite() {
            let _ = CompactFormatter.write_f64(self.0, v);
        } else {
            self.raw("null");
        }
    }

    /// An unsigned integer.
    pub(crate) fn u64(&mut self, v: u64) {
        let _ = CompactFormatter.write_u64(self.0, v);
    }

    /// `true` or `false`.
    pub(crate) fn bool(&mut self, v: bool) {
        self.raw(if v { "true" } else { "false" });
    }

    /// An optional f32: `null` for none.
    pub(crate) fn opt_f32(&mut self, v: Option<f32>) {
        match v {
            Some(v) => self.f32(v),
            None => self.raw("null"),
        }
    }
}

/// The `/scene` message as text, made once: it only changes in its entities' timestamps.
pub(crate) struct SceneText {
    /// The message's text cut at each entity's timestamp.
    pieces: Vec<Vec<u8>>,
}

/// Stands in for a timestamp while the scene's text is made; no entity has it in its text
/// (checked: the cut must give one piece more than there are entities).
const STAMP_MARK: &str = "\u{0}mobot-timestamp\u{0}";

impl SceneText {
    /// The text of `{"deletions": [], "entities": entities}`, ready for any timestamp; `None`
    /// if the entities' text cannot be cut cleanly (then write it with [`scene_json`]).
    pub(crate) fn new(entities: &[Value]) -> Option<SceneText> {
        let marked: Vec<Value> = entities
            .iter()
            .map(|e| {
                let mut e = e.clone();
                e["timestamp"] = Value::String(STAMP_MARK.into());
                e
            })
            .collect();
        let text = serde_json::to_vec(&json!({"deletions": [], "entities": marked})).ok()?;
        let mark = serde_json::to_vec(STAMP_MARK).ok()?;
        let mut pieces = Vec::new();
        let mut rest = &text[..];
        while let Some(at) = rest.windows(mark.len()).position(|w| w == mark) {
            pieces.push(rest[..at].to_vec());
            rest = &rest[at + mark.len()..];
        }
        pieces.push(rest.to_vec());
        (pieces.len() == entities.len() + 1).then_some(SceneText { pieces })
    }

    /// Appends the scene with every entity stamped `t_ns`.
    pub(crate) fn write(&self, out: &mut Vec<u8>, t_ns: u64) {
        let stamp = serde_json::to_vec(&stamp_value(t_ns)).unwrap_or_default();
        for (i, piece) in self.pieces.iter().enumerate() {
            if i > 0 {
                out.extend_from_slice(&stamp);
            }
            out.extend_from_slice(piece);
        }
    }
}

/// A timestamp as the scene's entities hold it (a JSON value: its keys in serde_json's order).
pub(crate) fn stamp_value(t_ns: u64) -> Value {
    json!({"sec": t_ns / 1_000_000_000, "nsec": t_ns % 1_000_000_000})
}

/// The `/scene` message built as a value and serialised (the slow way, and the reference).
pub(crate) fn scene_json(entities: &[Value], t_ns: u64) -> Vec<u8> {
    let stamped: Vec<Value> = entities
        .iter()
        .map(|e| {
            let mut e = e.clone();
            e["timestamp"] = stamp_value(t_ns);
            e
        })
        .collect();
    serde_json::to_vec(&json!({"deletions": [], "entities": stamped})).unwrap_or_default()
}
