//! Property tests of scenario files that cannot mislead: a built-in scenario file
//! (crates/mobot-sim/scenarios/*.toml), mutated at random, is run as `mobot run FILE.toml
//! --timeout 1` (one simulated second, so that a mutation that keeps the file valid ends quickly;
//! nothing is recorded or drawn). Mutations: a key's value, or one number of an array or inline
//! table, set to NaN, ±inf, ±1e300, -1, 0, -0, 1e-300, 2^63, a string, a boolean, `[]`, `{}`,
//! twice or half itself, or swapped between number and string; an unknown key (at the top, in a
//! table, in an inline table); an extra array element (a number, a point, a leg); a key or any
//! line deleted; a key, or a table with its sub-tables, written twice; the file cut at a byte; a
//! bit flipped; a character (TOML punctuation, multi-byte, BOM, NUL) inserted at a byte; a control
//! or bidi character put in a name, raw or escaped. For every case `mobot run`
//! - ends (a subprocess still running after [`HANG_GUARD`] is killed and the case fails: a guard
//!   against hangs, not a measurement);
//! - does not panic (no exit 101, no signal, no "panicked" on stderr) and exits 0, 1 or 2;
//! - prints no control or bidi character but newlines (names from the file are shown escaped);
//! - on exit 2 says where: `FILE:LINE:COL:` (the loader's), or for a file that is not UTF-8 the
//!   file and the byte (`from index N`), or for `--timeout 1` above the file's own, its
//!   `goal.timeout`;
//! - for a mutation known to make the file invalid ([`schema::set_is_invalid`],
//!   [`schema::element_is_invalid`], [`mutation::apply`]: NaN or inf anywhere, a wrong type, a
//!   number beyond every range, an unknown key, an extra number in a pose, size or point, a
//!   required key deleted, a key or a table twice, a raw control character in a string), exits 2
//!   naming the key path (`robot[1].pose`, `goal.follow`) and, for a changed value, its line.
//!
//! A second test gives every key of every built-in, and the first three and last two numbers of
//! every array, every value, in process, to `mobot_sim::scenario::parse` (5346 files, about a
//! second): the known-invalid ones must be refused at their key and line. A third is the
//! regression test of what it found.
//!
//! Why: a scenario file is the CLI's main input; a typo must cost an error that says where, never
//! a panic, a hang, or a run of something else than the file says (a NaN, an ignored key). The
//! root package does not depend on `toml`, so mutations edit the text, guided by a line model of
//! the built-in files (one key and value per line); [`schema::kind`] is the schema.
//!
//! Settings: 64 cases by default (about a second), `PROPTEST_CASES` for longer sweeps; the RNG is
//! ChaCha with a fixed seed (`PROPTEST_RNG_SEED` to vary it), so CI runs the same cases each time;
//! no failure persistence files. A failure is shrunk and printed as the base scenario's index and
//! the mutation; keep it as a plain regression test beside the fix.

#[path = "prop_scenarios/mutation.rs"]
mod mutation;
#[path = "prop_scenarios/schema.rs"]
mod schema;

use std::path::{Path, PathBuf};

use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{TestCaseError, TestRunner};

use mobot_sim::builtin;

mod support;
use support::{mobot_guarded as mobot, s, text};

use mutation::{Expect, apply, mutation, set_number, set_value};
use schema::{Line, VALUES, bases, numbers};

/// Cases when `PROPTEST_CASES` is not set.
const CASES: u32 = 64;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("prop-scenarios")
}

/// Whether `err` places the error in `file` as the loader does: `FILE:LINE:COL:`.
fn at_line(err: &str, file: &str) -> Option<usize> {
    err.match_indices(file).find_map(|(i, _)| {
        let rest = err[i + file.len()..].strip_prefix(':')?;
        let (line, rest) = rest.split_once(':')?;
        let (col, _) = rest.split_once(':')?;
        let digits = |x: &str| !x.is_empty() && x.bytes().all(|b| b.is_ascii_digit());
        (digits(line) && digits(col)).then(|| line.parse().unwrap())
    })
}

/// Runs `mobot run` on `bytes` (a mutation of `base`) and checks what it does.
fn check(bytes: &[u8], expect: &Expect) -> Result<(), TestCaseError> {
    let f = dir().join("case.toml");
    std::fs::write(&f, bytes).unwrap();
    let file = s(&f);
    let o = mobot(&["run", file, "--timeout", "1"]).map_err(TestCaseError::fail)?;
    let said = format!(
        "exit {:?}, expected {expect:?}\n--- stdout\n{}--- stderr\n{}--- file\n{}",
        o.code,
        o.stdout,
        o.stderr,
        text(bytes)
    );
    prop_assert!(!o.stderr.contains("panicked"), "{}", said);
    prop_assert!(matches!(o.code, Some(0..=2)), "{}", said);
    let shown = |c: char| {
        (c.is_control() && c != '\n')
            || matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
    };
    prop_assert!(
        !o.stdout.contains(shown) && !o.stderr.contains(shown),
        "a control or bidi character printed raw: {}",
        said
    );
    if o.code == Some(2) {
        let whole_file = o.stderr.contains(file)
            && (o.stderr.contains("from index ") || o.stderr.contains("goal.timeout"));
        prop_assert!(
            at_line(&o.stderr, file).is_some() || whole_file,
            "exit 2 without saying where: {}",
            said
        );
    }
    if let Expect::Invalid { keys, line } = expect {
        prop_assert_eq!(o.code, Some(2), "an invalid file was not refused: {}", said);
        for k in keys {
            prop_assert!(
                o.stderr.contains(k.as_str()),
                "the error does not name `{}`: {}",
                k,
                said
            );
        }
        if let Some(line) = line {
            prop_assert_eq!(
                at_line(&o.stderr, file),
                Some(*line),
                "the error is not at line {}: {}",
                line,
                said
            );
        }
    }
    Ok(())
}

#[test]
fn mutated_scenarios_never_panic_hang_or_run_unchecked() {
    let config = support::proptest_config(CASES);
    let d = dir();
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    // Unmutated, every base runs (and misses its goal in one second): the property below is not
    // vacuous, and the line model covers every key of the files.
    for b in bases() {
        let f = d.join(format!("{}.toml", b.name));
        std::fs::write(&f, &b.text).unwrap();
        let o = mobot(&["run", s(&f), "--timeout", "1"]).unwrap();
        assert_eq!(o.code, Some(1), "{}: {}{}", b.name, o.stdout, o.stderr);
    }
    let mut runner = TestRunner::new(config);
    let strategy = (any::<Index>(), mutation());
    let result = runner.run(&strategy, |(b, m)| {
        let base = &bases()[b.index(bases().len())];
        let (bytes, expect) = apply(&m, base);
        check(&bytes, &expect)
            .map_err(|e| TestCaseError::fail(format!("{}: {m:?}: {e}", base.name)))
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// Every key of every built-in set to every [`schema::Value`], and the first three and last two
/// numbers of every array (and of the inline table) set to every value, given in process to the
/// loader's parser: the property above samples these, this covers them all (in about a second).
/// Each mutation known to be invalid must be refused, naming its key and line.
#[test]
fn every_value_of_every_key_is_checked() {
    let mut wrong = Vec::new();
    let mut count = 0;
    for base in bases() {
        let file = format!("{}.toml", base.name);
        let mut cases: Vec<(&Line, Option<usize>)> =
            base.keys().into_iter().map(|l| (l, None)).collect();
        for line in base.arrays() {
            let n = numbers(base.value(line)).len();
            let mut picks: Vec<usize> = (0..n.min(3)).chain(n.saturating_sub(2)..n).collect();
            picks.sort();
            picks.dedup();
            cases.extend(picks.into_iter().map(|i| (line, Some(i))));
        }
        for (line, i) in cases {
            for &v in VALUES {
                let (bytes, expect) = match i {
                    None => set_value(base, line, v),
                    Some(i) => set_number(base, line, i, v),
                };
                count += 1;
                let parsed = mobot_sim::scenario::parse(&file, &String::from_utf8(bytes).unwrap());
                let Expect::Invalid { keys, line: at } = &expect else {
                    continue;
                };
                let what = match i {
                    None => format!("{file}: {} = {v:?}", line.path()),
                    Some(i) => format!("{file}: {} number {i} = {v:?}", line.path()),
                };
                match parsed {
                    Ok(_) => wrong.push(format!("{what}: accepted")),
                    Err(e) => {
                        let said = e.to_string();
                        let named = keys.iter().all(|k| said.contains(k.as_str()));
                        if !named || at_line(&said, &file) != *at {
                            wrong.push(format!("{what}: expected {expect:?}, got: {said}"));
                        }
                    }
                }
            }
        }
    }
    assert!(count > 1000, "{count} mutations");
    assert!(
        wrong.is_empty(),
        "{} of {count} mutations went wrong:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

/// Found by the sweep above: `goal.reach`'s third value (the tolerance) was only checked to be
/// above zero, so NaN (never reached) and inf (met at time zero) were accepted.
#[test]
fn a_reach_tolerance_is_a_finite_number() {
    // Not under `dir()`, which the property test empties while this runs.
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("prop-scenarios-reach");
    std::fs::create_dir_all(&d).unwrap();
    let toml = builtin::builtin("align").unwrap().toml;
    for (i, tolerance) in ["nan", "inf", "+inf"].into_iter().enumerate() {
        let f = d.join(format!("reach-{i}.toml"));
        let bad = toml.replacen(
            "[700.0, 0.0, 30.0]",
            &format!("[700.0, 0.0, {tolerance}]"),
            1,
        );
        assert_ne!(bad, toml);
        std::fs::write(&f, &bad).unwrap();
        let o = mobot(&["run", s(&f), "--timeout", "1"]).unwrap();
        assert_eq!(
            o.code,
            Some(2),
            "reach tolerance {tolerance}: {}{}",
            o.stdout,
            o.stderr
        );
        assert!(o.stderr.contains("goal.reach"), "{}", o.stderr);
        assert_eq!(at_line(&o.stderr, s(&f)), Some(34), "{}", o.stderr);
    }
}
