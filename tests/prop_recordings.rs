//! Property tests of recordings that cannot lie: a short real recording (`mobot run align
//! --timeout 2 --record`), mutated at random (bits flipped, cut short, byte ranges deleted,
//! duplicated or moved, a record's length field overwritten), is given to `mobot replay`,
//! `mobot replay --verify` and `mobot render`. For every case each of them
//! - ends (a subprocess still running after [`HANG_GUARD`] is killed and the case fails: a guard
//!   against hangs, not a measurement);
//! - does not panic (no exit 101, no signal, no "panicked" on stderr) and exits 0, 1 or 2;
//! - on exit 2 says what is wrong: the file and a byte offset, or one of the reader's named
//!   reasons (not MCAP, cut off, another format);
//! - `--verify` exits 0 only if the mutated file decodes (mobot-sim's reader, whole, not cut) to
//!   the very messages of the original, whatever their order within one log time.
//!
//! Settings: 64 cases by default, `PROPTEST_CASES` for longer sweeps; the RNG is ChaCha with a
//! fixed seed (`PROPTEST_RNG_SEED` to vary it), so CI runs the same cases each time; no failure
//! persistence files. A failure is shrunk and printed as the mutation; keep it as a plain
//! regression test beside the fix.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{TestCaseError, TestRunner};

use mobot_sim::record::{self, RecordedMessage};

mod support;
use support::{mobot_guarded as mobot, s};

/// Cases when `PROPTEST_CASES` is not set.
const CASES: u32 = 64;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("prop-recordings")
}

/// The recording every case mutates, and its messages in a canonical order.
struct Base {
    bytes: Vec<u8>,
    messages: Vec<(u64, String, String)>,
    /// Offsets of every record header, top level and inside chunks.
    headers: Vec<usize>,
}

/// Messages as (log time, topic, JSON text), sorted: equal when two files hold the same
/// messages at the same times, whatever their order within one log time.
fn canonical(messages: &[RecordedMessage]) -> Vec<(u64, String, String)> {
    let mut v: Vec<_> = messages
        .iter()
        .map(|m| (m.log_time, m.topic.clone(), m.data.to_string()))
        .collect();
    v.sort();
    v
}

/// Offsets of the record headers of an MCAP file (top level, and the records in its chunks).
fn headers(b: &[u8]) -> Vec<usize> {
    let len_at = |at: usize| u64::from_le_bytes(b[at + 1..at + 9].try_into().unwrap()) as usize;
    let mut out = Vec::new();
    let mut at = 8;
    while at + 9 <= b.len() - 8 {
        out.push(at);
        let len = len_at(at);
        if b[at] == 0x06 {
            // Chunk: times (16), sizes and CRC (16), compression name (4 + n), records' size (8).
            let name = u32::from_le_bytes(b[at + 37..at + 41].try_into().unwrap()) as usize;
            let mut r = at + 9 + 32 + 4 + name + 8;
            while r < at + 9 + len {
                out.push(r);
                r += 9 + len_at(r);
            }
        }
        at += 9 + len;
    }
    out
}

fn base() -> &'static Base {
    static BASE: OnceLock<Base> = OnceLock::new();
    BASE.get_or_init(|| {
        let d = dir();
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        let f = d.join("align.mcap");
        let o = mobot(&[
            "run",
            "align",
            "--timeout",
            "2",
            "--record",
            s(&f),
            "--quiet",
        ])
        .unwrap();
        assert_eq!(o.code, Some(1), "{}", o.stderr);
        let bytes = std::fs::read(&f).unwrap();
        let rec = record::read_bytes(&bytes).unwrap();
        assert!(rec.truncated.is_none() && rec.messages.len() > 100);
        Base {
            messages: canonical(&rec.messages),
            headers: headers(&bytes),
            bytes,
        }
    })
}

/// One way to damage a file.
#[derive(Clone, Debug)]
enum Mutation {
    /// Flip these bits (offset, bit).
    Flip(Vec<(Index, u8)>),
    /// Keep this many bytes.
    Truncate(Index),
    /// Delete bytes `[a, a + n)`.
    Delete(Index, usize),
    /// Insert a copy of `[a, a + n)` at `at`.
    Duplicate(Index, usize, Index),
    /// Overwrite `[at, at + n)` with the bytes at `a`.
    Overwrite(Index, usize, Index),
    /// Set the length field of a record (top level or in a chunk) to `len`, or add `delta`.
    Length(Index, Option<u64>, i16),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let index = any::<Index>;
    prop_oneof![
        prop::collection::vec((index(), 0u8..8), 1..4).prop_map(Mutation::Flip),
        index().prop_map(Mutation::Truncate),
        (index(), 1usize..4096).prop_map(|(a, n)| Mutation::Delete(a, n)),
        (index(), 1usize..4096, index()).prop_map(|(a, n, at)| Mutation::Duplicate(a, n, at)),
        (index(), 1usize..64, index()).prop_map(|(a, n, at)| Mutation::Overwrite(a, n, at)),
        (index(), prop::option::of(any::<u64>()), any::<i16>())
            .prop_map(|(r, len, d)| Mutation::Length(r, len, d)),
    ]
}

/// `bytes` damaged by `m`.
fn apply(m: &Mutation, base: &Base) -> Vec<u8> {
    let mut b = base.bytes.clone();
    let n = b.len();
    match m {
        Mutation::Flip(bits) => {
            for (at, bit) in bits {
                b[at.index(n)] ^= 1 << bit;
            }
        }
        Mutation::Truncate(keep) => b.truncate(keep.index(n)),
        Mutation::Delete(a, len) => {
            let a = a.index(n);
            b.drain(a..(a + len).min(n));
        }
        Mutation::Duplicate(a, len, at) => {
            let a = a.index(n);
            let copy = b[a..(a + len).min(n)].to_vec();
            let at = at.index(n + 1);
            b.splice(at..at, copy);
        }
        Mutation::Overwrite(a, len, at) => {
            let a = a.index(n);
            let copy = b[a..(a + len).min(n)].to_vec();
            let at = at.index(n);
            let end = (at + copy.len()).min(n);
            b[at..end].copy_from_slice(&copy[..end - at]);
        }
        Mutation::Length(r, len, delta) => {
            let at = base.headers[r.index(base.headers.len())] + 1;
            let old = u64::from_le_bytes(b[at..at + 8].try_into().unwrap());
            let new = len.unwrap_or_else(|| old.wrapping_add_signed(i64::from(*delta)));
            b[at..at + 8].copy_from_slice(&new.to_le_bytes());
        }
    }
    b
}

/// The reasons an exit 2 may give without a byte offset: whole-file ones.
const NAMED: &[&str] = &[
    "not an MCAP file",
    "truncated after",
    "NOT verified",
    "the recording's format is",
    "not a mobot recording",
];

/// Checks the three commands on `bytes` (a mutation of the base recording).
fn check(bytes: &[u8]) -> Result<(), TestCaseError> {
    let d = dir();
    let f = d.join("case.mcap");
    std::fs::write(&f, bytes).unwrap();
    let svg = d.join("case.svg");
    let decoded = record::read_bytes(bytes)
        .ok()
        .filter(|r| r.truncated.is_none())
        .map(|r| canonical(&r.messages));
    let same = decoded.as_ref() == Some(&base().messages);
    for args in [
        vec!["replay", s(&f)],
        vec!["replay", s(&f), "--verify"],
        vec!["render", s(&f), "-o", s(&svg)],
    ] {
        let o = mobot(&args).map_err(TestCaseError::fail)?;
        let said = format!("{args:?}: exit {:?}\n{}{}", o.code, o.stdout, o.stderr);
        prop_assert!(!o.stderr.contains("panicked"), "{}", said);
        prop_assert!(matches!(o.code, Some(0..=2)), "{}", said);
        if o.code == Some(2) {
            let named = o.stderr.contains("byte ") || NAMED.iter().any(|n| o.stderr.contains(n));
            prop_assert!(o.stderr.contains(s(&f)) && named, "{}", said);
        }
        if args.contains(&"--verify") && o.code == Some(0) {
            prop_assert!(
                same,
                "verified, but the file's messages are not the original's: {said}"
            );
        }
    }
    Ok(())
}

#[test]
fn mutated_recordings_never_panic_hang_or_verify_wrongly() {
    let config = support::proptest_config(CASES);
    let base = base();
    // Unmutated, it verifies: the property below is not vacuous.
    let o = mobot(&["replay", s(&dir().join("align.mcap")), "--verify"]).unwrap();
    assert_eq!(o.code, Some(0), "{}{}", o.stdout, o.stderr);
    let mut runner = TestRunner::new(config);
    let result = runner.run(&mutation(), |m| check(&apply(&m, base)));
    if let Err(e) = result {
        panic!("{e}");
    }
}
