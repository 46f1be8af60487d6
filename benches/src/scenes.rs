//! The benchmarked scenes, shared by the `sim_step` bench and the `couch_ticks` example (which
//! runs a fixed number of ticks for instruction counting under callgrind).

use mobot_core::Robot;
use mobot_sim::{
    COUCH_SIZE, ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, SimBus, World, WorldConfig,
};

/// What every benchmarked robot runs: push forward at 100 mm/s, trapping impediments.
pub async fn push(r: &Robot<SimBus>) {
    loop {
        let _ = r.tolerate_impediments(r.translate().vel(100.0)).await;
    }
}

/// A scene: where the objects and robots start (metres, radians).
pub struct Scene {
    /// Objects: shape, mass (kg), pose.
    pub boxes: Vec<(Shape, f64, Pose)>,
    /// Robots (TOMMYs): poses.
    pub robots: Vec<Pose>,
}

/// Two TOMMYs pushing a couch at opposite ends of its long faces.
pub fn couch_scene() -> Scene {
    let [len, depth] = COUCH_SIZE;
    let r = ROBOT_DIAMETER / 2.0 + 0.005;
    Scene {
        boxes: vec![(
            Shape::Couch,
            30.0,
            Pose {
                x: 0.0,
                y: 0.0,
                theta: 0.0,
            },
        )],
        robots: vec![
            Pose {
                x: -len / 3.0,
                y: -depth / 2.0 - r,
                theta: std::f64::consts::FRAC_PI_2,
            },
            Pose {
                x: len / 3.0,
                y: depth / 2.0 + r,
                theta: -std::f64::consts::FRAC_PI_2,
            },
        ],
    }
}

/// N robots in pairs, each pair pushing a 600 × 400 mm box from one side, pairs 3 m apart.
pub fn scaling_scene(n: usize) -> Scene {
    let mut s = Scene {
        boxes: Vec::new(),
        robots: Vec::new(),
    };
    let cols = ((n / 2) as f64).sqrt().ceil() as usize;
    for k in 0..n / 2 {
        let (cx, cy) = ((k % cols) as f64 * 3.0, (k / cols) as f64 * 3.0);
        s.boxes.push((
            Shape::Box {
                width: 0.6,
                depth: 0.4,
            },
            10.0,
            Pose {
                x: cx,
                y: cy,
                theta: 0.0,
            },
        ));
        let y = cy - 0.2 - ROBOT_DIAMETER / 2.0 - 0.005;
        s.robots.push(Pose {
            x: cx - 0.16,
            y,
            theta: std::f64::consts::FRAC_PI_2,
        });
        s.robots.push(Pose {
            x: cx + 0.16,
            y,
            theta: std::f64::consts::FRAC_PI_2,
        });
    }
    s
}

/// The scene as a world, and the robots' buses.
pub fn build_world(scene: &Scene) -> (World, Vec<SimBus>) {
    let mut w = World::new(WorldConfig::default()).expect("world");
    for (i, (shape, mass, pose)) in scene.boxes.iter().enumerate() {
        w.add_object(
            &format!("box{i}"),
            &ObjectSpec::new(shape.clone(), *mass),
            *pose,
        )
        .expect("object");
    }
    let buses = scene
        .robots
        .iter()
        .enumerate()
        .map(|(i, p)| {
            w.add_robot(&format!("robot{i}"), &RobotSpec::tommy(), *p)
                .expect("robot")
                .1
        })
        .collect();
    (w, buses)
}
