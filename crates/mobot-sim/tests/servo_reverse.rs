//! A robot that drove into a wall and stopped there (its motion ended by a predicate, not by a
//! stall) backs away at once: the servo's integral term must not keep pushing forward into the
//! wall and stall the reverse move.

mod common;

use core::pin::pin;
use core::task::{Context, Poll, Waker};

use mobot_core::bus::Direction;
use mobot_core::{Outcome, Robot};
use mobot_sim::{Pose, RobotSpec, World, WorldConfig};

#[test]
fn reversing_right_after_pressing_a_wall_does_not_stall() {
    let mut w = World::new(WorldConfig::default()).unwrap();
    w.add_wall("wall", &common::wall_across_x(0.5)).unwrap();
    let spec = RobotSpec::tommy().noiseless();
    let (body, bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
    let robot = Robot::new(bus);
    let program = async {
        // Drive into the wall until a switch closes (the rim meets the wall as the motion ends).
        robot
            .tolerate_impediments(
                robot
                    .translate()
                    .vel(200.0)
                    .until(|s| !s.bumpers.is_empty()),
            )
            .await
            .unwrap();
        robot
            .tolerate_impediments(robot.translate().by(100.0).dir(Direction::Reverse))
            .await
            .unwrap()
    };
    let mut program = pin!(program);
    let mut cx = Context::from_waker(Waker::noop());
    let mut pressed_x = None;
    let outcome = loop {
        if let Poll::Ready(out) = program.as_mut().poll(&mut cx) {
            break out;
        }
        if pressed_x.is_none() && !robot.read_bumpers().unwrap().is_empty() {
            pressed_x = Some(w.pose(body).unwrap().x);
        }
        w.step_n(10).unwrap();
        assert!(w.time() < 30.0, "the program did not end");
    };
    let x_at_wall = pressed_x.expect("it reached the wall");
    assert_eq!(outcome, Outcome::Completed, "the reverse move stalled");
    let x = w.pose(body).unwrap().x;
    assert!(
        x < x_at_wall - 0.08,
        "backed off to {x:.3} m from {x_at_wall:.3} m"
    );
}
