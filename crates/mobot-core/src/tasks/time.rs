//! Waiting on the robot's clock.

use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll};

use crate::bus::Bus;
use crate::robot::Robot;
use crate::units::{Instant, Seconds};

/// `(sleep seconds)`: ready at the first tick at or after the deadline, which is taken from the
/// clock at the first poll.
#[must_use = "futures do nothing unless awaited"]
pub struct Sleep<'r, B: Bus> {
    robot: &'r Robot<B>,
    duration: Seconds,
    deadline: Option<Instant>,
}

impl<'r, B: Bus> Sleep<'r, B> {
    pub(crate) fn new(robot: &'r Robot<B>, duration: Seconds) -> Self {
        Sleep { robot, duration, deadline: None }
    }
}

impl<B: Bus> Future for Sleep<'_, B> {
    type Output = Result<(), B::Error>;
    fn poll(mut self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<Self::Output> {
        let now = match self.robot.now() {
            Ok(now) => now,
            Err(e) => return Poll::Ready(Err(e)),
        };
        let duration = self.duration;
        let deadline = *self.deadline.get_or_insert(now + duration);
        if now >= deadline { Poll::Ready(Ok(())) } else { Poll::Pending }
    }
}

/// Ready at the next tick: one yield to the other tasks.
#[derive(Debug, Default)]
#[must_use = "futures do nothing unless awaited"]
pub struct NextTick {
    yielded: bool,
}

impl NextTick {
    pub(crate) fn new() -> Self {
        NextTick { yielded: false }
    }
}

impl Future for NextTick {
    type Output = ();
    fn poll(mut self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<()> {
        if self.yielded {
            Poll::Ready(())
        } else {
            self.yielded = true;
            Poll::Pending
        }
    }
}
