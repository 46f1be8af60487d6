//! One motion as a state machine: start it, then poll it once per control tick until its
//! combined termination predicate ends it. [`Motion`](super::Motion) wraps it as a future; a
//! host that cannot use futures (the Python binding) drives it directly.

use core::task::Poll;

use super::{Ending, MotionArgs, MotionResult, MotionStatus, Outcome, Resolved, Termination};
use crate::bus::{BumperRing, Bus, Clock, Param, ParamKind, Wheelbase};
use crate::error::MotionError;
use crate::events::{EndKind, Event};
use crate::impediment::Handled;
use crate::predicate::Until;
use crate::robot::Robot;
use crate::units::Instant;

/// A started motion. It holds its axis until it ends: poll it to its end, or [`cancel`]
/// it (`Motion` does this when dropped). Not `Clone`, so that one claim has one owner.
///
/// [`cancel`]: MotionRun::cancel
#[derive(Debug, PartialEq)]
///
/// Report: section 6.2.1 ("motion control functions represent sensor-based control loops").
pub struct MotionRun {
    resolved: Resolved,
    termination: Termination,
    started: Instant,
    ticks: u32,
    active: bool,
    /// The axis's `'torque` is back (or is to be left at the compliance level).
    restored: bool,
}

impl MotionRun {
    /// Resolves `args` against the robot's defaults, claims the axis, writes the parameters
    /// through the cache and starts the axis. A bad argument fails here and nothing moves.
    pub fn start<B: Bus>(
        robot: &Robot<B>,
        args: &MotionArgs,
        until_given: bool,
    ) -> Result<MotionRun, MotionError<B::Error>> {
        let resolved = args.resolve(&robot.defaults()).map_err(MotionError::Arg)?;
        let axis = resolved.kind.axis();
        if !robot.claim(axis) {
            return Err(MotionError::AxisBusy(axis));
        }
        // The clock is read before the start, so nothing after `start` can fail and leave the
        // axis running unowned.
        let started = robot.with_bus(|bus| -> Result<Instant, B::Error> {
            let at = bus.now()?;
            bus.write_param(Param::new(axis, ParamKind::Speed), resolved.vel)?;
            bus.write_param(Param::new(axis, ParamKind::Accel), resolved.accel)?;
            bus.write_param(Param::new(axis, ParamKind::Torque), resolved.torque_limit())?;
            bus.start(axis, resolved.drive())?;
            if matches!(resolved.compliant, Some(level) if level > 0.0) {
                // Braked: the zero-distance start reset the travel; now hold still at the level.
                bus.stop(axis)?;
            }
            Ok(at)
        });
        robot.report_write_out();
        match started {
            Ok(at) => {
                robot.emit(Event::MotionStarted {
                    at,
                    motion: resolved.kind,
                });
                let termination = Termination {
                    user: until_given,
                    by: resolved.by.is_some(),
                };
                Ok(MotionRun {
                    resolved,
                    termination,
                    started: at,
                    ticks: 0,
                    active: true,
                    restored: false,
                })
            }
            Err(e) => {
                robot.release(axis);
                Err(MotionError::Bus(e))
            }
        }
    }

    /// The keywords this motion runs with.
    pub fn resolved(&self) -> &Resolved {
        &self.resolved
    }

    /// Its combined termination predicate.
    pub fn termination(&self) -> Termination {
        self.termination
    }

    /// Whether it is still running.
    pub fn is_active(&self) -> bool {
        self.active
    }

    /// Reads the motion's status from the bus; also asks whether the wheelbase reset since the
    /// last look (footnote 10), in which case the cache has already written its values back.
    fn read_status<B: Bus>(&self, robot: &Robot<B>) -> Result<(MotionStatus, bool), B::Error> {
        let kind = self.resolved.kind;
        let read = robot.with_bus(|bus| {
            let reset = bus.check_reset()?;
            let axis = bus.status(kind.axis())?;
            let bumpers = bus.read_bumpers()?;
            let now = bus.now()?;
            // A compliant axis has no `'by` move of its own: it is done once pushed that far.
            let done = match self.resolved.compliant {
                Some(_) => self.resolved.pushed_by(axis.position),
                None => axis.done,
            };
            let status = MotionStatus {
                motion: kind,
                distance: axis.position,
                velocity: axis.velocity,
                time: now.since(self.started),
                stalled: axis.stalled,
                done,
                bumpers,
                ticks: self.ticks,
            };
            Ok((status, reset))
        });
        robot.report_write_out();
        read
    }

    /// One control tick: reads the status, evaluates the combined predicate (calling `until` with
    /// no bus borrow held, so it may read sensors itself), and ends the motion if it says so.
    pub fn poll<B: Bus, U: Until>(
        &mut self,
        robot: &Robot<B>,
        until: &mut U,
    ) -> Poll<MotionResult<U::Value, B::Error>> {
        if !self.active {
            return Poll::Pending;
        }
        let status = match self.read_status(robot) {
            Ok((status, false)) => status,
            Ok((status, true)) => {
                let stopped = self.stop_axis(robot);
                return Poll::Ready(self.finish(
                    robot,
                    EndKind::Error,
                    stopped.and(Err(MotionError::ModuleReset(status))),
                ));
            }
            Err(e) => {
                // Best effort: the bus just failed, but the axis must not run on unowned.
                let _ = self.stop_axis(robot);
                return Poll::Ready(self.finish(robot, EndKind::Error, Err(MotionError::Bus(e))));
            }
        };
        self.ticks = self.ticks.saturating_add(1);
        match self.termination.decide(until, &status) {
            None => Poll::Pending,
            Some(Ending::Until(v)) => {
                Poll::Ready(self.exit(robot, EndKind::Until, Outcome::Until(v)))
            }
            Some(Ending::Stopped) => {
                Poll::Ready(self.exit(robot, EndKind::Completed, Outcome::Completed))
            }
            Some(Ending::Impediment) => Poll::Ready(self.impediment(robot, status)),
        }
    }

    /// Ends the motion early (its future was dropped): stops the axis unless `'on-exit` says to
    /// leave it running.
    pub fn cancel<B: Bus>(&mut self, robot: &Robot<B>) {
        if self.active {
            // Best effort: a cancelled motion has nobody to report a bus error to.
            let _ = self.exit::<B, ()>(robot, EndKind::Cancelled, Outcome::Completed);
        }
    }

    fn stop_axis<B: Bus>(&self, robot: &Robot<B>) -> Result<(), MotionError<B::Error>> {
        robot
            .with_bus(|bus| bus.stop(self.resolved.kind.axis()))
            .map_err(MotionError::Bus)
    }

    fn exit<B: Bus, T>(
        &mut self,
        robot: &Robot<B>,
        end: EndKind,
        outcome: Outcome<T>,
    ) -> MotionResult<T, B::Error> {
        let stopped = match self.resolved.on_exit {
            super::OnExit::Stop => self.stop_axis(robot),
            // Left running: a compliant axis stays compliant, at its level, for the next motion.
            super::OnExit::Continue => {
                self.restored = true;
                Ok(())
            }
        };
        self.finish(robot, end, stopped.map(|()| outcome))
    }

    /// The impediment path: stop the axis (always, whatever the handler says), log, and let the
    /// handler (or `tolerate_impediments`) decide the result.
    fn impediment<B: Bus, T>(
        &mut self,
        robot: &Robot<B>,
        status: MotionStatus,
    ) -> MotionResult<T, B::Error> {
        let stopped = self.stop_axis(robot);
        let at = self.started + status.time;
        robot.emit(Event::Impediment { at, status });
        let result = stopped.and_then(|()| match robot.impediment_policy(&status) {
            Handled::Raise => Err(MotionError::Impediment(status)),
            Handled::Tolerate => Ok(Outcome::Impediment),
            Handled::Value(v) => Ok(Outcome::Handled(v)),
        });
        self.finish(robot, EndKind::Impediment, result)
    }

    fn finish<B: Bus, T>(
        &mut self,
        robot: &Robot<B>,
        end: EndKind,
        result: Result<T, MotionError<B::Error>>,
    ) -> Result<T, MotionError<B::Error>> {
        self.active = false;
        let restored = self.restore_torque(robot);
        robot.release(self.resolved.kind.axis());
        // The time of the end: the last status's if the clock cannot be read now.
        let at = robot.now().unwrap_or(self.started);
        robot.emit(Event::MotionEnded {
            at,
            motion: self.resolved.kind,
            end,
        });
        result.and_then(|v| restored.map(|()| v))
    }

    /// A braked compliant motion ran its axis at the compliance level: put `'torque` back, so
    /// that the stopped axis holds at its full limit again (the cache skips the write if nothing
    /// changed). Done on every end, impediment and cancellation included, once.
    fn restore_torque<B: Bus>(&mut self, robot: &Robot<B>) -> Result<(), MotionError<B::Error>> {
        if self.restored || self.resolved.torque_limit() == self.resolved.torque {
            return Ok(());
        }
        self.restored = true;
        let param = Param::new(self.resolved.kind.axis(), ParamKind::Torque);
        let written = robot.with_bus(|bus| bus.write_param(param, self.resolved.torque));
        robot.report_write_out();
        written.map_err(MotionError::Bus)
    }
}
