//! Recordings that cannot lie, through the `mobot` command: corruption is exit 2 naming the
//! byte, a cut file does not verify, a copy sorted by log time (written by the official Python
//! `mcap` writer) verifies, a recording of zero ticks verifies, and reading `/dev/zero` under a
//! small address-space limit ends cleanly (the reader streams).

use std::path::{Path, PathBuf};
use std::process::Command;

mod support;
use support::{mobot, s, text};

fn dir(test: &str) -> PathBuf {
    support::fresh_dir(&format!("cli-rec-{test}"))
}

/// `align` run for `seconds` and recorded into `path` (as `mobot run --record` does).
fn record(path: &Path, seconds: Option<f64>) {
    support::record_align(path, 0, seconds);
}

/// The top-level records of an MCAP file: (offset, opcode, length).
fn records(bytes: &[u8]) -> Vec<(usize, u8, u64)> {
    let mut out = Vec::new();
    let mut at = 8;
    while at + 9 <= bytes.len() - 8 {
        let len = u64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap());
        out.push((at, bytes[at], len));
        at += 9 + len as usize;
    }
    out
}

#[test]
fn a_flipped_bit_in_a_chunk_length_is_corruption_naming_the_byte() {
    let d = dir("flip");
    let good = d.join("good.mcap");
    record(&good, Some(3.0));
    let bytes = std::fs::read(&good).unwrap();
    let (chunk, _, _) = *records(&bytes).iter().find(|r| r.1 == 0x06).unwrap();
    // A high bit (the length runs past the footer), a low bit (it ends inside the chunk).
    for bit in [40, 3] {
        let mut b = bytes.clone();
        b[chunk + 1 + bit / 8] ^= 1 << (bit % 8);
        let bad = d.join(format!("bit{bit}.mcap"));
        std::fs::write(&bad, &b).unwrap();
        for args in [vec!["replay", s(&bad)], vec!["replay", s(&bad), "--verify"]] {
            let o = mobot(&args);
            let err = text(&o.stderr);
            assert_eq!(
                o.status.code(),
                Some(2),
                "{args:?}: {err}{}",
                text(&o.stdout)
            );
            assert!(err.contains(&format!("byte {chunk}")), "bit {bit}: {err}");
            assert!(!text(&o.stdout).contains("verified"));
        }
    }
    // An opcode MCAP does not have.
    let mut b = bytes.clone();
    b[chunk] = 0x42;
    let bad = d.join("opcode.mcap");
    std::fs::write(&bad, &b).unwrap();
    let o = mobot(&["replay", s(&bad), "--verify"]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!("unknown opcode 0x42 at byte {chunk}")),
        "{err}"
    );
}

#[test]
fn a_cut_file_replays_but_does_not_verify() {
    let d = dir("cut");
    let good = d.join("good.mcap");
    record(&good, Some(3.0));
    let bytes = std::fs::read(&good).unwrap();
    let cut = d.join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let o = mobot(&["replay", s(&cut)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("cut off"), "{}", text(&o.stdout));
    let o = mobot(&["replay", s(&cut), "--verify"]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}{}", text(&o.stdout));
    assert!(
        err.contains("NOT verified") && err.contains("cut off"),
        "{err}"
    );
}

#[test]
fn a_recording_of_zero_ticks_verifies() {
    let d = dir("zero");
    let f = d.join("zero.mcap");
    record(&f, None);
    let o = mobot(&["replay", s(&f), "--verify"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
    assert!(text(&o.stdout).contains("verified"), "{}", text(&o.stdout));
}

/// Copies a recording with the official Python writer, its messages sorted by log time and
/// those of one log time reversed.
const SORTED_COPY: &str = r#"
import sys
from mcap.reader import make_reader
from mcap.writer import Writer, CompressionType
src, dst = sys.argv[1], sys.argv[2]
with open(src, "rb") as f:
    r = make_reader(f)
    header = r.get_header()
    meta = [m for m in r.iter_metadata()]
    items = list(r.iter_messages(log_time_order=True))
order = sorted(range(len(items)), key=lambda i: (items[i][2].log_time, -i))
with open(dst, "wb") as f:
    w = Writer(f, compression=CompressionType.NONE)
    w.start(profile=header.profile, library=header.library)
    for m in meta:
        w.add_metadata(m.name, m.metadata)
    schemas, channels = {}, {}
    for i in order:
        schema, channel, msg = items[i]
        if schema.id not in schemas:
            schemas[schema.id] = w.register_schema(schema.name, schema.encoding, schema.data)
        if channel.id not in channels:
            channels[channel.id] = w.register_channel(
                channel.topic, channel.message_encoding, schemas[schema.id], channel.metadata)
        w.add_message(channels[channel.id], msg.log_time, msg.data, msg.publish_time, msg.sequence)
    w.finish()
print(sum(1 for k, i in enumerate(order) if k != i))
"#;

#[test]
fn a_copy_sorted_by_log_time_verifies() {
    let d = dir("sorted");
    let f = d.join("align.mcap");
    let o = mobot(&[
        "run",
        "align",
        "--timeout",
        "3",
        "--record",
        s(&f),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    let copy = d.join("copy.mcap");
    let py = Command::new("python3")
        .args(["-c", SORTED_COPY, s(&f), s(&copy)])
        .output()
        .unwrap();
    assert!(py.status.success(), "{}", text(&py.stderr));
    let moved: usize = text(&py.stdout).trim().parse().unwrap();
    assert!(
        moved > 100,
        "the copy's order is another ({moved} messages moved)"
    );
    let o = mobot(&["replay", s(&copy), "--verify"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
    assert!(text(&o.stdout).contains("verified"));
}

#[test]
fn log_times_never_decrease_in_file_order() {
    // couch-reorient's robots start motions in their first tick, stamped before its samples.
    let d = dir("order");
    let f = d.join("couch.mcap");
    let o = mobot(&[
        "run",
        "couch-reorient",
        "--timeout",
        "2",
        "--record",
        s(&f),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    let rec = mobot_sim::record::read(&f).unwrap();
    assert!(rec.on("/events").count() > 0);
    for w in rec.messages.windows(2) {
        assert!(
            w[0].log_time <= w[1].log_time,
            "{} then {}",
            w[0].log_time,
            w[1].log_time
        );
    }
}

#[test]
fn replaying_dev_zero_in_300_mb_ends_with_exit_2() {
    // Under an address-space limit a reader that holds the file fails to allocate (abort);
    // one that streams finds no MCAP magic and says so.
    let o = Command::new("sh")
        .args(["-c", "ulimit -v 300000 && exec \"$0\" replay /dev/zero"])
        .arg(env!("CARGO_BIN_EXE_mobot"))
        .output()
        .unwrap();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("/dev/zero") && err.contains("not an MCAP file"),
        "{err}"
    );
    // A record that claims more than any recording holds, fed from an endless stream.
    let d = dir("endless");
    let head = d.join("head.bin");
    let mut b = b"\x89MCAP0\r\n".to_vec();
    b.push(0x01);
    b.extend(8u64.to_le_bytes());
    b.extend([0u8; 8]);
    b.push(0x06);
    b.extend((1u64 << 40).to_le_bytes());
    std::fs::write(&head, &b).unwrap();
    let o = Command::new("sh")
        .args([
            "-c",
            "ulimit -v 300000 && cat \"$1\" /dev/zero | \"$0\" replay /dev/stdin",
        ])
        .arg(env!("CARGO_BIN_EXE_mobot"))
        .arg(s(&head))
        .output()
        .unwrap();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("at byte 25 claims 1099511627776 bytes"),
        "{err}"
    );
}

#[test]
fn an_unknown_format_or_a_scenario_name_that_disagrees_is_an_error() {
    let d = dir("meta");
    let good = d.join("good.mcap");
    record(&good, Some(1.0));
    let bytes = std::fs::read(&good).unwrap();
    // The metadata's `format` = "1" (a map entry: key and value, each with its u32 length).
    let key = b"\x06\x00\x00\x00format\x01\x00\x00\x001";
    let at = bytes.windows(key.len()).position(|w| w == key).unwrap();
    let mut b = bytes.clone();
    b[at + key.len() - 1] = b'9';
    let future = d.join("format9.mcap");
    std::fs::write(&future, &b).unwrap();
    for args in [
        vec!["replay", s(&future)],
        vec!["replay", s(&future), "--verify"],
    ] {
        let o = mobot(&args);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("format is `9`"), "{err}");
    }
    // A scenario_name of the same length that is not the embedded scenario's.
    let key = b"\x0d\x00\x00\x00scenario_name\x05\x00\x00\x00align";
    let at = bytes.windows(key.len()).position(|w| w == key).unwrap();
    let mut b = bytes.clone();
    b[at + key.len() - 5..at + key.len()].copy_from_slice(b"other");
    let lying = d.join("name.mcap");
    std::fs::write(&lying, &b).unwrap();
    let o = mobot(&["replay", s(&lying)]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("scenario_name `other`") && err.contains("`align`"),
        "{err}"
    );
}
