//! Driving a robot on the [`MockBus`] tick by tick, for doctests, tests and benchmarks.

use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll, Waker};

use crate::mock::MockBus;
use crate::robot::Robot;
use crate::units::Seconds;

/// Polls `fut` once per tick, advancing the mock's clock and axes by `dt` before each tick after
/// the first, for at most `max_ticks` ticks. Returns its output, or `None` if it did not finish.
pub fn run_until_ready<F: Future>(robot: &Robot<MockBus>, mut fut: Pin<&mut F>, dt: Seconds, max_ticks: u32) -> Option<F::Output> {
    let mut cx = Context::from_waker(Waker::noop());
    for tick in 0..max_ticks {
        if tick > 0 {
            robot.with_bus(|bus| bus.inner_mut().advance(dt));
        }
        if let Poll::Ready(out) = fut.as_mut().poll(&mut cx) {
            return Some(out);
        }
    }
    None
}
