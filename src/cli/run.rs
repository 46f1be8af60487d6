//! `mobot run SCENARIO|FILE.toml`: load, run to the goal (or the timeout, or the programs' end),
//! optionally record and draw, and report. Ctrl-C stops the run at the next tick, finishes the
//! recording, and still reports.

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::Args;

use mobot_sim::record::{self, Recorder, RecordingMeta, RenderOptions};
use mobot_sim::session::{GoalStatus, Reason, Session, Summary};

use super::out::{escaped, note, out, say};
use super::paths::{Output, check_outputs};
use super::progress::Progress;
use super::render::bad_input;
use super::{Failure, json};

/// The arguments of `mobot run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// A built-in scenario's name (see `mobot scenarios`) or a scenario file (.toml).
    pub scenario: String,
    /// Seed every random stream with N instead of the file's `seed`.
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Record the run as MCAP (opens in Foxglove; `mobot replay --verify` checks it).
    #[arg(long, value_name = "OUT.mcap")]
    pub record: Option<PathBuf>,
    /// Draw a picture of the run (.svg or .png).
    #[arg(long, value_name = "OUT.svg|OUT.png")]
    pub picture: Option<PathBuf>,
    /// Simulated seconds allowed, instead of the goal's `timeout` (at most that).
    #[arg(long, value_name = "SECONDS", value_parser = positive_seconds)]
    pub timeout: Option<f64>,
    /// Print the summary as one JSON object (and no progress bar).
    #[arg(long)]
    pub json: bool,
    /// No progress bar and no summary: the exit status tells.
    #[arg(long, short)]
    pub quiet: bool,
}

fn positive_seconds(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 => Ok(t),
        Ok(t) => Err(format!("must be a positive number of seconds, got {t}")),
        Err(e) => Err(format!("not a number of seconds: {e}")),
    }
}

/// The recording of a run drawn but not kept (`--picture` without `--record`): a file in the
/// temporary directory, so that memory does not grow with the run; removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new() -> Scratch {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let name = format!("mobot-picture-{}-{nanos}.mcap", std::process::id());
        Scratch(std::env::temp_dir().join(name))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// What a recording needs to be replayed.
pub fn meta(session: &Session) -> RecordingMeta {
    RecordingMeta {
        scenario_name: session.scenario().name.clone(),
        scenario_toml: session.source().text.clone(),
        seed: session.seed(),
        mobot_version: env!("CARGO_PKG_VERSION").to_string(),
    }
}

/// `mobot run`.
pub fn run(args: &RunArgs) -> Result<(), Failure> {
    check_paths(args)?;
    let mut session =
        Session::open(&args.scenario, args.seed).map_err(|e| Failure::BadInput(e.to_string()))?;
    if let Some(t) = args.timeout {
        session
            .set_timeout(t)
            .map_err(|e| Failure::BadInput(format!("--timeout {t}: {e}")))?;
    }
    let meta = meta(&session);
    let scratch = (args.record.is_none() && args.picture.is_some()).then(Scratch::new);
    let recording = args
        .record
        .as_deref()
        .or(scratch.as_ref().map(|s| s.0.as_path()));
    let mut sink = match recording {
        Some(path) => Some(Recorder::create(path, &meta, session.runner()).map_err(bad_input)?),
        None => None,
    };

    let interrupted = Arc::new(AtomicBool::new(false));
    {
        let flag = interrupted.clone();
        // SIGINT, SIGTERM and SIGHUP alike (ctrlc's `termination`). A second handler cannot be
        // installed (only in tests that call this twice): then they keep their default.
        let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    }
    let progress = Progress::new(&session, !(args.quiet || args.json));
    let mut record_failed = None;
    let result = session.run_with(|s| {
        if let Some(sink) = &mut sink {
            if let Err(e) = sink.record_tick(s.runner()) {
                record_failed = Some(e);
                return ControlFlow::Break(());
            }
        }
        progress.tick(s);
        if interrupted.load(Ordering::SeqCst) {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    progress.finish();
    if let (Err(e), Some(sink)) = (&result, &mut sink) {
        // The file says why it ends; a failure to say so is secondary to the run's.
        let _ = sink.record_error(session.runner(), e);
    }
    let finished = sink.map(Recorder::finish);
    let summary = result.map_err(|e| {
        Failure::Failed(Some(format!(
            "error: the simulation failed at {:.3} s: {e}",
            session.time()
        )))
    })?;
    if let Some(e) = record_failed {
        return Err(Failure::Failed(Some(format!(
            "error: recording failed: {e}"
        ))));
    }
    if let Some(Err(e)) = finished {
        return Err(Failure::Failed(Some(format!(
            "error: recording failed: {e}"
        ))));
    }
    if let (Some(picture), Some(recording)) = (&args.picture, recording) {
        record::render_file(recording, picture, &RenderOptions::default()).map_err(bad_input)?;
    }
    drop(scratch);

    if args.json {
        say!("{}", json::summary(&summary));
    } else if !args.quiet {
        print_summary(&summary);
    }
    if !args.quiet {
        if let Some(p) = &args.record {
            note!("recorded {}", escaped(&p.display().to_string()));
        }
        if let Some(p) = &args.picture {
            note!("drew {}", escaped(&p.display().to_string()));
        }
    }
    match summary.reason {
        Reason::Interrupted if !summary.success => Err(Failure::Interrupted),
        _ if summary.success => Ok(()),
        _ => Err(Failure::Failed(None)),
    }
}

/// The outputs checked before the run: a recording (.mcap) and a picture (.svg, .png), neither
/// the other nor the scenario file.
fn check_paths(args: &RunArgs) -> Result<(), Failure> {
    let mut outputs = Vec::new();
    if let Some(p) = &args.record {
        outputs.push(Output {
            flag: "--record",
            path: p,
            exts: &["mcap"],
        });
    }
    if let Some(p) = &args.picture {
        outputs.push(Output {
            flag: "--picture",
            path: p,
            exts: &["svg", "png"],
        });
    }
    let input = Path::new(&args.scenario);
    let inputs: &[(&str, &Path)] = if input.is_file() {
        &[("the scenario file being run", input)]
    } else {
        &[]
    };
    check_outputs(&outputs, inputs)
}

/// The human-readable summary (names escaped).
fn print_summary(s: &Summary) {
    let mut text = Vec::new();
    let _ = write_summary(&mut text, s);
    out(format_args!("{}", String::from_utf8_lossy(&text)));
}

fn write_summary(out: &mut impl std::io::Write, s: &Summary) -> std::io::Result<()> {
    let verdict = match (s.success, s.reason) {
        (true, _) => "goal met".to_string(),
        (false, Reason::Timeout) => "goal NOT met: time is up".to_string(),
        (false, Reason::Strayed) => "goal NOT met: the object left the path".to_string(),
        (false, Reason::Finished) => "goal NOT met: every program ended".to_string(),
        (false, Reason::Interrupted) => "stopped by Ctrl-C or SIGTERM".to_string(),
        (false, Reason::Until) => "goal NOT met".to_string(),
    };
    writeln!(
        out,
        "{} (seed {}): {verdict} [{}] at {:.1} s simulated in {:.2} s wall, {:.0}x real time, {} ticks",
        escaped(&s.scenario),
        s.seed,
        s.reason,
        s.sim_time_s,
        s.wall_time_s,
        s.realtime_factor,
        s.ticks
    )?;
    if let Some(g) = &s.goal {
        writeln!(out, "  goal: {}", goal_text(g))?;
    }
    for o in &s.objects {
        writeln!(
            out,
            "  {}: moved {:.0} mm, turned {:+.1}°, now at ({:.0}, {:.0}) mm heading {:.1}°",
            escaped(&o.name),
            o.distance,
            o.turned,
            o.pose[0],
            o.pose[1],
            o.pose[2]
        )?;
    }
    for r in &s.robots {
        writeln!(
            out,
            "  {}: {} impediments; bus {} writes sent, {} skipped by the cache, {} reads",
            escaped(&r.name),
            r.impediments,
            r.bus.writes_sent,
            r.bus.writes_skipped,
            r.bus.reads
        )?;
    }
    let events: Vec<String> = s
        .events
        .iter()
        .map(|(k, n)| format!("{} {n}", escaped(k)))
        .collect();
    writeln!(out, "  events: {}", events.join(", "))?;
    Ok(())
}

fn goal_text(g: &GoalStatus) -> String {
    let mut parts = Vec::new();
    if let Some((t, need)) = g.turned {
        parts.push(format!(
            "{} turned {t:.1}° of {need:.0}°",
            escaped(&g.object)
        ));
    }
    if let Some((d, tol)) = g.reach {
        parts.push(format!(
            "{} is {d:.0} mm from the target (within {tol:.0} mm)",
            escaped(&g.object)
        ));
    }
    if let Some(f) = g.follow {
        parts.push(format!(
            "{} strayed at most {:.0} mm from the path (within {:.0} mm), {:.0} mm from its end",
            escaped(&g.object),
            f.worst,
            f.tolerance,
            f.to_end
        ));
    }
    parts.join("; ")
}
