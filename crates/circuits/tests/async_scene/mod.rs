//! ASYNC-ONLINE on any object and any robots (shared by tests/portability.rs and
//! tests/async_online_family.rs): the object at the origin at a given heading, the robots at
//! seeded contacts on its faces (at least half a robot's width from a corner and 610 mm apart),
//! their outlines 2 mm off, facing within ±5° of the face's normal, every robot running
//! `async_online` with the defaults but `retrack` and its own seed, and nothing else. A test
//! that includes it declares `mod common` too.
#![allow(dead_code)]

use mobot_circuits::{AsyncOnlineParams, AsyncStep, Rng, async_online_observed};
use mobot_sim::{Chassis, ObjectSpec, Pose, RobotSpec};

/// What a run measured.
#[derive(Clone, Copy, Debug)]
pub struct Turned {
    /// The object's clockwise turn at the end, degrees.
    pub clockwise: f64,
    /// Spins that found nothing, all robots.
    pub missed_spins: u32,
    /// The largest distance of the object's centre from where it started, m.
    pub drift: f64,
    /// Simulated seconds run.
    pub time: f64,
}

/// What a run reorients, and with which robots.
pub struct Setup<'a> {
    /// A rectangle (its outline is where the robots start).
    pub object: &'a ObjectSpec,
    /// Its heading at the start, radians.
    pub heading: f64,
    pub robots: &'a [RobotSpec],
    /// Every robot's `retrack`.
    pub retrack: f32,
}

/// Runs ASYNC-ONLINE on `setup` for `limit` s (whole seconds), the robots' contacts and
/// jitters drawn from `pick`; with `goal`, it stops at the first second by which the object has
/// turned that many degrees clockwise.
pub fn reorient(seed: u64, setup: &Setup, pick: &mut Rng, limit: f64, goal: Option<f64>) -> Turned {
    let Setup {
        object,
        heading,
        robots,
        retrack,
    } = *setup;
    let (mut run, body) = crate::common::object_scene(seed, "object", object, heading);
    let size = object
        .shape
        .rectangle()
        .expect("ASYNC-ONLINE's scene needs a rectangle");
    let starts = contacts(pick, size, robots);
    let (sin, cos) = heading.sin_cos();
    let missed = std::rc::Rc::new(std::cell::Cell::new(0u32));
    for (i, ((c, normal), spec)) in starts.into_iter().zip(robots).enumerate() {
        let jitter = pick.uniform(-5.0, 5.0) as f64;
        let pose = Pose {
            x: cos * c[0] - sin * c[1],
            y: sin * c[0] + cos * c[1],
            theta: heading + (normal + jitter).to_radians(),
        };
        let id = run.add_robot(&format!("robot{i}"), spec, pose).unwrap();
        let params = AsyncOnlineParams {
            seed: seed.wrapping_mul(31).wrapping_add(i as u64),
            retrack,
            ..AsyncOnlineParams::default()
        };
        let missed = missed.clone();
        run.spawn(id, move |r| async move {
            let program = async_online_observed(&r, &params, |step| {
                if step == AsyncStep::Spun(false) {
                    missed.set(missed.get() + 1);
                }
            });
            match program.await {
                Ok(never) => match never {},
                Err(e) => Err::<(), _>(e),
            }
        })
        .unwrap();
    }
    let mut drift: f64 = 0.0;
    for _ in 0..limit.ceil() as u32 {
        run.run_for(1.0).unwrap();
        let p = run.world().pose(body).unwrap();
        drift = drift.max(p.x.hypot(p.y));
        let clockwise = -run.world().turned(body).unwrap().to_degrees();
        if run.finished() || goal.is_some_and(|g| clockwise >= g) {
            break;
        }
    }
    Turned {
        clockwise: -run.world().turned(body).unwrap().to_degrees(),
        missed_spins: missed.get(),
        drift,
        time: run.world().time(),
    }
}

/// Each robot's start on the outline `[a, b]` (object frame): its centre and the inward normal's
/// heading, degrees, drawn from `pick` along the perimeter.
fn contacts(pick: &mut Rng, [a, b]: [f64; 2], robots: &[RobotSpec]) -> Vec<([f64; 2], f64)> {
    let mut starts: Vec<([f64; 2], f64)> = Vec::new();
    while starts.len() < robots.len() {
        let spec = &robots[starts.len()];
        let half_width = match spec.chassis {
            Chassis::Disc { radius } => radius,
            Chassis::Rectangle { width, .. } => width / 2.0,
        };
        // Faces counter-clockwise from the bottom one: (point, inward normal, along, length).
        let s = pick.uniform(0.0, (2.0 * (a + b)) as f32) as f64;
        let (p, normal, along, len) = if s < a {
            ([-a / 2.0 + s, -b / 2.0], 90.0f64, s, a)
        } else if s < a + b {
            ([a / 2.0, -b / 2.0 + (s - a)], 180.0, s - a, b)
        } else if s < 2.0 * a + b {
            ([a / 2.0 - (s - a - b), b / 2.0], -90.0, s - a - b, a)
        } else {
            (
                [-a / 2.0, b / 2.0 - (s - 2.0 * a - b)],
                0.0,
                s - 2.0 * a - b,
                b,
            )
        };
        let n = normal.to_radians();
        let c = [
            p[0] - (spec.chassis.front() + 0.002) * n.cos(),
            p[1] - (spec.chassis.front() + 0.002) * n.sin(),
        ];
        let crowded = starts
            .iter()
            .any(|(q, _)| (q[0] - c[0]).hypot(q[1] - c[1]) < 0.61);
        if along >= half_width && along <= len - half_width && !crowded {
            starts.push((c, normal));
        }
    }
    starts
}
