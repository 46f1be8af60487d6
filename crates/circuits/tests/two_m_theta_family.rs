//! The 2Mθ family (issue 15, part 2): 2Mθ beyond the scene it was tuned on. Each draw is a box
//! from the report's envelope and a pair of pushers of mixed models (`two_m_scene::envelope`:
//! faces 0.9-1.83 m, 0.4-1.2 m deep, 10-30 kg, μ_s 0.3-0.5, the centre of friction up to 20 %
//! of the face and of the depth off the middle; each pusher a TOMMY, a LILY or a CAMEL, both
//! limited to the same 60-90 % of the floor friction). They start square against the rear face
//! a quarter of the face either side of its middle and run 2Mθ as the experiment does
//! (`fine = true`), each with its own force limit; nothing else is tuned per draw. The same
//! draws run again with each robot's default push (180 torque units, 162-225 N by model), with
//! which either robot could move the box alone. That breaks 2Mθ's premise (a robot pushing
//! while its partner steps cannot move the box, see the protocol's docs): it shows what the
//! protocol does outside it.
//!
//! Success is the experiment's: after 3 m the box has turned by at most 5° and drifted sideways
//! by at most 150 mm, within the experiment's time. Failures are listed by kind: stalled (short
//! of 3 m in time), turned (more than 5°), drifted (more than 150 mm). Asserted, what holds
//! today: 80 % force-limited (the remaining failures are mostly stalls: the pair's pushes out of
//! step, which the protocol's random wait after a stall settles only in most draws;
//! docs/notes/circuits-history.md, "The 2Mθ family") and 70 % at the defaults (the box turns
//! while one robot steps and the other pushes it alone).
//!
//! Rerun: `MOBOT_EXPERIMENTS=full cargo test -p mobot-circuits --test two_m_theta_family --
//! --nocapture` (40 draws, each printed); without it, `scripts/test` runs the first 12.

mod common;

mod two_m_scene;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{PushParams, Rng, TwoMThetaParams, two_m_theta};
use mobot_sim::programs::robot_seed;

use two_m_scene::{Draw, MAX_DRIFT_MM, MAX_HEADING_DEG, Run, TRAVEL, all_runs, envelope};

/// Draws of the family.
const DRAWS: u64 = 40;

/// Draw `seed`: its box and pair.
fn draw(seed: u64) -> (Draw, Rng) {
    let mut pick = Rng::new(seed ^ 0x2_FA31);
    (envelope(&mut pick), pick)
}

/// How hard the pair pushes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Force {
    /// Each limited to the draw's 60-90 % of the floor friction: neither moves the box alone.
    Limited,
    /// Each robot's default push (180 torque units: 162-225 N): either could move it alone.
    Defaults,
}

/// Runs 2Mθ (`fine = true`) on draw `seed`.
fn run(seed: u64, force: Force) -> Run {
    let (d, mut pick) = draw(seed);
    let mut s = two_m_scene::scene_of(seed, &d, &mut pick);
    let shifts = Rc::new(Cell::new(0u32));
    let pushes = match force {
        Force::Limited => s.pushes,
        Force::Defaults => [PushParams::default(); 2],
    };
    for (i, ((id, _), push)) in s.robots.into_iter().zip(pushes).enumerate() {
        let count = shifts.clone();
        s.run
            .spawn(id, move |r| async move {
                let p = TwoMThetaParams {
                    push,
                    fine: true,
                    seed: robot_seed(seed, i),
                    ..TwoMThetaParams::default()
                };
                two_m_theta(&r, &p, |_| count.set(count.get() + 1)).await
            })
            .unwrap();
    }
    two_m_scene::push_straight(seed, s, &shifts, &Rc::new(Cell::new(0)))
}

/// Prints every run of `runs` and returns how many succeeded and the failures by kind.
fn summarise(label: &str, runs: &[Run], force: Force) -> (usize, String) {
    let stalled = |r: &Run| r.travel < TRAVEL && r.heading.abs() <= 60.0;
    let turned = |r: &Run| !stalled(r) && r.heading.abs() > MAX_HEADING_DEG;
    let drifted = |r: &Run| !stalled(r) && !turned(r) && r.drift.abs() > MAX_DRIFT_MM;
    for r in runs {
        let (d, _) = draw(r.seed);
        let each = match force {
            Force::Limited => format!("{:.0} N each", d.force),
            Force::Defaults => "the defaults".to_string(),
        };
        println!(
            "{label} seed {:2}: {} + {}, face {:.2} m, depth {:.2} m, {:.0} kg, {:.0} N of floor \
             friction, {each}, centre of friction ({:+.0}, {:+.0}) mm",
            r.seed,
            d.models[0].model,
            d.models[1].model,
            d.face,
            d.depth,
            d.mass,
            d.friction(),
            d.cof[0] * 1000.0,
            d.cof[1] * 1000.0
        );
    }
    two_m_scene::print_runs(label, runs);
    let count = |f: &dyn Fn(&Run) -> bool| runs.iter().filter(|r| f(r)).count();
    let ok = count(&|r: &Run| r.ok());
    let mut kinds = format!(
        "failures: {} stalled (short of {TRAVEL} m in time), {} turned (more than \
         {MAX_HEADING_DEG}°), {} drifted (more than {MAX_DRIFT_MM} mm sideways)",
        count(&stalled),
        count(&turned),
        count(&drifted)
    );
    if force == Force::Limited {
        // Each pusher's limit over the floor friction, on average over the stalled runs and
        // the successful ones (measured, not asserted).
        let ratio = |f: &dyn Fn(&Run) -> bool| {
            let rs: Vec<f64> = runs
                .iter()
                .filter(|r| f(r))
                .map(|r| {
                    let (d, _) = draw(r.seed);
                    d.force / d.friction()
                })
                .collect();
            rs.iter().sum::<f64>() / rs.len().max(1) as f64
        };
        kinds += &format!(
            "; each pusher's limit is {:.2} of the floor friction on average in the stalled runs, {:.2} in the successful ones",
            ratio(&stalled),
            ratio(&|r: &Run| r.ok())
        );
    }
    println!("{label}: {ok}/{} succeed; {kinds}", runs.len());
    (ok, kinds)
}

#[test]
fn two_m_theta_on_boxes_and_pairs_from_the_envelope() {
    let [limited, defaults]: [Vec<Run>; 2] = all_runs(
        &[Force::Limited, Force::Defaults],
        common::seeds(DRAWS, 12),
        run,
    )
    .try_into()
    .unwrap();
    let n = limited.len();
    let (ok_limited, kinds) = summarise("2Mθ family", &limited, Force::Limited);
    let claim = "section 5.1: two robots push a box straight without communicating";
    common::experiment(
        "2Mθ family: boxes from the envelope (faces 0.9-1.83 m, 10-30 kg, μ 0.3-0.5, centre of friction 20 % off), TOMMY/LILY/CAMEL pairs each limited to 60-90 % of the floor friction",
        n,
        ok_limited,
        &format!(
            "3 m, |heading change| ≤ 5°, |drift| ≤ 150 mm; {kinds} (asserted: 80 %; the issue's 90 % is not met)"
        ),
        claim,
    );
    let (ok_defaults, kinds) = summarise("2Mθ family at the defaults", &defaults, Force::Defaults);
    common::experiment(
        "2Mθ family, the same draws with each robot's default push (162-225 N: either could move the box alone)",
        n,
        ok_defaults,
        &format!(
            "the same bounds; {kinds} (asserted: 70 %: a lone pusher turns the box while its partner steps)"
        ),
        claim,
    );
    assert!(
        ok_limited * 10 >= 8 * n,
        "2Mθ family: {ok_limited}/{n} succeeded"
    );
    assert!(
        ok_defaults * 10 >= 7 * n,
        "2Mθ family at the defaults: {ok_defaults}/{n} succeeded"
    );
}
