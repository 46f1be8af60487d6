//! Sessions: a scenario's goal checked tick by tick against hand-made worlds whose answer is a
//! formula (an object spinning or sliding at a set speed on a frictionless floor), the stops
//! (goal met, strayed, timeout, finished, interrupted), the summary's counts, and the seed
//! override.

use std::ops::ControlFlow;

use mobot_core::MotionError;
use mobot_core::units::Seconds;
use mobot_sim::Twist;
use mobot_sim::programs;
use mobot_sim::runner::RobotId;
use mobot_sim::scenario::Program;
use mobot_sim::session::{Reason, Session};

/// A frictionless floor with one 400 mm box at the origin and a TOMMY far away, and the goal
/// `goal` (TOML lines of the `[goal]` table, `object = "box"` added).
fn world(goal: &str) -> String {
    format!(
        r#"name = "hand-made"
seed = 0

[[robot]]
name = "far"
model = "tommy"
pose = [-4000.0, 0.0, 0.0]

[[object]]
name = "box"
shape = "box"
size = [400, 400]
pose = [0.0, 0.0, 0.0]
mass = 5.0
friction = 0.0

[goal]
object = "box"
{goal}
"#
    )
}

/// The session with the box set moving at `v`, and a task that sleeps for ever so that the run
/// is not `finished` (the robot is idle).
fn moving(goal: &str, v: Twist) -> Session {
    let mut s = Session::from_text("hand-made.toml", &world(goal), None).unwrap();
    let r = s.runner_mut();
    r.spawn(RobotId(0), |robot| async move {
        loop {
            robot.sleep(Seconds(1.0)).await?;
        }
        #[allow(unreachable_code)]
        Ok::<(), MotionError<core::convert::Infallible>>(())
    })
    .unwrap();
    let b = r.world().find("box").unwrap();
    r.world_mut().set_velocity(b, v).unwrap();
    s
}

const TICK: f64 = 0.01;

#[test]
fn turned_is_met_when_the_object_has_turned_that_far() {
    // 1 rad/s: 90° after π/2 s.
    let mut s = moving(
        "turned = 90\ntimeout = 10",
        Twist {
            omega: 1.0,
            ..Twist::default()
        },
    );
    let sum = s.run().unwrap();
    assert_eq!(sum.reason, Reason::Until);
    assert!(sum.success);
    let expect = std::f64::consts::FRAC_PI_2;
    assert!(
        sum.sim_time_s >= expect - 1e-9 && sum.sim_time_s <= expect + TICK + 1e-9,
        "stopped at {} s, expected the first tick after {expect} s",
        sum.sim_time_s
    );
    let (turned, need) = sum.goal.as_ref().unwrap().turned.unwrap();
    assert!(turned >= need && turned < need + 1.0, "{turned}");
    assert!((sum.objects[0].turned - turned).abs() < 1e-9);
}

#[test]
fn turned_counts_either_way() {
    let mut s = moving(
        "turned = 45\ntimeout = 10",
        Twist {
            omega: -1.0,
            ..Twist::default()
        },
    );
    let sum = s.run().unwrap();
    assert_eq!(sum.reason, Reason::Until);
    assert!(sum.objects[0].turned < -44.0, "{}", sum.objects[0].turned);
}

#[test]
fn reach_is_met_within_the_tolerance() {
    // 0.5 m/s toward (1000, 0), within 50 mm: after 950 mm, 1.9 s.
    let mut s = moving(
        "reach = [1000.0, 0.0, 50.0]\ntimeout = 10",
        Twist {
            vx: 0.5,
            ..Twist::default()
        },
    );
    let sum = s.run().unwrap();
    assert_eq!(sum.reason, Reason::Until);
    assert!(
        (sum.sim_time_s - 1.9).abs() <= TICK + 1e-6,
        "{}",
        sum.sim_time_s
    );
    let (d, tol) = sum.goal.as_ref().unwrap().reach.unwrap();
    assert!(d <= tol && d > tol - 0.5 * 1000.0 * TICK - 1e-6, "{d}");
    assert!((sum.objects[0].distance - 1000.0 + d).abs() < 1e-3);
}

#[test]
fn a_goal_that_holds_at_the_start_stops_before_the_first_tick() {
    let mut s = moving("reach = [10.0, 0.0, 50.0]", Twist::default());
    let sum = s.run().unwrap();
    assert_eq!(
        (sum.reason, sum.ticks, sum.success),
        (Reason::Until, 0, true)
    );
}

#[test]
fn follow_needs_the_whole_path_within_the_corridor_and_the_end_reached() {
    // Along +x at 0.5 m/s drifting +y at 0.02 m/s: 40 mm off after 2 s, inside 50 mm.
    let mut s = moving(
        "follow = { path = [[0, 0], [1000, 0]], tolerance_mm = 50 }\ntimeout = 10",
        Twist {
            vx: 0.5,
            vy: 0.02,
            ..Twist::default()
        },
    );
    let sum = s.run().unwrap();
    assert_eq!(sum.reason, Reason::Until, "{sum:?}");
    let f = sum.goal.unwrap().follow.unwrap();
    assert!(f.to_end <= 50.0 && f.worst < 50.0, "{f:?}");
    // Met where the box first comes within 50 mm of (1000, 0).
    let t = sum.sim_time_s;
    let (x, y) = (500.0 * t, 20.0 * t);
    assert!(
        ((1000.0 - x).hypot(y) - f.to_end).abs() < 1.0,
        "{f:?} at {t}"
    );
}

#[test]
fn leaving_the_follow_corridor_stops_the_run_as_strayed() {
    // 0.1 m/s sideways: 50 mm off the line after 0.5 s.
    let mut s = moving(
        "follow = { path = [[0, 0], [1000, 0]], tolerance_mm = 50 }\ntimeout = 10",
        Twist {
            vx: 0.2,
            vy: 0.1,
            ..Twist::default()
        },
    );
    let sum = s.run().unwrap();
    assert_eq!((sum.reason, sum.success), (Reason::Strayed, false));
    assert!(
        sum.sim_time_s >= 0.5 - 1e-9 && sum.sim_time_s <= 0.5 + TICK + 1e-9,
        "{}",
        sum.sim_time_s
    );
}

#[test]
fn every_condition_must_hold() {
    // Reaches (500, 0) after ~0.9 s but has turned 90° only after π/2 s: stops at the later.
    let mut s = moving(
        "reach = [500.0, 0.0, 1000.0]\nturned = 90\ntimeout = 10",
        Twist {
            vx: 0.0,
            vy: 0.0,
            omega: 1.0,
        },
    );
    let sum = s.run().unwrap();
    assert_eq!(sum.reason, Reason::Until);
    assert!(sum.sim_time_s >= std::f64::consts::FRAC_PI_2 - 1e-9);
    // And a goal that never holds in full runs out of time.
    let mut s = moving(
        "reach = [5000.0, 0.0, 10.0]\nturned = 10\ntimeout = 0.5",
        Twist {
            omega: 1.0,
            ..Twist::default()
        },
    );
    let sum = s.run().unwrap();
    assert_eq!((sum.reason, sum.success), (Reason::Timeout, false));
}

#[test]
fn the_timeout_is_the_goals_or_the_one_set() {
    let mut s = moving("turned = 90\ntimeout = 0.25", Twist::default());
    assert_eq!(s.timeout(), 0.25);
    let sum = s.run().unwrap();
    assert_eq!((sum.reason, sum.success), (Reason::Timeout, false));
    assert!((sum.sim_time_s - 0.25).abs() < 1e-9, "{}", sum.sim_time_s);
    assert_eq!(sum.ticks, 25);

    let mut s = moving("turned = 90\ntimeout = 100", Twist::default());
    s.set_timeout(0.1).unwrap();
    let sum = s.run().unwrap();
    assert_eq!((sum.reason, sum.ticks), (Reason::Timeout, 10));
    assert!(s.set_timeout(f64::NAN).is_err());
    assert!(s.set_timeout(-1.0).is_err());
}

#[test]
fn a_run_ends_when_every_program_has() {
    // Align finds no face within 100 mm and gives up: its program ends, the goal is not met.
    let text = world("turned = 90\ntimeout = 60").replace(
        "pose = [-4000.0, 0.0, 0.0]\n",
        "pose = [-4000.0, 0.0, 180.0]\nprogram = \"align\"\n[robot.params]\nreach = 100\n",
    );
    let mut s = Session::from_text("align-nothing.toml", &text, None).unwrap();
    let sum = s.run().unwrap();
    assert_eq!((sum.reason, sum.success), (Reason::Finished, false));
    assert!(
        sum.sim_time_s > 1.0 && sum.sim_time_s < 30.0,
        "{}",
        sum.sim_time_s
    );
    // The robot drove away from the box (heading 180°) by about the reach, 100 mm.
    let moved = -4000.0 - sum.robots[0].pose[0];
    assert!(moved > 50.0 && moved < 200.0, "{moved}");

    // Idle robots only, no goal: nothing to run, finished at once, and nothing failed.
    let text = world("turned = 1").replace("[goal]\nobject = \"box\"\nturned = 1\n", "");
    let mut s = Session::from_text("idle.toml", &text, None).unwrap();
    assert!(s.scenario().goal.is_none());
    let sum = s.run().unwrap();
    assert_eq!(
        (sum.reason, sum.success, sum.ticks),
        (Reason::Finished, true, 0)
    );
}

#[test]
fn the_hook_sees_every_tick_and_can_interrupt() {
    let mut s = moving("turned = 90\ntimeout = 10", Twist::default());
    let mut seen = Vec::new();
    let sum = s
        .run_with(|s| {
            seen.push(s.runner().ticks());
            if s.runner().ticks() == 7 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        })
        .unwrap();
    assert_eq!(seen, (1..=7).collect::<Vec<u64>>());
    assert_eq!(
        (sum.reason, sum.success, sum.ticks),
        (Reason::Interrupted, false, 7)
    );
    // A stopped session does not step again.
    assert_eq!(s.step().unwrap(), Some(Reason::Interrupted));
    assert_eq!(s.runner().ticks(), 7);
}

#[test]
fn the_summary_counts_every_event_of_the_log() {
    // push-straight's first seconds: contacts, motions, impediments.
    let mut s = Session::builtin("push-straight", None).unwrap();
    s.set_timeout(3.0).unwrap();
    let sum = s.run().unwrap();
    let log = s.runner().log();
    assert!(!log.is_empty());
    let total: u64 = sum.events.iter().map(|(_, n)| n).sum();
    assert_eq!(total as usize, log.len());
    for (kind, n) in &sum.events {
        let counted = log.iter().filter(|l| l.event.name() == *kind).count();
        assert_eq!(*n as usize, counted, "{kind}");
    }
    for kind in ["impediment", "contact_break", "collision"] {
        assert!(sum.events.iter().any(|(k, _)| *k == kind), "{kind}");
    }
    for (i, r) in sum.robots.iter().enumerate() {
        let imp = log
            .iter()
            .filter(|l| l.robot.0 == i && l.event.name() == "impediment")
            .count();
        assert_eq!(r.impediments as usize, imp);
        assert!(r.bus.reads > 0 && r.bus.writes_sent > 0, "{r:?}");
    }
    assert_eq!(sum.ticks, 300);
    assert!(sum.wall_time_s > 0.0 && sum.realtime_factor > 0.0);
}

/// The world's state after `ticks` ticks of push-straight seeded `seed`.
fn hash_after(text: &str, seed: Option<u64>, ticks: u64) -> (u64, u64) {
    let mut s = Session::from_text("push-straight.toml", text, seed).unwrap();
    for _ in 0..ticks {
        s.step().unwrap();
    }
    (s.seed(), s.runner().world().state_hash())
}

#[test]
fn the_seed_override_replaces_the_files_seed_and_reproduces() {
    let text = mobot_sim::builtin::builtin("push-straight").unwrap().toml;
    let (file_seed, a) = hash_after(text, None, 200);
    assert_eq!(file_seed, 0);
    let (seed, b) = hash_after(text, Some(7), 200);
    assert_eq!(seed, 7);
    assert_ne!(a, b, "seed 7 must give another run than seed 0");
    assert_eq!(
        hash_after(text, Some(7), 200).1,
        b,
        "the same seed, the same bits"
    );
    let with_seed_7 = text.replacen("seed = 0", "seed = 7", 1);
    assert_eq!(hash_after(&with_seed_7, None, 200).1, b);
    assert_eq!(hash_after(&with_seed_7, Some(0), 200).1, a);
}

#[test]
fn programs_get_their_own_generators() {
    let seeds: Vec<u64> = (0..4).map(|i| programs::robot_seed(0, i)).collect();
    for i in 0..seeds.len() {
        for j in 0..i {
            assert_ne!(seeds[i], seeds[j]);
        }
    }
    assert_ne!(programs::robot_seed(0, 0), programs::robot_seed(1, 0));
    assert_eq!(programs::robot_seed(5, 2), programs::robot_seed(5, 2));
}

#[test]
fn bad_params_and_unavailable_programs_name_file_line_and_key() {
    let text = world("turned = 1").replace(
        "pose = [-4000.0, 0.0, 0.0]\n",
        "pose = [-4000.0, 0.0, 0.0]\nprogram = \"align\"\n[robot.params]\nstep = 100\n",
    );
    let e = Session::from_text("bad.toml", &text, None).err().unwrap();
    let line = text.lines().position(|l| l.starts_with("step")).unwrap() + 1;
    assert_eq!((e.line, e.key.as_str()), (line, "robot[0].params.step"));
    assert!(e.message.contains("not a parameter of align"), "{e}");
    assert!(
        e.to_string().starts_with(&format!("bad.toml:{line}:")),
        "{e}"
    );

    let text = world("turned = 1").replace(
        "pose = [-4000.0, 0.0, 0.0]\n",
        "pose = [-4000.0, 0.0, 0.0]\nprogram = \"two-m-theta\"\n[robot.params]\ntorque = -5\n",
    );
    let e = Session::from_text("bad.toml", &text, None).err().unwrap();
    assert_eq!(e.key, "robot[0].params.torque");
    assert!(e.message.contains("between"), "{e}");

    // A path the Steerer cannot follow: a point repeated.
    let text = world("turned = 1").replace(
        "pose = [-4000.0, 0.0, 0.0]\n",
        "pose = [-4000.0, 0.0, 0.0]\nprogram = \"steerer\"\n[robot.params]\npath = [[0, 0], [0, 0], [1000, 0]]\n",
    );
    let e = Session::from_text("path.toml", &text, None).err().unwrap();
    let line = text
        .lines()
        .position(|l| l.starts_with("name = \"far\""))
        .unwrap()
        + 1;
    assert_eq!(
        (e.line, e.key.as_str()),
        (line, "robot[0].params.path"),
        "{e}"
    );
    assert!(e.message.contains("repeats"), "{e}");

    // Waypoints are rounded to arcs the pair can follow; a corner too sharp for its segments is
    // an error naming the point.
    let steerer = |path: &str| {
        world("turned = 1").replace(
            "pose = [-4000.0, 0.0, 0.0]\n",
            &format!(
                "pose = [-4000.0, 0.0, 0.0]\nprogram = \"steerer\"\n[robot.params]\npath = {path}\n"
            ),
        )
    };
    Session::from_text(
        "corner.toml",
        &steerer("[[0, 0], [3000, 0], [3000, 3000]]"),
        None,
    )
    .unwrap();
    let e = Session::from_text(
        "sharp.toml",
        &steerer("[[0, 0], [3000, 0], [3000, 300]]"),
        None,
    )
    .err()
    .unwrap();
    assert_eq!(e.key, "robot[0].params.path", "{e}");
    assert!(e.message.contains("path point 1 turns 90°"), "{e}");
    assert!(programs::available().contains(&Program::Steerer));
}

#[test]
fn pusher_steerer_needs_a_role_and_a_plan_and_only_it_takes_them() {
    let robot = |program: &str, params: &str| {
        world("turned = 1").replace(
            "pose = [-4000.0, 0.0, 0.0]\n",
            &format!(
                "pose = [-4000.0, 0.0, 0.0]\nprogram = \"{program}\"\n[robot.params]\n{params}\n"
            ),
        )
    };
    let plan = "plan = [[[0, 0], [1000, 0]], [[1000, 0], [0, 0]]]";
    let ok = robot("pusher-steerer", &format!("role = \"steerer\"\n{plan}"));
    let s = Session::from_text("ps.toml", &ok, None).unwrap();
    assert_eq!(s.scenario().robots[0].plan.as_ref().map(Vec::len), Some(2));
    // A leg's corner too sharp to round names the leg and the point.
    let sharp = robot(
        "pusher-steerer",
        "role = \"steerer\"\nplan = [[[0, 0], [1000, 0]], [[1000, 0], [0, 0], [0, -200]]]",
    );
    let e = Session::from_text("ps.toml", &sharp, None).err().unwrap();
    assert_eq!(e.key, "robot[0].params.plan", "{e}");
    assert!(e.message.contains("leg 1: path point 1 turns"), "{e}");

    let text = robot("pusher-steerer", plan);
    let e = Session::from_text("ps.toml", &text, None).err().unwrap();
    assert!(e.message.contains("needs `role"), "{e}");
    assert_eq!(e.key, "robot[0].params");

    let text = robot("pusher-steerer", "role = \"driver\"\nplan = []");
    let e = Session::from_text("ps.toml", &text, None).err().unwrap();
    assert_eq!(e.key, "robot[0].params.role", "{e}");

    let text = robot("pusher", "role = \"pusher\"");
    let e = Session::from_text("ps.toml", &text, None).err().unwrap();
    assert_eq!(e.key, "robot[0].params.role", "{e}");
    assert!(e.message.contains("not a parameter of pusher"), "{e}");

    let text = robot(
        "pusher-steerer",
        "role = \"pusher\"\nplan = [[[0, 0], [0, 0], [5, 5]]]",
    );
    let e = Session::from_text("ps.toml", &text, None).err().unwrap();
    assert_eq!(e.key, "robot[0].params.plan", "{e}");
}

#[test]
fn a_name_that_is_neither_a_builtin_nor_a_file_says_so() {
    let e = Session::open("no-such-scenario", None).err().unwrap();
    assert!(e.message.contains("no built-in scenario or file"), "{e}");
    assert!(e.message.contains("push-straight"), "{e}");
    let e = Session::open("/no/such/file.toml", None).err().unwrap();
    assert!(e.message.contains("cannot read"), "{e}");
    assert_eq!(e.file, "/no/such/file.toml");
}

/// The largest |heading| of push-straight's robots, true, degrees, over its first `ticks`.
fn largest_turn(text: &str, ticks: u64) -> f64 {
    let mut s = Session::from_text("push-straight.toml", text, None).unwrap();
    let bodies: Vec<_> = s
        .runner()
        .robots()
        .map(|r| s.runner().body(r).unwrap())
        .collect();
    let mut most: f64 = 0.0;
    for _ in 0..ticks {
        s.step().unwrap();
        for &b in &bodies {
            let theta = s.runner().world().pose(b).unwrap().theta;
            most = most.max(theta.to_degrees().abs());
        }
    }
    most
}

#[test]
fn fine_in_a_scenario_file_reaches_two_m_theta() {
    // With `fine`, 2Mθ first brackets the face normal: it turns until the front pair opens,
    // beyond the ±3° window; without it the heading is held for the push.
    let text = mobot_sim::builtin::builtin("push-straight").unwrap().toml;
    let fine = text.replace("torque = 70.0", "torque = 70.0\nfine = true");
    assert_eq!(fine.matches("fine = true").count(), 2);
    let (held, bracketed) = (largest_turn(text, 200), largest_turn(&fine, 200));
    println!("largest turn in 2 s: held {held:.2}°, with fine {bracketed:.2}°");
    assert!(held < 1.0, "held heading turned {held}°");
    assert!(bracketed > 2.5, "bracketing turned only {bracketed}°");
}

#[test]
fn retrack_in_a_scenario_file_reaches_async_online() {
    // The same couch, seed and robots, the push re-aimed (the default) or its heading held
    // (`retrack = 0`): the key must change what the robots do.
    let text = mobot_sim::builtin::builtin("couch-reorient").unwrap().toml;
    let held = text.replace(
        "program = \"async-online\"",
        "program = \"async-online\"\n[robot.params]\nretrack = 0.0",
    );
    assert_eq!(held.matches("retrack = 0.0").count(), 2);
    let turned = |text: &str| {
        let mut s = Session::from_text("couch-reorient.toml", text, None).unwrap();
        for _ in 0..6000 {
            s.step().unwrap();
        }
        s.summary().objects[0].turned
    };
    let (tracked, held) = (turned(text), turned(&held));
    println!("couch turned in 60 s: tracking the face {tracked:.2}°, heading held {held:.2}°");
    assert!((tracked - held).abs() > 1.0, "{tracked}° either way");
}
