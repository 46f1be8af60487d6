//! Footnote 2's alternative to 2Mθ against 2Mθ itself, on 2Mθ's experiment
//! (tests/two_m_theta.rs, the same scene and success criterion, seeds 0-19): two TOMMYs push a
//! 1200 mm × 600 mm, 20 kg box 3 m along +x, centre of friction offset by up to ±240 mm, each
//! robot force-limited at 70 N. The communicating pair exchanges, over an in-memory link, how
//! far each point of contact has advanced along its held line of pushing, and steps toward the
//! lagging robot when the difference changes; 2Mθ reads the change of θ on its own bumpers and
//! sends nothing.
//!
//! Measured (2026-12-12, seeds 0-19, deterministic): 2Mθ 17/20 succeed, the communicating pair
//! 19/20. The pair's steps always come two by two (one robot decides, the other follows the
//! step it hears of), 2 or 4 per run beyond the pair's window; its one failure ends square
//! within 5.6° of the 5° bound (seed 13). 2Mθ's failures: one run turns away (60°, |cof| =
//! 227 mm, where the communicating pair steps twice and succeeds), one ends at 6.3°, one stalls
//! after 10 steps. The pair sends 4-byte readings at 20 Hz each: ~49 kbit per 3 m run,
//! ~1.2 kbit/s; 2Mθ sends nothing.
//!
//! What is asserted is what is robust: the communicating pair succeeds in at least 70 % of the
//! runs and sends bits in every run, and 2Mθ sends none (it has no link). Both rates and the
//! bits are printed.

mod common;

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::rc::Rc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use mobot_circuits::{
    Link, MESSAGE_BITS, Message, PushParams, Rng, Shift, TwoMCommunicatingParams, TwoMThetaParams,
    two_m_communicating, two_m_theta,
};
use mobot_sim::runner::Runner;
use mobot_sim::{ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, World, WorldConfig};

const R: f64 = ROBOT_DIAMETER / 2.0;
const SEEDS: u64 = 20;
const FACE: f64 = 1.2;
const DEPTH: f64 = 0.6;
const TRAVEL: f64 = 3.0;
const MAX_HEADING_DEG: f64 = 5.0;
const MAX_DRIFT_MM: f64 = 150.0;
const TIME_LIMIT: f64 = 110.0;

/// Messages on their way one way.
type Queue = Rc<RefCell<VecDeque<Message>>>;

/// One end of an in-memory link: a queue each way, shared by the two robots' tasks.
struct MemoryLink {
    outbox: Queue,
    inbox: Queue,
    bits: Rc<Cell<u64>>,
}

impl Link for MemoryLink {
    fn send(&mut self, message: &Message) -> bool {
        let mut q = self.outbox.borrow_mut();
        if q.len() >= 64 {
            return false;
        }
        q.push_back(*message);
        self.bits.set(self.bits.get() + MESSAGE_BITS);
        true
    }
    fn receive(&mut self) -> Option<Message> {
        self.inbox.borrow_mut().pop_front()
    }
    fn bits_sent(&self) -> u64 {
        self.bits.get()
    }
}

fn link_pair(bits: &Rc<Cell<u64>>) -> (MemoryLink, MemoryLink) {
    let (a, b): (Queue, Queue) = (Rc::default(), Rc::default());
    (
        MemoryLink {
            outbox: a.clone(),
            inbox: b.clone(),
            bits: bits.clone(),
        },
        MemoryLink {
            outbox: b,
            inbox: a,
            bits: bits.clone(),
        },
    )
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Policy {
    TwoMTheta,
    Communicating,
}

#[derive(Clone, Copy, Debug)]
struct Run {
    seed: u64,
    cof: f64,
    heading: f64,
    drift: f64,
    travel: f64,
    time: f64,
    shifts: u32,
    bits: u64,
}

impl Run {
    fn ok(&self) -> bool {
        self.travel >= TRAVEL
            && self.heading.abs() <= MAX_HEADING_DEG
            && self.drift.abs() <= MAX_DRIFT_MM
    }
}

fn push_params() -> PushParams {
    PushParams {
        vel: 80.0,
        accel: 100.0,
        torque: 70.0,
    }
}

/// tests/two_m_theta.rs's `run`, with the communicating policy added.
fn run(seed: u64, policy: Policy) -> Run {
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
    let start = Pose {
        x: DEPTH / 2.0,
        y: 0.0,
        theta: 0.0,
    };
    let boxed = run.world_mut().add_object("box", &spec, start).unwrap();
    let shifts = Rc::new(Cell::new(0u32));
    let bits = Rc::new(Cell::new(0u64));
    let (a, b) = link_pair(&bits);
    let mut ends = [Some(a), Some(b)];
    for (k, (name, y, place)) in [("left", 0.3, Shift::Left), ("right", -0.3, Shift::Right)]
        .into_iter()
        .enumerate()
    {
        let dy = pick.uniform(-0.02, 0.02) as f64;
        let dth = pick.uniform(-1.0, 1.0) as f64;
        let id = run
            .add_robot(
                name,
                &RobotSpec::tommy(),
                Pose {
                    x: -R - 0.0005,
                    y: y + dy,
                    theta: dth.to_radians(),
                },
            )
            .unwrap();
        let count = shifts.clone();
        let base = TwoMThetaParams {
            push: push_params(),
            ..TwoMThetaParams::default()
        };
        match policy {
            Policy::TwoMTheta => run
                .spawn(id, move |r| async move {
                    two_m_theta(&r, &base, |_| count.set(count.get() + 1)).await
                })
                .unwrap(),
            Policy::Communicating => {
                let mut link = ends[k].take().unwrap();
                run.spawn(id, move |r| async move {
                    let p = TwoMCommunicatingParams {
                        base,
                        ..TwoMCommunicatingParams::default()
                    };
                    two_m_communicating(&r, &mut link, place, &p, |_| count.set(count.get() + 1))
                        .await
                })
                .unwrap()
            }
        }
    }
    let (mut heading, mut drift, mut travel) = (0.0, 0.0, 0.0);
    while run.world().time() < TIME_LIMIT {
        run.run_for(0.25).unwrap();
        let pose = run.world().pose(boxed).unwrap();
        heading = run.world().turned(boxed).unwrap().to_degrees();
        drift = (pose.y - start.y) * 1000.0;
        travel = pose.x - start.x;
        if travel >= TRAVEL || heading.abs() > 60.0 {
            break;
        }
    }
    Run {
        seed,
        cof: cof * 1000.0,
        heading,
        drift,
        travel,
        time: run.world().time(),
        shifts: shifts.get(),
        bits: bits.get(),
    }
}

/// Every seed under both policies on two workers, each run on a thread of its own (as
/// tests/two_m_theta.rs does, so a run depends only on its seed and policy).
fn all_runs() -> (Vec<Run>, Vec<Run>) {
    let jobs: Vec<(u64, Policy)> = [Policy::TwoMTheta, Policy::Communicating]
        .into_iter()
        .flat_map(|p| (0..SEEDS).map(move |k| (k, p)))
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
    let pick = |p: Policy| {
        done.iter()
            .filter(|(q, _)| *q == p)
            .map(|(_, r)| *r)
            .collect()
    };
    (pick(Policy::TwoMTheta), pick(Policy::Communicating))
}

fn summarise(name: &str, runs: &[Run]) -> usize {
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
    let ok = runs.iter().filter(|r| r.ok()).count();
    let bits: u64 = runs.iter().map(|r| r.bits).sum();
    let secs: f64 = runs.iter().map(|r| r.time).sum();
    println!(
        "{name}: {ok}/{} succeed; {bits} bits sent in all ({:.0} bit/s of simulated time)",
        runs.len(),
        bits as f64 / secs
    );
    ok
}

#[test]
fn exchanging_contact_advances_pushes_straight_and_costs_bits() {
    let (silent, talking) = all_runs();
    let a = summarise("2Mθ", &silent);
    let b = summarise("2M-communicating", &talking);
    let n = talking.len();
    let bits: u64 = talking.iter().map(|r| r.bits).sum();
    common::experiment(
        "2M communicating (footnote 2) on 2Mθ's scenes",
        n,
        b,
        &format!("2Mθ's bounds; {} bits a run on average (2Mθ on the same seeds: {a}/{n}, 0 bits)", bits / n as u64),
        "footnote 2: the robots could exchange sensed torques instead of using task dynamics",
    );
    assert!(
        b * 10 >= 7 * n,
        "communicating: {b}/{n} succeeded (2Mθ: {a}/{n})"
    );
    assert!(
        talking.iter().all(|r| r.bits > 0),
        "every communicating run sends bits"
    );
    assert!(silent.iter().all(|r| r.bits == 0), "2Mθ has no link");
}
