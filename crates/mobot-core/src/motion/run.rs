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

/// A started motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionRun {
    resolved: Resolved,
    termination: Termination,
    started: Instant,
    ticks: u32,
    active: bool,
}

impl MotionRun {
    /// Resolves `args` against the robot's defaults, claims the axis, writes the parameters
    /// through the cache and starts the axis. A bad argument fails here and nothing moves.
    pub fn start<B: Bus>(robot: &Robot<B>, args: &MotionArgs, until_given: bool) -> Result<MotionRun, MotionError<B::Error>> {
        let resolved = args.resolve(&robot.defaults())?;
        let axis = resolved.kind.axis();
        if !robot.claim(axis) {
            return Err(MotionError::AxisBusy(axis));
        }
        let started = robot.with_bus(|bus| -> Result<Instant, B::Error> {
            bus.write_param(Param::new(axis, ParamKind::Speed), resolved.vel)?;
            bus.write_param(Param::new(axis, ParamKind::Accel), resolved.accel)?;
            bus.write_param(Param::new(axis, ParamKind::Torque), resolved.torque)?;
            bus.start(axis, resolved.drive())?;
            bus.now()
        });
        robot.report_write_out();
        match started {
            Ok(at) => {
                robot.emit(Event::MotionStarted { at, motion: resolved.kind });
                let termination = Termination { user: until_given, by: resolved.by.is_some() };
                Ok(MotionRun { resolved, termination, started: at, ticks: 0, active: true })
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

    /// Reads the motion's status from the bus.
    pub fn status<B: Bus>(&self, robot: &Robot<B>) -> Result<MotionStatus, B::Error> {
        let kind = self.resolved.kind;
        robot.with_bus(|bus| {
            let axis = bus.status(kind.axis())?;
            let bumpers = bus.read_bumpers()?;
            let now = bus.now()?;
            Ok(MotionStatus {
                motion: kind,
                distance: axis.position,
                velocity: axis.velocity,
                time: now.since(self.started),
                stalled: axis.stalled,
                done: axis.done,
                bumpers,
                ticks: self.ticks,
            })
        })
    }

    /// One control tick: reads the status, evaluates the combined predicate (calling `until` with
    /// no bus borrow held, so it may read sensors itself), and ends the motion if it says so.
    pub fn poll<B: Bus, U: Until>(&mut self, robot: &Robot<B>, until: &mut U) -> Poll<MotionResult<U::Value, B::Error>> {
        if !self.active {
            return Poll::Pending;
        }
        let status = match self.status(robot) {
            Ok(s) => s,
            Err(e) => return Poll::Ready(self.finish(robot, EndKind::Error, Err(MotionError::Bus(e)))),
        };
        self.ticks = self.ticks.saturating_add(1);
        match self.termination.decide(until, &status) {
            None => Poll::Pending,
            Some(Ending::Until(v)) => Poll::Ready(self.exit(robot, EndKind::Until, Outcome::Until(v))),
            Some(Ending::Stopped) => Poll::Ready(self.exit(robot, EndKind::Completed, Outcome::Completed)),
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

    fn exit<B: Bus, T>(&mut self, robot: &Robot<B>, end: EndKind, outcome: Outcome<T>) -> MotionResult<T, B::Error> {
        let stopped = match self.resolved.on_exit {
            super::OnExit::Stop => robot.with_bus(|bus| bus.stop(self.resolved.kind.axis())),
            super::OnExit::Continue => Ok(()),
        };
        let result = stopped.map(|()| outcome).map_err(MotionError::Bus);
        self.finish(robot, end, result)
    }

    /// The impediment path: stop the axis (always, whatever the handler says), log, and let the
    /// handler (or `tolerate_impediments`) decide the result.
    fn impediment<B: Bus, T>(&mut self, robot: &Robot<B>, status: MotionStatus) -> MotionResult<T, B::Error> {
        let stopped = robot.with_bus(|bus| bus.stop(self.resolved.kind.axis()));
        let at = self.started + status.time;
        robot.emit(Event::Impediment { at, status });
        let result = match (stopped, robot.impediment_policy(&status)) {
            (Err(e), _) => Err(MotionError::Bus(e)),
            (Ok(()), Handled::Raise) => Err(MotionError::Impediment(status)),
            (Ok(()), Handled::Tolerate) => Ok(Outcome::Impediment),
            (Ok(()), Handled::Value(v)) => Ok(Outcome::Handled(v)),
        };
        self.finish(robot, EndKind::Impediment, result)
    }

    fn finish<B: Bus, T>(&mut self, robot: &Robot<B>, end: EndKind, result: Result<T, MotionError<B::Error>>) -> Result<T, MotionError<B::Error>> {
        self.active = false;
        robot.release(self.resolved.kind.axis());
        let at = robot.with_bus(|bus| bus.now()).unwrap_or(self.started);
        robot.emit(Event::MotionEnded { at, motion: self.resolved.kind, end });
        result
    }
}
