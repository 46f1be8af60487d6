//! Same setup, same seed ⇒ the same bits: two independent 60 s runs end with the same state hash.

use mobot_sim::{
    CofDrift, GRIPPY, ObjectSpec, Pose, PusherSpec, Shape, WallSpec, World, WorldConfig,
};

fn scene(seed: u64) -> World {
    let mut w = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut a = ObjectSpec::new(
        Shape::Box {
            width: 0.6,
            depth: 0.4,
        },
        8.0,
    );
    a.cof_offset = [0.05, -0.03];
    a.cof_drift = Some(CofDrift::default());
    a.surface_friction = GRIPPY;
    w.add_object(
        "box",
        &a,
        Pose {
            x: 0.0,
            y: 0.0,
            theta: 0.1,
        },
    )
    .unwrap();
    let mut cab = ObjectSpec::new(Shape::FileCabinet, 25.0);
    cab.cof_drift = Some(CofDrift {
        sigma: 0.03,
        ..CofDrift::default()
    });
    w.add_object(
        "cabinet",
        &cab,
        Pose {
            x: 0.9,
            y: 0.1,
            theta: 0.0,
        },
    )
    .unwrap();
    let l = ObjectSpec::new(
        Shape::Polygon {
            points: vec![
                [0.0, 0.0],
                [0.8, 0.0],
                [0.8, 0.3],
                [0.3, 0.3],
                [0.3, 0.7],
                [0.0, 0.7],
            ],
        },
        12.0,
    );
    w.add_object(
        "ell",
        &l,
        Pose {
            x: -0.5,
            y: 1.0,
            theta: -0.3,
        },
    )
    .unwrap();
    w.add_wall(
        "east",
        &WallSpec {
            start: [3.0, -2.0],
            end: [3.0, 2.0],
            thickness: 0.1,
            friction: 0.4,
        },
    )
    .unwrap();
    let p = w
        .add_pusher(
            "p",
            &PusherSpec {
                radius: 0.02,
                friction: 0.8,
            },
            [-0.35, 0.05],
        )
        .unwrap();
    w.set_pusher_velocity(p, [0.03, 0.0]).unwrap();
    let q = w
        .add_pusher("q", &PusherSpec::default(), [-0.2, 0.6])
        .unwrap();
    w.set_pusher_velocity(q, [0.0, 0.02]).unwrap();
    w
}

fn run(seed: u64, seconds: f64) -> (u64, Vec<Pose>) {
    let mut w = scene(seed);
    w.run_for(seconds).unwrap();
    let poses = w.body_ids().map(|id| w.pose(id).unwrap()).collect();
    (w.state_hash(), poses)
}

#[test]
fn sixty_seconds_twice_give_the_same_bits() {
    let (h1, p1) = run(7, 60.0);
    let (h2, p2) = run(7, 60.0);
    println!("hash {h1:016x} / {h2:016x}; box ended at {:?}", p1[0]);
    assert_eq!(h1, h2);
    assert_eq!(p1, p2);
    // The scene did something: the pusher moved the box ~1.8 m and into the cabinet.
    assert!(p1[0].x > 1.0, "{:?}", p1[0]);
}

#[test]
fn a_different_seed_drifts_differently() {
    let (h1, _) = run(7, 2.0);
    let (h2, _) = run(8, 2.0);
    assert_ne!(h1, h2);
}
