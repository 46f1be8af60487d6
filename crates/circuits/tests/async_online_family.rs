//! The ASYNC-ONLINE family (issue 15, part 2): the protocol beyond the couch it was tuned on.
//! Each draw is a box from the report's envelope at a random heading (long side 0.6-1.83 m, up
//! to six robot diameters; short side 0.4-1.2 m and no longer than the long one; 10-30 kg, up to
//! twice TOMMY; μ_s 0.3-0.5; the centre of friction up to 20 % of each side off the middle) and
//! two robots, each a TOMMY, a LILY or a CAMEL, at random contacts on its faces
//! (`async_scene`), every one running `async_online` with its defaults and its own seed.
//!
//! Success: the box turned clockwise (the protocol's sense) by at least [`GOAL_DEG`] within
//! [`LIMIT`] s (a run stops at the goal). Failures are listed by kind: turned the wrong way
//! (counter-clockwise at the end) or short (clockwise, less than the goal). Asserted: 90 %.
//! Beside it, the case the issue found: a file cabinet reoriented by a LILY and a CAMEL
//! (`a_lily_and_a_camel_reorient_the_file_cabinet`, 20 seeds), the same success, asserted 90 %.
//!
//! Rerun: `MOBOT_EXPERIMENTS=full cargo test -p mobot-circuits --test async_online_family --
//! --nocapture` (each run printed); without it, `scripts/test` runs the first 10 of each.

mod async_scene;
mod common;

use mobot_circuits::{AsyncOnlineParams, Rng};
use mobot_sim::{ObjectSpec, RobotSpec, STANDARD_GRAVITY, Shape};

/// Draws of the family.
const DRAWS: u64 = 40;
/// Simulated seconds each draw runs.
const LIMIT: f64 = 600.0;
/// The clockwise turn that counts as reoriented, degrees: half a revolution.
const GOAL_DEG: f64 = 180.0;

/// A draw: the box, its heading and the two robots.
struct Draw {
    object: ObjectSpec,
    heading: f64,
    robots: [RobotSpec; 2],
}

fn draw(pick: &mut Rng) -> Draw {
    let mut u = |a: f64, b: f64| pick.uniform(a as f32, b as f32) as f64;
    let long = u(0.6, 1.83);
    let short = u(0.4, long.min(1.2));
    let (mass, mu) = (u(10.0, 30.0), u(0.3, 0.5));
    let cof = [u(-0.2, 0.2) * long, u(-0.2, 0.2) * short];
    let heading = u(-180.0, 180.0).to_radians();
    let models = [RobotSpec::tommy(), RobotSpec::lily(), RobotSpec::camel()];
    let robots = [u(0.0, 3.0), u(0.0, 3.0)].map(|k| models[(k as usize).min(2)].clone());
    let mut object = ObjectSpec::new(
        Shape::Box {
            width: long,
            depth: short,
        },
        mass,
    );
    object.floor_friction = mu;
    object.cof_offset = cof;
    Draw {
        object,
        heading,
        robots,
    }
}

#[test]
fn async_online_on_boxes_and_pairs_from_the_envelope() {
    let n = common::seeds(DRAWS, 10);
    let runs = common::over_seeds(0..n, |seed| {
        let mut pick = Rng::new(seed ^ 0xA5_FA31);
        let d = draw(&mut pick);
        let setup = async_scene::Setup {
            object: &d.object,
            heading: d.heading,
            robots: &d.robots,
            retrack: AsyncOnlineParams::default().retrack,
        };
        async_scene::reorient(seed, &setup, &mut pick, LIMIT, Some(GOAL_DEG))
    });
    let wrong_way = |t: &async_scene::Turned| t.clockwise <= 0.0;
    let short = |t: &async_scene::Turned| t.clockwise > 0.0 && t.clockwise < GOAL_DEG;
    for (seed, t) in &runs {
        let d = draw(&mut Rng::new(seed ^ 0xA5_FA31));
        let size = d.object.shape.rectangle().unwrap();
        println!(
            "ASYNC family seed {seed:2}: {} + {}, box {:.2} × {:.2} m, {:.0} kg, {:.0} N of floor \
             friction, centre of friction ({:+.0}, {:+.0}) mm: turned {:+7.1}° clockwise in \
             {:3.0} s, centre at most {:.2} m from its start, {} spins found nothing{}",
            d.robots[0].model,
            d.robots[1].model,
            size[0],
            size[1],
            d.object.mass,
            d.object.floor_friction * d.object.mass * STANDARD_GRAVITY,
            d.object.cof_offset[0] * 1000.0,
            d.object.cof_offset[1] * 1000.0,
            t.clockwise,
            t.time,
            t.drift,
            t.missed_spins,
            if wrong_way(t) || short(t) {
                "  FAIL"
            } else {
                ""
            }
        );
    }
    let count =
        |f: &dyn Fn(&async_scene::Turned) -> bool| runs.iter().filter(|(_, t)| f(t)).count();
    let reached: Vec<f64> = runs
        .iter()
        .filter(|(_, t)| t.clockwise >= GOAL_DEG)
        .map(|(_, t)| t.time)
        .collect();
    let (n, ok) = (runs.len(), reached.len());
    let mean = reached.iter().sum::<f64>() / ok.max(1) as f64;
    let slowest = reached.iter().copied().fold(0.0, f64::max);
    let kinds = format!(
        "failures: {} turned the wrong way (counter-clockwise at the end), {} short (clockwise, \
         less than {GOAL_DEG}°)",
        count(&wrong_way),
        count(&short)
    );
    println!(
        "ASYNC family: {ok}/{n} succeed, in {mean:.0} s on average (slowest {slowest:.0} s); {kinds}"
    );
    common::experiment(
        "ASYNC-ONLINE family: boxes from the envelope (0.6-1.83 m, 10-30 kg, μ 0.3-0.5, centre of friction 20 % off), two robots each a TOMMY, LILY or CAMEL",
        n,
        ok,
        &format!(
            "turned ≥ {GOAL_DEG}° clockwise within {LIMIT} s, in {mean:.0} s on average (slowest {slowest:.0} s); {kinds} (asserted: 90 %)"
        ),
        "section 5.2: ASYNC-ONLINE reorients an object without communicating",
    );
    assert!(ok * 10 >= 9 * n, "ASYNC family: {ok}/{n} succeeded");
}

/// Runs of the file cabinet.
const CABINET_RUNS: u64 = 20;

/// The case the issue found: a file cabinet (`Shape::FileCabinet`, 460 × 710 mm) of a seeded
/// 20-30 kg at a seeded heading, reoriented by a LILY and a CAMEL together from random contacts.
/// Success as the family's; asserted: 90 %.
#[test]
fn a_lily_and_a_camel_reorient_the_file_cabinet() {
    let runs = common::over_seeds(0..common::seeds(CABINET_RUNS, 10), |seed| {
        let mut pick = Rng::new(seed ^ 0xCAB1);
        let mass = pick.uniform(20.0, 30.0) as f64;
        let heading = (pick.uniform(-180.0, 180.0) as f64).to_radians();
        let setup = async_scene::Setup {
            object: &ObjectSpec::new(Shape::FileCabinet, mass),
            heading,
            robots: &[RobotSpec::lily(), RobotSpec::camel()],
            retrack: AsyncOnlineParams::default().retrack,
        };
        async_scene::reorient(seed, &setup, &mut pick, LIMIT, Some(GOAL_DEG))
    });
    for (seed, t) in &runs {
        println!(
            "file cabinet, LILY + CAMEL, seed {seed:2}: turned {:+7.1}° clockwise in {:3.0} s, \
             centre at most {:.2} m from its start{}",
            t.clockwise,
            t.time,
            t.drift,
            if t.clockwise < GOAL_DEG { "  FAIL" } else { "" }
        );
    }
    let (n, ok) = (
        runs.len(),
        runs.iter().filter(|(_, t)| t.clockwise >= GOAL_DEG).count(),
    );
    let furthest = runs.iter().map(|(_, t)| t.drift).fold(0.0, f64::max);
    println!("file cabinet, LILY + CAMEL: {ok}/{n} turned it ≥ {GOAL_DEG}° clockwise in {LIMIT} s");
    common::experiment(
        "ASYNC-ONLINE, a file cabinet of 20-30 kg, a LILY and a CAMEL",
        n,
        ok,
        &format!(
            "turned ≥ {GOAL_DEG}° clockwise within {LIMIT} s; its centre at most {furthest:.1} m from its start (asserted: 90 %)"
        ),
        "section 7: the same protocol on different robots at once",
    );
    assert!(ok * 10 >= 9 * n, "file cabinet: {ok}/{n} succeeded");
}
