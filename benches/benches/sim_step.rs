//! `sim_step`: the simulated world in lockstep with the robots' cores (see BENCHMARKS.md).
//!
//! - `couch`: one control tick (10 physics steps at 1 kHz) of two TOMMYs pushing a couch, each
//!   robot's core ticked once per control tick.
//! - `scaling/N`: N robots among N/2 boxes, one physics step plus a core tick every 10th step,
//!   for N = 8, 32, 128, 512.
//! - every scene again as `bare_rapier`: a bare rapier world of the same bodies with the same
//!   solver settings, the robots driven by setting their velocity: what our floor friction,
//!   sensors, servos and cores cost on top of rapier. `bare_rapier` is rapier in f64, as our
//!   world runs; `bare_rapier_f32` the same in f32, which shows what the f64 physics costs
//!   (built with `--features f32-baseline`).

use std::pin::Pin;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput};
use mobot_benches::scenes::{Scene, build_world, couch_scene, push, scaling_scene};
use mobot_core::{Robot, Task, Tasks};
use mobot_sim::{COUCH_SIZE, ROBOT_DIAMETER, SimBus, WorldConfig};

const STEPS_PER_TICK: u64 = 10;

/// Our world: physics plus every robot's core, in lockstep.
fn bench_ours(c: &mut Criterion, group: &str, id: BenchmarkId, scene: &Scene, steps: u64) {
    let (mut world, buses) = build_world(scene);
    let robots: Vec<Robot<SimBus>> = buses.into_iter().map(Robot::new).collect();
    let mut programs: Vec<Pin<Box<dyn Task + '_>>> = robots
        .iter()
        .map(|r| Box::pin(push(r)) as Pin<Box<dyn Task>>)
        .collect();
    let mut tasks: Vec<Tasks<'_, 1>> = Vec::new();
    for p in programs.iter_mut() {
        let mut t = Tasks::new();
        t.spawn(p.as_mut()).expect("capacity 1");
        tasks.push(t);
    }
    let mut tick = || {
        for t in tasks.iter_mut() {
            t.tick();
        }
        world.step_n(STEPS_PER_TICK).expect("no blow-up");
    };
    for _ in 0..50 {
        tick(); // settle into contact
    }
    let mut g = c.benchmark_group(group);
    g.throughput(Throughput::Elements(scene.robots.len() as u64 * steps));
    g.bench_function(id, |b| b.iter(&mut tick));
    g.finish();
}

/// rapier alone: the same bodies, the same solver settings, robots given their velocity; one
/// function per precision (`$rapier` is `rapier2d_f64`, what our world runs on, or `rapier2d`).
macro_rules! bench_bare {
    ($name:ident, $rapier:ident) => {
        fn $name(c: &mut Criterion, group: &str, id: BenchmarkId, scene: &Scene, steps: u64) {
            use $rapier::math::Real;
            use $rapier::prelude::*;
            let cfg = WorldConfig::default();
            let mut w = PhysicsWorld::new();
            w.gravity = Vector::ZERO;
            let p = &mut w.integration_parameters;
            p.dt = (1.0 / cfg.physics_hz) as Real;
            p.num_solver_iterations = cfg.solver_iterations;
            p.num_internal_pgs_iterations = cfg.pgs_iterations;
            p.contact_recycling = false;
            for (shape, mass, pose) in &scene.boxes {
                let (hw, hd) = match shape {
                    mobot_sim::Shape::Box { width, depth } => (width / 2.0, depth / 2.0),
                    _ => (COUCH_SIZE[0] / 2.0, COUCH_SIZE[1] / 2.0),
                };
                let h = w.bodies.insert(
                    RigidBodyBuilder::dynamic()
                        .translation(Vector::new(pose.x as Real, pose.y as Real))
                        .build(),
                );
                let col = ColliderBuilder::cuboid(hw as Real, hd as Real)
                    .mass(*mass as Real)
                    .build();
                w.colliders.insert_with_parent(col, h, &mut w.bodies);
            }
            let mut robots = Vec::new();
            for pose in &scene.robots {
                let h = w.bodies.insert(
                    RigidBodyBuilder::dynamic()
                        .translation(Vector::new(pose.x as Real, pose.y as Real))
                        .build(),
                );
                let col = ColliderBuilder::ball((ROBOT_DIAMETER / 2.0) as Real)
                    .mass(15.0)
                    .build();
                w.colliders.insert_with_parent(col, h, &mut w.bodies);
                robots.push((
                    h,
                    Vector::new(
                        (0.1 * pose.theta.cos()) as Real,
                        (0.1 * pose.theta.sin()) as Real,
                    ),
                ));
            }
            let mut g = c.benchmark_group(group);
            g.throughput(Throughput::Elements(scene.robots.len() as u64 * steps));
            g.bench_function(id, |b| {
                b.iter(|| {
                    for _ in 0..steps {
                        for (h, v) in &robots {
                            w.bodies[*h].set_linvel(*v, true);
                        }
                        w.step();
                    }
                })
            });
            g.finish();
        }
    };
}
bench_bare!(bench_bare, rapier2d_f64);
#[cfg(feature = "f32-baseline")]
bench_bare!(bench_bare_f32, rapier2d);

fn main() {
    let mut c = Criterion::default()
        .configure_from_args()
        .measurement_time(Duration::from_secs(4))
        .warm_up_time(Duration::from_secs(1));
    let couch = couch_scene();
    bench_ours(
        &mut c,
        "sim_step/couch",
        BenchmarkId::new("ours", "control_tick"),
        &couch,
        STEPS_PER_TICK,
    );
    bench_bare(
        &mut c,
        "sim_step/couch",
        BenchmarkId::new("bare_rapier", "control_tick"),
        &couch,
        STEPS_PER_TICK,
    );
    #[cfg(feature = "f32-baseline")]
    bench_bare_f32(
        &mut c,
        "sim_step/couch",
        BenchmarkId::new("bare_rapier_f32", "control_tick"),
        &couch,
        STEPS_PER_TICK,
    );
    let mut c = c.sample_size(20);
    for n in [8, 32, 128, 512] {
        let scene = scaling_scene(n);
        bench_ours(
            &mut c,
            "sim_step/scaling",
            BenchmarkId::new("ours", n),
            &scene,
            STEPS_PER_TICK,
        );
        bench_bare(
            &mut c,
            "sim_step/scaling",
            BenchmarkId::new("bare_rapier", n),
            &scene,
            STEPS_PER_TICK,
        );
        #[cfg(feature = "f32-baseline")]
        bench_bare_f32(
            &mut c,
            "sim_step/scaling",
            BenchmarkId::new("bare_rapier_f32", n),
            &scene,
            STEPS_PER_TICK,
        );
    }
    c.final_summary();
}
