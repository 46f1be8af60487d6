//! The 2Mθ experiment (report section 5.1, Figures 2 and 12): two TOMMYs push a 1200 mm × 600 mm,
//! 20 kg box (μ_s = 0.5) 3 m along +x from its long rear face, starting square against it at
//! lateral offsets ±300 mm. The box's centre of friction is offset sideways by a seeded amount up
//! to ±20 % of the face width (±240 mm), and every run has the robots' own seeded encoder noise
//! plus a seeded start jitter (±1° of heading, ±20 mm along the face).
//!
//! Each robot pushes force-limited at 70 N (prim-push's `'torque`): neither can move the box
//! (f = μ m g = 98 N) alone, the pair can, and by moment balance the pair holds the box straight
//! only while the centre of friction is within w = d (F/f − ½) ≈ 130 mm of its midpoint
//! (d = 600 mm): an offset beyond that turns the box unless the robots move along the face.
//!
//! Success: after 3 m of travel the box has turned by at most 5° and its centre has drifted
//! sideways by at most 150 mm. The same seeds are run with two plain SPR robots (align ∥
//! prim-push), which have no way to move along the face.
//!
//! Measured (40 seeds, deterministic): 2Mθ 32/40 succeed, SPR 24/40. Within the window
//! (|cof| ≤ 128 mm) both succeed in 23/26 runs (their failures sit at its edge, |cof| ≈ 123 mm);
//! beyond it 2Mθ succeeds in 9/14 and SPR in 1/14. Mean |drift| 49 mm (2Mθ) vs 245 mm (SPR).
//! 2Mθ does **not** reach the target everywhere: in 4 runs (|cof| ≥ 164 mm) one step along the
//! face does not stop the turn and the box turns away (60°), which makes 2Mθ's *mean* |heading
//! change| (8.2°) worse than SPR's (6.0°); in 3 runs the box is held straight but at 5.1–6.3°,
//! just past the 5° bound (the ~3° resolution plus the turn while the robots react), and one run
//! (|cof| = 46 mm) ends at 10.5° after 6 shifts.

mod common;

use std::cell::Cell;
use std::rc::Rc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use mobot_circuits::{AlignParams, PushParams, Rng, TwoMThetaParams, spr, two_m_theta};
use mobot_core::MotionStatus;
use mobot_sim::runner::Runner;
use mobot_sim::{ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, World, WorldConfig};

const R: f64 = ROBOT_DIAMETER / 2.0;
const SEEDS: u64 = 40;
/// Face width (along y) and depth (along x), metres.
const FACE: f64 = 1.2;
const DEPTH: f64 = 0.6;
const TRAVEL: f64 = 3.0;
const MAX_HEADING_DEG: f64 = 5.0;
const MAX_DRIFT_MM: f64 = 150.0;
/// Simulated time allowed for the 3 m, seconds.
const TIME_LIMIT: f64 = 110.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Policy {
    TwoMTheta,
    Spr,
}

#[derive(Clone, Copy, Debug)]
struct Run {
    seed: u64,
    /// Centre-of-friction offset, mm (+ is the robots' left).
    cof: f64,
    /// Box heading change, degrees.
    heading: f64,
    /// Lateral drift of the box centre, mm.
    drift: f64,
    /// Travel along +x, m.
    travel: f64,
    /// Simulated seconds taken.
    time: f64,
    /// translate-left/right steps of both robots (2Mθ).
    shifts: u32,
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
    // The rear face at x = 0.
    let start = Pose {
        x: DEPTH / 2.0,
        y: 0.0,
        theta: 0.0,
    };
    let boxed = run.world_mut().add_object("box", &spec, start).unwrap();
    let shifts = Rc::new(Cell::new(0u32));
    for (name, y) in [("left", 0.3), ("right", -0.3)] {
        let dy = pick.uniform(-0.02, 0.02) as f64;
        let dth = pick.uniform(-1.0, 1.0) as f64;
        let id = run
            .add_robot(
                name,
                &RobotSpec::tommy(),
                Pose {
                    // Rim 0.5 mm from the face: both front switches closed.
                    x: -R - 0.0005,
                    y: y + dy,
                    theta: dth.to_radians(),
                },
            )
            .unwrap();
        let count = shifts.clone();
        match policy {
            Policy::TwoMTheta => run
                .spawn(id, move |r| async move {
                    let p = TwoMThetaParams {
                        push: push_params(),
                        ..TwoMThetaParams::default()
                    };
                    two_m_theta(&r, &p, |_| count.set(count.get() + 1)).await
                })
                .unwrap(),
            Policy::Spr => run
                .spawn(id, move |r| async move {
                    spr(
                        &r,
                        &push_params(),
                        &AlignParams::default(),
                        |_: &MotionStatus| false,
                    )
                    .await
                })
                .unwrap(),
        }
    }
    let (mut heading, mut drift, mut travel) = (0.0, 0.0, 0.0);
    while run.world().time() < TIME_LIMIT {
        run.run_for(0.25).unwrap();
        let pose = run.world().pose(boxed).unwrap();
        heading = run.world().turned(boxed).unwrap().to_degrees();
        drift = (pose.y - start.y) * 1000.0;
        travel = pose.x - start.x;
        // Done, or turned so far that the pushers have lost the face.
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
    }
}

/// Every seed under both policies, on two workers (the machine has two cores). Each run gets a
/// thread of its own: the world is built inside it, and nothing a previous run left in a
/// thread (e.g. `std`'s per-thread hash seeds) can reach it, so a run's figures depend only on its
/// seed and policy, not on which runs went before it.
fn all_runs() -> (Vec<Run>, Vec<Run>) {
    let jobs: Vec<(u64, Policy)> = [Policy::TwoMTheta, Policy::Spr]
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
    (pick(Policy::TwoMTheta), pick(Policy::Spr))
}

struct Summary {
    ok: usize,
    mean_heading: f64,
    median_heading: f64,
    max_heading: f64,
    mean_drift: f64,
    max_drift: f64,
}

fn summarise(name: &str, runs: &[Run]) -> Summary {
    for r in runs {
        println!(
            "{name} seed {:2}: cof {:+6.0} mm -> heading {:+7.2}°, drift {:+7.1} mm, travel {:.2} m \
             in {:5.1} s, {} shifts{}",
            r.seed,
            r.cof,
            r.heading,
            r.drift,
            r.travel,
            r.time,
            r.shifts,
            if r.ok() { "" } else { "  FAIL" }
        );
    }
    let n = runs.len() as f64;
    let mut headings: Vec<f64> = runs.iter().map(|r| r.heading.abs()).collect();
    headings.sort_by(f64::total_cmp);
    let median_heading = 0.5 * (headings[(runs.len() - 1) / 2] + headings[runs.len() / 2]);
    let s = Summary {
        median_heading,
        ok: runs.iter().filter(|r| r.ok()).count(),
        mean_heading: runs.iter().map(|r| r.heading.abs()).sum::<f64>() / n,
        max_heading: runs.iter().map(|r| r.heading.abs()).fold(0.0, f64::max),
        mean_drift: runs.iter().map(|r| r.drift.abs()).sum::<f64>() / n,
        max_drift: runs.iter().map(|r| r.drift.abs()).fold(0.0, f64::max),
    };
    println!(
        "{name}: {}/{} succeed; |heading change| mean {:.2}° median {:.2}° max {:.2}°; |drift| \
         mean {:.1} mm max {:.1} mm",
        s.ok,
        runs.len(),
        s.mean_heading,
        s.median_heading,
        s.max_heading,
        s.mean_drift,
        s.max_drift
    );
    s
}

#[test]
fn two_m_theta_pushes_straight_where_spr_turns_the_box() {
    let (two, single) = all_runs();
    let a = summarise("2Mθ", &two);
    let b = summarise("SPR", &single);
    let n = two.len();
    // The pair's window: by moment balance two pushers d apart, each limited to F, hold the box
    // straight while its centre of friction is within w = d (F/f − ½) of their midpoint.
    let f = 0.5 * 20.0 * mobot_sim::STANDARD_GRAVITY;
    let w = 1000.0 * 0.6 * (push_params().torque as f64 / f - 0.5);
    for (name, runs) in [("2Mθ", &two), ("SPR", &single)] {
        let (inside, outside): (Vec<&Run>, Vec<&Run>) = runs.iter().partition(|r| r.cof.abs() <= w);
        println!(
            "{name}: |cof| <= {w:.0} mm: {}/{} succeed; beyond: {}/{} succeed",
            inside.iter().filter(|r| r.ok()).count(),
            inside.len(),
            outside.iter().filter(|r| r.ok()).count(),
            outside.len()
        );
    }
    let claim = "section 5.1, Figure 2: two robots push a box straight without communicating";
    common::experiment(
        "2Mθ, 3 m push, centre of friction up to ±20 % of the face off",
        n,
        a.ok,
        &format!(
            "|heading change| ≤ 5° and |drift| ≤ 150 mm; mean |drift| {:.0} mm, max |heading| {:.1}°",
            a.mean_drift, a.max_heading
        ),
        claim,
    );
    common::experiment(
        "SPR (align ∥ prim-push) on the same scenes",
        n,
        b.ok,
        &format!("the same bounds; mean |drift| {:.0} mm", b.mean_drift),
        "section 5.1: the protocol, not the push, keeps the box straight",
    );
    // Measured (see the module docs): 2Mθ 32/40, SPR 24/40; mean |drift| 49 mm vs 245 mm. The
    // report's target is not met in every run, and 2Mθ's mean |heading change| is *worse* than
    // SPR's (its failures turn the box away, 60°); these bounds hold what was measured, with a
    // margin of two runs and of 40 % on the drift ratio.
    assert!(a.ok * 4 >= 3 * n, "2Mθ: {}/{n} succeeded", a.ok);
    assert!(a.ok >= b.ok + 6, "2Mθ {} vs SPR {} successes", a.ok, b.ok);
    assert!(
        b.mean_drift >= 3.0 * a.mean_drift,
        "mean |drift|: 2Mθ {:.1} mm, SPR {:.1} mm",
        a.mean_drift,
        b.mean_drift
    );
}
