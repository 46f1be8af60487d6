//! The push-track experiment (section 5.2, Figures 6 and 9): a TOMMY anywhere on a box's long
//! face, after align, pushes at 35° to the normal; it slides along the face toward the end its
//! push's lever arm turns the box toward (its left end, clockwise, unless it starts so far right
//! that the push line passes the centre of friction's other side), and stops on the contact
//! break at that end. Against an object it cannot move, the same circuit ends in an impediment.
//!
//! Asserted over seeds 0-19: every run ends in a contact break at the end its lever arm turns
//! the box toward, the box turned that way; a start whose arm is within what align's bound
//! (its ±2.98° off square) can change may end at either.
//!
//! Rerun: `cargo test -p mobot-circuits --test push_track -- --nocapture`.
//! The figures are in `EXPERIMENTS.md`; the assertions below are the claims its rows state.

mod common;

use mobot_circuits::{PushTrackParams, Rng, Tracked, push_track};
use mobot_sim::{Pose, RING_SWITCHES, ROBOT_DIAMETER, ring_align_angle};

const R: f64 = ROBOT_DIAMETER / 2.0;
/// The box: 600 mm deep (x), 1200 mm face (y), its rear face at x = −0.3 m.
const DEPTH: f64 = 0.6;
const FACE: f64 = 1.2;

struct Run {
    end: Option<Tracked>,
    /// Box rotation, degrees (counter-clockwise positive).
    turned: f64,
    /// The robot's final position along the face, box frame, metres (the face spans ±0.6).
    along: f64,
    start: f64,
}

fn track(seed: u64, mass: f64) -> Run {
    let mut pick = Rng::new(seed ^ 0x7EAC);
    // Anywhere on the face: the robot's centre up to a radius from either end.
    let reach = (FACE / 2.0 - R) as f32;
    let start = pick.uniform(-reach, reach) as f64;
    let (mut run, boxed, id) = common::box_and_tommy(
        seed,
        [DEPTH, FACE],
        mass,
        Pose::default(),
        Pose {
            x: -DEPTH / 2.0 - R - 0.002,
            y: start,
            theta: 0.0,
        },
    );
    let end = common::spawn_keeping(&mut run, id, move |r| async move {
        let mut rng = Rng::new(seed);
        push_track(&r, &PushTrackParams::default(), &mut rng).await
    });
    run.run_for(60.0).unwrap();
    let w = run.world();
    let (b, p) = (
        w.pose(boxed).unwrap(),
        w.pose(run.body(id).unwrap()).unwrap(),
    );
    // The robot in the box's frame.
    let (dx, dy) = (p.x - b.x, p.y - b.y);
    let along = -b.theta.sin() * dx + b.theta.cos() * dy;
    Run {
        end: end.get(),
        turned: w.turned(boxed).unwrap().to_degrees(),
        along,
        start,
    }
}

#[test]
fn push_track_slides_to_the_end_of_the_face_and_turns_the_box_clockwise() {
    let runs: Vec<Run> = (0..20).map(|s| track(s, 20.0)).collect();
    for r in &runs {
        println!(
            "from {:+.3} m: {:?}, robot at {:+.3} m along the face, box turned {:+.1}°",
            r.start, r.end, r.along, r.turned
        );
    }
    // The break comes as the rim leaves the face's corner: the robot's centre is then within a
    // radius of the end. A push whose line passes the centre of friction on the clockwise side
    // turns the box clockwise and slides the robot to the face's left end (+y); from far enough
    // right the line passes the other side, and the box turns the other way, the robot sliding
    // to the right end (Mason's voting: the sense of rotation is the side of the push line).
    // Align leaves the robot up to `bound` off square, which turns the push line about the
    // contact by as much: where the arm is shorter than that can move it (the contact's
    // distance from the centre of friction × sin bound), either sense is the arm's.
    let spec = mobot_sim::RobotSpec::tommy();
    let bound = ring_align_angle(R, RING_SWITCHES, spec.switches[0].travel);
    let arm = |r: &Run| common::clockwise_arm(DEPTH, r.start);
    let tied = |r: &Run| arm(r).abs() <= (DEPTH / 2.0).hypot(r.start) * bound.sin();
    let at_left_end = |r: &Run| r.along > FACE / 2.0 - R && r.turned < -1.0;
    let at_right_end = |r: &Run| r.along < -(FACE / 2.0 - R) && r.turned > 1.0;
    let as_the_arm_says = |r: &Run| {
        let end = if tied(r) {
            at_left_end(r) || at_right_end(r)
        } else if arm(r) > 0.0 {
            at_left_end(r)
        } else {
            at_right_end(r)
        };
        r.end == Some(Tracked::ContactBreak) && end
    };
    let ok = runs.iter().filter(|r| as_the_arm_says(r)).count();
    let clockwise = runs.iter().filter(|r| !tied(r) && arm(r) > 0.0).count();
    let ties = runs.iter().filter(|r| tied(r)).count();
    println!(
        "push-track: {ok}/20 broke contact at the end the push's lever arm turns the box toward ({clockwise} clockwise, {ties} within align's bound of no arm)"
    );
    common::experiment(
        "push-track, 20 kg box, starts anywhere on a 1200 mm face",
        runs.len(),
        ok,
        &format!(
            "contact break at an end, the box turned the way the push passes its centre of friction ({clockwise} clockwise to the left end, {} counter-clockwise to the right end, {ties} either: within align's bound of no lever arm)",
            runs.len() - clockwise - ties
        ),
        "section 5.2: push-track slides along the face, its lever arm growing, to a contact break",
    );
    assert_eq!(
        ok,
        runs.len(),
        "every run ends in a contact break at the end its lever arm turns the box toward"
    );
}
