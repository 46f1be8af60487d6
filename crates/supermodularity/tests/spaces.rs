//! The spaces beyond Figure 10's four (spr, graze, spin, steer, 2Mθ, the communicating 2M,
//! Pusher/Steerer): each runs at a small sample count and some of its samples function
//! correctly, and each specification can fail: a configuration outside the space's design (or a
//! hostile one inside it) is judged a failure. Same seed, same estimate, bit for bit.

use mobot_circuits::Slide;
use mobot_supermodularity::measure::{Measurement, Options, measure};
use mobot_supermodularity::model::{Model, Models};
use mobot_supermodularity::scene::Contact;
use mobot_supermodularity::spaces::pusher_steerer::{self, Arc, Pair};
use mobot_supermodularity::spaces::{Circuit, align, graze, spin, spr, steer, two_m_theta};

fn small(circuit: Circuit, samples: u64) -> Measurement {
    let m = measure(
        circuit,
        &Options {
            samples,
            jobs: 2,
            seed: 0,
            models: Models::Ring,
        },
    )
    .unwrap();
    for s in &m.samples {
        println!(
            "{circuit} {} {} {}: {}",
            s.index,
            s.model,
            if s.trial.success { "ok" } else { "FAIL" },
            s.trial.detail
        );
    }
    m
}

/// A small run in which at least one sample functions correctly.
fn some_succeed(circuit: Circuit, samples: u64) {
    let m = small(circuit, samples);
    assert_eq!(m.samples.len() as u64, samples);
    assert!(
        m.estimate.successes >= 1,
        "{circuit}: none of {samples} functioned correctly"
    );
}

#[test]
fn spr_pushes_and_a_push_through_the_middle_imparts_no_torque() {
    some_succeed(Circuit::Spr, 6);
    // Square on the middle of a long face, nothing else: the box goes straight, no torque.
    let mut c = spr::Config::draw(5, Model::Tommy);
    c.0.place.face = 0;
    c.0.place.aim = 0.0;
    c.0.place.approach = 0.0;
    c.0.place.other = None;
    c.0.surface.cof_offset = [0.0, 0.0];
    let t = c.run();
    assert!(!t.success, "{}", t.detail);
    assert!(t.value.abs() < spr::TURN_DEG, "{}", t.detail);
}

#[test]
fn graze_is_judged_by_where_the_robot_really_is() {
    some_succeed(Circuit::Graze, 6);
    // A robot standing square on the same face, a graze step ahead: the graze's switches close
    // on it, a "recontact" that is not the box.
    let mut c = graze::Config::draw(1, Model::Tommy);
    c.face = 0;
    c.along = -0.5;
    c.slide = Slide::Left;
    c.from_normal = 35.0;
    c.other = Some(Contact {
        face: 0,
        along: 0.1,
    });
    let t = c.run();
    println!("{}", t.detail);
    assert!(!t.success, "{}", t.detail);
}

#[test]
fn spin_reacquires_and_fails_far_from_the_corner() {
    some_succeed(Circuit::Spin, 6);
    // A robot a metre from the corner is outside the space: its turn and approach find nothing.
    let mut c = spin::Config::draw(2, Model::Tommy);
    c.gap = 1.0;
    c.other = None;
    let t = c.run();
    assert!(!t.success, "{}", t.detail);
}

#[test]
fn two_m_theta_holds_the_box_straight_and_fails_with_the_centre_of_friction_off_the_face() {
    some_succeed(Circuit::TwoMTheta, 2);
    // The centre of friction half a metre to one side (the face is 1.2 m): outside the space,
    // the box turns away.
    let mut c = two_m_theta::Config::draw(3, Model::Tommy);
    c.surface.cof_offset = [0.0, 0.55];
    let t = c.run(two_m_theta::Team::Theta);
    assert!(!t.success, "{}", t.detail);
}

#[test]
fn the_communicating_pair_runs_on_the_same_space() {
    some_succeed(Circuit::TwoMCommunicating, 2);
}

/// A Pusher/Steerer pair on an arc of `radius` through 30° with a 1 m tail (2.25 m at 2 m),
/// the experiment's box, the Pusher `pusher_y` off the middle.
fn short_pair(pusher_y: f64, radius: f64) -> Pair {
    let mut p = pusher_steerer::draw(4, Model::Tommy);
    p.size = [0.6, 0.8];
    p.surface.cof_offset = [0.0, 0.0];
    p.surface.surface_friction = 0.3;
    p.steerer_y = 0.0;
    p.pusher = (pusher_y, 0.0, 0.0005);
    p.arc = Arc {
        lead: 0.2,
        radius,
        turn: 30f64.to_radians(),
        tail: 1.0,
    };
    p
}

#[test]
fn pusher_steerer_and_steer_succeed_on_a_gentle_arc_and_fail_beyond_their_design() {
    some_succeed(Circuit::PusherSteerer, 3);
    some_succeed(Circuit::Steer, 3);
    let steer_ok = |r: &pusher_steerer::Ran| r.finished && r.steerer_cross <= steer::MAX_CROSS;
    let pair_ok = |r: &pusher_steerer::Ran| {
        r.finished && r.face_error.abs() <= pusher_steerer::MAX_FACE_ERROR_DEG
    };
    // Centred on a gentle arc: the Steerer keeps to it and the box's faces end square to it.
    let ran = short_pair(0.0, 2.0).run();
    println!("gentle: {ran:?}");
    assert!(pair_ok(&ran) && steer_ok(&ran), "{ran:?}");
    // Told it stands 250 mm to the side of where it does, the Steerer believes it starts off its
    // path and steers onto it, by its odometry: in truth it leaves the path by 250 mm, and the
    // cross-track bound, judged on the truth, fails.
    let mut told_wrong = short_pair(0.0, 2.0);
    told_wrong.told_off = 0.25;
    let ran = told_wrong.run();
    println!("told wrong: {ran:?}");
    assert!(!steer_ok(&ran), "{ran:?}");
    // The Pusher 350 mm off the middle of the 800 mm face (outside the ±150 mm of the space).
    let ran = short_pair(0.35, 2.0).run();
    println!("Pusher off the face's middle: {ran:?}");
    assert!(!pair_ok(&ran), "{ran:?}");
}

#[test]
fn the_same_seed_gives_the_same_estimate_and_another_seed_other_samples() {
    let options = |seed| Options {
        samples: 4,
        jobs: 2,
        seed,
        models: Models::Any,
    };
    let a = measure(Circuit::Graze, &options(9)).unwrap();
    let b = measure(Circuit::Graze, &options(9)).unwrap();
    assert_eq!(a.estimate, b.estimate);
    for (x, y) in a.samples.iter().zip(&b.samples) {
        assert_eq!(x.trial.value.to_bits(), y.trial.value.to_bits());
        assert_eq!(x.trial.detail, y.trial.detail);
    }
    let c = measure(Circuit::Graze, &options(10)).unwrap();
    assert_ne!(a.samples[0].trial.detail, c.samples[0].trial.detail);
    // And the space is the configuration drawn from the sample's seed: align's draw is SPR's.
    let seed = mobot_supermodularity::seed::sample_seed(9, 0);
    assert_eq!(
        spr::Config::draw(seed, Model::Lily).0,
        align::Config::draw(seed, Model::Lily)
    );
}
