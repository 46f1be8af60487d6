//! The `pusher` preset on the bus "moves as commanded regardless of load", where a TOMMY stalls.

mod common;

use core::pin::pin;
use core::task::{Context, Waker};

use mobot_core::{MotionError, Outcome, Robot};
use mobot_sim::{ObjectSpec, Pose, RobotSpec, Shape, World, WorldConfig};

/// A 100 kg box (floor friction μ·m·g = 490 N, beyond TOMMY's 180 N) with the robot's front
/// 5 mm from it; the robot is told to go 300 mm.
fn push_heavy_box(
    spec: RobotSpec,
    vel: f32,
) -> (
    mobot_core::motion::MotionResult<core::convert::Infallible, core::convert::Infallible>,
    f64,
) {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let b = w
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.6,
                    depth: 0.6,
                },
                100.0,
            ),
            Pose::default(),
        )
        .unwrap();
    let radius = match spec.chassis {
        mobot_sim::Chassis::Disc { radius } => radius,
        mobot_sim::Chassis::Rectangle { length, .. } => length / 2.0,
    };
    let (_, bus) = w
        .add_robot(
            "r",
            &spec,
            Pose {
                x: -0.3 - radius - 0.005,
                y: 0.0,
                theta: 0.0,
            },
        )
        .unwrap();
    let r = Robot::new(bus);
    let out = common::run_to_end(&mut w, pin!(r.translate().by(300.0).vel(vel)), 100.0);
    (out, w.pose(b).unwrap().x)
}

#[test]
fn the_pusher_moves_a_load_that_stalls_tommy() {
    let (tommy, _) = push_heavy_box(RobotSpec::tommy().noiseless(), 100.0);
    assert!(
        matches!(tommy, Err(MotionError::Impediment(_))),
        "TOMMY stalls: {tommy:?}"
    );
    let (pusher, box_x) = push_heavy_box(RobotSpec::pusher(), 100.0);
    assert_eq!(pusher, Ok(Outcome::Completed));
    // It went 300 mm, the first 5 mm to the box: the box moved the other 295 mm.
    assert!((box_x - 0.295).abs() < 0.003, "box moved {box_x} m");
}

#[test]
fn a_slow_push_against_a_load_beyond_the_limit_stalls_instead_of_hanging() {
    // At 10 mm/s the servo's proportional part alone asks for only m·v/dt = 150 N at standstill,
    // below the 180 N limit: only its integral action can saturate it and so fire the detector.
    let (out, box_x) = push_heavy_box(RobotSpec::tommy().noiseless(), 10.0);
    assert!(matches!(out, Err(MotionError::Impediment(_))), "{out:?}");
    assert!(box_x.abs() < 0.001, "the 490 N box did not move: {box_x}");
}

#[test]
fn under_load_the_servo_holds_the_commanded_speed() {
    // TOMMY pushes a 10 kg box (μ·m·g = 49 N) at 100 mm/s: once in contact the pair moves at the
    // commanded speed, not slower by the load.
    let mut w = World::new(WorldConfig::default()).unwrap();
    let b = w
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.6,
                    depth: 0.6,
                },
                10.0,
            ),
            Pose::default(),
        )
        .unwrap();
    let (_, bus) = w
        .add_robot(
            "r",
            &RobotSpec::tommy().noiseless(),
            Pose {
                x: -0.3 - 0.1525 - 0.005,
                y: 0.0,
                theta: 0.0,
            },
        )
        .unwrap();
    let r = Robot::new(bus);
    let mut m = pin!(r.translate().vel(100.0));
    let mut cx = Context::from_waker(Waker::noop());
    let mut xs = Vec::new();
    for tick in 0..300 {
        assert!(m.as_mut().poll(&mut cx).is_pending());
        w.step_n(10).unwrap();
        if tick == 200 || tick == 299 {
            xs.push((w.time(), w.pose(b).unwrap().x));
        }
    }
    let speed = (xs[1].1 - xs[0].1) / (xs[1].0 - xs[0].0);
    assert!(
        (speed - 0.1).abs() < 0.001,
        "box speed {speed} m/s under a 49 N load"
    );
}
