//! `mobot replay FILE.mcap [--verify]`: what a recording holds, and with `--verify` whether the
//! simulation still produces it. Both read the file as a stream (memory does not grow with its
//! length). Verifying re-runs the embedded scenario text with the recorded seed ([`resim`]) and
//! compares the two message streams one log time at a time, whatever the order of the messages
//! of one log time; the first divergence names the channel, the time and both values. The re-run
//! ends where the recording does (a run given `--timeout` or stopped by a signal verifies).
//!
//! `--verify` exits 0 only when every message of a whole file reproduces: a file cut off is
//! reported (exit 2) even if what is left of it reproduces, and so is a file whose log times go
//! back. Verifying reads the file twice (a description, then the comparison).
//!
//! [`resim`]: super::resim

use std::collections::BTreeMap;
use std::path::Path;

use mobot_sim::record::{self, Compared, MessageStream, OutOfOrder, RecordError, Side};
use mobot_sim::session::Session;

use super::Failure;
use super::out::{escaped, out};
use super::render::bad_input;
use super::resim::Resim;

/// `mobot replay`.
pub fn replay(file: &Path, verify: bool) -> Result<(), Failure> {
    let stream = MessageStream::open(file).map_err(bad_input)?;
    describe(file, stream)?;
    if verify { self::verify(file) } else { Ok(()) }
}

/// Why `--verify` cannot go on, as bad input.
fn cannot(file: &Path, why: String) -> Failure {
    Failure::BadInput(format!("{}: {why}", file.display()))
}

/// `--verify`: re-runs the recording and compares.
fn verify(file: &Path) -> Result<(), Failure> {
    let mut rec = MessageStream::open(file).map_err(bad_input)?;
    let meta = rec.meta().clone();
    if meta.scenario_toml.trim().is_empty() {
        return Err(cannot(
            file,
            "the recording embeds no scenario file (a world built in code), so it cannot be \
             re-simulated"
                .into(),
        ));
    }
    let name = format!("{} (embedded scenario)", file.display());
    let session = Session::from_text(&name, &meta.scenario_toml, Some(meta.seed))
        .map_err(|e| Failure::BadInput(e.to_string()))?;
    let resim = Resim::new(session, &meta)
        .map_err(|e| Failure::Failed(Some(format!("error: re-recording failed: {e}"))))?;
    let mut again = MessageStream::from_reader("<re-run>", Box::new(resim))
        .map_err(|e| Failure::Failed(Some(format!("error: re-recording failed: {e}"))))?;
    // Where the recording is when its log times go back (its messages are counted from 0).
    let at = std::cell::Cell::new(0u64);
    let disorder = |o: OutOfOrder| match o.side {
        Side::A => RecordError::Corrupt {
            file: file.display().to_string(),
            reason: format!(
                "message {} (in the record at byte {}) has log time {} ns, after one at {} ns: \
                 --verify reads a recording in log-time order, as mobot writes it",
                o.index,
                at.get(),
                o.log_time,
                o.after
            ),
        },
        Side::B => RecordError::Corrupt {
            file: "<re-run>".into(),
            reason: format!("log time {} ns after {} ns", o.log_time, o.after),
        },
    };
    let compared = record::compare(
        || {
            let m = rec.next_message();
            at.set(rec.last_offset());
            m
        },
        || again.next_message(),
        disorder,
        true,
    )
    .map_err(|e| match e {
        RecordError::Io { ref file, .. } if file == "<re-run>" => {
            Failure::Failed(Some(format!("error: re-running failed: {e}")))
        }
        e => bad_input(e),
    })?;
    match compared {
        Compared::Diverged(d) => Err(Failure::Failed(Some(format!(
            "{}: the re-run DIVERGES from the recording: {}",
            file.display(),
            escaped(&d.to_string())
        )))),
        Compared::Same { messages } => {
            if let Some(t) = rec.truncated() {
                return Err(cannot(
                    file,
                    format!(
                        "NOT verified: the file is cut off after {} of {} bytes ({}); the {messages} \
                         messages before the cut reproduce, what was cut cannot be checked",
                        t.valid_bytes, t.total_bytes, t.reason
                    ),
                ));
            }
            out(format_args!(
                "verified: re-running {} with seed {} reproduces all {messages} messages\n",
                escaped(&meta.scenario_name),
                meta.seed,
            ));
            Ok(())
        }
    }
}

/// Prints what the recording is: scenario, seed, versions, length, and messages per topic.
fn describe(file: &Path, mut rec: MessageStream<'_>) -> Result<(), Failure> {
    let mut topics: BTreeMap<String, u64> = BTreeMap::new();
    let mut kinds: BTreeMap<String, u64> = BTreeMap::new();
    let (mut messages, mut end) = (0u64, 0u64);
    while let Some(m) = rec.next_message().map_err(bad_input)? {
        messages += 1;
        end = end.max(m.log_time);
        if m.topic == "/events" {
            if let Some(k) = m.data.get("kind").and_then(|k| k.as_str()) {
                *kinds.entry(k.to_string()).or_insert(0) += 1;
            }
        }
        match topics.get_mut(&m.topic) {
            Some(n) => *n += 1,
            None => {
                topics.insert(m.topic, 1);
            }
        }
    }
    let meta = rec.meta();
    let mut text = format!(
        "{}: scenario `{}`, seed {}, recorded by mobot {} ({})\n",
        escaped(&file.display().to_string()),
        escaped(&meta.scenario_name),
        meta.seed,
        escaped(&meta.mobot_version),
        escaped(rec.library())
    );
    text += &format!(
        "  {:.2} s simulated, {messages} messages on {} topics\n",
        end as f64 * 1e-9,
        topics.len()
    );
    for (topic, n) in &topics {
        text += &format!("  {}: {n}\n", escaped(topic));
    }
    if !kinds.is_empty() {
        let list: Vec<String> = kinds
            .iter()
            .map(|(k, n)| format!("{} {n}", escaped(k)))
            .collect();
        text += &format!("  events: {}\n", list.join(", "));
    }
    if let Some(t) = rec.truncated() {
        text += &format!(
            "  warning: the file is cut off after {} of {} bytes ({}); what follows is lost\n",
            t.valid_bytes,
            t.total_bytes,
            escaped(&t.reason)
        );
    }
    out(format_args!("{text}"));
    Ok(())
}
