//! What recording costs: the time spent in the recorder against the time spent ticking a
//! built-in scenario, and the bytes per simulated second. A figure for BENCHMARKS.md, not a
//! test (wall time on a shared machine is no pass/fail criterion; the instruction counts there
//! are the repeatable figure). Run it alone:
//!
//! ```text
//! cargo run -p mobot-sim --example record_cost
//! ```

use std::io::Cursor;
use std::time::Instant;

use mobot_sim::record::{RecordOptions, Recorder, RecordingMeta};
use mobot_sim::session::Session;

const RUN_S: f64 = 10.0;

/// (recorder time / tick time, tick seconds, bytes, messages) of one recorded run.
fn once(options: RecordOptions) -> (f64, f64, u64, u64) {
    let b = mobot_sim::builtin::builtin("push-straight").unwrap();
    let mut session = Session::from_text("push-straight.toml", b.toml, Some(0)).unwrap();
    let meta = RecordingMeta {
        scenario_name: b.name.into(),
        scenario_toml: b.toml.into(),
        seed: 0,
        mobot_version: env!("CARGO_PKG_VERSION").into(),
    };
    let (mut ticking, mut recording) = (0.0, 0.0);
    let t0 = Instant::now();
    let mut rec =
        Recorder::with_options(Cursor::new(Vec::new()), &meta, session.runner(), options).unwrap();
    recording += t0.elapsed().as_secs_f64();
    while session.time() < RUN_S - 1e-9 {
        let t0 = Instant::now();
        let stop = session.step().unwrap();
        let t1 = Instant::now();
        rec.record_tick(session.runner()).unwrap();
        ticking += (t1 - t0).as_secs_f64();
        recording += t1.elapsed().as_secs_f64();
        assert!(stop.is_none(), "the scenario runs the whole {RUN_S} s");
    }
    let t0 = Instant::now();
    let stats = rec.finish().unwrap();
    recording += t0.elapsed().as_secs_f64();
    (recording / ticking, ticking, stats.bytes, stats.messages)
}

fn main() {
    // Best of five: a busy machine slows a run, never speeds it.
    let runs: Vec<_> = (0..5).map(|_| once(RecordOptions::default())).collect();
    let (share, ticking, bytes, messages) =
        runs.into_iter().min_by(|a, b| a.0.total_cmp(&b.0)).unwrap();
    println!(
        "push-straight: ticking {ticking:.3} s for {RUN_S} s simulated; recording adds {:.1} %; \
         {messages} messages, {:.1} kB per simulated second",
        share * 100.0,
        bytes as f64 / RUN_S / 1e3
    );
    println!("goal: at most 10 %");
}
