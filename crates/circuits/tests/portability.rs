//! Portability (report section 7): the same circuit code on TOMMY, LILY and CAMEL, each reading
//! its own bumper geometry from the bus, with the success rate per model. CAMEL's flat blade
//! gets transformed circuits, chosen by the bus's `BumperShape`: align's front pair is the
//! blade's end pair and every turn runs with a gentle forward press (see `align`'s module docs);
//! push-track makes its turn to the pushing angle off the face (back off ; rotate ; approach) and
//! pushes at no less than its leading end switch's bearing plus a margin, 39.9° instead of 35°
//! (see `push_track`'s module docs).
//!
//! Measured (2026-12-12, seeds 0-19, deterministic):
//!
//! - align, final |θ| within atan(δ/w) = 2.98°: TOMMY 20/20, LILY 20/20, CAMEL 19/20 (the one
//!   failure approached from −58.8° and gave up after every reacquire);
//! - push-track, contact break at the face's left end with the box turned clockwise: TOMMY
//!   20/20, LILY 20/20, CAMEL 20/20 (box turned 24-38° clockwise). Before the transformation
//!   CAMEL managed 2/20 (its turn in place stalled against the box and it pushed straight on;
//!   measured before mobot-sim's tread scrub held its heading against contact torques); with
//!   the turn made off the face but at the ring's 35°, 18/20; at 39.9° but turning in place,
//!   8/20.
//! - ASYNC-ONLINE, two robots on the couch, seeds 0-9, 300 s
//!   (`async_online_turns_the_couch_clockwise_on_two_camels_too`, about a minute and a half;
//!   asserts at least 9/10 clockwise on each model and CAMEL's mean turn at least 0.2 of TOMMY's
//!   with the report's held heading): two TOMMYs holding the heading (`retrack = 0`) 10/10 turned
//!   it clockwise, mean 437° (1.46°/s; 260-574°), 0-5 spins per run finding nothing; with the
//!   default, tracking the face, 10/10, mean 946° (3.15°/s). A blade cannot track the face: pushing
//!   at an angle it touches with its end switch only, whose bearing is the same whatever the face's
//!   angle, so CAMEL's runs are the held heading's either way (mean 141° before and after tracking
//!   became the default), and against TOMMYs tracking the face two CAMELs turn it **0.15** as far.
//!   Two CAMELs, with `push_track_sensing` making the blade's transformed turn, the search by touch
//!   after a missed spin (`seek_toward` on a bus without sonar: `touch_search`, toward where the
//!   robot last pushed) and graze's blade reading of a recontact (`graze::off_normal`): 10/10
//!   clockwise, mean 141° (0.47°/s; 21-261°), 1-4 spins a run finding nothing: **0.32 of two
//!   TOMMYs' turn holding the heading**. Without the search by touch 63°; without the graze reading
//!   133° (its part is within the seed-to-seed spread); before both, 68° (0.16 of TOMMY's; 6-14
//!   spins a run finding nothing). Still not comparable to TOMMY's. Of CAMEL's program time, 28%
//!   goes to aligns that fail (`AsyncStep::Unaligned`): with the blade's end hanging past a corner
//!   of the couch (a ring's rim still meets the face there, a blade's far end never does), or lost,
//!   and align's reacquire approaches (1.5 m) take the robot further off, several metres in some
//!   runs; 16% to searches by touch that miss and 10% to spins that miss, the couch having turned
//!   on under the other robot since the last contact. A spin that sidestepped toward the face's
//!   middle when only the blade's half away from the corner touched did worse (92°; the other way
//!   round 115°), and so did a spin assuming the face had turned under the blade to 75° off the
//!   normal, as it does under a ring (57°, with the sidestep; three runs turned the couch the wrong
//!   way), and so did a blade's spin clearing 150 mm further (92°, three runs the wrong way) or 100
//!   mm less (55°), and the search by touch aiming deeper (800 mm along the normal, 500 back: 123°)
//!   or shallower (500, 300: 113°): none of them is here. With ten seeds the mean moves by a few
//!   tens of degrees from one variant to the next, so only the search by touch stands clear of the
//!   spread.
//!
//! Rerun: `cargo test -p mobot-circuits --test portability -- --nocapture`.

mod common;

use mobot_circuits::{AlignParams, Aligned, PushTrackParams, Rng, Tracked, align, push_track};
use mobot_sim::{Chassis, Pose, RobotSpec, ring_align_angle};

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
/// at least the leading end's bearing): before it, one corner dug in and 2/20 runs slid to the
/// end.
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
/// at a seeded heading, the robots at seeded contacts on its faces (at least half a robot's
/// width from a corner and 610 mm apart), their outlines 2 mm off, facing within ±5° of the
/// normal. Runs the protocol for `limit` s; returns the couch's clockwise turn, degrees, and
/// how many spins found nothing.
fn couch_once(spec: &RobotSpec, retrack: f32, seed: u64, limit: f64) -> (f64, u32) {
    use mobot_circuits::{AsyncOnlineParams, AsyncStep, async_online_observed};
    use mobot_sim::COUCH_SIZE;
    let half_width = match spec.chassis {
        Chassis::Disc { radius } => radius,
        Chassis::Rectangle { width, .. } => width / 2.0,
    };
    let mut pick = Rng::new(seed ^ 0xA5_0411);
    let mass = pick.uniform(20.0, 30.0) as f64;
    let heading = (pick.uniform(-180.0, 180.0) as f64).to_radians();
    let (mut run, couch) = common::couch_scene(seed, mass, heading);
    let ([a, b], (sin, cos)) = (COUCH_SIZE, heading.sin_cos());
    let mut starts: Vec<([f64; 2], f64)> = Vec::new();
    while starts.len() < 2 {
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
    let missed = std::rc::Rc::new(std::cell::Cell::new(0u32));
    for (i, (c, normal)) in starts.into_iter().enumerate() {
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
    run.run_for(limit).unwrap();
    (
        -run.world().turned(couch).unwrap().to_degrees(),
        missed.get(),
    )
}

/// ASYNC-ONLINE on two CAMELs, seeds 0-9, 300 s, beside two TOMMYs in the same scene: the same
/// protocol turns the couch clockwise on both models in at least 9 of 10 runs, and two CAMELs
/// turn it at least a fifth as far as two TOMMYs on average with the report's held heading
/// (before the blade's search by touch and its graze reading, 0.16; see the module docs). The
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
        let runs: Vec<_> = std::thread::scope(|s| {
            let spec = &spec;
            let handles: Vec<_> = (0..2u64)
                .map(|k| {
                    s.spawn(move || {
                        (0..10u64)
                            .filter(|seed| seed % 2 == k)
                            .map(|seed| (seed, couch_once(spec, retrack, seed, limit)))
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().unwrap())
                .collect()
        });
        for (seed, (turned, missed)) in &runs {
            println!(
                "{}{how} seed {seed}: couch turned {turned:+.1}° clockwise, {missed} spins found nothing",
                spec.model
            );
        }
        let clockwise = runs.iter().filter(|(_, (t, _))| *t > 0.0).count();
        let mean = runs.iter().map(|(_, (t, _))| t).sum::<f64>() / runs.len() as f64;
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
            clockwise,
            &format!(
                "turned the couch clockwise; mean {mean:.0}° ({:.2}°/s)",
                mean / limit
            ),
            "section 7: the same protocol on every robot (CAMEL's push-track transformed for its blade)",
        );
        assert!(
            clockwise >= 9,
            "ASYNC-ONLINE on two {}s{how} turned the couch clockwise in only {clockwise}/10 runs",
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
