//! Every row of Figure 13: the distance, the velocity and the combined termination predicate of
//! each `translate` call, checked both as the predicate's structure and as behaviour on the mock.

mod common;

use core::pin::pin;

use common::{drive, finish, mock, robot};
use mobot_core::bus::{Axis, BumperMask, Param};
use mobot_core::motion::Term;
use mobot_core::units::SonarId;
use mobot_core::{MotionError, Outcome};

const IMPEDIMENT: Option<Term> = Some(Term::Impediment);
const USER: Option<Term> = Some(Term::User);
const STOPPED: Option<Term> = Some(Term::Stopped);

/// Runs `ticks` of an indeterminate motion and returns the mock's speed parameter and the
/// axis's velocity then: the motion must still be running.
fn runs_indefinitely(
    m: core::pin::Pin<&mut impl core::future::Future>,
    r: &mobot_core::Robot<mobot_core::mock::MockBus>,
    ticks: u32,
) -> (f32, f32) {
    assert!(
        finish(r, m, ticks).is_none(),
        "an indeterminate motion ended by itself"
    );
    mock(r, |m| {
        (
            m.param(Param::TRANSLATE_SPEED).unwrap(),
            m.axis(Axis::Translation).velocity,
        )
    })
}

#[test]
fn translate_indeterminate_at_default_velocity() {
    let r = robot();
    let m = r.translate();
    assert_eq!(m.termination().terms(), [IMPEDIMENT, None, None]);
    let mut m = pin!(m);
    let (speed, velocity) = runs_indefinitely(m.as_mut(), &r, 1000);
    assert_eq!(speed, 300.0, "Figure 14's default 'vel");
    assert!((velocity - 300.0).abs() < 1e-3);
    // It ends only on (impediment?).
    mock(&r, |m| m.grab(Axis::Translation));
    let out = finish(&r, m, 2).unwrap().1;
    assert!(matches!(out, Err(MotionError::Impediment(_))));
}

#[test]
fn translate_by_750_stops_at_750() {
    let r = robot();
    let m = r.translate().by(750.0);
    assert_eq!(m.termination().terms(), [IMPEDIMENT, None, STOPPED]);
    let (ticks, out) = finish(&r, pin!(m), 2000).expect("a 'by motion ends");
    assert_eq!(out, Ok(Outcome::Completed));
    let (pos, speed) = mock(&r, |m| {
        (
            m.axis(Axis::Translation).position,
            m.param(Param::TRANSLATE_SPEED),
        )
    });
    assert_eq!(pos, 750.0);
    assert_eq!(speed, Some(300.0));
    // 750 mm at 300 mm/s takes at least 2.5 s, i.e. 250 ticks.
    assert!(ticks >= 250, "{ticks}");
}

#[test]
fn translate_vel_220_indeterminate() {
    let r = robot();
    let m = r.translate().vel(220.0);
    assert_eq!(m.termination().terms(), [IMPEDIMENT, None, None]);
    let (speed, velocity) = runs_indefinitely(pin!(m), &r, 500);
    assert_eq!(speed, 220.0);
    assert!((velocity - 220.0).abs() < 1e-3);
}

#[test]
fn translate_by_2000_vel_400() {
    let r = robot();
    let m = r.translate().by(2000.0).vel(400.0);
    assert_eq!(m.termination().terms(), [IMPEDIMENT, None, STOPPED]);
    let (ticks, out) = finish(&r, pin!(m), 3000).expect("ends");
    assert_eq!(out, Ok(Outcome::Completed));
    assert_eq!(mock(&r, |m| m.axis(Axis::Translation).position), 2000.0);
    assert_eq!(mock(&r, |m| m.param(Param::TRANSLATE_SPEED)), Some(400.0));
    assert!(
        ticks >= 500,
        "2 m at 400 mm/s is at least 5 s, took {ticks} ticks"
    );
}

#[test]
fn translate_until_bumpers_returns_true() {
    let r = robot();
    // (translate 'until (lambda (status) (not (zero? (read-bumpers)))))
    let m = r
        .translate()
        .until(|_| !r.read_bumpers().unwrap().is_empty());
    assert_eq!(m.termination().terms(), [IMPEDIMENT, USER, None]);
    let (ticks, out) = drive(&r, pin!(m), 1000, |tick, r| {
        if tick == 150 {
            mock(r, |m| m.bumpers = BumperMask(0b1_1000));
        }
    })
    .expect("ends when the bumpers touch");
    assert_eq!(out, Ok(Outcome::Until(true)));
    assert_eq!(ticks, 150, "the predicate is evaluated every tick");
    // on-exit (stop) halted the robot.
    assert!(mock(&r, |m| m.axis(Axis::Translation).drive.is_none()));
}

/// (translate 'until (lambda (status) (> *threshold* (read-sonar 2))) 'by 640 'vel 450)
fn sonar_row(
    r: &mobot_core::Robot<mobot_core::mock::MockBus>,
) -> impl core::future::Future<
    Output = mobot_core::motion::MotionResult<bool, core::convert::Infallible>,
> + '_ {
    const THRESHOLD: f32 = 500.0;
    r.translate()
        .until(move |_| {
            r.read_sonar(SonarId(2))
                .unwrap()
                .is_some_and(|range| THRESHOLD > range.0)
        })
        .by(640.0)
        .vel(450.0)
}

#[test]
fn translate_until_sonar_by_640_vel_450_sonar_first() {
    let r = robot();
    assert_eq!(
        r.translate()
            .until(|_| false)
            .by(640.0)
            .vel(450.0)
            .termination()
            .terms(),
        [IMPEDIMENT, USER, STOPPED]
    );
    mock(&r, |m| m.sonar[2] = Some(2000.0));
    let (_, out) = drive(&r, pin!(sonar_row(&r)), 1000, |tick, r| {
        if tick == 40 {
            mock(r, |m| m.sonar[2] = Some(300.0));
        }
    })
    .unwrap();
    assert_eq!(out, Ok(Outcome::Until(true)));
    let pos = mock(&r, |m| m.axis(Axis::Translation).position);
    assert!(pos < 640.0 && pos > 0.0, "stopped early at {pos}");
    assert_eq!(mock(&r, |m| m.param(Param::TRANSLATE_SPEED)), Some(450.0));
}

#[test]
fn translate_until_sonar_by_640_vel_450_distance_first() {
    let r = robot();
    mock(&r, |m| m.sonar[2] = Some(2000.0));
    let (_, out) = finish(&r, pin!(sonar_row(&r)), 1000).unwrap();
    assert_eq!(out, Ok(Outcome::Completed));
    assert_eq!(mock(&r, |m| m.axis(Axis::Translation).position), 640.0);
}

#[test]
fn impediment_is_checked_before_every_other_term() {
    for with_user in [false, true] {
        let r = robot();
        mock(&r, |m| {
            m.axis_mut(Axis::Translation).blocked_at = Some(300.0)
        });
        // The user predicate would also fire at the stall; impediment? comes first.
        let out = if with_user {
            finish(
                &r,
                pin!(
                    r.translate()
                        .by(750.0)
                        .until(|s| s.velocity == 0.0 && s.ticks > 0)
                ),
                2000,
            )
        } else {
            finish(&r, pin!(r.translate().by(750.0).until(|_| false)), 2000)
        };
        match out.unwrap().1 {
            Err(MotionError::Impediment(s)) => assert_eq!(s.distance, 300.0),
            other => panic!("expected an impediment, got {other:?}"),
        }
    }
}

#[test]
fn rotate_takes_the_same_keywords_in_degrees() {
    let r = robot();
    let m = r.rotate().by(-90.0).vel(30.0);
    assert_eq!(m.termination().terms(), [IMPEDIMENT, None, STOPPED]);
    let (_, out) = finish(&r, pin!(m), 2000).unwrap();
    assert_eq!(out, Ok(Outcome::Completed));
    assert_eq!(mock(&r, |m| m.axis(Axis::Rotation).position), -90.0);
    assert_eq!(mock(&r, |m| m.param(Param::ROTATE_SPEED)), Some(30.0));
    assert_eq!(
        mock(&r, |m| m.param(Param::TRANSLATE_SPEED)),
        None,
        "rotate leaves translation alone"
    );
}

#[test]
fn predicate_value_is_the_motions_result() {
    // Figure 12: push 'until returns the sign of the change.
    let r = robot();
    let m = r
        .translate()
        .until(|s| (s.distance > 100.0).then_some(if s.velocity > 0.0 { 1i8 } else { -1 }));
    let (_, out) = finish(&r, pin!(m), 1000).unwrap();
    assert_eq!(out, Ok(Outcome::Until(1)));
}

#[test]
fn composed_predicates_short_circuit_like_scheme_or() {
    use core::cell::Cell;
    use mobot_core::MotionStatus;
    let b_calls = Cell::new(0);
    let r = robot();
    let p = mobot_core::or(
        |s: &MotionStatus| s.distance > 50.0,
        |_: &MotionStatus| {
            b_calls.set(b_calls.get() + 1);
            false
        },
    );
    let (stop_tick, out) = finish(&r, pin!(r.translate().until(p)), 1000).unwrap();
    assert_eq!(out, Ok(Outcome::Until(true)));
    // The predicate runs from the tick after the start (tick 0) up to the stopping tick.
    assert!(stop_tick > 1);
    assert_eq!(
        b_calls.get(),
        stop_tick - 1,
        "b ran on every tick before a stopped the motion, and not on that tick"
    );
}
