//! The recorder: what a recording holds, read back by our reader and by the official Python
//! reader (CRCs, JSON Schemas); record A = record B; nothing lost on a panic, a blow-up or a cut;
//! errors that name the file; the picture; bytes per simulated second and the cost.

use std::io::Cursor;
use std::path::{Path, PathBuf};
use std::process::Command;

use mobot_core::Outcome;
use mobot_sim::record::{
    self, RecordError, RecordOptions, Recorder, Recording, RecordingMeta, RenderOptions,
};
use mobot_sim::runner::Runner;
use mobot_sim::{SimError, Twist, load, scenario};

/// TOMMY pushes a box into a wall until it stalls (contact made, impediment), backs off
/// (contact broken) and turns; LILY drives, loses its wheelbase's memory (module reset, so the
/// cache writes out with a warning), turns, and runs into the wall (a collision).
const SCENARIO: &str = r#"
name = "record-test"
description = "Pushing a box into a wall; a module reset; a collision"
seed = 7

[world]
physics_hz = 1000
control_hz = 100

[[robot]]
name = "tommy"
model = "tommy"
pose = [0.0, 0.0, 0.0]
program = "idle"

[[robot]]
name = "lily"
model = "lily"
pose = [0.0, -1200.0, 0.0]
program = "idle"

[[object]]
name = "box"
shape = "box"
size = [600.0, 600.0]
pose = [600.0, 0.0, 0.0]
mass = 10.0
friction = 0.5
surface_friction = 0.3

[[wall]]
name = "east"
start = [1500.0, -2000.0]
end = [1500.0, 2000.0]
thickness = 100.0
"#;

/// Simulated seconds each test run lasts.
const RUN_S: f64 = 10.0;

fn meta(seed: u64) -> RecordingMeta {
    RecordingMeta {
        scenario_name: "record-test".into(),
        scenario_toml: SCENARIO.into(),
        seed,
        mobot_version: env!("CARGO_PKG_VERSION").into(),
    }
}

/// The scenario's runner with its two programs spawned.
fn runner(seed: u64) -> Runner {
    let s = scenario::parse("record-test.toml", SCENARIO).unwrap();
    let mut run = Runner::from_loaded(load::load(&s, Some(seed)).unwrap()).unwrap();
    let tommy = run.find("tommy").unwrap();
    let lily = run.find("lily").unwrap();
    run.spawn(tommy, |r| async move {
        let pushed = r
            .tolerate_impediments(async { r.translate().vel(300.0).await })
            .await;
        assert_eq!(pushed, Ok(Outcome::Impediment), "the box reached the wall");
        let _ = r.translate().by(-250.0).await;
        let _ = r.rotate().by(90.0).await;
    })
    .unwrap();
    run.spawn(lily, |r| async move {
        let _ = r.translate().by(300.0).await;
        let _ = r.rotate().by(30.0).await;
        let _ = r.rotate().by(-30.0).await;
        let _ = r
            .tolerate_impediments(async { r.translate().vel(300.0).await })
            .await;
        let _ = r.translate().by(-200.0).await;
    })
    .unwrap();
    run
}

/// Runs the scenario for `seconds`, recording every tick; the module reset comes at 1.5 s.
fn record_run<W: std::io::Write + std::io::Seek>(
    run: &mut Runner,
    rec: &mut Recorder<W>,
    seconds: f64,
) {
    let lily = run.body(run.find("lily").unwrap()).unwrap();
    while run.world().time() < seconds - 1e-9 {
        if run.ticks() == 150 {
            run.world().robot_bus(lily).unwrap().inject_module_reset();
        }
        run.tick().unwrap();
        rec.record_tick(run).unwrap();
    }
}

fn record_to_bytes(seed: u64, options: RecordOptions) -> (Vec<u8>, Runner) {
    let mut cursor = Cursor::new(Vec::new());
    let mut run = runner(seed);
    let mut rec = Recorder::with_options(&mut cursor, &meta(seed), &run, options).unwrap();
    record_run(&mut run, &mut rec, RUN_S);
    rec.finish().unwrap();
    (cursor.into_inner(), run)
}

fn tmp(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("record-tests");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn record_to_file(path: &Path, seed: u64) -> (record::RecordStats, Runner) {
    let mut run = runner(seed);
    let mut rec = Recorder::create(path, &meta(seed), &run).unwrap();
    record_run(&mut run, &mut rec, RUN_S);
    (rec.finish().unwrap(), run)
}

fn count_kind(rec: &Recording, kind: &str) -> usize {
    rec.on("/events").filter(|m| m.data["kind"] == kind).count()
}

#[test]
fn a_recording_reads_back_with_every_channel_and_the_worlds_values() {
    let path = tmp("every-channel.mcap");
    let (stats, run) = record_to_file(&path, 7);
    let rec = record::read(&path).unwrap();
    assert_eq!(
        rec.meta,
        meta(7),
        "scenario text, seed and version come back"
    );
    assert_eq!(rec.truncated, None);
    assert_eq!(rec.library, record::LIBRARY);
    assert_eq!(rec.messages.len() as u64, stats.messages);
    assert_eq!(stats.bytes, std::fs::metadata(&path).unwrap().len());
    assert!((stats.sim_time_s - RUN_S).abs() < 1e-6);
    for topic in [
        "/scene",
        "/tf",
        "/log",
        "/events",
        "/robot/tommy/sensors",
        "/robot/tommy/motion",
        "/robot/tommy/bus",
        "/robot/lily/sensors",
        "/robot/lily/motion",
        "/robot/lily/bus",
        "/object/box/pose",
    ] {
        assert!(rec.topics().contains(&topic), "no message on {topic}");
    }
    // Sensors every control tick (and none at time zero), the scene rate at 10 Hz from t = 0.
    let ticks = run.ticks() as usize;
    assert_eq!(rec.on("/robot/tommy/sensors").count(), ticks);
    assert_eq!(rec.on("/tf").count(), (RUN_S * 10.0) as usize + 1);
    assert_eq!(rec.on("/scene").count(), RUN_S as usize + 1);
    // Every event of the runner's log is there, once.
    let log = run.log();
    assert_eq!(
        rec.on("/events").count(),
        log.len(),
        "one /events message per logged event"
    );
    assert_eq!(rec.on("/log").count(), log.len());
    for kind in [
        "impediment",
        "contact_change",
        "contact_break",
        "collision",
        "cache_write_out",
    ] {
        let want = log.iter().filter(|l| l.event.name() == kind).count();
        assert!(want > 0, "the scenario produces a {kind}");
        assert_eq!(count_kind(&rec, kind), want, "{kind} events");
    }
    let warning = rec
        .on("/log")
        .find(|m| m.data["message"].as_str().unwrap().contains("module reset"))
        .expect("the write-out after the reset is logged");
    assert_eq!(warning.data["level"], 3, "as a warning");
    assert_eq!(warning.data["name"], "lily");
    // Motions: every start has an end with its result.
    let motions: Vec<_> = rec.on("/robot/tommy/motion").collect();
    let starts = motions
        .iter()
        .filter(|m| m.data["phase"] == "start")
        .count();
    let ends = motions.iter().filter(|m| m.data["phase"] == "end").count();
    assert_eq!((starts, ends), (3, 3));
    assert_eq!(motions[1].data["result"], "impediment", "the push stalled");
    // The last samples are the world's values, bit for bit.
    let body = run.world().find("box").unwrap();
    let p = run.world().pose(body).unwrap();
    let last = rec.on("/object/box/pose").last().unwrap();
    assert_eq!(last.log_time, (RUN_S * 1e9) as u64);
    assert_eq!(last.data["x_mm"].as_f64().unwrap(), p.x * 1e3);
    assert_eq!(
        last.data["turned_deg"].as_f64().unwrap(),
        run.world().turned(body).unwrap().to_degrees()
    );
    assert!(p.x * 1e3 > 1140.0, "the box was pushed to the wall");
    let tf = rec.on("/tf").last().unwrap();
    let t = tf.data["transforms"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["child_frame_id"] == "tommy")
        .unwrap();
    let tommy = run
        .world()
        .pose(run.world().find("tommy").unwrap())
        .unwrap();
    assert_eq!(t["translation"]["y"].as_f64().unwrap(), tommy.y);
    let core = run.core(run.find("lily").unwrap()).unwrap();
    let bus = rec.on("/robot/lily/bus").last().unwrap();
    assert_eq!(
        bus.data["writes_sent"].as_u64().unwrap(),
        core.bus_stats().writes_sent
    );
    assert_eq!(bus.data["reads"].as_u64().unwrap(), core.bus_stats().reads);
    // Bumpers: tommy's front switches were closed while it pushed.
    assert!(
        rec.on("/robot/tommy/sensors")
            .any(|m| m.data["bumpers"].as_u64().unwrap() != 0)
    );
    println!(
        "{} messages, {} bytes for {RUN_S} s: {:.0} bytes per simulated second",
        stats.messages,
        stats.bytes,
        stats.bytes as f64 / RUN_S
    );
}

#[test]
fn recording_leaves_the_run_unchanged() {
    // The recorder reads the bus around the cache: the run's bus counts are the same with and
    // without it, and so is the world.
    let mut plain = runner(7);
    let lily = plain.body(plain.find("lily").unwrap()).unwrap();
    while plain.world().time() < RUN_S - 1e-9 {
        if plain.ticks() == 150 {
            plain.world().robot_bus(lily).unwrap().inject_module_reset();
        }
        plain.tick().unwrap();
    }
    let (_, recorded) = record_to_bytes(7, RecordOptions::default());
    assert_eq!(plain.world().state_hash(), recorded.world().state_hash());
    for id in plain.robots() {
        assert_eq!(
            plain.core(id).unwrap().bus_stats(),
            recorded.core(id).unwrap().bus_stats()
        );
    }
}

#[test]
fn record_a_record_b_equal_and_another_seed_diverges() {
    let seeds = [7, 7, 8];
    let recordings: Vec<Recording> = std::thread::scope(|s| {
        let handles: Vec<_> = seeds
            .iter()
            .map(|&seed| {
                s.spawn(move || {
                    let (bytes, _) = record_to_bytes(seed, RecordOptions::default());
                    record::read_bytes(&bytes).unwrap()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let (a, b, c) = (&recordings[0], &recordings[1], &recordings[2]);
    assert!(a.messages.len() > 1000);
    assert_eq!(
        record::first_divergence(a, b),
        None,
        "same scenario and seed"
    );
    assert_eq!(a.messages, b.messages);
    let d = record::first_divergence(a, c).expect("another seed, other noise");
    let text = d.to_string();
    println!("seed 7 vs seed 8: {text}");
    assert!(text.contains(&d.topic) && text.contains(" s"), "{text}");
    assert!(!d.field.is_empty(), "names the field: {text}");
    // The first divergence is the first message that differs.
    assert_eq!(a.messages[..d.index], c.messages[..d.index]);
    assert_ne!(a.messages[d.index], c.messages[d.index]);
}

#[test]
fn the_official_reader_validates_every_message_against_its_schema() {
    let path = tmp("python-check.mcap");
    record_to_file(&path, 7);
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check_recording.py");
    let mut cmd = Command::new("python3");
    cmd.arg(&script).arg(&path);
    for topic in [
        "/scene",
        "/tf",
        "/log",
        "/events",
        "/robot/lily/sensors",
        "/object/box/pose",
    ] {
        cmd.args(["--expect-topic", topic]);
    }
    let out = cmd.output().expect("python3 runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("{stdout}{stderr}");
    assert!(out.status.success(), "check_recording.py failed: {stderr}");
    assert!(stdout.contains("messages valid"));
}

#[test]
fn the_checker_rejects_a_message_that_breaks_its_schema() {
    // A file written by the official Python writer, whose one message lacks a required field.
    let path = tmp("python-bad-message.mcap");
    let script = r#"
import json, sys
from mcap.writer import Writer
with open(sys.argv[1], "wb") as f:
    w = Writer(f)
    w.start(profile="", library="mobot-sim/test")
    schema = {"title": "foxglove.Log", "type": "object", "required": ["level", "message"],
              "properties": {"level": {"type": "integer"}, "message": {"type": "string"}}}
    sid = w.register_schema("foxglove.Log", "jsonschema", json.dumps(schema).encode())
    cid = w.register_channel("/log", "json", sid)
    w.add_message(cid, log_time=0, publish_time=0, data=json.dumps({"level": 2}).encode())
    w.finish()
"#;
    let made = Command::new("python3")
        .args(["-c", script])
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        made.status.success(),
        "{}",
        String::from_utf8_lossy(&made.stderr)
    );
    let checker = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check_recording.py");
    let out = Command::new("python3")
        .arg(&checker)
        .arg(&path)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("/log") && stderr.contains("message"),
        "{stderr}"
    );
}

#[test]
fn a_corrupt_file_fails_both_readers() {
    // A byte flipped inside a chunk fails its CRC, in the official reader and in ours.
    let path = tmp("python-corrupt.mcap");
    record_to_file(&path, 7);
    let mut bytes = std::fs::read(&path).unwrap();
    let at = bytes.len() / 2;
    bytes[at] ^= 0x5a;
    std::fs::write(&path, &bytes).unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check_recording.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(&path)
        .output()
        .unwrap();
    assert!(!out.status.success(), "a corrupt file must fail the check");
    let err = record::read(&path).unwrap_err();
    assert!(matches!(err, RecordError::Corrupt { .. }), "{err}");
    assert!(err.to_string().contains("python-corrupt.mcap"), "{err}");
}

#[test]
fn a_cut_off_recording_reads_up_to_its_last_complete_chunk() {
    let chunk = 8 * 1024;
    let options = RecordOptions {
        chunk_size: chunk,
        ..RecordOptions::default()
    };
    let mut cursor = Cursor::new(Vec::new());
    let mut run = runner(7);
    let mut rec = Recorder::with_options(&mut cursor, &meta(7), &run, options).unwrap();
    record_run(&mut run, &mut rec, 3.0);
    rec.finish().unwrap();
    let bytes = cursor.into_inner();
    let full = record::read_bytes(&bytes).unwrap();
    let largest = full
        .messages
        .iter()
        .map(|m| m.data.to_string().len())
        .max()
        .unwrap() as u64;
    let mut last_count = 0;
    let mut offsets: Vec<usize> = (1..=60).map(|i| i * bytes.len() / 61).collect();
    offsets.extend([1, 8, 20, bytes.len() - 30, bytes.len() - 1]);
    offsets.sort();
    for off in offsets {
        match record::read_bytes(&bytes[..off]) {
            Err(RecordError::Truncated { valid_bytes, .. }) => {
                assert!(last_count == 0 && valid_bytes <= off as u64, "cut at {off}");
            }
            Err(e) => panic!("cut at {off}: {e}"),
            Ok(r) => {
                let t = r.truncated.clone().expect("a cut file says so");
                assert_eq!(r.meta, full.meta, "cut at {off}");
                assert!(t.valid_bytes <= off as u64 && t.total_bytes == off as u64);
                assert_eq!(
                    r.messages[..],
                    full.messages[..r.messages.len()],
                    "a prefix"
                );
                assert!(
                    r.messages.len() >= last_count,
                    "more file, no fewer messages"
                );
                // What is lost is at most the record being written: one chunk (the first one,
                // with the schemas and the scene, is larger; records of the summary, such as
                // the repeated schemas, lose no message).
                let lost_messages = r.messages.len() < full.messages.len();
                assert!(
                    r.messages.is_empty()
                        || !lost_messages
                        || off as u64 - t.valid_bytes <= chunk + largest + 4096,
                    "cut at {off} lost {} bytes",
                    off as u64 - t.valid_bytes
                );
                // Reading just the intact part gives the same messages.
                let again = record::read_bytes(&bytes[..t.valid_bytes as usize]).unwrap();
                assert_eq!(again.messages.len(), r.messages.len());
                last_count = r.messages.len();
            }
        }
    }
    // Cut inside the summary or footer: every message is still there.
    assert_eq!(last_count, full.messages.len());
    let early = record::read_bytes(&bytes[..20]).unwrap_err();
    assert!(early.to_string().contains("truncated"), "{early}");
}

#[test]
fn a_panic_still_finishes_the_file() {
    let path = tmp("panic.mcap");
    let p = path.clone();
    let result = std::panic::catch_unwind(move || {
        let mut run = runner(7);
        let mut rec = Recorder::create(&p, &meta(7), &run).unwrap();
        for _ in 0..120 {
            run.tick().unwrap();
            rec.record_tick(&run).unwrap();
        }
        panic!("a program bug");
    });
    assert!(result.is_err());
    let rec = record::read(&path).unwrap();
    assert_eq!(
        rec.truncated, None,
        "summary and footer were written on drop"
    );
    let last = rec.on("/log").last().unwrap();
    assert!(last.data["message"].as_str().unwrap().contains("panic"));
    assert_eq!(rec.on("/robot/lily/sensors").count(), 120);
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check_recording.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_blown_up_world_still_ends_the_file_properly() {
    let path = tmp("blow-up.mcap");
    let mut run = runner(7);
    let mut rec = Recorder::create(&path, &meta(7), &run).unwrap();
    for _ in 0..50 {
        run.tick().unwrap();
        rec.record_tick(&run).unwrap();
    }
    let body = run.world().find("box").unwrap();
    run.world_mut()
        .set_velocity(
            body,
            Twist {
                vx: f64::NAN,
                vy: 0.0,
                omega: 0.0,
            },
        )
        .unwrap();
    let err = run.tick().unwrap_err();
    assert!(matches!(err, SimError::BlowUp(_)));
    rec.record_tick(&run).unwrap();
    rec.record_error(&run, &err).unwrap();
    // The poisoned world keeps refusing; the recorder keeps recording what it can.
    assert!(run.tick().is_err());
    rec.record_tick(&run).unwrap();
    let stats = rec.finish().unwrap();
    let rec = record::read(&path).unwrap();
    assert_eq!(rec.truncated, None);
    assert_eq!(rec.messages.len() as u64, stats.messages);
    let blow = rec
        .on("/events")
        .find(|m| m.data["kind"] == "blow_up")
        .unwrap();
    assert_eq!(blow.data["robot"], "box");
    assert_eq!(blow.data["severity"], "error");
    let log = rec.on("/log").find(|m| m.data["level"] == 4).unwrap();
    assert!(
        log.data["message"].as_str().unwrap().contains("blew up"),
        "{}",
        log.data
    );
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/check_recording.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// An MCAP file another tool could have written: header, data end, empty summary, footer.
fn foreign_mcap() -> Vec<u8> {
    fn string(out: &mut Vec<u8>, s: &str) {
        out.extend((s.len() as u32).to_le_bytes());
        out.extend(s.as_bytes());
    }
    fn record(out: &mut Vec<u8>, op: u8, body: &[u8]) {
        out.push(op);
        out.extend((body.len() as u64).to_le_bytes());
        out.extend(body);
    }
    let magic = b"\x89MCAP0\r\n";
    let mut out = magic.to_vec();
    let mut header = Vec::new();
    string(&mut header, "");
    string(&mut header, "other-tool 1.0");
    record(&mut out, 0x01, &header);
    record(&mut out, 0x0f, &0u32.to_le_bytes());
    let mut footer = Vec::new();
    footer.extend(0u64.to_le_bytes());
    footer.extend(0u64.to_le_bytes());
    footer.extend(0u32.to_le_bytes());
    record(&mut out, 0x02, &footer);
    out.extend(magic);
    out
}

#[test]
fn bad_files_are_errors_that_name_the_file_and_the_problem() {
    let missing = tmp("no-such-file.mcap");
    let _ = std::fs::remove_file(&missing);
    let e = record::read(&missing).unwrap_err();
    assert!(matches!(e, RecordError::Missing { .. }), "{e}");
    assert!(e.to_string().contains("no-such-file.mcap") && e.to_string().contains("no such file"));

    let text = tmp("not-mcap.mcap");
    std::fs::write(&text, "name = \"a scenario, not a recording\"\n").unwrap();
    let e = record::read(&text).unwrap_err();
    assert!(matches!(e, RecordError::NotMcap { .. }), "{e}");
    assert!(e.to_string().contains("not-mcap.mcap") && e.to_string().contains("not an MCAP"));

    let other = tmp("other-tool.mcap");
    std::fs::write(&other, foreign_mcap()).unwrap();
    let e = record::read(&other).unwrap_err();
    assert!(matches!(e, RecordError::ForeignMcap { .. }), "{e}");
    assert!(
        e.to_string().contains("other-tool.mcap") && e.to_string().contains("other-tool 1.0"),
        "{e}"
    );

    let cut = tmp("cut.mcap");
    let full = tmp("cut-source.mcap");
    record_to_file(&full, 7);
    std::fs::write(&cut, &std::fs::read(&full).unwrap()[..30]).unwrap();
    let e = record::read(&cut).unwrap_err();
    assert!(matches!(e, RecordError::Truncated { .. }), "{e}");
    assert!(
        e.to_string().contains("cut.mcap") && e.to_string().contains("truncated"),
        "{e}"
    );
}

#[test]
fn the_picture_shows_outlines_tracks_events_legend_and_scale() {
    let path = tmp("picture.mcap");
    record_to_file(&path, 7);
    let rec = record::read(&path).unwrap();
    let svg_path = tmp("picture.svg");
    record::render(&rec, &svg_path).unwrap();
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for letter in ["(a)", "(b)", "(h)"] {
        assert!(svg.contains(letter), "snapshot {letter}");
    }
    assert_eq!(
        svg.matches("<polyline").count(),
        3,
        "a track per robot and the box's"
    );
    assert!(
        svg.contains("robot tommy") && svg.contains("robot lily") && svg.contains("object box")
    );
    let impediments = count_kind(&rec, "impediment");
    assert!(
        svg.contains(&format!("impediment ({impediments})")),
        "legend counts events"
    );
    assert!(svg.contains("collision ("));
    assert!(
        svg.contains(" m</text>") || svg.contains(" mm</text>"),
        "scale bar"
    );
    assert!(svg.contains("record-test") && svg.contains("seed 7"));
    // In the box's frame (Figure 6b).
    let framed = tmp("picture-box-frame.svg");
    let options = RenderOptions {
        object_frame: Some("box".into()),
        ..RenderOptions::default()
    };
    record::render_with(&rec, &framed, &options).unwrap();
    assert!(
        std::fs::read_to_string(&framed)
            .unwrap()
            .contains("in the frame of box")
    );
    let wrong = RenderOptions {
        object_frame: Some("couch".into()),
        ..RenderOptions::default()
    };
    let e = record::render_with(&rec, &framed, &wrong).unwrap_err();
    assert!(e.to_string().contains("couch"), "{e}");
    let e = record::render(&rec, &tmp("picture.gif")).unwrap_err();
    assert!(e.to_string().contains("picture.gif"), "{e}");
}

#[test]
fn sparser_sensor_sampling_makes_smaller_files() {
    let dense = record_to_bytes(7, RecordOptions::default()).0;
    let sparse = RecordOptions {
        sensors_every: 10,
        ..RecordOptions::default()
    };
    let sparse = record_to_bytes(7, sparse).0;
    println!(
        "bytes per simulated second: {:.1} kB with sensors every tick, {:.1} kB every 10th",
        dense.len() as f64 / RUN_S / 1e3,
        sparse.len() as f64 / RUN_S / 1e3
    );
    let (d, s) = (
        record::read_bytes(&dense).unwrap(),
        record::read_bytes(&sparse).unwrap(),
    );
    assert_eq!(
        s.on("/robot/tommy/sensors").count() * 10,
        d.on("/robot/tommy/sensors").count()
    );
    assert_eq!(s.on("/tf").count(), d.on("/tf").count());
    assert!(sparse.len() * 2 < dense.len());
}

#[cfg(feature = "png")]
#[test]
fn the_picture_as_png() {
    let path = tmp("png.mcap");
    record_to_file(&path, 7);
    let rec = record::read(&path).unwrap();
    let png = tmp("picture.png");
    record::render(&rec, &png).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(bytes.len() > 10_000, "a picture, not an empty image");
}

#[cfg(not(feature = "png"))]
#[test]
fn png_needs_the_png_feature() {
    let path = tmp("png.mcap");
    record_to_file(&path, 7);
    let rec = record::read(&path).unwrap();
    let e = record::render(&rec, &tmp("picture.png")).unwrap_err();
    assert!(
        e.to_string().contains("picture.png") && e.to_string().contains("`png` feature"),
        "{e}"
    );
}

/// Records `seconds` of a scenario given as text, as `mobot run --record` would.
fn record_session(toml: &str, seed: u64, seconds: f64) -> Recording {
    let mut session =
        mobot_sim::session::Session::from_text("replay.toml", toml, Some(seed)).unwrap();
    let m = RecordingMeta {
        scenario_name: session.scenario().name.clone(),
        scenario_toml: toml.to_string(),
        seed,
        mobot_version: env!("CARGO_PKG_VERSION").into(),
    };
    let mut cursor = Cursor::new(Vec::new());
    let mut rec = Recorder::new(&mut cursor, &m, session.runner()).unwrap();
    while session.time() < seconds - 1e-9 {
        let stop = session.step().unwrap();
        rec.record_tick(session.runner()).unwrap();
        if stop.is_some() {
            break;
        }
    }
    rec.finish().unwrap();
    record::read_bytes(&cursor.into_inner()).unwrap()
}

#[test]
fn a_recording_replays_from_its_own_metadata_to_the_same_messages() {
    // The golden test in the copper-rs form: record A; re-simulate from what A says it is (the
    // scenario text and seed it carries); the messages are the same.
    let b = mobot_sim::builtin::builtin("push-straight").unwrap();
    let a = record_session(b.toml, 3, 5.0);
    assert!(a.on("/object/box/pose").count() > 40, "{:?}", a.topics());
    let replay = record_session(&a.meta.scenario_toml, a.meta.seed, 5.0);
    assert_eq!(replay.meta, a.meta);
    assert_eq!(record::first_divergence(&a, &replay), None);
}
