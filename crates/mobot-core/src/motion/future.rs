//! A motion as a future, built with its keywords like the report's calls:
//! `(translate 'by 2000 'vel 400)` is `robot.translate().by(2000.0).vel(400.0).await`.

use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll};

use pin_project_lite::pin_project;

use super::{MotionArgs, MotionKind, MotionResult, MotionRun, MotionStatus, OnExit, Termination};
use crate::bus::{Bus, Direction};
use crate::predicate::{NoUntil, Until, UntilFn, Verdict};
use crate::robot::Robot;

pin_project! {
    /// A `translate` or `rotate` call. Nothing happens until it is awaited; it starts at its first
    /// poll, evaluates its predicate from the next tick on, once per control tick. Dropping it before it ends stops the axis
    /// (unless `'on-exit` says to leave it running).
    #[must_use = "a motion does nothing unless awaited"]
    ///
    /// Report: section 6.2.1 and Figures 13-14.
    pub struct Motion<'r, B: Bus, U> {
        robot: &'r Robot<B>,
        args: MotionArgs,
        until: U,
        run: Option<MotionRun>,
        ended: bool,
    }
    impl<'r, B: Bus, U> PinnedDrop for Motion<'r, B, U> {
        fn drop(this: Pin<&mut Self>) {
            let this = this.project();
            if let Some(run) = this.run.as_mut() {
                run.cancel(this.robot);
            }
        }
    }
}

impl<'r, B: Bus> Motion<'r, B, NoUntil> {
    pub(crate) fn new(robot: &'r Robot<B>, kind: MotionKind) -> Self {
        Motion {
            robot,
            args: MotionArgs::new(kind),
            until: NoUntil,
            run: None,
            ended: false,
        }
    }
}

impl<'r, B: Bus, U: Until> Motion<'r, B, U> {
    /// `'by`: how far (mm, or degrees for `rotate`); negative goes the other way.
    pub fn by(mut self, distance: f32) -> Self {
        self.args.by = Some(distance);
        self
    }

    /// `'vel`: the speed (mm/s, or degrees/s).
    pub fn vel(mut self, speed: f32) -> Self {
        self.args.vel = Some(speed);
        self
    }

    /// `'accel`: the acceleration (mm/s², or degrees/s²).
    pub fn accel(mut self, accel: f32) -> Self {
        self.args.accel = Some(accel);
        self
    }

    /// `'dir`: forward (counter-clockwise) or reverse.
    pub fn dir(mut self, dir: Direction) -> Self {
        self.args.dir = Some(dir);
        self
    }

    /// `'torque`: the torque limit, which is also the stall threshold.
    pub fn torque(mut self, torque: f32) -> Self {
        self.args.torque = Some(torque);
        self
    }

    /// `'on-exit`: what to do with the axis when the motion ends.
    pub fn on_exit(mut self, on_exit: OnExit) -> Self {
        self.args.on_exit = on_exit;
        self
    }

    /// `'compliant`: leave the axis compliant instead of driving it (section 5.3, property 5:
    /// the Steerer "controls the heading of its wheels, but does not control their rate of
    /// rotation"). The axis holds still but yields to any push above `level` (torque units, as
    /// `'torque`); at 0 it is free and resists nothing. `'vel`, `'accel` and `'dir` are not used
    /// to drive; with `'by` the motion ends once the axis has been pushed that far. When the motion
    /// ends (by its predicate, an impediment, an error or cancellation) the axis stops and its
    /// `'torque` is written back. A module that cannot leave the axis free reports its own error
    /// (e.g. `NotSupported`) at the start. Negative or NaN is an [`ArgError`](crate::ArgError)
    /// naming `compliant`.
    pub fn compliant(mut self, level: f32) -> Self {
        self.args.compliant = Some(level);
        self
    }

    /// Every keyword at once (keeps the `'until` given separately).
    pub fn args(mut self, args: MotionArgs) -> Self {
        self.args = MotionArgs {
            kind: self.args.kind,
            ..args
        };
        self
    }

    /// `'until`: the user's termination predicate, ORed with the system's (Figure 13). It gets the
    /// motion's status and returns `false`/`None` to continue, or `true`/`Some(v)` to stop with
    /// that result.
    pub fn until<F, V>(self, predicate: F) -> Motion<'r, B, UntilFn<F>>
    where
        F: FnMut(&MotionStatus) -> V,
        V: Verdict,
    {
        // Not started yet, so dropping `self` cancels nothing.
        Motion {
            robot: self.robot,
            args: self.args,
            until: UntilFn(predicate),
            run: None,
            ended: false,
        }
    }

    /// The combined termination predicate this call will run with (Figure 13's right column).
    pub fn termination(&self) -> Termination {
        Termination {
            user: U::GIVEN,
            by: self.args.by.is_some(),
        }
    }

    /// The keywords given so far.
    pub fn keywords(&self) -> &MotionArgs {
        &self.args
    }
}

impl<B: Bus, U: Until> Future for Motion<'_, B, U> {
    type Output = MotionResult<U::Value, B::Error>;

    fn poll(self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<Self::Output> {
        let this = self.project();
        if *this.ended {
            // Polled again after it ended: it stays ended.
            return Poll::Pending;
        }
        if this.run.is_none() {
            return match MotionRun::start(this.robot, this.args, U::GIVEN) {
                // The predicate is first evaluated at the next tick, once the axis has run: a
                // motion always takes at least one tick, so a loop of motions cannot spin.
                Ok(run) => {
                    *this.run = Some(run);
                    Poll::Pending
                }
                Err(e) => {
                    *this.ended = true;
                    Poll::Ready(Err(e))
                }
            };
        }
        let Some(run) = this.run.as_mut() else {
            return Poll::Pending;
        };
        let out = run.poll(this.robot, this.until);
        if out.is_ready() {
            *this.ended = true;
            *this.run = None;
        }
        out
    }
}
