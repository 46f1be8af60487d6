//! The push-track experiment (section 5.2, Figures 6 and 9): a TOMMY on a box's long face, after
//! align, pushes at 35° to the normal; it slides along the face toward its left end, turning the
//! box clockwise as its lever arm grows, and stops on the contact break at the end. Against an
//! object it cannot move, the same circuit ends in an impediment.

mod common;

use mobot_circuits::{PushTrackParams, Rng, Tracked, push_track};
use mobot_sim::{Pose, ROBOT_DIAMETER};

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
    let start = pick.uniform(-0.3, 0.3) as f64;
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
    // radius of the end.
    let broke = runs
        .iter()
        .filter(|r| r.end == Some(Tracked::ContactBreak) && r.along > FACE / 2.0 - R)
        .count();
    let clockwise = runs.iter().filter(|r| r.turned < -1.0).count();
    println!(
        "push-track: {broke}/20 broke contact at the face's left end, {clockwise}/20 turned the box clockwise by > 1°"
    );
    common::experiment(
        "push-track, 20 kg box, from anywhere on a 1200 mm face",
        runs.len(),
        broke.min(clockwise),
        &format!("{broke} broke contact at the face's end, {clockwise} turned the box clockwise"),
        "section 5.2: push-track slides along the face, its lever arm growing, to a contact break",
    );
    assert_eq!(
        broke,
        runs.len(),
        "every run ends in a contact break at the end"
    );
    assert_eq!(
        clockwise,
        runs.len(),
        "and imparts the torque of its growing lever arm"
    );
}

#[test]
fn against_an_object_it_cannot_move_push_track_ends_in_an_impediment() {
    // 500 kg: 2450 N of floor friction against TOMMY's 180 N.
    let r = track(3, 500.0);
    assert_eq!(r.end, Some(Tracked::Impediment));
    assert!(r.turned.abs() < 0.5, "{}", r.turned);
}
