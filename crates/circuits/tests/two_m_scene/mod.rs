//! The 2Mθ experiment's scene (report section 5.1), shared by tests/two_m_theta.rs and
//! tests/two_m_communicating.rs: two TOMMYs push a 1200 mm × 600 mm, 20 kg box (μ_s = 0.5) 3 m
//! along +x from its long rear face, starting square against it at lateral offsets ±300 mm, the
//! box's centre of friction offset sideways by a seeded amount up to ±20 % of the face width,
//! each robot with a seeded start jitter (±1° of heading, ±20 mm along the face). Also the same
//! scene for any box and pair ([`scene_of`]), and draws from the report's envelope for the 2Mθ
//! family (tests/two_m_theta_family.rs).
#![allow(dead_code)]

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{PushParams, Rng, Shift};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{BodyId, ObjectSpec, Pose, RobotSpec, Shape, World, WorldConfig};

/// Face width (along y) and depth (along x), metres.
pub const FACE: f64 = 1.2;
pub const DEPTH: f64 = 0.6;
pub const TRAVEL: f64 = 3.0;
pub const MAX_HEADING_DEG: f64 = 5.0;
pub const MAX_DRIFT_MM: f64 = 150.0;
/// Simulated time allowed for the 3 m, seconds.
pub const TIME_LIMIT: f64 = 110.0;

/// What one run measured.
#[derive(Clone, Copy, Debug)]
pub struct Run {
    pub seed: u64,
    /// Centre-of-friction offset, mm (+ is the robots' left).
    pub cof: f64,
    /// Box heading change, degrees.
    pub heading: f64,
    /// Lateral drift of the box centre, mm.
    pub drift: f64,
    /// Travel along +x, m.
    pub travel: f64,
    /// Simulated seconds taken.
    pub time: f64,
    /// Steps along the face, both robots.
    pub shifts: u32,
    /// Bits the robots sent each other.
    pub bits: u64,
}

impl Run {
    /// The experiment's success: 3 m, heading within 5°, drift within 150 mm.
    pub fn ok(&self) -> bool {
        self.travel >= TRAVEL
            && self.heading.abs() <= MAX_HEADING_DEG
            && self.drift.abs() <= MAX_DRIFT_MM
    }
}

/// Each robot's push: force-limited at 70 N, so neither moves the box (98 N of floor friction)
/// alone and the pair can.
pub fn push_params() -> PushParams {
    PushParams {
        vel: 80.0,
        accel: 100.0,
        torque: 70.0,
    }
}

/// The seeded scene.
pub struct Scene {
    pub run: Runner,
    pub boxed: BodyId,
    /// The box's pose at the start.
    pub start: Pose,
    /// Centre-of-friction offset along the face, metres.
    pub cof: f64,
    /// The left robot and the right one, with the side each stands on.
    pub robots: [(RobotId, Shift); 2],
    /// Each robot's push (the left one's first).
    pub pushes: [PushParams; 2],
}

/// A box to push and the pair that pushes it: the experiment's, or one drawn from the report's
/// envelope ([`envelope`]).
#[derive(Clone, Debug)]
pub struct Draw {
    /// The pushed face's width (along y) and the box's depth (along x), metres.
    pub face: f64,
    pub depth: f64,
    pub mass: f64,
    /// Floor friction μ_s.
    pub mu: f64,
    /// Centre-of-friction offset in the box's frame (x along the push, y along the face), m.
    pub cof: [f64; 2],
    /// The left robot's model and the right one's.
    pub models: [RobotSpec; 2],
    /// Each robot's force limit, N.
    pub force: f64,
}

impl Draw {
    /// Floor friction, N.
    pub fn friction(&self) -> f64 {
        self.mu * self.mass * mobot_sim::STANDARD_GRAVITY
    }
}

/// Builds seed `seed`'s scene; no program is spawned yet.
pub fn scene(seed: u64) -> Scene {
    let mut pick = Rng::new(seed ^ 0x2_3E7A);
    let cof = pick.uniform(-0.2, 0.2) as f64 * FACE;
    let draw = Draw {
        face: FACE,
        depth: DEPTH,
        mass: 20.0,
        mu: 0.5,
        cof: [0.0, cof],
        models: [RobotSpec::tommy(), RobotSpec::tommy()],
        force: push_params().torque as f64,
    };
    scene_of(seed, &draw, &mut pick)
}

/// The pushers' models in [`envelope`] draws.
pub fn models() -> [RobotSpec; 3] {
    [RobotSpec::tommy(), RobotSpec::lily(), RobotSpec::camel()]
}

/// A box and a pair drawn from the report's envelope by `pick`: faces 0.9-1.83 m (from room for
/// two robots and their steps to six robot diameters), 0.4-1.2 m deep, 10-30 kg (twice TOMMY),
/// μ_s 0.3-0.5, the centre of friction up to 20 % of the face and of the depth off the middle;
/// each pusher a TOMMY, a LILY or a CAMEL, each limited to 60-90 % of the floor friction, so
/// that neither moves the box alone and the pair does.
pub fn envelope(pick: &mut Rng) -> Draw {
    let mut u = |a: f64, b: f64| pick.uniform(a as f32, b as f32) as f64;
    let (face, depth, mass, mu) = (u(0.9, 1.83), u(0.4, 1.2), u(10.0, 30.0), u(0.3, 0.5));
    let cof = [u(-0.2, 0.2) * depth, u(-0.2, 0.2) * face];
    let ratio = u(0.6, 0.9);
    let [a, b] = [u(0.0, 3.0), u(0.0, 3.0)].map(|k| models()[(k as usize).min(2)].clone());
    let mut d = Draw {
        face,
        depth,
        mass,
        mu,
        cof,
        models: [a, b],
        force: 0.0,
    };
    d.force = ratio * d.friction();
    d
}

/// Builds the scene of `draw`: its rear face at x = 0, the robots square against it at a
/// quarter of the face either side of its middle, each with a start jitter from `pick` (±20 mm
/// along the face, ±1° of heading). Seeded by `seed` (the world's noise).
pub fn scene_of(seed: u64, draw: &Draw, pick: &mut Rng) -> Scene {
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut run = Runner::new(world, 100.0).unwrap();
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: draw.depth,
            depth: draw.face,
        },
        draw.mass,
    );
    spec.floor_friction = draw.mu;
    spec.cof_offset = draw.cof;
    let start = Pose {
        x: draw.depth / 2.0,
        y: 0.0,
        theta: 0.0,
    };
    let boxed = run.world_mut().add_object("box", &spec, start).unwrap();
    let mut add = |name: &str, y: f64, model: &RobotSpec| {
        let dy = pick.uniform(-0.02, 0.02) as f64;
        let dth = pick.uniform(-1.0, 1.0) as f64;
        let pose = Pose {
            // 0.5 mm from the face: both front switches closed.
            x: -model.chassis.front() - 0.0005,
            y: y + dy,
            theta: dth.to_radians(),
        };
        run.add_robot(name, model, pose).unwrap()
    };
    let left = add("left", draw.face / 4.0, &draw.models[0]);
    let right = add("right", -draw.face / 4.0, &draw.models[1]);
    let pushes = [0, 1].map(|i| PushParams {
        torque: (draw.force / draw.models[i].newtons_per_unit) as f32,
        ..push_params()
    });
    Scene {
        run,
        boxed,
        start,
        cof: draw.cof[1],
        robots: [(left, Shift::Left), (right, Shift::Right)],
        pushes,
    }
}

/// Runs the scene's programs until the box has gone 3 m, has turned so far that the pushers
/// have lost the face, or the time is up; `shifts` and `bits` are the programs' counters.
pub fn push_straight(seed: u64, mut s: Scene, shifts: &Rc<Cell<u32>>, bits: &Rc<Cell<u64>>) -> Run {
    let (mut heading, mut drift, mut travel) = (0.0, 0.0, 0.0);
    while s.run.world().time() < TIME_LIMIT {
        s.run.run_for(0.25).unwrap();
        let pose = s.run.world().pose(s.boxed).unwrap();
        heading = s.run.world().turned(s.boxed).unwrap().to_degrees();
        drift = (pose.y - s.start.y) * 1000.0;
        travel = pose.x - s.start.x;
        if travel >= TRAVEL || heading.abs() > 60.0 {
            break;
        }
    }
    Run {
        seed,
        cof: s.cof * 1000.0,
        heading,
        drift,
        travel,
        time: s.run.world().time(),
        shifts: shifts.get(),
        bits: bits.get(),
    }
}

/// Every seed under every policy (`common::over_seeds`: two workers, each run in a thread of its
/// own, so a run's figures depend only on its seed and policy). Returns each policy's runs in
/// seed order.
pub fn all_runs<P: Copy + PartialEq + Send + Sync + 'static>(
    policies: &[P],
    seeds: u64,
    run: fn(u64, P) -> Run,
) -> Vec<Vec<Run>> {
    let jobs: Vec<(u64, P)> = policies
        .iter()
        .flat_map(|&p| (0..seeds).map(move |k| (k, p)))
        .collect();
    let done: Vec<(P, Run)> = crate::common::over_seeds(0..jobs.len() as u64, |i| {
        let (seed, policy) = jobs[i as usize];
        (policy, run(seed, policy))
    })
    .into_iter()
    .map(|(_, r)| r)
    .collect();
    policies
        .iter()
        .map(|&p| {
            done.iter()
                .filter(|(q, _)| *q == p)
                .map(|(_, r)| *r)
                .collect()
        })
        .collect()
}

/// Prints one line per run.
pub fn print_runs(name: &str, runs: &[Run]) {
    for r in runs {
        println!(
            "{name} seed {:2}: cof {:+6.0} mm -> heading {:+7.2}°, drift {:+7.1} mm, travel {:.2} m \
             in {:5.1} s, {} shifts, {} bits{}",
            r.seed,
            r.cof,
            r.heading,
            r.drift,
            r.travel,
            r.time,
            r.shifts,
            r.bits,
            if r.ok() { "" } else { "  FAIL" }
        );
    }
}
