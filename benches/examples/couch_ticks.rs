//! Runs the `sim_step/couch` scene for a fixed number of control ticks (argument, default 2000),
//! so that `valgrind --tool=callgrind` counts the instructions of exactly that work: a figure
//! that does not move with the load of a shared machine (see BENCHMARKS.md).

use std::pin::Pin;

use mobot_benches::scenes::{build_world, couch_scene, push};
use mobot_core::{Robot, Task, Tasks};
use mobot_sim::SimBus;

fn main() {
    let ticks: u64 = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("ticks: a whole number"))
        .unwrap_or(2000);
    let (mut world, buses) = build_world(&couch_scene());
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
    for _ in 0..ticks {
        for t in tasks.iter_mut() {
            t.tick();
        }
        world.step_n(10).expect("no blow-up");
    }
    let p = world.pose(mobot_sim::BodyId(0)).expect("the couch");
    println!(
        "{ticks} ticks; couch at ({:.4}, {:.4}, {:.4})",
        p.x, p.y, p.theta
    );
}
