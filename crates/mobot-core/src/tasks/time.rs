//! Waiting on the robot's clock.

use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll};

use crate::bus::Bus;
use crate::error::{ArgError, MotionError, Problem};
use crate::robot::Robot;
use crate::units::{Instant, Seconds};

/// `(sleep seconds)`: ready at the first tick at or after the deadline, which is taken from the
/// clock at the first poll, and never in the tick it was first polled in (so a loop of sleeps
/// cannot spin). A NaN, infinite or negative duration is an argument error at the first poll.
#[must_use = "futures do nothing unless awaited"]
///
/// Report: section 6.1 ("the robot may stop and think").
pub struct Sleep<'r, B: Bus> {
    robot: &'r Robot<B>,
    duration: Seconds,
    deadline: Option<Instant>,
}

impl<'r, B: Bus> Sleep<'r, B> {
    pub(crate) fn new(robot: &'r Robot<B>, duration: Seconds) -> Self {
        Sleep {
            robot,
            duration,
            deadline: None,
        }
    }
}

impl<B: Bus> Future for Sleep<'_, B> {
    type Output = Result<(), MotionError<B::Error>>;
    fn poll(mut self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<Self::Output> {
        let now = match self.robot.now() {
            Ok(now) => now,
            Err(e) => return Poll::Ready(Err(MotionError::Bus(e))),
        };
        match self.deadline {
            None => {
                let d = self.duration.0;
                if !d.is_finite() || d < 0.0 {
                    let problem = if d.is_finite() {
                        Problem::Negative
                    } else {
                        Problem::NotFinite
                    };
                    return Poll::Ready(Err(MotionError::Arg(ArgError {
                        name: "seconds",
                        problem,
                        value: d,
                    })));
                }
                self.deadline = Some(now + self.duration);
                Poll::Pending
            }
            Some(deadline) if now >= deadline => Poll::Ready(Ok(())),
            Some(_) => Poll::Pending,
        }
    }
}

/// Ready at the next tick: one yield to the other tasks.
#[derive(Debug, Default)]
#[must_use = "futures do nothing unless awaited"]
///
/// Report: section 6.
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
