//! Portability (report section 7): the same circuit code on TOMMY, LILY and CAMEL, each reading
//! its own bumper geometry from the bus, with the success rate per model. CAMEL's flat blade
//! gets transformed circuits, chosen by the bus's `BumperShape`: align's front pair is the
//! blade's end pair and every turn runs with a gentle forward press (see `align`'s module docs);
//! push-track makes its turn to the pushing angle off the face (back off ; rotate ; approach) and
//! pushes at no less than its leading end switch's bearing plus a margin, 39.9° instead of 35°
//! (see `push_track`'s module docs). Every run is seeded and deterministic.
//!
//! - align (`align_runs_on_every_model`, seeds 0-19): an approach from up to ±60° off a heavy
//!   box's normal; success is a final |θ| within the angle at which the pair it squares on can
//!   both be closed (2.98°, atan(δ/w)). Asserted: at least 95 % on each model.
//! - push-track (`push_track_runs_on_every_model`, seeds 0-19): from up to ±300 mm along a 20 kg
//!   box's 1200 mm face; success is a contact break at the face's left end with the box turned
//!   clockwise. Asserted: at least 95 % on each model.
//! - ASYNC-ONLINE (`async_online_turns_the_couch_clockwise_on_two_camels_too`, seeds 0-19, 300 s):
//!   tests/async_online.rs's couch with two TOMMYs holding the heading (`retrack = 0`), two
//!   TOMMYs with the default (tracking the face) and two CAMELs. Asserted: on each, at least 90 %
//!   of the runs turn the couch clockwise and at least 90 % (TOMMY) or 60 % (CAMEL) by a quarter
//!   turn or more; two CAMELs turn it at least 0.2 as far as two TOMMYs holding the heading, on
//!   average.
//!   A blade cannot track the face: pushing at an angle it touches with its end switch only,
//!   whose bearing is the same whatever the face's angle, so CAMEL's runs are the held heading's
//!   either way, and the ratio to TOMMYs tracking the face is printed, not asserted. On CAMEL the
//!   protocol uses `push_track_sensing` for the blade's transformed turn, the search by touch
//!   after a missed spin (`seek_toward` on a bus without sonar: `touch_search`, toward where the
//!   robot last pushed) and graze's blade reading of a recontact (`graze::off_normal`).
//!
//! Rerun: `cargo test -p mobot-circuits --test portability -- --nocapture` (every seed: CAMEL's
//! ASYNC-ONLINE is at its bounds, so a subset would not hold them). What was tried for
//! CAMEL, and what it measured, is in `docs/notes/circuits-history.md`.
//! The figures are in `EXPERIMENTS.md`; the assertions below are the claims its rows state.

mod async_scene;
mod common;

use mobot_circuits::{AlignParams, Aligned, PushTrackParams, Rng, Tracked, align, push_track};
use mobot_sim::{Chassis, ObjectSpec, Pose, RobotSpec, Shape, ring_align_angle};

/// How far the robot's outline reaches from its centre, metres.
fn reach(spec: &RobotSpec) -> f64 {
    match spec.chassis {
        Chassis::Disc { radius } => radius,
        Chassis::Rectangle { length, width } => (length / 2.0).hypot(width / 2.0),
    }
}

/// The largest |θ| at which the pair the circuit squares on can both be closed, radians: the
/// ring's front pair (`ring_align_angle`), or a blade's end pair `w` apart, atan(δ/w).
fn align_bound(spec: &RobotSpec) -> f64 {
    let travel = spec.switches[0].travel;
    match spec.chassis {
        Chassis::Disc { radius } => ring_align_angle(radius, spec.switches.len(), travel),
        Chassis::Rectangle { .. } => {
            let ys = spec.switches.iter().map(|s| s.base[1]);
            let w = ys.clone().fold(f64::NEG_INFINITY, f64::max) - ys.fold(f64::INFINITY, f64::min);
            (travel / w).atan()
        }
    }
}

/// One approach from up to ±60° off the normal of a heavy box's face at x = 0.5 m; returns
/// whether it ended square and the final relative heading, degrees.
fn align_once(spec: &RobotSpec, seed: u64) -> (Option<Aligned>, f64, f64) {
    let mut pick = Rng::new(seed ^ 0xA11E);
    let theta0 = pick.uniform(-60.0, 60.0) as f64;
    let offset = pick.uniform(-0.3, 0.3) as f64;
    let (mut run, face, id) = common::fixed_face(
        seed,
        spec,
        Pose {
            x: common::FIXED_FACE_X - 0.3 - reach(spec),
            y: offset,
            theta: theta0.to_radians(),
        },
    );
    let outcome = common::spawn_keeping(&mut run, id, move |r| async move {
        let mut rng = Rng::new(seed);
        align(&r, &AlignParams::default(), &mut rng).await
    });
    run.run_for(60.0).unwrap();
    let body = run.body(id).unwrap();
    let heading = run.world().pose(body).unwrap().theta - run.world().pose(face).unwrap().theta;
    let final_theta = mobot_circuits::contact::wrap(heading.to_degrees() as f32) as f64;
    (outcome.get(), theta0, final_theta)
}

#[test]
fn align_runs_on_every_model() {
    let models = [RobotSpec::tommy(), RobotSpec::lily(), RobotSpec::camel()];
    let seeds = 20u64;
    let mut rates = Vec::new();
    for spec in &models {
        // Both end switches of the pair the circuit squares on closed ⇒ |θ| ≤ atan(δ/w).
        let bound = align_bound(spec).to_degrees();
        let runs: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..seeds)
                .map(|seed| s.spawn(move || align_once(spec, seed)))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let ok = runs
            .iter()
            .filter(|(o, _, th)| matches!(o, Some(Aligned::Square { .. })) && th.abs() <= bound)
            .count();
        for (o, t0, th) in &runs {
            println!("{}: from {t0:+6.1}°: {o:?}, final {th:+.2}°", spec.model);
        }
        println!("align on {}: {ok}/{seeds} within ±{bound:.2}°", spec.model);
        common::experiment(
            &format!("portability: align on {}", spec.model),
            seeds as usize,
            ok,
            &format!("final |θ| ≤ {bound:.2}°"),
            "section 7: the same circuits on TOMMY, LILY and CAMEL (CAMEL transformed for its blade)",
        );
        rates.push((spec.model, ok));
    }
    for (model, ok) in rates {
        assert!(
            ok as u64 * 100 >= 95 * seeds,
            "{model}: {ok}/{seeds} aligned"
        );
    }
}

/// Push-track on a 20 kg, 1200 mm face from ±300 mm along it: whether it ended by breaking
/// contact near the face's left end and turned the box clockwise (the report's Figure 6a).
fn push_track_once(spec: &RobotSpec, seed: u64) -> (Option<Tracked>, f64, f64) {
    let (depth, face) = (0.6, 1.2);
    let mut pick = Rng::new(seed ^ 0x7EAC);
    let start = pick.uniform(-0.3, 0.3) as f64;
    let (mut run, boxed, id) = common::box_and_robot(
        seed,
        [depth, face],
        20.0,
        Pose::default(),
        spec,
        Pose {
            x: -depth / 2.0 - spec.chassis.front() - 0.002,
            y: start,
            theta: 0.0,
        },
    );
    let end = common::spawn_keeping(&mut run, id, move |r| async move {
        let mut rng = Rng::new(seed);
        push_track(&r, &PushTrackParams::default(), &mut rng).await
    });
    run.run_for(60.0).unwrap();
    let w = run.world();
    let (b, p) = (
        w.pose(boxed).unwrap(),
        w.pose(run.body(id).unwrap()).unwrap(),
    );
    let along = -b.theta.sin() * (p.x - b.x) + b.theta.cos() * (p.y - b.y);
    (end.get(), along, w.turned(boxed).unwrap().to_degrees())
}

/// Push-track on every model with the same specification. CAMEL runs the transformed circuit
/// (`push_track`'s module docs: the turn to the pushing angle made off the face, and the angle
/// at least the leading end's bearing): without it, one corner dug in and the robot pushed
/// straight on.
#[test]
fn push_track_runs_on_every_model() {
    let models = [RobotSpec::tommy(), RobotSpec::lily(), RobotSpec::camel()];
    let seeds = 20u64;
    let mut rates = Vec::new();
    for spec in &models {
        let runs: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..seeds)
                .map(|seed| s.spawn(move || push_track_once(spec, seed)))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        // The break comes as the bumper leaves the face's corner: the centre is then within
        // the robot's reach of the end.
        let ok = runs
            .iter()
            .filter(|(end, along, turned)| {
                *end == Some(Tracked::ContactBreak) && *along > 0.6 - reach(spec) && *turned < -1.0
            })
            .count();
        for (end, along, turned) in &runs {
            println!(
                "{}: {end:?} at {along:+.3} m, box turned {turned:+.1}°",
                spec.model
            );
        }
        println!(
            "push-track on {}: {ok}/{seeds} slid to the left end and turned the box clockwise",
            spec.model
        );
        common::experiment(
            &format!("portability: push-track on {}", spec.model),
            seeds as usize,
            ok,
            "slid to the face's end and turned the box clockwise",
            "section 7: the same circuits on every robot (CAMEL transformed for its blade)",
        );
        rates.push((spec.model, ok));
    }
    for (model, ok) in rates {
        assert!(ok as u64 * 100 >= 95 * seeds, "{model}: {ok}/{seeds}");
    }
}

/// ASYNC-ONLINE's scene (`tests/async_online.rs`) with two robots of `spec`: a couch of 20-30 kg
/// at a seeded heading, the robots at seeded contacts on its faces (`async_scene`). Runs the
/// protocol for `limit` s.
fn couch_once(spec: &RobotSpec, retrack: f32, seed: u64, limit: f64) -> async_scene::Turned {
    let mut pick = Rng::new(seed ^ 0xA5_0411);
    let mass = pick.uniform(20.0, 30.0) as f64;
    let heading = (pick.uniform(-180.0, 180.0) as f64).to_radians();
    let couch = ObjectSpec::new(Shape::Couch, mass);
    let setup = async_scene::Setup {
        object: &couch,
        heading,
        robots: &[spec.clone(), spec.clone()],
        retrack,
    };
    async_scene::reorient(seed, &setup, &mut pick, limit, None)
}

/// A turn that counts as reorienting the couch in 300 s, degrees.
const QUARTER_TURN: f64 = 90.0;

/// Runs of each model in the ASYNC-ONLINE comparison (seeds 0 to `COUCH_RUNS` - 1).
const COUCH_RUNS: u64 = 20;

/// ASYNC-ONLINE on two CAMELs, seeds 0-19, 300 s, beside two TOMMYs in the same scene: the same
/// protocol turns the couch clockwise on both models in at least 90 % of the runs, by a quarter
/// turn or more in at least 90 % on TOMMY and 60 % on CAMEL, and two CAMELs
/// turn it at least a fifth as far as two TOMMYs on average with the report's held heading. The
/// default tracks the face, which a blade cannot (see the module docs): against TOMMYs doing so
/// the ratio is printed, not asserted.
#[test]
fn async_online_turns_the_couch_clockwise_on_two_camels_too() {
    let limit = 300.0;
    let mut means = Vec::new();
    let default = mobot_circuits::AsyncOnlineParams::default().retrack;
    for (spec, retrack, how) in [
        (RobotSpec::tommy(), 0.0, " holding the heading"),
        (RobotSpec::tommy(), default, ""),
        (RobotSpec::camel(), default, ""),
    ] {
        let runs = common::over_seeds(0..COUCH_RUNS, |seed| {
            couch_once(&spec, retrack, seed, limit)
        });
        for (seed, t) in &runs {
            println!(
                "{}{how} seed {seed}: couch turned {:+.1}° clockwise, {} spins found nothing",
                spec.model, t.clockwise, t.missed_spins
            );
        }
        let clockwise = runs.iter().filter(|(_, t)| t.clockwise > 0.0).count();
        let far = runs
            .iter()
            .filter(|(_, t)| t.clockwise >= QUARTER_TURN)
            .count();
        let n = runs.len();
        let [at_all, quarter] = [0.9, if spec.model == "CAMEL" { 0.6 } else { 0.9 }]
            .map(|rate| (rate * n as f64).round() as usize);
        let mean = runs.iter().map(|(_, t)| t.clockwise).sum::<f64>() / n as f64;
        println!(
            "ASYNC-ONLINE, two {}s{how}, {limit} s: {clockwise}/{} turned the couch clockwise, mean {mean:.1}° ({:.2}°/s)",
            spec.model,
            runs.len(),
            mean / limit
        );
        common::experiment(
            &format!(
                "portability: ASYNC-ONLINE on two {}s{how}, 300 s",
                spec.model
            ),
            runs.len(),
            far,
            &format!(
                "turned the couch ≥ {QUARTER_TURN}° clockwise (asserted: {quarter} in {n}; {clockwise}/{n} clockwise at all); mean {mean:.0}° ({:.2}°/s)",
                mean / limit
            ),
            "section 7: the same protocol on every robot (CAMEL's push-track transformed for its blade)",
        );
        assert!(
            clockwise >= at_all,
            "ASYNC-ONLINE on two {}s{how} turned the couch clockwise in only {clockwise}/{n} runs",
            spec.model
        );
        assert!(
            far >= quarter,
            "ASYNC-ONLINE on two {}s{how} turned the couch {QUARTER_TURN}° in only {far}/{n} runs",
            spec.model
        );
        means.push(mean);
    }
    let [held, tommy, camel] = [means[0], means[1], means[2]];
    println!(
        "ASYNC-ONLINE, two CAMELs against two TOMMYs: mean turn {camel:.0}° / {tommy:.0}° = {:.2}; against TOMMYs holding the heading {camel:.0}° / {held:.0}° = {:.2}",
        camel / tommy,
        camel / held
    );
    assert!(
        camel >= 0.2 * held,
        "two CAMELs turned the couch only {:.2} times as far as two TOMMYs holding the heading",
        camel / held
    );
}
