//! `mobot supermodularity` as a user runs it: the JSON shape, the text report, the picture of
//! the order, and exit status 2 naming the valid circuits on bad input. Sample counts are tiny
//! (the measurement itself is tested in mobot-supermodularity).

use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

fn mobot(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mobot"))
        .arg("supermodularity")
        .args(args)
        .output()
        .expect("the mobot binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn json_reports_the_fraction_its_interval_and_the_split_per_model() {
    let o = mobot(&[
        "prim-push",
        "--samples",
        "4",
        "--jobs",
        "2",
        "--model",
        "any",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: Value = serde_json::from_str(stdout(&o).trim()).expect("one JSON object");
    assert_eq!(v["circuit"], "prim-push");
    assert_eq!(v["samples"], 4);
    assert_eq!(v["model"], "any");
    let (k, f) = (
        v["successes"].as_u64().unwrap(),
        v["fraction"].as_f64().unwrap(),
    );
    assert_eq!(f, k as f64 / 4.0);
    let [lo, hi] = [0, 1].map(|i| v["interval"][i].as_f64().unwrap());
    assert!(0.0 <= lo && lo <= f && f <= hi && hi <= 1.0, "{v}");
    let per = v["per_model"].as_array().unwrap();
    let names: Vec<&str> = per.iter().map(|m| m["model"].as_str().unwrap()).collect();
    assert_eq!(names, ["tommy", "lily", "camel"]);
    let split: u64 = per.iter().map(|m| m["samples"].as_u64().unwrap()).sum();
    assert_eq!(split, 4);
    assert!(v["space"].as_str().unwrap().contains("box"));
    assert!(v["spec"].as_str().unwrap().contains("clockwise"));
    assert!(v["wall_time_s"].as_f64().unwrap() > 0.0);
    assert!(v["samples_per_s"].as_f64().unwrap() > 0.0);
}

#[test]
fn all_prints_each_circuit_and_draws_the_order() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-supermodularity");
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("order.svg");
    let _ = std::fs::remove_file(&svg);
    let o = mobot(&["all", "--samples", "1", "--picture", svg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    for name in [
        "prim-push",
        "push-track",
        "align",
        "async-online",
        "spr",
        "graze",
        "spin",
        "steer",
        "two-m-theta",
        "two-m-communicating",
        "pusher-steerer",
    ] {
        assert!(out.contains(&format!("{name}: ")), "{out}");
    }
    assert!(
        out.contains("95% Wilson interval") && out.contains("samples/s"),
        "{out}"
    );
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.starts_with("<svg") && picture.trim_end().ends_with("</svg>"));
    assert_eq!(
        picture.matches("<circle").count(),
        11,
        "one estimate per circuit"
    );
}

#[test]
fn an_unknown_circuit_exits_2_listing_the_valid_names() {
    let o = mobot(&["prim-pull"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(err.contains("prim-pull"), "{err}");
    for name in ["prim-push", "push-track", "align", "async-online", "all"] {
        assert!(err.contains(name), "{err}");
    }
    // Half of a protocol says where its space is.
    let o = mobot(&["steerer"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("pusher-steerer"), "{}", stderr(&o));
}

#[test]
fn bad_numbers_and_models_exit_2_naming_the_argument() {
    for (args, what) in [
        (&["align", "--samples", "0"][..], "--samples"),
        (&["align", "--jobs", "zero"][..], "--jobs"),
        (&["align", "--seed", "-1"][..], "-1"),
        (&["align", "--model", "puma"][..], "tommy, lily, camel"),
    ] {
        let o = mobot(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(what), "{args:?}: {}", stderr(&o));
    }
}
