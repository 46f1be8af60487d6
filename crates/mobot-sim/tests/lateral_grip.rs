//! The wheels' sideways grip is a stick constraint solved with the contacts' load included: a
//! robot standing still while a box presses on its side with a load below its grip limit
//! (`wheel_grip · m · g`) does not creep sideways; above the limit it slips.
//!
//! The box is pushed toward the robot by an outside force; its own floor friction is small, so
//! nearly all of that force reaches the robot through the contact.

use mobot_sim::{
    Chassis, ObjectSpec, Pose, RobotSpec, STANDARD_GRAVITY, Shape, World, WorldConfig,
};

const BOX_MASS: f64 = 5.0;
const BOX_MU: f64 = 0.05;
const BOX_SIDE: f64 = 0.3;

/// The robot's grip limit, N.
fn grip_limit(spec: &RobotSpec) -> f64 {
    spec.wheel_grip * spec.mass * STANDARD_GRAVITY
}

/// Half the robot's extent across its heading, metres.
fn half_width(spec: &RobotSpec) -> f64 {
    match spec.chassis {
        Chassis::Disc { radius } => radius,
        Chassis::Rectangle { width, .. } => width / 2.0,
    }
}

/// A robot at rest at the origin facing +x, a box against its left side pressed toward it by
/// `load` newtons (plus what the box's own floor friction takes); returns how far the robot
/// moved sideways (metres, toward −y positive) during `seconds` after one second to settle.
fn pressed_sideways(spec: &RobotSpec, load: f64, seconds: f64) -> f64 {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let (robot, _bus) = w.add_robot("r", spec, Pose::default()).unwrap();
    let mut boxed = ObjectSpec::new(
        Shape::Box {
            width: BOX_SIDE,
            depth: BOX_SIDE,
        },
        BOX_MASS,
    );
    boxed.floor_friction = BOX_MU;
    let y = half_width(spec) + BOX_SIDE / 2.0 + 0.0005;
    let b = w
        .add_object(
            "box",
            &boxed,
            Pose {
                x: 0.0,
                y,
                theta: 0.0,
            },
        )
        .unwrap();
    let push = load + BOX_MU * BOX_MASS * STANDARD_GRAVITY;
    w.set_external_force(b, [0.0, -push], 0.0).unwrap();
    w.run_for(1.0).unwrap();
    let start = w.pose(robot).unwrap().y;
    w.run_for(seconds).unwrap();
    start - w.pose(robot).unwrap().y
}

fn models() -> [RobotSpec; 4] {
    [
        RobotSpec::tommy().noiseless(),
        RobotSpec::lily().noiseless(),
        RobotSpec::camel().noiseless(),
        RobotSpec::pusher(),
    ]
}

#[test]
fn a_side_load_below_the_grip_limit_does_not_creep() {
    for spec in models() {
        // Half the grip limit, at most 60 N (the probe's limit is 196 kN).
        let load = (0.5 * grip_limit(&spec)).min(60.0);
        let moved = pressed_sideways(&spec, load, 10.0);
        println!(
            "{}: {load:.0} N sideways, moved {:.4} mm in 10 s",
            spec.model,
            moved * 1e3
        );
        assert!(
            moved.abs() < 0.001,
            "{} under {load:.0} N sideways (grip limit {:.0} N) moved {:.2} mm in 10 s",
            spec.model,
            grip_limit(&spec),
            moved * 1e3
        );
    }
}

#[test]
fn a_side_load_beyond_the_grip_limit_slips() {
    for spec in models().into_iter().filter(|s| s.model != "pusher") {
        let limit = grip_limit(&spec);
        // Net 0.2·limit on robot and box together: x = ½·(0.2·limit/(m + m_box))·t², t = 1 s;
        // require at least half of that.
        let moved = pressed_sideways(&spec, 1.2 * limit, 1.0);
        let expected = 0.5 * (0.2 * limit / (spec.mass + BOX_MASS)) * 1.0;
        assert!(
            moved > 0.5 * expected,
            "{} under 120 % of its grip limit moved only {:.1} mm sideways in 1 s (expected ≈ {:.0})",
            spec.model,
            moved * 1e3,
            expected * 1e3
        );
    }
}
