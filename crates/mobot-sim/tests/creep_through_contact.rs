//! MECHANICS.md §4, quasi-static, with the load arriving through a contact: a robot pressing a
//! box with 80 % of the box's f_max moves it by well under a millimetre in ten seconds; at 120 %
//! the box slides. (Loads applied straight to the body are tested in quasi_static.rs.)

mod common;

use core::pin::pin;

use mobot_core::Robot;
use mobot_core::bus::{Axis, Drive, Wheelbase};
use mobot_sim::{ObjectSpec, Pose, RobotSpec, STANDARD_GRAVITY, Shape, World, WorldConfig};

const MASS: f64 = 20.0;
const MU: f64 = 0.5;

/// A TOMMY against a 20 kg, 0.6 × 0.6 m box with its translation compliant, pushed into the box
/// by an outside force of `fraction` · μ·m·g, for `seconds` after a second to settle; returns
/// how far the box moved, metres.
fn press(fraction: f64, seconds: f64) -> f64 {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let b = w
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.6,
                    depth: 0.6,
                },
                MASS,
            ),
            Pose::default(),
        )
        .unwrap();
    let (robot, mut bus) = w
        .add_robot(
            "r",
            &RobotSpec::tommy().noiseless(),
            Pose {
                x: -0.3 - 0.1525 - 0.001,
                y: 0.0,
                theta: 0.0,
            },
        )
        .unwrap();
    bus.start(Axis::Translation, Drive::Compliant).unwrap();
    w.set_external_force(robot, [fraction * MU * MASS * STANDARD_GRAVITY, 0.0], 0.0)
        .unwrap();
    w.run_for(1.0).unwrap();
    let start = w.pose(b).unwrap().x;
    w.run_for(seconds).unwrap();
    w.pose(b).unwrap().x - start
}

#[test]
fn a_push_inside_the_limit_surface_does_not_creep() {
    let moved = press(0.8, 10.0);
    assert!(
        moved.abs() < 0.001,
        "80 % of f_max through a contact moved the box {:.3} mm in 10 s",
        moved * 1000.0
    );
}

#[test]
fn a_push_beyond_it_slides() {
    // Net 0.2·f_max on robot and box together (35 kg): x = ½·(0.2·μ·m·g/35 kg)·t².
    let moved = press(1.2, 2.0);
    assert!(
        moved > 0.05,
        "120 % of f_max moved the box only {:.1} mm in 2 s",
        moved * 1000.0
    );
}

#[test]
fn a_robot_pushing_below_the_limit_stalls_and_the_box_stays() {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let b = w
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.6,
                    depth: 0.6,
                },
                MASS,
            ),
            Pose::default(),
        )
        .unwrap();
    let spec = RobotSpec::tommy().noiseless();
    let units = (0.8 * MU * MASS * STANDARD_GRAVITY / spec.newtons_per_unit) as f32;
    let (_, bus) = w
        .add_robot(
            "r",
            &spec,
            Pose {
                x: -0.3 - 0.1525 - 0.001,
                y: 0.0,
                theta: 0.0,
            },
        )
        .unwrap();
    let r = Robot::new(bus);
    let out = common::run_to_end(&mut w, pin!(r.translate().vel(50.0).torque(units)), 10.0);
    assert!(
        matches!(out, Err(mobot_core::MotionError::Impediment(_))),
        "{out:?}"
    );
    assert!(
        w.pose(b).unwrap().x.abs() < 0.001,
        "the box moved {} m",
        w.pose(b).unwrap().x
    );
}
