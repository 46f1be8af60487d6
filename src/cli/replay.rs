//! `mobot replay FILE.mcap [--verify]`: what a recording holds, and with `--verify` whether the
//! simulation still produces it. Verifying re-runs the embedded scenario text with the recorded
//! seed into an in-memory recording, exactly as `mobot run --record` recorded it (a recorder
//! sampling after every tick), up to the recording's end time, and compares the decoded message
//! streams; the first divergence names the channel, the time and both values.

use std::collections::BTreeMap;
use std::io::Cursor;
use std::ops::ControlFlow;
use std::path::Path;

use mobot_sim::record::{self, Recorder, Recording};
use mobot_sim::session::Session;

use super::Failure;
use super::render::bad_input;

/// `mobot replay`.
pub fn replay(file: &Path, verify: bool) -> Result<(), Failure> {
    let rec = record::read(file).map_err(bad_input)?;
    describe(file, &rec);
    if !verify {
        return Ok(());
    }
    if rec.meta.scenario_toml.trim().is_empty() {
        return Err(Failure::BadInput(format!(
            "{}: the recording embeds no scenario file (a world built in code), so it cannot be \
             re-simulated",
            file.display()
        )));
    }
    let again = resimulate(file, &rec)?;
    match record::first_divergence(&rec, &again) {
        Some(d) => Err(Failure::Failed(Some(format!(
            "{}: the re-run DIVERGES from the recording: {d}",
            file.display()
        )))),
        None => {
            println!(
                "verified: re-running {} with seed {} reproduces all {} messages",
                rec.meta.scenario_name,
                rec.meta.seed,
                rec.messages.len()
            );
            Ok(())
        }
    }
}

/// Re-runs `rec`'s scenario and seed into memory and reads the result back.
fn resimulate(file: &Path, rec: &Recording) -> Result<Recording, Failure> {
    let name = format!("{} (embedded scenario)", file.display());
    let mut session = Session::from_text(&name, &rec.meta.scenario_toml, Some(rec.meta.seed))
        .map_err(|e| Failure::BadInput(e.to_string()))?;
    let end = rec.end_time_s();
    if end > 0.0 {
        // The recorded run may have been given --timeout or stopped by Ctrl-C: end where it did.
        session
            .set_timeout(end)
            .map_err(|e| Failure::BadInput(e.to_string()))?;
    }
    let mut memory = Cursor::new(Vec::new());
    {
        let mut recorder =
            Recorder::new(&mut memory, &rec.meta, session.runner()).map_err(bad_input)?;
        let mut failed = None;
        let result = session.run_with(|s| match recorder.record_tick(s.runner()) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                failed = Some(e);
                ControlFlow::Break(())
            }
        });
        if let Err(e) = &result {
            let _ = recorder.record_error(session.runner(), e);
        }
        if let Some(e) = failed {
            return Err(Failure::Failed(Some(format!(
                "error: re-recording failed: {e}"
            ))));
        }
        recorder
            .finish()
            .map_err(|e| Failure::Failed(Some(format!("error: re-recording failed: {e}"))))?;
    }
    record::read_bytes(memory.get_ref()).map_err(bad_input)
}

/// Prints what the recording is: scenario, seed, versions, length, and messages per topic.
fn describe(file: &Path, rec: &Recording) {
    println!(
        "{}: scenario `{}`, seed {}, recorded by mobot {} ({})",
        file.display(),
        rec.meta.scenario_name,
        rec.meta.seed,
        rec.meta.mobot_version,
        rec.library
    );
    let mut topics: BTreeMap<&str, usize> = BTreeMap::new();
    for m in &rec.messages {
        *topics.entry(m.topic.as_str()).or_insert(0) += 1;
    }
    println!(
        "  {:.2} s simulated, {} messages on {} topics",
        rec.end_time_s(),
        rec.messages.len(),
        topics.len()
    );
    for (topic, n) in &topics {
        println!("  {topic}: {n}");
    }
    let mut kinds: BTreeMap<String, usize> = BTreeMap::new();
    for m in rec.on("/events") {
        if let Some(k) = m.data.get("kind").and_then(|k| k.as_str()) {
            *kinds.entry(k.to_string()).or_insert(0) += 1;
        }
    }
    if !kinds.is_empty() {
        let list: Vec<String> = kinds.iter().map(|(k, n)| format!("{k} {n}")).collect();
        println!("  events: {}", list.join(", "));
    }
    if let Some(t) = &rec.truncated {
        println!(
            "  warning: the file is cut off after {} of {} bytes ({}); what follows is lost",
            t.valid_bytes, t.total_bytes, t.reason
        );
    }
}
