//! Figure 17's three examples of impediment handling, the replaceable handler, and the three
//! distinct kinds of event of section 6.3.

mod common;

use core::pin::pin;

use common::{drive, finish, mock, robot};
use mobot_core::bus::{Axis, BumperMask};
use mobot_core::events::{CollisionDetector, Event, Severity};
use mobot_core::units::{Instant, Seconds};
use mobot_core::{Handled, MotionError, MotionKind, Outcome};

fn grab_at(tick: u32) -> impl FnMut(u32, &mobot_core::Robot<mobot_core::mock::MockBus>) {
    move |t, r| {
        if t == tick {
            mock(r, |m| m.grab(Axis::Translation));
        }
    }
}

fn impediments_logged(r: &mobot_core::Robot<mobot_core::mock::MockBus>) -> usize {
    core::iter::from_fn(|| r.pop_event())
        .filter(|e| matches!(e, Event::Impediment { .. }))
        .count()
}

#[test]
fn example_1_move_until_the_bumpers_detect_a_collision() {
    let r = robot();
    let m = r
        .translate()
        .until(|_| !r.read_bumpers().unwrap().is_empty());
    let (_, out) = drive(&r, pin!(m), 1000, |t, r| {
        if t == 80 {
            mock(r, |m| m.bumpers = BumperMask(1 << 3));
        }
    })
    .unwrap();
    assert_eq!(out, Ok(Outcome::Until(true)), "Lily> ... => #t");
}

#[test]
fn example_2_an_impediment_stops_the_motors_and_raises_with_the_status() {
    let r = robot();
    let (_, out) =
        drive(&r, pin!(r.translate()), 1000, grab_at(100)).expect("the grab ends the motion");
    let Err(MotionError::Impediment(status)) = out else {
        panic!("expected Error: Impediment, got {out:?}")
    };
    assert_eq!(
        status.motion,
        MotionKind::Translate,
        "the error names the motion"
    );
    assert!(status.stalled);
    assert!(
        status.time.0 > 0.9 && status.time.0 < 1.1,
        "status carries the time, {:?}",
        status.time
    );
    assert!(status.distance > 0.0);
    // The mock's stall already halted the axis; what matters is that the handler sent stop.
    assert_eq!(
        mock(&r, |m| m.stops()),
        1,
        "the default handler stopped the motors"
    );
    assert_eq!(impediments_logged(&r), 1);
    // ":a aborts out of the debugger": the robot is usable again at once.
    let (_, again) = finish(&r, pin!(r.translate().by(100.0)), 1000).unwrap();
    assert_eq!(again, Ok(Outcome::Completed));
}

#[test]
fn example_3_tolerated_impediments_return_impediment() {
    let r = robot();
    let (_, out) = drive(
        &r,
        pin!(r.tolerate_impediments(r.translate())),
        1000,
        grab_at(50),
    )
    .unwrap();
    assert_eq!(
        out,
        Ok(Outcome::Impediment),
        "Lily> (tolerate-impediments (translate)) => 'impediment"
    );
    assert_eq!(
        mock(&r, |m| m.stops()),
        1,
        "the impediment handling system stopped the robot"
    );
    // Outside the wrapper the default handler is back.
    let (_, out) = drive(&r, pin!(r.translate()), 1000, grab_at(50)).unwrap();
    assert!(matches!(out, Err(MotionError::Impediment(_))));
}

#[test]
fn tolerance_covers_only_the_wrapped_body_not_other_tasks() {
    use mobot_core::Tasks;
    use mobot_core::units::Seconds;
    let r = robot();
    // Task A sits inside tolerate-impediments, sleeping; task B's motion stalls meanwhile.
    let mut a = pin!(r.tolerate_impediments(async { r.sleep(Seconds(5.0)).await }));
    let mut b = pin!(async { r.translate().await });
    let mut tasks: Tasks<'_, 2> = Tasks::new();
    let _ = tasks.spawn(a.as_mut()).unwrap();
    let b_id = tasks.spawn(b.as_mut()).unwrap();
    for tick in 0..300 {
        if tick > 0 {
            common::advance(&r);
        }
        if tick == 100 {
            mock(&r, |m| m.grab(Axis::Translation));
        }
        tasks.tick();
    }
    let state = tasks.state(b_id).unwrap();
    assert!(
        matches!(
            state,
            mobot_core::tasks::TaskState::Finished(Err(MotionError::Impediment(_)))
        ),
        "B's impediment was raised, not tolerated: {state:?}"
    );
}

#[test]
fn the_handler_is_replaceable_and_none_restores_the_default() {
    fn millimetres_travelled(s: &mobot_core::MotionStatus) -> Handled {
        Handled::Value(s.distance as i32)
    }
    let r = robot();
    r.set_impediment_handler(Some(millimetres_travelled));
    mock(&r, |m| {
        m.axis_mut(Axis::Translation).blocked_at = Some(420.0)
    });
    let (_, out) = finish(&r, pin!(r.translate()), 1000).unwrap();
    assert_eq!(out, Ok(Outcome::Handled(420)));
    assert_eq!(
        mock(&r, |m| m.stops()),
        1,
        "stopped whatever the handler says"
    );

    fn tolerate(_: &mobot_core::MotionStatus) -> Handled {
        Handled::Tolerate
    }
    r.set_impediment_handler(Some(tolerate));
    let (_, out) = finish(&r, pin!(r.translate()), 1000).unwrap();
    assert_eq!(out, Ok(Outcome::Impediment));

    r.set_impediment_handler(None);
    let (_, out) = finish(&r, pin!(r.translate()), 1000).unwrap();
    assert!(matches!(out, Err(MotionError::Impediment(_))));
}

#[test]
fn contact_changes_impediments_and_collisions_are_distinct_events() {
    let at = |s: f32| Instant(0) + Seconds(s);
    let mut d = CollisionDetector::new(Seconds(0.5));
    // A positive contact change: external, ground truth.
    let touch = d.contacts(at(1.0), 1).unwrap();
    assert_eq!(touch.name(), "contact_change");
    assert_eq!(d.contacts(at(1.1), 1), None, "no change, no event");
    // An impediment right after it is a collision.
    assert_eq!(
        d.impediment(at(1.2), Axis::Translation),
        Some(Event::Collision {
            at: at(1.2),
            axis: Axis::Translation
        })
    );
    // Long after the contact, an impediment is not caused by it.
    assert_eq!(d.impediment(at(3.0), Axis::Translation), None);
    // A negative contact change is a break, and an impediment after it is no collision.
    let brk = d.contacts(at(4.0), 0).unwrap();
    assert_eq!(brk.name(), "contact_break");
    assert_eq!(d.impediment(at(4.1), Axis::Translation), None);
    // An impediment with no contact change at all (the robot was grabbed) is only an impediment.
    let mut fresh = CollisionDetector::new(Seconds(0.5));
    assert_eq!(fresh.impediment(at(0.1), Axis::Translation), None);

    // The robot's own log names them apart too.
    let r = robot();
    let _ = drive(&r, pin!(r.translate()), 200, grab_at(20)).unwrap();
    let names: Vec<&str> = core::iter::from_fn(|| r.pop_event())
        .map(|e| e.name())
        .collect();
    assert_eq!(names, ["motion_start", "impediment", "motion_end"]);
    let imp = Event::Impediment {
        at: at(0.0),
        status: mobot_core::MotionStatus {
            motion: MotionKind::Translate,
            distance: 0.0,
            velocity: 0.0,
            time: Seconds(0.0),
            stalled: true,
            done: false,
            bumpers: BumperMask::NONE,
            ticks: 0,
        },
    };
    assert_eq!(imp.severity(), Severity::Warning);
    assert_eq!(touch.severity(), Severity::Info);
}
