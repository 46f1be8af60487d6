//! `(seek)` with another robot in the way: a TOMMY stands still at the couch's long face, and a
//! second TOMMY, lost behind it at a seeded distance, offset and heading, runs one sonar search
//! with ASYNC-ONLINE's settings. The standing robot is the nearest thing in every seed; the couch
//! is 0.3 m farther, beside and behind it.
//!
//! Asserted, over seeds 0-19: the search touches the couch in at least 19 of 20 runs (95 %), and
//! does measurably better than the first version of the search (one stop, one of the echoes
//! within `spread` of the nearest at random: `scans` 1, no surface ever extended enough), which
//! touches the standing robot in at least 5 (the weakness the halt experiment of
//! tests/async_online.rs met) and the couch in at least 5 fewer runs.
//!
//! Rerun (a few seconds): `cargo test -p mobot-circuits --test seek -- --nocapture`;
//! `SEEK_TRACE=1` prints where each seeker ended. It writes no `EXPERIMENTS.md` row: the counts
//! are printed; earlier ones are in `docs/notes/circuits-history.md`.

mod common;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{AsyncOnlineParams, Rng, SeekParams, seek};
use mobot_sim::{COUCH_SIZE, Pose, ROBOT_DIAMETER, RobotSpec};

const R: f64 = ROBOT_DIAMETER / 2.0;
/// Simulated seconds allowed for one search (scan, turn, approach of at most a metre and a half).
const LIMIT: f64 = 25.0;

/// What one search ended touching.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Touched {
    Couch,
    Robot,
    Nothing,
}

/// The search as ASYNC-ONLINE runs it (its defaults).
fn protocol_search() -> SeekParams {
    AsyncOnlineParams::default().search()
}

/// The first version: one stop, the nearest echoes (no surface is ever extended enough).
fn first_search() -> SeekParams {
    SeekParams {
        scans: 1,
        extent: f32::INFINITY,
        ..protocol_search()
    }
}

/// Runs one search on the seeded scene; returns what the seeker touches at the end.
fn search(seed: u64, p: SeekParams) -> Touched {
    let mut pick = Rng::new(seed ^ 0x5EE6);
    let (mut run, couch) = common::couch_scene(seed, 25.0, 0.0);
    // The standing robot: at the long face (y = −hb), anywhere along its middle two thirds.
    let [a, b] = COUCH_SIZE;
    let (ha, hb) = (a / 2.0, b / 2.0);
    let bx = pick.uniform(-0.6, 0.6) as f64 * ha;
    let by = -hb - R - 0.01;
    let heading = |p: &mut Rng| (p.uniform(-180.0, 180.0) as f64).to_radians();
    let theta = heading(&mut pick);
    run.add_robot(
        "standing",
        &RobotSpec::tommy(),
        Pose {
            x: bx,
            y: by,
            theta,
        },
    )
    .unwrap();
    // The seeker: behind it, 0.45-0.8 m between their rims, up to 0.2 m to either side.
    let gap = pick.uniform(0.45, 0.8) as f64;
    let side = pick.uniform(-0.2, 0.2) as f64;
    let theta = heading(&mut pick);
    let (sx, sy) = (bx + side, by - 2.0 * R - gap);
    let seeker = run
        .add_robot(
            "seeker",
            &RobotSpec::tommy(),
            Pose {
                x: sx,
                y: sy,
                theta,
            },
        )
        .unwrap();
    let done = Rc::new(Cell::new(false));
    let flag = done.clone();
    run.spawn(seeker, move |r| async move {
        let mut rng = Rng::new(seed);
        seek(&r, &p, &mut rng).await?;
        flag.set(true);
        Ok::<(), mobot_core::MotionError<core::convert::Infallible>>(())
    })
    .unwrap();
    while !done.get() && run.world().time() < LIMIT {
        run.tick().unwrap();
    }
    let w = run.world();
    let s = w.pose(run.body(seeker).unwrap()).unwrap();
    if std::env::var("SEEK_TRACE").is_ok() {
        println!(
            "seed {seed}: seeker from ({sx:.2}, {sy:.2}) ends at ({:.2}, {:.2}, {:.0}°) at {:.1} s",
            s.x,
            s.y,
            s.theta.to_degrees(),
            w.time()
        );
    }
    let standing = w
        .pose(run.body(run.find("standing").unwrap()).unwrap())
        .unwrap();
    let c = w.pose(couch).unwrap();
    // Distance from the seeker's centre to the couch's outline (its frame), and to the robot.
    let (dx, dy) = (s.x - c.x, s.y - c.y);
    let (sn, cs) = c.theta.sin_cos();
    let (u, v) = (cs * dx + sn * dy, -sn * dx + cs * dy);
    let outside = ((u.abs() - ha).max(0.0)).hypot((v.abs() - hb).max(0.0));
    let to_robot = (s.x - standing.x).hypot(s.y - standing.y) - 2.0 * R;
    if outside <= R + 0.03 {
        Touched::Couch
    } else if to_robot <= 0.03 {
        Touched::Robot
    } else {
        Touched::Nothing
    }
}

/// Runs `f` over `seeds` on two threads, in seed order.
fn over_seeds(seeds: std::ops::Range<u64>, f: impl Fn(u64) -> Touched + Sync) -> Vec<Touched> {
    let seeds: Vec<u64> = seeds.collect();
    std::thread::scope(|s| {
        let hs: Vec<_> = seeds
            .chunks(seeds.len().div_ceil(2).max(1))
            .map(|chunk| {
                let f = &f;
                s.spawn(move || chunk.iter().map(|&seed| f(seed)).collect::<Vec<_>>())
            })
            .collect();
        hs.into_iter().flat_map(|h| h.join().unwrap()).collect()
    })
}

#[test]
fn the_search_finds_the_couch_not_the_robot_standing_in_front_of_it() {
    let count = |runs: &[Touched], t: Touched| runs.iter().filter(|&&x| x == t).count();
    let new = over_seeds(0..20, |seed| search(seed, protocol_search()));
    let old = over_seeds(0..20, |seed| search(seed, first_search()));
    for (seed, (n, o)) in new.iter().zip(&old).enumerate() {
        println!("seed {seed}: extended-surface search {n:?}, first search {o:?}");
    }
    let (found, old_found) = (count(&new, Touched::Couch), count(&old, Touched::Couch));
    let old_robot = count(&old, Touched::Robot);
    println!(
        "seek with a robot standing nearer: couch {found}/{} (robot {}), first search couch {old_found}/{} (robot {old_robot})",
        new.len(),
        count(&new, Touched::Robot),
        old.len()
    );
    assert!(
        found * 100 >= 95 * new.len(),
        "the search found the couch in {found}/{}: {new:?}",
        new.len()
    );
    assert!(
        old_robot >= 5 && found >= old_found + 5,
        "the scene does not tell the searches apart: first search {old:?}"
    );
}
