//! Bad input is a typed error at the call, never a panic and never a clamped value; nothing moves.

mod common;

use core::pin::pin;

use common::{finish, mock, robot};
use mobot_core::bus::Param;
use mobot_core::{ArgError, DefaultKey, MotionError, Problem, UnknownKey};

const BAD: [(f32, Problem); 5] = [
    (f32::NAN, Problem::NotFinite),
    (f32::INFINITY, Problem::NotFinite),
    (f32::NEG_INFINITY, Problem::NotFinite),
    (-1.0, Problem::NotPositive),
    (0.0, Problem::NotPositive),
];

fn assert_rejected<
    F: core::future::Future<Output = mobot_core::motion::MotionResult<T, core::convert::Infallible>>,
    T: core::fmt::Debug,
>(
    r: &mobot_core::Robot<mobot_core::mock::MockBus>,
    m: F,
    name: &str,
    problem: Problem,
) {
    let (tick, out) = finish(r, pin!(m), 10).expect("rejected at once");
    assert_eq!(tick, 0, "at the call");
    match out {
        Err(MotionError::Arg(ArgError {
            name: n,
            problem: p,
            ..
        })) => {
            assert_eq!((n, p), (name, problem));
        }
        other => panic!("{name}: expected an argument error, got {other:?}"),
    }
    assert_eq!(mock(r, |m| m.starts()), 0, "nothing started");
    assert!(
        Param::ALL.iter().all(|&p| mock(r, |m| m.writes(p)) == 0),
        "nothing written"
    );
}

#[test]
fn bad_speeds_accelerations_and_torques_are_rejected_by_name() {
    for (value, problem) in BAD {
        assert_rejected(&robot(), robot_translate_vel(value), "vel", problem);
        let r = robot();
        assert_rejected(&r, r.translate().accel(value), "accel", problem);
        let r = robot();
        assert_rejected(&r, r.translate().torque(value), "torque", problem);
        let r = robot();
        assert_rejected(&r, r.rotate().vel(value), "rotate_vel", problem);
        let r = robot();
        assert_rejected(&r, r.rotate().accel(value), "rotate_accel", problem);
        let r = robot();
        assert_rejected(&r, r.rotate().torque(value), "rotate_torque", problem);
    }
}

// A robot that lives as long as the test: leaked so the future can borrow it.
fn robot_translate_vel(
    v: f32,
) -> impl core::future::Future<
    Output = mobot_core::motion::MotionResult<core::convert::Infallible, core::convert::Infallible>,
> {
    let r: &'static _ = Box::leak(Box::new(robot()));
    r.translate().vel(v)
}

#[test]
fn a_non_finite_distance_is_rejected_but_a_negative_one_goes_backwards() {
    let r = robot();
    assert_rejected(&r, r.translate().by(f32::NAN), "by", Problem::NotFinite);
    let r = robot();
    let (_, out) = finish(&r, pin!(r.translate().by(-100.0)), 1000).unwrap();
    assert_eq!(out, Ok(mobot_core::Outcome::Completed));
    assert_eq!(
        mock(&r, |m| m.axis(mobot_core::bus::Axis::Translation).position),
        -100.0
    );
}

#[test]
fn bad_defaults_are_rejected_and_leave_the_table_unchanged() {
    let r = robot();
    for key in [
        DefaultKey::Vel,
        DefaultKey::Accel,
        DefaultKey::Torque,
        DefaultKey::RotateVel,
        DefaultKey::RotateAccel,
        DefaultKey::RotateTorque,
    ] {
        for (value, problem) in BAD {
            let before = r.get_default(key);
            let err = r.set_default(key, value).unwrap_err();
            assert_eq!((err.name, err.problem), (key.name(), problem));
            assert_eq!(r.get_default(key).to_bits(), before.to_bits());
        }
    }
    assert_eq!(
        r.set_default(DefaultKey::Dir, 0.5).unwrap_err().problem,
        Problem::NotADirection
    );
    assert_eq!(
        r.set_default(DefaultKey::Dir, f32::NAN)
            .unwrap_err()
            .problem,
        Problem::NotFinite
    );
    assert!(r.set_default(DefaultKey::Dir, -1.0).is_ok());
}

#[test]
fn an_unknown_default_key_is_an_error() {
    assert_eq!("speed".parse::<DefaultKey>(), Err(UnknownKey));
    assert_eq!("vel".parse::<DefaultKey>(), Ok(DefaultKey::Vel));
    assert_eq!(
        "rotate_torque".parse::<DefaultKey>(),
        Ok(DefaultKey::RotateTorque)
    );
    assert!(
        UnknownKey.to_string().contains("rotate_vel"),
        "the message lists the keys"
    );
}

#[test]
fn errors_say_what_was_wrong_and_where() {
    let r = robot();
    let (_, out) = finish(&r, pin!(r.translate().vel(-3.0)), 1).unwrap();
    assert_eq!(
        out.unwrap_err().to_string(),
        "`vel` must be positive, got -3"
    );
    let e = r
        .set_default(DefaultKey::RotateAccel, f32::NAN)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "`rotate_accel` must be a finite number, got NaN"
    );
}

#[test]
fn figure_14_defaults() {
    let r = robot();
    assert_eq!(r.get_default(DefaultKey::Vel), 300.0);
    assert_eq!(r.get_default(DefaultKey::Accel), 225.0);
    assert_eq!(r.get_default(DefaultKey::Dir), 1.0);
    assert_eq!(r.get_default(DefaultKey::Torque), 180.0);
    r.set_default(DefaultKey::Dir, -1.0).unwrap();
    let (_, out) = finish(&r, pin!(r.translate().by(50.0)), 1000).unwrap();
    assert_eq!(out, Ok(mobot_core::Outcome::Completed));
    assert_eq!(
        mock(&r, |m| m.axis(mobot_core::bus::Axis::Translation).position),
        -50.0,
        "'dir -1 reverses"
    );
}

#[test]
fn a_bad_sleep_is_an_error_and_a_zero_sleep_still_yields() {
    for (d, problem) in [
        (f32::NAN, Problem::NotFinite),
        (f32::INFINITY, Problem::NotFinite),
        (-0.5, Problem::Negative),
    ] {
        let r = robot();
        let (tick, out) = finish(&r, pin!(r.sleep(mobot_core::units::Seconds(d))), 10).unwrap();
        assert_eq!(tick, 0);
        assert!(
            matches!(out, Err(MotionError::Arg(ArgError { name: "seconds", problem: p, .. })) if p == problem),
            "{d}: {out:?}"
        );
    }
    let r = robot();
    let (tick, out) = finish(&r, pin!(r.sleep(mobot_core::units::Seconds(0.0))), 10).unwrap();
    assert_eq!(
        (tick, out),
        (1, Ok(())),
        "a zero sleep ends at the next tick, not in the same one"
    );
}
