//! The world's valid range (`mobot_sim::limits`): a built-in scenario moved as far from the
//! origin as the range allows gives the outcome it gives at home (success, and the object's turn
//! within 1°), and a position beyond the range is refused, naming the key and its line.

use mobot_sim::builtin::builtin;
use mobot_sim::limits::{MAX_COORDINATE, RUN_MARGIN};
use mobot_sim::session::Session;
use mobot_sim::{BlowUpCause, SimError, scenario};

/// `text` with every world position moved by `(dx, dy)` mm (object frames move with their
/// objects: polygon points and centres of friction stay).
fn translated(text: &str, dx: f64, dy: f64) -> String {
    let mut t: toml::Table = toml::from_str(text).unwrap();
    fn shift(v: &mut toml::Value, dx: f64, dy: f64) {
        let a = v.as_array_mut().unwrap();
        for (i, d) in [(0, dx), (1, dy)] {
            let x = a[i].as_float().or(a[i].as_integer().map(|n| n as f64));
            a[i] = toml::Value::Float(x.unwrap() + d);
        }
    }
    let shift_all = |v: &mut toml::Value| {
        for p in v.as_array_mut().unwrap() {
            shift(p, dx, dy);
        }
    };
    for r in t
        .get_mut("robot")
        .and_then(|v| v.as_array_mut())
        .into_iter()
        .flatten()
    {
        shift(r.get_mut("pose").unwrap(), dx, dy);
        if let Some(p) = r.get_mut("params") {
            if let Some(path) = p.get_mut("path") {
                shift_all(path);
            }
            if let Some(plan) = p.get_mut("plan") {
                plan.as_array_mut().unwrap().iter_mut().for_each(shift_all);
            }
        }
    }
    for o in t
        .get_mut("object")
        .and_then(|v| v.as_array_mut())
        .into_iter()
        .flatten()
    {
        shift(o.get_mut("pose").unwrap(), dx, dy);
    }
    for w in t
        .get_mut("wall")
        .and_then(|v| v.as_array_mut())
        .into_iter()
        .flatten()
    {
        shift(w.get_mut("start").unwrap(), dx, dy);
        shift(w.get_mut("end").unwrap(), dx, dy);
    }
    if let Some(g) = t.get_mut("goal") {
        if let Some(r) = g.get_mut("reach") {
            shift(r, dx, dy);
        }
        if let Some(f) = g.get_mut("follow") {
            shift_all(f.get_mut("path").unwrap());
        }
    }
    emit(&t)
}

/// `t` as TOML text: tables as `[name]`, arrays of tables as `[[name]]`, everything below them
/// inline (toml's own writer is behind a feature this crate does not build).
fn emit(t: &toml::Table) -> String {
    fn inline(v: &toml::Value) -> String {
        match v {
            toml::Value::String(s) => format!("{s:?}"),
            toml::Value::Integer(n) => n.to_string(),
            toml::Value::Float(x) => format!("{x:?}"),
            toml::Value::Boolean(b) => b.to_string(),
            toml::Value::Array(a) => {
                let items: Vec<String> = a.iter().map(inline).collect();
                format!("[{}]", items.join(", "))
            }
            toml::Value::Table(t) => {
                let items: Vec<String> = t
                    .iter()
                    .map(|(k, v)| format!("{k} = {}", inline(v)))
                    .collect();
                format!("{{ {} }}", items.join(", "))
            }
            toml::Value::Datetime(d) => d.to_string(),
        }
    }
    let body = |t: &toml::Table| -> String {
        t.iter()
            .map(|(k, v)| format!("{k} = {}\n", inline(v)))
            .collect()
    };
    let mut out = String::new();
    let mut tables = String::new();
    for (k, v) in t {
        match v {
            toml::Value::Table(sub) => tables += &format!("[{k}]\n{}", body(sub)),
            toml::Value::Array(a) if a.iter().all(toml::Value::is_table) && !a.is_empty() => {
                for e in a {
                    tables += &format!("[[{k}]]\n{}", body(e.as_table().unwrap()));
                }
            }
            v => out += &format!("{k} = {}\n", inline(v)),
        }
    }
    out + &tables
}

/// The scenario's run: whether it met its goal, and how far its goal's object turned, degrees.
fn outcome(text: &str, seed: u64) -> (bool, f64) {
    let mut s =
        Session::from_text("moved.toml", text, Some(seed)).unwrap_or_else(|e| panic!("{e}"));
    let summary = s.run().unwrap();
    let object = s.scenario().goal.as_ref().unwrap().object.clone().unwrap();
    let turned = summary
        .objects
        .iter()
        .find(|o| o.name == object)
        .unwrap()
        .turned;
    (summary.success, turned)
}

/// The largest offsets, on each axis, by which `text` can be moved in direction `sign` and still
/// load: its extreme position on the axis goes to the edge of the range.
fn largest_offset(text: &str, sign: f64) -> (f64, f64) {
    let s = scenario::parse("home.toml", text).unwrap();
    let mut points: Vec<[f64; 2]> = Vec::new();
    for r in &s.robots {
        points.push([r.pose[0], r.pose[1]]);
        points.extend(r.path.iter().flatten());
        points.extend(r.plan.iter().flatten().flatten());
    }
    points.extend(s.objects.iter().map(|o| [o.pose[0], o.pose[1]]));
    for w in &s.walls {
        points.extend([w.start, w.end]);
    }
    if let Some(g) = &s.goal {
        points.extend(g.reach.map(|r| [r[0], r[1]]));
        points.extend(g.follow.iter().flat_map(|f| f.path.iter().copied()));
    }
    let far = |k: usize| points.iter().map(|p| sign * p[k]).fold(f64::MIN, f64::max);
    (
        sign * (MAX_COORDINATE - far(0)),
        sign * (MAX_COORDINATE - far(1)),
    )
}

/// `name` moved by the largest offsets in each direction: the moved file loads (and a
/// millimetre further does not), and the run's outcome is the one at home.
fn holds_at_the_edge(name: &str, seed: u64) {
    let text = builtin(name).unwrap().toml;
    let home = outcome(text, seed);
    assert!(home.0, "{name} fails at home");
    for sign in [1.0, -1.0] {
        let (dx, dy) = largest_offset(text, sign);
        let further = translated(text, dx + sign, dy);
        let e = scenario::parse("further.toml", &further).unwrap_err();
        assert!(e.message.contains("valid range"), "{e}");
        let moved = outcome(&translated(text, dx, dy), seed);
        assert!(moved.0, "{name} moved by ({dx}, {dy}) mm fails: {moved:?}");
        assert!(
            (moved.1 - home.1).abs() <= 1.0,
            "{name} moved by ({dx}, {dy}) mm turns {}°, at home {}°",
            moved.1,
            home.1
        );
    }
}

#[test]
fn the_path_following_scenario_holds_at_the_edge_of_the_range() {
    holds_at_the_edge("pusher-steerer-path", 0);
}

/// Two robots balancing one push (2Mθ, ASYNC-ONLINE) are more sensitive to the f32 resolution
/// than steering: measured, they hold moved by 3 m (docs/notes/world-range.md), not at the
/// range's edge. This pins what is proven for them.
#[test]
fn two_robot_pushes_hold_moved_by_three_metres() {
    for name in ["push-straight", "couch-reorient"] {
        let text = builtin(name).unwrap().toml;
        for seed in [0, 1] {
            let home = outcome(text, seed);
            for d in [3000.0, -3000.0] {
                let moved = outcome(&translated(text, d, d), seed);
                assert!(
                    moved.0,
                    "{name} seed {seed} moved by {d} mm fails: {moved:?}"
                );
                assert!(
                    (moved.1 - home.1).abs() <= 1.0,
                    "{name} seed {seed}: {moved:?} vs {home:?}"
                );
            }
        }
    }
}

#[test]
fn a_robot_that_drives_out_of_the_range_ends_the_run() {
    let edge = MAX_COORDINATE - 300.0;
    let text = format!(
        "name = \"away\"\n[[robot]]\nname = \"lily\"\nmodel = \"lily\"\n\
         pose = [{edge}, 0.0, 0.0]\nprogram = \"align\"\n[robot.params]\nreach = 3000.0\n"
    );
    let mut s = Session::from_text("away.toml", &text, None).unwrap();
    match s.run() {
        Err(SimError::BlowUp(b)) => {
            assert_eq!(b.name, "lily");
            match b.cause {
                BlowUpCause::OutOfRange { x_mm, limit_mm, .. } => {
                    let limit = MAX_COORDINATE + RUN_MARGIN;
                    assert!(x_mm > limit && x_mm < limit + 50.0, "{x_mm}");
                    assert_eq!(limit_mm, limit);
                }
                c => panic!("{c:?}"),
            }
        }
        other => panic!("the run did not end out of range: {other:?}"),
    }
}

/// Measures, for the notes (docs/notes/world-range.md): `cargo test -p mobot-sim --test
/// world_range -- --ignored --nocapture measure`.
#[test]
#[ignore]
fn measure() {
    let env = |k: &str, d: &str| std::env::var(k).unwrap_or(d.into());
    let list = |s: String| -> Vec<f64> { s.split(',').map(|x| x.parse().unwrap()).collect() };
    let names = env("NAMES", "push-straight,couch-reorient");
    let seeds = list(env("SEEDS", "0,1"));
    let offsets = list(env("OFFSETS_M", "5,10,20,50,100"));
    for name in names.split(',') {
        let text = builtin(name).unwrap().toml;
        for &seed in &seeds {
            let seed = seed as u64;
            let home = outcome(text, seed);
            println!("{name} seed {seed}: at home {home:?}");
            for &metres in &offsets {
                for sign in [1.0, -1.0] {
                    let d = sign * metres * 1000.0;
                    let moved = outcome(&translated(text, d, d), seed);
                    println!(
                        "{name} seed {seed}: moved by ({d}, {d}) mm: {moved:?}, turn off by {:.3}°",
                        moved.1 - home.1
                    );
                }
            }
        }
    }
}
