//! The graze experiment (section 5.2): a TOMMY pushes at 35° to the 2 m face of a box it cannot
//! move (500 kg), so its push-track ends in an impediment; it then grazes (default settings).
//! From a start with more than two graze steps of face ahead, the graze ends in recontact (I),
//! further along the face by the step of graze.rs's formula, `skim + (back_off − δ)/tan(angle)`
//! (633 mm); from a start 20-100 mm from the end of the face it ends by detecting that it passed
//! the end (II): by sonar well before the distance limit, and by that limit on the same robot
//! without sonar.
//! The lever arm that grows is the clockwise moment arm, about the box's centre of friction, of
//! a push at push-track's angle from where the robot touches the face (the box itself is too
//! heavy to move, so the arm is computed from where the robot is, not seen in a turn).
//!
//! Asserted over seeds 0-19: (I) in every run the push-track ends in an impediment and the graze
//! in recontact, the step within 15 % of the formula's and the arm longer; (II) at least 95 %
//! pass the end by sonar 0.1 m or more before the limit, and every run without sonar at it.
//!
//! Rerun: `cargo test -p mobot-circuits --test graze -- --nocapture`.
//! The figures are in `EXPERIMENTS.md`; the assertions below are the claims its rows state.

mod common;

use mobot_circuits::{
    GrazeParams, Grazed, PushTrackParams, Rng, Slide, Tracked, graze, push_track,
};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{BodyId, ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, World, WorldConfig};

const R: f64 = ROBOT_DIAMETER / 2.0;
/// The box: 600 mm deep (x), 2000 mm face (y), its rear face at x = −0.3 m; the robot slides
/// toward +y (its left).
const DEPTH: f64 = 0.6;
const FACE: f64 = 2.0;

struct Run {
    start: f64,
    tracked: Option<Tracked>,
    grazed: Option<Grazed>,
    /// Where the robot touched the face (its centre's y, box frame, m) when the push-track
    /// ended, and when the graze ended.
    at_impediment: f64,
    at_end: f64,
    /// Path of the graze's guarded move, m.
    travel: f64,
}

fn scene(seed: u64, start: f64, spec: &RobotSpec) -> (Runner, BodyId, RobotId) {
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut run = Runner::new(world, 100.0).unwrap();
    let boxed = run
        .world_mut()
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: DEPTH,
                    depth: FACE,
                },
                500.0,
            ),
            Pose::default(),
        )
        .unwrap();
    let id = run
        .add_robot(
            "tommy",
            spec,
            Pose {
                x: -DEPTH / 2.0 - R - 0.002,
                y: start,
                theta: 0.0,
            },
        )
        .unwrap();
    (run, boxed, id)
}

fn track_then_graze(seed: u64, start: f64, spec: &RobotSpec) -> Run {
    let (mut run, _boxed, id) = scene(seed, start, spec);
    let tracked = std::rc::Rc::new(std::cell::Cell::new(None));
    let grazed = std::rc::Rc::new(std::cell::Cell::new(None));
    let (t, g) = (tracked.clone(), grazed.clone());
    let track = PushTrackParams::default();
    let p = GrazeParams::default();
    run.spawn(id, move |r| async move {
        let mut rng = Rng::new(seed);
        t.set(Some(push_track(&r, &track, &mut rng).await?));
        g.set(Some(graze(&r, Slide::Left, track.angle, &p).await?));
        Ok::<(), mobot_core::MotionError<core::convert::Infallible>>(())
    })
    .unwrap();
    let body = run.body(id).unwrap();
    // The guarded move's path, from when the robot first runs parallel to the face (heading
    // +90°) after the push-track.
    let (mut at_impediment, mut last, mut travel) = (None, None::<(f64, f64)>, 0.0);
    while !run.finished() && run.world().time() < 60.0 {
        run.tick().unwrap();
        let pose = run.world().pose(body).unwrap();
        if at_impediment.is_none() && tracked.get().is_some() {
            at_impediment = Some(pose.y);
        }
        if let Some((x, y)) = last {
            travel += (pose.x - x).hypot(pose.y - y);
            last = Some((pose.x, pose.y));
        } else if at_impediment.is_some() && pose.theta > 1.5 {
            last = Some((pose.x, pose.y));
        }
    }
    let end = run.world().pose(body).unwrap();
    Run {
        start,
        tracked: tracked.get(),
        grazed: grazed.get(),
        at_impediment: at_impediment.unwrap_or(f64::NAN),
        at_end: end.y,
        travel,
    }
}

/// TOMMY's switch travel, m (mobot_sim::RobotSpec::tommy: 7.8 mm).
fn travel() -> f64 {
    RobotSpec::tommy().switches[0].travel
}

/// The step along the face a graze makes (graze.rs's formula): the parallel leg, plus the
/// standoff less the switch travel over the tangent of the converging angle.
fn expected_step(p: &GrazeParams) -> f64 {
    let gamma = (p.angle as f64).to_radians();
    (p.skim as f64 + (p.back_off as f64 - 1000.0 * travel()) / gamma.tan()) / 1000.0
}

/// How far the converging leg goes before giving up, m (graze.rs: overshoot × standoff / sin).
fn limit(p: &GrazeParams) -> f64 {
    p.overshoot as f64 * p.back_off as f64 / 1000.0 / (p.angle as f64).to_radians().sin()
}

#[test]
fn an_impeded_push_track_grazes_on_to_a_longer_lever_arm() {
    let step = expected_step(&GrazeParams::default());
    let mut ok = 0;
    let seeds = 20;
    let (mut arm_before, mut arm_after) = (0.0, 0.0);
    for seed in 0..seeds {
        let mut pick = Rng::new(seed ^ 0x62A2E);
        // Anywhere on the face with two steps of face ahead.
        let start = pick.uniform(-0.8, FACE as f32 / 2.0 - 2.0 * step as f32 - 0.1) as f64;
        let r = track_then_graze(seed, start, &RobotSpec::tommy());
        let moved = r.at_end - r.at_impediment;
        println!(
            "from {:+.3} m: {:?} at {:+.3} m, then {:?} at {:+.3} m (moved {:.3} m along the face; step formula {:.3} m)",
            r.start, r.tracked, r.at_impediment, r.grazed, r.at_end, moved, step
        );
        let (before, after) = (
            common::clockwise_arm(DEPTH, r.at_impediment),
            common::clockwise_arm(DEPTH, r.at_end),
        );
        arm_before += before / seeds as f64;
        arm_after += after / seeds as f64;
        if r.tracked == Some(Tracked::Impediment)
            && r.grazed == Some(Grazed::Recontact)
            && (moved - step).abs() < 0.15 * step
            && after > before
        {
            ok += 1;
        }
    }
    println!(
        "graze (I): {ok}/{seeds} recontacted further along by the step ±15%, with a longer clockwise arm about the centre of friction (mean {:.0} mm, was {:.0} mm)",
        arm_after * 1e3,
        arm_before * 1e3
    );
    common::experiment(
        "graze after an impediment",
        seeds as usize,
        ok as usize,
        &format!(
            "recontact {step:.3} m further along (formula) ± 15 %; clockwise lever arm about the centre of friction longer in every success (mean {:.0} mm, was {:.0} mm)",
            arm_after * 1e3,
            arm_before * 1e3
        ),
        "section 5.2: graze ends on recontact with a longer lever arm",
    );
    assert_eq!(ok, seeds);
}

#[test]
fn near_the_end_of_the_face_graze_detects_it_passed_the_end() {
    let p = GrazeParams::default();
    let reach = p.skim as f64 / 1000.0 + limit(&p);
    let mut no_sonar = RobotSpec::tommy();
    no_sonar.sonar.units.clear();
    let (mut by_sonar, mut by_limit) = (0, 0);
    let seeds = 20;
    for seed in 0..seeds {
        let mut pick = Rng::new(seed ^ 0xE2D);
        // 20-100 mm of face ahead of the robot's rim.
        let start = FACE / 2.0 - R - pick.uniform(0.02, 0.1) as f64;
        let with = track_then_graze(seed, start, &RobotSpec::tommy());
        let without = track_then_graze(seed, start, &no_sonar);
        println!(
            "from {:+.3} m: sonar: {:?} after {:.3} m; no sonar: {:?} after {:.3} m (limit {:.3} m)",
            start, with.grazed, with.travel, without.grazed, without.travel, reach
        );
        // The sonar's corner is seen well before the limit; without sonar the limit is reached.
        if with.grazed == Some(Grazed::PassedEnd) && with.travel < reach - 0.1 {
            by_sonar += 1;
        }
        if without.grazed == Some(Grazed::PassedEnd) && (without.travel - reach).abs() < 0.05 {
            by_limit += 1;
        }
    }
    println!(
        "graze (II): {by_sonar}/{seeds} detected the end by sonar before the limit, {by_limit}/{seeds} without sonar at the limit"
    );
    common::experiment(
        "graze near the end of the face",
        seeds as usize,
        by_sonar as usize,
        &format!(
            "end seen by sonar before the distance limit ({by_limit}/{seeds} at the limit without sonar)"
        ),
        "section 5.2: graze detects by sonar that it passed the end of the face",
    );
    assert!(by_sonar * 100 >= 95 * seeds, "{by_sonar}/{seeds}");
    assert_eq!(by_limit, seeds);
}
