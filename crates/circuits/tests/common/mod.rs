//! The experiments' shared scene: a seeded world at the default rates with one box and one
//! TOMMY, and a way to keep what the robot's program returned.
#![allow(dead_code)]

use std::cell::Cell;
use std::future::Future;
use std::rc::Rc;

use mobot_core::{MotionError, Robot};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{BodyId, ObjectSpec, Pose, RobotSpec, Shape, SimBus, World, WorldConfig};

/// A seeded runner (1 kHz physics, 100 Hz control) with a `width × depth` box of `mass` kg at
/// `box_pose` and a TOMMY at `robot_pose`.
pub fn box_and_tommy(
    seed: u64,
    size: [f64; 2],
    mass: f64,
    box_pose: Pose,
    robot_pose: Pose,
) -> (Runner, BodyId, RobotId) {
    box_and_robot(seed, size, mass, box_pose, &RobotSpec::tommy(), robot_pose)
}

/// Spawns `program` on `robot` and returns where its value lands once it ends.
pub fn spawn_keeping<T, F, Fut>(run: &mut Runner, robot: RobotId, program: F) -> Rc<Cell<Option<T>>>
where
    T: Copy + 'static,
    F: FnOnce(Rc<Robot<SimBus>>) -> Fut,
    Fut: Future<Output = Result<T, MotionError<core::convert::Infallible>>> + 'static,
{
    let kept = Rc::new(Cell::new(None));
    let slot = kept.clone();
    let fut = program(run.core(robot).unwrap().clone());
    run.spawn(robot, move |_| async move {
        slot.set(Some(fut.await?));
        Ok::<(), MotionError<core::convert::Infallible>>(())
    })
    .unwrap();
    kept
}

/// As [`box_and_tommy`], with any robot model.
pub fn box_and_robot(
    seed: u64,
    [width, depth]: [f64; 2],
    mass: f64,
    box_pose: Pose,
    spec: &RobotSpec,
    robot_pose: Pose,
) -> (Runner, BodyId, RobotId) {
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut run = Runner::new(world, 100.0).unwrap();
    let boxed = run
        .world_mut()
        .add_object(
            "box",
            &ObjectSpec::new(Shape::Box { width, depth }, mass),
            box_pose,
        )
        .unwrap();
    let name = spec.model.to_lowercase();
    let robot = run.add_robot(&name, spec, robot_pose).unwrap();
    (run, boxed, robot)
}

/// The face x of [`fixed_face`]'s box, metres (its normal +x, into the box).
pub const FIXED_FACE_X: f64 = 0.5;

/// A seeded runner with a 600 × 1500 mm box of 200 kg, its face at x = [`FIXED_FACE_X`] (981 N
/// of floor friction, far beyond any robot's force, so the face stays put), and `spec` at
/// `robot_pose`.
pub fn fixed_face(seed: u64, spec: &RobotSpec, robot_pose: Pose) -> (Runner, BodyId, RobotId) {
    let box_pose = Pose {
        x: FIXED_FACE_X + 0.3,
        y: 0.0,
        theta: 0.0,
    };
    box_and_robot(seed, [0.6, 1.5], 200.0, box_pose, spec, robot_pose)
}

/// A seeded runner (1 kHz physics, 100 Hz control) with only a couch (`Shape::Couch`) of `mass`
/// kg, its centre at the origin, turned `heading` radians.
pub fn couch_scene(seed: u64, mass: f64, heading: f64) -> (Runner, BodyId) {
    object_scene(seed, "couch", &ObjectSpec::new(Shape::Couch, mass), heading)
}

/// A seeded runner (1 kHz physics, 100 Hz control) with only the object `spec` named `name`,
/// its centre at the origin, turned `heading` radians.
pub fn object_scene(seed: u64, name: &str, spec: &ObjectSpec, heading: f64) -> (Runner, BodyId) {
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut run = Runner::new(world, 100.0).unwrap();
    let pose = Pose {
        x: 0.0,
        y: 0.0,
        theta: heading,
    };
    let body = run.world_mut().add_object(name, spec, pose).unwrap();
    (run, body)
}

/// `run(seed)` for every seed of `seeds` on two workers, returned in seed order. A worker takes
/// the next seed when it is free (runs differ in length by minutes), and each run has a thread of
/// its own: it builds its world inside it, and nothing an earlier run left in a thread (e.g.
/// `std`'s per-thread hash keys) reaches it, so a run's figures depend only on its seed.
pub fn over_seeds<T: Send>(
    seeds: std::ops::Range<u64>,
    run: impl Fn(u64) -> T + Sync,
) -> Vec<(u64, T)> {
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicU64, Ordering};
    let next = AtomicU64::new(seeds.start);
    let done = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let seed = next.fetch_add(1, Ordering::Relaxed);
                    if seed >= seeds.end {
                        break;
                    }
                    let r = std::thread::scope(|one| one.spawn(|| run(seed)).join().unwrap());
                    done.lock().unwrap().push((seed, r));
                }
            });
        }
    });
    let mut all = done.into_inner().unwrap();
    all.sort_by_key(|(seed, _)| *seed);
    all
}

/// How many of an experiment's seeds to run (seeds 0 to the count − 1): all `full` of them when
/// `MOBOT_EXPERIMENTS=full` (`scripts/experiments` sets it; `EXPERIMENTS.md` holds those
/// figures), else the first `ci`, the seeded subset `scripts/test` runs under the same
/// assertions (rates, not counts, so that they mean the same on either).
pub fn seeds(full: u64, ci: u64) -> u64 {
    match std::env::var("MOBOT_EXPERIMENTS") {
        Ok(v) if v == "full" => full,
        Ok(v) if !v.is_empty() => panic!("MOBOT_EXPERIMENTS={v:?}: expected \"full\" or unset"),
        _ => ci.min(full),
    }
}

/// Prints one row of `EXPERIMENTS.md`: `scripts/experiments` reruns the experiments and collects
/// these lines (tab-separated, so the texts may hold commas) into its table.
pub fn experiment(name: &str, trials: usize, successes: usize, figure: &str, claim: &str) {
    println!("EXPERIMENT\t{name}\t{trials}\t{successes}\t{figure}\t{claim}");
}

/// The lever arm that matters for turning a box at the origin (heading 0, centre of friction at
/// its centre) with push-track: the clockwise moment arm about that centre of a push at
/// push-track's angle γ to the normal of the face x = −depth/2, toward +y, by a TOMMY whose
/// centre is `y` along the face, touching it. The robot's centre is then at
/// x = −depth/2 − R·cos γ, and the arm of the line through it along (cos γ, sin γ) is
/// −(x·sin γ − y·cos γ), metres (negative: the push turns the box counter-clockwise).
pub fn clockwise_arm(depth: f64, y: f64) -> f64 {
    let gamma = (mobot_circuits::PushTrackParams::default().angle as f64).to_radians();
    let x = -depth / 2.0 - mobot_sim::ROBOT_DIAMETER / 2.0 * gamma.cos();
    -(x * gamma.sin() - y * gamma.cos())
}
