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
//! Three policies run on the same seeds: 2Mθ with the active first push (`fine = true`: the
//! robots square to the face, push 15 mm, read θ again at rest and step if the box turned), 2Mθ
//! with its defaults (`fine = false`: the ring alone), and SPR. The figures are in
//! `EXPERIMENTS.md`; the assertions below are the claims its rows state.
//!
//! To rerun: `cargo test -p mobot-circuits --test two_m_theta -- --nocapture` (each run is
//! printed, then the summaries). Every seed runs in `scripts/test` too: the medians compared
//! below do not hold on the first 24 or 40 seeds.

mod common;

mod two_m_scene;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{AlignParams, TwoMThetaParams, spr, two_m_theta};
use mobot_core::MotionStatus;
use mobot_sim::programs::robot_seed;

use two_m_scene::{Run, all_runs, print_runs, push_params, push_straight, scene};

const SEEDS: u64 = 80;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Policy {
    /// 2Mθ with the active first push (`fine = true`).
    TwoMTheta,
    /// 2Mθ with its defaults (`fine = false`: the first reading of θ is the ring's).
    TwoMThetaDefaults,
    Spr,
}

/// Seed `seed`'s scene with both robots running `policy`.
fn run(seed: u64, policy: Policy) -> Run {
    let mut s = scene(seed);
    let shifts = Rc::new(Cell::new(0u32));
    for (i, (id, _)) in s.robots.into_iter().enumerate() {
        let count = shifts.clone();
        match policy {
            Policy::TwoMTheta | Policy::TwoMThetaDefaults => s
                .run
                .spawn(id, move |r| async move {
                    let p = TwoMThetaParams {
                        push: push_params(),
                        fine: policy == Policy::TwoMTheta,
                        seed: robot_seed(seed, i),
                        ..TwoMThetaParams::default()
                    };
                    two_m_theta(&r, &p, |_| count.set(count.get() + 1)).await
                })
                .unwrap(),
            Policy::Spr => s
                .run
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
    push_straight(seed, s, &shifts, &Rc::new(Cell::new(0)))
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
    print_runs(name, runs);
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
    let [two, defaults, single]: [Vec<Run>; 3] = all_runs(
        &[Policy::TwoMTheta, Policy::TwoMThetaDefaults, Policy::Spr],
        SEEDS,
        run,
    )
    .try_into()
    .unwrap();
    let a = summarise("2Mθ", &two);
    let d = summarise("2Mθ with its defaults", &defaults);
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
    let beyond: Vec<&Run> = two.iter().filter(|r| r.cof.abs() > w).collect();
    let beyond_ok = beyond.iter().filter(|r| r.ok()).count();
    let claim = "section 5.1, Figure 2: two robots push a box straight without communicating";
    common::experiment(
        "2Mθ with the active first push (fine = true), 3 m push, centre of friction up to ±20 % of the face off",
        n,
        a.ok,
        &format!(
            "|heading change| ≤ 5° and |drift| ≤ 150 mm; mean |drift| {:.0} mm, max |heading| {:.1}°; beyond the pair's {w:.0} mm window {beyond_ok}/{} (asserted: 90 % overall, 75 % beyond the window, SPR's successes + a quarter of the trials)",
            a.mean_drift,
            a.max_heading,
            beyond.len()
        ),
        claim,
    );
    common::experiment(
        "2Mθ with its defaults (fine = false) on the same scenes",
        n,
        d.ok,
        &format!(
            "the same bounds; mean |drift| {:.0} mm, max |heading| {:.1}° (asserted: at least SPR's successes + an eighth of the trials)",
            d.mean_drift, d.max_heading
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
    // The bounds the rows of EXPERIMENTS.md state; the measured figures are in its rows.
    assert!(a.ok * 10 >= 9 * n, "2Mθ: {}/{n} succeeded", a.ok);
    assert!(
        4 * a.ok >= 4 * b.ok + n,
        "2Mθ {} vs SPR {} successes",
        a.ok,
        b.ok
    );
    assert!(
        8 * d.ok >= 8 * b.ok + n,
        "2Mθ with its defaults {} vs SPR {} successes",
        d.ok,
        b.ok
    );
    assert!(
        beyond_ok * 4 >= 3 * beyond.len(),
        "2Mθ beyond the pair's window: {beyond_ok}/{} succeeded",
        beyond.len()
    );
    assert!(
        2.0 * a.mean_heading <= b.mean_heading,
        "mean |heading change|: 2Mθ {:.2}°, SPR {:.2}°",
        a.mean_heading,
        b.mean_heading
    );
    assert!(
        2.0 * a.median_heading <= b.median_heading,
        "median |heading change|: 2Mθ {:.2}°, SPR {:.2}°",
        a.median_heading,
        b.median_heading
    );
    assert!(
        b.mean_drift >= 12.0 * a.mean_drift,
        "mean |drift|: 2Mθ {:.1} mm, SPR {:.1} mm",
        a.mean_drift,
        b.mean_drift
    );
}
