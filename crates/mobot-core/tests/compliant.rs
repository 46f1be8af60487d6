//! The `'compliant` keyword (section 5.3, property 5): a motion that leaves its axis compliant,
//! holding still and yielding above a force, or free; checked like every keyword; and the axis's
//! `'torque` put back however the motion ends.

mod common;

use core::pin::pin;

use common::{drive, finish, mock, robot};
use mobot_core::bus::{Axis, Drive, ErrorKind, Param};
use mobot_core::mock::{Call, FaultyBus, MockBus};
use mobot_core::{ArgError, DefaultKey, MotionError, MotionStatus, Outcome, Problem, Robot};

#[test]
fn a_braked_compliant_translation_holds_at_its_level_and_puts_the_torque_back() {
    let r = robot();
    let full = r.get_default(DefaultKey::Torque);
    let m = r
        .translate()
        .compliant(40.0)
        .until(|s: &MotionStatus| s.ticks >= 5);
    let (_, out) = drive(&r, pin!(m), 20, |tick, r| {
        if tick > 0 {
            // While it runs: holding still (stopped), at the compliance level, axis claimed.
            assert_eq!(mock(r, |m| m.param(Param::TRANSLATE_TORQUE)), Some(40.0));
            assert_eq!(mock(r, |m| m.axis(Axis::Translation).drive), None);
            assert!(r.is_busy(Axis::Translation));
        }
    })
    .expect("ends by its predicate");
    assert_eq!(out, Ok(Outcome::Until(true)));
    assert_eq!(mock(&r, |m| m.param(Param::TRANSLATE_TORQUE)), Some(full));
    assert!(!r.is_busy(Axis::Translation));
}

#[test]
fn a_free_compliant_motion_moves_only_as_pushed_and_by_ends_it_once_pushed_that_far() {
    let r = robot();
    mock(&r, |m| m.axis_mut(Axis::Translation).pushed = -100.0);
    // Pushed backward at 100 mm/s: 'by -50 is covered in about half a second.
    let m = r.translate().compliant(0.0).by(-50.0);
    let (tick, out) = drive(&r, pin!(m), 200, |tick, r| {
        if tick > 0 {
            assert_eq!(
                mock(r, |m| m.axis(Axis::Translation).drive),
                Some(Drive::Compliant)
            );
        }
    })
    .expect("ends once pushed 50 mm");
    assert_eq!(out, Ok(Outcome::Completed));
    let travelled = mock(&r, |m| m.axis(Axis::Translation).position);
    assert!((-52.0..=-50.0).contains(&travelled), "{travelled} mm");
    assert!((49..=52).contains(&tick), "tick {tick}");
    // Stopped at the end; the torque was never changed.
    assert_eq!(mock(&r, |m| m.axis(Axis::Translation).drive), None);
    assert_eq!(mock(&r, |m| m.writes(Param::TRANSLATE_TORQUE)), 1);
}

#[test]
fn the_torque_is_put_back_on_an_impediment_and_on_cancellation() {
    // Impediment: the axis reports a stall mid-motion.
    let r = robot();
    let full = r.get_default(DefaultKey::Torque);
    let m = r.tolerate_impediments(r.translate().compliant(25.0));
    let (_, out) = drive(&r, pin!(m), 20, |tick, r| {
        if tick == 3 {
            mock(r, |m| m.axis_mut(Axis::Translation).stalled = true);
        }
    })
    .expect("ends on the impediment");
    assert_eq!(out, Ok(Outcome::Impediment));
    assert_eq!(mock(&r, |m| m.param(Param::TRANSLATE_TORQUE)), Some(full));

    // Cancellation: the motion's future dropped while it runs.
    let r = robot();
    {
        let mut m = pin!(r.translate().compliant(25.0));
        assert!(drive(&r, m.as_mut(), 5, |_, _| {}).is_none());
        assert_eq!(mock(&r, |m| m.param(Param::TRANSLATE_TORQUE)), Some(25.0));
    }
    assert_eq!(mock(&r, |m| m.param(Param::TRANSLATE_TORQUE)), Some(full));
    assert!(!r.is_busy(Axis::Translation));
}

#[test]
fn on_exit_continue_leaves_the_axis_compliant() {
    let r = robot();
    let m = r
        .translate()
        .compliant(0.0)
        .on_exit(mobot_core::OnExit::Continue)
        .until(|s: &MotionStatus| s.ticks >= 2);
    let (_, out) = finish(&r, pin!(m), 10).unwrap();
    assert_eq!(out, Ok(Outcome::Until(true)));
    assert_eq!(
        mock(&r, |m| m.axis(Axis::Translation).drive),
        Some(Drive::Compliant)
    );
}

#[test]
fn bad_levels_are_rejected_by_name_and_nothing_moves() {
    for (level, problem) in [
        (f32::NAN, Problem::NotFinite),
        (f32::INFINITY, Problem::NotFinite),
        (-1.0, Problem::Negative),
    ] {
        for rotate in [false, true] {
            let r = robot();
            let out = if rotate {
                finish(&r, pin!(r.rotate().compliant(level)), 5)
            } else {
                finish(&r, pin!(r.translate().compliant(level)), 5)
            };
            match out {
                Some((
                    0,
                    Err(MotionError::Arg(ArgError {
                        name: "compliant",
                        problem: p,
                        ..
                    })),
                )) => assert_eq!(p, problem),
                other => panic!("compliant({level}): {other:?}"),
            }
            assert_eq!(mock(&r, |m| m.starts()), 0);
            assert!(Param::ALL.iter().all(|&p| mock(&r, |m| m.writes(p)) == 0));
        }
    }
}

#[test]
fn a_module_that_cannot_comply_gives_its_error_through_the_keyword() {
    let r = Robot::new(FaultyBus::new(MockBus::new()));
    r.with_bus(|b| {
        b.inner_mut()
            .fail_next(Call::Start, ErrorKind::NotSupported)
    });
    let mut m = pin!(r.rotate().compliant(0.0));
    let out = common::poll(m.as_mut());
    assert!(
        matches!(
            out,
            core::task::Poll::Ready(Err(MotionError::Bus(ErrorKind::NotSupported)))
        ),
        "{out:?}"
    );
    assert!(!r.is_busy(Axis::Rotation), "the axis is free again");
}
