//! What the command-line tests share: running the `mobot` binary (plainly, or killed if it
//! hangs), reading its output, and a fresh directory per test.
#![allow(dead_code)]

use std::io::Read;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use mobot_sim::record::{Recorder, RecordingMeta};
use mobot_sim::session::Session;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};

/// Runs `mobot ARGS` to its end.
pub fn mobot(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mobot"))
        .args(args)
        .output()
        .expect("the mobot binary runs")
}

/// Bytes as text, invalid UTF-8 replaced.
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A path as an argument.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// An empty directory `name` under the target's scratch directory.
pub fn fresh_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A command still running after this long has hung.
pub const HANG_GUARD: Duration = Duration::from_secs(60);

/// What a command did: its exit code (`None`: killed by a signal), stdout, stderr.
pub struct Ran {
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `mobot ARGS`, killing it if it outlives [`HANG_GUARD`] (then `Err`).
pub fn mobot_guarded(args: &[&str]) -> Result<Ran, String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_mobot"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the mobot binary runs");
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut b = Vec::new();
            let _ = r.read_to_end(&mut b);
            b
        })
    };
    let out = drain(Box::new(child.stdout.take().unwrap()));
    let err = drain(Box::new(child.stderr.take().unwrap()));
    let deadline = Instant::now() + HANG_GUARD;
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("{args:?} still ran after {HANG_GUARD:?}: killed"));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Ok(Ran {
        code: status.code(),
        stdout: text(&out.join().unwrap()),
        stderr: text(&err.join().unwrap()),
    })
}

/// A property test's configuration: `cases` cases unless `PROPTEST_CASES` says otherwise, from
/// the fixed seed 15 unless `PROPTEST_RNG_SEED` does (every run the same cases), no persisted
/// failures.
pub fn proptest_config(cases: u32) -> Config {
    let env = |key: &str| std::env::var(key).ok().and_then(|v| v.parse().ok());
    Config {
        cases: env("PROPTEST_CASES").map_or(cases, |c: u64| c as u32),
        failure_persistence: None,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(env("PROPTEST_RNG_SEED").unwrap_or(15)),
        max_shrink_iters: 200,
        ..Config::default()
    }
}

/// The built-in `align` run with seed 0 for `seconds` (none: not a tick) and recorded into
/// `path` as `mobot run --record` does, its metadata claiming seed `claimed` (0: the truth).
pub fn record_align(path: &Path, claimed: u64, seconds: Option<f64>) {
    let toml = mobot_sim::builtin::builtin("align").unwrap().toml;
    let mut session = Session::from_text("align", toml, Some(0)).unwrap();
    let meta = RecordingMeta {
        scenario_name: "align".into(),
        scenario_toml: toml.into(),
        seed: claimed,
        mobot_version: "test".into(),
    };
    let mut rec = Recorder::create(path, &meta, session.runner()).unwrap();
    if let Some(t) = seconds {
        session.set_timeout(t).unwrap();
        session
            .run_with(|s| {
                rec.record_tick(s.runner()).unwrap();
                ControlFlow::Continue(())
            })
            .unwrap();
    }
    rec.finish().unwrap();
}
