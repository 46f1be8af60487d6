//! The write-through cache of Figures 15-16 and footnote 10.

mod common;

use core::pin::pin;

use common::{finish, mock, robot};
use mobot_core::bus::{Axis, Bus, Param, Wheelbase};
use mobot_core::cache::{Unset, WriteOut};
use mobot_core::events::{Event, Severity};
use mobot_core::mock::MockBus;
use mobot_core::{Cache, DefaultKey, Outcome, Robot};

const TRANSLATION_PARAMS: [Param; 3] = [
    Param::TRANSLATE_SPEED,
    Param::TRANSLATE_ACCEL,
    Param::TRANSLATE_TORQUE,
];

fn thousand_short_motions(r: &Robot<MockBus>) {
    for _ in 0..1000 {
        let (_, out) = finish(r, pin!(r.translate().by(5.0)), 100).expect("a 5 mm move ends");
        assert_eq!(out, Ok(Outcome::Completed));
    }
}

#[test]
fn a_thousand_motions_send_each_parameter_once_with_the_cache() {
    let r = robot();
    thousand_short_motions(&r);
    for p in TRANSLATION_PARAMS {
        assert_eq!(mock(&r, |m| m.writes(p)), 1, "{p:?}");
    }
    let stats = r.bus_stats();
    assert_eq!(stats.writes_sent, 3);
    assert_eq!(stats.writes_skipped, 3 * 999);
}

#[test]
fn a_thousand_motions_send_each_parameter_a_thousand_times_without_it() {
    let r = robot();
    r.set_cache_enabled(false);
    assert!(!r.cache_enabled());
    thousand_short_motions(&r);
    for p in TRANSLATION_PARAMS {
        assert_eq!(mock(&r, |m| m.writes(p)), 1000, "{p:?}");
    }
    assert_eq!(r.bus_stats().writes_skipped, 0);
}

#[test]
fn a_changed_value_is_written_once() {
    let r = robot();
    for _ in 0..10 {
        let _ = finish(&r, pin!(r.translate().by(5.0)), 100).unwrap();
    }
    r.set_default(DefaultKey::Vel, 400.0).unwrap();
    for _ in 0..10 {
        let _ = finish(&r, pin!(r.translate().by(5.0)), 100).unwrap();
    }
    assert_eq!(mock(&r, |m| m.writes(Param::TRANSLATE_SPEED)), 2);
    assert_eq!(mock(&r, |m| m.param(Param::TRANSLATE_SPEED)), Some(400.0));
    assert_eq!(mock(&r, |m| m.writes(Param::TRANSLATE_ACCEL)), 1);
}

#[test]
fn after_a_module_reset_the_parameters_are_back_before_the_next_motion_starts() {
    let r = robot();
    for _ in 0..5 {
        let _ = finish(&r, pin!(r.translate().by(5.0)).as_mut(), 100).unwrap();
    }
    while r.pop_event().is_some() {}
    mock(&r, |m| m.reset_module());
    assert_eq!(
        mock(&r, |m| m.param(Param::TRANSLATE_SPEED)),
        None,
        "the module forgot"
    );

    // Poll the next motion once: it has started, and the module already holds every value.
    let mut next = pin!(r.translate().by(300.0));
    assert!(common::poll(next.as_mut()).is_pending());
    for p in TRANSLATION_PARAMS {
        assert!(
            mock(&r, |m| m.param(p)).is_some(),
            "{p:?} restored before the start"
        );
    }
    assert!(
        mock(&r, |m| m.axis(Axis::Translation).drive.is_some()),
        "and the motion started"
    );
    let (_, out) = finish(&r, next, 1000).unwrap();
    assert_eq!(out, Ok(Outcome::Completed), "with its parameters it moves");

    // The write-out was announced as a warning (footnote 10).
    let warnings: Vec<Event> = core::iter::from_fn(|| r.pop_event())
        .filter(|e| e.severity() == Severity::Warning)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let Event::CacheWriteOut { report, .. } = warnings[0] else {
        panic!("{warnings:?}")
    };
    assert_eq!(report.reason, WriteOut::ModuleReset { from: 0, to: 1 });
    assert_eq!(report.written, 3);
}

#[test]
fn the_mock_does_not_move_without_its_parameters() {
    // What makes the previous test meaningful: started behind the cache's back after a reset,
    // the module has no speed and stays put, so "it moves" there proves the repair.
    let r = robot();
    let _ = finish(&r, pin!(r.translate().by(5.0)), 100).unwrap();
    mock(&r, |m| m.reset_module());
    mock(&r, |m| {
        m.start(Axis::Translation, mobot_core::bus::Drive::Distance(100.0))
            .unwrap()
    });
    for _ in 0..100 {
        common::advance(&r);
    }
    assert_eq!(mock(&r, |m| m.axis(Axis::Translation).position), 0.0);
}

#[test]
fn reading_an_unset_value_is_an_error() {
    let cache = Cache::new(MockBus::new());
    assert_eq!(
        cache.cached(Param::ROTATE_SPEED),
        Err(Unset(Param::ROTATE_SPEED))
    );
    let mut cache = cache;
    cache.write_param(Param::ROTATE_SPEED, 45.0).unwrap();
    assert_eq!(cache.cached(Param::ROTATE_SPEED), Ok(45.0));
}

#[test]
fn write_all_forces_every_value_out() {
    let r = robot();
    let _ = finish(&r, pin!(r.translate().by(5.0)), 100).unwrap();
    let _ = finish(&r, pin!(r.rotate().by(5.0)), 100).unwrap();
    while r.pop_event().is_some() {}
    assert_eq!(r.write_cache(), Ok(6));
    for p in Param::ALL {
        assert_eq!(mock(&r, |m| m.writes(p)), 2, "{p:?}");
    }
    let Some(Event::CacheWriteOut { report, .. }) = r.pop_event() else {
        panic!("no write-out event")
    };
    assert_eq!(report.reason, WriteOut::Forced);
}

#[test]
fn the_cache_is_itself_a_bus_and_transparent() {
    fn push_and_read<B: Bus>(bus: &mut B, advance: impl Fn(&mut B)) -> (f32, f32) {
        bus.write_param(Param::TRANSLATE_SPEED, 250.0).unwrap();
        bus.write_param(Param::TRANSLATE_ACCEL, 1000.0).unwrap();
        bus.start(Axis::Translation, mobot_core::bus::Drive::Distance(500.0))
            .unwrap();
        for _ in 0..50 {
            advance(bus);
        }
        let s = bus.status(Axis::Translation).unwrap();
        (s.position, s.velocity)
    }
    let plain = push_and_read(&mut MockBus::new(), |b| b.advance(common::DT));
    let cached = push_and_read(&mut Cache::new(MockBus::new()), |b| {
        b.inner_mut().advance(common::DT)
    });
    assert!(plain.0 > 50.0, "it moved: {plain:?}");
    assert_eq!(
        plain, cached,
        "a bus and the same bus behind a cache behave alike"
    );

    // A robot over a cache over the mock (two caches in a row) runs a motion exactly as a robot
    // over the mock.
    fn ticks_to_finish<B: Bus>(r: &Robot<B>, advance: impl Fn(&Robot<B>)) -> u32 {
        let mut m = pin!(r.translate().by(200.0));
        let mut cx = core::task::Context::from_waker(core::task::Waker::noop());
        for tick in 0..1000 {
            if tick > 0 {
                advance(r);
            }
            if let core::task::Poll::Ready(out) = m.as_mut().poll(&mut cx) {
                assert!(matches!(out, Ok(Outcome::Completed)));
                return tick;
            }
        }
        panic!("did not finish");
    }
    let single = ticks_to_finish(&robot(), common::advance);
    let stacked = ticks_to_finish(&Robot::new(Cache::new(MockBus::new())), |r| {
        r.with_bus(|b| b.inner_mut().inner_mut().advance(common::DT))
    });
    assert_eq!(single, stacked);
    // Removing the cache gives the bus back.
    let bus = Cache::new(MockBus::new()).into_inner();
    assert_eq!(bus.starts(), 0);
}
