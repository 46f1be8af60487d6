//! The sonar sees a cone, not a ray: a post 10° off a unit's axis echoes inside its 25° beam
//! and not outside it. (The cone is sampled by `beam_rays` rays, 6.25° apart in the presets, so
//! things narrower than that gap can slip between them: 110 mm at 1 m.)

use mobot_core::bus::SonarRing;
use mobot_core::units::SonarId;
use mobot_sim::{ObjectSpec, Pose, RobotSpec, Shape, World, WorldConfig};

/// Range unit 0 (facing forward) reads with a 150 mm post at 1 m, `off` degrees off its axis.
fn range_with_post_at(off: f64) -> Option<f32> {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let (x, y) = (1.0 * off.to_radians().cos(), 1.0 * off.to_radians().sin());
    w.add_object(
        "post",
        &ObjectSpec::new(
            Shape::Box {
                width: 0.15,
                depth: 0.15,
            },
            5.0,
        ),
        Pose { x, y, theta: 0.0 },
    )
    .unwrap();
    let mut spec = RobotSpec::tommy().noiseless();
    spec.sonar.period = 0.01;
    let (_, mut bus) = w.add_robot("r", &spec, Pose::default()).unwrap();
    w.step_n(20).unwrap();
    bus.read_sonar(SonarId(0)).unwrap().map(|m| m.0)
}

#[test]
fn a_post_inside_the_beam_echoes_and_one_outside_does_not() {
    let half = RobotSpec::tommy().sonar.beam_width.to_degrees() / 2.0;
    assert!((half - 12.5).abs() < 1e-9);
    // 10° off: inside the cone, though the ray along the axis misses the post.
    let inside = range_with_post_at(10.0).expect("an echo from inside the beam");
    // The post's near face is about 1 m − 75 mm from the robot's centre, the unit sits on the rim.
    let expected = 1000.0 - 75.0 - 152.5;
    assert!(
        (inside as f64 - expected).abs() < 30.0,
        "{inside} mm, expected about {expected}"
    );
    assert_eq!(
        range_with_post_at(25.0),
        None,
        "25° off is outside the 25° beam"
    );
}
