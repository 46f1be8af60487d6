//! Scenario files: the schema of API.md loads; every kind of mistake is an error naming the file,
//! the line and the key, and nothing is silently ignored.

use mobot_sim::scenario::{self, Model, Program, ScenarioError, ShapeEntry};

const GOOD: &str = r#"name = "couch-reorient"
description = "Two robots reorient a couch with ASYNC-ONLINE, no communication"
seed = 3

[world]
physics_hz = 1000
control_hz = 100
floor_friction = 0.5

[[robot]]
name = "lily"
model = "lily"
pose = [-600.0, 600.0, -90.0]
program = "async-online"

[[robot]]
name = "tommy"
model = "tommy"
pose = [600.0, -600.0, 180.0]
program = "steerer"
[robot.params]
path = [[0, 0], [5000, 0]]

[[object]]
name = "couch"
shape = "couch"
pose = [0.0, 0.0, 0.0]
mass = 30.0
friction = 0.5
surface_friction = 0.3
cof = [0.0, 0.0]

[[object]]
name = "crate"
shape = "box"
size = [600, 400]
pose = [2000.0, 0.0, 0.0]
mass = 10.0

[[wall]]
name = "north"
start = [-3000.0, 2000.0]
end = [3000.0, 2000.0]
thickness = 100.0

[goal]
turned = 1080
object = "couch"
timeout = 900
"#;

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).expect(needle) + 1
}

/// Replaces `from` by `to` in the good file and returns the error, checking it names the file.
fn error(from: &str, to: &str) -> (ScenarioError, String) {
    assert!(GOOD.contains(from), "{from}");
    let text = GOOD.replacen(from, to, 1);
    let e = scenario::parse("my-scenario.toml", &text).expect_err(to);
    assert_eq!(e.file, "my-scenario.toml");
    assert!(
        e.to_string()
            .starts_with(&format!("my-scenario.toml:{}:", e.line)),
        "{e}"
    );
    (e, text)
}

#[test]
fn the_api_example_loads_with_every_value() {
    let s = scenario::parse("good.toml", GOOD).unwrap();
    assert_eq!((s.name.as_str(), s.seed), ("couch-reorient", 3));
    assert_eq!(
        (
            s.world.physics_hz,
            s.world.control_hz,
            s.world.floor_friction
        ),
        (1000.0, 100.0, 0.5)
    );
    assert_eq!(s.robots.len(), 2);
    assert_eq!(
        (s.robots[0].model, s.robots[0].program),
        (Model::Lily, Program::AsyncOnline)
    );
    assert_eq!(s.robots[1].pose, [600.0, -600.0, 180.0]);
    assert_eq!(
        s.robots[1].path.as_deref(),
        Some(&[[0.0, 0.0], [5000.0, 0.0]][..])
    );
    assert_eq!(s.objects[0].shape, ShapeEntry::Couch);
    assert_eq!(
        s.objects[1].shape,
        ShapeEntry::Box {
            size: [600.0, 400.0]
        }
    );
    assert_eq!(
        s.objects[1].friction, 0.5,
        "an object without friction takes the world's floor_friction"
    );
    assert_eq!(s.walls[0].thickness, 100.0);
    let goal = s.goal.unwrap();
    assert_eq!(
        (goal.turned, goal.object.as_deref(), goal.timeout),
        (Some(1080.0), Some("couch"), 900.0)
    );
}

#[test]
fn unknown_keys_are_errors_at_their_line() {
    let (e, text) = error("mass = 30.0\n", "mass = 30.0\ncolour = \"red\"\n");
    assert_eq!(
        (e.line, e.key.as_str()),
        (line_of(&text, "colour"), "object[0].colour")
    );
    assert!(e.message.contains("unknown field `colour`"), "{e}");

    let (e, text) = error("seed = 3\n", "seed = 3\nsed = 4\n");
    assert_eq!((e.line, e.key.as_str()), (line_of(&text, "sed = 4"), "sed"));

    let (e, _) = error("[robot.params]\n", "[robot.params]\nspeed = 3\n");
    assert_eq!(e.key, "robot[1].params.speed");

    let (e, _) = error("physics_hz = 1000\n", "physics_hz = 1000\ngravity = 9.81\n");
    assert_eq!(e.key, "world.gravity");
}

#[test]
fn bad_values_name_the_key() {
    for (from, to, key, says) in [
        (
            "mass = 30.0",
            "mass = -3",
            "object[0].mass",
            "between 0.001 and 10000",
        ),
        (
            "mass = 30.0",
            "mass = 1e39",
            "object[0].mass",
            "between 0.001 and 10000",
        ),
        ("mass = 30.0", "mass = nan", "object[0].mass", "finite"),
        (
            "mass = 30.0",
            "mass = \"heavy\"",
            "object[0].mass",
            "invalid type",
        ),
        (
            "friction = 0.5\nsurface",
            "friction = -0.1\nsurface",
            "object[0].friction",
            "between 0 and 5",
        ),
        (
            "friction = 0.5\nsurface",
            "friction = 1e30\nsurface",
            "object[0].friction",
            "between 0 and 5",
        ),
        (
            "floor_friction = 0.5",
            "floor_friction = 9",
            "world.floor_friction",
            "between 0 and 5",
        ),
        (
            "pose = [0.0, 0.0, 0.0]",
            "pose = [0.0, 0.0]",
            "object[0].pose",
            "length 3",
        ),
        (
            "pose = [0.0, 0.0, 0.0]",
            "pose = [0.0, inf, 0.0]",
            "object[0].pose",
            "finite",
        ),
        (
            "pose = [0.0, 0.0, 0.0]",
            "pose = [0.0, 0.0, 1e30]",
            "object[0].pose",
            "within ±",
        ),
        (
            "size = [600, 400]",
            "size = [600, 0]",
            "object[1].size",
            "between 1 and 100000",
        ),
        (
            "size = [600, 400]",
            "size = [100000, 1]",
            "object[1].size",
            "1000 times",
        ),
        (
            "model = \"tommy\"",
            "model = \"robbie\"",
            "robot[1].model",
            "unknown variant `robbie`",
        ),
        (
            "program = \"async-online\"",
            "program = \"dance\"",
            "robot[0].program",
            "unknown variant `dance`",
        ),
        (
            "shape = \"couch\"",
            "shape = \"sofa\"",
            "object[0].shape",
            "unknown shape `sofa`",
        ),
        (
            "control_hz = 100",
            "control_hz = 300",
            "world.control_hz",
            "must divide",
        ),
        (
            "physics_hz = 1000",
            "physics_hz = 0",
            "world.physics_hz",
            "between 10 and 100000",
        ),
        (
            "physics_hz = 1000",
            "physics_hz = 0.001",
            "world.physics_hz",
            "between 10 and 100000",
        ),
        (
            "path = [[0, 0], [5000, 0]]",
            "path = [[0, 0]]",
            "robot[1].params.path",
            "at least 2",
        ),
        (
            "object = \"couch\"",
            "object = \"chair\"",
            "goal.object",
            "no object is named `chair`",
        ),
        ("timeout = 900", "timeout = -1", "goal.timeout", "between"),
        ("turned = 1080", "turned = -5", "goal.turned", "positive"),
        (
            "name = \"tommy\"",
            "name = \"lily\"",
            "robot[1].name",
            "used twice",
        ),
        (
            "name = \"north\"",
            "name = \"crate\"",
            "wall[0].name",
            "used twice",
        ),
        (
            "end = [3000.0, 2000.0]",
            "end = [-3000.0, 2000.0]",
            "wall[0].end",
            "at least 1 mm apart",
        ),
        (
            "thickness = 100.0",
            "thickness = 1e-9",
            "wall[0].thickness",
            "between 1 and 100000",
        ),
        ("seed = 3", "seed = -3", "seed", "zero or more"),
    ] {
        let (e, text) = error(from, to);
        assert_eq!(e.key, key, "{to}: {e}");
        assert!(e.message.contains(says), "{to}: {e}");
        let changed_line = GOOD[..GOOD.find(from).unwrap()].matches('\n').count() + 1;
        assert_eq!(e.line, changed_line, "{to}: {e}");
        let _ = text;
    }
}

#[test]
fn fine_is_a_flag_of_two_m_theta_only() {
    let two_m = |params: &str| {
        GOOD.replacen(
            "program = \"steerer\"\n[robot.params]\npath = [[0, 0], [5000, 0]]",
            &format!("program = \"two-m-theta\"\n[robot.params]\n{params}"),
            1,
        )
    };
    for (params, fine) in [
        ("fine = true", Some(true)),
        ("fine = false", Some(false)),
        ("step = 150.0", None),
    ] {
        let s = scenario::parse("good.toml", &two_m(params)).unwrap();
        assert_eq!(s.robots[1].program, Program::TwoMTheta);
        assert_eq!(s.robots[1].params.fine, fine, "{params}");
    }
    for (text, says) in [
        (two_m("fine = 1"), "invalid type"),
        (two_m("fine = \"yes\""), "invalid type"),
        (
            GOOD.replacen(
                "path = [[0, 0], [5000, 0]]",
                "path = [[0, 0], [5000, 0]]\nfine = true",
                1,
            ),
            "`fine` is not a parameter of steerer",
        ),
    ] {
        let e = scenario::parse("my-scenario.toml", &text).expect_err(says);
        assert_eq!(e.key, "robot[1].params.fine", "{e}");
        assert!(e.message.contains(says), "{e}");
        assert_eq!(e.line, line_of(&text, "fine = "), "{e}");
    }
}

#[test]
fn missing_keys_that_a_shape_or_program_needs() {
    let (e, _) = error("size = [600, 400]\n", "");
    assert!(e.message.contains("a box needs `size"), "{e}");
    assert_eq!(e.key, "object[1].shape");
    let (e, _) = error("[robot.params]\npath = [[0, 0], [5000, 0]]\n", "");
    assert!(e.message.contains("the steerer needs"), "{e}");
    let (e, _) = error("shape = \"couch\"\n", "shape = \"couch\"\nsize = [1, 1]\n");
    assert!(e.message.contains("for boxes only"), "{e}");
    let (e, _) = error(
        "shape = \"couch\"\n",
        "shape = \"polygon\"\npoints = [[0, 0], [1000, 0], [2000, 0]]\n",
    );
    assert!(e.message.contains("no area"), "{e}");
}

#[test]
fn a_goal_must_ask_for_something() {
    let (e, _) = error("turned = 1080\n", "");
    assert_eq!(e.key, "goal");
    assert!(e.message.contains("at least one of"), "{e}");
}

#[test]
fn the_key_after_a_multi_line_array_is_named_right() {
    let (e, text) = error(
        "shape = \"couch\"\npose = [0.0, 0.0, 0.0]\nmass = 30.0",
        "shape = \"polygon\"\npoints = [\n  [0, 0],\n  [800, 0],\n  [800, 300],\n]\npose = [0.0, 0.0, 0.0]\nmass = -1",
    );
    assert_eq!(e.key, "object[0].mass", "{e}");
    assert_eq!(e.line, line_of(&text, "mass = -1"));
}

#[test]
fn malformed_toml_is_an_error_with_its_line() {
    let (e, text) = error("[goal]", "[goal\n");
    assert_eq!(e.line, line_of(&text, "[goal"));
    assert!(
        e.message.contains("expected `]`") || e.message.contains("unclosed"),
        "{e}"
    );
}

#[test]
fn a_missing_file_is_an_error_naming_it() {
    let e = scenario::load(std::path::Path::new("/no/such/scenario.toml")).unwrap_err();
    assert_eq!(e.file, "/no/such/scenario.toml");
    assert!(e.to_string().contains("cannot read"), "{e}");
}

mod loading {
    use super::*;
    use core::pin::pin;
    use mobot_sim::load;

    fn without_steerer() -> String {
        GOOD.replace(
            "program = \"steerer\"\n[robot.params]\npath = [[0, 0], [5000, 0]]\n",
            "program = \"idle\"\n",
        )
    }

    #[test]
    fn a_scenario_loads_into_a_world_in_si_units() {
        let s = scenario::parse("good.toml", GOOD).unwrap();
        let loaded = load::load(&s, None).unwrap();
        let w = &loaded.world;
        assert_eq!(loaded.control_hz, 100.0);
        assert_eq!(loaded.robots.len(), 2);
        let lily = &loaded.robots[0];
        assert_eq!(
            (lily.name.as_str(), lily.model, lily.program),
            ("lily", Model::Lily, Program::AsyncOnline)
        );
        let p = w.pose(lily.body).unwrap();
        let quarter = std::f64::consts::FRAC_PI_2;
        assert!(
            (p.x + 0.6).abs() < 1e-6
                && (p.y - 0.6).abs() < 1e-6
                && (p.theta + quarter).abs() < 1e-6,
            "{p:?}"
        );
        let tommy = w.pose(loaded.robots[1].body).unwrap();
        assert!(
            (tommy.theta.abs() - std::f64::consts::PI).abs() < 1e-6,
            "180° is π: {tommy:?}"
        );
        assert_eq!(
            loaded.robots[1].path.as_deref(),
            Some(&[[0.0, 0.0], [5.0, 0.0]][..]),
            "mm become metres"
        );
        let crate_ = w.find("crate").unwrap();
        assert!((w.pose(crate_).unwrap().x - 2.0).abs() < 1e-6);
        assert!(w.find("north").is_ok());
        // The file's seed unless one is given.
        assert_eq!(w.config().seed, 3);
        assert_eq!(load::load(&s, Some(9)).unwrap().world.config().seed, 9);
    }

    #[test]
    fn a_loaded_robot_runs_a_motion_through_its_bus() {
        let s = scenario::parse("good.toml", &without_steerer()).unwrap();
        let mut loaded = load::load(&s, None).unwrap();
        // tommy faces -x (180°) with free floor ahead.
        let robot = mobot_core::Robot::new(loaded.robots[1].bus.clone());
        let start = loaded.world.pose(loaded.robots[1].body).unwrap();
        let mut m = pin!(robot.translate().by(200.0));
        let mut cx = core::task::Context::from_waker(core::task::Waker::noop());
        let mut done = None;
        for _ in 0..1000 {
            if let core::task::Poll::Ready(out) = core::future::Future::poll(m.as_mut(), &mut cx) {
                done = Some(out);
                break;
            }
            loaded.world.step_n(10).unwrap();
        }
        assert_eq!(done, Some(Ok(mobot_core::Outcome::Completed)));
        let end = loaded.world.pose(loaded.robots[1].body).unwrap();
        assert!(
            ((end.x - start.x) + 0.2).abs() < 0.002,
            "moved {} m",
            end.x - start.x
        );
    }

    #[test]
    fn overlapping_bodies_are_an_error_naming_both() {
        // Put lily inside the couch.
        let text = without_steerer().replace(
            "pose = [-600.0, 600.0, -90.0]",
            "pose = [100.0, 100.0, 0.0]",
        );
        let s = scenario::parse("overlap.toml", &text).unwrap();
        let e = load::load(&s, None).unwrap_err();
        assert_eq!(e.file, "overlap.toml");
        assert!(e.message.contains("`lily` overlaps `couch`"), "{e}");
        assert_eq!(e.key, "robot[0]");
        assert_eq!(e.line, line_of(&text, "name = \"lily\""));
        // Touching is allowed: a robot right against the couch's long side.
        let [_, depth] = mobot_sim::COUCH_SIZE;
        let y = depth * 500.0 + mobot_sim::ROBOT_DIAMETER * 500.0;
        let touching = without_steerer().replace(
            "pose = [-600.0, 600.0, -90.0]",
            &format!("pose = [0.0, {y}, -90.0]"),
        );
        load::load(&scenario::parse("touch.toml", &touching).unwrap(), None)
            .expect("touching is not overlapping");
    }
}

#[test]
fn retrack_is_a_parameter_of_async_online_only() {
    let with = |params: &str| {
        GOOD.replacen(
            "program = \"async-online\"",
            &format!("program = \"async-online\"\n[robot.params]\n{params}"),
            1,
        )
    };
    for (params, retrack) in [
        ("retrack = 0.0", Some(0.0)),
        ("retrack = 25", Some(25.0)),
        ("", None),
    ] {
        let s = scenario::parse("good.toml", &with(params)).unwrap();
        assert_eq!(s.robots[0].program, Program::AsyncOnline);
        assert_eq!(s.robots[0].params.retrack, retrack, "{params}");
    }
    for (text, key_line, says) in [
        (with("retrack = -5.0"), "retrack = ", "degrees"),
        (with("retrack = nan"), "retrack = ", "finite"),
        (with("retrack = \"off\""), "retrack = ", "invalid type"),
        (
            GOOD.replacen(
                "path = [[0, 0], [5000, 0]]",
                "path = [[0, 0], [5000, 0]]\nretrack = 20.0",
                1,
            ),
            "retrack = 20",
            "`retrack` is not a parameter of steerer",
        ),
    ] {
        let e = scenario::parse("my-scenario.toml", &text).expect_err(says);
        assert!(e.key.ends_with("params.retrack"), "{e}");
        assert!(e.message.contains(says), "{e}");
        assert_eq!(e.line, line_of(&text, key_line), "{e}");
    }
}

/// `(from, to, key, says)`: the good file with `from` replaced by `to` is an error at the changed
/// line naming `key` and saying `says`.
fn assert_errors(cases: &[(&str, &str, &str, &str)]) {
    for &(from, to, key, says) in cases {
        let (e, text) = error(from, to);
        assert_eq!(e.key, key, "{to}: {e}");
        assert!(e.message.contains(says), "{to}: {e}");
        let changed = to.lines().next().unwrap();
        assert_eq!(e.line, line_of(&text, changed), "{to}: {e}");
    }
}

#[test]
fn extra_array_elements_are_errors_naming_the_key() {
    assert_errors(&[
        (
            "pose = [-600.0, 600.0, -90.0]",
            "pose = [-600.0, 600.0, -90.0, \"extra\"]",
            "robot[0].pose",
            "invalid length 4, expected an array of length 3",
        ),
        (
            "pose = [0.0, 0.0, 0.0]",
            "pose = [0.0, 0.0, 0.0, 1.0]",
            "object[0].pose",
            "invalid length 4",
        ),
        (
            "size = [600, 400]",
            "size = [600, 400, 300]",
            "object[1].size",
            "invalid length 3, expected an array of length 2",
        ),
        (
            "cof = [0.0, 0.0]",
            "cof = [0.0, 0.0, \"x\"]",
            "object[0].cof",
            "invalid length 3",
        ),
        (
            "path = [[0, 0], [5000, 0]]",
            "path = [[0, 0], [5000, 0, 7]]",
            "robot[1].params.path",
            "invalid length 3",
        ),
        (
            "start = [-3000.0, 2000.0]",
            "start = [-3000.0, 2000.0, 0.0]",
            "wall[0].start",
            "invalid length 3",
        ),
    ]);
}

#[test]
fn positions_beyond_the_world_range_name_the_key() {
    use mobot_sim::limits::MAX_COORDINATE;
    let beyond = MAX_COORDINATE + 1.0;
    let says = format!("within ±{MAX_COORDINATE} mm of the origin");
    let robot = format!("pose = [{beyond}, 600.0, -90.0]");
    let object = format!("pose = [0.0, -{beyond}, 0.0]");
    let start = format!("start = [-{beyond}, 2000.0]");
    let end = format!("end = [3000.0, {beyond}]");
    let path = format!("path = [[0, 0], [{beyond}, 0]]");
    let reach = format!("reach = [{beyond}, 0.0, 100.0]\nobject = \"couch\"");
    let follow = format!(
        "follow = {{ path = [[0.0, 0.0], [0.0, {beyond}]], tolerance_mm = 100.0 }}\nobject = \"couch\""
    );
    assert_errors(&[
        (
            "pose = [-600.0, 600.0, -90.0]",
            &robot,
            "robot[0].pose",
            &says,
        ),
        ("pose = [0.0, 0.0, 0.0]", &object, "object[0].pose", &says),
        ("start = [-3000.0, 2000.0]", &start, "wall[0].start", &says),
        ("end = [3000.0, 2000.0]", &end, "wall[0].end", &says),
        (
            "path = [[0, 0], [5000, 0]]",
            &path,
            "robot[1].params.path",
            &says,
        ),
        (
            "turned = 1080\nobject = \"couch\"",
            &reach,
            "goal.reach",
            &says,
        ),
        (
            "turned = 1080\nobject = \"couch\"",
            &follow,
            "goal.follow",
            &says,
        ),
    ]);
    // At the edge is inside.
    let edge = GOOD.replacen(
        "pose = [2000.0, 0.0, 0.0]",
        &format!("pose = [{MAX_COORDINATE}, -{MAX_COORDINATE}, 0.0]"),
        1,
    );
    scenario::parse("edge.toml", &edge).unwrap();
}

#[test]
fn rates_are_bounded_so_that_every_run_ends() {
    assert_errors(&[
        (
            "control_hz = 100",
            "control_hz = 1e-300",
            "world.control_hz",
            "between 10 and 100000",
        ),
        (
            "control_hz = 100",
            "control_hz = 0.001",
            "world.control_hz",
            "between 10 and 100000",
        ),
        (
            "physics_hz = 1000",
            "physics_hz = 1e6",
            "world.physics_hz",
            "between 10 and 100000",
        ),
    ]);
}

#[test]
fn a_follow_path_of_identical_points_is_an_error() {
    assert_errors(&[(
        "turned = 1080\nobject = \"couch\"",
        "follow = { path = [[5.0, 5.0], [5.0, 5.0], [5.0, 5.0]], tolerance_mm = 100.0 }\nobject = \"couch\"",
        "goal.follow",
        "the path has no length",
    )]);
    assert_errors(&[(
        "path = [[0, 0], [5000, 0]]",
        "path = [[7, 7], [7, 7]]",
        "robot[1].params.path",
        "no length",
    )]);
}

#[test]
fn a_polygon_of_too_many_points_says_why() {
    let n = 1000;
    let points: Vec<String> = (0..n)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / n as f64;
            format!("[{:.3}, {:.3}]", 500.0 * a.cos(), 500.0 * a.sin())
        })
        .collect();
    let to = format!("shape = \"polygon\"\npoints = [{}]", points.join(", "));
    let (e, _) = error("shape = \"box\"\nsize = [600, 400]", &to);
    assert_eq!(e.key, "object[1].points", "{e}");
    assert!(
        e.message
            .contains("has 1000 points; a polygon may have at most 256"),
        "{e}"
    );
}

#[test]
fn more_bodies_than_a_world_holds_is_an_error_naming_the_maximum() {
    use mobot_sim::limits::MAX_BODIES;
    let mut text = String::from("name = \"crowd\"\n");
    for i in 0..=MAX_BODIES {
        text += &format!(
            "[[robot]]\nname = \"r{i}\"\nmodel = \"tommy\"\npose = [{}, {}, 0]\n",
            (i % 32) as f64 * 500.0 - 15500.0,
            (i / 32) as f64 * 500.0 - 15500.0
        );
    }
    let e = scenario::parse("crowd.toml", &text).unwrap_err();
    assert_eq!(e.key, format!("robot[{MAX_BODIES}].name"), "{e}");
    assert_eq!(e.line, line_of(&text, &format!("\"r{MAX_BODIES}\"")), "{e}");
    assert!(
        e.message
            .contains(&format!("a world holds at most {MAX_BODIES}")),
        "{e}"
    );
    // One fewer loads.
    let fewer = &text[..text
        .find(&format!("[[robot]]\nname = \"r{MAX_BODIES}\""))
        .unwrap()];
    let s = scenario::parse("crowd.toml", fewer).unwrap();
    mobot_sim::load::load(&s, None).unwrap();
}

#[test]
fn a_file_larger_than_the_limit_is_refused_before_parsing() {
    use mobot_sim::limits::MAX_FILE_BYTES;
    let mut text = String::from("name = \"big\"\n");
    let mut i = 0;
    while text.len() <= MAX_FILE_BYTES {
        text += &format!("unknown_key_{i} = \"{}\"\n", "x".repeat(100));
        i += 1;
    }
    let says = format!("larger than {MAX_FILE_BYTES} bytes (4 MiB)");
    let e = scenario::parse("big.toml", &text).unwrap_err();
    assert!(e.message.contains(&says), "{e}");
    assert_eq!((e.line, e.key.as_str()), (0, ""), "{e}");
    let path = std::env::temp_dir().join(format!("mobot-big-{}.toml", std::process::id()));
    std::fs::write(&path, &text).unwrap();
    let e = scenario::load(&path).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    assert!(e.message.contains(&says), "{e}");
    // An endless file is refused after reading as much, not read to the end.
    if std::path::Path::new("/dev/zero").exists() {
        let e = scenario::read(std::path::Path::new("/dev/zero")).unwrap_err();
        assert!(e.message.contains(&says), "{e}");
    }
}
