//! Edges of the world's API: teleporting a robot, changing the physics rate, sonar blanking.

mod common;

use core::pin::pin;

use mobot_core::bus::SonarRing;
use mobot_core::units::SonarId;
use mobot_core::{Outcome, Robot};
use mobot_sim::{ObjectSpec, Pose, RobotSpec, Shape, WallSpec, World, WorldConfig};

#[test]
fn a_teleported_robot_moves_on_from_its_new_pose() {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let (body, bus) = w
        .add_robot("r", &RobotSpec::tommy().noiseless(), Pose::default())
        .unwrap();
    w.step_n(10).unwrap();
    let to = Pose {
        x: 1.0,
        y: 0.0,
        theta: std::f64::consts::FRAC_PI_2,
    };
    w.set_pose(body, to).unwrap();
    assert!(
        (w.turned(body).unwrap() - to.theta).abs() < 1e-6,
        "the teleport's turn counts"
    );
    let r = Robot::new(bus);
    let out = common::run_to_end(&mut w, pin!(r.translate().by(200.0)), 10.0);
    assert_eq!(out, Ok(Outcome::Completed));
    let p = w.pose(body).unwrap();
    assert!(
        (p.x - 1.0).abs() < 0.002 && (p.y - 0.2).abs() < 0.002,
        "moved 200 mm along its new heading: {p:?}"
    );
    // The encoders never saw the teleport: odometry moved 200 mm along the old belief.
    let odo = r.odometry().unwrap();
    assert!(
        (odo.x.0 - 200.0).abs() < 2.0 && odo.y.0.abs() < 2.0,
        "{odo:?}"
    );
}

#[test]
fn the_physics_rate_is_fixed_once_stepping_started() {
    let mut w = World::new(WorldConfig::default()).unwrap();
    w.set_physics_hz(500.0).unwrap();
    w.step_n(10).unwrap();
    assert!((w.time() - 0.02).abs() < 1e-12);
    assert!(
        w.set_physics_hz(1000.0).is_err(),
        "time is steps·dt: changing dt would rewrite it"
    );
    assert!((w.time() - 0.02).abs() < 1e-12);
}

#[test]
fn an_echo_inside_the_blanking_range_does_not_hide_the_wall_behind() {
    let mut w = World::new(WorldConfig::default()).unwrap();
    w.add_wall(
        "wall",
        &WallSpec {
            start: [1.5, -2.0],
            end: [1.5, 2.0],
            thickness: 0.1,
            friction: 0.5,
        },
    )
    .unwrap();
    // A 40 mm post 100 mm from unit 0 (inside its 150 mm blanking range), 10° off its axis: it
    // blocks the beam's rays at 0°, 6.25° and 12.5°, not those at −6.25° and −12.5°.
    let a = 10f64.to_radians();
    let (x, y) = (0.1525 + 0.1 * a.cos(), 0.1 * a.sin());
    w.add_object(
        "post",
        &ObjectSpec::new(
            Shape::Box {
                width: 0.04,
                depth: 0.04,
            },
            2.0,
        ),
        Pose { x, y, theta: 0.0 },
    )
    .unwrap();
    let mut spec = RobotSpec::tommy().noiseless();
    spec.sonar.period = 0.01;
    let (_, mut bus) = w.add_robot("r", &spec, Pose::default()).unwrap();
    w.step_n(20).unwrap();
    let range = bus
        .read_sonar(SonarId(0))
        .unwrap()
        .expect("the wall echoes");
    // The wall's near face is 1297.5 mm ahead of the unit; the nearest free ray is 6.25° off.
    let expected = 1297.5 / 6.25f64.to_radians().cos();
    assert!(
        (range.0 as f64 - expected).abs() < 2.0,
        "{range:?}, expected {expected:.1}"
    );
}

/// A noisy TOMMY drives 1 m and turns; returns its odometry. `clutter` adds a far box first.
fn odometry_after_a_drive(clutter: bool) -> mobot_core::bus::Pose {
    let mut w = World::new(WorldConfig {
        seed: 5,
        ..WorldConfig::default()
    })
    .unwrap();
    if clutter {
        w.add_object(
            "far",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.5,
                    depth: 0.5,
                },
                5.0,
            ),
            Pose {
                x: 50.0,
                y: 50.0,
                theta: 0.0,
            },
        )
        .unwrap();
    }
    let (_, bus) = w
        .add_robot("r", &RobotSpec::tommy(), Pose::default())
        .unwrap();
    let r = Robot::new(bus);
    let drive = pin!(async {
        r.translate().by(1000.0).await?;
        r.rotate().by(90.0).await
    });
    common::run_to_end(&mut w, drive, 20.0).unwrap();
    r.odometry().unwrap()
}

#[test]
fn a_robots_noise_does_not_depend_on_the_other_bodies() {
    let (plain, cluttered) = (odometry_after_a_drive(false), odometry_after_a_drive(true));
    assert_eq!(
        plain, cluttered,
        "an extra object shifted the robot's noise streams"
    );
    assert_ne!(plain.x.0, 1000.0, "and the encoders are noisy");
}
