//! Protocol Pusher/Steerer experiments (report section 5.3): the same programs, unchanged and
//! untuned, on boxes of different size, mass and centre of friction; and a back-and-fill
//! reversal by role trading (section 5.3.2). The scene is the one of tests/steer.rs: the box
//! between two TOMMYs, the front one facing its leading face, seeded encoder noise.
//!
//! - **Different boxes** (`different_boxes_same_code`): along the 90° arc of tests/steer.rs
//!   (2.5 m radius; 1.5 m straight after it), Pusher within ±50 mm of the middle, 20 seeds per
//!   box (the standard 600 × 800 mm 20 kg box is tests/steer.rs's): small 450 × 600 mm 10 kg;
//!   wide 600 × 1200 mm 25 kg on μ_s = 0.4 with its centre of friction 100 mm to the left; deep
//!   900 × 800 mm 15 kg on μ_s = 0.4 with its centre of friction at a seeded place within
//!   ±120 mm sideways and ±150 mm along. Success: the Steerer reaches the path's end within
//!   110 s with the box's faces within 10° of perpendicular to the path. Asserted: at most two
//!   failures per box. The Pusher must push the floor friction plus the Steerer's brake (50 N)
//!   within its own 180 N limit; past that it stalls.
//! - **Back-and-fill** (`back_and_fill_by_role_trading`, 20 seeds): a two-leg plan. Leg 0,
//!   steered by the front robot A: forward, a left arc of 2 m radius through 45°. Leg 1, steered
//!   by the rear robot B: backward (the system reverses), travel turning left through 45° more,
//!   so the box keeps turning counter-clockwise, as a car's three-point turn does. Neither robot
//!   is told when to trade: A trades at the end of its leg by its odometry, B when its stalled
//!   push is answered by being pushed back. Success: each robot traded exactly once, B reached
//!   the end of leg 1, the box moved back (against its leg-0 direction) by at least 1 m in leg 1
//!   and turned by 90° ± 15° in all, and both robots are still on the faces they began on.
//!   Asserted: at most two failures, and seed 0 rerun in a fresh thread gives the same bits.
//!
//! Rerun: `cargo test -p mobot-circuits --test pusher_steerer -- --nocapture`.
//! The figures are in `EXPERIMENTS.md`; the assertions below are the claims its rows state.

mod common;
mod pusher_steerer_scene;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{
    PusherParams, PusherSteererParams, Rng, Role, SteerParams, Traded, pusher, pusher_steerer,
    steerer,
};
use mobot_core::MotionError;
use mobot_sim::Pose;
use pusher_steerer_scene::*;

type Never = core::convert::Infallible;
const SEEDS: u64 = 20;

/// The boxes.
const KINDS: [(&str, BoxSpec); 3] = [
    (
        "small 450x600 10 kg",
        BoxSpec {
            depth: 0.45,
            width: 0.6,
            mass: 10.0,
            floor_friction: 0.5,
            cof: [0.0, 0.0],
        },
    ),
    (
        "wide 600x1200 25 kg mu 0.4, cof +100 mm",
        BoxSpec {
            depth: 0.6,
            width: 1.2,
            mass: 25.0,
            floor_friction: 0.4,
            cof: [0.0, 0.1],
        },
    ),
    (
        "deep 900x800 15 kg mu 0.4, cof seeded",
        BoxSpec {
            depth: 0.9,
            width: 0.8,
            mass: 15.0,
            floor_friction: 0.4,
            cof: [0.0, 0.0],
        },
    ),
];

#[derive(Clone, Copy, Debug)]
struct BoxRun {
    kind: usize,
    seed: u64,
    cof: [f64; 2],
    finished: bool,
    heading: f64,
    time: f64,
}

impl BoxRun {
    fn ok(&self) -> bool {
        self.finished && (self.heading - 90.0).abs() <= 10.0
    }
}

fn box_run(job: u64) -> BoxRun {
    let (kind, seed) = ((job / SEEDS) as usize, job % SEEDS);
    let mut b = KINDS[kind].1;
    let mut pick = Rng::new(seed ^ 0xB0C5);
    if kind == 2 {
        b.cof = [
            pick.uniform(-0.15, 0.15) as f64,
            pick.uniform(-0.12, 0.12) as f64,
        ];
    }
    let offset = pick.uniform(-0.05, 0.05) as f64;
    let dth = pick.uniform(-1.0, 1.0) as f64;
    let mut s = scene(seed, b, offset, dth);
    let f = s.front_start;
    let path = PathBuilder::new([f.x.0 as f64, f.y.0 as f64], 0.0, 100.0)
        .straight(200.0)
        .arc(2500.0, 90.0)
        .straight(1500.0)
        .path();
    let sp = SteerParams {
        start: f,
        ..SteerParams::default()
    };
    let done = Rc::new(Cell::new(false));
    let flag = done.clone();
    s.run
        .spawn(s.front, move |r| async move {
            steerer(&r, &path, &sp).await?;
            flag.set(true);
            Ok::<(), MotionError<Never>>(())
        })
        .unwrap();
    s.run
        .spawn(s.rear, move |r| async move {
            let p = PusherParams {
                seed,
                ..PusherParams::default()
            };
            pusher(&r, &p).await.map(|_| ())
        })
        .unwrap();
    let tr = trace(&mut s, 0.25, 110.0, |_, _| done.get());
    let last = tr.last().unwrap();
    BoxRun {
        kind,
        seed,
        cof: b.cof,
        finished: done.get(),
        heading: last.boxed.theta.to_degrees(),
        time: last.t,
    }
}

#[test]
fn different_boxes_same_code() {
    let runs = in_parallel(SEEDS * KINDS.len() as u64, box_run);
    let mut rates = Vec::new();
    for (k, (name, _)) in KINDS.iter().enumerate() {
        let mine: Vec<&BoxRun> = runs.iter().filter(|r| r.kind == k).collect();
        for r in &mine {
            println!(
                "{name} seed {:2}: cof ({:+4.0}, {:+4.0}) mm -> {} in {:5.1} s, box heading \
                 {:5.1}°{}",
                r.seed,
                r.cof[0] * 1000.0,
                r.cof[1] * 1000.0,
                if r.finished { "end" } else { "no end" },
                r.time,
                r.heading,
                if r.ok() { "" } else { "  FAIL" }
            );
        }
        let ok = mine.iter().filter(|r| r.ok()).count();
        rates.push(ok);
        println!("{name}: {ok}/{} succeed", mine.len());
        common::experiment(
            &format!("Pusher/Steerer, {name}, same code"),
            mine.len(),
            ok,
            "reached the path's end with the box's faces square to it",
            "section 5.3: boxes of different size, mass and centre of friction, no retuning",
        );
    }
    let total: usize = rates.iter().sum();
    println!("all boxes: {total}/{} succeed", runs.len());
    // Every box, the same code: at most two failures per box.
    for (k, ok) in rates.iter().enumerate() {
        assert!(ok + 2 >= SEEDS as usize, "{}: {ok}/{SEEDS}", KINDS[k].0);
    }
}

#[derive(Clone, Copy, Debug)]
struct Reversal {
    seed: u64,
    a: Option<Traded>,
    b: Option<Traded>,
    /// Box rotation, degrees.
    turned: f64,
    /// How far the box moved in leg 0 along its start heading, and back in leg 1 along its
    /// heading at the trade, mm.
    forward: f64,
    back: f64,
    /// Both robots still on their own faces at the end.
    faces_kept: bool,
    time: f64,
}

impl Reversal {
    fn ok(&self) -> bool {
        matches!(self.a, Some(Traded { trades: 1, .. }))
            && matches!(
                self.b,
                Some(Traded {
                    trades: 1,
                    role: Role::Steerer
                })
            )
            && self.back >= 1000.0
            && (self.turned - 90.0).abs() <= 15.0
            && self.faces_kept
    }
}

/// x of `p` in the frame of the box at `b`, mm.
fn box_x(b: Pose, p: Pose) -> f64 {
    ((p.x - b.x) * b.theta.cos() + (p.y - b.y) * b.theta.sin()) * 1000.0
}

fn reversal(seed: u64) -> Reversal {
    let b = BoxSpec::STANDARD;
    let mut pick = Rng::new(seed ^ 0xBAC4);
    let offset = pick.uniform(-0.04, 0.04) as f64;
    let dth = pick.uniform(-1.0, 1.0) as f64;
    let mut s = scene(seed, b, offset, dth);
    let f = s.front_start;
    // Leg 0, for A's centre: forward and left through 45°.
    let leg0 = PathBuilder::new([f.x.0 as f64, f.y.0 as f64], 0.0, 100.0)
        .straight(300.0)
        .arc(2000.0, 45.0)
        .straight(300.0);
    // Leg 1, for B's centre: B sits a box depth and a robot diameter behind A, along the path's
    // direction at leg 0's end; travel is backward, and turns left through 45° more.
    let (end, dir) = (leg0.end(), leg0.heading_deg().to_radians());
    let gap = (b.depth + 2.0 * R) * 1000.0;
    let b_at = [end[0] - gap * dir.cos(), end[1] - gap * dir.sin()];
    let leg1 = PathBuilder::new(b_at, leg0.heading_deg() + 180.0, 100.0)
        .straight(300.0)
        .arc(2000.0, 45.0)
        .straight(700.0);
    let plan = vec![leg0.path(), leg1.path()];
    let mut outs = Vec::new();
    for (id, start, first) in [
        (s.front, s.front_start, Role::Steerer),
        (s.rear, s.rear_start, Role::Pusher),
    ] {
        let plan = plan.clone();
        let out = Rc::new(Cell::new(None));
        let slot = out.clone();
        let p = PusherSteererParams {
            steer: SteerParams {
                start,
                ..SteerParams::default()
            },
            pusher: PusherParams {
                seed,
                ..PusherParams::default()
            },
            ..PusherSteererParams::default()
        };
        s.run
            .spawn(id, move |r| async move {
                slot.set(Some(pusher_steerer(&r, &plan, first, &p).await?));
                Ok::<(), MotionError<Never>>(())
            })
            .unwrap();
        outs.push(out);
    }
    let (a, bb) = (outs[0].clone(), outs[1].clone());
    let tr = trace(&mut s, 0.25, 200.0, |_, _| {
        a.get().is_some() && bb.get().is_some()
    });
    let last = tr.last().unwrap();
    // The trade: where the box was furthest along its leg-0 direction.
    let start_box = Pose::default();
    let along0 = |p: Pose| (p.x - start_box.x) * 1000.0;
    let turn_at = tr
        .iter()
        .max_by(|x, y| along0(x.boxed).total_cmp(&along0(y.boxed)))
        .unwrap();
    let h = turn_at.boxed.theta;
    let back = -((last.boxed.x - turn_at.boxed.x) * h.cos()
        + (last.boxed.y - turn_at.boxed.y) * h.sin())
        * 1000.0;
    Reversal {
        seed,
        a: a.get(),
        b: bb.get(),
        turned: s.run.world().turned(s.boxed).unwrap().to_degrees(),
        forward: ((turn_at.boxed.x - start_box.x).powi(2)
            + (turn_at.boxed.y - start_box.y).powi(2))
        .sqrt()
            * 1000.0,
        back,
        faces_kept: box_x(last.boxed, last.front) > 0.0 && box_x(last.boxed, last.rear) < 0.0,
        time: last.t,
    }
}

#[test]
fn back_and_fill_by_role_trading() {
    let runs = in_parallel(SEEDS, reversal);
    for r in &runs {
        println!(
            "reversal seed {:2}: A {:?}, B {:?}; box forward {:5.0} mm then back {:5.0} mm, \
             turned {:5.1}°, faces kept {}, {:5.1} s{}",
            r.seed,
            r.a,
            r.b,
            r.forward,
            r.back,
            r.turned,
            r.faces_kept,
            r.time,
            if r.ok() { "" } else { "  FAIL" }
        );
    }
    let ok = runs.iter().filter(|r| r.ok()).count();
    println!("back-and-fill: {ok}/{} succeed", runs.len());
    common::experiment(
        "Pusher/Steerer back-and-fill by role trading",
        runs.len(),
        ok,
        "box forward, then back, the robots keeping their faces",
        "section 5.3.2: the robots swap roles to reverse, without moving to other faces",
    );
    // Same scene and seed, same bits: run seed 0 again in a fresh thread.
    let again = std::thread::spawn(|| reversal(0)).join().unwrap();
    assert_eq!(format!("{again:?}"), format!("{:?}", runs[0]));
    assert!(ok + 2 >= runs.len(), "{ok}/{} succeeded", runs.len());
}
