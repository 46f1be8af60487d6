//! The 2Mθ experiment's scene (report section 5.1), shared by tests/two_m_theta.rs and
//! tests/two_m_communicating.rs: two TOMMYs push a 1200 mm × 600 mm, 20 kg box (μ_s = 0.5) 3 m
//! along +x from its long rear face, starting square against it at lateral offsets ±300 mm, the
//! box's centre of friction offset sideways by a seeded amount up to ±20 % of the face width,
//! each robot with a seeded start jitter (±1° of heading, ±20 mm along the face).
#![allow(dead_code)]

use std::cell::Cell;
use std::rc::Rc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use mobot_circuits::{PushParams, Rng, Shift};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{BodyId, ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, World, WorldConfig};

const R: f64 = ROBOT_DIAMETER / 2.0;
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
    /// Centre-of-friction offset, metres.
    pub cof: f64,
    /// The left robot and the right one, with the side each stands on.
    pub robots: [(RobotId, Shift); 2],
}

/// Builds seed `seed`'s scene; no program is spawned yet.
pub fn scene(seed: u64) -> Scene {
    let mut pick = Rng::new(seed ^ 0x2_3E7A);
    let cof = pick.uniform(-0.2, 0.2) as f64 * FACE;
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut run = Runner::new(world, 100.0).unwrap();
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: DEPTH,
            depth: FACE,
        },
        20.0,
    );
    spec.floor_friction = 0.5;
    spec.cof_offset = [0.0, cof];
    // The rear face at x = 0.
    let start = Pose {
        x: DEPTH / 2.0,
        y: 0.0,
        theta: 0.0,
    };
    let boxed = run.world_mut().add_object("box", &spec, start).unwrap();
    let mut add = |name: &str, y: f64| {
        let dy = pick.uniform(-0.02, 0.02) as f64;
        let dth = pick.uniform(-1.0, 1.0) as f64;
        let pose = Pose {
            // Rim 0.5 mm from the face: both front switches closed.
            x: -R - 0.0005,
            y: y + dy,
            theta: dth.to_radians(),
        };
        run.add_robot(name, &RobotSpec::tommy(), pose).unwrap()
    };
    let left = add("left", 0.3);
    let right = add("right", -0.3);
    Scene {
        run,
        boxed,
        start,
        cof,
        robots: [(left, Shift::Left), (right, Shift::Right)],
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

/// Every seed under every policy, on two workers (the machine has two cores). Each run gets a
/// thread of its own: the world is built inside it, and nothing a previous run left in a thread
/// (e.g. `std`'s per-thread hash seeds) can reach it, so a run's figures depend only on its seed
/// and policy. Returns each policy's runs in seed order.
pub fn all_runs<P: Copy + PartialEq + Send + Sync + 'static>(
    policies: &[P],
    seeds: u64,
    run: fn(u64, P) -> Run,
) -> Vec<Vec<Run>> {
    let jobs: Vec<(u64, P)> = policies
        .iter()
        .flat_map(|&p| (0..seeds).map(move |k| (k, p)))
        .collect();
    let next = AtomicUsize::new(0);
    let done = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&(seed, policy)) = jobs.get(i) else {
                        break;
                    };
                    let r = std::thread::spawn(move || run(seed, policy))
                        .join()
                        .unwrap();
                    done.lock().unwrap().push((policy, r));
                }
            });
        }
    });
    let mut done = done.into_inner().unwrap();
    done.sort_by_key(|(_, r)| r.seed);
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
