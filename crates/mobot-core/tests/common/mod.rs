//! Tick-by-tick driving of a robot core on the mock bus: the control loop of a real robot,
//! with the mock's clock advanced 10 ms (100 Hz) before every tick after the first.
#![allow(dead_code)]

use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll, Waker};

use mobot_core::Robot;
use mobot_core::mock::MockBus;
use mobot_core::units::Seconds;

pub const DT: Seconds = Seconds(0.01);

pub fn robot() -> Robot<MockBus> {
    Robot::new(MockBus::new())
}

/// Runs `f` on the mock behind the robot's cache.
pub fn mock<R>(robot: &Robot<MockBus>, f: impl FnOnce(&mut MockBus) -> R) -> R {
    robot.with_bus(|bus| f(bus.inner_mut()))
}

/// One control tick for a single future: polls it once.
pub fn poll<F: Future>(fut: Pin<&mut F>) -> Poll<F::Output> {
    fut.poll(&mut Context::from_waker(Waker::noop()))
}

/// Advances the world one tick (10 ms).
pub fn advance(robot: &Robot<MockBus>) {
    mock(robot, |m| m.advance(DT));
}

/// Polls `fut` at most `ticks` times, advancing before each poll after the first; calls
/// `between(tick)` before each poll so a test can change the world mid-motion.
pub fn drive<F: Future>(
    robot: &Robot<MockBus>,
    mut fut: Pin<&mut F>,
    ticks: u32,
    mut between: impl FnMut(u32, &Robot<MockBus>),
) -> Option<(u32, F::Output)> {
    for tick in 0..ticks {
        if tick > 0 {
            advance(robot);
        }
        between(tick, robot);
        if let Poll::Ready(out) = poll(fut.as_mut()) {
            return Some((tick, out));
        }
    }
    None
}

/// Drives to completion without interference.
pub fn finish<F: Future>(
    robot: &Robot<MockBus>,
    fut: Pin<&mut F>,
    ticks: u32,
) -> Option<(u32, F::Output)> {
    drive(robot, fut, ticks, |_, _| {})
}
