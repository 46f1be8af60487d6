//! `mobot render` streams: a recording far longer than memory allows is drawn under a small
//! address-space limit, with its kept samples capped; a recording shorter than the cap is drawn
//! from every sample, and `mobot run --picture` draws what `mobot render` draws.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use mobot_sim::record::MAX_SAMPLES;

mod support;
use support::{mobot, s, text};

fn dir(test: &str) -> PathBuf {
    support::fresh_dir(&format!("cli-render-{test}"))
}

/// `mobot run SCENARIO --timeout T --record F --picture P` (the goal is not met: exit 1).
fn run(scenario: &str, seconds: &str, mcap: &Path, svg: &Path) {
    let o = mobot(&[
        "run",
        scenario,
        "--timeout",
        seconds,
        "--record",
        s(mcap),
        "--picture",
        s(svg),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
}

/// The number of points of each `<polyline>` of an SVG, in order.
fn polylines(svg: &str) -> Vec<usize> {
    svg.split("<polyline points=\"")
        .skip(1)
        .map(|rest| rest[..rest.find('"').unwrap()].split_whitespace().count())
        .collect()
}

#[test]
fn a_short_run_is_drawn_from_every_sample_as_run_picture_draws_it() {
    // The main built-in, two robots and the couch; 20 s is 200 samples at 10 Hz.
    let d = dir("short");
    let (mcap, drawn) = (d.join("couch.mcap"), d.join("run.svg"));
    run("couch-reorient", "20", &mcap, &drawn);
    let svg = d.join("render.svg");
    let o = mobot(&["render", s(&mcap), "-o", s(&svg)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(svg, std::fs::read_to_string(&drawn).unwrap());
    let rec = mobot_sim::record::read(&mcap).unwrap();
    let samples = rec.on("/tf").count();
    assert!(samples > 100, "{samples}");
    // The couch's track and one per robot, each through every sample.
    assert_eq!(polylines(&svg), vec![samples; 3], "{samples} samples");
    for name in ["object couch", "robot tommy", "robot lily"] {
        assert!(svg.contains(name), "{name}");
    }
}

#[test]
fn a_recording_longer_than_memory_is_drawn_in_300_mb_from_capped_samples() {
    // A real recording's chunks repeated until the stream is 512 MB (more than 300 MB holds
    // decoded), piped into `mobot render /dev/stdin`.
    let d = dir("long");
    let (mcap, svg) = (d.join("align.mcap"), d.join("align.svg"));
    run("align", "3", &mcap, &svg);
    let bytes = std::fs::read(&mcap).unwrap();
    let (mut prefix, mut chunks) = (None, Vec::new());
    let mut at = 8;
    while at + 9 <= bytes.len() - 8 {
        let len = u64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap()) as usize;
        if bytes[at] == 0x06 {
            prefix.get_or_insert(at);
            chunks.extend_from_slice(&bytes[at..at + 9 + len]);
        }
        at += 9 + len;
    }
    let prefix = &bytes[..prefix.expect("a chunk")];
    let copies = (512usize << 20) / chunks.len() + 1;
    let tf_per_copy = mobot_sim::record::read(&mcap).unwrap().on("/tf").count();
    assert!(copies * tf_per_copy > 8 * MAX_SAMPLES);

    let out = d.join("long.svg");
    let mut child = Command::new("sh")
        .args([
            "-c",
            "ulimit -v 300000 && exec \"$0\" render /dev/stdin -o \"$1\"",
        ])
        .arg(env!("CARGO_BIN_EXE_mobot"))
        .arg(s(&out))
        .stdin(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let mut fed = stdin.write_all(prefix).is_ok();
    for _ in 0..copies {
        fed = fed && stdin.write_all(&chunks).is_ok();
    }
    drop(stdin);
    let o = child.wait_with_output().unwrap();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(fed, "mobot read the whole stream");
    let svg = std::fs::read_to_string(&out).unwrap();
    // The stream ends after a whole chunk, without a footer: drawn, and said to be cut.
    assert!(svg.contains("TRUNCATED"), "{svg}");
    let tracks = polylines(&svg);
    assert_eq!(tracks.len(), 2, "the box's track and the robot's");
    for n in tracks {
        assert!(
            (MAX_SAMPLES / 2..=MAX_SAMPLES).contains(&n),
            "{n} points of {} samples",
            copies * tf_per_copy
        );
    }
}

#[test]
fn a_recording_cut_before_its_scene_is_an_error_naming_the_recording() {
    // Found by tests/prop_recordings.rs: the error named the picture, not the recording.
    let d = dir("no-scene");
    let (mcap, svg) = (d.join("align.mcap"), d.join("align.svg"));
    run("align", "1", &mcap, &svg);
    let bytes = std::fs::read(&mcap).unwrap();
    let mut first_chunk = 8;
    while bytes[first_chunk] != 0x06 {
        let len = u64::from_le_bytes(bytes[first_chunk + 1..first_chunk + 9].try_into().unwrap());
        first_chunk += 9 + len as usize;
    }
    let cut = d.join("cut.mcap");
    // The header and the metadata, cut inside the first chunk: no message is whole.
    let rec = mobot_sim::record::read(&mcap).unwrap();
    assert!(rec.on("/scene").count() > 0);
    std::fs::write(&cut, &bytes[..first_chunk + 20]).unwrap();
    let out = d.join("cut.svg");
    let o = mobot(&["render", s(&cut), "-o", s(&out)]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!(
            "{}: corrupt recording: the recording has no /scene",
            s(&cut)
        )) && err.contains("cut off after"),
        "{err}"
    );
    assert!(!out.exists());
}
