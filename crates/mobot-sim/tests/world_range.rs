//! The world's valid range (`mobot_sim::limits`): a built-in scenario moved as far from the
//! origin as the range allows gives the outcome it gives at home (success, and the object's turn
//! within 1°), and a position beyond the range is refused, naming the key and its line.

#[path = "world_range/moved.rs"]
mod moved;

use mobot_sim::builtin::builtin;
use mobot_sim::limits::{MAX_COORDINATE, RUN_MARGIN};
use mobot_sim::session::Session;
use mobot_sim::{BlowUpCause, SimError, scenario};
use moved::{outcome, translated};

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

/// Two robots balancing one push are the most sensitive to the physics' resolution: in f32 they
/// failed from 4 m out (docs/notes/world-range.md).
#[test]
fn a_two_robot_push_holds_at_the_edge_of_the_range() {
    for seed in [0, 1] {
        holds_at_the_edge("push-straight", seed);
    }
}

#[test]
fn a_two_robot_reorientation_holds_at_the_edge_of_the_range() {
    for seed in [0, 1] {
        holds_at_the_edge("couch-reorient", seed);
    }
}

#[test]
fn a_robot_that_drives_out_of_the_range_ends_the_run() {
    let edge = MAX_COORDINATE - 300.0;
    let text = format!(
        "name = \"away\"\n[[robot]]\nname = \"lily\"\nmodel = \"lily\"\n\
         pose = [{edge}, 0.0, 0.0]\nprogram = \"align\"\n[robot.params]\nreach = 6000.0\n"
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
