//! A corrupt or runaway state is a typed error from `step`, never silently continued.

use mobot_sim::{
    BlowUpCause, ObjectSpec, Pose, PusherSpec, Shape, SimError, Twist, World, WorldConfig,
};

fn world_with_box() -> (World, mobot_sim::BodyId) {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let id = w
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.5,
                    depth: 0.5,
                },
                5.0,
            ),
            Pose::default(),
        )
        .unwrap();
    w.run_for(0.01).unwrap();
    (w, id)
}

fn cause(r: Result<(), SimError>) -> BlowUpCause {
    match r {
        Err(SimError::BlowUp(b)) => b.cause,
        other => panic!("expected a blow-up, got {other:?}"),
    }
}

#[test]
fn nan_velocity_is_a_blow_up_and_the_world_stays_stopped() {
    let (mut w, id) = world_with_box();
    w.set_velocity(
        id,
        Twist {
            vx: f64::NAN,
            vy: 0.0,
            omega: 0.0,
        },
    )
    .unwrap();
    assert_eq!(
        cause(w.step()),
        BlowUpCause::NonFinite {
            quantity: "linear velocity"
        }
    );
    let steps = w.steps();
    // Still refused, and time did not advance.
    assert!(matches!(w.step(), Err(SimError::BlowUp(_))));
    assert_eq!(w.steps(), steps);
}

#[test]
fn absurd_speed_and_spin_are_runaways() {
    let (mut w, id) = world_with_box();
    w.set_velocity(
        id,
        Twist {
            vx: 1e4,
            vy: 0.0,
            omega: 0.0,
        },
    )
    .unwrap();
    assert!(matches!(cause(w.step()), BlowUpCause::RunawaySpeed { .. }));
    let (mut w, id) = world_with_box();
    w.set_velocity(
        id,
        Twist {
            vx: 0.0,
            vy: 0.0,
            omega: 1e5,
        },
    )
    .unwrap();
    assert!(matches!(cause(w.step()), BlowUpCause::RunawaySpin { .. }));
}

#[test]
fn nan_force_and_nan_pusher_command_are_caught() {
    let (mut w, id) = world_with_box();
    w.set_external_force(id, [f64::INFINITY, 0.0], 0.0).unwrap();
    assert_eq!(
        cause(w.step()),
        BlowUpCause::NonFinite {
            quantity: "external force"
        }
    );
    let (mut w, _) = world_with_box();
    let p = w
        .add_pusher("p", &PusherSpec::default(), [-1.0, 0.0])
        .unwrap();
    w.set_pusher_velocity(p, [f64::NAN, 0.0]).unwrap();
    let e = w.step().unwrap_err();
    assert!(e.to_string().contains("non-finite"), "{e}");
}

#[test]
fn bad_arguments_are_refused_at_the_call() {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let bad = ObjectSpec::new(
        Shape::Box {
            width: -1.0,
            depth: 0.5,
        },
        5.0,
    );
    assert!(matches!(
        w.add_object("a", &bad, Pose::default()),
        Err(SimError::InvalidArgument { what: "shape", .. })
    ));
    let bad = ObjectSpec::new(Shape::Couch, f64::NAN);
    assert!(matches!(
        w.add_object("a", &bad, Pose::default()),
        Err(SimError::InvalidArgument { what: "mass", .. })
    ));
    let ok = ObjectSpec::new(Shape::Couch, 30.0);
    w.add_object("a", &ok, Pose::default()).unwrap();
    assert!(matches!(
        w.add_object("a", &ok, Pose::default()),
        Err(SimError::DuplicateName(_))
    ));
    assert!(
        World::new(WorldConfig {
            physics_hz: 0.0,
            ..WorldConfig::default()
        })
        .is_err()
    );
}
