//! The measuring harness every circuit's scene shares: [`Scene`] (a seeded world, its measured
//! robots, a time limit), its [`Probe`]s (one per measured robot), and the per-tick sampling
//! that turns their counts into a [`Resources`] row; plus the placements the scenes share.

use std::cell::Cell;
use std::convert::Infallible;
use std::future::Future;
use std::rc::Rc;

use mobot_circuits::graph::{CapabilitySet, VertexKind};
use mobot_core::{MotionError, Robot};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, World, WorldConfig};

use super::{Counted, CountingBus, LinkCounter, PerTick, Resources};

type Done = Result<(), MotionError<Infallible>>;

/// One measured robot: its core, its link end's counter, its future's size.
struct Probe {
    id: RobotId,
    robot: Rc<Counted>,
    link: Option<Rc<LinkCounter>>,
    state: Rc<Cell<usize>>,
    last_calls: u64,
    last_status: u64,
}

impl Probe {
    fn totals(&self) -> (u64, u64) {
        let link = self.link.as_ref().map_or(0, |l| l.calls());
        self.robot
            .with_bus(|b| (b.inner().total_calls() + link, b.inner().status_reads()))
    }

    fn used(&self) -> CapabilitySet {
        let link = self
            .link
            .as_ref()
            .map_or(CapabilitySet::EMPTY, |l| l.used());
        self.robot.with_bus(|b| b.inner().used()).union(link)
    }

    fn counting(&self) -> bool {
        self.robot.with_bus(|b| b.inner().counting())
    }
}

/// Records the size of a circuit's future, then hands it on to be awaited.
pub(super) fn sized<F: Future>(future: F, into: &Cell<usize>) -> F {
    into.set(std::mem::size_of_val(&future));
    future
}

/// A scene being measured: the runner, its measured robots, and how long it may run.
pub(super) struct Scene {
    pub(super) run: Runner,
    probes: Vec<Probe>,
    limit: f64,
}

impl Scene {
    pub(super) fn new(seed: u64, limit: f64) -> Scene {
        let world = World::new(WorldConfig {
            seed,
            ..WorldConfig::default()
        })
        .expect("the default world config is valid");
        Scene {
            run: Runner::new(world, CONTROL_HZ).expect("100 Hz divides the physics rate"),
            probes: Vec::new(),
            limit,
        }
    }

    pub(super) fn add_box(&mut self, size: [f64; 2], mass: f64, pose: Pose) {
        let spec = ObjectSpec::new(
            Shape::Box {
                width: size[0],
                depth: size[1],
            },
            mass,
        );
        self.add_object(&spec, pose);
    }

    pub(super) fn add_object(&mut self, spec: &ObjectSpec, pose: Pose) {
        self.run
            .world_mut()
            .add_object("object", spec, pose)
            .expect("the scene's object fits");
    }

    pub(super) fn add_robot(&mut self, pose: Pose) -> RobotId {
        let n = self.run.robots().count();
        self.run
            .add_robot(&format!("tommy{n}"), &RobotSpec::tommy(), pose)
            .expect("the scene's robot fits")
    }

    /// Runs `program` on `id` over a counting bus, measured; `link` is its link end's counter.
    pub(super) fn spawn<F, Fut>(&mut self, id: RobotId, link: Option<Rc<LinkCounter>>, program: F)
    where
        F: FnOnce(Rc<Counted>, Rc<Cell<usize>>) -> Fut,
        Fut: Future<Output = Done> + 'static,
    {
        let bus = self
            .run
            .core(id)
            .expect("the robot exists")
            .with_bus(|c| c.inner().clone());
        let robot = Rc::new(Robot::new(CountingBus::new(bus)));
        let state = Rc::new(Cell::new(0));
        let fut = program(robot.clone(), state.clone());
        self.run.spawn(id, move |_| fut).expect("the robot exists");
        self.probes.push(Probe {
            id,
            robot,
            link,
            state,
            last_calls: 0,
            last_status: 0,
        });
    }

    /// Ticks until every task ended or the time limit, sampling each counting robot's calls per
    /// tick.
    pub(super) fn measure(mut self, circuit: &'static str) -> Resources {
        let (mut calls, mut preds, mut ticks) = (Samples::default(), Samples::default(), 0u64);
        let mut counted_seconds = 0.0;
        // Until every measured robot's program ended (the others may go on for ever), or the
        // time limit.
        while self.run.world().time() < self.limit
            && !self.probes.iter().all(|p| ended(&self.run, p.id))
        {
            // A robot counts this tick if it counted at its start or end and is still running.
            let run = &self.run;
            let counting: Vec<bool> = self
                .probes
                .iter()
                .map(|p| p.counting() && !ended(run, p.id))
                .collect();
            self.run.tick().expect("the simulation steps");
            let mut any = false;
            for (p, was) in self.probes.iter_mut().zip(counting) {
                let (c, s) = p.totals();
                if was || (p.counting() && !ended(&self.run, p.id)) {
                    calls.add(c - p.last_calls);
                    preds.add(s - p.last_status);
                    ticks += 1;
                    any = true;
                }
                (p.last_calls, p.last_status) = (c, s);
            }
            if any {
                counted_seconds += 1.0 / CONTROL_HZ;
            }
        }
        let used = self
            .probes
            .iter()
            .fold(CapabilitySet::EMPTY, |s, p| s.union(p.used()));
        let bits: u64 = self
            .probes
            .iter()
            .filter_map(|p| p.link.as_ref())
            .map(|l| l.bits())
            .sum();
        Resources {
            circuit,
            sensors: used.of_kind(VertexKind::Sensor),
            actuators: used.of_kind(VertexKind::Actuator),
            bits,
            bits_per_second: if counted_seconds > 0.0 {
                bits as f64 / counted_seconds
            } else {
                0.0
            },
            state_bytes: self.probes.iter().map(|p| p.state.get()).max().unwrap_or(0),
            calls: calls.per_tick(),
            predicates: preds.per_tick(),
            ticks,
            robots: self.probes.len(),
            seconds: self.run.world().time(),
        }
    }
}

/// The scenes' control rate, Hz.
const CONTROL_HZ: f64 = 100.0;

/// Whether the measured task of `id` (its last) has ended.
fn ended(run: &Runner, id: RobotId) -> bool {
    run.exits(id)
        .ok()
        .and_then(|e| e.last().copied())
        .is_some_and(|e| e.is_some())
}

#[derive(Default)]
struct Samples {
    sum: u64,
    n: u64,
    max: u64,
}

impl Samples {
    fn add(&mut self, x: u64) {
        self.sum += x;
        self.n += 1;
        self.max = self.max.max(x);
    }

    fn per_tick(&self) -> PerTick {
        PerTick {
            mean: if self.n == 0 {
                0.0
            } else {
                self.sum as f64 / self.n as f64
            },
            max: self.max,
        }
    }
}

pub(super) const R: f64 = ROBOT_DIAMETER / 2.0;

/// Square against the rear face (at x = −depth/2) of a box at the origin, `y` along it.
pub(super) fn behind(depth: f64, y: f64) -> Pose {
    Pose {
        x: -depth / 2.0 - R - 0.0005,
        y,
        theta: 0.0,
    }
}

pub(super) fn pause(r: &Counted) {
    r.with_bus(|c| c.inner_mut().set_counting(false));
}

pub(super) fn resume(r: &Counted) {
    r.with_bus(|c| c.inner_mut().set_counting(true));
}
