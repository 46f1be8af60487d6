//! A failing bus and a resetting module: the robot never runs on unowned, and the cache repairs
//! what the module forgot (footnote 10), also when a reset happens mid-motion or a write-out fails.

use core::future::Future;
use core::pin::{Pin, pin};
use core::task::{Context, Poll, Waker};

use mobot_core::bus::{Axis, ErrorKind, Param};
use mobot_core::cache::WriteOut;
use mobot_core::events::{Event, Severity};
use mobot_core::mock::{Call, FaultyBus, MockBus};
use mobot_core::units::Seconds;
use mobot_core::{MotionError, Outcome, Robot};

type Faulty = Robot<FaultyBus<MockBus>>;

fn faulty() -> Faulty {
    Robot::new(FaultyBus::new(MockBus::new()))
}

fn mock<R>(r: &Faulty, f: impl FnOnce(&mut FaultyBus<MockBus>) -> R) -> R {
    r.with_bus(|b| f(b.inner_mut()))
}

/// Polls once per tick, advancing 10 ms before each poll after the first; `between` may change
/// the bus before a poll.
fn drive<F: Future>(
    r: &Faulty,
    mut fut: Pin<&mut F>,
    ticks: u32,
    mut between: impl FnMut(u32, &Faulty),
) -> Option<F::Output> {
    let mut cx = Context::from_waker(Waker::noop());
    for t in 0..ticks {
        if t > 0 {
            mock(r, |b| b.inner.advance(Seconds(0.01)));
        }
        between(t, r);
        if let Poll::Ready(out) = fut.as_mut().poll(&mut cx) {
            return Some(out);
        }
    }
    None
}

fn warnings(r: &Faulty) -> Vec<Event> {
    core::iter::from_fn(|| r.pop_event())
        .filter(|e| e.severity() == Severity::Warning)
        .collect()
}

#[test]
fn a_failed_status_read_mid_motion_stops_the_axis_and_frees_it() {
    let r = faulty();
    let out = drive(&r, pin!(r.translate()), 200, |t, r| {
        if t == 50 {
            mock(r, |b| b.fail_next(Call::Status, ErrorKind::Timeout));
        }
    });
    assert_eq!(out, Some(Err(MotionError::Bus(ErrorKind::Timeout))));
    assert_eq!(
        mock(&r, |b| b.inner.axis(Axis::Translation).drive),
        None,
        "the motor was stopped"
    );
    assert!(!r.is_busy(Axis::Translation));
}

#[test]
fn a_failed_clock_read_at_the_start_starts_nothing() {
    let r = faulty();
    mock(&r, |b| b.fail_next(Call::Now, ErrorKind::Timeout));
    let out = drive(&r, pin!(r.translate()), 10, |_, _| {});
    assert_eq!(out, Some(Err(MotionError::Bus(ErrorKind::Timeout))));
    assert_eq!(mock(&r, |b| b.inner.starts()), 0, "nothing runs unowned");
    assert!(!r.is_busy(Axis::Translation));
}

#[test]
fn a_failed_write_out_after_a_reset_is_retried() {
    let r = faulty();
    assert_eq!(
        drive(&r, pin!(r.translate().by(10.0)), 100, |_, _| {}),
        Some(Ok(Outcome::Completed))
    );
    mock(&r, |b| {
        b.inner.reset_module();
        b.fail_next(Call::WriteParam, ErrorKind::Timeout);
    });
    // The write-out fails: so does this motion, before anything starts.
    let out = drive(&r, pin!(r.translate().by(10.0)), 100, |_, _| {});
    assert!(
        matches!(out, Some(Err(MotionError::Bus(ErrorKind::Timeout)))),
        "{out:?}"
    );
    let _ = warnings(&r);
    // The next one writes everything out again and runs.
    assert_eq!(
        drive(&r, pin!(r.translate().by(10.0)), 100, |_, _| {}),
        Some(Ok(Outcome::Completed))
    );
    assert_eq!(
        mock(&r, |b| b.inner.param(Param::TRANSLATE_SPEED)),
        Some(300.0)
    );
    let w = warnings(&r);
    assert!(
        w.iter().any(|e| matches!(e, Event::CacheWriteOut { report, .. } if report.reason == WriteOut::ModuleReset { from: 0, to: 1 })),
        "{w:?}"
    );
}

#[test]
fn a_module_reset_mid_motion_ends_it_with_the_parameters_back() {
    let r = Robot::new(MockBus::new());
    let mut cx = Context::from_waker(Waker::noop());
    let mut m = pin!(r.translate().by(1000.0));
    let mut out = None;
    for t in 0..10_000 {
        if t > 0 {
            r.with_bus(|b| b.inner_mut().advance(Seconds(0.01)));
        }
        if t == 50 {
            r.with_bus(|b| b.inner_mut().reset_module());
        }
        if let Poll::Ready(o) = m.as_mut().poll(&mut cx) {
            out = Some((t, o));
            break;
        }
    }
    let (t, out) = out.expect("the motion ended instead of hanging");
    assert_eq!(t, 50, "detected at the tick of the reset");
    let Err(MotionError::ModuleReset(status)) = out else {
        panic!("{out:?}")
    };
    assert!(status.distance > 0.0 && status.distance < 1000.0);
    assert_eq!(
        r.with_bus(|b| b.inner().param(Param::TRANSLATE_SPEED)),
        Some(300.0),
        "written back"
    );
    let warned = core::iter::from_fn(|| r.pop_event())
        .any(|e| e.severity() == Severity::Warning && e.name() == "cache_write_out");
    assert!(warned);
    assert!(!r.is_busy(Axis::Translation));
    let mut again = pin!(r.translate().by(100.0));
    let mut done = None;
    for _ in 0..1000 {
        r.with_bus(|b| b.inner_mut().advance(Seconds(0.01)));
        if let Poll::Ready(o) = again.as_mut().poll(&mut cx) {
            done = Some(o);
            break;
        }
    }
    assert_eq!(done, Some(Ok(Outcome::Completed)));
}

#[test]
fn a_program_mixes_sensor_reads_and_motions_with_question_marks() {
    // Bus errors convert into motion errors, so `?` works on both in one program.
    async fn program(r: &Faulty) -> Result<u32, MotionError<ErrorKind>> {
        let bumpers = r.read_bumpers()?;
        r.translate().by(10.0).await?;
        Ok(bumpers.count())
    }
    let r = faulty();
    mock(&r, |b| b.fail_next(Call::ReadBumpers, ErrorKind::Other));
    assert_eq!(
        drive(&r, pin!(program(&r)), 10, |_, _| {}),
        Some(Err(MotionError::Bus(ErrorKind::Other)))
    );
    assert_eq!(drive(&r, pin!(program(&r)), 100, |_, _| {}), Some(Ok(0)));
}
