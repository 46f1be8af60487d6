//! Driving a robot on the [`MockBus`] tick by tick, for doctests, tests and benchmarks.

use core::cell::Cell;
use core::convert::Infallible;
use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll, Waker};

use crate::bus::{BumperMask, Color};
use crate::error::MotionError;
use crate::mock::MockBus;
use crate::motion::MotionStatus;
use crate::predicate::or;
use crate::robot::Robot;
use crate::tasks::TaskExit;
use crate::units::{ButtonId, LedId, Seconds, SonarId};

/// Polls `fut` once per tick, advancing the mock's clock and axes by `dt` before each tick after
/// the first, for at most `max_ticks` ticks. Returns its output, or `None` if it did not finish.
///
/// Report: section 6.1 (the workstation REPL, in miniature).
pub fn run_until_ready<F: Future>(
    robot: &Robot<MockBus>,
    mut fut: Pin<&mut F>,
    dt: Seconds,
    max_ticks: u32,
) -> Option<F::Output> {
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

/// The standard workload of the allocation test and the `core_tick` bench: a program pushing in
/// a loop with a motion whose predicate composes three, a bumper poller that updates a variable
/// the program reads (section 6.2.3), and a button action. [`Workload::world_step`] changes the
/// mock's sensors as a world would, so every predicate and the button do real work.
#[derive(Debug, Default)]
pub struct Workload {
    /// The variable the poller updates and the program reads.
    pub bumpers: Cell<BumperMask>,
    /// Motions the program completed.
    pub motions: Cell<u32>,
    /// Times the button action ran.
    pub presses: Cell<u32>,
}

impl Workload {
    /// Task 1: `(translate 'vel 400 'until (or bumpers (or sonar-2-near 200-mm)))`, forever.
    pub async fn program(&self, r: &Robot<MockBus>) -> Result<(), MotionError<Infallible>> {
        loop {
            let until = or(
                |_: &MotionStatus| !self.bumpers.get().is_empty(),
                or(
                    |_: &MotionStatus| {
                        r.read_sonar(SonarId(2))
                            .ok()
                            .flatten()
                            .is_some_and(|d| d.0 < 300.0)
                    },
                    |s: &MotionStatus| s.distance > 200.0,
                ),
            );
            r.translate().vel(400.0).until(until).await?;
            self.motions.set(self.motions.get() + 1);
        }
    }

    /// Task 2: the bumper poller.
    pub async fn poller(&self, r: &Robot<MockBus>) -> Result<(), Infallible> {
        loop {
            self.bumpers.set(r.read_bumpers()?);
            r.next_tick().await;
        }
    }

    /// Task 3: button 0 lights LED 1 green for 50 ms.
    pub fn action<'a>(&'a self, r: &'a Robot<MockBus>) -> impl Future<Output = TaskExit> + 'a {
        r.set_button_action(ButtonId(0), move || async move {
            self.presses.set(self.presses.get() + 1);
            r.set_led(LedId(1), Color::Green)?;
            r.sleep(Seconds(0.05)).await
        })
    }

    /// The world's part of tick `tick`: 10 ms pass; the bumpers touch 3 ticks in 97, sonar 2
    /// sees something near 2 ticks in 131, button 0 is held 5 ticks in 500.
    pub fn world_step(r: &Robot<MockBus>, tick: u32) {
        r.with_bus(|b| {
            let m = b.inner_mut();
            m.advance(Seconds(0.01));
            m.bumpers = if tick % 97 < 3 {
                BumperMask(1 << 3)
            } else {
                BumperMask::NONE
            };
            m.sonar[2] = Some(if tick % 131 < 2 { 250.0 } else { 2000.0 });
            m.buttons = u32::from(tick % 500 < 5);
        });
    }
}
