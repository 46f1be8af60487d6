//! The command line's output: a reader that has gone is no panic, output paths are checked
//! before anything runs (naming the flag and the path), status lines go to stderr and data to
//! stdout, `--timeout` cannot exceed the file's own limit, and names are printed escaped.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

mod support;
use support::{mobot, s, text};

fn dir(test: &str) -> PathBuf {
    support::fresh_dir(&format!("cli-out-{test}"))
}

/// Runs mobot with stdout a pipe whose reading end is already closed (made by Python, which the
/// recorder's tests already need): every write fails with a broken pipe.
fn into_closed_pipe(args: &[&str]) -> Output {
    const CLOSED: &str = "import os, subprocess, sys\n\
        r, w = os.pipe()\n\
        os.close(r)\n\
        sys.exit(subprocess.run(sys.argv[1:], stdout=w).returncode)\n";
    Command::new("python3")
        .args(["-c", CLOSED, env!("CARGO_BIN_EXE_mobot")])
        .args(args)
        .stderr(Stdio::piped())
        .output()
        .unwrap()
}

#[test]
fn a_closed_stdout_is_no_panic() {
    let d = dir("pipe");
    let f = d.join("align.mcap");
    let o = mobot(&[
        "run",
        "align",
        "--timeout",
        "1",
        "--record",
        s(&f),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    for args in [
        vec!["scenarios"],
        vec!["replay", s(&f)],
        vec!["run", "align", "--timeout", "1"],
    ] {
        let o = into_closed_pipe(&args);
        let err = text(&o.stderr);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_ne!(o.status.code(), Some(101), "{args:?}: {err}");
    }
    assert_eq!(into_closed_pipe(&["scenarios"]).status.code(), Some(0));
}

#[test]
fn output_paths_are_checked_before_the_run() {
    let d = dir("paths");
    let rec = d.join("r.mcap");
    let scenario = d.join("input.toml");
    let toml = mobot_sim::builtin::builtin("align").unwrap().toml;
    std::fs::write(&scenario, toml).unwrap();
    std::fs::create_dir_all(d.join("a-dir.svg")).unwrap();
    let missing_dir = d.join("nonexist").join("p.svg");
    let same = d.join("x.mcap");
    let (a_dir, txt) = (d.join("a-dir.svg"), d.join("r.txt"));
    let cases: Vec<(Vec<&str>, &str, &Path)> = vec![
        (
            vec![
                "run",
                "align",
                "--record",
                s(&rec),
                "--picture",
                s(&missing_dir),
            ],
            "--picture",
            &missing_dir,
        ),
        (
            vec!["run", "align", "--record", s(&same), "--picture", s(&same)],
            "--picture",
            &same,
        ),
        (
            vec!["run", s(&scenario), "--record", s(&scenario)],
            "--record",
            &scenario,
        ),
        (
            vec!["run", "align", "--picture", s(&a_dir)],
            "--picture",
            &a_dir,
        ),
        (vec!["run", "align", "--record", s(&txt)], "--record", &txt),
        (
            vec!["render", s(&rec), "-o", s(&missing_dir)],
            "--output",
            &missing_dir,
        ),
    ];
    for (args, flag, path) in cases {
        let o = mobot(&args);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        let name = path.file_name().unwrap().to_str().unwrap();
        assert!(err.contains(name), "{args:?}: {err}");
        assert_eq!(text(&o.stdout), "", "nothing ran: {args:?}");
        assert!(!rec.exists(), "no recording was started: {args:?}");
    }
    assert_eq!(
        std::fs::read_to_string(&scenario).unwrap(),
        toml,
        "the input is untouched"
    );
}

#[test]
fn status_lines_go_to_stderr_and_data_to_stdout() {
    let d = dir("status");
    let (rec, pic) = (d.join("r.mcap"), d.join("p.png"));
    let o = mobot(&[
        "run",
        "align",
        "--timeout",
        "1",
        "--json",
        "--record",
        s(&rec),
        "--picture",
        s(&pic),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let v: serde_json::Value = serde_json::from_str(out.trim()).expect("stdout is the JSON only");
    assert_eq!(v["scenario"], "align");
    let err = text(&o.stderr);
    assert!(err.contains(&format!("recorded {}", s(&rec))), "{err}");
    assert!(err.contains(&format!("drew {}", s(&pic))), "{err}");
    assert!(
        std::fs::read(&pic).unwrap().starts_with(b"\x89PNG"),
        "PNG works"
    );
    let help = text(&mobot(&["run", "--help"]).stdout);
    assert!(help.contains("OUT.png"), "{help}");
    let help = text(&mobot(&["render", "--help"]).stdout);
    assert!(help.contains(".png"), "{help}");
}

#[test]
fn a_timeout_above_the_files_own_limit_is_an_error() {
    let o = mobot(&["run", "align", "--timeout", "1e300", "--quiet"]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--timeout") && err.contains("60 s"), "{err}");
    assert_eq!(
        mobot(&["run", "align", "--timeout", "60", "--quiet"])
            .status
            .code(),
        Some(0)
    );
}

#[test]
fn control_characters_in_names_are_printed_escaped() {
    let d = dir("names");
    let toml = mobot_sim::builtin::builtin("align").unwrap().toml;
    let evil = toml
        .replacen("name = \"align\"", "name = \"al\\u001b[2Jign\"", 1)
        .replacen("name = \"tommy\"", "name = \"to\\u0007mmy\"", 1);
    assert_ne!(evil, toml);
    let f = d.join("evil.toml");
    std::fs::write(&f, &evil).unwrap();
    let rec = d.join("evil.mcap");
    let o = mobot(&["run", s(&f), "--timeout", "1", "--record", s(&rec)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    let replay = mobot(&["replay", s(&rec)]);
    for out in [&o.stdout, &replay.stdout] {
        let out = text(out);
        assert!(!out.contains('\u{1b}') && !out.contains('\u{7}'), "{out:?}");
        assert!(out.contains("al\\u{1b}[2Jign"), "{out}");
        assert!(out.contains("to\\u{7}mmy"), "{out}");
    }
    // An error naming a name: two bodies called the same.
    let twice = evil.replacen("name = \"crate\"", "name = \"to\\u0007mmy\"", 1);
    std::fs::write(&f, &twice).unwrap();
    let o = mobot(&["run", s(&f)]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        !err.contains('\u{7}') && err.contains("to\\u{7}mmy"),
        "{err:?}"
    );
}
