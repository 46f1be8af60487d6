//! The lockstep runner: robots' cores ticked at the control rate in a fixed order, commands taking
//! effect from the next physics step, bit-identical runs, and the events only an observer sees.

mod common;

use std::cell::RefCell;
use std::rc::Rc;

use mobot_core::events::Event;
use mobot_core::{MotionError, Outcome};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{
    COUCH_SIZE, ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, World, WorldConfig,
};

const R: f64 = ROBOT_DIAMETER / 2.0;

fn runner() -> Runner {
    Runner::new(World::new(WorldConfig::default()).unwrap(), 100.0).unwrap()
}

#[test]
fn the_control_rate_must_divide_the_physics_rate() {
    let w = || World::new(WorldConfig::default()).unwrap();
    assert!(Runner::new(w(), 300.0).is_err());
    assert!(Runner::new(w(), 0.0).is_err());
    assert!(Runner::new(w(), 2000.0).is_err());
    assert!(Runner::new(w(), 250.0).is_ok());
}

#[test]
fn robots_are_ticked_once_per_control_tick_in_insertion_order() {
    let mut run = runner();
    let order = Rc::new(RefCell::new(Vec::new()));
    for (i, x) in [0.0, 1.0, 2.0].into_iter().enumerate() {
        let id = run
            .add_robot(
                &format!("r{i}"),
                &RobotSpec::tommy(),
                Pose {
                    x,
                    y: 0.0,
                    theta: 0.0,
                },
            )
            .unwrap();
        let order = order.clone();
        run.spawn(id, move |r| async move {
            for _ in 0..3 {
                order.borrow_mut().push(i);
                r.next_tick().await;
            }
        })
        .unwrap();
    }
    for _ in 0..5 {
        run.tick().unwrap();
    }
    assert_eq!(*order.borrow(), [0, 1, 2, 0, 1, 2, 0, 1, 2]);
    assert!(run.finished());
    assert_eq!(run.ticks(), 5);
    assert!(
        (run.world().time() - 0.05).abs() < 1e-9,
        "10 physics steps per tick"
    );
}

#[test]
fn a_motion_started_in_a_tick_moves_the_robot_in_that_ticks_physics_steps() {
    let mut run = runner();
    let id = run
        .add_robot("r", &RobotSpec::tommy().noiseless(), Pose::default())
        .unwrap();
    run.spawn(id, |r| async move { r.translate().by(750.0).await })
        .unwrap();
    let body = run.body(id).unwrap();
    run.tick().unwrap();
    assert!(
        run.world().pose(body).unwrap().x > 0.0,
        "the command took effect from the next physics step"
    );
    run.run_for(10.0).unwrap();
    assert_eq!(run.exits(id).unwrap(), [Some(Ok(()))]);
    assert!((run.world().pose(body).unwrap().x - 0.75).abs() < 0.001);
    // 750 mm at Figure 14's 300 mm/s and 225 mm/s²: 2.5 + 300/225 = 3.83 s, then the tick that sees it.
    assert!(
        (run.world().time() - 3.84).abs() < 0.03,
        "{}",
        run.world().time()
    );
}

/// Two TOMMYs on the couch's long faces, each pushing into it at an angle in a loop, with noisy
/// encoders and sonar: `seconds` of it, then the world's state hash.
fn couch_run(seed: u64, seconds: f64) -> u64 {
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut run = Runner::new(world, 100.0).unwrap();
    run.world_mut()
        .add_object(
            "couch",
            &ObjectSpec::new(Shape::Couch, 30.0),
            Pose::default(),
        )
        .unwrap();
    let d = COUCH_SIZE[1] / 2.0 + R + 0.002;
    let a = run
        .add_robot(
            "lily",
            &RobotSpec::lily(),
            Pose {
                x: -0.5,
                y: -d,
                theta: 1.3,
            },
        )
        .unwrap();
    let b = run
        .add_robot(
            "tommy",
            &RobotSpec::tommy(),
            Pose {
                x: 0.5,
                y: d,
                theta: -1.8,
            },
        )
        .unwrap();
    for id in [a, b] {
        run.spawn(id, |r| async move {
            loop {
                let out = r
                    .tolerate_impediments(r.translate().vel(150.0).by(400.0))
                    .await?;
                if out == Outcome::Impediment {
                    r.translate().by(-100.0).await?;
                    r.rotate().by(20.0).await?;
                }
            }
            #[allow(unreachable_code)]
            Ok::<(), MotionError<core::convert::Infallible>>(())
        })
        .unwrap();
    }
    run.run_for(seconds).unwrap();
    assert!(!run.finished(), "the programs run on");
    let couch = run.world().find("couch").unwrap();
    let p = run.world().pose(couch).unwrap();
    assert!(
        p.x.hypot(p.y) > 0.05 || run.world().turned(couch).unwrap().abs() > 0.1,
        "the robots moved the couch: {p:?}"
    );
    run.world().state_hash()
}

#[test]
fn the_same_seed_gives_the_same_bits_with_cores_in_the_loop() {
    let (a, b) = (couch_run(7, 60.0), couch_run(7, 60.0));
    assert_eq!(a, b, "two runs of the same scenario and seed");
    assert_ne!(a, couch_run(8, 60.0), "another seed, other noise");
}

fn event_names(run: &Runner, robot: RobotId) -> Vec<&'static str> {
    run.log()
        .iter()
        .filter(|l| l.robot == robot)
        .map(|l| l.event.name())
        .collect()
}

#[test]
fn driving_into_a_wall_is_a_contact_change_an_impediment_and_a_collision() {
    let mut run = runner();
    run.world_mut()
        .add_wall("wall", &common::wall_across_x(0.5))
        .unwrap();
    let id = run
        .add_robot("r", &RobotSpec::tommy().noiseless(), Pose::default())
        .unwrap();
    run.spawn(id, |r| async move {
        r.tolerate_impediments(r.translate()).await
    })
    .unwrap();
    run.run_for(5.0).unwrap();
    assert_eq!(run.exits(id).unwrap(), [Some(Ok(()))]);
    let names = event_names(&run, id);
    let pos = |n: &str| {
        names
            .iter()
            .position(|x| *x == n)
            .unwrap_or_else(|| panic!("no {n} in {names:?}"))
    };
    assert!(
        pos("contact_change") < pos("impediment") && pos("impediment") < pos("collision"),
        "{names:?}"
    );
    let Some(Event::ContactChange {
        before: 0,
        after: 1,
        ..
    }) = run
        .log()
        .iter()
        .map(|l| l.event)
        .find(|e| e.name() == "contact_change")
    else {
        panic!("the wall is one more surface")
    };
}

#[test]
fn an_impediment_long_after_contact_is_not_a_collision() {
    // The robot has pushed the box for seconds when the box meets the wall: the robot stalls,
    // but its own contacts did not change, so this impediment is no collision.
    let mut run = runner();
    run.world_mut()
        .add_wall("wall", &common::wall_across_x(1.5))
        .unwrap();
    run.world_mut()
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.4,
                    depth: 0.4,
                },
                10.0,
            ),
            Pose {
                x: 0.2 + R + 0.003,
                y: 0.0,
                theta: 0.0,
            },
        )
        .unwrap();
    let id = run
        .add_robot("r", &RobotSpec::tommy().noiseless(), Pose::default())
        .unwrap();
    run.spawn(id, |r| async move {
        r.tolerate_impediments(r.translate().vel(200.0)).await
    })
    .unwrap();
    run.run_for(20.0).unwrap();
    assert_eq!(
        run.exits(id).unwrap(),
        [Some(Ok(()))],
        "it stalled at the wall"
    );
    let names = event_names(&run, id);
    assert!(names.contains(&"impediment"), "{names:?}");
    assert!(!names.contains(&"collision"), "{names:?}");
}

#[test]
fn bumpers_are_sampled_on_the_last_step_of_each_control_period() {
    // At 40 Hz a tick is 25 steps; the runner has the world sample the bumpers on step 25, 50, …
    // (a 10 ms clock would sample on 30 and 40 too).
    let mut run = Runner::new(World::new(WorldConfig::default()).unwrap(), 40.0).unwrap();
    run.world_mut()
        .add_wall("wall", &common::wall_across_x(0.5))
        .unwrap();
    let id = run
        .add_robot(
            "r",
            &RobotSpec::tommy().noiseless(),
            Pose {
                x: 0.45 - R,
                y: 0.0,
                theta: 0.0,
            },
        )
        .unwrap();
    let core = run.core(id).unwrap().clone();
    let body = run.body(id).unwrap();
    run.tick().unwrap();
    assert!(
        !core.read_bumpers().unwrap().is_empty(),
        "touching the wall at the first tick's sample"
    );
    // Move the robot away one step into the next period: the reading holds until the period ends.
    run.world_mut().step_n(1).unwrap();
    run.world_mut()
        .set_pose(
            body,
            Pose {
                x: 0.0,
                y: 0.0,
                theta: 0.0,
            },
        )
        .unwrap();
    run.world_mut().step_n(23).unwrap();
    assert!(
        !core.read_bumpers().unwrap().is_empty(),
        "no sample before the period's last step"
    );
    run.world_mut().step_n(1).unwrap();
    assert!(
        core.read_bumpers().unwrap().is_empty(),
        "sampled on step 50"
    );
}

#[test]
fn a_run_gives_the_same_bits_on_another_thread_and_after_other_runs() {
    // Whatever ran before on a thread, and whichever thread runs it, a seeded run is the same.
    let here = couch_run(11, 20.0);
    let _ = couch_run(12, 5.0);
    let there = std::thread::spawn(|| couch_run(11, 20.0)).join().unwrap();
    let again = couch_run(11, 20.0);
    assert_eq!(here, there);
    assert_eq!(here, again);
}
