//! The 2Mθ family (issue 15, part 2): 2Mθ beyond the scene it was tuned on. Each draw is a box
//! from the report's envelope and a pair of pushers of mixed models (`two_m_scene::envelope`:
//! faces 0.9-1.83 m, 0.4-1.2 m deep, 10-30 kg, μ_s 0.3-0.5, the centre of friction up to 20 %
//! of the face and of the depth off the middle; each pusher a TOMMY, a LILY or a CAMEL, both
//! limited to the same 60-90 % of the floor friction). They start square against the rear face
//! a quarter of the face either side of its middle and run 2Mθ as the experiment does
//! (`fine = true`), each with its own force limit; nothing else is tuned per draw.
//!
//! Success is the experiment's: after 3 m the box has turned by at most 5° and drifted sideways
//! by at most 150 mm, within the experiment's time. Failures are listed by kind: stalled (short
//! of 3 m in time), turned (more than 5°), drifted (more than 150 mm). Asserted: 60 %, what
//! holds today; the stalls are the pair's pushes ending at the force limit in turn while the
//! box creeps (`EXPERIMENTS.md`; docs/notes/circuits-history.md, "The 2Mθ family").
//!
//! Rerun: `MOBOT_EXPERIMENTS=full cargo test -p mobot-circuits --test two_m_theta_family --
//! --nocapture` (40 draws, each printed); without it, `scripts/test` runs the first 12.

mod common;

mod two_m_scene;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{Rng, TwoMThetaParams, two_m_theta};

use two_m_scene::{Draw, MAX_DRIFT_MM, MAX_HEADING_DEG, Run, TRAVEL, all_runs, envelope};

/// Draws of the family.
const DRAWS: u64 = 40;

/// Draw `seed`: its box and pair.
fn draw(seed: u64) -> (Draw, Rng) {
    let mut pick = Rng::new(seed ^ 0x2_FA31);
    (envelope(&mut pick), pick)
}

/// Runs 2Mθ (`fine = true`) on draw `seed`.
fn run(seed: u64, _: ()) -> Run {
    let (d, mut pick) = draw(seed);
    let mut s = two_m_scene::scene_of(seed, &d, &mut pick);
    let shifts = Rc::new(Cell::new(0u32));
    for ((id, _), push) in s.robots.into_iter().zip(s.pushes) {
        let count = shifts.clone();
        s.run
            .spawn(id, move |r| async move {
                let p = TwoMThetaParams {
                    push,
                    fine: true,
                    ..TwoMThetaParams::default()
                };
                two_m_theta(&r, &p, |_| count.set(count.get() + 1)).await
            })
            .unwrap();
    }
    two_m_scene::push_straight(seed, s, &shifts, &Rc::new(Cell::new(0)))
}

#[test]
fn two_m_theta_on_boxes_and_pairs_from_the_envelope() {
    let [runs]: [Vec<Run>; 1] = all_runs(&[()], common::seeds(DRAWS, 12), run)
        .try_into()
        .unwrap();
    let stalled = |r: &Run| r.travel < TRAVEL && r.heading.abs() <= 60.0;
    let turned = |r: &Run| !stalled(r) && r.heading.abs() > MAX_HEADING_DEG;
    let drifted = |r: &Run| !stalled(r) && !turned(r) && r.drift.abs() > MAX_DRIFT_MM;
    for r in &runs {
        let (d, _) = draw(r.seed);
        println!(
            "2Mθ family seed {:2}: {} + {}, face {:.2} m, depth {:.2} m, {:.0} kg, {:.0} N of floor \
             friction, {:.0} N each, centre of friction ({:+.0}, {:+.0}) mm",
            r.seed,
            d.models[0].model,
            d.models[1].model,
            d.face,
            d.depth,
            d.mass,
            d.friction(),
            d.force,
            d.cof[0] * 1000.0,
            d.cof[1] * 1000.0
        );
    }
    two_m_scene::print_runs("2Mθ family", &runs);
    let count = |f: &dyn Fn(&Run) -> bool| runs.iter().filter(|r| f(r)).count();
    let (n, ok) = (runs.len(), count(&|r: &Run| r.ok()));
    let kinds = format!(
        "failures: {} stalled (short of {TRAVEL} m in time), {} turned (more than \
         {MAX_HEADING_DEG}°), {} drifted (more than {MAX_DRIFT_MM} mm sideways)",
        count(&stalled),
        count(&turned),
        count(&drifted)
    );
    // Each pusher's limit over the floor friction, on average over the stalled runs and the
    // successful ones (measured, not asserted).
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
    let kinds = format!(
        "{kinds}; each pusher's limit is {:.2} of the floor friction on average in the stalled runs, {:.2} in the successful ones",
        ratio(&stalled),
        ratio(&|r: &Run| r.ok())
    );
    println!("2Mθ family: {ok}/{n} succeed; {kinds}");
    common::experiment(
        "2Mθ family: boxes from the envelope (faces 0.9-1.83 m, 10-30 kg, μ 0.3-0.5, centre of friction 20 % off), TOMMY/LILY/CAMEL pairs each limited to 60-90 % of the floor friction",
        n,
        ok,
        &format!(
            "3 m, |heading change| ≤ 5°, |drift| ≤ 150 mm; {kinds} (asserted: 60 %; the issue's 90 % is not met)"
        ),
        "section 5.1: two robots push a box straight without communicating",
    );
    assert!(ok * 10 >= 6 * n, "2Mθ family: {ok}/{n} succeeded");
}
