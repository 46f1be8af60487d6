//! `(seek)` on a robot without sonar (`touch_search`): a CAMEL pushes at the couch's long face
//! near its end (heading 40-75° off the normal toward the slide side, its blade's leading end
//! 2 mm off the face), notes the contact as ASYNC-ONLINE does (`LastContact::new` from its
//! odometry), and then wanders off as after a missed spin: backs off 0.3 m, turns a seeded
//! angle, and drives 0.3-0.9 m (stopping if it bumps into the couch). Then one search with
//! ASYNC-ONLINE's settings (`seek_toward`, which on a bus without sonar searches by touch).
//!
//! Asserted, over seeds 0-19: the search touches the couch in at least 18 of 20 runs, and in at
//! least 5 more than what a CAMEL did before it (the sonar search reads nothing, and the
//! protocol's next move, align's approach, drives straight on up to 1.5 m). The couch stands
//! still here; in the protocol it turns on under the other robot's pushes while the robot goes
//! round, which is why the search aims well inside it.
//!
//! Rerun (a few seconds): `cargo test -p mobot-circuits --test touch_search -- --nocapture`. It
//! writes no `EXPERIMENTS.md` row: the counts are printed; earlier ones are in
//! `docs/notes/circuits-history.md`.

mod common;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{AsyncOnlineParams, LastContact, Rng, Slide, approach, seek, seek_toward};
use mobot_core::bus::Direction;
use mobot_sim::{COUCH_SIZE, Pose, RobotSpec};

/// Simulated seconds allowed for the wander and one search.
const LIMIT: f64 = 120.0;

/// The two searches compared.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Search {
    /// `seek_toward` with the last contact: by touch on CAMEL.
    ByTouch,
    /// Before it: the sonar search (nothing to read) and then align's approach straight on.
    Before,
}

/// One seeded run; returns whether the search ended touching the couch, and the seeker's
/// distance from the couch's outline at the end, metres.
fn lost_and_found(seed: u64, search: Search) -> (bool, f64) {
    let mut pick = Rng::new(seed ^ 0x70C4);
    let (mut run, couch) = common::couch_scene(seed, 25.0, 0.0);
    let [a, b] = COUCH_SIZE;
    let (ha, hb) = (a / 2.0, b / 2.0);
    // At the long face y = −hb, facing it (+y) turned `off` counter-clockwise: sliding left,
    // toward the face's end at x = −ha, 0.15-0.45 m short of it.
    let off = pick.uniform(40.0, 75.0) as f64;
    let theta = (90.0 + off).to_radians();
    let x = -ha + pick.uniform(0.15, 0.45) as f64;
    let spec = RobotSpec::camel();
    let (length, width) = match spec.chassis {
        mobot_sim::Chassis::Rectangle { length, width } => (length, width),
        _ => unreachable!("CAMEL is a rectangle"),
    };
    // The outline's highest corner 2 mm below the face.
    let reach = [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
        .iter()
        .map(|(u, v)| u * length / 2.0 * theta.sin() + v * width / 2.0 * theta.cos())
        .fold(f64::NEG_INFINITY, f64::max);
    let id = run
        .add_robot(
            "camel",
            &spec,
            Pose {
                x,
                y: -hb - reach - 0.002,
                theta,
            },
        )
        .unwrap();
    let wander_turn = pick.uniform(-180.0, 180.0);
    let wander = pick.uniform(300.0, 900.0);
    let found = Rc::new(Cell::new(None));
    let slot = found.clone();
    run.spawn(id, move |r| async move {
        let p = AsyncOnlineParams::default();
        let last = LastContact::new(r.odometry()?, off as f32, Slide::Left);
        // Lost: back off, turn, and drive off (a bump into the couch ends the move).
        r.tolerate_impediments(r.translate().by(300.0).dir(Direction::Reverse).vel(120.0))
            .await?;
        r.tolerate_impediments(r.rotate().by(wander_turn).vel(90.0))
            .await?;
        r.tolerate_impediments(
            r.translate()
                .by(wander)
                .vel(120.0)
                .until(|s| !s.bumpers.is_empty()),
        )
        .await?;
        let mut rng = Rng::new(seed);
        let touched = match search {
            Search::ByTouch => seek_toward(&r, &p.search(), Some(&last), &mut rng).await?,
            Search::Before => {
                seek(&r, &p.search(), &mut rng).await? || approach(&r, &p.track.align).await?
            }
        };
        slot.set(Some(touched));
        Ok::<(), mobot_core::MotionError<core::convert::Infallible>>(())
    })
    .unwrap();
    while found.get().is_none() && run.world().time() < LIMIT {
        run.tick().unwrap();
    }
    let w = run.world();
    let (s, c) = (
        w.pose(run.body(id).unwrap()).unwrap(),
        w.pose(couch).unwrap(),
    );
    let (dx, dy) = (s.x - c.x, s.y - c.y);
    let (sn, cs) = c.theta.sin_cos();
    let (u, v) = (cs * dx + sn * dy, -sn * dx + cs * dy);
    let outside = ((u.abs() - ha).max(0.0)).hypot((v.abs() - hb).max(0.0));
    (found.get() == Some(true), outside)
}

/// Runs `search` over seeds 0-19 on two threads, in seed order.
fn over_seeds(search: Search) -> Vec<(bool, f64)> {
    let seeds: Vec<u64> = (0..20).collect();
    std::thread::scope(|s| {
        let hs: Vec<_> = seeds
            .chunks(10)
            .map(|chunk| {
                s.spawn(move || {
                    chunk
                        .iter()
                        .map(|&seed| lost_and_found(seed, search))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        hs.into_iter().flat_map(|h| h.join().unwrap()).collect()
    })
}

#[test]
fn a_camel_that_lost_the_couch_finds_it_again_by_touch() {
    let by_touch = over_seeds(Search::ByTouch);
    let before = over_seeds(Search::Before);
    for (seed, (n, o)) in by_touch.iter().zip(&before).enumerate() {
        println!(
            "seed {seed}: by touch {} ({:.2} m off), before {} ({:.2} m off)",
            n.0, n.1, o.0, o.1
        );
    }
    let count = |runs: &[(bool, f64)]| runs.iter().filter(|(t, _)| *t).count();
    let (found, old) = (count(&by_touch), count(&before));
    println!("lost CAMEL: by touch {found}/20 touched the couch, before {old}/20");
    assert!(
        found >= 18,
        "the search by touch found the couch in {found}/20"
    );
    assert!(
        found >= old + 5,
        "the scene does not tell the searches apart: before {old}/20"
    );
}
