//! The `mobot` command as a user runs it: the built-in list, `run --json` in API.md's shape,
//! the exit statuses (0 met, 1 not met or diverged, 2 bad input naming file, line and key), and
//! record → replay --verify → render. Scenarios are kept short (`align`, ~13 simulated seconds).

use std::io::Cursor;
use std::path::PathBuf;
use std::process::Output;

use mobot_sim::builtin::builtins;
use mobot_sim::record;
use serde_json::Value;

mod support;
use support::{mobot, s};

fn stdout(o: &Output) -> String {
    support::text(&o.stdout)
}

fn stderr(o: &Output) -> String {
    support::text(&o.stderr)
}

/// A fresh directory for one test's files.
fn dir(test: &str) -> PathBuf {
    support::fresh_dir(&format!("cli-{test}"))
}

#[test]
fn scenarios_lists_every_builtin_on_its_own_line() {
    let o = mobot(&["scenarios"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), builtins().len(), "{out}");
    for (line, b) in lines.iter().zip(builtins()) {
        assert!(line.starts_with(b.name), "{line}");
        assert!(line.ends_with(b.description), "{line}");
    }
}

#[test]
fn run_json_has_the_api_keys_and_exits_0_on_success() {
    let o = mobot(&["run", "align", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: Value = serde_json::from_str(stdout(&o).trim()).expect("one JSON object");
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    let mut want = vec![
        "scenario",
        "seed",
        "success",
        "reason",
        "sim_time_s",
        "wall_time_s",
        "realtime_factor",
        "objects",
        "robots",
        "events",
    ];
    let mut got = keys.clone();
    got.sort_unstable();
    want.sort_unstable();
    assert_eq!(got, want);
    assert_eq!(v["scenario"], "align");
    assert_eq!(v["seed"], 0);
    assert_eq!(v["success"], true);
    assert_eq!(v["reason"], "until");
    let (sim, wall, rtf) = (
        v["sim_time_s"].as_f64().unwrap(),
        v["wall_time_s"].as_f64().unwrap(),
        v["realtime_factor"].as_f64().unwrap(),
    );
    assert!(sim > 1.0 && wall > 0.0);
    assert!(
        (rtf - sim / wall).abs() <= 1e-6 * rtf,
        "{rtf} vs {sim}/{wall}"
    );
    let crate_ = &v["objects"]["crate"];
    assert_eq!(crate_["pose"].as_array().unwrap().len(), 3);
    assert!(crate_["turned"].is_f64());
    assert!(crate_["distance"].as_f64().unwrap() > 300.0, "{crate_}");
    let tommy = &v["robots"]["tommy"];
    assert_eq!(tommy["pose"].as_array().unwrap().len(), 3);
    assert!(tommy["impediments"].is_u64());
    for k in ["writes_sent", "writes_skipped", "reads"] {
        assert!(tommy["bus"][k].is_u64(), "{k}: {tommy}");
    }
    for k in ["impediment", "contact_break", "collision"] {
        assert!(v["events"][k].is_u64(), "{k}");
    }
    // A seed override is reported.
    let o = mobot(&["run", "align", "--json", "--seed", "3", "--quiet"]);
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["seed"], 3);
}

#[test]
fn the_human_summary_says_what_happened() {
    let o = mobot(&["run", "align"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("goal met"), "{out}");
    assert!(out.contains("real time"), "{out}");
    assert!(out.contains("crate: moved"), "{out}");
    assert!(out.contains("events:"), "{out}");
    // --quiet: nothing but the exit status.
    let o = mobot(&["run", "align", "--quiet"]);
    assert_eq!((o.status.code(), stdout(&o).as_str()), (Some(0), ""));
}

#[test]
fn a_goal_not_met_exits_1() {
    let o = mobot(&["run", "align", "--timeout", "1", "--json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(
        (v["success"].clone(), v["reason"].clone()),
        (false.into(), "timeout".into())
    );
    assert!((v["sim_time_s"].as_f64().unwrap() - 1.0).abs() < 1e-9);
}

#[test]
fn bad_input_exits_2_naming_file_line_and_key() {
    let d = dir("bad-input");
    let text = builtins()[0]
        .toml
        .replacen("mass = ", "colour = \"red\"\nmass = ", 1);
    let line = text.lines().position(|l| l.starts_with("colour")).unwrap() + 1;
    let file = d.join("bad.toml");
    std::fs::write(&file, &text).unwrap();
    let o = mobot(&["run", s(&file)]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains(&format!("{}:{line}:", file.display())),
        "{err}"
    );
    assert!(err.contains("object[0].colour"), "{err}");

    // A parameter its program does not take.
    let text = builtins()[0]
        .toml
        .replacen("push = ", "tolerance = 3\npush = ", 1);
    std::fs::write(&file, &text).unwrap();
    let o = mobot(&["run", s(&file)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("robot[0].params.tolerance"),
        "{}",
        stderr(&o)
    );

    let missing = d.join("missing.toml");
    let o = mobot(&["run", s(&missing)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains(s(&missing)), "{}", stderr(&o));

    let o = mobot(&["run", "no-such-builtin"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("no built-in scenario"),
        "{}",
        stderr(&o)
    );

    for args in [
        &["run", "align", "--timeout", "-3"][..],
        &["run", "align", "--seed", "x"],
        &["run", "align", "--picture", "out.gif"],
        &["nonsense"],
    ] {
        let o = mobot(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn record_then_replay_verify_exits_0_and_render_draws_it() {
    let d = dir("record");
    let mcap = d.join("align.mcap");
    let o = mobot(&["run", "align", "--record", s(&mcap), "--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(std::fs::metadata(&mcap).unwrap().len() > 1000);

    let o = mobot(&["replay", s(&mcap)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("scenario `align`"), "{}", stdout(&o));

    let o = mobot(&["replay", s(&mcap), "--verify"]);
    assert_eq!(o.status.code(), Some(0), "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("verified"), "{}", stdout(&o));

    let svg = d.join("align.svg");
    let o = mobot(&["render", s(&mcap), "-o", s(&svg)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let pic = std::fs::read_to_string(&svg).unwrap();
    assert!(pic.contains("<svg"), "{}", &pic[..pic.len().min(200)]);

    // A run cut short by --timeout verifies too (the replay ends where the recording does).
    let short = d.join("short.mcap");
    let o = mobot(&[
        "run",
        "align",
        "--timeout",
        "2",
        "--record",
        s(&short),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let o = mobot(&["replay", s(&short), "--verify"]);
    assert_eq!(o.status.code(), Some(0), "{}{}", stdout(&o), stderr(&o));

    // --picture without --record draws from a scratch recording.
    let pic = d.join("run.svg");
    let o = mobot(&["run", "align", "--picture", s(&pic), "--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(std::fs::read_to_string(&pic).unwrap().contains("<svg"));
}

#[test]
fn replay_verify_exits_1_naming_the_first_divergence() {
    // A recording whose metadata claims seed 1 but whose run used seed 0.
    let d = dir("diverge");
    let mcap = d.join("lying.mcap");
    support::record_align(&mcap, 1, Some(2.0));
    let o = mobot(&["replay", s(&mcap), "--verify"]);
    assert_eq!(o.status.code(), Some(1), "{}{}", stdout(&o), stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("DIVERGES") && err.contains("t = "), "{err}");
}

#[test]
fn replay_and_render_of_bad_files_exit_2() {
    let d = dir("bad-files");
    let missing = d.join("none.mcap");
    let text = d.join("text.mcap");
    std::fs::write(&text, "this is not MCAP").unwrap();
    for f in [&missing, &text] {
        for args in [
            vec!["replay", s(f)],
            vec!["replay", s(f), "--verify"],
            vec!["render", s(f), "-o", s(&d.join("x.svg"))],
        ] {
            let o = mobot(&args);
            assert_eq!(o.status.code(), Some(2), "{args:?}");
            assert!(stderr(&o).contains(s(f)), "{args:?}: {}", stderr(&o));
        }
    }
    // An MCAP file from another tool: a valid file without mobot's metadata.
    let foreign = d.join("foreign.mcap");
    let mut buf = Cursor::new(Vec::new());
    {
        let mut w = mcap::Writer::new(&mut buf).unwrap();
        w.finish().unwrap();
    }
    std::fs::write(&foreign, buf.into_inner()).unwrap();
    let o = mobot(&["replay", s(&foreign), "--verify"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains(s(&foreign)), "{}", stderr(&o));
    let _ = record::read(&foreign).unwrap_err();
}
