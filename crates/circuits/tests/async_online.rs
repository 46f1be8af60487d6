//! ASYNC-ONLINE experiments (section 5.2, Figures 6b and 7; section 7: "when the same code is
//! distributed over multiple robots, the output of the system is the same (e.g., the object
//! rotates), but perhaps at a faster rate").
//!
//! The scene: a couch (mobot_sim's `Shape::Couch`, 1830 × 760 mm, six robot diameters long) of a
//! seeded mass in 20-30 kg (up to twice TOMMY's 15 kg), μ_s = 0.5, μ_c = 0.3, at a seeded heading;
//! TOMMYs at seeded random starting contacts on its faces (anywhere a robot radius from a corner
//! and two diameters from each other), facing the face within ±5°. Every robot runs the same
//! `async_online` program with default parameters and its own seed; nothing else. The defaults
//! track the face during the push (`retrack` 20°, see the protocol's docs); by hand,
//! `ASYNC_RETRACK=0` gives the report's push-track, its heading held for the whole push.
//!
//! - **Three revolutions** (`two_robots_turn_the_couch_three_revolutions_one_way`, seeds 0-19):
//!   two robots. Asserted: at least 95 % turn the couch 1080° clockwise within 1200 s, and every
//!   run ends more than a revolution clockwise without ever turning back by half a revolution.
//! - **Robot count** (`three_and_four_robots_running_the_same_program_turn_it_the_same_way`,
//!   seeds 0-9, 300 s, 1-4 robots). Asserted: the same output, every run clockwise and at least
//!   90 % by 90° or more. Printed, not claimed: the rate against
//!   the count, the [`Traffic`] that explains it, and the workspace (the couch centre's largest
//!   distance from its start, the box it swept).
//! - **One robot halted** (`when_one_robot_stops_the_other_carries_on_turning`, seeds 0-19):
//!   robot 0's program ends at 60 s. Asserted: in at least 95 % the other turns the couch on by
//!   90° or more between 100 s and 400 s (a run ends when it has). This leans on the sonar search
//!   ([`seek`](mobot_circuits::seek), tests/seek.rs) turning to the nearest *extended* surface,
//!   passing over a robot standing still.
//! - **Traffic accounting** (`traffic_by_robot_count`, one seed, 60 s, 1-4 robots): every tick
//!   and every degree is booked once. Given more seeds it is the diagnosis of where the robots'
//!   time goes (`ASYNC_SEEDS=0..10 ASYNC_LIMIT=300 cargo test -p mobot-circuits --test
//!   async_online traffic -- --nocapture`; `ASYNC_ROBOTS`, `ASYNC_HALT=60`, `ASYNC_TRACE=1`,
//!   `ASYNC_WHERE=100`, see the test's docs).
//!
//! Rerun: `MOBOT_EXPERIMENTS=full cargo test -p mobot-circuits --test async_online --
//! --nocapture`; without it, `scripts/test` runs the first two on a seeded subset (seeds 0-5
//! and 0-3), the halt on every seed (its one failure in 20 is among the first).
//! Why more robots are not faster here, and the changes tried against it, are in
//! `docs/notes/circuits-history.md`.
//! The figures are in `EXPERIMENTS.md`; the assertions below are the claims its rows state.

mod common;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{AsyncOnlineParams, AsyncStep, Grazed, Rng, Tracked, async_online_observed};
use mobot_core::bus::{Axis, BumperRing};
use mobot_core::tasks::{Either, race};
use mobot_core::units::Seconds;
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{BodyId, COUCH_SIZE, Pose, ROBOT_DIAMETER, RobotSpec};

const R: f64 = ROBOT_DIAMETER / 2.0;
/// The goal: three complete revolutions, one sense (clockwise: the robots slide left).
const GOAL_DEG: f64 = 1080.0;

/// What one run measured.
#[derive(Clone, Copy, Debug, Default)]
struct Run {
    seed: u64,
    robots: usize,
    mass: f64,
    /// Clockwise rotation at the end, degrees (the goal's sense).
    turned: f64,
    /// Simulated seconds to reach the goal, if it was reached.
    reached: Option<f64>,
    /// Simulated seconds run.
    time: f64,
    /// The largest turn back against the goal's sense from the furthest point reached so far.
    back: f64,
    breaks: u32,
    impediments: u32,
    grazes_recontact: u32,
    grazes_missed: u32,
    spins_missed: u32,
    inside_cone: u32,
    seeks: u32,
    /// Push-tracks whose align found no face to square up to.
    unaligned: u32,
    /// Those of them that ended touching another robot.
    unaligned_on_robot: u32,
    /// Clockwise rotation at the mark time, degrees.
    at_mark: Option<f64>,
    /// The workspace (section 7: one robot alone "may require a large workspace area"): the
    /// largest distance of the couch's centre from where it started, m.
    drift: f64,
    /// The area of the bounding box (world axes) the couch's centre swept, m².
    swept: f64,
    /// Where the robots' time went and which pushes turned the couch.
    traffic: Traffic,
}

/// The robots' control rate, Hz.
const CONTROL_HZ: f64 = 100.0;

/// The most robots a run's [`Traffic`] counts pushing at once.
const MAX_ROBOTS: usize = 4;

/// What the robots were doing, tick by tick (control ticks of all robots summed), and how the
/// couch's rotation splits by the number of robots pushing it the goal's way at the time.
/// Classified in this order: touching another robot (centres within a diameter and 15 mm);
/// the drive saturated (impeded, or accelerating a load at the torque limit); pushing (a bumper
/// closed and the drive pressing forward with more than [`PUSH_N`]), with or against the
/// goal's sense by the side of the couch's centre its line of action passes; else free.
#[derive(Clone, Copy, Debug, Default)]
struct Traffic {
    robot_ticks: u32,
    touching_robot: u32,
    saturated: u32,
    pushing_with: u32,
    pushing_against: u32,
    free: u32,
    /// Ticks during which k robots pushed the goal's way, k = 0..=MAX_ROBOTS.
    ticks_by_pushers: [u32; MAX_ROBOTS + 1],
    /// Clockwise turn made during those ticks, degrees.
    turn_by_pushers: [f64; MAX_ROBOTS + 1],
    /// Robot-seconds spent in push-track (align included), spin, graze, sonar search, and
    /// push-tracks whose align failed.
    phase_secs: [f64; 5],
}

/// A forward drive force above this, N, with a bumper closed, counts as a push.
const PUSH_N: f64 = 10.0;

impl Traffic {
    /// Adds `other`'s counts to these.
    fn add(&mut self, o: &Traffic) {
        self.robot_ticks += o.robot_ticks;
        self.touching_robot += o.touching_robot;
        self.saturated += o.saturated;
        self.pushing_with += o.pushing_with;
        self.pushing_against += o.pushing_against;
        self.free += o.free;
        for (p, q) in self.phase_secs.iter_mut().zip(o.phase_secs) {
            *p += q;
        }
        for (n, m) in self.ticks_by_pushers.iter_mut().zip(o.ticks_by_pushers) {
            *n += m;
        }
        for (d, e) in self.turn_by_pushers.iter_mut().zip(o.turn_by_pushers) {
            *d += e;
        }
    }

    /// One control tick: classifies every robot and books the couch's clockwise turn `cw_step`
    /// (degrees) under the number pushing the goal's way. Returns each robot's class as a
    /// letter (T touching a robot, S saturated, P pushing the goal's way, A against it, F free).
    fn tick(&mut self, run: &Runner, couch: BodyId, ids: &[RobotId], cw_step: f64) -> Vec<char> {
        let w = run.world();
        let centre = w.pose(couch).unwrap();
        let poses: Vec<Pose> = ids
            .iter()
            .map(|&id| w.pose(run.body(id).unwrap()).unwrap())
            .collect();
        let mut pushers = 0;
        let mut classes = Vec::with_capacity(ids.len());
        for (i, &id) in ids.iter().enumerate() {
            self.robot_ticks += 1;
            let p = poses[i];
            let near_robot = poses
                .iter()
                .enumerate()
                .any(|(j, q)| j != i && (p.x - q.x).hypot(p.y - q.y) < ROBOT_DIAMETER + 0.015);
            let mut bus = w.robot_bus(run.body(id).unwrap()).unwrap();
            let motor = bus.motor(Axis::Translation);
            let touching = !bus.read_bumpers().unwrap().is_empty();
            classes.push(if near_robot {
                self.touching_robot += 1;
                'T'
            } else if motor.saturated {
                self.saturated += 1;
                'S'
            } else if touching && motor.effort > PUSH_N {
                // Torque about the couch's centre of a force along the heading: clockwise < 0.
                let (rx, ry) = (p.x - centre.x, p.y - centre.y);
                let torque = rx * p.theta.sin() - ry * p.theta.cos();
                if torque < 0.0 {
                    self.pushing_with += 1;
                    pushers += 1;
                    'P'
                } else {
                    self.pushing_against += 1;
                    'A'
                }
            } else {
                self.free += 1;
                'F'
            });
        }
        let k = pushers.min(MAX_ROBOTS);
        self.ticks_by_pushers[k] += 1;
        self.turn_by_pushers[k] += cw_step;
        classes
    }

    fn print(&self, label: &str) {
        let f = |x: u32| 100.0 * x as f64 / self.robot_ticks.max(1) as f64;
        println!(
            "{label}: robot time {:.0}% pushing the goal's way, {:.0}% pushing against it, {:.0}% saturated, {:.0}% touching another robot, {:.0}% free",
            f(self.pushing_with),
            f(self.pushing_against),
            f(self.saturated),
            f(self.touching_robot),
            f(self.free)
        );
        let secs: f64 = self.phase_secs.iter().sum();
        let g = |x: f64| 100.0 * x / secs.max(1e-9);
        println!(
            "{label}: program time {:.0}% push-track (align included), {:.0}% spin, {:.0}% graze, {:.0}% sonar search, {:.0}% failed aligns",
            g(self.phase_secs[0]),
            g(self.phase_secs[1]),
            g(self.phase_secs[2]),
            g(self.phase_secs[3]),
            g(self.phase_secs[4])
        );
        let total: f64 = self.turn_by_pushers.iter().sum();
        let ticks: u32 = self.ticks_by_pushers.iter().sum();
        for (k, (&n, &turn)) in self
            .ticks_by_pushers
            .iter()
            .zip(&self.turn_by_pushers)
            .enumerate()
        {
            if n == 0 {
                continue;
            }
            println!(
                "{label}:   {k} pushing the goal's way: {:.0}% of the time, {:.0}% of the turn, {:.2}°/s while so",
                100.0 * n as f64 / ticks.max(1) as f64,
                100.0 * turn / total,
                turn / (n as f64 / CONTROL_HZ)
            );
        }
    }
}

/// Where a robot starts: a point on the couch's outline (object frame), its face's inward
/// normal, at random along the perimeter but at least a robot radius from a corner and two
/// diameters from the robots placed before it.
fn start_contacts(pick: &mut Rng, n: usize) -> Vec<([f64; 2], f64)> {
    let [a, b] = COUCH_SIZE;
    let (ha, hb) = (a / 2.0, b / 2.0);
    let perimeter = 2.0 * (a + b);
    let mut out: Vec<([f64; 2], f64)> = Vec::new();
    while out.len() < n {
        let s = pick.uniform(0.0, perimeter as f32) as f64;
        // Faces counter-clockwise from the bottom one; (point, inward normal heading).
        let (p, normal, along, len) = if s < a {
            ([-ha + s, -hb], 90.0, s, a)
        } else if s < a + b {
            ([ha, -hb + (s - a)], 180.0, s - a, b)
        } else if s < 2.0 * a + b {
            ([ha - (s - a - b), hb], -90.0, s - a - b, a)
        } else {
            ([-ha, hb - (s - 2.0 * a - b)], 0.0, s - 2.0 * a - b, b)
        };
        if along < R || along > len - R {
            continue;
        }
        let n_rad = f64::to_radians(normal);
        let centre = [
            p[0] - (R + 0.001) * n_rad.cos(),
            p[1] - (R + 0.001) * n_rad.sin(),
        ];
        if out
            .iter()
            .any(|(c, _)| (c[0] - centre[0]).hypot(c[1] - centre[1]) < 2.0 * ROBOT_DIAMETER)
        {
            continue;
        }
        out.push((centre, normal));
    }
    out
}

/// Halt robot 0 after this many seconds (its program ends; it stands where it was).
#[derive(Clone, Copy)]
struct Halt(Option<f64>);

/// The seeded scene: the couch (its mass and heading from the seed) and `robots` TOMMYs at
/// random starting contacts. Returns the runner, the couch, the robots and the couch's mass.
fn scene(seed: u64, robots: usize) -> (Runner, BodyId, Vec<RobotId>, f64) {
    let mut pick = Rng::new(seed ^ 0xA5_0411);
    let mass = pick.uniform(20.0, 30.0) as f64;
    let couch_heading = pick.uniform(-180.0, 180.0) as f64;
    let (mut run, couch) = common::couch_scene(seed, mass, couch_heading.to_radians());
    let mut ids = Vec::new();
    for (i, (c, normal)) in start_contacts(&mut pick, robots).into_iter().enumerate() {
        let (s, co) = couch_heading.to_radians().sin_cos();
        let jitter = pick.uniform(-5.0, 5.0) as f64;
        let pose = Pose {
            x: co * c[0] - s * c[1],
            y: s * c[0] + co * c[1],
            theta: (normal + couch_heading + jitter).to_radians(),
        };
        ids.push(
            run.add_robot(&format!("tommy{i}"), &RobotSpec::tommy(), pose)
                .unwrap(),
        );
    }
    (run, couch, ids, mass)
}

/// Every robot's program parameters: the defaults, with the robot's own seed (by hand,
/// `ASYNC_RETRACK=0` gives the report's push-track, its heading held for the whole push).
fn params(seed: u64, robot: usize) -> AsyncOnlineParams {
    let mut p = AsyncOnlineParams {
        seed: seed.wrapping_mul(31).wrapping_add(robot as u64),
        ..AsyncOnlineParams::default()
    };
    if let Ok(v) = std::env::var("ASYNC_RETRACK") {
        p.retrack = v.parse().unwrap();
    }
    p
}

/// When a run may end before its time limit.
#[derive(Clone, Copy, PartialEq)]
enum Stop {
    /// Never: it runs the whole limit.
    AtLimit,
    /// Once the couch has turned [`GOAL_DEG`] clockwise.
    AtGoal,
    /// Once it has turned this many degrees clockwise since the mark.
    AfterMark(f64),
}

/// Runs ASYNC-ONLINE on the seeded scene for `limit` simulated seconds (or until `stop`),
/// noting the couch's rotation at `mark` seconds.
fn reorient(seed: u64, robots: usize, limit: f64, halt: Halt, stop: Stop, mark: f64) -> Run {
    let (mut run, couch, ids, mass) = scene(seed, robots);
    let log = Rc::new(Cell::new(Run::default()));
    // Each robot's Traffic class at the last tick, for the steps to see.
    let class_now = Rc::new(Cell::new(['F'; MAX_ROBOTS]));
    for (i, &id) in ids.iter().enumerate() {
        let class_now = class_now.clone();
        let params = params(seed, i);
        let log = log.clone();
        let halt_at = if i == 0 { halt.0 } else { None };
        run.spawn(id, move |r| async move {
            let mut last = r.now()?;
            let program = async_online_observed(&r, &params, |step| {
                let mut l = log.get();
                // The step that just ended began when the one before it ended.
                let Ok(now) = r.now();
                let phase = match step {
                    AsyncStep::Tracked(_) | AsyncStep::InsideCone => 0,
                    AsyncStep::Spun(_) => 1,
                    AsyncStep::Grazed(_) => 2,
                    AsyncStep::Sought(_) => 3,
                    AsyncStep::Unaligned => 4,
                };
                l.traffic.phase_secs[phase] += now.since(last).0 as f64;
                if std::env::var("ASYNC_TRACE").is_ok() {
                    println!(
                        "TRACE robot {i} {:.1}s (+{:.1}s): {step:?}",
                        now.0 as f64 * 1e-6,
                        now.since(last).0
                    );
                }
                last = now;
                match step {
                    AsyncStep::Tracked(Tracked::ContactBreak) => l.breaks += 1,
                    AsyncStep::Tracked(Tracked::Impediment) => l.impediments += 1,
                    AsyncStep::Grazed(Grazed::Recontact) => l.grazes_recontact += 1,
                    AsyncStep::Grazed(Grazed::PassedEnd) => l.grazes_missed += 1,
                    AsyncStep::Spun(false) => l.spins_missed += 1,
                    AsyncStep::Spun(true) => {}
                    AsyncStep::InsideCone => l.inside_cone += 1,
                    AsyncStep::Sought(_) => l.seeks += 1,
                    AsyncStep::Unaligned => {
                        l.unaligned += 1;
                        if class_now.get()[i] == 'T' {
                            l.unaligned_on_robot += 1;
                        }
                    }
                }
                log.set(l);
            });
            match halt_at {
                None => match program.await? {},
                Some(t) => match race(program, r.sleep(Seconds(t as f32))).await {
                    Either::Left(e) => match e? {},
                    Either::Right(slept) => slept,
                },
            }
        })
        .unwrap();
    }
    let mut out = Run {
        seed,
        robots,
        mass,
        ..Run::default()
    };
    let mut furthest = 0.0f64;
    let mut last_cw = 0.0;
    let start = run.world().pose(couch).unwrap();
    let (mut lo, mut hi) = ([start.x, start.y], [start.x, start.y]);
    // ASYNC_WHERE=k: every k control ticks, where each robot is on the couch (diagnosis).
    let where_every: u64 = std::env::var("ASYNC_WHERE").map_or(0, |s| s.parse().unwrap());
    while run.world().time() < limit {
        run.tick().unwrap();
        let cw = -run.world().turned(couch).unwrap().to_degrees();
        let classes = out.traffic.tick(&run, couch, &ids, cw - last_cw);
        let mut now = ['F'; MAX_ROBOTS];
        now[..classes.len()].copy_from_slice(&classes);
        class_now.set(now);
        if where_every > 0 && run.ticks() % where_every == 0 {
            print_where(&run, couch, &ids, &classes, cw);
        }
        last_cw = cw;
        let c = run.world().pose(couch).unwrap();
        out.drift = out.drift.max((c.x - start.x).hypot(c.y - start.y));
        (lo, hi) = (
            [lo[0].min(c.x), lo[1].min(c.y)],
            [hi[0].max(c.x), hi[1].max(c.y)],
        );
        furthest = furthest.max(cw);
        out.back = out.back.max(furthest - cw);
        if out.at_mark.is_none() && run.world().time() >= mark {
            out.at_mark = Some(cw);
        }
        if out.reached.is_none() && cw >= GOAL_DEG {
            out.reached = Some(run.world().time());
            if stop == Stop::AtGoal {
                break;
            }
        }
        if let (Stop::AfterMark(d), Some(m)) = (stop, out.at_mark)
            && cw - m >= d
        {
            break;
        }
    }
    let l = log.get();
    Run {
        turned: -run.world().turned(couch).unwrap().to_degrees(),
        time: run.world().time(),
        breaks: l.breaks,
        impediments: l.impediments,
        grazes_recontact: l.grazes_recontact,
        grazes_missed: l.grazes_missed,
        spins_missed: l.spins_missed,
        inside_cone: l.inside_cone,
        seeks: l.seeks,
        unaligned: l.unaligned,
        unaligned_on_robot: l.unaligned_on_robot,
        traffic: Traffic {
            phase_secs: l.traffic.phase_secs,
            ..out.traffic
        },
        swept: (hi[0] - lo[0]) * (hi[1] - lo[1]),
        ..out
    }
}

/// Prints (under `ASYNC_WHERE=k`, every k control ticks) where every robot is on the couch's
/// outline: its face in clockwise order from the one at −y (B, L, T, R), the fraction along it
/// in the sliding direction (0 where a robot enters it, 1 at the corner it leaves by), its gap
/// to the face in mm, and its [`Traffic`] class.
fn print_where(run: &Runner, couch: BodyId, ids: &[RobotId], classes: &[char], cw: f64) {
    let w = run.world();
    let c = w.pose(couch).unwrap();
    let [a, b] = COUCH_SIZE;
    let (ha, hb) = (a / 2.0, b / 2.0);
    let mut line = format!("WHERE {:6.1}s {cw:7.1}°", w.time());
    for (i, &id) in ids.iter().enumerate() {
        let p = w.pose(run.body(id).unwrap()).unwrap();
        let (s, co) = c.theta.sin_cos();
        let (dx, dy) = (p.x - c.x, p.y - c.y);
        let (x, y) = (co * dx + s * dy, -s * dx + co * dy);
        let (ox, oy) = (x.abs() - ha, y.abs() - hb);
        let (face, along) = if oy > ox {
            if y < 0.0 {
                ('B', (ha - x) / a)
            } else {
                ('T', (x + ha) / a)
            }
        } else if x < 0.0 {
            ('L', (y + hb) / b)
        } else {
            ('R', (hb - y) / b)
        };
        let gap = (ox.max(oy) - R) * 1000.0;
        line += &format!("  {i}:{face}{along:4.2}/{gap:3.0}{}", classes[i]);
    }
    println!("{line}");
}

/// The traffic accounting the rate test prints books every tick and every degree once: per run,
/// the robots' classes partition robot time, the ticks binned by pushers are the run's ticks,
/// and the turn binned by pushers is the couch's turn. By default one seed, 60 s, 1-4 robots
/// (a few seconds); it is also the diagnosis of where the time goes (by hand, e.g.
/// `ASYNC_SEEDS=0..10 ASYNC_LIMIT=300 cargo test -p mobot-circuits --test async_online traffic
/// -- --nocapture`; `ASYNC_HALT=60` halts robot 0, `ASYNC_ROBOTS=2` caps the count,
/// `ASYNC_TRACE=1` traces, `ASYNC_WHERE=100` prints where the robots are every second).
#[test]
fn traffic_by_robot_count() {
    let seeds = std::env::var("ASYNC_SEEDS").unwrap_or_else(|_| "0..1".into());
    let (a, b) = seeds.split_once("..").expect("ASYNC_SEEDS as a..b");
    let seeds = a.parse::<u64>().unwrap()..b.parse::<u64>().unwrap();
    let limit: f64 = std::env::var("ASYNC_LIMIT").map_or(60.0, |s| s.parse().unwrap());
    // Optionally halt robot 0 at this time, and count only from then.
    let halt: Option<f64> = std::env::var("ASYNC_HALT").ok().map(|s| s.parse().unwrap());
    let most: usize = std::env::var("ASYNC_ROBOTS").map_or(MAX_ROBOTS, |s| s.parse().unwrap());
    for robots in 1..=most.min(MAX_ROBOTS) {
        let runs = over_seeds(seeds.clone(), |seed| {
            reorient(seed, robots, limit, Halt(halt), Stop::AtLimit, 0.0)
        });
        let mut t = Traffic::default();
        for r in &runs {
            print(r);
            let u = &r.traffic;
            let ticks: u32 = u.ticks_by_pushers.iter().sum();
            let classes =
                u.touching_robot + u.saturated + u.pushing_with + u.pushing_against + u.free;
            let booked: f64 = u.turn_by_pushers.iter().sum();
            assert_eq!(
                u.robot_ticks,
                ticks * robots as u32,
                "seed {}: robot ticks",
                r.seed
            );
            assert_eq!(
                classes, u.robot_ticks,
                "seed {}: classes partition robot time",
                r.seed
            );
            assert!(
                (booked - r.turned).abs() < 1e-6 * r.turned.abs().max(1.0),
                "seed {}: {booked}° booked, {}° turned",
                r.seed,
                r.turned
            );
            t.add(u);
        }
        println!(
            "{robots} robots: {:.2}°/s over {} seeds × {limit} s; couch centre drift {:.2} m, swept {:.2} m², drift per revolution {:.2} m (means)",
            mean(runs.iter().map(|r| r.turned / r.time)),
            runs.len(),
            mean(runs.iter().map(|r| r.drift)),
            mean(runs.iter().map(|r| r.swept)),
            mean(runs.iter().map(|r| r.drift / (r.turned / 360.0).max(0.25))),
        );
        t.print(&format!("{robots} robots"));
    }
}

fn print(r: &Run) {
    println!(
        "seed {:2} robots {} mass {:4.1} kg: turned {:+7.1}° in {:5.0} s, goal at {:>7}, back {:5.1}°, breaks {} impediments {} grazes {}+{} missed spins {} cone {} seeks {} unaligned {} ({} on a robot); centre drift {:.2} m, swept {:.2} m²",
        r.seed,
        r.robots,
        r.mass,
        r.turned,
        r.time,
        r.reached.map_or("-".to_string(), |t| format!("{t:.0} s")),
        r.back,
        r.breaks,
        r.impediments,
        r.grazes_recontact,
        r.grazes_missed,
        r.spins_missed,
        r.inside_cone,
        r.seeks,
        r.unaligned,
        r.unaligned_on_robot,
        r.drift,
        r.swept
    );
}

/// Runs `f` over `seeds` on two threads (each builds its own world), in seed order.
fn over_seeds(seeds: std::ops::Range<u64>, f: impl Fn(u64) -> Run + Sync) -> Vec<Run> {
    common::over_seeds(seeds, f)
        .into_iter()
        .map(|(_, r)| r)
        .collect()
}

fn mean(xs: impl Iterator<Item = f64>) -> f64 {
    let (n, s) = xs.fold((0usize, 0.0), |(n, s), x| (n + 1, s + x));
    s / n.max(1) as f64
}

/// Simulated seconds allowed for three revolutions with two robots.
const LIMIT_2: f64 = 1200.0;

#[test]
fn two_robots_turn_the_couch_three_revolutions_one_way() {
    let runs = over_seeds(0..common::seeds(20, 6), |seed| {
        reorient(seed, 2, LIMIT_2, Halt(None), Stop::AtGoal, 0.0)
    });
    for r in &runs {
        print(r);
    }
    let reached: Vec<f64> = runs.iter().filter_map(|r| r.reached).collect();
    let ok = reached.len();
    println!(
        "ASYNC-ONLINE, 2 robots: {ok}/{} turned the couch ≥ {GOAL_DEG}° clockwise within {LIMIT_2} s; mean time to {GOAL_DEG}° {:.0} s ({:.2}°/s); largest turn back {:.1}°",
        runs.len(),
        mean(reached.iter().copied()),
        GOAL_DEG / mean(reached.iter().copied()),
        runs.iter().map(|r| r.back).fold(0.0, f64::max),
    );
    common::experiment(
        "ASYNC-ONLINE, 2 robots, couch of 20-30 kg, random starting contacts",
        runs.len(),
        ok,
        &format!(
            "turned ≥ {GOAL_DEG}° clockwise within {LIMIT_2} s; mean {:.0} s; largest turn back {:.0}°",
            mean(reached.iter().copied()),
            runs.iter().map(|r| r.back).fold(0.0, f64::max)
        ),
        "section 5.2: ASYNC-ONLINE reorients a couch through more than three turns",
    );
    assert!(
        ok * 100 >= 95 * runs.len(),
        "{ok}/{} reached the goal",
        runs.len()
    );
    // One sense: every run ends clockwise, none ever turned back by half a revolution.
    for r in &runs {
        assert!(
            r.turned > 360.0 && r.back < 180.0,
            "seed {}: {:?}",
            r.seed,
            r
        );
    }
}

/// Seconds over which the turning rate is measured for 1, 2, 3 and 4 robots.
const RATE_WINDOW: f64 = 300.0;
/// Clockwise turn that at least 90 % of runs with 1-4 robots make in `RATE_WINDOW`, degrees.
const SAME_WAY_DEG: f64 = 90.0;

/// Section 7: "one robot alone can cause reorientations by executing (push-track), but this may
/// require a large workspace area. When the same code is distributed over multiple robots, the
/// output of the system is the same (e.g., the object rotates), but perhaps at a faster rate".
/// What is asserted is the same output: with 1, 2, 3 and 4 robots running the same program the
/// couch turns the same way, clockwise in every run and by at least `SAME_WAY_DEG` in at least
/// 90 % of runs. Printed with their spread over the seeds, against the robot count: the rate,
/// the [`Traffic`] that explains it, and the workspace (the couch centre's largest distance from
/// its start, the area of the box it swept, and that distance per revolution turned). No rate
/// is asserted: more robots do not turn the couch faster here, and the workspace does not
/// shrink with more robots (`EXPERIMENTS.md` has the figures).
#[test]
fn three_and_four_robots_running_the_same_program_turn_it_the_same_way() {
    let mut rates = Vec::new();
    let mut drifts = Vec::new();
    for robots in [1, 2, 3, 4] {
        let runs = over_seeds(0..common::seeds(10, 4), |seed| {
            reorient(seed, robots, RATE_WINDOW, Halt(None), Stop::AtLimit, 0.0)
        });
        let rate = mean(runs.iter().map(|r| r.turned / r.time));
        let mut traffic = Traffic::default();
        for r in &runs {
            traffic.add(&r.traffic);
        }
        traffic.print(&format!("ASYNC-ONLINE, {robots} robots"));
        let lowest = runs
            .iter()
            .map(|r| r.turned / r.time)
            .fold(f64::INFINITY, f64::min);
        let highest = runs.iter().map(|r| r.turned / r.time).fold(0.0, f64::max);
        println!(
            "ASYNC-ONLINE, {robots} robots: {:.2}°/s clockwise on average over {} seeds × {RATE_WINDOW} s ({lowest:.2}-{highest:.2}°/s; impediments {:.1}, grazes {:.1}, spins missed {:.1} per run)",
            rate,
            runs.len(),
            mean(runs.iter().map(|r| r.impediments as f64)),
            mean(
                runs.iter()
                    .map(|r| (r.grazes_recontact + r.grazes_missed) as f64)
            ),
            mean(runs.iter().map(|r| r.spins_missed as f64)),
        );
        // The workspace: the centre's largest distance from its start, per run and per
        // revolution turned (a run that turned less than a quarter counts as a quarter).
        let drift = mean(runs.iter().map(|r| r.drift));
        let per_rev = |r: &Run| r.drift / (r.turned / 360.0).max(0.25);
        let spread = |f: &dyn Fn(&Run) -> f64| {
            let xs = runs.iter().map(f);
            (
                xs.clone().fold(f64::INFINITY, f64::min),
                xs.fold(0.0, f64::max),
            )
        };
        let (dlo, dhi) = spread(&|r| r.drift);
        let (plo, phi) = spread(&per_rev);
        println!(
            "ASYNC-ONLINE, {robots} robots: workspace: couch centre at most {drift:.2} m from its start ({dlo:.2}-{dhi:.2}), its box {:.2} m², {:.2} m per revolution ({plo:.2}-{phi:.2})",
            mean(runs.iter().map(|r| r.swept)),
            mean(runs.iter().map(per_rev)),
        );
        // Every run turns the couch clockwise; at least 90 % by a quarter turn or more (with
        // four robots crowding one couch a run can lose minutes to traffic).
        for r in &runs {
            assert!(r.turned > 0.0, "{robots} robots, seed {}: {:?}", r.seed, r);
        }
        let far = runs.iter().filter(|r| r.turned >= SAME_WAY_DEG).count();
        // The rate is measured, not claimed: with the wheels' grip solved with the contacts'
        // push, two robots turn the couch no faster than one (EXPERIMENTS.md has the figures).
        common::experiment(
            &format!(
                "ASYNC-ONLINE with {robots} robot{}, {RATE_WINDOW} s",
                if robots == 1 { "" } else { "s" }
            ),
            runs.len(),
            far,
            &format!(
                "turned ≥ {SAME_WAY_DEG}° clockwise; mean rate {rate:.2}°/s (measured, not asserted)"
            ),
            "section 7: the same code on more robots, the same output, \"perhaps at a faster rate\"",
        );
        println!(
            "ASYNC-ONLINE, {robots} robots: {far}/{} runs turned ≥ {SAME_WAY_DEG}° clockwise",
            runs.len()
        );
        assert!(
            far * 10 >= 9 * runs.len(),
            "{robots} robots: only {far}/{} runs turned ≥ {SAME_WAY_DEG}°",
            runs.len()
        );
        rates.push(rate);
        drifts.push(drift);
    }
    println!(
        "rate against robot count: 1 → {:.2}°/s, 2 → {:.2}°/s, 3 → {:.2}°/s ({:+.0}% of 2), 4 → {:.2}°/s ({:+.0}% of 2)",
        rates[0],
        rates[1],
        rates[2],
        100.0 * (rates[2] / rates[1] - 1.0),
        rates[3],
        100.0 * (rates[3] / rates[1] - 1.0)
    );
    println!(
        "workspace against robot count (couch centre's largest distance from its start): 1 → {:.2} m, 2 → {:.2} m, 3 → {:.2} m, 4 → {:.2} m",
        drifts[0], drifts[1], drifts[2], drifts[3]
    );
}

/// Robot 0 is halted at this time (its program ends; it stands where it is).
const HALT_AT: f64 = 60.0;
/// The other's turning is measured from this time to the end.
const AFTER: f64 = 100.0;
const HALT_LIMIT: f64 = 400.0;
/// Clockwise turn the other robot must still make between `AFTER` and the end, degrees.
const CARRIES_ON_DEG: f64 = 90.0;

/// Robot 0's program ends at `HALT_AT` (raced against a sleep: the dropped motion stops its
/// axes) and it stands where it stopped, holding its position; robot 1 runs on alone. Asserted:
/// in at least 95% of the runs the couch turns on clockwise by `CARRIES_ON_DEG` or more between
/// `AFTER` and `HALT_LIMIT` (a run ends as soon as it has). The halted robot is often near the couch when the other loses it,
/// so this leans on the sonar search passing over a robot standing still (tests/seek.rs).
#[test]
fn when_one_robot_stops_the_other_carries_on_turning() {
    let runs = over_seeds(0..20, |seed| {
        reorient(
            seed,
            2,
            HALT_LIMIT,
            Halt(Some(HALT_AT)),
            Stop::AfterMark(CARRIES_ON_DEG),
            AFTER,
        )
    });
    let after = |r: &Run| r.turned - r.at_mark.unwrap_or(r.turned);
    for r in &runs {
        println!(
            "seed {:2}: turned {:+6.1}° by {AFTER} s, {:+6.1}° more by {:.0} s with one robot",
            r.seed,
            r.at_mark.unwrap_or(f64::NAN),
            after(r),
            r.time
        );
    }
    let ok = runs.iter().filter(|r| after(r) >= CARRIES_ON_DEG).count();
    let took = runs
        .iter()
        .filter(|r| after(r) >= CARRIES_ON_DEG)
        .map(|r| r.time - AFTER);
    println!(
        "ASYNC-ONLINE, one of 2 robots halted at {HALT_AT} s: in {ok}/{} runs the other turned the couch ≥ {CARRIES_ON_DEG}° further clockwise in {} s (in {:.0} s on average)",
        runs.len(),
        HALT_LIMIT - AFTER,
        mean(took),
    );
    common::experiment(
        "ASYNC-ONLINE, one of 2 robots halted at 60 s",
        runs.len(),
        ok,
        &format!(
            "the other turned the couch ≥ {CARRIES_ON_DEG}° further in {} s",
            HALT_LIMIT - AFTER
        ),
        "section 5.2: asynchronous, no robot depends on another",
    );
    assert!(ok * 100 >= 95 * runs.len(), "{ok}/{}", runs.len());
}
